# cmake -P script (tests/install/CMakeLists.txt passes the -D variables).
#
# 1. Runs the install commands of README.md ("Using the core in your project": the fenced block
#    after the line `<!-- install-commands -->`) exactly as written, from the source folder,
#    except that `build` and `/opt/pamor` name a scratch folder and prefix here.
# 2. Builds the consumer project against the prefix with find_package(pamor) and runs it.
# 3. Configures it once more asking for a component that is not built (dds): that must fail and
#    name the component and why.
cmake_minimum_required(VERSION 3.16)  # policies of this century (CMP0054: quoted strings are not variables)
file(REMOVE_RECURSE "${WORK_DIR}")
set(build "${WORK_DIR}/build-pamor")
set(prefix "${WORK_DIR}/prefix")

# --- 1. README.md's commands ---------------------------------------------------------------------
# (read whole and cut with string(FIND): README.md's brackets and semicolons would garble a list of lines)
file(READ "${README}" readme)
string(FIND "${readme}" "\n<!-- install-commands -->\n" at)
if(at LESS 0)
  message(FATAL_ERROR "${README}: no line '<!-- install-commands -->'")
endif()
string(SUBSTRING "${readme}" ${at} -1 readme)
string(REGEX MATCH "\n```[^\n]*\n([^`]*)\n```" block "${readme}")
set(block "${CMAKE_MATCH_1}")
string(REPLACE ";" "\\;" block "${block}")
string(REPLACE "\n" ";" commands "${block}")
list(FILTER commands EXCLUDE REGEX "^[ \t]*$")
if(NOT commands)
  message(FATAL_ERROR "${README}: no fenced block of commands after '<!-- install-commands -->'")
endif()
foreach(command IN LISTS commands)
  separate_arguments(args UNIX_COMMAND "${command}")
  list(POP_FRONT args program)
  if(NOT program STREQUAL "cmake")
    message(FATAL_ERROR "README.md install command is not a cmake command: ${command}")
  endif()
  set(run "")
  foreach(arg IN LISTS args)
    if(arg STREQUAL "build")
      set(arg "${build}")
    elseif(arg STREQUAL "/opt/pamor")
      set(arg "${prefix}")
    endif()
    list(APPEND run "${arg}")
  endforeach()
  # Never the source tree's own build folder or a real prefix.
  if("build" IN_LIST run OR "/opt/pamor" IN_LIST run)
    message(FATAL_ERROR "README.md install command not redirected to the scratch folder: ${run}")
  endif()
  message(STATUS "README.md: ${command}")
  execute_process(COMMAND ${CMAKE_COMMAND} ${run} WORKING_DIRECTORY "${PAMOR_SOURCE_DIR}" RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "README.md's '${command}' failed (${rc})")
  endif()
endforeach()
foreach(file include/pamor/kinematics/forward_kinematics.hpp include/pamor/generator_presets.hpp lib/cmake/pamor/pamorConfig.cmake)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "${file} was not installed")
  endif()
endforeach()

# --- 2. the consumer ----------------------------------------------------------------------------------
execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DWITH_MUJOCO=${WITH_MUJOCO}" "-DWITH_MUJOCO_RENDER=${WITH_MUJOCO_RENDER}" -DWITH_PRESETS=ON
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed (${rc})")
endif()
execute_process(COMMAND "${WORK_DIR}/build/consumer" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "consumer printed: ${out}")
if(rc OR NOT out MATCHES "pelvis z 0.793")
  message(FATAL_ERROR "the consumer did not run correctly (${rc}): ${out}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/consumer_presets" "${MODEL_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "consumer_presets printed: ${out}${err}")
if(rc OR NOT out MATCHES "presets: 8 frames, pelvis z plausible")
  message(FATAL_ERROR "the presets consumer did not run correctly (${rc}): ${out}${err}")
endif()
if(WITH_MUJOCO)
  execute_process(COMMAND "${WORK_DIR}/build/consumer_mujoco" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "consumer_mujoco printed: ${out}")
  if(rc OR NOT out MATCHES "mujoco pelvis z 0.793")
    message(FATAL_ERROR "the MuJoCo consumer did not run correctly (${rc}): ${out}")
  endif()
endif()
if(WITH_MUJOCO_RENDER)
  execute_process(COMMAND "${WORK_DIR}/build/consumer_render" "${WORK_DIR}/consumer.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "consumer_render printed: ${out}")
  if(rc OR NOT out MATCHES "png 160x200 via (egl|osmesa)")
    message(FATAL_ERROR "the MuJoCo render consumer did not run correctly (${rc}): ${out}")
  endif()
endif()

# --- 3. a component that was not built -----------------------------------------------------------
# dds is never built (the transport does not exist yet); the reason depends on the machine.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build-missing" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${prefix}" -DREQUIRE_COMPONENT=dds
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "[ \t\r\n]+" " " said "${out}${err}")  # CMake wraps its messages
set(expected "component 'dds': not built when pamor was configured: (CycloneDDS not found|PAMOR_WITH_DDS=OFF|CycloneDDS .* found, but the transport is not implemented yet)")
if(NOT rc)
  message(FATAL_ERROR "find_package(pamor REQUIRED COMPONENTS dds) succeeded; it must fail: ${said}")
endif()
if(NOT said MATCHES "${expected}")
  message(FATAL_ERROR "find_package(pamor REQUIRED COMPONENTS dds) failed without naming the component and why "
                      "(expected /${expected}/): ${said}")
endif()
string(REGEX MATCH "Reason given by package: [^.]*" reason "${said}")
message(STATUS "a missing component is refused: ${reason}")
