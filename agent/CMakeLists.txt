# agent: the JPool-style planner (issues 5 and 8). Nothing here yet.
add_library(ghostball_agent INTERFACE)
target_link_libraries(ghostball_agent INTERFACE ghostball_physics)
