# The `pamor` command-line program: one file per command; the model commands are instantiated once
# per preset in pamor/preset_<name>.cpp (pamor/model_commands.hpp), against the Generator compiled
# once per preset in src/ (below).
add_executable(pamor
  pamor/main.cpp
  pamor/cmd_fk.cpp
  pamor/cmd_features.cpp
  pamor/cmd_label.cpp
  pamor/cmd_resample.cpp
  pamor/cmd_generate.cpp
  pamor/cmd_info.cpp
  pamor/preset_small.cpp
  pamor/preset_paper.cpp
  pamor/preset_tiny.cpp
  pamor/cmd_bench.cpp
  pamor/cmd_quantize.cpp
  pamor/cmd_retarget.cpp)
target_link_libraries(pamor PRIVATE pamor::core)
# The Generator of each preset is compiled once, in src/generator_preset_<name>.cpp: linked from
# pamor::generator_presets, or (PAMOR_BUILD_PRESETS=OFF) compiled into the tool itself; the
# preset_<name>.cpp files above declare them extern (pamor/generator_presets.hpp).
if(TARGET pamor_generator_presets)
  target_link_libraries(pamor PRIVATE pamor::generator_presets)
else()
  target_sources(pamor PRIVATE ${PROJECT_SOURCE_DIR}/src/generator_preset_small.cpp
    ${PROJECT_SOURCE_DIR}/src/generator_preset_paper.cpp ${PROJECT_SOURCE_DIR}/src/generator_preset_tiny.cpp)
endif()
# check/render need the MuJoCo plugin (render also its GL back end); without it they say so.
if(TARGET pamor_mujoco)
  target_sources(pamor PRIVATE pamor/cmd_check.cpp)
  target_link_libraries(pamor PRIVATE pamor::mujoco)
  target_compile_definitions(pamor PRIVATE PAMOR_HAVE_MUJOCO=1)
endif()
if(TARGET pamor_mujoco_render)
  target_sources(pamor PRIVATE pamor/cmd_render.cpp)
  target_link_libraries(pamor PRIVATE pamor::mujoco_render)
  target_compile_definitions(pamor PRIVATE PAMOR_HAVE_MUJOCO_RENDER=1)
endif()
target_sources(pamor PRIVATE pamor/cmd_mujoco_missing.cpp)
pamor_target_warnings(pamor)
target_compile_definitions(pamor PRIVATE PAMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pamor_target_simd(pamor)
install(TARGETS pamor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
pamor_install_requires_built(pamor)
