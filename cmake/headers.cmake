# The headers each target exposes (issue 14: the build states the graph). No target puts the
# repository root on an include path, where every header of every folder would be in reach:
# ghostball_headers() stages a target's own headers as symlinks under
# ${CMAKE_BINARY_DIR}/include/<target>/ with their repository paths ("server-sim/db.h"), and
# that directory is the include path it passes on (PUBLIC for a library, PRIVATE for a program).
# So a source can include a header only of its own target or of a library it links, however the
# folders are shared; including another is "No such file or directory". What the compiler cannot
# see, that a header-only header of a library is reached through a library linking it, the ctest
# build_includes_follow_links checks (check_includes.cmake).
#
#   ghostball_headers(<target>
#     [DIRS folder...]            whole folders, one symlink named after each (a folder only
#                                 this target's sources and headers live in)
#     [HEADERS header...]         header-only headers it exposes
#     [PRIVATE_HEADERS header...] header-only headers for its own sources alone
#   )
#
# Besides those, the header of the same stem as each of the target's .cpp sources, which is the
# ownership rule of check_includes.cmake. Paths are relative to the repository root.

function(_ghostball_stage_link stage rel)
  if(NOT EXISTS ${GHOSTBALL_ROOT}/${rel})
    message(FATAL_ERROR "ghostball_headers: no ${rel}")
  endif()
  if(EXISTS ${stage}/${rel})
    return()  # inside a folder already linked (DIRS), or named twice
  endif()
  get_filename_component(parent ${stage}/${rel} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${GHOSTBALL_ROOT}/${rel} ${stage}/${rel} SYMBOLIC)
endfunction()

function(ghostball_headers target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DIRS;HEADERS;PRIVATE_HEADERS")
  set(stage ${CMAKE_BINARY_DIR}/include/${target})
  set(private_stage ${CMAKE_BINARY_DIR}/include/${target}.private)
  # Rebuilt at every configure, so a header that moved or went leaves no stale link behind.
  file(REMOVE_RECURSE ${stage} ${private_stage})
  file(MAKE_DIRECTORY ${stage})
  foreach(rel ${arg_DIRS})
    _ghostball_stage_link(${stage} ${rel})
  endforeach()
  get_target_property(dir ${target} SOURCE_DIR)
  get_target_property(srcs ${target} SOURCES)
  foreach(src ${srcs})
    if(NOT IS_ABSOLUTE ${src})
      set(src ${dir}/${src})
    endif()
    string(REGEX REPLACE "\\.cpp$" ".h" header "${src}")
    if(NOT header STREQUAL src AND EXISTS ${header} AND header MATCHES "^${GHOSTBALL_ROOT}/")
      file(RELATIVE_PATH rel ${GHOSTBALL_ROOT} ${header})
      _ghostball_stage_link(${stage} ${rel})
    endif()
  endforeach()
  foreach(rel ${arg_HEADERS})
    _ghostball_stage_link(${stage} ${rel})
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${stage})
  else()
    target_include_directories(${target} PUBLIC ${stage})
  endif()
  if(arg_PRIVATE_HEADERS)
    foreach(rel ${arg_PRIVATE_HEADERS})
      _ghostball_stage_link(${private_stage} ${rel})
    endforeach()
    target_include_directories(${target} PRIVATE ${private_stage})
  endif()
endfunction()

# Configure-time guard: a target of ours with the repository root (or a folder above a
# component) on its include path would undo the above.
function(ghostball_check_no_root_include)
  _ghostball_targets_in(${GHOSTBALL_ROOT} all)
  foreach(t ${all})
    _ghostball_is_ours(${t} ours)
    if(NOT ours)
      continue()
    endif()
    foreach(prop INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES)
      get_target_property(dirs ${t} ${prop})
      if(dirs AND "${GHOSTBALL_ROOT}" IN_LIST dirs)
        message(FATAL_ERROR "${t}: the repository root is on its ${prop}; expose its headers "
          "with ghostball_headers() (cmake/headers.cmake)")
      endif()
    endforeach()
  endforeach()
endfunction()
