#include "pamor/mujoco/physics_g1.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace pamor::mujoco {
namespace {

// Standing controller, per joint (kp N*m/rad, kd N*m*s/rad). Unitree's G1 examples use kp 40..100
// and kd 1..2; straight legs need stiffer ankles and hips to stand without a balance controller:
// the robot topples about its ankles with a gravity stiffness m g h = 33 kg * 9.81 * ~0.7 m ~ 230
// N*m/rad, so the two ankle pitches together must be stiffer than that (2 x 150 here). kd keeps the
// explicit PD stable at 2 ms on the lightest links (kd dt / I < 1 with I >= armature 0.01 kg*m^2).
struct Gains {
  float kp, kd;
};
constexpr std::array<Gains, g1::kNumJoints> kStandingGains{{
    {350, 5}, {350, 5}, {150, 3}, {350, 6}, {350, 5}, {150, 3},  // left leg: hip p/r/y, knee, ankle p/r
    {350, 5}, {350, 5}, {150, 3}, {350, 6}, {350, 5}, {150, 3},  // right leg
    {200, 5}, {150, 4}, {150, 4},                                 // waist yaw, roll, pitch
    {100, 2}, {100, 2}, {60, 1.5}, {60, 1.5}, {40, 1}, {20, 0.5}, {20, 0.5},  // left arm
    {100, 2}, {100, 2}, {60, 1.5}, {60, 1.5}, {40, 1}, {20, 0.5}, {20, 0.5},  // right arm
}};

int sensor_adr(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SENSOR, name);
  return id < 0 ? -1 : m->sensor_adr[id];
}

}  // namespace

PhysicsG1::PhysicsG1(const std::string& mjcf_path, const PhysicsOptions& options) : options_(options) {
  char err[1000] = "";
  m_ = mj_loadXML(mjcf_path.c_str(), nullptr, err, sizeof err);
  if (!m_) throw Error(mjcf_path + ": MuJoCo could not load the model: " + err);
  // A falling robot touches the floor with many mesh geoms: room for their contacts and rows.
  m_->nconmax = std::max(m_->nconmax, 500);
  m_->njmax = std::max(m_->njmax, 3000);
  auto fail = [&](const std::string& what) {
    mj_deleteModel(m_);
    m_ = nullptr;
    throw Error(mjcf_path + ": " + what);
  };
  for (int j = 0; j < m_->njnt; ++j)
    if (m_->jnt_type[j] == mjJNT_FREE) {
      root_qpos_ = m_->jnt_qposadr[j];
      root_dof_ = m_->jnt_dofadr[j];
    }
  if (root_qpos_ < 0) fail("the model has no free (floating) root joint");
  key_stand_ = mj_name2id(m_, mjOBJ_KEY, "stand");
  if (key_stand_ < 0) fail("no 'stand' keyframe");
  pelvis_site_ = mj_name2id(m_, mjOBJ_SITE, "imu_in_pelvis");
  if (pelvis_site_ < 0) fail("missing site imu_in_pelvis");
  gyro_adr_ = sensor_adr(m_, "imu-pelvis-angular-velocity");
  accel_adr_ = sensor_adr(m_, "imu-pelvis-linear-acceleration");
  if (gyro_adr_ < 0 || accel_adr_ < 0) fail("missing sensor imu-pelvis-angular-velocity or imu-pelvis-linear-acceleration");

  // The MJCF's actuators are position servos (kp 500, no damping, no torque limit). Make each a
  // plain torque motor whose ctrl is the torque step() computes: the applied force is then visible
  // as actuator_force (viewer, sensors) and MuJoCo's ctrlrange clamp backs up our own. Joints are
  // matched by name, actuators by the joint they drive; any other actuator is switched off.
  for (int a = 0; a < m_->nu; ++a) {
    m_->actuator_dyntype[a] = mjDYN_NONE;
    m_->actuator_gaintype[a] = mjGAIN_FIXED;
    m_->actuator_biastype[a] = mjBIAS_NONE;
    std::fill(m_->actuator_gainprm + a * mjNGAIN, m_->actuator_gainprm + (a + 1) * mjNGAIN, 0.0);
    std::fill(m_->actuator_biasprm + a * mjNBIAS, m_->actuator_biasprm + (a + 1) * mjNBIAS, 0.0);
    m_->actuator_ctrllimited[a] = 1;
    m_->actuator_ctrlrange[2 * a] = m_->actuator_ctrlrange[2 * a + 1] = 0.0;
    m_->actuator_forcelimited[a] = 0;
  }
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, g1::kJoints[i].name);
    if (id < 0) fail(std::string("missing joint ") + g1::kJoints[i].name);
    qpos_[i] = m_->jnt_qposadr[id];
    dof_[i] = m_->jnt_dofadr[id];
    actuator_[i] = -1;
    for (int a = 0; a < m_->nu; ++a)
      if (m_->actuator_trntype[a] == mjTRN_JOINT && m_->actuator_trnid[2 * a] == id) actuator_[i] = a;
    if (actuator_[i] < 0) fail(std::string("no actuator drives ") + g1::kJoints[i].name);
    const int a = actuator_[i];
    m_->actuator_gainprm[a * mjNGAIN] = 1.0;
    m_->actuator_gear[6 * a] = 1.0;
    m_->actuator_ctrlrange[2 * a] = -g1::kJoints[i].effort;
    m_->actuator_ctrlrange[2 * a + 1] = g1::kJoints[i].effort;
  }
  if (options_.band) {
    // The band's dampers as the free joint's own damping: MuJoCo's implicit integrator treats
    // dof_damping implicitly, so it stays stable however light the pelvis is next to the damping.
    for (int k = 0; k < 3; ++k) {
      m_->dof_damping[root_dof_ + k] = options_.band_damping;
      m_->dof_damping[root_dof_ + 3 + k] = options_.band_rot_damping;
    }
  }
  d_ = mj_makeData(m_);
  if (!d_) fail("MuJoCo could not allocate its data");

  const mjtNum* key_qpos = m_->key_qpos + key_stand_ * m_->nq;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    standing_.q[i] = static_cast<float>(key_qpos[qpos_[i]]);
    standing_.kp[i] = kStandingGains[i].kp;
    standing_.kd[i] = kStandingGains[i].kd;
    standing_.enabled[i] = true;
  }
  standing_.weight = 1.0f;
  reset_to_stand();
}

