#include "pamor/mujoco/kinematic_model.hpp"

#include <mujoco/mujoco.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>
#include <fstream>
#include <sstream>

#include "pamor/util/error.hpp"

namespace pamor::mujoco {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// MuJoCo's URDF import fixes the base to the world. The G1 URDF carries its floating base only as a
// comment, so load a temporary copy that declares one (MuJoCo makes it a free joint) and points its
// mesh folder at the original's.
std::string urdf_with_floating_base(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string anchor = "<link name=\"pelvis\">";
  const auto at = text.find(anchor);
  if (at == std::string::npos) throw Error(path + ": no pelvis link");
  text.insert(at, "<link name=\"world\"/><joint name=\"floating_base_joint\" type=\"floating\">"
                  "<parent link=\"world\"/><child link=\"pelvis\"/></joint>\n");
  char resolved[PATH_MAX];
  if (!realpath(path.c_str(), resolved)) throw Error(path + ": cannot resolve path");
  std::string dir(resolved);
  dir = dir.substr(0, dir.find_last_of('/'));
  const auto m = text.find("meshdir=\"");
  if (m != std::string::npos) {
    const auto e = text.find('"', m + 9);
    text.replace(m + 9, e - (m + 9), dir + "/meshes");
  }
  char tmpl[] = "/tmp/pamor_urdf_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw Error("cannot create a temporary file in /tmp");
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  std::string tmp = std::string(tmpl) + ".urdf";  // MuJoCo picks the parser by extension
  if (!ok || std::rename(tmpl, tmp.c_str()) != 0) {
    std::remove(tmpl);
    throw Error("cannot write a temporary file in /tmp");
  }
  return tmp;
}

}  // namespace

KinematicModel::KinematicModel(const std::string& path) {
  char err[1000] = "";
  if (ends_with(path, ".urdf")) {
    const std::string tmp = urdf_with_floating_base(path);
    m_ = mj_loadXML(tmp.c_str(), nullptr, err, sizeof err);
    std::remove(tmp.c_str());
  } else {
    m_ = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  }
  if (!m_) throw Error(path + ": MuJoCo could not load the model: " + err);
  // Room for the contacts of a badly penetrating pose (the default 100 fill up and drop contacts).
  if (m_->nconmax < 2000) m_->nconmax = 2000;
  d_ = mj_makeData(m_);
  for (int j = 0; j < m_->njnt; ++j)
    if (m_->jnt_type[j] == mjJNT_FREE) root_qpos_ = m_->jnt_qposadr[j];
  if (root_qpos_ < 0) throw Error(path + ": the model has no free (floating) root joint");
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, g1::kJoints[i].name);
    if (id < 0) throw Error(path + ": missing joint " + g1::kJoints[i].name);
    joint_qpos_[i] = m_->jnt_qposadr[id];
  }
}

KinematicModel::~KinematicModel() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void KinematicModel::set_pose(const double root[3], const double quat_wxyz[4], const double* q) {
  mjtNum* qpos = d_->qpos;
  for (int k = 0; k < 3; ++k) qpos[root_qpos_ + k] = root[k];
  for (int k = 0; k < 4; ++k) qpos[root_qpos_ + 3 + k] = quat_wxyz[k];  // MuJoCo stores w first too
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) qpos[joint_qpos_[i]] = q[i];
  mj_kinematics(m_, d_);
}

int KinematicModel::body_id(const std::string& body) const {
  const int id = mj_name2id(m_, mjOBJ_BODY, body.c_str());
  if (id < 0) throw Error("MuJoCo model has no body " + body);
  return id;
}

Vec3<double> KinematicModel::body_position(const std::string& body) const {
  const mjtNum* p = d_->xpos + 3 * body_id(body);
  return {p[0], p[1], p[2]};
}

Mat3<double> KinematicModel::body_rotation(const std::string& body) const {
  const mjtNum* r = d_->xmat + 9 * body_id(body);
  Mat3<double> R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return R;
}

}  // namespace pamor::mujoco
