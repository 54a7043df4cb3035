#include "pamor/mujoco/offscreen_renderer.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>

#if defined(PAMOR_GL_EGL)
#include <EGL/egl.h>
#include <EGL/eglext.h>
#elif defined(PAMOR_GL_OSMESA)
#include <GL/osmesa.h>
#else
#error "offscreen_renderer.cpp needs PAMOR_GL_EGL or PAMOR_GL_OSMESA"
#endif

#include "pamor/mujoco/kinematic_model.hpp"
#include "pamor/util/error.hpp"

namespace pamor::mujoco {
namespace {

#if defined(PAMOR_GL_EGL)
// A surfaceless EGL context on Mesa (llvmpipe without a GPU): MuJoCo draws into its own
// framebuffer object, so no window or pbuffer surface is needed.
struct GlContext {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GlContext(int, int) {
    const auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display) display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
      throw Error("EGL: no display (install libegl-mesa0 and libgl1-mesa-dri)");
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                              EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &n) || n < 1) fail("EGL: no RGBA8/depth-24 OpenGL config");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("EGL: cannot bind the OpenGL API");
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT) fail("EGL: cannot create an OpenGL context");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) fail("EGL: cannot make the context current");
  }
  [[noreturn]] void fail(const char* what) {
    release();
    throw Error(what);
  }
  void release() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
    display = EGL_NO_DISPLAY;
  }
  ~GlContext() { release(); }
};
#else
// OSMesa renders into a client buffer; MuJoCo still draws into its own framebuffer object.
struct GlContext {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
  GlContext(int w, int h) : buffer(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4) {
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!context) throw Error("OSMesa: cannot create a context");
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      OSMesaDestroyContext(context);
      throw Error("OSMesa: cannot make the context current");
    }
  }
  ~GlContext() { OSMesaDestroyContext(context); }
};
#endif

// Keypoint pairs joined by a capsule (docs/design.md §3 order).
constexpr int kBones[13][2] = {{0, 1},  {0, 2},  {0, 3},  {2, 4},  {3, 5},   {4, 6},  {5, 7},
                               {1, 8},  {1, 9},  {8, 10}, {9, 11}, {10, 12}, {11, 13}};

}  // namespace

struct OffscreenRenderer::Impl {
  KinematicModel model;
  GlContext gl;
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  Impl(const std::string& scene_xml, int w, int h) : model(scene_xml), gl(w, h) {
    // The offscreen buffer's size comes from the model and must be set before the context.
    mjModel* m = const_cast<mjModel*>(model.model());
    m->vis.global.offwidth = w;
    m->vis.global.offheight = h;
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    mjv_makeScene(m, &scene, 2000);
    mjr_makeContext(m, &context, mjFONTSCALE_150);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    if (context.currentBuffer != mjFB_OFFSCREEN) {
      mjr_freeContext(&context);
      mjv_freeScene(&scene);
      throw Error("MuJoCo: no offscreen framebuffer in this GL context");
    }
  }
  ~Impl() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
};

OffscreenRenderer::OffscreenRenderer(const std::string& scene_xml, int width, int height)
    : width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw Error("render size must be 16..8192 pixels a side, got " + std::to_string(width) + "x" + std::to_string(height));
  impl_ = std::make_unique<Impl>(scene_xml, width, height);
}

OffscreenRenderer::~OffscreenRenderer() = default;

const char* OffscreenRenderer::backend() {
#if defined(PAMOR_GL_EGL)
  return "egl";
#else
  return "osmesa";
#endif
}

Image OffscreenRenderer::render(const double root[3], const double quat_wxyz[4], const double* q, const CameraView& cam,
                                const StickFigure* figure, const std::string& top_left, const std::string& bottom_left) {
  Impl& s = *impl_;
  double norm = 0;
  for (int k = 0; k < 4; ++k) norm += quat_wxyz[k] * quat_wxyz[k];
  norm = std::sqrt(norm);
  if (!(norm > 1e-9) || !std::isfinite(norm)) throw Error("render: the root quaternion is zero or not finite");
  const double unit[4] = {quat_wxyz[0] / norm, quat_wxyz[1] / norm, quat_wxyz[2] / norm, quat_wxyz[3] / norm};
  s.model.set_pose(root, unit, q);
  const mjModel* m = s.model.model();
  mjData* d = s.model.data();

  s.camera.type = mjCAMERA_FREE;
  s.camera.azimuth = cam.azimuth;
  s.camera.elevation = cam.elevation;
  s.camera.distance = cam.distance;
  for (int k = 0; k < 3; ++k) s.camera.lookat[k] = cam.lookat[static_cast<std::size_t>(k)];
  mjv_updateScene(m, d, &s.option, nullptr, &s.camera, mjCAT_ALL, &s.scene);

  if (figure) {
    const auto point = [&](int i, int k) {
      return figure->points[static_cast<std::size_t>(3 * i + k)] + figure->offset[static_cast<std::size_t>(k)];
    };
    const mjtNum eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int i = 0; i < 14 && s.scene.ngeom < s.scene.maxgeom; ++i) {
      const mjtNum size[3] = {0.035, 0.035, 0.035};
      const mjtNum pos[3] = {point(i, 0), point(i, 1), point(i, 2)};
      mjv_initGeom(&s.scene.geoms[s.scene.ngeom++], mjGEOM_SPHERE, size, pos, eye, figure->rgba.data());
    }
    for (const auto& b : kBones) {
      if (s.scene.ngeom >= s.scene.maxgeom) break;
      mjvGeom* g = &s.scene.geoms[s.scene.ngeom++];
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, figure->rgba.data());
      mjv_makeConnector(g, mjGEOM_CAPSULE, 0.018, point(b[0], 0), point(b[0], 1), point(b[0], 2), point(b[1], 0),
                        point(b[1], 1), point(b[1], 2));
    }
  }

  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &s.scene, &s.context);
  if (!top_left.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, top_left.c_str(), nullptr, &s.context);
  if (!bottom_left.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, bottom_left.c_str(), nullptr, &s.context);

  Image upside_down(width_, height_);
  mjr_readPixels(upside_down.rgb.data(), nullptr, viewport, &s.context);
  Image img(width_, height_);  // OpenGL's first row is the bottom one
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) std::memcpy(img.pixel(0, y), upside_down.pixel(0, height_ - 1 - y), row);
  return img;
}

}  // namespace pamor::mujoco
