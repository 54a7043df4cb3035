# Runs check_layers.cmake on a fixture tree that breaks every rule once and requires it to fail,
# naming each offending file, line and include. Proves the `layering` test can fail.
#   cmake -DCHECKER=<check_layers.cmake> -DROOT=<fixture dir> [-DLAYERS=<PamorLayers.cmake>] -P expect_violations.cmake
cmake_minimum_required(VERSION 3.16)

set(_args -DROOT=${ROOT})
if(DEFINED LAYERS)
  list(APPEND _args -DLAYERS=${LAYERS})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} ${_args} -P ${CHECKER}
                RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
set(_all "${_out}${_err}")
if(_rc EQUAL 0)
  message(FATAL_ERROR "the checker passed a tree with deliberate violations:\n${_all}")
endif()

# One per rule: file:line: #include ...: why.
set(_expected
  "pamor/util/reaches_up.hpp:6: #include \"pamor/model/prior.hpp\": 'util' (layer 0) must not include the higher layer 'model'"
  "pamor/io/sideways.hpp:3: #include \"pamor/robot/pose.hpp\": 'io' and 'robot' are both layer 1"
  "pamor/model/prior.hpp:4: #include \"pamor/nn/detail/kernel.hpp\": pamor/nn/detail/ is nn's implementation"
  "pamor/model/prior.hpp:5: #include <pamor/mujoco/kinematic_model.hpp>: the core must not include a plugin's headers"
  "pamor/text/relative.hpp:3: #include \"../util/reaches_up.hpp\": a project header is included by its path"
  "layering: 5 violation(s) in 8 headers")
foreach(_line IN LISTS _expected)
  string(FIND "${_all}" "${_line}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "the checker's report lacks\n  ${_line}\nit said:\n${_all}")
  endif()
endforeach()
# The fixture's allowed includes (robot/fine.hpp, nn/layer.hpp) must not be reported.
foreach(_ok "robot/fine.hpp" "nn/layer.hpp")
  string(FIND "${_all}" "pamor/${_ok}:" _at)
  if(NOT _at EQUAL -1)
    message(FATAL_ERROR "the checker reported an allowed include in ${_ok}:\n${_all}")
  endif()
endforeach()
message(STATUS "layering checker: rejected the fixture as expected")
