// The Player: 400 ms primitives in, a stream of frames at the caller's control rate out.
//
//   auto player = runtime::Player<model::SmallPreset>::load(dir, options);  // throws pamor::Error
//   runtime::CommandPort port = player->open_port();   // one per command source, before start()
//   player->start();                                    // first primitive, then the generation thread
//   loop at options.rate_hz: const StreamFrame& f = player->step();   // real-time
//
// Threads (the whole contract):
// - The control thread (the one that calls start(), step(), pop_telemetry(), status(), finished())
//   never allocates, locks, blocks or throws in step() and the queries.
// - The generation thread, owned by the player, is the only one that touches the Generator after
//   start(): it drains the command ports, applies them (a new prompt is tokenised and encoded there,
//   off the control thread), and generates the next primitive when the playhead is lead_s from the
//   end of the motion it has; it hands the primitive over through one of two preallocated slots
//   (an acquire/release flag each). It polls every millisecond when idle.
// - Each CommandPort has one producer thread of its own choosing (docs/runtime.md).
// Commands take effect in the first primitive generated after they are read, so at the next
// primitive boundary that is at least lead_s away; StreamFrame::command counts the commands in
// effect, so the frame where it changes is the one that shows them.
// Deadlines: the curve into knot n + 1 needs knot n + 2. If it is not there when the playhead
// reaches knot n (the next primitive is late), the stream holds: it ramps the velocity at knot n to
// zero over hold_ramp_s (state `starving`), counts one deadline miss, and when the primitive arrives
// it plays on from where it is, fading the offset between the held pose and the motion out over one
// primitive. An operator hold, a stop and the end of a reset are the same ramp and the same fade. A
// frame with a non-finite value is never emitted: the last good frame is repeated and counted.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "pamor/affect/cues.hpp"
#include "pamor/affect/va_labeller.hpp"
#include "pamor/generator.hpp"
#include "pamor/runtime/command_port.hpp"
#include "pamor/runtime/interpolation.hpp"
#include "pamor/runtime/spsc_queue.hpp"
#include "pamor/runtime/stream.hpp"
#include "pamor/runtime/transport.hpp"
#include "pamor/util/error.hpp"

