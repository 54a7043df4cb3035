// The quality report of one retargeted clip: the metrics, the stated thresholds a good retarget
// meets (docs/retargeting.md), pass/fail per check, and its JSON form.
#pragma once

#include <string>
#include <vector>

#include "pamor/io/json.hpp"

namespace pamor::retarget {

struct QualityMetrics {
  std::size_t frames_in = 0, frames_out = 0;
  double fps_in = 0, fps_out = 0;
  double scale = 0;                       ///< human -> G1 overall scale (leg-length ratio)
  double keypoint_error_mean = 0, keypoint_error_max = 0;    ///< m, robot keypoint vs scaled human target
  double contact_fraction = 0;            ///< fraction of (frame, foot) samples in contact
  double foot_slide_mean = 0, foot_slide_max = 0;            ///< m/s, ankle horizontal speed in contact
  double penetration_max = 0;             ///< m, deepest sole point below z = 0 (any frame)
  double contact_float_mean = 0, contact_float_max = 0;      ///< m, lowest sole point of a contact foot above z = 0
  std::size_t joint_limit_hits = 0;       ///< (frame, joint) samples at a limit
  double joint_limit_frame_fraction = 0;  ///< frames with any joint at a limit
  double jitter_mean = 0, jitter_max = 0; ///< rad/s^2, |joint acceleration| at the output rate
  double jitter_ratio = 0;                ///< sum |keypoint accel| of the robot / of the targets (1 = none added)
  double solve_cost_mean = 0;             ///< mean final IK cost per frame (diagnostic)
};

/// The checks and their thresholds; a clip passes when every metric is at or below its limit.
struct QualityThresholds {
  double keypoint_error_mean = 0.05;   // m
  double keypoint_error_max = 0.20;    // m
  double foot_slide_mean = 0.05;       // m/s
  double foot_slide_max = 0.40;        // m/s
  double penetration_max = 0.005;      // m
  double contact_float_max = 0.04;     // m: a contact allows the ankle 0.04 m above its lowest
  double joint_limit_frame_fraction = 0.50;
  double jitter_ratio = 1.5;           // robot keypoint acceleration / target keypoint acceleration
};

struct QualityCheck {
  const char* name;
  double value, limit;
  bool pass() const { return value <= limit; }
};

inline std::vector<QualityCheck> quality_checks(const QualityMetrics& m, const QualityThresholds& t = {}) {
  return {{"keypoint_error_mean", m.keypoint_error_mean, t.keypoint_error_mean},
          {"keypoint_error_max", m.keypoint_error_max, t.keypoint_error_max},
          {"foot_slide_mean", m.foot_slide_mean, t.foot_slide_mean},
          {"foot_slide_max", m.foot_slide_max, t.foot_slide_max},
          {"penetration_max", m.penetration_max, t.penetration_max},
          {"contact_float_max", m.contact_float_max, t.contact_float_max},
          {"joint_limit_frame_fraction", m.joint_limit_frame_fraction, t.joint_limit_frame_fraction},
          {"jitter_ratio", m.jitter_ratio, t.jitter_ratio}};
}

inline bool quality_pass(const QualityMetrics& m, const QualityThresholds& t = {}) {
  for (const QualityCheck& c : quality_checks(m, t))
    if (!c.pass()) return false;
  return true;
}

/// {"source":..., "frames_in":..., ..., "thresholds":{...}, "pass":bool, "failed":[names]}
inline json::Value quality_to_json(const QualityMetrics& m, const std::string& source, const QualityThresholds& t = {}) {
  using json::Value;
  auto num = [](double x) { return Value::from_number(x); };
  Value::Object o{{"source", Value::from_string(source)},
                  {"frames_in", num(double(m.frames_in))},
                  {"frames_out", num(double(m.frames_out))},
                  {"fps_in", num(m.fps_in)},
                  {"fps_out", num(m.fps_out)},
                  {"scale", num(m.scale)},
                  {"keypoint_error_mean_m", num(m.keypoint_error_mean)},
                  {"keypoint_error_max_m", num(m.keypoint_error_max)},
                  {"contact_fraction", num(m.contact_fraction)},
                  {"foot_slide_mean_mps", num(m.foot_slide_mean)},
                  {"foot_slide_max_mps", num(m.foot_slide_max)},
                  {"penetration_max_m", num(m.penetration_max)},
                  {"contact_float_mean_m", num(m.contact_float_mean)},
                  {"contact_float_max_m", num(m.contact_float_max)},
                  {"joint_limit_hits", num(double(m.joint_limit_hits))},
                  {"joint_limit_frame_fraction", num(m.joint_limit_frame_fraction)},
                  {"jitter_mean_radps2", num(m.jitter_mean)},
                  {"jitter_max_radps2", num(m.jitter_max)},
                  {"jitter_ratio", num(m.jitter_ratio)},
                  {"solve_cost_mean", num(m.solve_cost_mean)}};
  Value::Object limits;
  Value::Array failed;
  for (const QualityCheck& c : quality_checks(m, t)) {
    limits.emplace_back(c.name, num(c.limit));
    if (!c.pass()) failed.push_back(Value::from_string(c.name));
  }
  o.emplace_back("thresholds", Value::from_object(std::move(limits)));
  o.emplace_back("pass", Value::from_bool(failed.empty()));
  o.emplace_back("failed", Value::from_array(std::move(failed)));
  return Value::from_object(std::move(o));
}

}  // namespace pamor::retarget
