// The Generator a robot loop drives: the whole pipeline (tokenizer, text encoder, composed
// sampler, decoder, feature decoding) against the PyTorch rollout; no allocation per primitive;
// determinism; safe clamping of live commands; the lifecycle (nothing generated before a prompt and
// a start) and the threading contract (docs/api.md); and the loader's refusal of damaged model folders.
#define EIGEN_RUNTIME_NO_MALLOC
#include "../support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../support/compare.hpp"
#include "pamor/generator.hpp"
#include "pamor/io/json.hpp"

namespace {

using namespace pamor;
using test::relatively_close;

const std::string kMerges = std::string(PAMOR_ASSETS_DIR) + "/text/clip_bpe_merges.txt";
std::string model_dir(const char* preset) { return std::string(PAMOR_GOLDEN_DIR) + "/" + preset; }

template <class Preset> std::unique_ptr<Generator<Preset>> open(const std::string& dir) {
  typename Generator<Preset>::Options o;
  o.tokenizer_merges = kMerges;
  return Generator<Preset>::load(dir, o);
}

template <class Preset> void golden_rollout(const char* preset) {
  const io::SafeTensors g = io::SafeTensors::load(std::string(PAMOR_GOLDEN_DIR) + "/" + preset + "-golden.safetensors");
  auto gen = open<Preset>(model_dir(preset));
  auto G = [&](const char* name) { return g.tensor<double>(name).data; };

  // The prompts, through the C++ tokenizer and text encoder, give the reference's embeddings.
  const json::Value prompts = json::parse(g.metadata("prompts"), "golden prompts");
  for (std::size_t p = 0; p < prompts.as_array().size(); ++p) {
    const PromptEmbedding& e = gen->encode_prompt(prompts.as_array()[p].as_string());
    EXPECT_TRUE(relatively_close(e.values.data(), G("text.embedding") + p * 512, 512, 1e-4)) << prompts.as_array()[p].as_string();
  }

  const double* l = G("rollout.guidance");
  ASSERT_TRUE(gen->set_guidance({float(l[0]), float(l[1]), float(l[2])}));
  const model::FeatureNormalizer norm(gen->model_folder().mvae);
  FeatureFrame<float> h[2];
  for (int r = 0; r < 2; ++r) {
    float x[model::kFeatures];
    for (std::size_t i = 0; i < model::kFeatures; ++i) x[i] = float(G("rollout.history")[std::size_t(r) * model::kFeatures + i]);
    norm.denormalize(x, h[r].data());
  }
  gen->reset_from_features(h[0], h[1], HeadingState<float>{});
  for (std::size_t p = 0; p < 3; ++p) {
    PromptEmbedding e;
    for (std::size_t i = 0; i < 512; ++i) e.values[i] = float(G("rollout.text_embedding")[p * 512 + i]);
    gen->set_prompt_embedding(e);
    gen->set_valence(float(G("rollout.valence")[p]));
    gen->set_arousal(float(G("rollout.arousal")[p]));
    const double* eps = G("rollout.eps") + p * 10 * model::kLatentDim;
    const double* z_T = G("rollout.z_T") + p * model::kLatentDim;
    const Primitive& out = detail::GeneratorAccess::next_with_noise(
        *gen,
        [&](std::size_t k, float* o) {
          for (std::size_t i = 0; i < model::kLatentDim; ++i) o[i] = float(eps[k * model::kLatentDim + i]);
        },
        [&](float* z) {
          for (std::size_t i = 0; i < model::kLatentDim; ++i) z[i] = float(z_T[i]);
        });
    EXPECT_EQ(out.index, p);
    for (std::size_t r = 0; r < model::kFutureFrames; ++r)
      EXPECT_TRUE(relatively_close(out.features[r].data(), G("rollout.frames") + (p * 8 + r) * model::kFeatures, model::kFeatures, 1e-4))
          << preset << " primitive " << p << " frame " << r;
  }
}

TEST(Generator, MatchesTheReferenceRolloutTiny) { golden_rollout<model::TinyPreset>("tiny"); }
TEST(Generator, MatchesTheReferenceRolloutSmall) { golden_rollout<model::SmallPreset>("small"); }

template <class Preset> std::unique_ptr<Generator<Preset>> open_threads(const std::string& dir, std::size_t threads) {
  typename Generator<Preset>::Options o;
  o.tokenizer_merges = kMerges;
  o.threads = threads;
  return Generator<Preset>::load(dir, o);
}

void no_allocation_per_primitive(std::size_t threads) {
  auto gen = open_threads<model::SmallPreset>(model_dir("small"), threads);
  ASSERT_EQ(gen->threads(), threads);
  gen->set_prompt("wave right hand");
  gen->set_seed(3);
  gen->reset(RobotPose<float>{});
  ASSERT_TRUE(gen->ground_correction());  // on by default: its FK runs inside the scope too
  gen->next();  // warm-up outside the scope
  long allocations = 0;
  {
    test::NoAllocationScope scope;
    for (int i = 0; i < 5; ++i) {
      gen->set_valence(0.1f * float(i));
      gen->set_arousal(-0.1f * float(i));
      // The guidance variants on (affect terms on the first steps only, rescaling), changed live.
      gen->set_guidance({5.0f, 2.0f, 2.0f, 3 + i, i == 0 ? 0.0f : 0.2f * float(i)});
      gen->next();
    }
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0) << threads << " threads";
#ifndef PAMOR_COUNTS_MALLOC
  std::printf("note: malloc itself is not counted in this build (AddressSanitizer owns it); operator new is\n");
#endif
}

// A generator names the Linear kernel its networks run: this build's (the same flags compiled both).
TEST(Generator, NamesTheKernelItRuns) {
  const std::string name = Generator<model::SmallPreset>::kernel_name();
  std::printf("kernel: %s\n", name.c_str());
  EXPECT_EQ(name, std::string(nn::linear_kernel_name()));
  EXPECT_EQ(name.rfind(nn::kPanelOutputs > 0 ? "panels" : "rows", 0), 0u) << name;
}

TEST(Generator, NoAllocationPerPrimitive) { no_allocation_per_primitive(1); }
// The counter is global, so an allocation on the pool's worker would count as well.
TEST(Generator, NoAllocationPerPrimitiveTwoThreads) { no_allocation_per_primitive(2); }

// Ground correction lifts only the emitted poses: the features (so the history fed back, so every
// later primitive) are those of a rollout without it, and no emitted sole is below the floor.
TEST(Generator, GroundCorrectionLiftsOnlyTheEmittedPoses) {
  auto on = open<model::TinyPreset>(model_dir("tiny"));
  typename Generator<model::TinyPreset>::Options o;
  o.tokenizer_merges = kMerges;
  o.ground_correction = false;
  o.foot_pinning = false;  // it shifts x, y by what the lifted soles touch: checked on its own below
  auto off = Generator<model::TinyPreset>::load(model_dir("tiny"), o);
  on->set_foot_pinning(false);
  ASSERT_TRUE(on->ground_correction());
  ASSERT_FALSE(off->ground_correction());
  for (auto* g : {on.get(), off.get()}) {
    g->set_prompt("walk");
    g->set_seed(4);
    g->reset(RobotPose<float>{Vec3<float>(0.0f, 0.0f, 0.793f), Quat<float>::Identity(), {}});
  }
  const G1Kinematics<float> fk;
  float most = 0.0f;
  std::size_t lifted = 0;
  for (int k = 0; k < 30; ++k) {
    const Primitive& a = on->next();
    const Primitive& b = off->next();
    EXPECT_EQ(b.ground_lift, 0.0f);
    float lift = 0.0f;
    for (std::size_t r = 0; r < model::kFutureFrames; ++r) {
      ASSERT_EQ(std::memcmp(a.features[r].data(), b.features[r].data(), sizeof(float) * model::kFeatures), 0) << k << " " << r;
      const RobotPose<float>& pa = a.frames[r];
      const RobotPose<float>& pb = b.frames[r];
      EXPECT_EQ(pa.q, pb.q);
      EXPECT_EQ(pa.root_rot.coeffs(), pb.root_rot.coeffs());
      EXPECT_EQ(pa.root_pos.head<2>(), pb.root_pos.head<2>());
      const float dz = pa.root_pos.z() - pb.root_pos.z();
      EXPECT_GE(dz, 0.0f);
      const float low = lowest_sole_point(pa, fk);
      EXPECT_GE(low, -1e-5f) << k << " " << r;
      if (dz > 0.0f) {
        EXPECT_LT(low, 1e-5f) << k << " " << r;  // lifted just onto the floor, no higher
      }
      lifted += dz > 0.0f;
      lift = std::max(lift, dz);
    }
    EXPECT_NEAR(a.ground_lift, lift, 1e-6) << k;
    most = std::max(most, a.ground_lift);
  }
  EXPECT_GT(lifted, 0u) << "the rollout never put a sole below the floor: the test checks nothing";
  std::printf("ground correction: %zu of %zu frames lifted, by up to %.4f m\n", lifted, std::size_t(30 * model::kFutureFrames),
              double(most));
}

// Stance-foot pinning moves only x, y and the yaw of the emitted roots (joints, tilt, height and the
// model's features as without it), and the planted feet slide less: the slide measured here the way
// training/pamor_train/evaluate.py measures it (sole centre speed while both frames' soles are
// below 3 cm), on the shipped trained model (a random one does not walk).
TEST(Generator, FootPinningShiftsOnlyTheRootAndStopsPlantedFeet) {
  auto on = Generator<model::SmallPreset>::load(PAMOR_SHIPPED_MODEL);
  typename Generator<model::SmallPreset>::Options o;
  o.foot_pinning = false;
  auto off = Generator<model::SmallPreset>::load(PAMOR_SHIPPED_MODEL, o);
  ASSERT_TRUE(on->foot_pinning());
  ASSERT_FALSE(off->foot_pinning());
  for (auto* g : {on.get(), off.get()}) {
    g->set_prompt("walk");
    g->set_seed(5);
    g->reset(RobotPose<float>{Vec3<float>(0.0f, 0.0f, 0.793f), Quat<float>::Identity(), {}});
  }
  const G1Kinematics<double> fk;
  auto feet = [&](const RobotPose<float>& p, std::array<Vec3<double>, 2>& centre, std::array<double, 2>& height) {
    RobotPose<double> d;
    d.root_pos = p.root_pos.cast<double>();
    d.root_rot = p.root_rot.cast<double>();
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) d.q[j] = double(p.q[j]);
    LinkFrames<double> f;
    fk.links(d, f);
    for (std::size_t k = 0; k < 2; ++k) {
      centre[k] = Vec3<double>::Zero();
      for (const Vec3<double>& c : sole_points<double>()) centre[k] += f.links[kFootJoints[k]].apply(c) / 4.0;
      height[k] = sole_height(f.links[kFootJoints[k]]);
    }
  };
  double slide[2] = {0.0, 0.0};
  std::size_t contacts[2] = {0, 0};
  std::array<Vec3<double>, 2> prev_c[2];
  std::array<double, 2> prev_h[2];
  float largest = 0.0f;
  for (int k = 0; k < 25; ++k) {
    const Primitive& a = on->next();
    const Primitive& b = off->next();
    EXPECT_EQ(b.foot_pinning, 0.0f);
    largest = std::max(largest, a.foot_pinning);
    for (std::size_t r = 0; r < model::kFutureFrames; ++r) {
      ASSERT_EQ(std::memcmp(a.features[r].data(), b.features[r].data(), sizeof(float) * model::kFeatures), 0) << k << " " << r;
      EXPECT_EQ(a.frames[r].q, b.frames[r].q);
      // The orientation differs by a turn about the vertical only: the same pitch and roll.
      const YawPitchRoll<float> ea = yaw_pitch_roll<float>(a.frames[r].root_rot.toRotationMatrix());
      const YawPitchRoll<float> eb = yaw_pitch_roll<float>(b.frames[r].root_rot.toRotationMatrix());
      EXPECT_NEAR(ea.pitch, eb.pitch, 1e-5f) << k << " " << r;
      EXPECT_NEAR(ea.roll, eb.roll, 1e-5f) << k << " " << r;
      EXPECT_EQ(a.frames[r].root_pos.z(), b.frames[r].root_pos.z());
      const RobotPose<float>* poses[2] = {&a.frames[r], &b.frames[r]};
      for (int m = 0; m < 2; ++m) {
        std::array<Vec3<double>, 2> c;
        std::array<double, 2> h;
        feet(*poses[m], c, h);
        if (k > 0 || r > 0)
          for (std::size_t f = 0; f < 2; ++f)
            if (h[f] < 0.03 && prev_h[m][f] < 0.03) {
              slide[m] += (c[f] - prev_c[m][f]).head<2>().norm() * 20.0;
              ++contacts[m];
            }
        prev_c[m] = c, prev_h[m] = h;
      }
    }
  }
  ASSERT_GT(contacts[0], 50u);
  ASSERT_GT(contacts[1], 50u);
  const double mean_on = slide[0] / double(contacts[0]), mean_off = slide[1] / double(contacts[1]);
  std::printf("foot slide in contact: %.3f m/s pinned, %.3f m/s as decoded; largest shift %.4f m a frame\n", mean_on, mean_off,
              double(largest));
  EXPECT_GT(largest, 0.0f);
  EXPECT_LE(largest, StanceFootPinning<float>::kMaxShift + 1e-6f);
  EXPECT_LT(mean_on, 0.75 * mean_off);  // measured 0.433 vs 0.669 m/s: moving the whole body cannot undo feet drifting apart
}

