// A robot loop on a trained model: one 400 ms primitive per cycle, the affect changed while the
// robot moves, a deadline and a safety check on every cycle.
//   example_robot_loop <model dir> [seconds] [--realtime]
// Without --realtime it runs as fast as it can (as a test does); with it, one primitive per 400 ms.
// A real controller would interpolate the 20 Hz frames to its own rate, check them again
// (velocity, balance) and send them through a transport plugin.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include <pamor/generator.hpp>
#include <pamor/nn/kernel_hint.hpp>

using Clock = std::chrono::steady_clock;
constexpr auto kPeriod = std::chrono::milliseconds(400);  // 8 frames at 20 Hz

static bool finite_pose(const pamor::RobotPose<float>& p) {
  bool ok = p.root_pos.allFinite() && p.root_rot.coeffs().allFinite();
  for (float q : p.q) ok = ok && std::isfinite(q);
  return ok;
}

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: %s <model dir> [seconds] [--realtime]\n", argv[0]);
    return 2;
  }
  const double seconds = argc >= 3 ? std::atof(argv[2]) : 4.0;
  const bool realtime = argc == 4 && !std::strcmp(argv[3], "--realtime");
  if (!(seconds > 0.0 && seconds <= 3600.0)) {
    std::fprintf(stderr, "seconds must be in (0, 3600]\n");
    return 2;
  }

  // Everything that allocates or may throw happens before the loop.
  std::unique_ptr<pamor::Generator<pamor::model::SmallPreset>> gen;
  try {
    gen = pamor::Generator<pamor::model::SmallPreset>::load(argv[1]);  // checks every file
    gen->set_prompt("walk forward");                                 // encoded once, cached
  } catch (const pamor::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  // Which Linear kernel this program was compiled with, and whether the CPU could run a faster one.
  std::printf("kernel: %s\n", pamor::nn::linear_kernel_name());
  if (const char* hint = pamor::nn::faster_kernel_hint()) std::fprintf(stderr, "%s\n", hint);
  gen->set_valence(0.0f);
  gen->set_arousal(-0.6f);
  pamor::RobotPose<float> standing;  // zero joint angles, pelvis 0.793 m above the floor
  standing.root_pos = pamor::Vec3<float>(0.0f, 0.0f, 0.793f);
  gen->reset(standing);  // a prompt and a start: gen->ready(); before that next() generates nothing
  pamor::RobotPose<float> last_good = standing;

  const int primitives = int(std::ceil(seconds / 0.4));
  int overruns = 0;
  auto deadline = Clock::now() + kPeriod;
  for (int k = 0; k < primitives; ++k) {
    if (k == primitives / 2) gen->set_arousal(0.6f);  // live command: calm -> lively, at the next primitive

    const auto t0 = Clock::now();
    const pamor::Primitive& p = gen->next();  // no allocation, no locks, no exceptions
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();

    // Safety: never pass on a pose that was not generated or is not finite; hold the last good one.
    bool ok = p.generated();
    for (const auto& f : p.frames) ok = ok && finite_pose(f);
    if (ok) last_good = p.frames.back();
    if (Clock::now() > deadline) ++overruns;  // the next primitive was not ready in time

    std::printf("primitive %-3d arousal %+.1f  %5.1f ms  pelvis z %.3f m  %s\n", k, double(p.arousal), ms,
                double(last_good.root_pos.z()), ok ? "ok" : "not generated or non-finite: holding the last good pose");
    if (realtime) std::this_thread::sleep_until(deadline);
    deadline += kPeriod;
  }
  std::printf("%d primitives, %d over the 400 ms deadline\n", primitives, overruns);
  return 0;
}
