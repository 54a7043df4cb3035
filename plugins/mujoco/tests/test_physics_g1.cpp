// The simulated G1 against hand-worked physics: PD tracking, the torque clamp, falling and the
// band, the arm-SDK blend over the standing controller, the IMU's frames, exact resets, a band that
// follows a moving anchor, and the in-process robot link.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

#include "pamor/mujoco/physics_g1.hpp"
#include "pamor/mujoco/simulated_link.hpp"

namespace {

using pamor::Pose;
using pamor::Quat;
using pamor::Vec3;
using pamor::mujoco::PhysicsG1;
using pamor::mujoco::PhysicsOptions;
using pamor::runtime::JointCommand;
using pamor::runtime::JointState;
namespace g1 = pamor::g1;

const std::string kScene = PAMOR_ASSETS_DIR "/g1/mjcf/scene.xml";
constexpr double kPi = 3.14159265358979323846;
constexpr int kLeftElbow = 18;

PhysicsOptions band_on() {
  PhysicsOptions o;
  o.band = true;
  return o;
}

// Every joint held at the stand pose with the standing controller's gains.
JointCommand hold_stand(const PhysicsG1& sim) {
  JointCommand c = sim.standing_command();
  c.weight = 1.0f;
  return c;
}

int steps(const PhysicsG1& sim, double seconds) { return static_cast<int>(std::lround(seconds / sim.timestep())); }

// Largest angle between two orientations, rad.
double angle_between(const Quat<double>& a, const Quat<double>& b) { return a.angularDistance(b); }

TEST(PhysicsG1, BandHoldsWhileOneArmJointTracksASine) {
  PhysicsG1 sim(kScene, band_on());
  const Pose start = sim.pose();
  JointCommand c = hold_stand(sim);
  c.kp[kLeftElbow] = 60.0f;
  c.kd[kLeftElbow] = 1.5f;
  const double q0 = c.q[kLeftElbow], amp = 0.3, w = 2.0 * kPi * 0.5;
  double sum_sq = 0.0, worst = 0.0, worst_other = 0.0, worst_pelvis = 0.0;
  int n = 0;
  JointState s;
  for (int k = 0; k < steps(sim, 4.0); ++k) {
    const double t = sim.time();
    c.q[kLeftElbow] = static_cast<float>(q0 + amp * std::sin(w * t));
    c.dq[kLeftElbow] = static_cast<float>(amp * w * std::cos(w * t));
    sim.set_lowcmd(c);
    sim.step();
    sim.read_state(s);
    const double t1 = sim.time();
    if (t1 < 0.5) continue;  // the start: the forearm accelerates from rest to full speed
    const double e = s.q[kLeftElbow] - (q0 + amp * std::sin(w * t1));
    sum_sq += e * e;
    ++n;
    worst = std::max(worst, std::abs(e));
    for (std::size_t i = 0; i < g1::kNumJoints; ++i)
      if (int(i) != kLeftElbow) worst_other = std::max(worst_other, double(std::abs(s.q[i] - c.q[i])));
    worst_pelvis = std::max(worst_pelvis, (sim.pose().root_pos - start.root_pos).norm());
  }
  const double rms = std::sqrt(sum_sq / n);
  std::printf("elbow sine: rms %.4f rad, max %.4f rad; other joints max %.4f rad; pelvis moved %.4f m\n", rms,
              worst, worst_other, worst_pelvis);
  // What the elbow must supply: gravity on forearm and hand (~1.3 kg at ~0.12 m: m g l sin(angle)
  // <= ~1 N*m over this range) plus friction loss 0.3 N*m; inertia (I w^2 A ~ 0.04 * 9.9 * 0.3) is
  // ~0.1 N*m. At kp 60 that is <= ~0.02 rad of error.
  EXPECT_LT(rms, 0.025);
  EXPECT_LT(worst, 0.04);
  // Stand gains (kp >= 20) against gravity and the arm's reaction: a few hundredths of a radian.
  EXPECT_LT(worst_other, 0.05);
  EXPECT_LT(worst_pelvis, 0.02);
}

TEST(PhysicsG1, TorqueNeverExceedsTheUrdfEffort) {
  PhysicsG1 sim(kScene, band_on());
  JointCommand c = hold_stand(sim);
  c.q[kLeftElbow] += 0.8f;
  c.kp[kLeftElbow] = 5000.0f;  // 4000 N*m asked for, 25 N*m allowed
  c.kd[kLeftElbow] = 0.0f;
  sim.set_lowcmd(c);
  const double effort = g1::kJoints[kLeftElbow].effort;
  const int dof = sim.model()->jnt_dofadr[mj_name2id(sim.model(), mjOBJ_JOINT, g1::kJoints[kLeftElbow].name)];
  double worst_reported = 0.0, worst_mujoco = 0.0;
  JointState s;
  for (int k = 0; k < steps(sim, 0.5); ++k) {
    sim.step();
    sim.read_state(s);
    worst_reported = std::max(worst_reported, double(std::abs(s.tau[kLeftElbow])));
    // What MuJoCo itself applied to the joint, independent of our own bookkeeping.
    worst_mujoco = std::max(worst_mujoco, std::abs(sim.data()->qfrc_actuator[dof]));
  }
  std::printf("clamp: ratio %.6f, reported %.3f N*m, applied by MuJoCo %.3f N*m (effort %.0f)\n",
              sim.max_applied_torque_ratio(), worst_reported, worst_mujoco, effort);
  EXPECT_LE(sim.max_applied_torque_ratio(), 1.0);
  EXPECT_DOUBLE_EQ(sim.max_applied_torque_ratio(), 1.0);
  EXPECT_NEAR(worst_reported, effort, 1e-4);
  EXPECT_LE(worst_mujoco, effort + 1e-9);
  EXPECT_GT(worst_mujoco, effort - 1e-6);
}

// All motors disabled, 2 s: returns the lowest and highest pelvis height and the horizontal drift.
struct Excursion {
  double z_min, z_max, drift;
};
Excursion limp(PhysicsG1& sim) {
  JointCommand off{};  // enabled all false
  sim.set_lowcmd(off);
  const Vec3<double> p0 = sim.pose().root_pos;
  Excursion e{p0.z(), p0.z(), 0.0};
  for (int k = 0; k < steps(sim, 2.0); ++k) {
    sim.step();
    const Vec3<double> p = sim.pose().root_pos;
    e.z_min = std::min(e.z_min, p.z());
    e.z_max = std::max(e.z_max, p.z());
    e.drift = std::max(e.drift, std::hypot(p.x() - p0.x(), p.y() - p0.y()));
  }
  EXPECT_DOUBLE_EQ(sim.max_applied_torque_ratio(), 0.0);  // disabled motors apply nothing
  return e;
}

TEST(PhysicsG1, LimpRobotFallsWithoutTheBand) {
  PhysicsG1 sim(kScene);
  const Excursion e = limp(sim);
  std::printf("limp, no band: pelvis z min %.3f m\n", e.z_min);
  EXPECT_LT(e.z_min, 0.5);  // stands at 0.79; a heap on the floor is ~0.1-0.3
}

TEST(PhysicsG1, LimpRobotHangsInTheBand) {
  PhysicsG1 sim(kScene, band_on());
  const double z0 = sim.pose().root_pos.z();
  const Excursion e = limp(sim);
  std::printf("limp, band: pelvis z %.4f..%.4f m (start %.4f), drift %.4f m\n", e.z_min, e.z_max, z0, e.drift);
  EXPECT_GT(e.z_min, z0 - 0.02);
  EXPECT_LT(e.z_max, z0 + 0.02);
  EXPECT_LT(e.drift, 0.02);
}

TEST(PhysicsG1, BandHoldsThePelvisWhileTheLegsKick) {
  // Both hips and knees swung hard (full hip effort at times): the pelvis stays near its anchor.
  PhysicsG1 sim(kScene, band_on());
  const Pose start = sim.pose();
  JointCommand c = hold_stand(sim);
  double worst_p = 0.0, worst_R = 0.0;
  for (int k = 0; k < steps(sim, 3.0); ++k) {
    const double t = sim.time(), s = std::sin(2.0 * kPi * 1.0 * t);
    for (int leg : {0, 6}) {
      c.q[leg + 0] = static_cast<float>(-0.8 * std::abs(s));  // hip pitch: thigh forward
      c.q[leg + 3] = static_cast<float>(1.2 * std::abs(s));
    }
    sim.set_lowcmd(c);
    sim.step();
    const Pose p = sim.pose();
    worst_p = std::max(worst_p, (p.root_pos - start.root_pos).norm());
    worst_R = std::max(worst_R, angle_between(p.root_rot, start.root_rot));
  }
  std::printf("kicking legs in the band: pelvis moved %.4f m, turned %.4f rad; torque ratio %.2f\n", worst_p,
              worst_R, sim.max_applied_torque_ratio());
  EXPECT_LT(worst_p, 0.03);
  EXPECT_LT(worst_R, 0.1);
}

// Arms (15..28) commanded away from stand under the arm SDK at `weight`, no band (the legs must
// stand). The blend makes q_des = (1 - w) stand + w command on these joints, which is where the arm
// must settle; returns its worst error over the last second, the pelvis height range and tilt.
struct ArmRun {
  double arm_err, z_min, z_max, tilt;
};
ArmRun arm_sdk_run(float weight) {
  PhysicsG1 sim(kScene);
  const JointCommand own = sim.standing_command();
  JointCommand c{};
  for (std::size_t i = pamor::runtime::kFirstArmSdkJoint; i < g1::kNumJoints; ++i) {
    c.q[i] = own.q[i];
    c.kp[i] = i < 15 ? own.kp[i] : 60.0f;  // the waist as stiff as the robot's own
    c.kd[i] = i < 15 ? own.kd[i] : 1.5f;
    c.enabled[i] = true;
  }
  // Arms raised sideways and forearms forward, reached over 1 s (a smoothstep), as Unitree's
  // examples limit joint speed when they take over. Sideways and symmetric because the standing
  // controller is a stiff PD, not a balance controller: arms swung forward carry the centre of mass
  // past the toes and the robot tips over (it does, with both arms at shoulder pitch -0.6).
  JointCommand target = c;
  target.q[16] = 0.9f;   // left shoulder roll: out to the left
  target.q[23] = -0.9f;  // right shoulder roll: out to the right
  target.q[18] = target.q[25] = 0.4f;  // elbows: forearms raised
  c.weight = weight;
  const double z0 = sim.pose().root_pos.z();
  ArmRun r{0.0, z0, z0, 0.0};
  JointState s;
  for (int k = 0; k < steps(sim, 3.0); ++k) {
    const double u = std::min(sim.time(), 1.0), blend = u * u * (3.0 - 2.0 * u);
    for (std::size_t i = 15; i < g1::kNumJoints; ++i)
      c.q[i] = static_cast<float>(own.q[i] + blend * (target.q[i] - own.q[i]));
    sim.set_arm_sdk(c);
    sim.step();
    sim.read_state(s);
    const Pose p = sim.pose();
    r.z_min = std::min(r.z_min, p.root_pos.z());
    r.z_max = std::max(r.z_max, p.root_pos.z());
    r.tilt = std::max(r.tilt, std::acos(std::clamp((p.root_rot * Vec3<double>::UnitZ()).z(), -1.0, 1.0)));
    if (sim.time() < 2.0) continue;
    for (std::size_t i = 15; i < g1::kNumJoints; ++i) {
      const double expect = (1.0 - weight) * own.q[i] + weight * c.q[i];
      r.arm_err = std::max(r.arm_err, std::abs(s.q[i] - expect));
    }
  }
  std::printf("arm_sdk weight %.1f: arm error %.4f rad; pelvis z %.4f..%.4f (start %.4f), tilt %.4f rad\n",
              double(weight), r.arm_err, r.z_min, r.z_max, z0, r.tilt);
  return r;
}

TEST(PhysicsG1, ArmSdkWeightZeroKeepsTheStandingControllersArms) {
  const ArmRun r = arm_sdk_run(0.0f);
  // Stand gains kp >= 20 (wrists, ~0.3 N*m of gravity) and 60..100 (shoulders, elbows, ~2 N*m).
  EXPECT_LT(r.arm_err, 0.05);
  EXPECT_GT(r.z_min, 0.77);
  EXPECT_LT(r.z_max, 0.81);
  EXPECT_LT(r.tilt, 0.02);
}

TEST(PhysicsG1, ArmSdkWeightOneTracksTheCommandWhileTheLegsStand) {
  const ArmRun r = arm_sdk_run(1.0f);
  // kp 60 against the raised arm's gravity at shoulder roll (~2.7 kg, ~0.2 m out, sin 0.9:
  // ~4 N*m) is ~0.07 rad. The arms' weight moved out and forward leans the stiff-legged robot a little.
  EXPECT_LT(r.arm_err, 0.08);
  EXPECT_GT(r.z_min, 0.77);
  EXPECT_LT(r.z_max, 0.81);
  EXPECT_LT(r.tilt, 0.06);
}

TEST(PhysicsG1, ArmSdkHalfWeightGoesHalfway) {
  // q_des halfway, kp (100 + 60) / 2 = 80: the arm settles halfway less a smaller gravity sag.
  const ArmRun r = arm_sdk_run(0.5f);
  EXPECT_LT(r.arm_err, 0.06);
  EXPECT_GT(r.z_min, 0.77);
  EXPECT_LT(r.tilt, 0.06);
}

TEST(PhysicsG1, StandsOnItsOwnBeforeAnyCommand) {
  PhysicsG1 sim(kScene);
  const Pose start = sim.pose();
  double worst_z = 0.0;
  for (int k = 0; k < steps(sim, 3.0); ++k) {
    sim.step();
    worst_z = std::max(worst_z, std::abs(sim.pose().root_pos.z() - start.root_pos.z()));
  }
  const Pose end = sim.pose();
  std::printf("standing controller, 3 s: pelvis z moved %.4f m, turned %.4f rad\n", worst_z,
              angle_between(end.root_rot, start.root_rot));
  EXPECT_LT(worst_z, 0.02);
  EXPECT_LT(angle_between(end.root_rot, start.root_rot), 0.05);
}

Pose tilted_pose(const PhysicsG1& sim) {
  Pose p = sim.pose();  // stand joints
  p.root_pos = {0.3, -0.2, 1.1};  // feet clear of the floor
  p.root_rot = Quat<double>(pamor::ypr_matrix(0.7, -0.25, 0.3));
  return p;
}

TEST(PhysicsG1, ImuAtRestReportsTheTiltAndGravity) {
  PhysicsG1 sim(kScene, band_on());
  const Pose tilted = tilted_pose(sim);
  sim.reset(tilted);
  for (int k = 0; k < steps(sim, 1.0); ++k) sim.step();
  JointState s;
  sim.read_state(s);
  const Pose p = sim.pose();
  const Quat<double> imu(s.imu_quat_wxyz[0], s.imu_quat_wxyz[1], s.imu_quat_wxyz[2], s.imu_quat_wxyz[3]);
  EXPECT_LT(angle_between(imu, p.root_rot), 1e-6);   // the site is not rotated in the pelvis
  EXPECT_LT(angle_between(p.root_rot, tilted.root_rot), 0.02);  // held by the band's anchor
  // At rest an accelerometer reads the support's push: +g along the world's z, in the pelvis frame.
  const Vec3<double> expect_accel = p.root_rot.conjugate() * Vec3<double>(0.0, 0.0, 9.81);
  const Vec3<double> accel(s.imu_accel[0], s.imu_accel[1], s.imu_accel[2]);
  const Vec3<double> gyro(s.imu_gyro[0], s.imu_gyro[1], s.imu_gyro[2]);
  std::printf("imu at rest, tilted: accel (%.3f %.3f %.3f), expected (%.3f %.3f %.3f); |gyro| %.2g rad/s\n", accel.x(),
              accel.y(), accel.z(), expect_accel.x(), expect_accel.y(), expect_accel.z(), gyro.norm());
  EXPECT_LT((accel - expect_accel).norm(), 0.2);
  EXPECT_LT(gyro.norm(), 0.02);
}

TEST(PhysicsG1, GyroIsTheBodyRateThatTurnsTheOrientation) {
  // A limp robot dropped tilted tumbles; each step's turn q_prev^-1 q_now must equal
  // exp(gyro dt) with the gyro in the pelvis frame (a wrong frame or sign fails at once).
  PhysicsG1 sim(kScene);
  sim.reset(tilted_pose(sim));
  sim.set_lowcmd(JointCommand{});
  Quat<double> prev = sim.pose().root_rot;
  double worst = 0.0, fastest = 0.0;
  JointState s;
  for (int k = 0; k < steps(sim, 1.5); ++k) {
    sim.step();
    sim.read_state(s);
    const Quat<double> now = sim.pose().root_rot;
    const Eigen::AngleAxis<double> turn(prev.conjugate() * now);
    const Vec3<double> rate = turn.axis() * turn.angle() / sim.timestep();
    const Vec3<double> gyro(s.imu_gyro[0], s.imu_gyro[1], s.imu_gyro[2]);
    if (gyro.norm() < 30.0) worst = std::max(worst, (rate - gyro).norm());  // the sensor clips at 34.9
    fastest = std::max(fastest, gyro.norm());
    prev = now;
  }
  std::printf("gyro vs orientation change: worst %.2g rad/s, fastest %.2f rad/s\n", worst, fastest);
  EXPECT_GT(fastest, 1.0);  // it really turned
  EXPECT_LT(worst, 1e-3 * fastest + 1e-4);
}

TEST(PhysicsG1, ResetStartsExactlyAtThePose) {
  PhysicsG1 sim(kScene, band_on());
  for (int k = 0; k < 50; ++k) sim.step();
  Pose p = tilted_pose(sim);
  for (std::size_t i = 0; i < g1::kNumJoints; ++i)
    p.q[i] = g1::kJoints[i].lower + (g1::kJoints[i].upper - g1::kJoints[i].lower) * (0.3 + 0.04 * double((i * 7) % 11));
  sim.reset(p);
  const Pose got = sim.pose();
  EXPECT_EQ(got.root_pos, p.root_pos);
  EXPECT_LT(angle_between(got.root_rot, p.root_rot), 1e-12);
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) EXPECT_EQ(got.q[i], p.q[i]) << i;
  JointState s;
  sim.read_state(s);
  EXPECT_EQ(s.tick, 0u);
  EXPECT_EQ(sim.time(), 0.0);
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    EXPECT_EQ(s.q[i], static_cast<float>(p.q[i])) << i;
    EXPECT_EQ(s.dq[i], 0.0f) << i;
  }
  EXPECT_EQ(sim.max_applied_torque_ratio(), 0.0);
  // And the stand keyframe: the MJCF's qpos, joint by joint.
  sim.reset_to_stand();
  const Pose stand = sim.pose();
  EXPECT_EQ(stand.root_pos, Vec3<double>(0.0, 0.0, 0.79));
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) EXPECT_EQ(float(stand.q[i]), sim.standing_command().q[i]) << i;
  EXPECT_EQ(stand.q[18], 1.28);
  EXPECT_EQ(stand.q[23], -0.2);
  sim.step();
  sim.read_state(s);
  EXPECT_EQ(s.tick, 2u);  // ms of simulated time
}

