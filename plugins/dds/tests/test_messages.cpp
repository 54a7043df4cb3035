// The conversions between the runtime's joint values and LowCmd_ / LowState_: which motor slots a
// command fills in each mode, the arm SDK weight, the CRC, non-finite values kept off the wire and
// rejected on receipt, the state round trip, and that received padding bytes do not matter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "pamor/dds/crc.hpp"
#include "pamor/dds/messages.hpp"

namespace {

using namespace pamor;
using pamor::dds::LowCmd;
using pamor::dds::LowState;
using pamor::dds::MessageCheck;
using runtime::CommandMode;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

runtime::JointCommand sample_command() {
  runtime::JointCommand c;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    const float f = float(i);
    c.q[i] = 0.01f * f;
    c.dq[i] = -0.02f * f;
    c.tau[i] = 0.1f * f;
    c.kp[i] = 40.0f + f;
    c.kd[i] = 1.0f + 0.1f * f;
    c.enabled[i] = (i % 5) != 3;  // a few disabled motors
  }
  c.weight = 0.75f;
  return c;
}

bool crc_ok(const LowCmd& m) { return dds::unitree_crc32(&m, sizeof m) == m.crc; }

TEST(DdsMessages, LowCmdFillsAllJoints) {
  const auto c = sample_command();
  LowCmd m;
  std::memset(&m, 0xAB, sizeof m);  // garbage first: fill_lowcmd must zero it
  EXPECT_EQ(dds::fill_lowcmd(c, CommandMode::lowcmd, 1, 5, m), 0u);
  EXPECT_EQ(m.mode_pr, 1);
  EXPECT_EQ(m.mode_machine, 5);
  for (std::size_t i = 0; i < 29; ++i) {
    EXPECT_EQ(m.motor_cmd[i].mode, c.enabled[i] ? 1 : 0) << i;
    EXPECT_EQ(m.motor_cmd[i].q, c.q[i]) << i;
    EXPECT_EQ(m.motor_cmd[i].dq, c.dq[i]) << i;
    EXPECT_EQ(m.motor_cmd[i].tau, c.tau[i]) << i;
    EXPECT_EQ(m.motor_cmd[i].kp, c.kp[i]) << i;
    EXPECT_EQ(m.motor_cmd[i].kd, c.kd[i]) << i;
    EXPECT_EQ(m.motor_cmd[i].reserve, 0u);
  }
  for (std::size_t i = 29; i < 35; ++i) {
    EXPECT_EQ(m.motor_cmd[i].mode, 0);
    EXPECT_EQ(m.motor_cmd[i].q, 0.0f) << "lowcmd carries no weight in slot 29";
  }
  // Padding zero: bytes 2, 3 and each motor's three bytes after mode.
  const auto* b = reinterpret_cast<const unsigned char*>(&m);
  EXPECT_EQ(b[2] | b[3], 0);
  for (std::size_t i = 0; i < 35; ++i) EXPECT_EQ(b[4 + 28 * i + 1] | b[4 + 28 * i + 2] | b[4 + 28 * i + 3], 0);
  EXPECT_TRUE(crc_ok(m));
}

TEST(DdsMessages, ArmSdkFillsWaistAndArmsAndTheWeight) {
  const auto c = sample_command();
  LowCmd m;
  EXPECT_EQ(dds::fill_lowcmd(c, CommandMode::arm_sdk, 0, 5, m), 0u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(m.motor_cmd[i].mode, 0) << "legs belong to Unitree's controller: " << i;
    EXPECT_EQ(m.motor_cmd[i].q, 0.0f);
    EXPECT_EQ(m.motor_cmd[i].kp, 0.0f);
  }
  for (std::size_t i = 12; i < 29; ++i) {
    EXPECT_EQ(m.motor_cmd[i].mode, c.enabled[i] ? 1 : 0) << i;
    EXPECT_EQ(m.motor_cmd[i].q, c.q[i]);
    EXPECT_EQ(m.motor_cmd[i].kp, c.kp[i]);
    EXPECT_EQ(m.motor_cmd[i].kd, c.kd[i]);
  }
  EXPECT_EQ(m.motor_cmd[29].q, 0.75f);
  EXPECT_EQ(m.motor_cmd[29].mode, 0);
  EXPECT_TRUE(crc_ok(m));

  // The weight is clamped to what it means.
  auto c2 = c;
  c2.weight = 1.5f;
  dds::fill_lowcmd(c2, CommandMode::arm_sdk, 0, 5, m);
  EXPECT_EQ(m.motor_cmd[29].q, 1.0f);
  c2.weight = -0.5f;
  dds::fill_lowcmd(c2, CommandMode::arm_sdk, 0, 5, m);
  EXPECT_EQ(m.motor_cmd[29].q, 0.0f);
}

