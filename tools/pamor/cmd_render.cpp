// pamor render: an offscreen contact sheet of a clip, optionally beside a keypoint stick figure.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "mujoco_assets.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/mujoco/offscreen_renderer.hpp"

namespace pamor::cli {
namespace {

int int_option(const Args& a, const char* name, int def, int lo, int hi) {
  if (!a.has(name)) return def;
  const std::string s = a.str(name);
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < lo || v > hi)
    throw UsageError(std::string(name) + " must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     ", got '" + s + "'");
  return static_cast<int>(v);
}

std::vector<std::string> split_list(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t at = s.find(sep, from);
    out.push_back(s.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) break;
    from = at + 1;
  }
  for (const std::string& x : out)
    if (x.empty() && sep == ',') throw UsageError("--in has an empty file name in '" + s + "'");
  return out;
}

}  // namespace

int cmd_render(int argc, char** argv) {
  const Args args(argc, argv,
                  {"--in", "--fps", "--out", "--frames", "--cols", "--size", "--camera", "--overlay", "--overlay-offset",
                   "--title", "--model"},
                  {});
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const std::string in = args.str("--in"), out = args.str("--out");
  const double fps = args.number("--fps", true);
  if (out.empty()) throw UsageError("--out needs a file name");
  const int n = int_option(args, "--frames", 8, 1, 256);
  const int cols = int_option(args, "--cols", std::min(n, 4), 1, 256);
  int tile_w = 320, tile_h = 400;
  if (args.has("--size")) {
    const std::vector<double> wh = args.numbers("--size", 'x', 2);
    if (wh[0] != std::floor(wh[0]) || wh[1] != std::floor(wh[1]) || wh[0] < 16 || wh[1] < 16 || wh[0] > 4096 || wh[1] > 4096)
      throw UsageError("--size must be WxH with whole numbers from 16 to 4096, got '" + args.str("--size") + "'");
    tile_w = static_cast<int>(wh[0]);
    tile_h = static_cast<int>(wh[1]);
  }
  if (static_cast<long>(tile_w) * std::min(n, cols) > 16384 || static_cast<long>(tile_h) * ((n + cols - 1) / cols) > 16384)
    throw UsageError("the sheet would be larger than 16384 pixels a side");
  mujoco::CameraView view;
  if (args.has("--camera")) {
    const std::vector<double> c = args.numbers("--camera", ',', 3);
    if (!(c[2] > 0)) throw UsageError("--camera distance must be positive");
    view.azimuth = c[0];
    view.elevation = c[1];
    view.distance = c[2];
  }
  std::array<double, 3> offset{0.0, 1.0, 0.0};
  if (args.has("--overlay-offset")) {
    const std::vector<double> o = args.numbers("--overlay-offset", ',', 3);
    offset = {o[0], o[1], o[2]};
  }

  // --in A.csv,B.csv,...: one row of --frames tiles per clip, --title "A|B|..." one title per row.
  const std::vector<std::string> inputs = split_list(in, ',');
  std::vector<std::string> titles;
  if (args.has("--title")) titles = inputs.size() > 1 ? split_list(args.str("--title"), '|') : std::vector<std::string>{args.str("--title")};
  if (inputs.empty()) throw UsageError("--in needs a file name");
  if (inputs.size() > 1 && args.has("--cols") && cols != n)
    throw UsageError("with several --in clips every clip is one row: --cols must equal --frames or be left out");
  if (inputs.size() > 1 && args.has("--overlay")) throw UsageError("--overlay takes one --in clip");
  if (titles.size() > 1 && titles.size() != inputs.size())
    throw UsageError("--title has " + std::to_string(titles.size()) + " '|'-separated titles for " +
                     std::to_string(inputs.size()) + " clips");
  const int sheet_cols = inputs.size() > 1 ? n : cols;
  if (static_cast<long>(tile_h) * static_cast<long>(inputs.size()) * ((n + sheet_cols - 1) / sheet_cols) > 16384)
    throw UsageError("the sheet would be larger than 16384 pixels a side");

  // All input is read and checked before the GL context exists or anything is written.
  std::vector<Motion> clips;
  for (const std::string& path : inputs) {
    clips.push_back(read_motion_csv(path, fps));
    const Motion& m = clips.back();
    if (m.frames.empty()) throw Error(path + ": no frames");
    if (static_cast<std::size_t>(n) > m.frames.size())
      throw Error(path + ": has " + std::to_string(m.frames.size()) + " frames, fewer than --frames " + std::to_string(n));
  }
  NumericTable overlay;
  if (args.has("--overlay")) {
    const std::string k = args.str("--overlay");
    overlay = read_numeric_csv(k, 3 * kNumKeypoints, CsvHeader::kRequired);
    if (overlay.rows() != clips[0].frames.size())
      throw Error(k + ": has " + std::to_string(overlay.rows()) + " keypoint rows, the clip " + in + " has " +
                  std::to_string(clips[0].frames.size()) + " frames");
  }

  mujoco::OffscreenRenderer renderer(args.has("--model") ? args.str("--model") : default_g1_scene(), tile_w, tile_h);
  std::vector<mujoco::Image> tiles;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const Motion& m = clips[c];
    const std::string title = titles.empty() ? "" : titles.size() == 1 ? (c == 0 ? titles[0] : "") : titles[c];
    for (int i = 0; i < n; ++i) {
      // Evenly spaced from the first frame to the last.
      const std::size_t f = n == 1 ? 0
                                   : static_cast<std::size_t>(std::lround(static_cast<double>(i) *
                                                                          static_cast<double>(m.frames.size() - 1) / (n - 1)));
      const Pose& p = m.frames[f];
      // The camera tracks the pelvis (a little below it, to frame the whole body), and the point
      // between robot and stick figure when there is one.
      view.lookat = {p.root_pos.x(), p.root_pos.y(), p.root_pos.z() - 0.15};
      mujoco::StickFigure fig;
      if (overlay.rows()) {
        for (std::size_t k = 0; k < fig.points.size(); ++k) fig.points[k] = overlay.row(f)[k];
        fig.offset = offset;
        for (std::size_t k = 0; k < 3; ++k) view.lookat[k] += 0.5 * offset[k];
      }
      char label[64];
      std::snprintf(label, sizeof label, "t = %.2f s (frame %zu)", static_cast<double>(f) / fps, f);
      tiles.push_back(renderer.render(p, view, overlay.rows() ? &fig : nullptr, label, i == 0 ? title : ""));
    }
  }
  const int rows = static_cast<int>(inputs.size()) * ((n + sheet_cols - 1) / sheet_cols);
  mujoco::write_png(out, mujoco::tile_images(tiles, sheet_cols));
  std::printf("%s: %d frames of %s in a %dx%d sheet (%s)\n", out.c_str(), n * static_cast<int>(inputs.size()), in.c_str(),
              tile_w * std::min(n, sheet_cols), tile_h * rows, mujoco::OffscreenRenderer::backend());
  return 0;
}

}  // namespace pamor::cli
