// The checksum Unitree puts in the last word of LowCmd_ and LowState_. The robot drops an
// rt/lowcmd whose CRC is wrong, and a bad CRC on rt/lowstate means the sample is not to be trusted.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "pamor::dds reads messages as little-endian words (as the G1 does): a big-endian host needs byte swaps"
#endif

namespace pamor::dds {

namespace detail {

// Byte-wise table for the MSB-first CRC-32 with polynomial 0x04C11DB7.
constexpr std::array<std::uint32_t, 256> make_crc32_table() noexcept {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i << 24;
    for (int b = 0; b < 8; ++b) c = (c & 0x80000000u) ? (c << 1) ^ 0x04C11DB7u : (c << 1);
    t[i] = c;
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 256> kCrc32Table = make_crc32_table();

}  // namespace detail

/// Unitree's CRC-32 (poly 0x04C11DB7, init 0xFFFFFFFF, MSB first, no reflection, no final xor) over
/// the 32-bit little-endian words of a message except its last word (the CRC field itself). This is
/// CRC-32/MPEG-2 over the words written big-endian. The message's padding bytes are part of it, so
/// they must be zero. Each word is copied out with memcpy: reading the struct through a uint32_t
/// pointer, as Unitree's code does, breaks strict aliasing and gives wrong sums at -O2.
inline std::uint32_t unitree_crc32(const void* message, std::size_t size_bytes) noexcept {
  const auto* bytes = static_cast<const unsigned char*>(message);
  const std::size_t words = size_bytes / 4;
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t w = 0; w + 1 < words; ++w) {
    std::uint32_t word;
    std::memcpy(&word, bytes + 4 * w, 4);
    // The word as a number (host order: the G1 and every supported host are little-endian),
    // fed most significant byte first.
    for (int shift = 24; shift >= 0; shift -= 8) {
      const auto b = static_cast<std::uint8_t>(word >> shift);
      crc = (crc << 8) ^ detail::kCrc32Table[((crc >> 24) ^ b) & 0xFFu];
    }
  }
  return crc;
}

}  // namespace pamor::dds
