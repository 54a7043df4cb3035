// The offscreen renderer and PNG files: exact sizes, a robot that is really drawn, a stick figure
// that appears where it was put (and on the robot's joints at zero offset), lossless PNGs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/mujoco/offscreen_renderer.hpp"

namespace {

namespace mj = pamor::mujoco;
using pamor::Pose;

constexpr int kW = 160, kH = 200;

// One GL context per process: every test shares this renderer.
mj::OffscreenRenderer& renderer() {
  static mj::OffscreenRenderer r(std::string(PAMOR_ASSETS_DIR) + "/g1/mjcf/scene.xml", kW, kH);
  return r;
}

Pose standing() {
  Pose p;
  p.root_pos = {0, 0, 0.79};
  const double bend[][2] = {{0, -0.3}, {3, 0.6}, {4, -0.3}, {6, -0.3}, {9, 0.6}, {10, -0.3}, {18, 1.2}, {25, 1.2}};
  for (const auto& b : bend) p.q[static_cast<std::size_t>(b[0])] = b[1];  // knees and elbows bent
  return p;
}

// A front view: the camera on +x looking back, so the world's +y is to the image's right.
mj::CameraView front() {
  mj::CameraView v;
  v.azimuth = 180;
  v.elevation = 0;
  v.distance = 3.0;
  v.lookat = {0, 0, 0.65};
  return v;
}

// Pixels where two images differ clearly (sum of channel differences above 30).
std::vector<bool> differ(const mj::Image& a, const mj::Image& b) {
  std::vector<bool> out(static_cast<std::size_t>(a.width * a.height));
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
      out[static_cast<std::size_t>(y * a.width + x)] = d > 30;
    }
  return out;
}

std::size_t count(const std::vector<bool>& mask) {
  std::size_t n = 0;
  for (bool b : mask) n += b;
  return n;
}

double mean_x(const std::vector<bool>& mask) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) {
      s += static_cast<double>(i % kW);
      ++n;
    }
  return n ? s / static_cast<double>(n) : -1;
}

mj::StickFigure figure_of(const Pose& p, std::array<double, 3> offset) {
  mj::StickFigure f;
  const auto k = pamor::G1Kinematics<double>().keypoints(p);
  for (std::size_t i = 0; i < k.size(); ++i)
    for (int c = 0; c < 3; ++c) f.points[3 * i + static_cast<std::size_t>(c)] = k[i][c];
  f.offset = offset;
  return f;
}

TEST(Render, RequestedSizeAndNotBlank) {
  const mj::Image img = renderer().render(standing(), front());
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  ASSERT_EQ(img.rgb.size(), std::size_t(kW * kH * 3));
  double sum = 0, sum2 = 0;
  for (std::uint8_t v : img.rgb) {
    sum += v;
    sum2 += double(v) * v;
  }
  const double n = static_cast<double>(img.rgb.size());
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_GT(variance, 100.0);
  EXPECT_TRUE(std::string(mj::OffscreenRenderer::backend()) == "egl" ||
              std::string(mj::OffscreenRenderer::backend()) == "osmesa");
}

TEST(Render, RobotPixelsDifferFromTheBackground) {
  const mj::Image robot = renderer().render(standing(), front());
  Pose away = standing();
  away.root_pos.y() = 60;  // far outside the view; the camera does not move
  const mj::Image empty = renderer().render(away, front());
  const auto mask = differ(robot, empty);
  // The G1 at 3 m covers a good part of a 160x200 view, centred on the camera's look-at point.
  EXPECT_GT(count(mask), std::size_t(kW * kH) / 20);
  EXPECT_NEAR(mean_x(mask), kW / 2.0, kW / 8.0);
  // Repeatable: the same pose renders the same pixels.
  EXPECT_EQ(count(differ(robot, renderer().render(standing(), front()))), 0u);
}

TEST(Render, StickFigureAppearsBesideTheRobot) {
  const Pose p = standing();
  const mj::Image plain = renderer().render(p, front());
  Pose away = p;
  away.root_pos.y() = 60;
  const auto robot = differ(plain, renderer().render(away, front()));
  const mj::StickFigure fig = figure_of(p, {0, 0.6, 0});
  const auto changed = differ(plain, renderer().render(p, front(), &fig));
  ASSERT_GT(count(changed), 200u);
  // 0.6 m to +y is to the right in this view: about 0.6 / 3 m / tan(fovy/2) of the half-height.
  const double px_per_m = kH / 2.0 / (3.0 * std::tan(22.5 * M_PI / 180.0));
  EXPECT_NEAR(mean_x(changed) - mean_x(robot), 0.6 * px_per_m, 0.25 * 0.6 * px_per_m);
  std::size_t left = 0;
  for (std::size_t i = 0; i < changed.size(); ++i) left += changed[i] && static_cast<double>(i % kW) < mean_x(robot);
  EXPECT_LT(left, count(changed) / 20);
}

