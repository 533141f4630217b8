# Runs COMMAND (a ;-list) and requires the last "signature <hex>" line of its output to be
# EXPECTED. Used by the pinned-behaviour tests (tests/pinned/values.cmake).
execute_process(COMMAND ${COMMAND} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "command failed (${rc}): ${err}")
endif()
string(REGEX MATCHALL "signature [0-9a-f]+" lines "${out}")
list(LENGTH lines count)
if(count EQUAL 0)
  message(FATAL_ERROR "no signature line in the output")
endif()
list(GET lines -1 last)
string(REPLACE "signature " "" got "${last}")
if(NOT got STREQUAL EXPECTED)
  message(FATAL_ERROR "signature ${got}, pinned ${EXPECTED}: behaviour changed. If the change "
    "is intended, update the one line in tests/pinned/values.cmake and say why in the commit.")
endif()
message("signature ${got} = pinned")
