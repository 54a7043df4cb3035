#include "pamor/mujoco/plausibility.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pamor/util/error.hpp"

namespace pamor::mujoco {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Angle of a body's z axis from the world's up, in degrees.
double tilt_deg(const mjData* d, int body) {
  const double zz = d->xmat[9 * body + 8];
  return std::acos(std::clamp(zz, -1.0, 1.0)) * kRadToDeg;
}

std::string body_of_geom(const mjModel* m, int geom) {
  const char* n = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]);
  return n ? n : "body" + std::to_string(m->geom_bodyid[geom]);
}

std::string fmt(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

const char* check_name(Check c) {
  switch (c) {
    case Check::kFinite: return "finite";
    case Check::kRootHeight: return "root_height";
    case Check::kLean: return "lean";
    case Check::kGround: return "ground_penetration";
    case Check::kSelf: return "self_penetration";
    case Check::kJointLimit: return "joint_limit";
  }
  return "?";
}

const char* check_unit(Check c) {
  switch (c) {
    case Check::kFinite: return "frames";
    case Check::kRootHeight: case Check::kGround: case Check::kSelf: return "m";
    case Check::kLean: return "deg";
    case Check::kJointLimit: return "rad";
  }
  return "";
}

std::vector<std::string> PlausibilityReport::reasons(double fps) const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < kNumChecks; ++i) {
    const CheckOutcome& c = checks[i];
    if (!c.failed) continue;
    const Check id = static_cast<Check>(i);
    std::string s = std::string(check_name(id)) + ": ";
    if (id == Check::kFinite) {
      s += std::to_string(c.frames_failed) + " frame(s) with NaN or infinity, first at frame " + std::to_string(c.frame);
    } else {
      const int digits = id == Check::kLean ? 1 : 3;
      s += fmt(c.worst, digits) + " " + check_unit(id) + " at frame " + std::to_string(c.frame);
      if (fps > 0) s += " (t=" + fmt(static_cast<double>(c.frame) / fps, 2) + " s)";
      if (!c.where.empty()) s += ", " + c.where;
      s += std::string(id == Check::kRootHeight ? "; minimum " : "; limit ") + fmt(c.threshold, digits) + " " +
           check_unit(id) + ", " + std::to_string(c.frames_failed) + " frame(s) fail";
    }
    out.push_back(s);
  }
  return out;
}

PlausibilityFilter::PlausibilityFilter(const std::string& scene_xml) : model_(scene_xml) {
  const mjModel* m = model_.model();
  // Robot geoms hang below the free joint's body; everything on the world body (the floor) is
  // environment. Only geoms with contype/conaffinity collide: the G1 MJCF's "collision" class and
  // foot spheres, not its visual meshes.
  geom_robot_.resize(static_cast<std::size_t>(m->ngeom));
  for (int g = 0; g < m->ngeom; ++g) geom_robot_[static_cast<std::size_t>(g)] = m->body_rootid[m->geom_bodyid[g]] != 0;
  pelvis_id_ = mj_name2id(m, mjOBJ_BODY, "pelvis");
  torso_id_ = mj_name2id(m, mjOBJ_BODY, "torso_link");
  if (pelvis_id_ < 0 || torso_id_ < 0) throw Error(scene_xml + ": the model has no pelvis or torso_link body");
}