// The boundary blend changes only the first frames of each primitive, continues the motion across
// the boundary (frame 0 = the previous two frames extrapolated, where no limit clamps it), and lowers
// the jerk that spans boundaries; the model's features are the same with it on or off.
TEST(Generator, BoundaryBlendSmoothsOnlyTheStartOfEachPrimitive) {
  auto on = open<model::TinyPreset>(model_dir("tiny"));
  typename Generator<model::TinyPreset>::Options o;
  o.tokenizer_merges = kMerges;
  o.boundary_blend_frames = 0;
  o.ground_correction = false;
  o.foot_pinning = false;
  o.smoothing_hz = 0.0;  // the filter would spread the blend over every frame: checked on its own below
  auto off = Generator<model::TinyPreset>::load(model_dir("tiny"), o);
  on->set_ground_correction(false);
  on->set_foot_pinning(false);
  on->set_smoothing(0.0, 0.0);
  ASSERT_EQ(on->boundary_blend_frames(), 8u);  // the default: the whole primitive
  on->set_boundary_blend_frames(4);             // so that frames 4..7 can be checked untouched
  ASSERT_EQ(off->boundary_blend_frames(), 0u);
  for (auto* g : {on.get(), off.get()}) {
    g->set_prompt("walk");
    g->set_seed(9);
    g->reset(RobotPose<float>{Vec3<float>(0.0f, 0.0f, 0.793f), Quat<float>::Identity(), {}});
  }
  std::vector<RobotPose<float>> a, b;
  std::size_t predicted = 0;
  for (int k = 0; k < 20; ++k) {
    const Primitive& pa = on->next();
    const Primitive& pb = off->next();
    EXPECT_EQ(pb.boundary_offset, 0.0f);
    for (std::size_t r = 0; r < model::kFutureFrames; ++r) {
      ASSERT_EQ(std::memcmp(pa.features[r].data(), pb.features[r].data(), sizeof(float) * model::kFeatures), 0) << k << " " << r;
      if (r >= 4) {
        EXPECT_EQ(pa.frames[r].q, pb.frames[r].q) << k << " " << r;
      }
    }
    if (k > 0) {
      const std::size_t n = a.size();
      for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
        const float lo = float(g1::kJoints[j].lower), hi = float(g1::kJoints[j].upper);
        const float want = 2.0f * a[n - 1].q[j] - a[n - 2].q[j];
        if (want > lo && want < hi) {
          EXPECT_NEAR(pa.frames[0].q[j], want, 1e-5f) << k << " joint " << j;
          ++predicted;
        }
      }
    }
    a.insert(a.end(), pa.frames.begin(), pa.frames.end());
    b.insert(b.end(), pb.frames.begin(), pb.frames.end());
  }
  EXPECT_GT(predicted, 100u);
  // Third differences whose window spans a boundary (frames 8k-2 .. 8k+1 and the two after).
  auto boundary_jerk = [](const std::vector<RobotPose<float>>& m) {
    double sum = 0.0;
    for (std::size_t i = 8; i + 3 < m.size(); ++i) {
      const std::size_t last = (i + 3) % 8;
      if (last > 2) continue;
      for (std::size_t j = 0; j < g1::kNumJoints; ++j)
        sum += std::abs(double(m[i + 3].q[j]) - 3.0 * m[i + 2].q[j] + 3.0 * m[i + 1].q[j] - double(m[i].q[j]));
    }
    return sum;
  };
  const double ja = boundary_jerk(a), jb = boundary_jerk(b);
  std::printf("boundary jerk (sum of |third differences| spanning a boundary): blend %.3f, none %.3f\n", ja, jb);
  EXPECT_LT(ja, 0.8 * jb);
}

