# Debian's xmlrpc-c (libxmlrpc-c++8-dev), which ships no CMake or pkg-config files: the C++ API
# (xmlrpc_c::xml parseCall/generateResponse, generateCall/parseResponse) and the C core and
# Expat-derived XML parser under it, as `xmlrpc-c-config c++2 --libs` lists them.
include_guard(GLOBAL)
set(_ghostball_xmlrpc_libs)
foreach(lib xmlrpc++ xmlrpc xmlrpc_xmlparse xmlrpc_xmltok xmlrpc_util)
  find_library(GHOSTBALL_LIB_${lib} NAMES ${lib} REQUIRED)
  list(APPEND _ghostball_xmlrpc_libs ${GHOSTBALL_LIB_${lib}})
endforeach()
find_path(GHOSTBALL_XMLRPC_INCLUDE xmlrpc-c/xml.hpp REQUIRED)
add_library(ghostball_xmlrpc_c INTERFACE)
target_include_directories(ghostball_xmlrpc_c SYSTEM INTERFACE ${GHOSTBALL_XMLRPC_INCLUDE})
target_link_libraries(ghostball_xmlrpc_c INTERFACE ${_ghostball_xmlrpc_libs})

# xmlrpc-c's own HTTP client (curl transport), the stack FastFiz's reference client is built on:
# for the tests only, which play FastFiz's client with it; no Ghostball executable links it.
foreach(lib xmlrpc_client++ xmlrpc_client)
  find_library(GHOSTBALL_LIB_${lib} NAMES ${lib} REQUIRED)
endforeach()
add_library(ghostball_xmlrpc_c_client INTERFACE)
target_link_libraries(ghostball_xmlrpc_c_client INTERFACE ${GHOSTBALL_LIB_xmlrpc_client++}
  ${GHOSTBALL_LIB_xmlrpc_client} ghostball_xmlrpc_c)