FrameMeasures PlausibilityFilter::measure(const double root[3], const double quat_wxyz[4], const double* q) {
  FrameMeasures r;
  double norm2 = 0;
  for (int k = 0; k < 4; ++k) norm2 += quat_wxyz[k] * quat_wxyz[k];
  bool finite = std::isfinite(norm2) && norm2 > 1e-12;
  for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(root[k]);
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) finite = finite && std::isfinite(q[j]);
  if (!finite) {
    r.finite = false;
    return r;  // MuJoCo is not fed non-finite poses (a zero quaternion counts as one)
  }
  const double inv = 1.0 / std::sqrt(norm2);
  const double unit[4] = {quat_wxyz[0] * inv, quat_wxyz[1] * inv, quat_wxyz[2] * inv, quat_wxyz[3] * inv};
  model_.set_pose(root, unit, q);  // writes qpos, runs mj_kinematics
  const mjModel* m = model_.model();
  mjData* d = model_.data();
  r.root_height = root[2];

  for (int b : {pelvis_id_, torso_id_}) {
    const double t = tilt_deg(d, b);
    if (t > r.lean_deg || r.lean_body.empty()) {
      r.lean_deg = t;
      r.lean_body = mj_id2name(m, mjOBJ_BODY, b);
    }
  }

  // MuJoCo already skips parent-child body pairs (filterparent) and geoms of the same body.
  mj_collision(m, d);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const double depth = -c.dist;
    if (!(depth > 0)) continue;
    const bool r1 = geom_robot_[static_cast<std::size_t>(c.geom1)], r2 = geom_robot_[static_cast<std::size_t>(c.geom2)];
    if (r1 && r2) {
      if (depth > r.self_depth) {
        r.self_depth = depth;
        r.self_pair = body_of_geom(m, c.geom1) + "/" + body_of_geom(m, c.geom2);
      }
    } else if (r1 || r2) {
      if (depth > r.ground_depth) {
        r.ground_depth = depth;
        r.ground_geom = body_of_geom(m, r1 ? c.geom1 : c.geom2);
      }
    }
  }

  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    const auto& spec = g1::kJoints[j];
    const double excess = std::max(spec.lower - q[j], q[j] - spec.upper);
    if (excess > r.limit_excess) {
      r.limit_excess = excess;
      r.limit_joint = spec.name;
    }
  }
  return r;
}

ReportBuilder::ReportBuilder(const PlausibilityThresholds& t) : t_(t) {
  r_.checks[static_cast<std::size_t>(Check::kRootHeight)].threshold = t.min_root_height;
  r_.checks[static_cast<std::size_t>(Check::kLean)].threshold = t.max_lean_deg;
  r_.checks[static_cast<std::size_t>(Check::kGround)].threshold = t.ground_tol;
  r_.checks[static_cast<std::size_t>(Check::kSelf)].threshold = t.self_tol;
  r_.checks[static_cast<std::size_t>(Check::kJointLimit)].threshold = t.limit_tol;
}

namespace {

// The worst value (the largest, or the smallest for root height) with its frame and place.
void keep_worst(CheckOutcome& c, double v, long f, const std::string& where, bool worse) {
  if (!worse && c.frame >= 0) return;
  c.worst = v;
  c.frame = f;
  c.where = where;
}

void fail_if(CheckOutcome& c, bool fails) {
  if (!fails) return;
  ++c.frames_failed;
  c.failed = true;
}

}  // namespace

void ReportBuilder::add(const FrameMeasures& fm) {
  const long f = static_cast<long>(r_.frames++);
  auto& fin = r_.checks[static_cast<std::size_t>(Check::kFinite)];
  if (!fm.finite) {
    if (fin.frame < 0) fin.frame = f;
    fail_if(fin, true);
    fin.worst = static_cast<double>(fin.frames_failed);
    return;
  }
  auto& height = r_.checks[static_cast<std::size_t>(Check::kRootHeight)];
  auto& lean = r_.checks[static_cast<std::size_t>(Check::kLean)];
  auto& ground = r_.checks[static_cast<std::size_t>(Check::kGround)];
  auto& self = r_.checks[static_cast<std::size_t>(Check::kSelf)];
  auto& limit = r_.checks[static_cast<std::size_t>(Check::kJointLimit)];
  keep_worst(height, fm.root_height, f, "pelvis", fm.root_height < height.worst);
  fail_if(height, fm.root_height < t_.min_root_height);
  keep_worst(lean, fm.lean_deg, f, fm.lean_body, fm.lean_deg > lean.worst);
  fail_if(lean, fm.lean_deg > t_.max_lean_deg);
  // Depths and excesses of 0 mean "none": they name no frame.
  if (fm.ground_depth > ground.worst) keep_worst(ground, fm.ground_depth, f, fm.ground_geom, true);
  fail_if(ground, fm.ground_depth > t_.ground_tol);
  if (fm.self_depth > self.worst) keep_worst(self, fm.self_depth, f, fm.self_pair, true);
  fail_if(self, fm.self_depth > t_.self_tol);
  if (fm.limit_excess > limit.worst) keep_worst(limit, fm.limit_excess, f, fm.limit_joint, true);
  fail_if(limit, fm.limit_excess > t_.limit_tol);
}

PlausibilityReport ReportBuilder::finish() const {
  PlausibilityReport r = r_;
  r.pass = true;
  for (const CheckOutcome& c : r.checks) r.pass = r.pass && !c.failed;
  return r;
}

}  // namespace pamor::mujoco
