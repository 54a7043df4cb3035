# The `pamor` command-line program: one file per command; the model commands are instantiated once
# per preset in pamor/preset_<name>.cpp (pamor/model_commands.hpp), against the Generator compiled
# once per preset in src/ (below).
#
# PAMOR_CPU_DISPATCH=ON (cmake/PamorCpuVariants.cmake) builds all of it once per CPU variant, as
# modules pamor-cli-<variant>.so, and `pamor` becomes the launcher that picks one at start-up.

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
endforeach()

# Everything the tool is made of, added to `target` (the program, or one CPU variant's module).
function(pamor_tool_sources target)
  target_sources(${target} PRIVATE
    pamor/main.cpp
    pamor/cmd_fk.cpp
    pamor/cmd_features.cpp
    pamor/cmd_label.cpp
    pamor/cmd_resample.cpp
    pamor/cmd_generate.cpp
    pamor/cmd_info.cpp
    pamor/cmd_bench.cpp
    pamor/cmd_quantize.cpp
    pamor/cmd_retarget.cpp
    pamor/cmd_study.cpp)
  target_link_libraries(${target} PRIVATE pamor::core)
  foreach(preset IN LISTS PAMOR_TOOL_PRESETS)
    string(TOUPPER ${preset} PRESET)
    target_sources(${target} PRIVATE pamor/preset_${preset}.cpp)
    target_compile_definitions(${target} PRIVATE PAMOR_TOOL_PRESET_${PRESET}=1)
    # The Generator of each preset is compiled once, in src/generator_preset_<name>.cpp: linked from
    # pamor::generator_presets, or (PAMOR_BUILD_PRESETS=OFF, and in every CPU variant, which must
    # compile it with its own flags) compiled into the tool itself; the preset_<name>.cpp files
    # declare them extern (pamor/generator_presets.hpp).
    if(PAMOR_CPU_DISPATCH OR NOT TARGET pamor_generator_presets)
      target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/generator_preset_${preset}.cpp)
    endif()
  endforeach()
  string(REPLACE ";" ", " _presets "${PAMOR_TOOL_PRESETS}")
  target_compile_definitions(${target} PRIVATE PAMOR_TOOL_PRESETS_TEXT="${_presets}")
  if(TARGET pamor_generator_presets AND NOT PAMOR_CPU_DISPATCH)
    target_link_libraries(${target} PRIVATE pamor::generator_presets)
  endif()
  # check/affect-sim/render need the MuJoCo plugin (render also its GL back end); without it they say so.
  if(TARGET pamor_mujoco)
    target_sources(${target} PRIVATE pamor/cmd_check.cpp pamor/cmd_affect_sim.cpp)
    target_link_libraries(${target} PRIVATE pamor::mujoco)
    target_compile_definitions(${target} PRIVATE PAMOR_HAVE_MUJOCO=1)
  endif()
  if(TARGET pamor_mujoco_render)
    target_sources(${target} PRIVATE pamor/cmd_render.cpp pamor/study_video.cpp)
    target_link_libraries(${target} PRIVATE pamor::mujoco_render)
    target_compile_definitions(${target} PRIVATE PAMOR_HAVE_MUJOCO_RENDER=1)
  else()
    target_sources(${target} PRIVATE pamor/study_video_missing.cpp)  # study make says why it has no videos
  endif()
  target_sources(${target} PRIVATE pamor/cmd_mujoco_missing.cpp)
  # send/log2csv/serve need the LCM plugin; without it they say so.
  if(TARGET pamor_lcm)
    target_sources(${target} PRIVATE pamor/cmd_send.cpp pamor/cmd_log2csv.cpp)
    target_link_libraries(${target} PRIVATE pamor::lcm)
    target_compile_definitions(${target} PRIVATE PAMOR_HAVE_LCM=1)
    # serve drives the runtime's Player (include/pamor/runtime/player.hpp).
    if(EXISTS ${PROJECT_SOURCE_DIR}/include/pamor/runtime/player.hpp)
      target_sources(${target} PRIVATE pamor/cmd_serve.cpp)
      target_compile_definitions(${target} PRIVATE PAMOR_HAVE_LCM_SERVE=1)
    endif()
  endif()
  target_sources(${target} PRIVATE pamor/cmd_lcm_missing.cpp)
  # serve --http (the live view) and study serve (the study page) need the web plugin.
  if(TARGET pamor_web)
    target_link_libraries(${target} PRIVATE pamor::web)
    target_compile_definitions(${target} PRIVATE PAMOR_HAVE_WEB=1)
  endif()
  # g1 needs the DDS plugin, sim also the MuJoCo one; without them they say so.
  if(TARGET pamor_dds)
    target_sources(${target} PRIVATE pamor/cmd_g1.cpp)
    target_link_libraries(${target} PRIVATE pamor::dds)
    target_compile_definitions(${target} PRIVATE PAMOR_HAVE_DDS=1)
    if(TARGET pamor_mujoco)
      target_sources(${target} PRIVATE pamor/cmd_sim.cpp)
    endif()
  endif()
  target_sources(${target} PRIVATE pamor/cmd_dds_missing.cpp)
  pamor_target_warnings(${target})
  target_compile_definitions(${target} PRIVATE PAMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(NOT PAMOR_CPU_DISPATCH)
  add_executable(pamor)
  pamor_tool_sources(pamor)
  pamor_target_simd(pamor)
  install(TARGETS pamor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  pamor_install_requires_built(pamor)
  return()
endif()

# --- PAMOR_CPU_DISPATCH: the launcher and one module per CPU variant ----------------------------
set(_module_dir ${CMAKE_INSTALL_LIBDIR}/pamor)
file(RELATIVE_PATH _module_reldir /${CMAKE_INSTALL_BINDIR} /${_module_dir})
string(REPLACE ";" "," _variant_list "${PAMOR_CPU_VARIANTS}")
add_executable(pamor pamor/launcher.cpp)
target_compile_options(pamor PRIVATE -march=x86-64)  # the launcher runs on every x86-64 CPU
target_compile_definitions(pamor PRIVATE PAMOR_CPU_VARIANT_LIST="${_variant_list}" PAMOR_MODULE_RELDIR="${_module_reldir}")
target_link_libraries(pamor PRIVATE ${CMAKE_DL_LIBS})
pamor_target_warnings(pamor)
install(TARGETS pamor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
pamor_install_requires_built(pamor)
foreach(variant IN LISTS PAMOR_CPU_VARIANTS)
  string(REPLACE "-" "_" id ${variant})
  set(module pamor_cli_${id})
  add_library(${module} MODULE)
  pamor_tool_sources(${module})
  pamor_cpu_variant_flags(${variant} flags)
  target_compile_options(${module} PRIVATE ${flags} -fvisibility=hidden -fvisibility-inlines-hidden)
  target_compile_definitions(${module} PRIVATE PAMOR_CLI_MODULE=1)
  target_link_options(${module} PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/pamor/module.map -Wl,--no-undefined)
  set_target_properties(${module} PROPERTIES PREFIX "" OUTPUT_NAME pamor-cli-${variant} SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pamor/module.map)
  add_dependencies(pamor ${module})
  install(TARGETS ${module} LIBRARY DESTINATION ${_module_dir})
  pamor_install_requires_built(${module})
endforeach()
