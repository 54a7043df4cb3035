# Plugins (plugins/<name>/): each is one folder whose CMakeLists.txt finds its dependency and then
# calls pamor_add_plugin(), or pamor_skip_plugin() with the reason it cannot be built.
#
#   pamor_add_plugin(<name> SOURCES <sources...>
#                    [PUBLIC_HEADERS <dir>]        default: include (relative to the plugin folder)
#                    [DEPENDS <targets...>]        linked PUBLIC, besides pamor::core
#                    [PRIVATE_DEPENDS <targets...>]
#                    [PACKAGE_DEPENDENCIES <file>] run by the installed pamorConfig.cmake before
#                                                  the component's targets: finds what DEPENDS
#                                                  names; sets _pamor_comp_missing to a reason
#                                                  when it cannot
#                    [TESTS <test sources...>])    one pamor_add_test() per file, named
#                                                  test_<name>_<file stem>, linked to the plugin
#
# makes the library pamor_<name>, alias pamor::<name> (export name <name>) with the project's
# warnings; installs its headers and the library as the package component <name> (export set
# pamor_<name>Targets: find_package(pamor COMPONENTS <name>)); and records the plugin as built.
#
#   pamor_add_plugin_library(<plugin> <library> SOURCES ... [DEPENDS ...] [PRIVATE_DEPENDS ...])
#
# adds a further library of the same plugin (pamor_<library>, pamor::<library>), installed with
# the same component.
#
#   pamor_skip_plugin(<name> <reason>)
#
# prints the reason and records it for the installed package, whose find_package() names it when
# the component is asked for.
#
# What is recorded lives in global properties (PAMOR_BUILT_COMPONENTS, PAMOR_COMPONENT_WHY_<name>,
# PAMOR_INSTALLED_BINARIES), so that it reaches the top level from any folder or function without
# PARENT_SCOPE chains; pamor_enabled_plugins(<out-var>) reads the list of built plugins back.
include_guard(GLOBAL)

# Records a package component (a plugin, or the preset library) as built.
function(pamor_component_built name)
  set_property(GLOBAL APPEND PROPERTY PAMOR_BUILT_COMPONENTS ${name})
endfunction()

# Records why a package component was not built.
function(pamor_component_skipped name reason)
  set_property(GLOBAL PROPERTY PAMOR_COMPONENT_WHY_${name} "${reason}")
endfunction()

# A compiled target whose file `cmake --install` copies: checked before anything is installed.
function(pamor_install_requires_built target)
  set_property(GLOBAL APPEND PROPERTY PAMOR_INSTALLED_BINARIES ${target})
endfunction()

function(pamor_skip_plugin name reason)
  message(STATUS "pamor: plugin '${name}' skipped: ${reason}")
  pamor_component_skipped(${name} "${reason}")
  set_property(GLOBAL APPEND PROPERTY PAMOR_PLUGINS_SEEN ${name})
endfunction()

function(pamor_enabled_plugins out)
  get_property(built GLOBAL PROPERTY PAMOR_BUILT_COMPONENTS)
  get_property(plugins GLOBAL PROPERTY PAMOR_PLUGINS_SEEN)
  set(enabled "")
  foreach(c IN LISTS built)
    if(c IN_LIST plugins)
      list(APPEND enabled ${c})
    endif()
  endforeach()
  set(${out} "${enabled}" PARENT_SCOPE)
endfunction()

function(pamor_add_plugin_library plugin library)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS")
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "pamor_add_plugin_library(${plugin} ${library}): SOURCES is required")
  endif()
  set(target pamor_${library})
  add_library(${target} ${ARG_SOURCES})
  add_library(pamor::${library} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${library})
  target_link_libraries(${target} PUBLIC pamor::core ${ARG_DEPENDS})
  if(ARG_PRIVATE_DEPENDS)
    target_link_libraries(${target} PRIVATE ${ARG_PRIVATE_DEPENDS})
  endif()
  pamor_target_warnings(${target})
  install(TARGETS ${target} EXPORT pamor_${plugin}Targets)
  pamor_install_requires_built(${target})
endfunction()

function(pamor_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "PUBLIC_HEADERS;PACKAGE_DEPENDENCIES" "SOURCES;DEPENDS;PRIVATE_DEPENDS;TESTS")
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "pamor_add_plugin(${name}): SOURCES is required")
  endif()
  if(NOT ARG_PUBLIC_HEADERS)
    set(ARG_PUBLIC_HEADERS include)
  endif()
  get_filename_component(headers "${ARG_PUBLIC_HEADERS}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

  pamor_add_plugin_library(${name} ${name} SOURCES ${ARG_SOURCES} DEPENDS ${ARG_DEPENDS} PRIVATE_DEPENDS ${ARG_PRIVATE_DEPENDS})
  target_include_directories(pamor_${name} PUBLIC
    $<BUILD_INTERFACE:${headers}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

  install(DIRECTORY "${headers}/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT pamor_${name}Targets NAMESPACE pamor:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor)
  if(ARG_PACKAGE_DEPENDENCIES)
    install(FILES "${ARG_PACKAGE_DEPENDENCIES}" DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor
      RENAME pamor_${name}Dependencies.cmake)
  endif()

  pamor_component_built(${name})
  set_property(GLOBAL APPEND PROPERTY PAMOR_PLUGINS_SEEN ${name})

  if(PAMOR_BUILD_TESTS AND ARG_TESTS)
    foreach(src IN LISTS ARG_TESTS)
      get_filename_component(stem "${src}" NAME_WE)
      string(REGEX REPLACE "^test_" "" stem "${stem}")
      pamor_add_test(test_${name}_${stem} ${src} LIBRARIES pamor::${name})
    endforeach()
  endif()
endfunction()