PhysicsG1::~PhysicsG1() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void PhysicsG1::reset_to_stand() {
  const mjtNum* k = m_->key_qpos + key_stand_ * m_->nq;
  double q[g1::kNumJoints];
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) q[i] = k[qpos_[i]];
  reset(k + root_qpos_, k + root_qpos_ + 3, q);
}

void PhysicsG1::reset(const double root[3], const double quat_wxyz[4], const double* q) {
  mj_resetData(m_, d_);
  for (int k = 0; k < 3; ++k) d_->qpos[root_qpos_ + k] = root[k];
  mjtNum quat[4] = {quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]};
  mju_normalize4(quat);
  for (int k = 0; k < 4; ++k) d_->qpos[root_qpos_ + 3 + k] = quat[k];
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) d_->qpos[qpos_[i]] = q[i];
  anchor_pos_[0] = root[0];
  anchor_pos_[1] = root[1];
  anchor_pos_[2] = options_.band_height > 0.0 ? options_.band_height : root[2];
  mju_copy4(anchor_quat_, quat);
  mode_ = Mode::standing;
  tau_.fill(0.0);
  max_torque_ratio_ = 0.0;
  apply_band();
  // step() is mj_step2 then mj_step1 (controls in between), so the data always holds the position
  // and velocity stages of the current state; mj_forward also fills the acceleration stage once.
  mj_forward(m_, d_);
}

void PhysicsG1::set_lowcmd(const runtime::JointCommand& c) {
  command_ = c;
  mode_ = Mode::lowcmd;
}

void PhysicsG1::set_arm_sdk(const runtime::JointCommand& c) {
  command_ = c;
  mode_ = Mode::arm_sdk;
}

void PhysicsG1::release() { mode_ = Mode::standing; }

void PhysicsG1::set_band_anchor(const double pos[3], const double quat_wxyz[4]) {
  if (!options_.band) return;
  mjtNum q[4] = {quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]};
  bool finite = true;
  for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(pos[k]);
  for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(q[k]);
  if (!finite || mju_norm(q, 4) < 1e-9) return;  // a bad reference leaves the anchor where it was
  mju_normalize4(q);
  for (int k = 0; k < 3; ++k) anchor_pos_[k] = pos[k];
  mju_copy4(anchor_quat_, q);
}

