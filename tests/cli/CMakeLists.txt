if(TARGET pamor)
  pamor_add_test(test_cli test_cli.cpp)
  target_compile_definitions(test_cli PRIVATE PAMOR_EXE="$<TARGET_FILE:pamor>")
  target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../motion)
  add_dependencies(test_cli pamor)
endif()

# pamor check/render in builds without the MuJoCo plugin or its renderer (e.g. the sanitizer build).
if(TARGET pamor)
  pamor_add_test(test_cli_no_mujoco test_cli_no_mujoco.cpp)
  target_compile_definitions(test_cli_no_mujoco PRIVATE PAMOR_EXE="$<TARGET_FILE:pamor>"
    $<$<TARGET_EXISTS:pamor_mujoco>:PAMOR_HAVE_MUJOCO=1> $<$<TARGET_EXISTS:pamor_mujoco_render>:PAMOR_HAVE_MUJOCO_RENDER=1>)
  add_dependencies(test_cli_no_mujoco pamor)
endif()

# The user study: the stimulus plan and the scorer's arithmetic on hand-made answers, and
# `pamor study make / score` end to end.
if(TARGET pamor)
  pamor_add_test(test_study test_study.cpp)
  target_compile_definitions(test_study PRIVATE PAMOR_EXE="$<TARGET_FILE:pamor>" PAMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(test_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../motion)
  if(TARGET pamor_mujoco_render)  # the tool makes stimulus videos
    target_compile_definitions(test_study PRIVATE PAMOR_HAVE_MUJOCO_RENDER=1)
  endif()
  add_dependencies(test_study pamor)
endif()

# A full disk while writing outputs: a clear error, no truncated or partial file (a private mount
# namespace with a tiny tmpfs; skipped where one cannot be made).
if(TARGET pamor)
  add_test(NAME cli_full_disk COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:pamor>
           ${PROJECT_SOURCE_DIR}/weights/pamor-small ${PROJECT_SOURCE_DIR}/assets/motions/g1-moves/B_HandsUp.csv)
  set_tests_properties(cli_full_disk PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
