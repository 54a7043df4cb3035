# pamor::dds: the G1's low-level DDS interface (Unitree's unitree_hg LowCmd_ / LowState_ on
# rt/lowcmd, rt/arm_sdk, rt/lowstate) over CycloneDDS's C API. Needs cyclonedds-dev and
# cyclonedds-tools (Debian 12: 0.10.2, the version unitree_sdk2 uses). The message types are
# idl/unitree_hg.idl, turned into C by idlc at build time (never committed).
find_package(CycloneDDS QUIET)
find_program(PAMOR_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT PAMOR_IDLC)
  pamor_skip_plugin(dds "CycloneDDS or idlc not found (apt-get install cyclonedds-dev cyclonedds-tools)")
  return()
endif()

# idlc writes C (compound literals, not C++): C is enabled for this folder's targets only.
enable_language(C)

# Generated into generated/pamor/dds/ so that it is included as "pamor/dds/unitree_hg.h", here and
# when installed. The types are explicitly 'final', the extensibility Unitree's types have (idlc's
# default too; naming it silences idlc's warning and keeps the type information identical).
set(_idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/unitree_hg.idl)
set(_gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_gen_dir ${_gen_root}/pamor/dds)
set(PAMOR_DDS_TYPES_C ${_gen_dir}/unitree_hg.c)
set(PAMOR_DDS_TYPES_H ${_gen_dir}/unitree_hg.h)
add_custom_command(
  OUTPUT ${PAMOR_DDS_TYPES_C} ${PAMOR_DDS_TYPES_H}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}
  COMMAND ${PAMOR_IDLC} -x final -o ${_gen_dir} ${_idl}
  DEPENDS ${_idl}
  COMMENT "idlc unitree_hg.idl"
  VERBATIM)
add_custom_target(pamor_dds_types DEPENDS ${PAMOR_DDS_TYPES_C} ${PAMOR_DDS_TYPES_H})
# Generated code is idlc's, not ours: none of the project's warnings (or -Werror) apply to it.
set_source_files_properties(${PAMOR_DDS_TYPES_C} PROPERTIES COMPILE_OPTIONS -w)

pamor_add_plugin(dds
  SOURCES src/messages.cpp src/channel.cpp src/g1_link.cpp ${PAMOR_DDS_TYPES_C} ${PAMOR_DDS_TYPES_H}
  DEPENDS CycloneDDS::ddsc
  PACKAGE_DEPENDENCIES ${CMAKE_CURRENT_SOURCE_DIR}/pamor_ddsDependencies.cmake
  TESTS tests/test_crc.cpp tests/test_messages.cpp)
add_dependencies(pamor_dds pamor_dds_types)
target_include_directories(pamor_dds SYSTEM PUBLIC $<BUILD_INTERFACE:${_gen_root}>)
install(FILES ${PAMOR_DDS_TYPES_H} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pamor/dds)
install(FILES ${_idl} DESTINATION ${CMAKE_INSTALL_DATADIR}/pamor/dds)

if(PAMOR_BUILD_TESTS)
  # Every test that opens a DDS domain runs through ${PAMOR_NETNS} (scripts/netns.sh): a private
  # network namespace with only lo, so nothing reaches a real network or meets other DDS programs
  # (exit 77: skipped).

  # A fake ideal G1 in plain C: idlc's types and libddsc only, its own CRC, no pamor code, so that
  # it checks the library against an independent peer (tests/g1_peer.c has the usage).
  add_executable(pamor_dds_g1_peer tests/g1_peer.c ${PAMOR_DDS_TYPES_C})
  set_target_properties(pamor_dds_g1_peer PROPERTIES OUTPUT_NAME g1_peer C_STANDARD 11 C_STANDARD_REQUIRED ON)
  add_dependencies(pamor_dds_g1_peer pamor_dds_types)
  target_include_directories(pamor_dds_g1_peer SYSTEM PRIVATE ${_gen_dir})
  target_link_libraries(pamor_dds_g1_peer PRIVATE CycloneDDS::ddsc m)
  pamor_target_warnings(pamor_dds_g1_peer)

  # A GoogleTest binary that talks to g1_peer, as one ctest test inside the namespace
  # (gtest_discover_tests would run each case outside it); its files go to <build>/<subdir>.
  function(pamor_dds_netns_test name source subdir)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE pamor::dds GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE PAMOR_DDS_G1_PEER="$<TARGET_FILE:pamor_dds_g1_peer>")
    add_dependencies(${name} pamor_dds_g1_peer)
    pamor_target_warnings(${name})
    add_test(NAME ${name} COMMAND sh ${PAMOR_NETNS} $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS dds
      ENVIRONMENT "PAMOR_DDS_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/${subdir}")
  endfunction()
  pamor_dds_netns_test(test_dds_channel tests/test_channel.cpp test_channel)
  # The bridge's link with hostile frames, against g1_peer on the wire.
  pamor_dds_netns_test(test_dds_g1_link tests/test_g1_link.cpp test_g1_link)

  # `pamor g1` end to end against g1_peer and `pamor sim` (tests/g1_end_to_end.sh has the
  # scenarios; sim needs the MuJoCo plugin). One at a time: each holds a 50 or 500 Hz loop.
  if(PAMOR_BUILD_TOOLS)
    set(_scenarios arm_sdk_signal refuse_lowcmd lowcmd_stale lowcmd_bad_crc arm_sdk_stall dry_run)
    if(TARGET pamor_mujoco)
      list(APPEND _scenarios sim)
    endif()
    foreach(scenario IN LISTS _scenarios)
      add_test(NAME g1_${scenario}
        COMMAND sh ${PAMOR_NETNS} sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/g1_end_to_end.sh ${scenario} $<TARGET_FILE:pamor>
                $<TARGET_FILE:pamor_dds_g1_peer> ${PROJECT_SOURCE_DIR}/weights/pamor-small
                ${PROJECT_SOURCE_DIR}/assets/g1/urdf/g1_29dof_rev_1_0.urdf ${CMAKE_CURRENT_BINARY_DIR}/g1_end_to_end)
      set_tests_properties(g1_${scenario} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS dds RESOURCE_LOCK pamor_g1_loop
        ENVIRONMENT "PAMOR_HAVE_LCM=$<BOOL:$<TARGET_EXISTS:pamor_lcm>>;PAMOR_HAVE_RENDER=$<BOOL:$<TARGET_EXISTS:pamor_mujoco_render>>")
    endforeach()
  endif()
endif()