void PhysicsG1::apply_band() {
  mjtNum* f = d_->qfrc_applied + root_dof_;
  if (!options_.band) {
    mju_zero(f, 6);
    return;
  }
  // Translation (world frame, at the pelvis origin): spring to the anchor plus the robot's weight.
  const int pelvis = m_->jnt_bodyid[m_->dof_jntid[root_dof_]];
  const mjtNum mass = m_->body_subtreemass[pelvis];
  for (int k = 0; k < 3; ++k)
    f[k] = options_.band_stiffness * (anchor_pos_[k] - d_->qpos[root_qpos_ + k]) - mass * m_->opt.gravity[k];
  // Rotation: the free joint's angular dofs are in the pelvis frame; mju_subQuat gives the rotation
  // r, in that frame, with q * exp(r) = anchor.
  mjtNum quat[4], r[3];
  mju_copy4(quat, d_->qpos + root_qpos_ + 3);
  mju_normalize4(quat);
  mju_subQuat(r, anchor_quat_, quat);
  for (int k = 0; k < 3; ++k) f[3 + k] = options_.band_rot_stiffness * r[k];
}

void PhysicsG1::step() {
  const bool arm_sdk = mode_ == Mode::arm_sdk;
  const float w = arm_sdk ? std::clamp(command_.weight, 0.0f, 1.0f) : 0.0f;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    double q_des, dq_des, kp, kd, tau_ff;
    bool enabled = true;
    if (mode_ == Mode::lowcmd) {
      q_des = command_.q[i], dq_des = command_.dq[i], kp = command_.kp[i], kd = command_.kd[i];
      tau_ff = command_.tau[i];
      enabled = command_.enabled[i];
    } else {
      const double wi = (arm_sdk && i >= runtime::kFirstArmSdkJoint && command_.enabled[i]) ? w : 0.0;
      const auto& s = standing_;
      const auto& c = command_;
      auto mix = [wi](float own, float cmd) { return (1.0 - wi) * own + wi * cmd; };
      q_des = mix(s.q[i], c.q[i]), dq_des = mix(s.dq[i], c.dq[i]);
      kp = mix(s.kp[i], c.kp[i]), kd = mix(s.kd[i], c.kd[i]), tau_ff = mix(s.tau[i], c.tau[i]);
    }
    double tau = 0.0;
    if (enabled) {
      const double q = d_->qpos[qpos_[i]], dq = d_->qvel[dof_[i]];
      const double effort = g1::kJoints[i].effort;
      tau = std::clamp(tau_ff + kp * (q_des - q) + kd * (dq_des - dq), -effort, effort);
      if (!std::isfinite(tau)) tau = 0.0;  // a NaN in a command must not reach the integrator
      max_torque_ratio_ = std::max(max_torque_ratio_, std::abs(tau) / effort);
    }
    tau_[i] = tau;
    d_->ctrl[actuator_[i]] = tau;
  }
  apply_band();
  mj_step2(m_, d_);
  mj_step1(m_, d_);
}

double PhysicsG1::timestep() const { return m_->opt.timestep; }
double PhysicsG1::time() const { return d_->time; }

void PhysicsG1::read_state(runtime::JointState& out) const {
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    out.q[i] = static_cast<float>(d_->qpos[qpos_[i]]);
    out.dq[i] = static_cast<float>(d_->qvel[dof_[i]]);
    out.tau[i] = static_cast<float>(tau_[i]);
  }
  // The site's world orientation: its body's (the free joint's quaternion, sign kept) times its own.
  mjtNum quat[4];
  mju_mulQuat(quat, d_->xquat + 4 * m_->site_bodyid[pelvis_site_], m_->site_quat + 4 * pelvis_site_);
  for (int k = 0; k < 4; ++k) out.imu_quat_wxyz[k] = static_cast<float>(quat[k]);
  // The gyro is a velocity-stage sensor (current state); the accelerometer is from the last step's
  // acceleration, as a real IMU's reading lags the motor command.
  for (int k = 0; k < 3; ++k) {
    out.imu_gyro[k] = static_cast<float>(d_->sensordata[gyro_adr_ + k]);
    out.imu_accel[k] = static_cast<float>(d_->sensordata[accel_adr_ + k]);
  }
  out.tick = static_cast<std::uint32_t>(std::llround(d_->time * 1000.0));
  out.mode_pr = 0;
  out.mode_machine = 5;
}

void PhysicsG1::pose(double root[3], double quat_wxyz[4], double* q) const {
  for (int k = 0; k < 3; ++k) root[k] = d_->qpos[root_qpos_ + k];
  for (int k = 0; k < 4; ++k) quat_wxyz[k] = d_->qpos[root_qpos_ + 3 + k];
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) q[i] = d_->qpos[qpos_[i]];
}

}  // namespace pamor::mujoco
