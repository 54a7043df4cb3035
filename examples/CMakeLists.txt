# Minimal programs to copy as templates. Each is built and run as a test, so none can rot.
foreach(example forward_kinematics label_clip robot_loop)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE pamor::core)
  pamor_target_warnings(example_${example})
endforeach()
pamor_target_simd(example_robot_loop)  # the neural core wants the host's vector ISA (PAMOR_NATIVE)
add_test(NAME example_forward_kinematics COMMAND example_forward_kinematics)
set_tests_properties(example_forward_kinematics PROPERTIES PASS_REGULAR_EXPRESSION "left wrist")
add_test(NAME example_label_clip COMMAND example_label_clip ${PAMOR_ASSETS_DIR}/motions/g1-moves/B_HandsUp.csv 60)
set_tests_properties(example_label_clip PROPERTIES PASS_REGULAR_EXPRESSION "primitive 0 ")
add_test(NAME example_robot_loop COMMAND example_robot_loop ${PROJECT_SOURCE_DIR}/weights/pamor-small 4)
set_tests_properties(example_robot_loop PROPERTIES PASS_REGULAR_EXPRESSION "primitive 9 +arousal \\+0\\.6 .* ok"
  FAIL_REGULAR_EXPRESSION "non-finite")

# A transport of one's own: stdin commands in, printed frames out. The test scripts a valence and a
# stop, timed from when the stream starts (so a slow start, as under qemu, changes nothing), and passes when the stop ended it with the valence in effect.
add_executable(example_custom_transport custom_transport.cpp)
target_link_libraries(example_custom_transport PRIVATE pamor::core)
pamor_target_warnings(example_custom_transport)
pamor_target_simd(example_custom_transport)
# Through sh for the pipe, so the cross build's emulator (qemu) is named here; add_test adds it
# only to a COMMAND that is a target.
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " _emulator)
add_test(NAME example_custom_transport
  COMMAND sh -c "printf 'wait 1\\nvalence 0.8\\nwait 3\\nstop\\n' | ${_emulator} '$<TARGET_FILE:example_custom_transport>' '${PROJECT_SOURCE_DIR}/weights/pamor-small' 20")
if(CMAKE_CROSSCOMPILING)
  # Under emulation a primitive takes seconds (8 s under qemu on x86-64), so the stream holds most of
  # the time: checked is that it runs, takes both commands and stops, not that the valence is played.
  set(_expect "finished by stop after [0-9]+ frames: [0-9]+ primitives, [0-9]+ deadline misses, 2 commands applied, 0 rejected")
else()
  set(_expect "valence cmd \\+0\\.80 .*finished by stop after [0-9]+ frames: [0-9]+ primitives, [0-9]+ deadline misses, 2 commands applied, 0 rejected")
endif()
set_tests_properties(example_custom_transport PROPERTIES PASS_REGULAR_EXPRESSION "${_expect}" TIMEOUT 90)

# A physics-simulated G1 in-process (the mujoco plugin): joint commands in, joint state out.
if(TARGET pamor_mujoco)
  add_executable(example_simulate_in_process simulate_in_process.cpp)
  target_link_libraries(example_simulate_in_process PRIVATE pamor::mujoco)
  target_compile_definitions(example_simulate_in_process PRIVATE PAMOR_DEFAULT_SCENE="${PAMOR_ASSETS_DIR}/g1/mjcf/scene.xml")
  pamor_target_warnings(example_simulate_in_process)
  add_test(NAME example_simulate_in_process COMMAND example_simulate_in_process ${PAMOR_ASSETS_DIR}/g1/mjcf/scene.xml)
  set_tests_properties(example_simulate_in_process PROPERTIES PASS_REGULAR_EXPRESSION "tracking rms [0-9]+\\.[0-9]+ rad")
endif()