// The smoothing filter is on by default, changes only the emitted poses (the features and hence the
// model's history are the same with it off), emits exactly what the filter makes of the unfiltered
// stream, and lowers the joint jerk.
TEST(Generator, SmoothingFiltersOnlyTheEmittedPoses) {
  // The shipped model: the filter's speed gain is tuned to trained motion (the tiny random model's
  // joints move so fast that most of them pass straight through).
  using G = Generator<model::SmallPreset>;
  auto on = G::load(PAMOR_SHIPPED_MODEL);
  G::Options o;
  o.smoothing_hz = 0.0;
  auto off = G::load(PAMOR_SHIPPED_MODEL, o);
  EXPECT_EQ(on->smoothing_hz(), G::kDefaultSmoothingHz);
  EXPECT_EQ(on->smoothing_speed_gain(), G::kDefaultSmoothingSpeedGain);
  EXPECT_EQ(off->smoothing_hz(), 0.0);
  const RobotPose<float> start{Vec3<float>(0.0f, 0.0f, 0.793f), Quat<float>::Identity(), {}};
  for (auto* g : {on.get(), off.get()}) {
    g->set_ground_correction(false);  // the lift and the pinning act on each frame after the filter
    g->set_foot_pinning(false);
    g->set_prompt("wave right hand");
    g->set_arousal(0.8f);
    g->set_seed(5);
    g->reset(start);
  }
  PoseSmoother<float> reference;
  reference.configure(G::kDefaultSmoothingHz, 20.0, G::kDefaultSmoothingSpeedGain);
  reference.reset(start);
  std::vector<RobotPose<float>> a, b;
  for (int k = 0; k < 15; ++k) {
    const Primitive& pa = on->next();
    const Primitive& pb = off->next();
    for (std::size_t r = 0; r < model::kFutureFrames; ++r) {
      ASSERT_EQ(std::memcmp(pa.features[r].data(), pb.features[r].data(), sizeof(float) * model::kFeatures), 0) << k << " " << r;
      RobotPose<float> want = pb.frames[r];
      reference.apply(want);
      ASSERT_EQ(pa.frames[r].q, want.q) << k << " " << r;
      ASSERT_EQ(pa.frames[r].root_pos, want.root_pos) << k << " " << r;
    }
    a.insert(a.end(), pa.frames.begin(), pa.frames.end());
    b.insert(b.end(), pb.frames.begin(), pb.frames.end());
  }
  auto jerk_median = [](const std::vector<RobotPose<float>>& m) {
    std::vector<double> d;
    for (std::size_t i = 0; i + 3 < m.size(); ++i)
      for (std::size_t j = 0; j < g1::kNumJoints; ++j)
        d.push_back(std::abs(double(m[i + 3].q[j]) - 3.0 * m[i + 2].q[j] + 3.0 * m[i + 1].q[j] - double(m[i].q[j])));
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    return d[d.size() / 2] * 8000.0;  // rad/s^3 at 20 Hz
  };
  const double ja = jerk_median(a), jb = jerk_median(b);
  std::printf("joint jerk median: smoothed %.2f, unsmoothed %.2f rad/s^3\n", ja, jb);
  EXPECT_LT(ja, 0.65 * jb);  // 0.48 here; 2.6-3.5 x lower on the 60 s rollouts of docs/results.md
  // Switched off while moving: from the next frame on, the stream is the unfiltered one again.
  on->set_smoothing(0.0, 0.0);
  off->set_smoothing(0.0, 0.0);
  const Primitive& pa = on->next();
  const Primitive& pb = off->next();
  EXPECT_EQ(pa.frames[3].q, pb.frames[3].q);
}

