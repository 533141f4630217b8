# python/: the `ghostball` Python package (issue 17) — the engine, the referee and (later) the
# planner from Python through pybind11, built against Debian's /usr/bin/python3 (another python3
# may come first on PATH; Debian's numpy and pytest live with /usr/bin/python3).
#
# The build tree holds an importable package: PYTHONPATH=build/release/python.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

# The extension is a shared object, so the engine's libraries are compiled again as position-
# independent code for it (the executables keep their own PIE builds; the bench and the pinned
# signatures are unaffected). -fno-semantic-interposition keeps the inlining a static build has.
function(ghostball_pic_twin target)
  get_target_property(sources ${target} SOURCES)
  get_target_property(dir ${target} SOURCE_DIR)
  list(TRANSFORM sources PREPEND "${dir}/")
  add_library(${target}_pic STATIC ${sources})
  set_target_properties(${target}_pic PROPERTIES POSITION_INDEPENDENT_CODE ON
    GHOSTBALL_TWIN_OF ${target})
  target_compile_options(${target}_pic PRIVATE -fno-semantic-interposition)
  target_include_directories(${target}_pic
    PUBLIC $<TARGET_PROPERTY:${target},INTERFACE_INCLUDE_DIRECTORIES>
    PRIVATE $<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>)
  target_compile_definitions(${target}_pic PRIVATE $<TARGET_PROPERTY:${target},COMPILE_DEFINITIONS>)
  # The original's own flags and link-time optimisation (physics/CMakeLists.txt), as built for
  # the executables.
  target_compile_options(${target}_pic PRIVATE $<TARGET_PROPERTY:${target},COMPILE_OPTIONS>)
  get_target_property(ipo ${target} INTERPROCEDURAL_OPTIMIZATION_RELEASE)
  if(ipo)
    set_target_properties(${target}_pic PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
  endif()
  target_link_libraries(${target}_pic PRIVATE ghostball_warnings)
endfunction()
ghostball_pic_twin(ghostball_physics)
ghostball_pic_twin(ghostball_rules)
ghostball_pic_twin(ghostball_agent)
ghostball_pic_twin(ghostball_eval)
target_link_libraries(ghostball_physics_pic PUBLIC GSL::gsl)
target_link_libraries(ghostball_rules_pic PUBLIC ghostball_physics_pic)
target_link_libraries(ghostball_agent_pic PUBLIC ghostball_rules_pic nlohmann_json::nlohmann_json
  Threads::Threads)
target_link_libraries(ghostball_eval_pic PUBLIC ghostball_agent_pic nlohmann_json::nlohmann_json
  CLI11::CLI11)

set(GHOSTBALL_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/ghostball)
pybind11_add_module(ghostball_python MODULE NO_EXTRAS  # no LTO: the engine is built as for the executables
  src/module.cpp
  src/table_binding.cpp
  src/simulate_binding.cpp
  src/game_binding.cpp
  src/conversions.cpp
  src/player_binding.cpp
  src/analysis_binding.cpp
  src/eval_binding.cpp
)
set_target_properties(ghostball_python PROPERTIES
  OUTPUT_NAME _ghostball
  LIBRARY_OUTPUT_DIRECTORY ${GHOSTBALL_PY_DIR})
target_include_directories(ghostball_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ghostball_python PRIVATE ghostball_eval_pic ghostball_agent_pic ghostball_warnings)

# The pure-Python half of the package, copied beside the extension at build time.
file(GLOB GHOSTBALL_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ghostball/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/ghostball/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/ghostball/py.typed)
set(GHOSTBALL_PY_COPIES "")
foreach(src ${GHOSTBALL_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${GHOSTBALL_PY_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${GHOSTBALL_PY_DIR}/${name}
    DEPENDS ${src})
  list(APPEND GHOSTBALL_PY_COPIES ${GHOSTBALL_PY_DIR}/${name})
endforeach()
add_custom_target(ghostball_python_package ALL DEPENDS ${GHOSTBALL_PY_COPIES})
add_dependencies(ghostball_python ghostball_python_package)

# The pytest suite (Debian's python3-pytest), run from the build tree's package. It reads the
# FastFiz fixtures beside the repository, as the C++ conformance tests do.
add_test(NAME "python: pytest of the ghostball package (engine, simulate_many, referee)"
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("python: pytest of the ghostball package (engine, simulate_many, referee)"
  PROPERTIES ENVIRONMENT
  "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};GHOSTBALL_FIXTURES=${GHOSTBALL_ROOT}/../shared/fixtures/fastfiz;GHOSTBALL_SERVER_EXE=$<TARGET_FILE:ghostball-server>;GHOSTBALL_AGENT_EXE=$<TARGET_FILE:ghostball-agent>;GHOSTBALL_CLI_EXE=$<TARGET_FILE:ghostball>"
  LABELS python)

# Installed where Debian's /usr/bin/python3 finds system packages (with the .deb's prefix /usr:
# /usr/lib/python3/dist-packages/ghostball).
set(GHOSTBALL_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "where `cmake --install` puts the ghostball package, relative to the prefix")
install(TARGETS ghostball_python LIBRARY DESTINATION ${GHOSTBALL_PYTHON_INSTALL_DIR}/ghostball)
install(FILES ${GHOSTBALL_PY_SOURCES} DESTINATION ${GHOSTBALL_PYTHON_INSTALL_DIR}/ghostball)
install(FILES examples/tournament_agent.py bench/simulate_many_bench.py
  DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
