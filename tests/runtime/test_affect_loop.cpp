// The closed-loop affect law against synthetic plants whose executed affect scales, offsets and
// delays the command (as the robot's does): it must converge, settle a step, stay stable at twice
// the plant gain, and, when the target is out of reach, hold the command at its limit without
// winding up, answering at once when the target comes back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "pamor/runtime/affect_loop.hpp"

namespace {

using pamor::runtime::AffectAxisLoop;

// executed[k] = clamp(g * command[k - delay] + bias, -sat, sat)
struct Plant {
  Plant(double gain, double offset, double limit = 1.0) : g(gain), bias(offset), sat(limit) {}
  double g, bias, sat;
  int delay = 2;
  std::deque<double> pipe;
  double executed() {
    const double c = pipe.size() > std::size_t(delay) ? pipe[pipe.size() - 1 - std::size_t(delay)] : 0.0;
    return std::clamp(g * c + bias, -sat, sat);
  }
};

TEST(AffectLoop, ConvergesAndSettlesAStepOnALaggingScaledPlant) {
  Plant p(0.6, 0.15);
  AffectAxisLoop loop;
  loop.set_target(0.0);
  int settled_after = -1;
  for (int k = 0; k < 60; ++k) {
    if (k == 20) loop.set_target(0.5);
    const double x = p.executed();
    const double u = loop.update(x);
    ASSERT_GE(u, -1.0);
    ASSERT_LE(u, 1.0);
    p.pipe.push_back(u);
    if (k >= 20 && std::fabs(0.5 - x) > 0.1) settled_after = k - 20 + 1;
  }
  EXPECT_NEAR(p.executed(), 0.5, 0.01);
  EXPECT_LE(settled_after, 6);  // windows after the step until |error| stays <= 0.1
  // Open loop (the command is the target) this plant executes 0.6 * 0.5 + 0.15 = 0.45 forever.
  EXPECT_NEAR(loop.command(), (0.5 - 0.15) / 0.6, 0.02);
}

// The largest |target - executed| over the last `tail` of `steps` windows of the loop on plant p.
double late_error(Plant p, const pamor::runtime::AffectLoopGains& g, double target, int steps, int tail) {
  AffectAxisLoop loop(g);
  loop.set_target(target);
  double late = 0;
  for (int k = 0; k < steps; ++k) {
    const double x = p.executed();
    p.pipe.push_back(loop.update(x));
    if (k >= steps - tail) late = std::max(late, std::fabs(target - x));
  }
  return late;
}

TEST(AffectLoop, StableAtTwiceTheGain) { EXPECT_LT(late_error(Plant(2.0, -0.1), {}, 0.4, 80, 20), 0.02); }

// The margin docs/closed-loop.md states: at a delay of 3 windows the default gains still settle at a
// plant gain of 2 (limit ~2.2), while kp 0.2, ki 0.4 no longer settle at 1.3 (limit ~1.1).
double late_error_at(double gain, int delay, const pamor::runtime::AffectLoopGains& g) {
  Plant p(gain, 0.0);
  p.delay = delay;
  return late_error(p, g, 0.3, 200, 40);
}

TEST(AffectLoop, TheDefaultGainsKeepTheirMarginAtThreeWindowsDelay) {
  EXPECT_LT(late_error_at(2.0, 3, {}), 0.05);
  EXPECT_LT(late_error_at(2.8, 2, {}), 0.05);
  pamor::runtime::AffectLoopGains stiff;
  stiff.kp = 0.2, stiff.ki = 0.4;
  EXPECT_LT(late_error_at(1.0, 3, stiff), 0.05);
  EXPECT_GT(late_error_at(1.3, 3, stiff), 0.05);  // rings: the margin the default keeps
}

TEST(AffectLoop, AnUnreachableTargetSaturatesWithoutWindup) {
  Plant p(0.5, 0.0, 0.4);  // never executes more than 0.4
  AffectAxisLoop loop;
  loop.set_target(0.9);
  double i_at_saturation = 0;
  for (int k = 0; k < 40; ++k) {
    p.pipe.push_back(loop.update(p.executed()));
    if (k == 15) i_at_saturation = loop.integral();
  }
  EXPECT_EQ(loop.command(), 1.0);
  EXPECT_TRUE(loop.saturated());
  EXPECT_EQ(loop.integral(), i_at_saturation);  // stopped integrating once at the limit
  EXPECT_LE(std::fabs(loop.integral()), 1.5);
  // The target comes back into reach: the command leaves the limit at once, and the plant is
  // within 0.1 of it after the delay and a few windows, not after unwinding 25 windows of error.
  loop.set_target(0.0);
  int k_back = -1;
  for (int k = 0; k < 30; ++k) {
    const double x = p.executed();
    p.pipe.push_back(loop.update(x));
    if (k == 0) {
      EXPECT_LT(loop.command(), 1.0);
    }
    if (k_back < 0 && std::fabs(x) < 0.1 && k > 0) k_back = k;
  }
  EXPECT_GE(k_back, 0);
  EXPECT_LE(k_back, 6);
  EXPECT_NEAR(p.executed(), 0.0, 0.02);
}

TEST(AffectLoop, NonFiniteInputsChangeNothing) {
  AffectAxisLoop loop;
  loop.set_target(0.3);
  const double u = loop.update(0.1);
  EXPECT_EQ(loop.update(std::numeric_limits<double>::quiet_NaN()), u);
  loop.set_target(std::numeric_limits<double>::infinity());
  EXPECT_EQ(loop.target(), 0.3);
  loop.set_target(7.0);
  EXPECT_EQ(loop.target(), 1.0);  // clamped to the affect range
}

}  // namespace