namespace pamor::runtime {

inline constexpr double kKnotRate = 20.0;             ///< Hz: the model's frames
inline constexpr std::size_t kMaxCommandPorts = 4;

template <class Preset> class Player {
 public:
  struct Options {
    double rate_hz = 50.0;     ///< control rate, 20..1000
    double lead_s = 0.2;       ///< generate the next primitive this long before the motion runs out (> the slowest next())
    double hold_ramp_s = 0.1;  ///< velocity to zero over this long when holding
    std::string prompt;        ///< the first prompt (required)
    float valence = 0.0f, arousal = 0.0f;
    std::uint64_t seed = 1;
    typename Generator<Preset>::Options generator;
  };

  static std::unique_ptr<Player> load(const std::string& model_dir, const Options& o) {
    if (!(o.rate_hz >= 20.0 && o.rate_hz <= 1000.0)) throw Error("player: rate " + std::to_string(o.rate_hz) + " Hz is outside 20..1000");
    if (!(o.lead_s >= 0.05 && o.lead_s <= 0.35)) throw Error("player: lead " + std::to_string(o.lead_s) + " s is outside 0.05..0.35");
    if (!(o.hold_ramp_s >= 0.0 && o.hold_ramp_s <= 1.0)) throw Error("player: hold ramp must be in [0, 1] s");
    if (o.prompt.empty()) throw Error("player: a first prompt is required");
    std::unique_ptr<Player> p(new Player(o));
    p->gen_ = Generator<Preset>::load(model_dir, o.generator);
    p->gen_->set_prompt(o.prompt);  // throws for a strict prompt outside the vocabulary
    p->gen_->set_valence(o.valence);
    p->gen_->set_arousal(o.arousal);
    p->gen_->set_seed(o.seed);
    return p;
  }

  ~Player() { shutdown(); }
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  /// A producer end for one command source (at most kMaxCommandPorts, before start()).
  CommandPort open_port() {
    if (started_) throw Error("player: open command ports before start()");
    if (ports_open_ == kMaxCommandPorts) throw Error("player: at most " + std::to_string(kMaxCommandPorts) + " command ports");
    CommandQueue& q = (*queues_)[ports_open_++];
    return CommandPort(&q, &dropped_);
  }

  /// Tells `observer` of every command applied from now on (before start(); null: nobody).
  void observe_commands(CommandObserver* observer) {
    if (started_) throw Error("player: observe commands before start()");
    observer_ = observer;
  }

  /// Plays back recorded commands, each applied at its step, instead of the command ports' (whose
  /// commands are then counted as dropped). Before start(); `script` in the order it was applied.
  /// `starts` (by increasing primitive) places the primitives that end a hold at the frames where
  /// the recording played them, so that the stream holds exactly as long as it did then.
  void replay_commands(std::vector<AppliedCommand> script, std::vector<PrimitiveStart> starts = {}) {
    if (started_) throw Error("player: give the replayed commands before start()");
    for (std::size_t i = 1; i < script.size(); ++i)
      if (script[i].step < script[i - 1].step) throw Error("player: replayed commands out of step order");
    for (const AppliedCommand& c : script)
      if (c.step == 0 || validate(c.command) != CommandRejection::none)
        throw Error("player: a replayed command at step " + std::to_string(c.step) + " is not one a player applies");
    for (std::size_t i = 1; i < starts.size(); ++i)
      if (starts[i].primitive <= starts[i - 1].primitive) throw Error("player: replayed primitive starts out of order");
    script_ = std::move(script);
    starts_ = std::move(starts);
    replaying_ = true;
  }

  /// Generates the first primitive from the standing pose at the origin (on this thread) and starts
  /// the generation thread. Throws pamor::Error if called twice.
  void start() {
    if (started_) throw Error("player: already started");
    RobotPose<float> standing;
    standing.root_pos = Vec3<float>(0.0f, 0.0f, 0.793f);
    gen_->reset(standing);
    last_pose_[0] = last_pose_[1] = standing;
    generate_into(slots_[0], false);
    written_ = 1;
    started_ = true;
    current_.pose = standing;
    thread_ = std::thread([this] { generation_loop(); });
  }

  /// The next frame (control thread, real-time).
  const StreamFrame& step() noexcept {
    adopt_ready();
    MovingPose now = current_;
    const std::int64_t n = std::int64_t(std::floor(pos_));
    const bool have_curve = hold_ == Hold::none && knots_ >= 3 && n >= 1 && n + 2 < knots_;
    if (have_curve) {
      const float s = float(pos_ - double(n));
      now = catmull_rom(knot(n - 1).pose, knot(n).pose, knot(n + 1).pose, knot(n + 2).pose, s, float(1.0 / kKnotRate));
      meta_ = knot(n).meta;
      apply_fade(now);
      played_ = pos_;
      // The playhead from a whole count of ticks, so that knots land on the ticks they should
      // (0.4 knots a tick at 50 Hz, added up, would drift below them).
      ++ticks_;
      pos_ = pos_base_ + double(ticks_) * kKnotRate / opt_.rate_hz;
      fade_t_ += float(1.0 / opt_.rate_hz);
    } else {
      if (hold_ == Hold::none) {  // the motion ran out: a deadline miss, unless a hold or a stop is what comes next
        pos_base_ = pos_;
        ticks_ = 0;
        hold_ = Hold::starving;
        ++misses_;
        hold_from_ = current_;
        hold_t_ = 0.0f;
      }
      now = ramp_to_rest(hold_from_, hold_t_, float(opt_.hold_ramp_s));
      hold_t_ += float(1.0 / opt_.rate_hz);
    }
    if (!finite(now)) {
      ++non_finite_;
      now = current_;
    }
    current_ = now;
    frame_.sequence = sequence_++;
    frame_.t = double(frame_.sequence) / opt_.rate_hz;
    frame_.primitive = meta_.primitive;
    frame_.state = hold_ == Hold::none ? StreamState::playing
                   : hold_ == Hold::starving ? StreamState::starving
                   : hold_ == Hold::held ? StreamState::held
                                         : StreamState::stopped;
    frame_.pose = now.pose;
    frame_.qd = now.qd;
    frame_.valence = meta_.valence, frame_.arousal = meta_.arousal;
    frame_.valence_measured = meta_.valence_measured, frame_.arousal_measured = meta_.arousal_measured;
    frame_.command = meta_.commands;
    // Ask for the next primitive once the motion ahead is shorter than the lead.
    if (double(knots_) - 2.0 - pos_ <= opt_.lead_s * kKnotRate) want_.store(adopted_ + 1, std::memory_order_release);
    flush_telemetry();
    return frame_;
  }

  /// Telemetry of each primitive, once its first frame has been played (control thread).
  bool pop_telemetry(PrimitiveTelemetry& out) noexcept { return telemetry_.pop(out); }

  PlayerStatus status() const noexcept {
    PlayerStatus s;
    s.rate_hz = opt_.rate_hz;
    s.frames = sequence_;
    s.primitives = adopted_;
    s.deadline_misses = misses_;
    s.commands_applied = applied_.load(std::memory_order_relaxed);
    s.commands_rejected = rejected_.load(std::memory_order_relaxed);
    s.commands_dropped = dropped_.load(std::memory_order_relaxed);
    s.generation_ms_last = last_ms_, s.generation_ms_max = max_ms_;
    s.state = frame_.state;
    s.valence = meta_.valence, s.arousal = meta_.arousal;
    s.valence_measured = meta_.valence_measured, s.arousal_measured = meta_.arousal_measured;
    return s;
  }

  /// A stop command has been played out: the stream holds its last pose for good.
  bool finished() const noexcept { return hold_ == Hold::stopped && hold_t_ >= float(opt_.hold_ramp_s); }
  /// Frames that would have had a non-finite value and repeated the previous one instead.
  std::uint64_t non_finite_frames() const noexcept { return non_finite_; }

  /// The stream has asked for its next primitive and the generation thread has not handed it over
  /// yet. A caller that steps the player on simulated time, faster than real time, waits while this
  /// holds, so the primitive is there in time as it would be in real time (control thread). A held,
  /// stopped or paused player never fulfils it: wait with a timeout.
  bool generating() const noexcept {
    return want_.load(std::memory_order_acquire) > adopted_ && !slots_[adopted_ % 2].ready.load(std::memory_order_acquire);
  }

  /// Fault injection, for testing what a robot bridge does when the generator stalls: while paused
  /// the generation thread generates nothing, so the stream runs out and starves. Any thread.
  void pause_generation(bool paused) noexcept { paused_.store(paused, std::memory_order_release); }

  /// Stops and joins the generation thread (idempotent; the destructor calls it).
  void shutdown() {
    quit_.store(true, std::memory_order_release);
    if (thread_.joinable()) thread_.join();
  }

  const Generator<Preset>& generator() const { return *gen_; }
  double rate_hz() const noexcept { return opt_.rate_hz; }

 private:
  enum class Hold : std::uint8_t { none, starving, held, stopped };
  enum class SlotKind : std::uint8_t { motion, hold, stop };
  struct Meta {
    std::uint64_t primitive = 0, commands = 0;
    float valence = 0.0f, arousal = 0.0f, valence_measured = 0.0f, arousal_measured = 0.0f;
  };
  struct Knot {
    RobotPose<float> pose;
    Meta meta;
  };
  struct Slot {
    std::atomic<bool> ready{false};
    SlotKind kind = SlotKind::motion;
    bool restart = false;  // starts afresh (after a reset or a resume): entered with a fade from wherever the stream is
    std::array<RobotPose<float>, model::kFutureFrames> frames{};
    PrimitiveTelemetry telemetry;
    Meta meta;
  };
  static constexpr std::size_t kRing = 32;  // knots kept: the playing primitive, the next, and context (power of two)

  explicit Player(const Options& o) : opt_(o), queues_(std::make_unique<std::array<CommandQueue, kMaxCommandPorts>>()) {}

  Knot& knot(std::int64_t n) noexcept { return ring_[std::size_t(n) % kRing]; }  // n >= 0

  static bool finite(const MovingPose& m) noexcept {
    bool ok = m.pose.root_pos.allFinite() && m.pose.root_rot.coeffs().allFinite();
    for (float q : m.pose.q) ok = ok && std::isfinite(q);
    for (float v : m.qd) ok = ok && std::isfinite(v);
    return ok;
  }

  // --- control thread ------------------------------------------------------------------------------

  /// Takes the next slot if it is ready and its motion is needed: a continuation while playing
  /// (appended to the knots), anything once the stream holds.
  void adopt_ready() noexcept {
    Slot& slot = slots_[adopted_ % 2];
    if (!slot.ready.load(std::memory_order_acquire)) return;
    const std::int64_t n = std::int64_t(std::floor(pos_));
    const bool needed = hold_ != Hold::none || knots_ < 3 || n + 2 >= knots_ || double(knots_) - pos_ < 12.0;
    if (!needed) return;
    if (slot.kind != SlotKind::motion) {
      // Hold or stop: play out to the end of the motion we have, then ramp to rest there.
      if (hold_ == Hold::none && n + 2 < knots_) return;  // not yet at the end
      if (hold_ == Hold::none) hold_from_ = current_, hold_t_ = 0.0f;
      hold_ = slot.kind == SlotKind::stop ? Hold::stopped : Hold::held;
      meta_.commands = slot.meta.commands;
      release(slot);
      return;
    }
    if (hold_ == Hold::stopped) return;  // nothing after a stop
    if (replaying_ && hold_ != Hold::none && slot.restart && sequence_ < recorded_start(motions_taken_)) return;
    const bool was_holding = hold_ != Hold::none;
    if (slot.restart || knots_ == 0) {
      // Afresh: the new motion's knots only, entered with a fade from the pose the stream is at.
      knots_ = 0;
      pos_ = pos_base_ = 1.0;
      ticks_ = 0;
      knot(knots_++) = {slot.frames[0], slot.meta};  // its own first knot as the one before it
      begin_fade(slot.frames[0]);
      for (const RobotPose<float>& f : slot.frames) knot(knots_++) = {f, slot.meta};
    } else {
      // Knots are addressed modulo the ring: the live ones (one behind the playhead to the newest,
      // at most 12 + 8 + 1) always fit.
      for (const RobotPose<float>& f : slot.frames) knot(knots_++) = {f, slot.meta};
      if (was_holding) {  // after a late primitive: from the held pose into the motion at the playhead
        begin_fade(catmull_rom(knot(n - 1).pose, knot(n).pose, knot(n + 1).pose, knot(n + 2).pose, float(pos_ - double(n)),
                               float(1.0 / kKnotRate))
                       .pose);
      }
    }
    hold_ = Hold::none;
    ++motions_taken_;
    pending_[pending_count_ < pending_.size() ? pending_count_++ : pending_.size() - 1] = {slot.telemetry, knots_ - std::int64_t(model::kFutureFrames)};
    last_ms_ = slot.telemetry.generation_ms;
    max_ms_ = std::max(max_ms_, last_ms_);
    release(slot);
  }

  /// The frame where the recording started primitive p (0: not recorded). Binary search, no allocation.
  std::uint64_t recorded_start(std::uint64_t p) const noexcept {
    const auto it = std::lower_bound(starts_.begin(), starts_.end(), p,
                                     [](const PrimitiveStart& s, std::uint64_t x) { return s.primitive < x; });
    return it != starts_.end() && it->primitive == p ? it->first_frame : 0;
  }

  void release(Slot& slot) noexcept {
    slot.ready.store(false, std::memory_order_release);
    ++adopted_;
  }

  // The offset between where the stream is and where the new motion starts, faded out over one primitive.
  void begin_fade(const RobotPose<float>& target) noexcept {
    const RobotPose<float>& from = hold_ != Hold::none ? ramp_to_rest(hold_from_, hold_t_, float(opt_.hold_ramp_s)).pose : current_.pose;
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) fade_q_[j] = from.q[j] - target.q[j];
    fade_p_ = from.root_pos - target.root_pos;
    fade_r_ = (from.root_rot * target.root_rot.inverse()).normalized();
    fade_t_ = 0.0f;
    fading_ = true;
  }
  void apply_fade(MovingPose& m) noexcept {
    if (!fading_) return;
    const float T = float(model::kFutureFrames / kKnotRate);
    if (fade_t_ >= T) {
      fading_ = false;
      return;
    }
    const float u = fade_t_ / T;
    const float w = 1.0f - u * u * (3.0f - 2.0f * u), dw = -6.0f * u * (1.0f - u) / T;
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
      m.pose.q[j] = std::min(std::max(m.pose.q[j] + w * fade_q_[j], float(g1::kJoints[j].lower)), float(g1::kJoints[j].upper));
      m.qd[j] += dw * fade_q_[j];
    }
    m.pose.root_pos += w * fade_p_;
    m.root_velocity += dw * fade_p_;
    m.pose.root_rot = (Quat<float>::Identity().slerp(w, fade_r_) * m.pose.root_rot).normalized();
  }

  void flush_telemetry() noexcept {
    std::size_t keep = 0;
    for (std::size_t i = 0; i < pending_count_; ++i) {
      if (played_ >= double(pending_[i].first_knot) || hold_ != Hold::none) {
        PrimitiveTelemetry t = pending_[i].telemetry;
        t.first_sequence = frame_.sequence;
        t.deadline_misses = misses_;
        telemetry_.push(t);  // full (a consumer that never pops): the newest record is lost, never a frame
      } else {
        pending_[keep++] = pending_[i];
      }
    }
    pending_count_ = keep;
  }

  // --- generation thread ---------------------------------------------------------------------------

  void generation_loop() {
    bool holding = false, stopped = false;
    while (!quit_.load(std::memory_order_acquire)) {
      Slot& slot = slots_[written_ % 2];
      const bool wanted = want_.load(std::memory_order_acquire) > written_;
      if (stopped || slot.ready.load(std::memory_order_acquire) || !wanted || paused_.load(std::memory_order_acquire)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const Action a = drain_commands();
      bool restart = false;
      if (a.stop && !stopped) {
        emit_marker(slot, SlotKind::stop);
        stopped = true;
        continue;
      }
      if (a.hold && !holding) {
        emit_marker(slot, SlotKind::hold);
        holding = true;
        continue;
      }
      if (a.reset) {
        RobotPose<float> standing;
        const YawPitchRoll<float> e = yaw_pitch_roll<float>(last_pose_[1].root_rot.toRotationMatrix());
        standing.root_pos = Vec3<float>(last_pose_[1].root_pos.x(), last_pose_[1].root_pos.y(), 0.793f);
        standing.root_rot = Quat<float>(Eigen::AngleAxisf(e.yaw, Vec3<float>::UnitZ()));
        gen_->reset(standing);
        last_pose_[0] = last_pose_[1] = standing;
        restart = true;
        holding = false;
      } else if (holding) {
        if (!a.resume) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        // At rest about where the hold ramp brought the last motion; the control thread fades out the rest.
        MovingPose rest = resting_pose();
        gen_->reset(rest.pose);
        last_pose_[0] = last_pose_[1] = rest.pose;
        restart = true;
        holding = false;
      }
      generate_into(slot, restart);
      ++written_;
    }
  }

  struct Action {
    bool hold = false, resume = false, reset = false, stop = false;
  };

  /// Every queued command, in port order then arrival order; invalid ones are counted and dropped.
  /// When replaying: the script's commands up to this step instead, and the ports' are dropped.
  Action drain_commands() {
    Action a;
    Command c;
    for (std::size_t i = 0; i < ports_open_; ++i) {
      while ((*queues_)[i].pop(c)) {
        if (replaying_) dropped_.fetch_add(1, std::memory_order_relaxed);
        else apply(c, a);
      }
    }
    while (replaying_ && script_next_ < script_.size() && script_[script_next_].step <= written_) apply(script_[script_next_++].command, a);
    return a;
  }

  void apply(const Command& c, Action& a) {
    if (validate(c) != CommandRejection::none) {
      rejected_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    if (c.fields & kSetPrompt) {
      try {
        gen_->set_prompt(std::string(c.prompt.data()));
      } catch (const std::exception&) {  // strict prompts: words outside the vocabulary
        rejected_.fetch_add(1, std::memory_order_relaxed);
        return;  // refused whole: none of its other fields or its action is applied
      }
    }
    if (c.fields & kSetValence) gen_->set_valence(c.valence);
    if (c.fields & kSetArousal) gen_->set_arousal(c.arousal);
    if (c.fields & kSetGuidance) {
      diffusion::Guidance g = gen_->guidance();
      g.text = std::min(std::max(c.guidance[0], 0.0f), 20.0f);
      g.valence = std::min(std::max(c.guidance[1], 0.0f), 20.0f);
      g.arousal = std::min(std::max(c.guidance[2], 0.0f), 20.0f);
      gen_->set_guidance(g);
    }
    a.hold |= c.action == CommandAction::hold;
    a.resume |= c.action == CommandAction::resume;
    a.reset |= c.action == CommandAction::reset;
    a.stop |= c.action == CommandAction::stop;
    if (c.action == CommandAction::resume) a.hold = false;
    ++commands_;
    last_utime_ = c.utime;
    applied_.fetch_add(1, std::memory_order_relaxed);
    if (observer_) observer_->on_applied(AppliedCommand{written_, c});
  }

  void emit_marker(Slot& slot, SlotKind kind) noexcept {
    slot.kind = kind;
    slot.restart = false;
    slot.meta.commands = commands_;
    slot.ready.store(true, std::memory_order_release);
    ++written_;
  }

  MovingPose resting_pose() const noexcept {
    // The stream runs out just before the knot before the last (the curve into the last one needs a
    // knot after it) and ramps to rest from there: estimated from that knot and its Catmull-Rom velocity.
    MovingPose m;
    m.pose = last_pose_[0];
    const float rate = float(kKnotRate) * 0.5f;
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) m.qd[j] = (last_pose_[1].q[j] - before_last_.q[j]) * rate;
    m.root_velocity = (last_pose_[1].root_pos - before_last_.root_pos) * rate;
    return ramp_to_rest(m, 1e9f, float(opt_.hold_ramp_s));
  }

  void generate_into(Slot& slot, bool restart) {
    const auto t0 = std::chrono::steady_clock::now();
    const Primitive& p = gen_->next();
    const float ms = std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
    slot.kind = SlotKind::motion;
    slot.restart = restart;
    slot.frames = p.frames;
    // The labeller on what was generated: the two frames before it and its eight.
    double v = 0.0, a = 0.0;
    Keypoints<double> k2 = fk_.keypoints(to_double(last_pose_[0])), k1 = fk_.keypoints(to_double(last_pose_[1]));
    for (const RobotPose<float>& f : p.frames) {
      const RobotPose<double> d = to_double(f);
      const Keypoints<double> k0 = fk_.keypoints(d);
      const affect::VaLabel l = affect::label_frame(affect::cues_of_frame(k2, k1, k0, d.root_rot, kKnotRate), gen_->va_stats());
      v += l.v, a += l.a;
      k2 = k1, k1 = k0;
    }
    before_last_ = p.frames[model::kFutureFrames - 3];
    last_pose_[0] = p.frames[model::kFutureFrames - 2];
    last_pose_[1] = p.frames[model::kFutureFrames - 1];
    slot.meta.primitive = p.index;
    slot.meta.commands = commands_;
    slot.meta.valence = p.valence, slot.meta.arousal = p.arousal;
    slot.meta.valence_measured = float(v / double(model::kFutureFrames));
    slot.meta.arousal_measured = float(a / double(model::kFutureFrames));
    PrimitiveTelemetry& t = slot.telemetry;
    t.primitive = p.index;
    t.generation_ms = ms;
    t.valence = p.valence, t.arousal = p.arousal;
    t.valence_measured = slot.meta.valence_measured, t.arousal_measured = slot.meta.arousal_measured;
    t.clamped_joints = p.clamped_joints;
    t.commands = commands_;
    t.last_command_utime = last_utime_;
    slot.ready.store(true, std::memory_order_release);
  }

  static RobotPose<double> to_double(const RobotPose<float>& f) noexcept {
    RobotPose<double> d;
    d.root_pos = f.root_pos.cast<double>();
    d.root_rot = f.root_rot.cast<double>();
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) d.q[j] = double(f.q[j]);
    return d;
  }

  Options opt_;
  std::unique_ptr<Generator<Preset>> gen_;
  std::unique_ptr<std::array<CommandQueue, kMaxCommandPorts>> queues_;
  std::size_t ports_open_ = 0;
  std::atomic<std::uint64_t> dropped_{0}, applied_{0}, rejected_{0};
  std::array<Slot, 2> slots_;
  std::atomic<std::uint64_t> want_{1};
  std::atomic<bool> quit_{false}, paused_{false};
  std::thread thread_;
  bool started_ = false;

  // Generation thread (and start(), before it runs).
  std::uint64_t written_ = 0, commands_ = 0, last_utime_ = 0;
  RobotPose<float> last_pose_[2], before_last_;
  G1Kinematics<double> fk_;
  CommandObserver* observer_ = nullptr;
  std::vector<AppliedCommand> script_;
  std::vector<PrimitiveStart> starts_;  // read by the control thread; fixed before start()
  std::size_t script_next_ = 0;
  bool replaying_ = false;

  // Control thread.
  std::array<Knot, kRing> ring_{};
  std::int64_t knots_ = 0;
  double pos_ = 1.0;  // playhead in knots: the curve from knot floor(pos) to the next
  double pos_base_ = 1.0, played_ = 0.0;  // where the playhead was when it last (re)started; of the frame just emitted
  std::uint64_t ticks_ = 0;               // ticks played since then
  std::uint64_t adopted_ = 0, sequence_ = 0, misses_ = 0, non_finite_ = 0;
  std::uint64_t motions_taken_ = 0;  // motion slots adopted (markers not counted): PrimitiveStart::primitive
  Hold hold_ = Hold::none;
  MovingPose current_, hold_from_;
  float hold_t_ = 0.0f;
  bool fading_ = false;
  float fade_t_ = 0.0f;
  std::array<float, g1::kNumJoints> fade_q_{};
  Vec3<float> fade_p_ = Vec3<float>::Zero();
  Quat<float> fade_r_ = Quat<float>::Identity();
  Meta meta_;
  float last_ms_ = 0.0f, max_ms_ = 0.0f;
  struct Pending {
    PrimitiveTelemetry telemetry;
    std::int64_t first_knot = 0;
  };
  std::array<Pending, 4> pending_{};
  std::size_t pending_count_ = 0;
  SpscQueue<PrimitiveTelemetry, 16> telemetry_;
  StreamFrame frame_;
};