TEST(Render, StickFigureAtZeroOffsetLiesOnTheRobotsJoints) {
  // The keypoints of the core's forward kinematics fall on MuJoCo's robot: every pixel the figure
  // changes is on (or within a few pixels of) the robot's silhouette.
  const Pose p = standing();
  const mj::Image plain = renderer().render(p, front());
  Pose away = p;
  away.root_pos.y() = 60;
  const auto robot = differ(plain, renderer().render(away, front()));
  const mj::StickFigure fig = figure_of(p, {0, 0, 0});
  const auto changed = differ(plain, renderer().render(p, front(), &fig));
  ASSERT_GT(count(changed), 50u);
  std::size_t outside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!changed[static_cast<std::size_t>(y * kW + x)]) continue;
      bool near = false;
      for (int dy = -3; dy <= 3 && !near; ++dy)
        for (int dx = -3; dx <= 3 && !near; ++dx) {
          const int xx = x + dx, yy = y + dy;
          near = xx >= 0 && yy >= 0 && xx < kW && yy < kH && robot[static_cast<std::size_t>(yy * kW + xx)];
        }
      outside += !near;
    }
  EXPECT_LT(outside, count(changed) / 50) << outside << " of " << count(changed);
}

TEST(Render, TextIsDrawn) {
  const mj::Image plain = renderer().render(standing(), front());
  const mj::Image text = renderer().render(standing(), front(), nullptr, "t = 1.00 s", "title");
  const auto changed = differ(plain, text);
  std::size_t top = 0, bottom = 0;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    if (!changed[i]) continue;
    (i / kW < kH / 4 ? top : bottom) += 1;
  }
  EXPECT_GT(top, 30u);
  EXPECT_GT(bottom, 30u);
}

TEST(Render, RejectsAZeroQuaternion) {
  Pose p = standing();
  p.root_rot = pamor::Quat<double>(0, 0, 0, 0);
  EXPECT_THROW(renderer().render(p, front()), pamor::Error);
}

// --- PNG files and sheets -------------------------------------------------------------------------

std::string temp_name(const char* stem) {
  return "/tmp/pamor_render_test_" + std::to_string(getpid()) + "_" + stem;
}

TEST(Png, RoundTripIsLossless) {
  mj::Image img(37, 23);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<std::uint8_t>((i * 7919) % 251);
  const std::string path = temp_name("rt.png");
  mj::write_png(path, img);
  EXPECT_NE(access((path + ".partial").c_str(), F_OK), 0);
  const mj::Image back = mj::read_png(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(Png, FailuresLeaveNothingBehind) {
  const mj::Image img(8, 8, 100);
  EXPECT_THROW(mj::write_png("/nonexistent-dir/x.png", img), pamor::Error);
  const std::string path = temp_name("bad.png");
  EXPECT_THROW(mj::write_png(path, mj::Image()), pamor::Error);
  EXPECT_NE(access(path.c_str(), F_OK), 0);
  EXPECT_NE(access((path + ".partial").c_str(), F_OK), 0);
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("not a png", f);
  std::fclose(f);
  EXPECT_THROW(mj::read_png(path), pamor::Error);
  std::remove(path.c_str());
}

TEST(Png, TilesInRows) {
  std::vector<mj::Image> tiles;
  for (int i = 0; i < 3; ++i) tiles.emplace_back(4, 5, static_cast<std::uint8_t>(10 * (i + 1)));
  const mj::Image sheet = mj::tile_images(tiles, 2, 255);
  ASSERT_EQ(sheet.width, 8);
  ASSERT_EQ(sheet.height, 10);
  EXPECT_EQ(sheet.pixel(0, 0)[0], 10);
  EXPECT_EQ(sheet.pixel(7, 4)[1], 20);
  EXPECT_EQ(sheet.pixel(3, 9)[2], 30);
  EXPECT_EQ(sheet.pixel(4, 5)[0], 255);  // the empty cell
  tiles.emplace_back(5, 5);
  EXPECT_THROW(mj::tile_images(tiles, 2), pamor::Error);
}

}  // namespace
