# The GL context for MuJoCo's offscreen renderer, without a display: EGL on Mesa's surfaceless
# platform (preferred) or OSMesa. PAMOR_MUJOCO_GL = auto | egl | osmesa picks; on success this
# defines the imported target pamor_deps::offscreen_gl and sets PAMOR_OFFSCREEN_GL to egl or
# osmesa (empty when nothing usable was found). The installed package config runs it again with
# the back end the package was built with.
if(NOT DEFINED _pamor_gl_want)  # the package config sets it to the back end it was built with
  set(PAMOR_MUJOCO_GL "auto" CACHE STRING "Offscreen GL for the MuJoCo renderer: auto, egl or osmesa")
  set(_pamor_gl_want "${PAMOR_MUJOCO_GL}")
endif()
set(PAMOR_OFFSCREEN_GL "")
if(TARGET pamor_deps::offscreen_gl)
  get_target_property(PAMOR_OFFSCREEN_GL pamor_deps::offscreen_gl PAMOR_BACKEND)
  return()
endif()

if(_pamor_gl_want STREQUAL "auto" OR _pamor_gl_want STREQUAL "egl")
  # GLVND's libEGL plus libOpenGL (no GLX, no X libraries).
  find_package(OpenGL QUIET COMPONENTS EGL OpenGL)
  find_path(PAMOR_EGL_INCLUDE_DIR EGL/egl.h)
  if(TARGET OpenGL::EGL AND TARGET OpenGL::OpenGL AND PAMOR_EGL_INCLUDE_DIR)
    add_library(pamor_deps::offscreen_gl INTERFACE IMPORTED)
    set_target_properties(pamor_deps::offscreen_gl PROPERTIES
      INTERFACE_LINK_LIBRARIES "OpenGL::EGL;OpenGL::OpenGL" INTERFACE_COMPILE_DEFINITIONS PAMOR_GL_EGL=1
      PAMOR_BACKEND egl)
    set(PAMOR_OFFSCREEN_GL egl)
  endif()
endif()
if(NOT PAMOR_OFFSCREEN_GL AND (_pamor_gl_want STREQUAL "auto" OR _pamor_gl_want STREQUAL "osmesa"))
  find_path(PAMOR_OSMESA_INCLUDE_DIR GL/osmesa.h)
  find_library(PAMOR_OSMESA_LIBRARY OSMesa)
  if(PAMOR_OSMESA_INCLUDE_DIR AND PAMOR_OSMESA_LIBRARY)
    add_library(pamor_deps::offscreen_gl INTERFACE IMPORTED)
    set_target_properties(pamor_deps::offscreen_gl PROPERTIES
      INTERFACE_LINK_LIBRARIES "${PAMOR_OSMESA_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${PAMOR_OSMESA_INCLUDE_DIR}"
      INTERFACE_COMPILE_DEFINITIONS PAMOR_GL_OSMESA=1 PAMOR_BACKEND osmesa)
    set(PAMOR_OFFSCREEN_GL osmesa)
  endif()
endif()