TEST(DdsMessages, NonFiniteNeverReachesTheWire) {
  auto c = sample_command();
  c.q[3] = kNaN;
  c.kd[3] = kInf;
  c.tau[20] = -kInf;
  c.q[5] = kNaN;  // leg joint: in arm_sdk mode it is not sent, so not counted there
  LowCmd m;
  EXPECT_EQ(dds::fill_lowcmd(c, CommandMode::lowcmd, 0, 5, m), 4u);
  EXPECT_EQ(m.motor_cmd[3].q, 0.0f);
  EXPECT_EQ(m.motor_cmd[3].kd, 0.0f);
  EXPECT_EQ(m.motor_cmd[3].kp, 0.0f) << "a zeroed target must not keep its gain";
  EXPECT_EQ(m.motor_cmd[5].kp, 0.0f);
  EXPECT_EQ(m.motor_cmd[20].tau, 0.0f);
  EXPECT_EQ(m.motor_cmd[20].kp, 0.0f);
  EXPECT_EQ(m.motor_cmd[4].kp, c.kp[4]) << "other motors keep their gains";
  for (std::size_t i = 0; i < 35; ++i) {
    const auto& mc = m.motor_cmd[i];
    EXPECT_TRUE(std::isfinite(mc.q) && std::isfinite(mc.dq) && std::isfinite(mc.tau) && std::isfinite(mc.kp) &&
                std::isfinite(mc.kd));
  }
  EXPECT_TRUE(crc_ok(m));

  c.weight = kNaN;
  EXPECT_EQ(dds::fill_lowcmd(c, CommandMode::arm_sdk, 0, 5, m), 2u);  // tau[20] and the weight
  EXPECT_EQ(m.motor_cmd[29].q, 0.0f);
  EXPECT_EQ(m.motor_cmd[20].kp, 0.0f);
}

TEST(DdsMessages, ReadLowCmdRoundTrip) {
  const auto c = sample_command();
  LowCmd m;
  dds::fill_lowcmd(c, CommandMode::lowcmd, 0, 5, m);
  runtime::JointCommand r;
  ASSERT_EQ(dds::read_lowcmd(m, true, r), MessageCheck::ok);
  EXPECT_EQ(r.q, c.q);
  EXPECT_EQ(r.dq, c.dq);
  EXPECT_EQ(r.tau, c.tau);
  EXPECT_EQ(r.kp, c.kp);
  EXPECT_EQ(r.kd, c.kd);
  EXPECT_EQ(r.enabled, c.enabled);
  EXPECT_EQ(r.weight, 0.0f);

  dds::fill_lowcmd(c, CommandMode::arm_sdk, 0, 5, m);
  ASSERT_EQ(dds::read_lowcmd(m, true, r), MessageCheck::ok);
  EXPECT_EQ(r.weight, 0.75f);
  EXPECT_FALSE(r.enabled[0]);
  EXPECT_EQ(r.q[15], c.q[15]);
}

TEST(DdsMessages, ReadLowCmdRejectsBadCrcAndNonFinite) {
  const auto c = sample_command();
  LowCmd m;
  dds::fill_lowcmd(c, CommandMode::lowcmd, 0, 5, m);
  m.motor_cmd[7].q += 0.001f;  // changed after the CRC was set
  runtime::JointCommand r;
  r.q[0] = 123.0f;
  EXPECT_EQ(dds::read_lowcmd(m, true, r), MessageCheck::bad_crc);
  EXPECT_EQ(r.q[0], 123.0f) << "untouched on failure";
  // Without the CRC check (arm_sdk as Unitree's examples send it) the same message is taken.
  EXPECT_EQ(dds::read_lowcmd(m, false, r), MessageCheck::ok);
  EXPECT_EQ(r.q[7], c.q[7] + 0.001f);

  dds::fill_lowcmd(c, CommandMode::lowcmd, 0, 5, m);
  m.motor_cmd[11].kd = kNaN;
  m.crc = dds::unitree_crc32(&m, sizeof m);  // a valid CRC over a bad value
  r.q[0] = 123.0f;
  EXPECT_EQ(dds::read_lowcmd(m, true, r), MessageCheck::non_finite);
  EXPECT_EQ(r.q[0], 123.0f);
  m.motor_cmd[11].kd = 1.0f;
  m.motor_cmd[29].q = kInf;  // the weight slot
  EXPECT_EQ(dds::read_lowcmd(m, false, r), MessageCheck::non_finite);

  EXPECT_STREQ(dds::to_string(MessageCheck::ok), "ok");
  EXPECT_STREQ(dds::to_string(MessageCheck::bad_crc), "bad CRC");
  EXPECT_STREQ(dds::to_string(MessageCheck::non_finite), "non-finite value");
}

