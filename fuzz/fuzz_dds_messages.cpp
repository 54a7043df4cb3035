// The G1's unitree_hg messages as the bridge (`pamor g1`: read_lowstate on rt/lowstate) and the
// simulator (`pamor sim`: read_lowcmd on rt/lowcmd with the CRC, rt/arm_sdk without) decode them
// (plugins/dds). The middleware hands over a filled struct: the input is its bytes, padding
// included. The first byte chooses whether the harness then sets the right CRC (so that the value
// checks behind it are reached too) or leaves the input's own.
#include <cmath>
#include <algorithm>
#include <cstring>
#include <iterator>

#include "fuzz_common.hpp"
#include "pamor/dds/crc.hpp"
#include "pamor/dds/messages.hpp"

namespace {

// Copies of the fields with every padding byte zero, as a sender's zeroed message has them: the
// CRC covers the padding, and read_lowstate / read_lowcmd recompute it over such a copy.
void canonical(const pamor::dds::LowCmd& in, pamor::dds::LowCmd& out) {
  std::memset(&out, 0, sizeof out);
  out.mode_pr = in.mode_pr;
  out.mode_machine = in.mode_machine;
  for (std::size_t i = 0; i < std::size(in.motor_cmd); ++i) {
    const auto& a = in.motor_cmd[i];
    auto& b = out.motor_cmd[i];
    b.mode = a.mode, b.q = a.q, b.dq = a.dq, b.tau = a.tau, b.kp = a.kp, b.kd = a.kd, b.reserve = a.reserve;
  }
  std::memcpy(out.reserve, in.reserve, sizeof out.reserve);
}

void canonical(const pamor::dds::LowState& in, pamor::dds::LowState& out) {
  std::memset(&out, 0, sizeof out);
  std::memcpy(out.version, in.version, sizeof out.version);
  out.mode_pr = in.mode_pr;
  out.mode_machine = in.mode_machine;
  out.tick = in.tick;
  std::memcpy(out.imu_state.quaternion, in.imu_state.quaternion, sizeof out.imu_state.quaternion);
  std::memcpy(out.imu_state.gyroscope, in.imu_state.gyroscope, sizeof out.imu_state.gyroscope);
  std::memcpy(out.imu_state.accelerometer, in.imu_state.accelerometer, sizeof out.imu_state.accelerometer);
  std::memcpy(out.imu_state.rpy, in.imu_state.rpy, sizeof out.imu_state.rpy);
  out.imu_state.temperature = in.imu_state.temperature;
  for (std::size_t i = 0; i < std::size(in.motor_state); ++i) {
    const auto& a = in.motor_state[i];
    auto& b = out.motor_state[i];
    b.mode = a.mode, b.q = a.q, b.dq = a.dq, b.ddq = a.ddq, b.tau_est = a.tau_est, b.vol = a.vol, b.motorstate = a.motorstate;
    std::memcpy(b.temperature, a.temperature, sizeof b.temperature);
    std::memcpy(b.sensor, a.sensor, sizeof b.sensor);
    std::memcpy(b.reserve, a.reserve, sizeof b.reserve);
  }
  std::memcpy(out.wireless_remote, in.wireless_remote, sizeof out.wireless_remote);
  std::memcpy(out.reserve, in.reserve, sizeof out.reserve);
}

// The message's bytes from the input (zero where the input is shorter), padding as given.
template <class Message> void fill(const std::uint8_t* data, std::size_t size, bool fix_crc, Message& m) {
  std::memset(&m, 0, sizeof m);
  if (size > 0) std::memcpy(&m, data, std::min(size, sizeof m));
  if (fix_crc) {
    Message c;
    canonical(m, c);
    m.crc = pamor::dds::unitree_crc32(&c, sizeof c);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor;
  if (size < 1) return 0;
  const bool fix_crc = data[0] & 1;
  ++data;
  --size;

  dds::LowState state;
  fill(data, size, fix_crc, state);
  runtime::JointState js{};
  if (dds::read_lowstate(state, js) == dds::MessageCheck::ok) {
    for (std::size_t i = 0; i < g1::kNumJoints; ++i)
      if (!std::isfinite(js.q[i]) || !std::isfinite(js.dq[i]) || !std::isfinite(js.tau[i]))
        fuzz::finding("read_lowstate accepted a non-finite value");
    // The simulator's writer, read back by the bridge: always accepted.
    dds::LowState echo;
    dds::fill_lowstate(js, dds::is_simulator(state), echo);
    runtime::JointState again{};
    if (dds::read_lowstate(echo, again) != dds::MessageCheck::ok) fuzz::finding("fill_lowstate wrote a state read_lowstate refuses");
  }

  dds::LowCmd cmd;
  fill(data, size, fix_crc, cmd);
  for (bool check_crc : {true, false}) {
    runtime::JointCommand jc{};
    if (dds::read_lowcmd(cmd, check_crc, jc) != dds::MessageCheck::ok) continue;
    if (!(jc.weight >= 0.0f && jc.weight <= 1.0f)) fuzz::finding("read_lowcmd: weight outside [0, 1]");
    // The bridge's writer on what the simulator read: never a non-finite value on the wire.
    dds::LowCmd out;
    dds::fill_lowcmd(jc, runtime::CommandMode::lowcmd, cmd.mode_pr, cmd.mode_machine, out);
    runtime::JointCommand back{};
    if (dds::read_lowcmd(out, true, back) != dds::MessageCheck::ok) fuzz::finding("fill_lowcmd wrote a command read_lowcmd refuses");
  }
  return 0;
}
