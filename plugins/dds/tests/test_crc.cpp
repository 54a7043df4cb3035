// Unitree's CRC-32 and the message layout it runs over: the CRC-32/MPEG-2 check value, Unitree's
// documented LowCmd vector, the struct sizes and field offsets of the unitree_hg types (those of
// unitree_sdk2's own structs and of the Python SDK's pack formats), and that every byte before the
// CRC word counts, padding included.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "pamor/dds/crc.hpp"
#include "pamor/dds/messages.hpp"

namespace {

using pamor::dds::LowCmd;
using pamor::dds::LowState;
using pamor::dds::unitree_crc32;

// Bit-by-bit CRC-32/MPEG-2 over a byte stream, straight from its definition: the independent
// reference the table-driven implementation is compared against.
std::uint32_t crc32_mpeg2_bitwise(const std::uint8_t* p, std::size_t n) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= std::uint32_t(p[i]) << 24;
    for (int b = 0; b < 8; ++b) crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : (crc << 1);
  }
  return crc;
}

// Words whose big-endian bytes are `bytes` (padded with zeros to whole words), plus one trailing
// word standing for the CRC field, which unitree_crc32 leaves out.
std::vector<std::uint32_t> words_of_big_endian(const std::vector<std::uint8_t>& bytes) {
  std::vector<std::uint32_t> w((bytes.size() + 3) / 4 + 1, 0u);
  for (std::size_t i = 0; i < bytes.size(); ++i) w[i / 4] |= std::uint32_t(bytes[i]) << (24 - 8 * (i % 4));
  w.back() = 0xDEADBEEFu;  // the "crc" word: must not matter
  return w;
}

// Continues a CRC-32/MPEG-2 register over more bytes (the same MSB-first step as the definition).
std::uint32_t continue_crc(std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= std::uint32_t(p[i]) << 24;
    for (int b = 0; b < 8; ++b) crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : (crc << 1);
  }
  return crc;
}