runtime::JointState sample_state() {
  runtime::JointState s;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    s.q[i] = 0.05f * float(i) - 0.7f;
    s.dq[i] = 0.3f - 0.01f * float(i);
    s.tau[i] = 2.0f * float(i);
  }
  s.imu_quat_wxyz = {0.9f, 0.1f, -0.2f, 0.3f};
  s.imu_gyro = {0.01f, -0.02f, 0.03f};
  s.imu_accel = {0.1f, 0.2f, 9.81f};
  s.tick = 123456;
  s.mode_pr = 1;
  return s;
}

void expect_same(const runtime::JointState& a, const runtime::JointState& b) {
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.dq, b.dq);
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.imu_quat_wxyz, b.imu_quat_wxyz);
  EXPECT_EQ(a.imu_gyro, b.imu_gyro);
  EXPECT_EQ(a.imu_accel, b.imu_accel);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.mode_pr, b.mode_pr);
}

TEST(DdsMessages, LowStateRoundTrip) {
  const auto s = sample_state();
  LowState m;
  std::memset(&m, 0xCD, sizeof m);
  dds::fill_lowstate(s, false, m);
  EXPECT_EQ(m.mode_machine, 5);
  for (std::size_t i = 0; i < 35; ++i) EXPECT_EQ(m.motor_state[i].mode, i < 29 ? 1 : 0) << i;
  EXPECT_EQ(dds::unitree_crc32(&m, sizeof m), m.crc);
  EXPECT_FALSE(dds::is_simulator(m));
  runtime::JointState r;
  ASSERT_EQ(dds::read_lowstate(m, r), MessageCheck::ok);
  expect_same(r, s);
  EXPECT_EQ(r.mode_machine, 5);

  dds::fill_lowstate(s, true, m);
  EXPECT_TRUE(dds::is_simulator(m));
  EXPECT_EQ(m.reserve[0], dds::kSimulatorSignature);
  EXPECT_EQ(std::memcmp(&m.reserve[0], "PSIM", 4), 0) << "the signature reads PSIM in memory";
  ASSERT_EQ(dds::read_lowstate(m, r), MessageCheck::ok);
}

TEST(DdsMessages, ReadLowStateRejectsBadCrcAndNonFinite) {
  LowState m;
  dds::fill_lowstate(sample_state(), false, m);
  runtime::JointState r;
  r.tick = 7;
  m.motor_state[4].q += 0.01f;
  EXPECT_EQ(dds::read_lowstate(m, r), MessageCheck::bad_crc);
  EXPECT_EQ(r.tick, 7u) << "untouched on failure";
  m.motor_state[4].q = kNaN;
  m.crc = dds::unitree_crc32(&m, sizeof m);
  EXPECT_EQ(dds::read_lowstate(m, r), MessageCheck::non_finite);
  dds::fill_lowstate(sample_state(), false, m);
  m.imu_state.gyroscope[1] = kInf;
  m.crc = dds::unitree_crc32(&m, sizeof m);
  EXPECT_EQ(dds::read_lowstate(m, r), MessageCheck::non_finite);
  EXPECT_EQ(r.tick, 7u);
}

TEST(DdsMessages, GarbagePaddingInAReceivedSampleStillPasses) {
  const auto s = sample_state();
  LowState m;
  dds::fill_lowstate(s, false, m);
  // What a middleware's receive buffer may hold in the padding: not part of the data on the wire.
  auto* b = reinterpret_cast<unsigned char*>(&m);
  b[10] = 0x77;
  b[11] = 0x88;
  b[16 + 54] = 0x99;
  for (std::size_t i = 0; i < 35; ++i) b[72 + 56 * i + 2] = 0xEE;
  ASSERT_NE(dds::unitree_crc32(&m, sizeof m), m.crc) << "the raw bytes no longer match";
  runtime::JointState r;
  ASSERT_EQ(dds::read_lowstate(m, r), MessageCheck::ok);
  expect_same(r, s);

  LowCmd c;
  dds::fill_lowcmd(sample_command(), CommandMode::lowcmd, 0, 5, c);
  auto* cb = reinterpret_cast<unsigned char*>(&c);
  cb[2] = 0x42;
  cb[4 + 28 * 9 + 3] = 0x42;
  ASSERT_NE(dds::unitree_crc32(&c, sizeof c), c.crc);
  runtime::JointCommand rc;
  EXPECT_EQ(dds::read_lowcmd(c, true, rc), MessageCheck::ok);
}

}  // namespace