TEST(PhysicsG1, BandFollowsAMovingAnchor) {
  // The anchor glides 10 cm forward, 3 cm up and turns 0.2 rad about the vertical over 1 s (a
  // smoothstep), as a generated root would: the pelvis follows it, the legs holding their pose. (Up,
  // so the feet leave the floor: a root that pushed stiff legs into the floor or dragged planted feet
  // would meet their resistance too, which is physics, not the band.)
  PhysicsG1 sim(kScene, band_on());
  const Pose start = sim.pose();
  sim.set_lowcmd(hold_stand(sim));
  double worst_lag = 0.0;
  Vec3<double> p = start.root_pos;
  Quat<double> q = start.root_rot;
  for (int k = 0; k < steps(sim, 2.0); ++k) {
    const double u = std::min(sim.time(), 1.0), s = u * u * (3.0 - 2.0 * u);
    p = start.root_pos + Vec3<double>(0.10 * s, 0.0, 0.03 * s);
    q = Quat<double>(Eigen::AngleAxisd(0.2 * s, Vec3<double>::UnitZ())) * start.root_rot;
    const double pos[3] = {p.x(), p.y(), p.z()}, quat[4] = {q.w(), q.x(), q.y(), q.z()};
    sim.set_band_anchor(pos, quat);
    sim.step();
    worst_lag = std::max(worst_lag, (sim.pose().root_pos - p).norm());
  }
  const Pose end = sim.pose();
  std::printf("band follows: end error %.4f m, %.4f rad; worst lag %.4f m\n", (end.root_pos - p).norm(),
              angle_between(end.root_rot, q), worst_lag);
  // Spring 10 kN/m, damping ~critical for the whole robot: a lag of millimetres to a centimetre.
  EXPECT_LT((end.root_pos - p).norm(), 0.005);
  EXPECT_LT(angle_between(end.root_rot, q), 0.01);
  EXPECT_LT(worst_lag, 0.03);
  // A non-finite anchor is ignored: the pelvis stays where the last good one holds it.
  const double nan_pos[3] = {std::nan(""), 0.0, 0.0}, quat[4] = {1, 0, 0, 0};
  sim.set_band_anchor(nan_pos, quat);
  for (int k = 0; k < steps(sim, 0.5); ++k) sim.step();
  EXPECT_LT((sim.pose().root_pos - p).norm(), 0.005);
}

