// pamor render: an offscreen contact sheet of a clip, optionally beside a keypoint stick figure.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "motion_input.hpp"
#include "mujoco_assets.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/mujoco/offscreen_renderer.hpp"

namespace pamor::cli {
namespace {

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
  namespace rd = render_defaults;
  static_assert(rd::kAzimuth == mujoco::CameraView{}.azimuth && rd::kElevation == mujoco::CameraView{}.elevation &&
                rd::kDistance == mujoco::CameraView{}.distance);
  const Args args(argc, argv, command_spec("render"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const std::string in = args.str("--in"), out = args.str("--out");
  const double fps = args.get_double("--fps", Range::positive(kMaxFps));
  if (out.empty()) throw UsageError("--out needs a file name");
  const int n = static_cast<int>(args.get_size("--frames", rd::kFrames, 1, rd::kMaxFrames));
  const int cols = static_cast<int>(args.get_size("--cols", std::min<std::size_t>(std::size_t(n), rd::kColsCap), 1, rd::kMaxCols));
  int tile_w = static_cast<int>(rd::kTileWidth), tile_h = static_cast<int>(rd::kTileHeight);
  if (args.has("--size")) {
    const std::vector<long long> wh = args.get_ints("--size", 'x', 2, rd::kMinTile, rd::kMaxTile);
    tile_w = static_cast<int>(wh[0]);
    tile_h = static_cast<int>(wh[1]);
  }
  if (static_cast<long>(tile_w) * std::min(n, cols) > rd::kMaxSheet || static_cast<long>(tile_h) * ((n + cols - 1) / cols) > rd::kMaxSheet)
    throw UsageError("the sheet would be larger than " + std::to_string(rd::kMaxSheet) + " pixels a side");
  mujoco::CameraView view;
  if (args.has("--camera")) {
    const std::vector<double> c = args.get_doubles("--camera", ',', 3, Range::any());
    if (!(c[2] > 0)) throw UsageError("--camera distance must be positive");
    view.azimuth = c[0];
    view.elevation = c[1];
    view.distance = c[2];
  }
  std::array<double, 3> offset{rd::kOffsetX, rd::kOffsetY, rd::kOffsetZ};
  if (args.has("--overlay-offset")) {
    const std::vector<double> o = args.get_doubles("--overlay-offset", ',', 3, Range::any());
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
  if (static_cast<long>(tile_h) * static_cast<long>(inputs.size()) * ((n + sheet_cols - 1) / sheet_cols) > rd::kMaxSheet)
    throw UsageError("the sheet would be larger than " + std::to_string(rd::kMaxSheet) + " pixels a side");

  // All input is read and checked before the GL context exists or anything is written.
  std::vector<Motion> clips;
  for (const std::string& path : inputs) {
    clips.push_back(read_motion_input(path, fps));
    const Motion& m = clips.back();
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