// Two threads split the big Linears' output rows; every number must come out exactly as on one.
template <class Preset> void threads_bit_identical(const char* preset) {
  auto a = open_threads<Preset>(model_dir(preset), 1);
  auto b = open_threads<Preset>(model_dir(preset), 2);
  for (auto* g : {a.get(), b.get()}) {
    g->set_prompt("wave right hand");
    g->set_valence(0.6f);
    g->set_arousal(-0.3f);
    g->set_seed(77);
    g->reset(RobotPose<float>{});
  }
  for (int p = 0; p < 4; ++p) {
    const Primitive& x = a->next();
    const Primitive& y = b->next();
    EXPECT_EQ(std::memcmp(x.features.data(), y.features.data(), sizeof x.features), 0) << preset << " primitive " << p;
    for (std::size_t r = 0; r < 8; ++r) EXPECT_EQ(std::memcmp(x.frames[r].q.data(), y.frames[r].q.data(), sizeof x.frames[r].q), 0);
  }
  EXPECT_EQ(std::memcmp(a->encode_prompt("jump twice").values.data(), b->encode_prompt("jump twice").values.data(),
                        sizeof(PromptEmbedding::values)),
            0);
}

TEST(Generator, TwoThreadsSameBitsAsOneTiny) { threads_bit_identical<model::TinyPreset>("tiny"); }
TEST(Generator, TwoThreadsSameBitsAsOneSmall) { threads_bit_identical<model::SmallPreset>("small"); }

TEST(Generator, SameSeedSameOutputBitForBit) {
  auto a = open<model::TinyPreset>(model_dir("tiny"));
  auto b = open<model::TinyPreset>(model_dir("tiny"));
  for (auto* g : {a.get(), b.get()}) {
    g->set_prompt("bow");
    g->set_valence(-0.4f);
    g->set_seed(1234);
    RobotPose<float> start;
    start.root_pos = {1.0f, 2.0f, 0.79f};
    g->reset(start);
  }
  for (int p = 0; p < 3; ++p) {
    const Primitive& x = a->next();
    const Primitive& y = b->next();
    EXPECT_EQ(std::memcmp(x.features.data(), y.features.data(), sizeof x.features), 0) << p;
    for (std::size_t r = 0; r < 8; ++r) {
      EXPECT_EQ(x.frames[r].root_pos, y.frames[r].root_pos);
      EXPECT_EQ(std::memcmp(x.frames[r].q.data(), y.frames[r].q.data(), sizeof x.frames[r].q), 0);
    }
  }
  // A different seed gives a different primitive.
  a->set_seed(1);
  b->set_seed(2);
  EXPECT_NE(std::memcmp(a->next().features.data(), b->next().features.data(), sizeof(a->next().features)), 0);
}

