# protocol: the FastFiz-style agent protocol over TCP (issue 4). Nothing here yet.
add_library(ghostball_protocol INTERFACE)
target_link_libraries(ghostball_protocol INTERFACE ghostball_physics)