TEST(DdsCrc, Mpeg2CheckValue) {
  const std::vector<std::uint8_t> text{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  ASSERT_EQ(crc32_mpeg2_bitwise(text.data(), text.size()), 0x0376E6E7u);
  // "123456789" is not whole words: as the words "1234" "5678" "9\0\0\0" (big-endian), the CRC is
  // the check value continued over the three zero bytes.
  const std::vector<std::uint32_t> words = words_of_big_endian(text);
  ASSERT_EQ(words.size(), 4u);
  EXPECT_EQ(words[0], 0x31323334u);
  EXPECT_EQ(words[2], 0x39000000u);
  const std::uint8_t zeros[3] = {0, 0, 0};
  EXPECT_EQ(unitree_crc32(words.data(), words.size() * 4), continue_crc(0x0376E6E7u, zeros, 3));
  // Word-aligned input, against the bit-wise definition.
  const std::vector<std::uint8_t> eight(text.begin(), text.begin() + 8);
  const std::vector<std::uint32_t> w8 = words_of_big_endian(eight);
  EXPECT_EQ(unitree_crc32(w8.data(), w8.size() * 4), crc32_mpeg2_bitwise(eight.data(), 8));
  // Nothing but the last word is left out: one word (the CRC alone) gives the initial value.
  EXPECT_EQ(unitree_crc32(w8.data() + 2, 4), 0xFFFFFFFFu);
}

TEST(DdsCrc, UnitreeLowCmdVector) {
  LowCmd cmd;
  std::memset(&cmd, 0, sizeof cmd);
  cmd.mode_machine = 5;
  for (int i = 0; i < 29; ++i) {
    cmd.motor_cmd[i].mode = 1;
    cmd.motor_cmd[i].q = 0.01f * float(i);
    cmd.motor_cmd[i].kp = 40.0f;
    cmd.motor_cmd[i].kd = 1.0f;
  }
  EXPECT_EQ(unitree_crc32(&cmd, sizeof cmd), 0x6CA2FB6Cu);
  // The same bytes as a big-endian-word stream through the bit-wise reference.
  std::vector<std::uint8_t> be;
  for (std::size_t off = 0; off + 4 < sizeof cmd; off += 4) {
    std::uint32_t w;
    std::memcpy(&w, reinterpret_cast<const unsigned char*>(&cmd) + off, 4);
    for (int s = 24; s >= 0; s -= 8) be.push_back(std::uint8_t(w >> s));
  }
  ASSERT_EQ(be.size(), 1000u);
  EXPECT_EQ(crc32_mpeg2_bitwise(be.data(), be.size()), 0x6CA2FB6Cu);
}

TEST(DdsCrc, MessageLayout) {
  EXPECT_EQ(sizeof(unitree_hg_msg_dds__MotorCmd_), 28u);
  EXPECT_EQ(sizeof(unitree_hg_msg_dds__MotorState_), 56u);
  EXPECT_EQ(sizeof(unitree_hg_msg_dds__IMUState_), 56u);
  EXPECT_EQ(sizeof(LowCmd), 1004u);
  EXPECT_EQ(sizeof(LowState), 2092u);

  using MotorCmd = unitree_hg_msg_dds__MotorCmd_;
  EXPECT_EQ(offsetof(MotorCmd, mode), 0u);
  EXPECT_EQ(offsetof(MotorCmd, q), 4u);
  EXPECT_EQ(offsetof(MotorCmd, dq), 8u);
  EXPECT_EQ(offsetof(MotorCmd, tau), 12u);
  EXPECT_EQ(offsetof(MotorCmd, kp), 16u);
  EXPECT_EQ(offsetof(MotorCmd, kd), 20u);
  EXPECT_EQ(offsetof(MotorCmd, reserve), 24u);

  using MotorState = unitree_hg_msg_dds__MotorState_;
  EXPECT_EQ(offsetof(MotorState, mode), 0u);
  EXPECT_EQ(offsetof(MotorState, q), 4u);
  EXPECT_EQ(offsetof(MotorState, dq), 8u);
  EXPECT_EQ(offsetof(MotorState, ddq), 12u);
  EXPECT_EQ(offsetof(MotorState, tau_est), 16u);
  EXPECT_EQ(offsetof(MotorState, temperature), 20u);
  EXPECT_EQ(offsetof(MotorState, vol), 24u);
  EXPECT_EQ(offsetof(MotorState, sensor), 28u);
  EXPECT_EQ(offsetof(MotorState, motorstate), 36u);
  EXPECT_EQ(offsetof(MotorState, reserve), 40u);

  using Imu = unitree_hg_msg_dds__IMUState_;
  EXPECT_EQ(offsetof(Imu, quaternion), 0u);
  EXPECT_EQ(offsetof(Imu, gyroscope), 16u);
  EXPECT_EQ(offsetof(Imu, accelerometer), 28u);
  EXPECT_EQ(offsetof(Imu, rpy), 40u);
  EXPECT_EQ(offsetof(Imu, temperature), 52u);

  EXPECT_EQ(offsetof(LowCmd, mode_pr), 0u);
  EXPECT_EQ(offsetof(LowCmd, mode_machine), 1u);
  EXPECT_EQ(offsetof(LowCmd, motor_cmd), 4u);
  EXPECT_EQ(offsetof(LowCmd, reserve), 984u);
  EXPECT_EQ(offsetof(LowCmd, crc), 1000u);

  EXPECT_EQ(offsetof(LowState, version), 0u);
  EXPECT_EQ(offsetof(LowState, mode_pr), 8u);
  EXPECT_EQ(offsetof(LowState, mode_machine), 9u);
  EXPECT_EQ(offsetof(LowState, tick), 12u);
  EXPECT_EQ(offsetof(LowState, imu_state), 16u);
  EXPECT_EQ(offsetof(LowState, motor_state), 72u);
  EXPECT_EQ(offsetof(LowState, wireless_remote), 2032u);
  EXPECT_EQ(offsetof(LowState, reserve), 2072u);
  EXPECT_EQ(offsetof(LowState, crc), 2088u);
}

TEST(DdsCrc, EveryByteButTheLastWordCounts) {
  LowCmd cmd;
  std::memset(&cmd, 0, sizeof cmd);
  cmd.mode_machine = 5;
  const std::uint32_t base = unitree_crc32(&cmd, sizeof cmd);
  auto* bytes = reinterpret_cast<unsigned char*>(&cmd);
  // A padding byte (after mode_machine, and after motor 3's mode): the CRC sees it.
  for (std::size_t off : {std::size_t(2), std::size_t(3), offsetof(LowCmd, motor_cmd) + 3 * 28 + 1}) {
    bytes[off] ^= 0x01;
    EXPECT_NE(unitree_crc32(&cmd, sizeof cmd), base) << "byte " << off;
    bytes[off] ^= 0x01;
  }
  // The first and the last covered byte count; the CRC word itself does not.
  for (std::size_t off : {std::size_t(0), std::size_t(999)}) {
    bytes[off] ^= 0x80;
    EXPECT_NE(unitree_crc32(&cmd, sizeof cmd), base) << "byte " << off;
    bytes[off] ^= 0x80;
  }
  cmd.crc = 0x12345678u;
  EXPECT_EQ(unitree_crc32(&cmd, sizeof cmd), base);

  LowState st;
  std::memset(&st, 0, sizeof st);
  const std::uint32_t sbase = unitree_crc32(&st, sizeof st);
  auto* sb = reinterpret_cast<unsigned char*>(&st);
  sb[10] = 0x5A;  // padding after mode_machine
  EXPECT_NE(unitree_crc32(&st, sizeof st), sbase);
  sb[10] = 0;
  sb[16 + 54] = 0x5A;  // padding after the IMU's temperature
  EXPECT_NE(unitree_crc32(&st, sizeof st), sbase);
  sb[16 + 54] = 0;
  st.crc = 1;
  EXPECT_EQ(unitree_crc32(&st, sizeof st), sbase);
}

}  // namespace