TEST(Generator, LiveCommandsAreClampedOrRefused) {
  auto gen = open<model::TinyPreset>(model_dir("tiny"));
  EXPECT_TRUE(gen->set_valence(3.0f));
  EXPECT_EQ(gen->valence(), 1.0f);
  EXPECT_TRUE(gen->set_arousal(-7.0f));
  EXPECT_EQ(gen->arousal(), -1.0f);
  EXPECT_FALSE(gen->set_valence(std::nanf("")));
  EXPECT_EQ(gen->valence(), 1.0f);
  EXPECT_FALSE(gen->set_arousal(INFINITY));
  EXPECT_FALSE(gen->set_guidance({NAN, 1.0f, 1.0f}));
  EXPECT_TRUE(gen->set_guidance({50.0f, -1.0f, 2.0f}));
  EXPECT_EQ(gen->guidance().text, 20.0f);
  EXPECT_EQ(gen->guidance().valence, 0.0f);
  // The guidance variants: clamped as the weights are; a non-finite rescale rejects the whole set.
  EXPECT_EQ(gen->guidance().affect_steps, 10);
  EXPECT_EQ(gen->guidance().rescale, 0.0f);
  EXPECT_TRUE(gen->set_guidance({5.0f, 2.0f, 2.0f, 0, 1.5f}));
  EXPECT_EQ(gen->guidance().affect_steps, 1);
  EXPECT_EQ(gen->guidance().rescale, 1.0f);
  EXPECT_TRUE(gen->set_guidance({5.0f, 2.0f, 2.0f, 99, -0.5f}));
  EXPECT_EQ(gen->guidance().affect_steps, 10);
  EXPECT_EQ(gen->guidance().rescale, 0.0f);
  EXPECT_TRUE(gen->set_guidance({5.0f, 2.0f, 2.0f, 4, 0.25f}));
  EXPECT_FALSE(gen->set_guidance({5.0f, 2.0f, 2.0f, 3, NAN}));
  EXPECT_FALSE(gen->set_guidance({5.0f, 2.0f, 2.0f, 3, INFINITY}));
  EXPECT_EQ(gen->guidance().affect_steps, 4);
  EXPECT_EQ(gen->guidance().rescale, 0.25f);
  EXPECT_EQ(gen->guidance().text, 5.0f);
  // Output joint angles are always inside the URDF limits.
  gen->set_prompt("jump");
  gen->reset(RobotPose<float>{});
  for (int p = 0; p < 3; ++p) {
    const Primitive& out = gen->next();
    for (const auto& f : out.frames)
      for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
        EXPECT_GE(f.q[j], float(g1::kJoints[j].lower));
        EXPECT_LE(f.q[j], float(g1::kJoints[j].upper));
      }
  }
  EXPECT_THROW(gen->set_prompt(std::string("caf\xC3", 4)), Error);  // invalid UTF-8 is a clear error
}

// --- lifecycle and threading (docs/api.md) ------------------------------------------------------

bool same_frames(const Primitive& a, const Primitive& b) {
  for (std::size_t r = 0; r < model::kFutureFrames; ++r) {
    if (a.frames[r].root_pos != b.frames[r].root_pos || a.frames[r].root_rot.coeffs() != b.frames[r].root_rot.coeffs() ||
        a.frames[r].q != b.frames[r].q)
      return false;
  }
  return true;
}

bool holds(const Primitive& p, const RobotPose<float>& pose) {
  for (const RobotPose<float>& f : p.frames)
    if (f.root_pos != pose.root_pos || f.root_rot.coeffs() != pose.root_rot.coeffs() || f.q != pose.q) return false;
  for (const FeatureFrame<float>& f : p.features)
    for (float x : f)
      if (x != 0.0f) return false;
  return true;
}

// Until it has a prompt and a start, next() generates nothing: the status says what is missing and
// the frames hold the start pose (the nominal standing pose before any reset); it allocates
// nothing, draws no noise and leaves the rollout that follows as if it had not been called.
TEST(GeneratorLifecycle, NextBeforeAPromptAndAStartGeneratesNothing) {
  auto gen = open<model::TinyPreset>(model_dir("tiny"));
  EXPECT_FALSE(gen->ready());
  RobotPose<float> standing;
  standing.root_pos = Vec3<float>(0.0f, 0.0f, 0.793f);
  {
    test::NoAllocationScope scope;
    const Primitive& p = gen->next();
    EXPECT_EQ(scope.count(), 0);
    EXPECT_EQ(p.status, PrimitiveStatus::no_start_pose);
    EXPECT_FALSE(p.generated());
    EXPECT_EQ(p.index, 0u);
    EXPECT_TRUE(holds(p, standing));
  }
  gen->set_prompt("walk");
  EXPECT_FALSE(gen->ready());
  EXPECT_EQ(gen->next().status, PrimitiveStatus::no_start_pose);

  // The other order: a start first, then the frames hold that start.
  auto other = open<model::TinyPreset>(model_dir("tiny"));
  RobotPose<float> start;
  start.root_pos = Vec3<float>(1.0f, -2.0f, 0.78f);
  start.root_rot = Quat<float>(Eigen::AngleAxisf(0.5f, Vec3<float>::UnitZ()));
  start.q[3] = 0.3f;
  ASSERT_TRUE(other->reset(start));
  EXPECT_FALSE(other->ready());
  const Primitive& held = other->next();
  EXPECT_EQ(held.status, PrimitiveStatus::no_prompt);
  EXPECT_TRUE(holds(held, start));
  other->next();

  // Once ready, the rollout is bit for bit that of a generator that was never asked too early.
  auto fresh = open<model::TinyPreset>(model_dir("tiny"));
  for (auto* g : {gen.get(), other.get(), fresh.get()}) {
    g->set_prompt("walk");
    g->set_seed(5);
    ASSERT_TRUE(g->reset(start));
    EXPECT_TRUE(g->ready());
  }
  for (int k = 0; k < 2; ++k) {
    const Primitive& a = gen->next();
    const Primitive& b = other->next();
    const Primitive& c = fresh->next();
    EXPECT_EQ(a.status, PrimitiveStatus::generated);
    EXPECT_TRUE(a.generated());
    EXPECT_EQ(a.index, std::uint64_t(k));
    EXPECT_TRUE(same_frames(a, c)) << k;
    EXPECT_TRUE(same_frames(b, c)) << k;
  }
}

