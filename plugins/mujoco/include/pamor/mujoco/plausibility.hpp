// Physical plausibility of a G1 motion by kinematic replay in MuJoCo: each frame's pose is set,
// MuJoCo's kinematics and collision detection run, and the frame is measured against thresholds
// (root height, trunk lean, floor and self penetration, URDF joint limits, non-finite values).
// Nothing is simulated: the filter says whether the poses are ones the robot's body can take,
// not whether a controller could track them.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pamor/mujoco/kinematic_model.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor::mujoco {

/// Defaults and their reasons are in docs/mujoco.md.
struct PlausibilityThresholds {
  double min_root_height = 0.40;  ///< m, pelvis z; the G1 stands at 0.79, a deep squat is ~0.45
  double max_lean_deg = 60.0;     ///< pelvis and torso z axes from vertical
  double ground_tol = 0.02;       ///< m of robot-floor penetration allowed (foot contacts dip ~5 mm)
  double self_tol = 0.01;         ///< m of robot-robot penetration allowed (convex hulls overlap a little)
  double limit_tol = 0.02;        ///< rad a joint may pass its URDF limit
};

/// The checks, in report order.
enum class Check : int { kFinite, kRootHeight, kLean, kGround, kSelf, kJointLimit };
inline constexpr std::size_t kNumChecks = 6;

/// "finite", "root_height", "lean", "ground_penetration", "self_penetration", "joint_limit".
const char* check_name(Check c);
/// The unit of a check's worst value ("frames", "m", "deg", "rad").
const char* check_unit(Check c);

/// One frame's measurements. Depths and excesses are >= 0 (0: none).
struct FrameMeasures {
  bool finite = true;          ///< every number of the pose is finite (the rest is only set if so)
  double root_height = 0.0;    ///< m
  double lean_deg = 0.0;       ///< the larger of the pelvis and torso tilt
  std::string lean_body;
  double ground_depth = 0.0;   ///< deepest robot-floor penetration, m
  std::string ground_geom;     ///< the robot body in that contact
  double self_depth = 0.0;     ///< deepest robot-robot penetration, m
  std::string self_pair;       ///< "body1/body2"
  double limit_excess = 0.0;   ///< largest distance of a joint beyond its URDF range, rad
  std::string limit_joint;
};

/// A check over a whole clip.
struct CheckOutcome {
  bool failed = false;
  double worst = 0.0;        ///< min root height; max lean, depth, excess; for kFinite the count of bad frames
  long frame = -1;           ///< frame (0-based) of the worst value; -1 if no frame counts
  std::string where;         ///< body, body pair or joint of the worst value
  std::size_t frames_failed = 0;
  double threshold = 0.0;
};

struct PlausibilityReport {
  bool pass = true;
  std::size_t frames = 0;
  std::array<CheckOutcome, kNumChecks> checks{};
  const CheckOutcome& operator[](Check c) const { return checks[static_cast<std::size_t>(c)]; }
  /// One line per failed check: "<name>: <worst> <unit> at frame F (<where>), limit <threshold>".
  std::vector<std::string> reasons(double fps) const;
};

/// Folds frame measures into a clip's report.
class ReportBuilder {
 public:
  explicit ReportBuilder(const PlausibilityThresholds& t);
  void add(const FrameMeasures& m);
  PlausibilityReport finish() const;

 private:
  PlausibilityThresholds t_;
  PlausibilityReport r_;
};

class PlausibilityFilter {
 public:
  /// Loads the scene (robot plus floor; assets/g1/mjcf/scene.xml) once; throws pamor::Error.
  explicit PlausibilityFilter(const std::string& scene_xml);

  // measure() and evaluate() are inline so that Eigen types stay on the caller's side (see
  // KinematicModel::set_pose); the library sees plain doubles.
  FrameMeasures measure(const Pose& pose) {
    const double root[3] = {pose.root_pos.x(), pose.root_pos.y(), pose.root_pos.z()};
    const double quat_wxyz[4] = {pose.root_rot.w(), pose.root_rot.x(), pose.root_rot.y(), pose.root_rot.z()};
    return measure(root, quat_wxyz, pose.q.data());
  }
  /// Root position, quaternion (w first; normalised here), 29 joint angles.
  FrameMeasures measure(const double root[3], const double quat_wxyz[4], const double* q);

  PlausibilityReport evaluate(const Motion& motion, const PlausibilityThresholds& t = {}) {
    ReportBuilder b(t);
    for (const Pose& p : motion.frames) b.add(measure(p));
    return b.finish();
  }

  const KinematicModel& model() const { return model_; }

 private:
  KinematicModel model_;
  std::vector<int> geom_robot_;  // per geom: 1 if it belongs to the robot, 0 environment
  int pelvis_id_ = -1, torso_id_ = -1;
};

}  // namespace pamor::mujoco
