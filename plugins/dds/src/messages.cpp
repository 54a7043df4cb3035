// Conversions between the runtime's joint values and the G1's LowCmd_ / LowState_, with the CRC and
// the finiteness checks that keep bad numbers off the wire and out of the controller.
#include "pamor/dds/messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "pamor/dds/crc.hpp"

namespace pamor::dds {

namespace {

constexpr std::size_t kJoints = g1::kNumJoints;
constexpr std::size_t kMotorSlots = sizeof(LowCmd::motor_cmd) / sizeof(LowCmd::motor_cmd[0]);
static_assert(kMotorSlots == 35 && kJoints == 29 && kArmSdkWeightSlot < kMotorSlots);
static_assert(sizeof(LowCmd) == 1004 && sizeof(LowState) == 2092, "unitree_hg layout changed");

// Replaces a non-finite value by 0, counting it.
float finite_or_zero(float v, std::size_t& replaced) noexcept {
  if (std::isfinite(v)) return v;
  ++replaced;
  return 0.0f;
}

// A copy of a received LowCmd with every padding byte zero: the CRC covers padding, and a received
// sample's padding is whatever the middleware's buffer held.
void canonical_copy(const LowCmd& in, LowCmd& out) noexcept {
  std::memset(&out, 0, sizeof out);
  out.mode_pr = in.mode_pr;
  out.mode_machine = in.mode_machine;
  for (std::size_t i = 0; i < kMotorSlots; ++i) {
    const auto& a = in.motor_cmd[i];
    auto& b = out.motor_cmd[i];
    b.mode = a.mode;
    b.q = a.q;
    b.dq = a.dq;
    b.tau = a.tau;
    b.kp = a.kp;
    b.kd = a.kd;
    b.reserve = a.reserve;
  }
  std::memcpy(out.reserve, in.reserve, sizeof out.reserve);
  out.crc = in.crc;
}

void canonical_copy(const LowState& in, LowState& out) noexcept {
  std::memset(&out, 0, sizeof out);
  std::memcpy(out.version, in.version, sizeof out.version);
  out.mode_pr = in.mode_pr;
  out.mode_machine = in.mode_machine;
  out.tick = in.tick;
  const auto& ia = in.imu_state;
  auto& ib = out.imu_state;
  std::memcpy(ib.quaternion, ia.quaternion, sizeof ib.quaternion);
  std::memcpy(ib.gyroscope, ia.gyroscope, sizeof ib.gyroscope);
  std::memcpy(ib.accelerometer, ia.accelerometer, sizeof ib.accelerometer);
  std::memcpy(ib.rpy, ia.rpy, sizeof ib.rpy);
  ib.temperature = ia.temperature;
  for (std::size_t i = 0; i < kMotorSlots; ++i) {
    const auto& a = in.motor_state[i];
    auto& b = out.motor_state[i];
    b.mode = a.mode;
    b.q = a.q;
    b.dq = a.dq;
    b.ddq = a.ddq;
    b.tau_est = a.tau_est;
    std::memcpy(b.temperature, a.temperature, sizeof b.temperature);
    b.vol = a.vol;
    std::memcpy(b.sensor, a.sensor, sizeof b.sensor);
    b.motorstate = a.motorstate;
    std::memcpy(b.reserve, a.reserve, sizeof b.reserve);
  }
  std::memcpy(out.wireless_remote, in.wireless_remote, sizeof out.wireless_remote);
  std::memcpy(out.reserve, in.reserve, sizeof out.reserve);
  out.crc = in.crc;
}

template <class Message>
bool crc_matches(const Message& in) noexcept {
  Message copy;
  canonical_copy(in, copy);
  return unitree_crc32(&copy, sizeof copy) == in.crc;
}

template <std::size_t N>
bool all_finite(const float (&v)[N]) noexcept {
  return std::all_of(v, v + N, [](float x) { return std::isfinite(x); });
}

}  // namespace

std::size_t fill_lowcmd(const runtime::JointCommand& c, runtime::CommandMode mode, std::uint8_t mode_pr,
                        std::uint8_t mode_machine, LowCmd& out) noexcept {
  std::memset(&out, 0, sizeof out);
  out.mode_pr = mode_pr;
  out.mode_machine = mode_machine;
  const std::size_t first = mode == runtime::CommandMode::arm_sdk ? runtime::kFirstArmSdkJoint : 0;
  std::size_t replaced = 0;
  for (std::size_t i = first; i < kJoints; ++i) {
    auto& m = out.motor_cmd[i];
    const std::size_t before = replaced;
    m.mode = c.enabled[i] ? 1 : 0;
    m.q = finite_or_zero(c.q[i], replaced);
    m.dq = finite_or_zero(c.dq[i], replaced);
    m.tau = finite_or_zero(c.tau[i], replaced);
    m.kp = finite_or_zero(c.kp[i], replaced);
    m.kd = finite_or_zero(c.kd[i], replaced);
    // A zeroed target with the gain kept would pull the joint towards 0 rad: drop the gain instead.
    if (replaced != before) m.kp = 0.0f;
  }
  if (mode == runtime::CommandMode::arm_sdk) {
    // The weight blends our command over Unitree's controller; outside [0, 1] it means nothing.
    out.motor_cmd[kArmSdkWeightSlot].q = std::clamp(finite_or_zero(c.weight, replaced), 0.0f, 1.0f);
  }
  out.crc = unitree_crc32(&out, sizeof out);
  return replaced;
}

const char* to_string(MessageCheck check) noexcept {
  switch (check) {
    case MessageCheck::ok: return "ok";
    case MessageCheck::bad_crc: return "bad CRC";
    case MessageCheck::non_finite: return "non-finite value";
  }
  return "unknown";
}

MessageCheck read_lowstate(const LowState& in, runtime::JointState& out) noexcept {
  if (!crc_matches(in)) return MessageCheck::bad_crc;
  const auto& imu = in.imu_state;
  if (!all_finite(imu.quaternion) || !all_finite(imu.gyroscope) || !all_finite(imu.accelerometer)) {
    return MessageCheck::non_finite;
  }
  for (std::size_t i = 0; i < kJoints; ++i) {
    const auto& m = in.motor_state[i];
    if (!std::isfinite(m.q) || !std::isfinite(m.dq) || !std::isfinite(m.tau_est)) return MessageCheck::non_finite;
  }
  for (std::size_t i = 0; i < kJoints; ++i) {
    out.q[i] = in.motor_state[i].q;
    out.dq[i] = in.motor_state[i].dq;
    out.tau[i] = in.motor_state[i].tau_est;
  }
  for (std::size_t k = 0; k < 4; ++k) out.imu_quat_wxyz[k] = imu.quaternion[k];
  for (std::size_t k = 0; k < 3; ++k) {
    out.imu_gyro[k] = imu.gyroscope[k];
    out.imu_accel[k] = imu.accelerometer[k];
  }
  out.tick = in.tick;
  out.mode_pr = in.mode_pr;
  out.mode_machine = in.mode_machine;
  return MessageCheck::ok;
}

bool is_simulator(const LowState& in) noexcept { return in.reserve[0] == kSimulatorSignature; }

void fill_lowstate(const runtime::JointState& s, bool simulator_signature, LowState& out) noexcept {
  std::memset(&out, 0, sizeof out);
  out.mode_pr = s.mode_pr;
  out.mode_machine = kModeMachineG1_29dof;
  out.tick = s.tick;
  for (std::size_t k = 0; k < 4; ++k) out.imu_state.quaternion[k] = s.imu_quat_wxyz[k];
  for (std::size_t k = 0; k < 3; ++k) {
    out.imu_state.gyroscope[k] = s.imu_gyro[k];
    out.imu_state.accelerometer[k] = s.imu_accel[k];
  }
  for (std::size_t i = 0; i < kJoints; ++i) {
    auto& m = out.motor_state[i];
    m.mode = 1;
    m.q = s.q[i];
    m.dq = s.dq[i];
    m.tau_est = s.tau[i];
  }
  if (simulator_signature) out.reserve[0] = kSimulatorSignature;
  out.crc = unitree_crc32(&out, sizeof out);
}

MessageCheck read_lowcmd(const LowCmd& in, bool check_crc, runtime::JointCommand& out) noexcept {
  if (check_crc && !crc_matches(in)) return MessageCheck::bad_crc;
  const float weight = in.motor_cmd[kArmSdkWeightSlot].q;
  if (!std::isfinite(weight)) return MessageCheck::non_finite;
  for (std::size_t i = 0; i < kJoints; ++i) {
    const auto& m = in.motor_cmd[i];
    if (!std::isfinite(m.q) || !std::isfinite(m.dq) || !std::isfinite(m.tau) || !std::isfinite(m.kp) ||
        !std::isfinite(m.kd)) {
      return MessageCheck::non_finite;
    }
  }
  for (std::size_t i = 0; i < kJoints; ++i) {
    const auto& m = in.motor_cmd[i];
    out.q[i] = m.q;
    out.dq[i] = m.dq;
    out.tau[i] = m.tau;
    out.kp[i] = m.kp;
    out.kd[i] = m.kd;
    out.enabled[i] = m.mode != 0;
  }
  out.weight = std::clamp(weight, 0.0f, 1.0f);
  return MessageCheck::ok;
}

}  // namespace pamor::dds