// A start that is not a pose is refused and changes nothing: the generator stays as it was.
TEST(GeneratorLifecycle, NonFiniteStartsAreRefused) {
  auto gen = open<model::TinyPreset>(model_dir("tiny"));
  gen->set_prompt("walk");
  RobotPose<float> bad;
  bad.q[7] = NAN;
  EXPECT_FALSE(gen->reset(bad));
  bad = RobotPose<float>{};
  bad.root_rot = Quat<float>(0.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_FALSE(gen->reset(bad));
  bad = RobotPose<float>{};
  bad.root_pos.x() = INFINITY;
  EXPECT_FALSE(gen->reset(bad));
  FeatureFrame<float> h{};
  h[feature::kCosRoll] = h[feature::kCosPitch] = 1.0f;
  h[feature::kHeight] = 0.79f;
  FeatureFrame<float> nan_frame = h;
  nan_frame[20] = NAN;
  EXPECT_FALSE(gen->reset_from_features(h, nan_frame, HeadingState<float>{}));
  EXPECT_FALSE(gen->reset_from_features(h, h, HeadingState<float>{0.0f, NAN, 0.0f}));
  EXPECT_FALSE(gen->ready());
  EXPECT_EQ(gen->next().status, PrimitiveStatus::no_start_pose);

  // A feature start holds the pose of its second frame at the given heading.
  EXPECT_TRUE(gen->reset_from_features(h, h, HeadingState<float>{2.0f, 3.0f, 0.0f}));
  EXPECT_TRUE(gen->ready());
  auto fresh = open<model::TinyPreset>(model_dir("tiny"));
  ASSERT_TRUE(fresh->reset_from_features(h, h, HeadingState<float>{2.0f, 3.0f, 0.0f}));
  const Primitive& p = fresh->next();
  EXPECT_EQ(p.status, PrimitiveStatus::no_prompt);
  EXPECT_NEAR(p.frames[0].root_pos.x(), 2.0f, 1e-6f);
  EXPECT_NEAR(p.frames[0].root_pos.y(), 3.0f, 1e-6f);
  EXPECT_NEAR(p.frames[0].root_pos.z(), 0.79f, 1e-6f);
}

// Live commands: out of range is clamped, non-finite is refused with the previous value kept, and
// the next primitive reports how many of each it saw since the one before.
TEST(GeneratorLifecycle, LiveCommandsAreReportedInTheNextPrimitive) {
  auto gen = open<model::TinyPreset>(model_dir("tiny"));
  gen->set_prompt("walk");
  gen->reset(RobotPose<float>{Vec3<float>(0.0f, 0.0f, 0.793f), Quat<float>::Identity(), {}});
  EXPECT_TRUE(gen->set_valence(0.4f));
  EXPECT_TRUE(gen->set_arousal(-0.2f));
  const Primitive& a = gen->next();
  EXPECT_EQ(a.clamped_commands, 0u);
  EXPECT_EQ(a.refused_commands, 0u);
  EXPECT_EQ(a.valence, 0.4f);
  EXPECT_EQ(a.arousal, -0.2f);

  EXPECT_FALSE(gen->set_valence(std::nanf("")));
  EXPECT_FALSE(gen->set_arousal(-INFINITY));
  EXPECT_TRUE(gen->set_valence(1.5f));
  EXPECT_FALSE(gen->set_guidance({NAN, 2.0f, 2.0f}));
  const Primitive& b = gen->next();
  EXPECT_EQ(b.refused_commands, 3u);
  EXPECT_EQ(b.clamped_commands, 1u);
  EXPECT_EQ(b.valence, 1.0f);   // clamped
  EXPECT_EQ(b.arousal, -0.2f);  // refused: the previous value
  EXPECT_TRUE(b.generated());
  for (const auto& f : b.frames) {
    EXPECT_TRUE(f.root_pos.allFinite());
    for (float q : f.q) EXPECT_TRUE(std::isfinite(q));
  }

  EXPECT_TRUE(gen->set_guidance({30.0f, 2.0f, 2.0f}));
  EXPECT_TRUE(gen->set_arousal(-1.0f));  // in range: not counted
  const Primitive& c = gen->next();
  EXPECT_EQ(c.clamped_commands, 1u);
  EXPECT_EQ(c.refused_commands, 0u);
  const Primitive& d = gen->next();  // nothing since the previous one
  EXPECT_EQ(d.clamped_commands, 0u);
  EXPECT_EQ(d.refused_commands, 0u);
}

// The threading contract: encode_prompt() on a second thread while the control thread generates
// (with a worker pool, so three threads run at once), the embeddings handed over through a
// one-slot mailbox and applied with set_prompt_embedding(); set_prompt() on the control thread
// meanwhile. Run under ThreadSanitizer, this must be race-free by design.
TEST(GeneratorLifecycle, EncodesOnAnotherThreadWhileTheControlThreadGenerates) {
  auto gen = open_threads<model::SmallPreset>(model_dir("small"), 2);
  gen->set_prompt("walk");
  gen->set_seed(8);
  gen->reset(RobotPose<float>{Vec3<float>(0.0f, 0.0f, 0.793f), Quat<float>::Identity(), {}});
  const std::vector<std::string> prompts = {"wave right hand", "bow", "jump twice", "walk forward", "wave left hand", "kick"};

  struct Mailbox {
    PromptEmbedding embedding;
    std::atomic<bool> full{false};
  } mailbox;
  std::vector<PromptEmbedding> sent;
  std::atomic<bool> done{false};
  std::thread encoder([&] {
    for (const std::string& prompt : prompts) {
      const PromptEmbedding e = gen->encode_prompt(prompt);
      gen->check_prompt(prompt);       // any thread, too
      EXPECT_EQ(gen->threads(), 2u);  // fixed at construction: any thread
      while (mailbox.full.load(std::memory_order_acquire)) std::this_thread::yield();
      mailbox.embedding = e;
      mailbox.full.store(true, std::memory_order_release);
      sent.push_back(e);
    }
    done.store(true, std::memory_order_release);
  });
  std::vector<PromptEmbedding> received;
  int primitives = 0;
  for (;;) {
    const bool finished = done.load(std::memory_order_acquire);
    if (mailbox.full.load(std::memory_order_acquire)) {
      gen->set_prompt_embedding(mailbox.embedding);
      received.push_back(mailbox.embedding);
      mailbox.full.store(false, std::memory_order_release);
    }
    if (primitives % 3 == 1) gen->set_prompt(primitives % 2 ? "bow" : "walk");  // the control thread may encode too
    const Primitive& p = gen->next();
    ++primitives;
    EXPECT_TRUE(p.generated());
    for (const auto& f : p.frames) EXPECT_TRUE(f.root_pos.allFinite());
    if (finished && !mailbox.full.load(std::memory_order_acquire)) break;
  }
  encoder.join();
  ASSERT_EQ(received.size(), prompts.size());
  // Encoded on another thread, and without the pool: the same bits as on this one, from a
  // generator of one thread.
  auto one = open_threads<model::SmallPreset>(model_dir("small"), 1);
  for (std::size_t i = 0; i < prompts.size(); ++i) {
    EXPECT_EQ(std::memcmp(received[i].values.data(), sent[i].values.data(), sizeof(PromptEmbedding::values)), 0) << i;
    EXPECT_EQ(std::memcmp(received[i].values.data(), one->encode_prompt(prompts[i]).values.data(), sizeof(PromptEmbedding::values)), 0)
        << prompts[i];
  }
  std::printf("%d primitives generated while %zu prompts were encoded on another thread\n", primitives, prompts.size());
}

// A compact vocabulary (as the shipped model has; the fixture keeps the tokens of "a photo of a cat"
// and "wave right hand"): the words outside it are named, and refused with strict prompts; a full
// CLIP vocabulary knows every word.
TEST(Generator, PromptWordsOutsideTheVocabulary) {
  using Words = std::vector<std::string>;
  auto full = open<model::TinyPreset>(model_dir("tiny"));
  EXPECT_EQ(full->check_prompt("juggle flaming torches"), Words{});
  auto compact = open<model::TinyPreset>(model_dir("tiny-compact"));
  EXPECT_EQ(compact->check_prompt("wave right hand"), Words{});
  EXPECT_EQ(compact->check_prompt("  WAVE Right hand "), Words{});  // cleaned and lower-cased as the tokenizer does
  EXPECT_EQ(compact->check_prompt("juggle flaming torches"), (Words{"juggle", "flaming", "torches"}));
  EXPECT_EQ(compact->check_prompt("wave the right hand, the cat"), (Words{"the", ","}));  // each word once
  EXPECT_EQ(compact->check_prompt(""), Words{});
  EXPECT_THROW(compact->check_prompt(std::string("caf\xC3", 4)), Error);
  compact->set_prompt("juggle right hand");  // not strict: encoded all the same

  typename Generator<model::TinyPreset>::Options o;
  o.tokenizer_merges = kMerges;
  o.strict_prompts = true;
  auto strict = Generator<model::TinyPreset>::load(model_dir("tiny-compact"), o);
  strict->set_prompt("wave right hand");
  try {
    strict->set_prompt("juggle right hand");
    ADD_FAILURE() << "a strict generator took an unknown word";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not in the model's vocabulary: juggle"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::memcmp(strict->encode_prompt("wave right hand").values.data(), compact->encode_prompt("wave right hand").values.data(),
                        sizeof(PromptEmbedding::values)),
            0);
}

