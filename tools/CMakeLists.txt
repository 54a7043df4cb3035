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
  pamor/cmd_bench.cpp
  pamor/cmd_quantize.cpp
  pamor/cmd_retarget.cpp)
target_link_libraries(pamor PRIVATE pamor::core)
# The model presets `pamor generate` and `pamor info` can run. Each costs two of the heaviest
# translation units; the sanitizer and cross builds, which never run a paper-size model, list only
# small and tiny. A model folder of a preset left out gets a clear error naming this variable.
set(PAMOR_TOOL_PRESETS "small;paper;tiny" CACHE STRING "Model presets the pamor tool can run (small, paper, tiny)")
if(NOT PAMOR_TOOL_PRESETS)
  message(FATAL_ERROR "PAMOR_TOOL_PRESETS is empty: list at least one of small, paper, tiny")
endif()
foreach(preset IN LISTS PAMOR_TOOL_PRESETS)
  if(NOT preset MATCHES "^(small|paper|tiny)$")
    message(FATAL_ERROR "PAMOR_TOOL_PRESETS: unknown preset '${preset}' (small, paper, tiny)")
  endif()
  string(TOUPPER ${preset} PRESET)
  target_sources(pamor PRIVATE pamor/preset_${preset}.cpp)
  target_compile_definitions(pamor PRIVATE PAMOR_TOOL_PRESET_${PRESET}=1)
  # The Generator of each preset is compiled once, in src/generator_preset_<name>.cpp: linked from
  # pamor::generator_presets, or (PAMOR_BUILD_PRESETS=OFF) compiled into the tool itself; the
  # preset_<name>.cpp files declare them extern (pamor/generator_presets.hpp).
  if(NOT TARGET pamor_generator_presets)
    target_sources(pamor PRIVATE ${PROJECT_SOURCE_DIR}/src/generator_preset_${preset}.cpp)
  endif()
endforeach()
string(REPLACE ";" ", " _pamor_tool_presets "${PAMOR_TOOL_PRESETS}")
target_compile_definitions(pamor PRIVATE PAMOR_TOOL_PRESETS_TEXT="${_pamor_tool_presets}")
if(TARGET pamor_generator_presets)
  target_link_libraries(pamor PRIVATE pamor::generator_presets)
endif()
# check/affect-sim/render need the MuJoCo plugin (render also its GL back end); without it they say so.
if(TARGET pamor_mujoco)
  target_sources(pamor PRIVATE pamor/cmd_check.cpp pamor/cmd_affect_sim.cpp)
  target_link_libraries(pamor PRIVATE pamor::mujoco)
  target_compile_definitions(pamor PRIVATE PAMOR_HAVE_MUJOCO=1)
endif()
if(TARGET pamor_mujoco_render)
  target_sources(pamor PRIVATE pamor/cmd_render.cpp)
  target_link_libraries(pamor PRIVATE pamor::mujoco_render)
  target_compile_definitions(pamor PRIVATE PAMOR_HAVE_MUJOCO_RENDER=1)
endif()
target_sources(pamor PRIVATE pamor/cmd_mujoco_missing.cpp)
# send/log2csv/serve need the LCM plugin; without it they say so.
if(TARGET pamor_lcm)
  target_sources(pamor PRIVATE pamor/cmd_send.cpp pamor/cmd_log2csv.cpp)
  target_link_libraries(pamor PRIVATE pamor::lcm)
  target_compile_definitions(pamor PRIVATE PAMOR_HAVE_LCM=1)
  # serve drives the runtime's Player (include/pamor/runtime/player.hpp).
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/pamor/runtime/player.hpp)
    target_sources(pamor PRIVATE pamor/cmd_serve.cpp)
    target_compile_definitions(pamor PRIVATE PAMOR_HAVE_LCM_SERVE=1)
  endif()
endif()
target_sources(pamor PRIVATE pamor/cmd_lcm_missing.cpp)
# g1 needs the DDS plugin, sim also the MuJoCo one; without them they say so.
if(TARGET pamor_dds)
  target_sources(pamor PRIVATE pamor/cmd_g1.cpp)
  target_link_libraries(pamor PRIVATE pamor::dds)
  target_compile_definitions(pamor PRIVATE PAMOR_HAVE_DDS=1)
  if(TARGET pamor_mujoco)
    target_sources(pamor PRIVATE pamor/cmd_sim.cpp)
  endif()
endif()
target_sources(pamor PRIVATE pamor/cmd_dds_missing.cpp)
pamor_target_warnings(pamor)
target_compile_definitions(pamor PRIVATE PAMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pamor_target_simd(pamor)
install(TARGETS pamor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
pamor_install_requires_built(pamor)
