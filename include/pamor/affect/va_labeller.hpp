// The valence-arousal labeller (docs/design.md §5, paper eq. 4): per-frame labels in [-1, 1] from a clip's
// cues and a model's VaStats, and per-primitive labels, the mean over each primitive's 8 future frames.
//
// Primitives tile a clip as windows of 10 frames (2 history + 8 future) from frame 0 with stride 8:
// primitive k spans frames 8k .. 8k+9 and its future frames are 8k+2 .. 8k+9. Cue rows start at
// frame 2 (compute_cues()), so primitive k averages cue rows 8k .. 8k+7. A trailing partial window
// is dropped: N frames (N - 2 cue rows) give (N - 2) / 8 primitives, rounded down.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pamor/affect/cues.hpp"
#include "pamor/affect/va_stats.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor::affect {

/// History and future frames of a motion primitive, and the stride between primitives (docs/design.md §1).
inline constexpr std::size_t kHistoryFrames = 2, kFutureFrames = 8, kPrimitiveStride = 8;
static_assert(kHistoryFrames == kFirstCueFrame, "the history frames are the ones without cues");

/// Smallest q90 - q10 the rescaling divides by.
inline constexpr double kRangeFloor = 1e-8;

/// A valence and an arousal, each in [-1, 1].
struct VaLabel {
  double v = 0.0;
  double a = 0.0;
};

/// clip(2 (raw - q10) / (q90 - q10) - 1, -1, 1), with q90 - q10 floored at kRangeFloor.
inline double rescale_score(double raw, const std::array<double, 2>& q) noexcept {
  const double x = 2.0 * (raw - q[0]) / std::max(q[1] - q[0], kRangeFloor) - 1.0;
  return std::clamp(x, -1.0, 1.0);
}

/// One frame's label.
inline VaLabel label_frame(const Cues& c, const VaStats& st) noexcept {
  const RawVa raw = raw_va(c, st.mean, st.std);
  return {rescale_score(raw.v, st.q_v), rescale_score(raw.a, st.q_a)};
}

/// Every cue row's label (row i belongs to frame i + 2).
inline std::vector<VaLabel> label_frames(const std::vector<Cues>& rows, const VaStats& st) {
  std::vector<VaLabel> out;
  out.reserve(rows.size());
  for (const Cues& c : rows) out.push_back(label_frame(c, st));
  return out;
}

/// How many whole primitives a clip with `num_cue_rows` cue rows holds.
inline constexpr std::size_t num_primitives(std::size_t num_cue_rows) noexcept {
  return num_cue_rows / kPrimitiveStride;
}

/// Each primitive's label: the mean of its 8 future frames' labels (cue rows 8k .. 8k+7).
inline std::vector<VaLabel> label_primitives(const std::vector<Cues>& rows, const VaStats& st) {
  const std::vector<VaLabel> frames = label_frames(rows, st);
  std::vector<VaLabel> out(num_primitives(rows.size()));
  for (std::size_t k = 0; k < out.size(); ++k) {
    double v = 0.0, a = 0.0;
    for (std::size_t j = 0; j < kFutureFrames; ++j) {
      v += frames[k * kPrimitiveStride + j].v;
      a += frames[k * kPrimitiveStride + j].a;
    }
    out[k] = {v / double(kFutureFrames), a / double(kFutureFrames)};
  }
  return out;
}

/// A clip's primitive labels straight from its frames (at `fps`, normally 20 Hz). Throws
/// pamor::Error as compute_cues() does.
inline std::vector<VaLabel> label_clip_primitives(const std::vector<Pose>& frames, double fps, const VaStats& st,
                                                  const std::string& source = "<motion>") {
  return label_primitives(compute_cues(frames, fps, source), st);
}

}  // namespace pamor::affect