// Damaged model folders are refused with the file named; nothing is half-loaded.
class DamagedModel : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/pamor_model_XXXXXX";
    dir_ = mkdtemp(tmpl);
    ASSERT_EQ(std::system(("cp " + model_dir("tiny") + "/* " + dir_).c_str()), 0);
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  std::string error() {
    try {
      open<model::TinyPreset>(dir_);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ + "/" + name, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ + "/" + name, std::ios::binary) << text; }
  std::string dir_;
};

// The manifest's optional "actions": read when present, a clear error when malformed.
TEST_F(DamagedModel, ActionsAreOptionalAndChecked) {
  EXPECT_TRUE(model::ModelFolder::open(dir_).actions.empty());
  const std::string manifest = read("manifest.json");
  const std::string base = manifest.substr(0, manifest.rfind('}'));
  write("manifest.json", base + R"(, "actions": [{"name": "wave", "prompts": ["wave right hand", "wave"], "segments": 3}]})");
  const model::ModelFolder f = model::ModelFolder::open(dir_);
  ASSERT_EQ(f.actions.size(), 1u);
  EXPECT_EQ(f.actions[0].name, "wave");
  EXPECT_EQ(f.actions[0].prompts, (std::vector<std::string>{"wave right hand", "wave"}));
  for (const auto& [actions, message] : std::vector<std::pair<std::string, std::string>>{
           {R"({"name": "wave"})", "\"actions\" must be an array"},
           {R"([{"prompts": ["wave"]}])", "actions[0]: needs a non-empty \"name\""},
           {R"([{"name": "wave", "prompts": ["wave"]}, {"name": "bow", "prompts": []}])", "actions[1] (bow): needs \"prompts\""},
           {R"([{"name": "bow", "prompts": ["bow", 3]}])", "every prompt must be a non-empty string"}}) {
    write("manifest.json", base + ", \"actions\": " + actions + "}");
    EXPECT_NE(error().find("manifest.json: "), std::string::npos) << error();
    EXPECT_NE(error().find(message), std::string::npos) << actions << ": " << error();
  }
}

