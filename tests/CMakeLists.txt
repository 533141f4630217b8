include(Catch)
add_executable(ghostball_tests
  main.cpp
  conformance_test.cpp
)
target_link_libraries(ghostball_tests PRIVATE ghostball_tools ghostball_physics Catch2::Catch2
  ghostball_warnings)
target_compile_definitions(ghostball_tests PRIVATE
  GHOSTBALL_FIXTURES_DIR="${GHOSTBALL_ROOT}/../shared/fixtures/fastfiz")
catch_discover_tests(ghostball_tests)
