cmake_minimum_required(VERSION 3.25)
project(ghostball VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GHOSTBALL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GHOSTBALL_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments everything)" OFF)
option(GHOSTBALL_PYTHON "Build the Python package in python/ (pybind11, /usr/bin/python3)" ON)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)  # reads the gzip-compressed oracle-finals fixture

# Warnings as errors on our own code only; third-party headers come in as SYSTEM.
add_library(ghostball_warnings INTERFACE)
target_compile_options(ghostball_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
if(GHOSTBALL_SANITIZE)
  target_compile_options(ghostball_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ghostball_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(GHOSTBALL_FUZZ)
  # Coverage for libFuzzer and the sanitizers on every translation unit of this build.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every component includes the others as "component/header.h", but never through the repository
# root: each target's include path holds only its own headers (ghostball_headers,
# cmake/headers.cmake), and it reaches another library's only by linking it.
set(GHOSTBALL_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
include(cmake/include_graph.cmake)
include(cmake/headers.cmake)

add_subdirectory(physics)
add_subdirectory(rules)
add_subdirectory(protocol)
add_subdirectory(agent)
add_subdirectory(server-sim)
add_subdirectory(cli)
if(GHOSTBALL_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
add_subdirectory(tests)
if(GHOSTBALL_PYTHON AND NOT GHOSTBALL_FUZZ)
  add_subdirectory(python)
endif()
add_subdirectory(bench)

ghostball_check_no_root_include()
# The include graph (cmake/include_graph.cmake), checked by the ctest build_includes_follow_links.
ghostball_write_include_graph(${CMAKE_BINARY_DIR}/include_graph.txt)
add_test(NAME build_includes_follow_links COMMAND ${CMAKE_COMMAND}
  -DGRAPH=${CMAKE_BINARY_DIR}/include_graph.txt -DROOT=${GHOSTBALL_ROOT}
  -P ${GHOSTBALL_ROOT}/cmake/check_includes.cmake)

# Installation (`cmake --install build/release [--prefix P]`) and the Debian package
# (`cd build/release && cpack -G DEB`): the three executables, the Python package (python/) and
# the docs. The package's library dependencies come from dpkg-shlibdeps.
install(TARGETS ghostball ghostball-server ghostball-agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(FILES agent/planner/default_params.json DESTINATION ${CMAKE_INSTALL_DATADIR}/ghostball)
set(CPACK_PACKAGE_NAME ghostball)
set(CPACK_PACKAGE_VENDOR "Ghostball")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "FastFiz-exact pool engine, 8- and 9-ball agents and a tournament server")
set(CPACK_PACKAGE_CONTACT "Ghostball developers <ghostball@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION games)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(GHOSTBALL_PYTHON AND NOT GHOSTBALL_FUZZ)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
endif()
include(CPack)