// The manifest's optional guidance variants: absent, the defaults; valid, the model's default
// guidance; out of range or of the wrong type, a clear error naming the manifest.
TEST_F(DamagedModel, GuidanceVariantsAreOptionalAndChecked) {
  const std::string manifest = read("manifest.json");
  const json::Value parsed = json::parse(manifest, "manifest");
  ASSERT_TRUE(parsed.at("diffusion").at("guidance").find("affect_steps"));  // export writes them always
  // Without them (as older folders are): the defaults.
  auto with_guidance = [&](const std::string& extra) {
    const std::string key = "\"guidance\": {";
    const std::size_t at = manifest.find(key);
    const std::size_t end = manifest.find('}', at);
    EXPECT_NE(at, std::string::npos);
    return manifest.substr(0, at) + key + "\"text\": 5.0, \"valence\": 2.0, \"arousal\": 2.0" + extra + manifest.substr(end);
  };
  write("manifest.json", with_guidance(""));
  {
    const model::ModelFolder f = model::ModelFolder::open(dir_);
    EXPECT_EQ(f.default_guidance.affect_steps, 10);
    EXPECT_EQ(f.default_guidance.rescale, 0.0f);
    EXPECT_EQ(f.default_guidance.text, 5.0f);
  }
  write("manifest.json", with_guidance(", \"affect_steps\": 4, \"rescale\": 0.7"));
  {
    const model::ModelFolder f = model::ModelFolder::open(dir_);
    EXPECT_EQ(f.default_guidance.affect_steps, 4);
    EXPECT_EQ(f.default_guidance.rescale, 0.7f);
    auto gen = open<model::TinyPreset>(dir_);
    EXPECT_EQ(gen->guidance().affect_steps, 4);  // the generator starts with the model's defaults
    EXPECT_EQ(gen->guidance().rescale, 0.7f);
  }
  for (const auto& [extra, message] : std::vector<std::pair<std::string, std::string>>{
           {", \"affect_steps\": 0", "diffusion.guidance.affect_steps must be a whole number in [1, 10]"},
           {", \"affect_steps\": 11", "diffusion.guidance.affect_steps must be a whole number in [1, 10]"},
           {", \"affect_steps\": 2.5", "diffusion.guidance.affect_steps must be a whole number in [1, 10]"},
           {", \"affect_steps\": \"3\"", "diffusion.guidance.affect_steps must be a whole number in [1, 10]"},
           {", \"rescale\": -0.1", "diffusion.guidance.rescale must be a number in [0, 1]"},
           {", \"rescale\": 1.5", "diffusion.guidance.rescale must be a number in [0, 1]"},
           {", \"rescale\": true", "diffusion.guidance.rescale must be a number in [0, 1]"}}) {
    write("manifest.json", with_guidance(extra));
    EXPECT_NE(error().find("manifest.json: " + message), std::string::npos) << extra << ": " << error();
  }
}

TEST_F(DamagedModel, FlippedByteFailsTheDigest) {
  std::string bytes = read("prior_text.safetensors");
  bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x10);
  write("prior_text.safetensors", bytes);
  EXPECT_NE(error().find("prior_text.safetensors: SHA-256 does not match"), std::string::npos) << error();
}

TEST_F(DamagedModel, MissingAndMalformedManifest) {
  std::remove((dir_ + "/manifest.json").c_str());
  EXPECT_NE(error().find("manifest.json: cannot open"), std::string::npos) << error();
  write("manifest.json", "{\"format\": \"pamor\", ");
  EXPECT_NE(error().find("manifest.json"), std::string::npos) << error();
}

TEST_F(DamagedModel, WrongPresetIsNamed) {
  typename Generator<model::SmallPreset>::Options o;
  o.tokenizer_merges = kMerges;
  try {
    Generator<model::SmallPreset>::load(dir_, o);
    FAIL() << "a tiny model loaded as small";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("this build expects 256"), std::string::npos) << e.what();
  }
}

TEST_F(DamagedModel, PathsOutsideTheFolderAreRefused) {
  std::string m = read("manifest.json");
  const std::string from = "\"mvae\": \"mvae.safetensors\"";
  ASSERT_NE(m.find(from), std::string::npos);
  m.replace(m.find(from), from.size(), "\"mvae\": \"../mvae.safetensors\"");
  write("manifest.json", m);
  EXPECT_NE(error().find("is not a plain file name"), std::string::npos) << error();
}

TEST_F(DamagedModel, AffectPriorsAreOptional) {
  std::string m = read("manifest.json");
  const std::string line = "\"valence\": \"prior_valence.safetensors\",";
  ASSERT_NE(m.find(line), std::string::npos);
  m.erase(m.find(line), line.size());
  write("manifest.json", m);
  auto gen = open<model::TinyPreset>(dir_);
  EXPECT_FALSE(gen->has_prior(model::Condition::valence));
  EXPECT_TRUE(gen->has_prior(model::Condition::arousal));
  gen->set_prompt("walk");
  gen->reset(RobotPose<float>{});
  const Primitive& p = gen->next();
  EXPECT_TRUE(p.generated());
  EXPECT_EQ(p.index, 0u);
}

}  // namespace
