// A hostile command source for the flood test (tests/flood.sh): publishes on PAMOR_COMMAND at a
// given rate for a given time, cycling through valid commands (affect), garbage (random bytes,
// truncated messages, another type's bytes) and NaN affect, then prints what it sent by kind.
//   lcm_flood URL RATE_HZ SECONDS
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

#include "pamor/lcm/messages.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: lcm_flood URL RATE_HZ SECONDS\n");
    return 2;
  }
  lcm::LCM out(argv[1]);
  if (!out.good()) return std::fprintf(stderr, "lcm_flood: cannot open %s\n", argv[1]), 1;
  const double rate = std::atof(argv[2]), seconds = std::atof(argv[3]);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> affect(-1.0f, 1.0f);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 600);
  long valid = 0, garbage = 0, truncated = 0, nan = 0;
  std::vector<unsigned char> buf;
  const auto period = std::chrono::duration<double>(1.0 / rate);
  const auto t0 = std::chrono::steady_clock::now();
  auto next = t0;
  for (long k = 0; std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(seconds); ++k) {
    pamor::command_t m;
    pamor::lcm::to_message(pamor::runtime::Command::affect(affect(rng), affect(rng)), m);
    switch (k % 4) {
      case 0:
      case 1:
        out.publish(pamor::lcm::kCommandChannel, &m), ++valid;
        break;
      case 2: {  // random bytes, or a valid message cut short
        buf.resize(std::size_t(m.getEncodedSize()));
        m.encode(buf.data(), 0, int(buf.size()));
        if (k % 8 == 2) {
          buf.resize(std::size_t(length(rng)) % buf.size());
          ++truncated;
        } else {
          for (unsigned char& b : buf) b = (unsigned char)byte(rng);
          ++garbage;
        }
        out.publish(pamor::lcm::kCommandChannel, buf.data(), (unsigned)buf.size());
        break;
      }
      default:
        m.valence = std::nanf("");
        out.publish(pamor::lcm::kCommandChannel, &m), ++nan;
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("lcm_flood: %ld messages in %.2f s (%.0f Hz): %ld valid, %ld NaN, %ld random bytes, %ld truncated\n",
              valid + nan + garbage + truncated, took, double(valid + nan + garbage + truncated) / took, valid, nan, garbage, truncated);
  return 0;
}
