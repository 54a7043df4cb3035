# pamor::lcm: the LCM transport (docs/lcm.md). The message types are the .lcm files in types/,
# turned into C++ by lcm-gen at build time (never committed); the library adds the stream sinks,
# the command receiver, the conversions and the frame-log reader `pamor log2csv` uses.
include(${CMAKE_CURRENT_SOURCE_DIR}/PamorFindLcm.cmake)
if(NOT PAMOR_LCM_FOUND OR NOT PAMOR_LCM_GEN)
  pamor_skip_plugin(lcm "LCM or lcm-gen not found (apt-get install liblcm-dev liblcm-bin)")
  return()
endif()

# lcm-gen writes <hpath>/pamor/<type>.hpp; the headers are moved to pamor/lcm/types/ so that they
# sit in the plugin's own include folder, here and when installed. They include only LCM's own
# lcm_coretypes.h, never each other.
set(PAMOR_LCM_TYPES frame_t command_t status_t)
set(_gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_gen_dir ${_gen_root}/pamor/lcm/types)
set(_lcm_files "")
set(_hpp_files "")
foreach(type IN LISTS PAMOR_LCM_TYPES)
  set(lcm_file ${CMAKE_CURRENT_SOURCE_DIR}/types/${type}.lcm)
  add_custom_command(
    OUTPUT ${_gen_dir}/${type}.hpp
    COMMAND ${PAMOR_LCM_GEN} -x --cpp-std c++11 --cpp-hpath ${CMAKE_CURRENT_BINARY_DIR}/lcm-gen ${lcm_file}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/lcm-gen/pamor/${type}.hpp ${_gen_dir}/${type}.hpp
    DEPENDS ${lcm_file}
    COMMENT "lcm-gen ${type}.lcm"
    VERBATIM)
  list(APPEND _lcm_files ${lcm_file})
  list(APPEND _hpp_files ${_gen_dir}/${type}.hpp)
endforeach()
add_custom_target(pamor_lcm_types DEPENDS ${_hpp_files})

pamor_add_plugin(lcm
  SOURCES src/messages.cpp src/sinks.cpp src/command_receiver.cpp src/frame_log.cpp ${_hpp_files}
  DEPENDS pamor_deps::lcm
  PACKAGE_DEPENDENCIES ${CMAKE_CURRENT_SOURCE_DIR}/pamor_lcmDependencies.cmake
  TESTS tests/test_messages.cpp tests/test_frame_log.cpp)
add_dependencies(pamor_lcm pamor_lcm_types)
# Generated code is LCM's, not ours: a system include, so the project's warnings do not apply to it.
target_include_directories(pamor_lcm SYSTEM PUBLIC $<BUILD_INTERFACE:${_gen_root}>)
install(DIRECTORY ${_gen_dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pamor/lcm)
install(FILES PamorFindLcm.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor)
# The message definitions, for users who generate the types for another language (docs/lcm.md).
install(FILES ${_lcm_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/pamor/lcm)

if(PAMOR_BUILD_TESTS)
  # pamor send / log2csv / serve through the built program (defined after the plugins).
  if(PAMOR_BUILD_TOOLS)
    pamor_add_test(test_lcm_cli tests/test_cli_lcm.cpp LIBRARIES pamor::lcm)
    target_compile_definitions(test_lcm_cli PRIVATE PAMOR_EXE="$<TARGET_FILE:pamor>")
    add_dependencies(test_lcm_cli pamor)
    # The end-to-end run over UDP multicast, only inside a private network namespace (docs/lcm.md).
    find_program(PAMOR_LCM_LOGGER lcm-logger)
    if(NOT PAMOR_LCM_LOGGER)
      pamor_add_skipped_test(lcm_end_to_end "lcm-logger not found (apt-get install liblcm-bin)")
    else()
      add_test(NAME lcm_end_to_end
        COMMAND sh ${PAMOR_NETNS} sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/end_to_end.sh $<TARGET_FILE:pamor> ${PAMOR_LCM_LOGGER}
                ${PROJECT_SOURCE_DIR}/weights/pamor-small ${CMAKE_CURRENT_BINARY_DIR}/end_to_end)
      set_tests_properties(lcm_end_to_end PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS lcm)
      # serve --record, then --replay of its log: the same motion byte for byte (docs/runtime.md).
      add_test(NAME lcm_record_replay
        COMMAND sh ${PAMOR_NETNS} sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/record_replay.sh $<TARGET_FILE:pamor> ${PAMOR_LCM_LOGGER}
                ${PROJECT_SOURCE_DIR}/weights/pamor-small ${CMAKE_CURRENT_BINARY_DIR}/record_replay)
      set_tests_properties(lcm_record_replay PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS lcm)
      # 10,000 hostile command messages a second against serve: the stream does not notice.
      add_executable(lcm_flood tests/lcm_flood.cpp)
      target_link_libraries(lcm_flood PRIVATE pamor::lcm)
      pamor_target_warnings(lcm_flood)
      add_test(NAME lcm_flood
        COMMAND sh ${PAMOR_NETNS} sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/flood.sh $<TARGET_FILE:pamor> $<TARGET_FILE:lcm_flood>
                ${PAMOR_LCM_LOGGER} ${PROJECT_SOURCE_DIR}/weights/pamor-small ${CMAKE_CURRENT_BINARY_DIR}/flood)
      set_tests_properties(lcm_flood PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS lcm)
      # The wall clock stepped an hour forward and back under serve: the stream does not notice.
      add_test(NAME lcm_clock_jump
        COMMAND sh ${PAMOR_NETNS} sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/clock_jump.sh $<TARGET_FILE:pamor> ${PAMOR_LCM_LOGGER}
                ${PROJECT_SOURCE_DIR}/weights/pamor-small ${CMAKE_CURRENT_BINARY_DIR}/clock_jump)
      set_tests_properties(lcm_clock_jump PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS lcm)
    endif()
  endif()
endif()
