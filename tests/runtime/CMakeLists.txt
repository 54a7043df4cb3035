# The runtime player on the shipped trained model (weights/pamor-small).
pamor_add_test(test_player test_player.cpp)
target_compile_definitions(test_player PRIVATE PAMOR_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/weights/pamor-small")
pamor_target_simd(test_player)
# The safety filter between a stream and a robot's motors, on synthetic frames and robot states.
pamor_add_test(test_safety_filter test_safety_filter.cpp)
# The safe control loop with the shipped model's player and an ideal robot double (about 15 s).
pamor_add_test(test_safe_control_loop test_safe_control_loop.cpp)
target_compile_definitions(test_safe_control_loop PRIVATE PAMOR_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/weights/pamor-small")
pamor_target_simd(test_safe_control_loop)
# The executed-affect monitor on a vendored clip, against the offline labeller.
pamor_add_test(test_affect_monitor test_affect_monitor.cpp)
target_compile_definitions(test_affect_monitor PRIVATE PAMOR_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/weights/pamor-small")
# The closed-loop affect law against synthetic plants.
pamor_add_test(test_affect_loop test_affect_loop.cpp)
# The executed-affect tap: routing of operator commands, the closed loop's commands, the reports.
pamor_add_test(test_executed_affect test_executed_affect.cpp)
# The command log of serve --record / --replay: exact round trip, cut-short logs, refusals.
pamor_add_test(test_command_log test_command_log.cpp)
# The model folder rewritten under a running player: it plays on unchanged; a reload is refused.
pamor_add_test(test_model_changed test_model_changed.cpp)
target_compile_definitions(test_model_changed PRIVATE PAMOR_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/weights/pamor-small")
target_include_directories(test_model_changed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../motion)
pamor_target_simd(test_model_changed)