/// Runs the player at its rate on this thread (steady_clock, sleep_until), hands every frame to the
/// frame sinks and each primitive's telemetry and a status to the status sinks, until `stop` is set,
/// `duration_s` of stream time has passed (0: no limit) or the player has finished. Returns the
/// frames emitted. A tick that starts late is not made up twice: the schedule slips, and the slip is
/// visible in the frames' sender time stamps.
template <class P>
std::uint64_t run_control_loop(P& player, FrameSink* const* frame_sinks, std::size_t n_frame_sinks, StatusSink* const* status_sinks,
                               std::size_t n_status_sinks, const std::atomic<bool>& stop, double duration_s) {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / player.rate_hz()));
  auto next = Clock::now();
  std::uint64_t frames = 0;
  const std::uint64_t limit = duration_s > 0.0 ? std::uint64_t(std::llround(duration_s * player.rate_hz())) : 0;
  while (!stop.load(std::memory_order_acquire) && !player.finished() && (limit == 0 || frames < limit)) {
    std::this_thread::sleep_until(next);
    next += period;
    const auto now = Clock::now();
    if (now > next + 4 * period) next = now;  // far behind (a stall): resume the schedule from now
    const StreamFrame& f = player.step();
    ++frames;
    for (std::size_t i = 0; i < n_frame_sinks; ++i) frame_sinks[i]->on_frame(f);
    forward_telemetry(player, status_sinks, n_status_sinks);
  }
  return frames;
}

}  // namespace pamor::runtime