TEST(PhysicsG1, WithoutTheBandAnAnchorDoesNothing) {
  PhysicsG1 sim(kScene);
  PhysicsG1 same(kScene);
  const double pos[3] = {1.0, 0.0, 1.5}, quat[4] = {1, 0, 0, 0};
  sim.set_band_anchor(pos, quat);
  for (int k = 0; k < steps(sim, 0.3); ++k) sim.step(), same.step();
  EXPECT_EQ(sim.pose().root_pos, same.pose().root_pos);
}

TEST(SimulatedLink, OneFreshStatePerStepAndCommandsDriveTheMotors) {
  PhysicsG1 sim(kScene, band_on());
  pamor::mujoco::SimulatedLink link(sim, pamor::runtime::CommandMode::lowcmd);
  JointState s;
  EXPECT_EQ(link.poll_state(s), pamor::runtime::StatePoll::fresh);  // the state at reset
  EXPECT_EQ(link.poll_state(s), pamor::runtime::StatePoll::none);
  JointCommand c = hold_stand(sim);
  c.q[kLeftElbow] = float(c.q[kLeftElbow] - 0.4);
  c.kp[kLeftElbow] = 60.0f;
  link.send(c);
  for (int k = 0; k < steps(sim, 1.0); ++k) sim.step();
  EXPECT_EQ(link.poll_state(s), pamor::runtime::StatePoll::none);  // nobody said it stepped
  link.stepped();
  ASSERT_EQ(link.poll_state(s), pamor::runtime::StatePoll::fresh);
  EXPECT_NEAR(s.q[kLeftElbow], c.q[kLeftElbow], 0.03);
  EXPECT_EQ(link.sent(), 1u);
  // arm_sdk semantics: the weight blends the command over the standing controller.
  PhysicsG1 arm(kScene, band_on());
  pamor::mujoco::SimulatedLink arm_link(arm, pamor::runtime::CommandMode::arm_sdk);
  c.weight = 0.0f;
  arm_link.send(c);
  for (int k = 0; k < steps(arm, 1.0); ++k) arm.step();
  arm.read_state(s);
  EXPECT_NEAR(s.q[kLeftElbow], arm.standing_command().q[kLeftElbow], 0.03);
}

TEST(PhysicsG1, RejectsAFileMuJoCoCannotLoad) {
  try {
    PhysicsG1 sim(PAMOR_ASSETS_DIR "/no/such/scene.xml");
    FAIL() << "no exception";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo could not load"), std::string::npos) << e.what();
  }
}

}  // namespace
