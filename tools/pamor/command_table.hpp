// Every pamor command's options, declared once: the parser accepts exactly these (Args), and
// `pamor <command> --help` prints them (help_text). The defaults a help text states are the
// constants below, which the commands read their options with; where a constant mirrors one of
// the core or a plugin, the command static_asserts that they agree.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "args.hpp"
#include "pamor/retarget/quality.hpp"
#include "pamor/runtime/affect_loop.hpp"

namespace pamor::cli {

/// Limits shared by several commands.
inline constexpr std::size_t kMaxThreads = 64;      ///< --threads of the networks (nn::ThreadPool::kMaxThreads)
inline constexpr std::size_t kMaxBatchThreads = 256;  ///< --threads of a --batch (batch_runner.hpp)
inline constexpr double kMaxFps = 10000.0;           ///< every --fps and --fps-out

namespace generate_defaults {
inline constexpr double kSeconds = 10.0;
inline constexpr double kMaxSeconds = 24 * 3600.0;
inline constexpr long long kSeed = 1;
inline constexpr long long kMaxSeed = 1LL << 53;
inline constexpr double kFps = 20.0;                 ///< kFeatureFps: no resampling
inline constexpr std::size_t kThreads = 1;
inline constexpr std::size_t kBoundaryBlend = 8;     ///< model::kFutureFrames: the whole primitive
inline constexpr std::size_t kMaxBoundaryBlend = 8;  ///< model::kFutureFrames
inline constexpr double kSmoothingHz = 0.5;          ///< Generator::kDefaultSmoothingHz
inline constexpr double kSmoothingSpeedGain = 4.0;   ///< Generator::kDefaultSmoothingSpeedGain
inline constexpr double kMaxSmoothingSpeedGain = 20.0;
inline constexpr double kMaxSmoothingHz = 10.0;      ///< Nyquist at 20 Hz: at it the filter passes poses through
inline constexpr std::size_t kMaxGuidanceSteps = 10; ///< model::kSampleSteps
inline constexpr double kMaxGuidance = 20.0;
}  // namespace generate_defaults

namespace check_defaults {  // mujoco::PlausibilityThresholds
inline constexpr double kMinRootHeight = 0.40, kMaxLeanDeg = 60.0, kGroundTol = 0.02, kSelfTol = 0.01, kLimitTol = 0.02;
inline constexpr std::size_t kThreads = 1;
}  // namespace check_defaults

namespace render_defaults {  // mujoco::CameraView for the camera
inline constexpr std::size_t kFrames = 8, kMaxFrames = 256, kMaxCols = 256, kColsCap = 4;
inline constexpr long long kTileWidth = 320, kTileHeight = 400, kMinTile = 16, kMaxTile = 4096, kMaxSheet = 16384;
inline constexpr double kAzimuth = 150.0, kElevation = -15.0, kDistance = 3.0;
inline constexpr double kOffsetX = 0.0, kOffsetY = 1.0, kOffsetZ = 0.0;
}  // namespace render_defaults

namespace bench_defaults {
inline const char* const kPreset = "small";
inline const char* const kPrecision = "fp32";
inline constexpr std::size_t kThreads = 1;
inline constexpr std::size_t kPrimitives = 20, kMaxPrimitives = 100000;
inline constexpr std::size_t kWarmup = 2;
inline const char* const kBaselinesScript = "bench/baselines/run.sh";  ///< relative to the source folder
}  // namespace bench_defaults

namespace retarget_defaults {  // retarget::RetargetOptions
inline constexpr double kFpsOut = 20.0;
inline constexpr std::size_t kThreads = 1;
}  // namespace retarget_defaults

namespace lcm_defaults {  // pamor::lcm (plugins/lcm/include/pamor/lcm/messages.hpp)
inline const char* const kUrl = "udpm://239.255.76.67:7667?ttl=0";
inline const char* const kFrameChannel = "PAMOR_FRAME";
inline const char* const kStatusChannel = "PAMOR_STATUS";
inline const char* const kCommandChannel = "PAMOR_COMMAND";
inline constexpr double kLogFps = 20.0;  ///< log2csv: kFeatureFps, what `pamor label` reads
inline constexpr double kRate = 50.0, kMinRate = 20.0, kMaxRate = 1000.0;  ///< serve (runtime::Player)
inline constexpr double kMaxDuration = 7 * 24 * 3600.0;
}  // namespace lcm_defaults

namespace g1_defaults {  // pamor g1 (runtime::SafetyFilter, plugins/dds)
inline constexpr double kArmSdkRate = 50.0, kLowCmdRate = 500.0, kMinRate = 20.0, kMaxRate = 1000.0;
inline constexpr long long kDomain = 0;  ///< the robot's DDS domain
inline constexpr double kWaitState = 5.0;
inline constexpr double kMaxDuration = 7 * 24 * 3600.0;
inline constexpr double kMaxVelocity = 20.0;        ///< rad/s: the slowest G1 motors (knees, hip roll)
inline constexpr double kMaxAcceleration = 1000.0;  ///< rad/s^2
}  // namespace g1_defaults

namespace sim_defaults {  // pamor sim (plugins/mujoco PhysicsG1 on plugins/dds)
inline constexpr long long kDomain = 1;   ///< as Unitree's own simulator: never the robot's domain 0
inline const char* const kIface = "lo";  ///< this host only
inline constexpr double kRecordFps = 50.0;
inline constexpr double kMaxDuration = 7 * 24 * 3600.0;
}  // namespace sim_defaults

namespace table_detail {

inline std::string num(double v) { return number_text(v); }

inline std::string retarget_checks() {
  const retarget::QualityThresholds t;
  return "  checks (a clip passes when all hold): keypoint error mean <= " + num(t.keypoint_error_mean) + " m, max <= " +
         num(t.keypoint_error_max) + " m; foot slide\n  mean <= " + num(t.foot_slide_mean) + " m/s, max <= " + num(t.foot_slide_max) +
         " m/s; penetration <= " + num(t.penetration_max) + " m; contact floating <= " + num(t.contact_float_max) +
         " m; frames with\n  a joint at a limit <= " + num(100.0 * t.joint_limit_frame_fraction) +
         " %; jitter ratio (robot / target keypoint acceleration) <= " + num(t.jitter_ratio) + ".\n  See docs/retargeting.md.\n";
}

inline std::vector<CommandSpec> make_table() {
  namespace gd = generate_defaults;
  namespace cd = check_defaults;
  namespace rd = render_defaults;
  namespace bd = bench_defaults;
  const std::string threads_max = std::to_string(kMaxThreads), batch_threads_max = std::to_string(kMaxBatchThreads);
  const OptionSpec fps_in{"--fps", "F", "its frame rate (the CSV carries none), in (0, " + num(kMaxFps) + "]"};
  const OptionSpec model_scene{"--model", "scene.xml", "the G1 MuJoCo scene (default: the shipped assets/g1/mjcf/scene.xml)"};
  std::vector<CommandSpec> t;

  t.push_back({"fk", "pamor fk --in M.csv --fps F --out K.csv",
               "forward kinematics: the 14 keypoints (42 columns, world frame) of every frame",
               {{"--in", "M.csv", "motion CSV: 36 columns, no header (root xyz, quaternion xyzw, 29 joint angles); at least one frame"},
                fps_in,
                {"--out", "K.csv", "a header line, then one row per input frame: x,y,z of pelvis, chest, left/right hip,\n"
                                   "knee, ankle, shoulder, elbow, wrist (metres, world frame)"}},
               ""});

  t.push_back({"features", "pamor features --in M.csv --fps F --out X.csv | pamor features --decode --in X.csv --out M.csv",
               "69-d motion features at 20 Hz (and back to a 20 Hz motion CSV)",
               {{"--in", "M.csv", "the motion (or with --decode, the feature CSV)"},
                {"--fps", "F", "the motion's rate; it is resampled to 20 Hz first"},
                {"--out", "X.csv", "a header line, then N-1 rows of 69 features for N frames at 20 Hz"},
                {"--decode", "", "read a feature CSV instead and write a 20 Hz motion CSV; the decoded clip\n"
                                 "starts at the origin facing +x (yaw and x, y are integrated from the deltas)"}},
               ""});

  t.push_back({"label", "pamor label --in M.csv --fps F [--stats S.json] --out L.csv [--primitives P.csv]",
               "per-frame affect cues at 20 Hz (and valence/arousal with corpus statistics)",
               {{"--in", "M.csv", "the motion"},
                {"--fps", "F", "its rate; it is resampled to 20 Hz first"},
                {"--stats", "S.json", "corpus statistics from 'pamor stats': adds the v, a columns in [-1, 1]"},
                {"--out", "L.csv", "frame,s,bz,theta,speed,accel[,v,a], one row per 20 Hz frame from frame 2"},
                {"--primitives", "P.csv", "primitive,first_frame,<cue means>[,v,a]: windows of 2 history + 8 future\n"
                                          "frames, stride 8; each value is the mean over the 8 future frames"}},
               ""});

  t.push_back({"stats", "pamor stats --fps F --out S.json M1.csv [M2.csv ...]", "cue statistics of a set of clips, as JSON",
               {{"--fps", "F", "the rate of every listed clip; each is resampled to 20 Hz first"},
                {"--out", "S.json", "{\"mean\":{\"s\",\"bz\",\"theta\",\"speed\",\"accel\"},\"std\":{...},\"q_v\":[q10,q90],\"q_a\":[q10,q90]}"}},
               ""});

  t.push_back({"resample", "pamor resample --in M.csv --fps F --fps-out R --out M2.csv [--ground]",
               "resample a motion CSV (linear for positions and angles, slerp for the root orientation)",
               {{"--in", "M.csv", "the input"},
                {"--fps", "F", "its rate"},
                {"--fps-out", "R", "the output rate, in (0, " + num(kMaxFps) + "]; frames at t = k / R for every k with t within the clip"},
                {"--out", "M2.csv", "the resampled motion CSV"},
                {"--ground", "", "shift the clip vertically so its feet stand on z = 0: the 5th percentile over\n"
                                 "frames of the lower ankle keypoint is put at 0.036 m, its height standing flat"}},
               ""});

  t.push_back(
      {"generate",
       "pamor generate --model DIR --prompt TEXT [--valence V] [--arousal A] [--seconds S] [--seed N] --out M.csv [--fps F] "
       "[--script E.json] [--guidance T,V,A] [--guidance-steps K] [--guidance-rescale PHI] [--threads N] [--tokenizer FILE] "
       "[--no-ground-correction] [--no-foot-pinning] [--boundary-blend N] [--smooth HZ] [--smooth-speed-gain G] [--strict-prompt] | "
       "pamor generate --model DIR --batch JOBS.jsonl --results OUT.jsonl [--fps F] [--threads N] [--tokenizer FILE] "
       "[--no-ground-correction] [--no-foot-pinning] [--boundary-blend N] [--smooth HZ] [--smooth-speed-gain G] [--strict-prompt]",
       "roll a model out: whole-body G1 motion for an action and an affect, with edits while it moves",
       {{"--model", "DIR", "a model folder (weights/pamor-small); every file is checked against its manifest"},
        {"--prompt", "TEXT", "the action in words, e.g. \"wave right hand\""},
        {"--valence", "V", "the valence in [-1, 1] (default 0)"},
        {"--arousal", "A", "the arousal in [-1, 1] (default 0)"},
        {"--seconds", "S", "how much motion, at most " + num(gd::kMaxSeconds) + " (default " + num(gd::kSeconds) + "), in whole 400 ms primitives"},
        {"--seed", "N", "the noise seed, a whole number in [0, 2^53] (default " + std::to_string(gd::kSeed) +
                            "): same seed, same machine -> the same motion"},
        {"--out", "M.csv", "a motion CSV (36 columns) at --fps"},
        {"--fps", "F", "the rate of the motion written (default " + num(gd::kFps) + ", the model's; resampled otherwise)"},
        {"--script", "E.json", "edits during the rollout, each applied at the first primitive starting at or after\n"
                               "its time: [{\"t\": 4.0, \"prompt\": \"bow\"}, {\"t\": 6.0, \"valence\": -0.6}]; values\n"
                               "outside [-1, 1] are clamped, as live commands are"},
        {"--guidance", "T,V,A", "the composer's weights of the text, valence and arousal priors, each in [0, " + num(gd::kMaxGuidance) +
                                    "]\n(default: the model's, e.g. 5,2,2); a prior with weight 0 is not evaluated"},
        {"--guidance-steps", "K", "the valence and arousal guidance only on the first K of the " + std::to_string(gd::kMaxGuidanceSteps) +
                                      " denoising steps,\nfrom the noisiest, K in [1, " + std::to_string(gd::kMaxGuidanceSteps) +
                                      "] (default: the model's); on the later steps\nthose priors are not evaluated"},
        {"--guidance-rescale", "PHI", "guidance rescaling (Lin et al. 2024) of the composed x0 prediction towards the\n"
                                      "spread of the text prior's conditional one, PHI in [0, 1] (default: the model's; 0: off)"},
        {"--threads", "N", "threads for the networks, 1.." + threads_max + " (default " + std::to_string(gd::kThreads) + ")"},
        {"--tokenizer", "FILE", "CLIP merges (default: the model folder's clip_bpe_merges.txt)"},
        {"--no-ground-correction", "", "write the poses as decoded: by default each frame whose lowest sole point is\n"
                                       "below z = 0 is raised until it is not (the model's own history is unchanged)"},
        {"--no-foot-pinning", "", "let planted feet slide as decoded: by default each frame is moved in the floor plane\n"
                                  "(shifted and turned) to undo the drift of the feet on the floor since the frame before"},
        {"--boundary-blend", "N", "blend the first N frames of each primitive into the velocity of the frames\n"
                                  "before it (position and velocity, a Hermite fade), so that boundaries carry no jerk spike\n(0.." +
                                      std::to_string(gd::kMaxBoundaryBlend) + ", default " + std::to_string(gd::kBoundaryBlend) +
                                      ": the whole primitive; 0: off)"},
        {"--smooth", "HZ", "low-pass filter the emitted poses with this -3 dB cutoff, removing the decoder's\n"
                           "jitter (critically damped, no overshoot; 0.." + num(gd::kMaxSmoothingHz) + ", default " +
                               num(gd::kSmoothingHz) + "; 0: off)"},
        {"--smooth-speed-gain", "G", "raise each joint's cutoff by G Hz per rad/s of its speed (low-passed), so fast\n"
                                     "deliberate movement is attenuated less than jitter at rest (0.." + num(gd::kMaxSmoothingSpeedGain) +
                                         ", default " + num(gd::kSmoothingSpeedGain) + "; 0: one fixed cutoff)"},
        {"--strict-prompt", "", "refuse (exit 1) a prompt with words outside the model's vocabulary; by default\n"
                                "they are named on stderr, with the actions the model knows, and it generates anyway"},
        {"--batch", "JOBS.jsonl", "many rollouts on one loaded model: one JSON object per line, {\"prompt\": TEXT,\n"
                                  "\"valence\": V, \"arousal\": A, \"seed\": N, \"seconds\": S, \"guidance\": [T, V, A],\n"
                                  "\"guidance_steps\": K, \"guidance_rescale\": PHI, \"out\": \"M.csv\"}, all but prompt\n"
                                  "optional (defaults as above; out: no CSV). The whole file is checked first.\n"
                                  "Each job starts from the standing pose with its seed:\n"
                                  "the same motion and measures as the single run with those arguments"},
        {"--results", "OUT.jsonl", "one line per job, in order: {\"job\", \"prompt\", \"valence\", \"arousal\", \"seed\",\n"
                                   "\"guidance\", \"guidance_steps\", \"guidance_rescale\", \"clamped\", \"ground_lift\", \"foot_pinning\",\n"
                                   "\"ms\": [min, median, max], \"primitives\": [{\"v\", \"a\"}]}\n"
                                   "(measured as printed by a single run, unrounded); written once all jobs ran"}},
       "  A single run prints, per primitive, the commanded valence/arousal and those the labeller measures on\n"
       "  the motion generated (with the model's own statistics), then the time per primitive.\n"});

  t.push_back({"info", "pamor info --model DIR [--tokenizer FILE] [--va-stats] [--selftest]",
               "what a model folder holds (checked against its manifest), the actions it knows, its V-A statistics, its self-test",
               {{"--model", "DIR", "a model folder; every file is re-hashed against the manifest first"},
                {"--tokenizer", "FILE", "CLIP merges (default: the model folder's clip_bpe_merges.txt)"},
                {"--va-stats", "", "print only the labeller statistics the model was trained with, as 'pamor stats' writes them"},
                {"--selftest", "", "re-run the stored self-test vectors (prompt embeddings and a 3-primitive rollout with\n"
                                   "injected noise, computed by PyTorch); exit 3 if this build does not reproduce them to 1e-4"}},
               ""});

  t.push_back({"check",
               "pamor check --in M.csv --fps F [--json OUT.json] [thresholds] | pamor check --batch LIST.txt --fps F --json OUT.json "
               "[--threads N] [thresholds]",
               "physical plausibility by kinematic replay in MuJoCo (MuJoCo plugin): exit 0 plausible, 3 implausible",
               {{"--in", "M.csv", "one motion CSV; prints a summary, exit 0 if plausible, 3 if not (1 bad input, 2 usage)"},
                {"--batch", "LIST.txt", "one motion CSV path per line ('#' comments, blank lines skipped; relative paths from\n"
                                        "the current folder); an unreadable clip is recorded as dropped (\"input\"); exit 0\n"
                                        "once the JSON is written, whatever was dropped"},
                {"--fps", "F", "the clips' frame rate (frames are reported with their time)"},
                {"--json", "OUT.json", "the report (batch: a record per clip and a summary of what was dropped and why)"},
                {"--threads", "N", "batch only: clips checked by N workers (1.." + batch_threads_max + "), each with its own model (default " +
                                       std::to_string(cd::kThreads) + ")"},
                model_scene,
                {"--min-root-height", "H", "fail if the pelvis is below H m (default " + num(cd::kMinRootHeight) + ")"},
                {"--max-lean", "DEG", "fail if the pelvis or torso z axis tilts more than DEG from vertical, DEG in (0, 180] (default " +
                                          num(cd::kMaxLeanDeg) + ")"},
                {"--ground-tol", "M", "fail if the robot penetrates the floor deeper than M m (default " + num(cd::kGroundTol) + ")"},
                {"--self-tol", "M", "fail if two robot links interpenetrate deeper than M m (default " + num(cd::kSelfTol) + ")"},
                {"--limit-tol", "RAD", "fail if a joint is more than RAD beyond its URDF limit (default " + num(cd::kLimitTol) + ")"}},
               ""});

  t.push_back({"render",
               "pamor render --in M.csv[,M2.csv...] --fps F --out sheet.png [--frames N] [--cols C] [--size WxH] [--camera AZ,EL,DIST] "
               "[--overlay K.csv] [--overlay-offset DX,DY,DZ] [--title TEXT[|TEXT2...]] [--model scene.xml]",
               "offscreen contact sheet of a clip, or of several clips one row each (MuJoCo plugin; EGL or OSMesa, no display needed)",
               {{"--in", "M.csv", "the clip; several comma-separated clips are one row of N tiles each"},
                {"--fps", "F", "the clips' frame rate"},
                {"--out", "sheet.png", "the PNG (written atomically)"},
                {"--frames", "N", "tiles, evenly spaced from the first to the last frame, 1.." + std::to_string(rd::kMaxFrames) +
                                      " (default " + std::to_string(rd::kFrames) + ")"},
                {"--cols", "C", "tiles per row (default min(N, " + std::to_string(rd::kColsCap) + "))"},
                {"--size", "WxH", "pixels per tile, each in [" + std::to_string(rd::kMinTile) + ", " + std::to_string(rd::kMaxTile) +
                                      "] (default " + std::to_string(rd::kTileWidth) + "x" + std::to_string(rd::kTileHeight) + ")"},
                {"--camera", "AZ,EL,DIST", "fixed azimuth and elevation (deg) and distance (m) of the camera, which\ntracks the pelvis (default " +
                                               num(rd::kAzimuth) + "," + num(rd::kElevation) + "," + num(rd::kDistance) + ")"},
                {"--overlay", "K.csv", "keypoints as 'pamor fk' writes them (header, 42 columns, one row per clip\nframe), drawn as a stick figure"},
                {"--overlay-offset", "DX,DY,DZ", "added to the stick figure (default " + num(rd::kOffsetX) + "," + num(rd::kOffsetY) + "," +
                                                     num(rd::kOffsetZ) + ": 1 m to the robot's left; 0,0,0\ndraws it on the robot)"},
                {"--title", "TEXT", "a line of text at the bottom of the first tile (clipped to its width);\n"
                                    "with several clips, TEXT1|TEXT2|... titles each row's first tile"},
                model_scene},
               ""});

  t.push_back({"bench",
               "pamor bench [--preset small|paper] [--threads N] [--precision fp32|bf16|int8] [--primitives K] [--json] [--baselines] "
               "[--baselines-script FILE]",
               "time whole primitives on random weights against the read-bandwidth floor measured in the same run",
               {{"--preset", "small|paper", std::string("network size (default ") + bd::kPreset + ")"},
                {"--threads", "N", "threads for the networks, 1.." + threads_max + " (default " + std::to_string(bd::kThreads) + ")"},
                {"--precision", "fp32|bf16|int8", std::string("how the Linear weights are stored (default ") + bd::kPrecision +
                                                      "); with AVX512-BF16 / VNNI the inputs\nof bf16 / int8 Linears are rounded to bf16 / "
                                                      "quantised to int8 per row as well"},
                {"--primitives", "K", "timed primitives after " + std::to_string(bd::kWarmup) + " warm-up ones, 1.." +
                                          std::to_string(bd::kMaxPrimitives) + " (default " + std::to_string(bd::kPrimitives) + ")"},
                {"--json", "", "one JSON object: preset, threads, precision, primitives, ms_per_primitive{min,median,max},\n"
                               "weight_bytes_per_primitive, read_bandwidth_gbs, floor_ms, ratio_to_floor, realtime_factor, baselines"},
                {"--baselines", "", std::string("also run PyTorch and ONNX Runtime on the same workload (") + bd::kBaselinesScript +
                                        ";\nsets up OpenBLAS and onnxruntime-node when missing) and report them beside these numbers"},
                {"--baselines-script", "FILE", std::string("run the baselines with FILE instead of the source tree's ") + bd::kBaselinesScript +
                                                   "\n(implies --baselines); it is given --preset, --threads and --reps and prints JSON lines"}},
               ""});

  t.push_back({"quantize", "pamor quantize --model DIR --precision fp32|bf16|int8 --out DIR2",
               "store a model's Linear weights in bf16 or int8 (per-row scales); the rest is copied",
               {{"--model", "DIR", "a model folder (checked against its manifest first)"},
                {"--precision", "P", "bf16 (round to nearest even) or int8 (symmetric, one fp32 scale per output row)"},
                {"--out", "DIR2", "the new folder (must not exist; written whole or not at all), with a manifest listing the new\nfiles' SHA-256"}},
               ""});

  t.push_back({"retarget",
               "pamor retarget --in X.bvh --out Y.csv [--fps-out F] [--report R.json] [--targets K.csv] | "
               "pamor retarget --batch LIST.txt --out-dir DIR [--fps-out F] [--threads N]",
               "human BVH (Bandai-Namco skeleton: 30 fps, Y-up, cm) -> G1 motion CSV, with a quality report",
               {{"--in", "X.bvh", "the clip"},
                {"--out", "Y.csv", "the 36-column motion CSV at --fps-out"},
                {"--fps-out", "F", "the output rate, in (0, " + num(kMaxFps) + "] (default " + num(retarget_defaults::kFpsOut) + ")"},
                {"--report", "R.json", "quality: frames, scale, keypoint error (m), foot slide in contact (m/s), ground\n"
                                       "penetration and contact floating (m), joint-limit hits, jitter; pass + failed checks"},
                {"--targets", "K.csv", "the scaled human keypoint targets at --fps-out, in the layout of 'pamor fk'"},
                {"--batch", "LIST", "one BVH path per line (blank lines and '#' lines skipped); writes DIR/<stem>.csv,\n"
                                    "DIR/<stem>.report.json and DIR/summary.json; bad files are reported and skipped\n"
                                    "(exit 1 if any); progress on stderr"},
                {"--out-dir", "DIR", "the existing, writable folder a --batch writes into"},
                {"--threads", "N", "--batch only: N clips in parallel, 1.." + batch_threads_max + " (default " +
                                       std::to_string(retarget_defaults::kThreads) + ")"}},
               retarget_checks()});

  t.push_back({"study",
               "pamor study make --model DIR --actions A,B,... --out DIR [--seconds S] [--seed N] [--radius R] [--threads N] "
               "[--video auto|on|off] [--video-size WxH] [--video-fps F] | "
               "pamor study serve --stimuli DIR --http [ADDR:]PORT [--http-token T] [--duration S] | "
               "pamor study score ANSWERS.json... --out DIR",
               "the user study: make its stimuli, serve its page, score its answers (Top-1, Top-3, weighted kappa, naturalness; docs/study.md)",
               {{"--out", "DIR", "make: the new stimuli folder (stimuli.json, clips/*.csv, videos/*.mp4; must not exist yet, written whole or\n"
                                 "not at all); score: DIR/scores.json, DIR/scores.md, DIR/confusion-<method>.svg (created\n"
                                 "if missing; each file written whole or not at all)"},
                {"--model", "DIR", "make: the model folder that generates the clips"},
                {"--actions", "A,B,...", "make: the actions (prompts in the model's vocabulary), comma-separated"},
                {"--seconds", "S", "make: each clip's length, in [0.8, 60] (default " + num(4.0) + ")"},
                {"--seed", "N", "make: the first action's seed; action i uses N + i for all its clips (default 1)"},
                {"--radius", "R", "make: where on the circle the emotions are commanded, in (0, 1] (default " + num(0.8) + ")"},
                {"--threads", "N", "make: threads for the networks, 1.." + threads_max + " (default 1)"},
                {"--video", "MODE", "make: videos/<clip>.mp4 beside each CSV (MuJoCo renderer + ffmpeg, H.264): auto (default:\n"
                                    "where this build and machine can), on (fail before generating if they cannot), off"},
                {"--video-size", "WxH", "make: the videos' size in pixels, even (default 480x600)"},
                {"--video-fps", "F", "make: the videos' frame rate, in [10, 120] (default 30; the 20 Hz clip is interpolated)"},
                {"--stimuli", "DIR", "serve: a folder from study make; answers are saved in DIR/answers/<rater>.json"},
                {"--http", "[ADDR:]PORT", "serve: the study page at http://ADDR:PORT/ (web plugin; ADDR default 127.0.0.1, any\n"
                                          "other address needs --http-token)"},
                {"--http-token", "T", "serve: the access token every request must carry (?token=T)"},
                {"--duration", "S", "serve: stop after S seconds (default: until SIGINT or SIGTERM)"}},
               "  make: every action x Russell's eight emotions (happy, excited, tense, distressed, sad, bored,\n"
               "  relaxed, content: one per 45-degree wedge) plus a neutral reference per action, as 20 Hz motion\n"
               "  CSVs and MP4 videos, split into two balanced sets (stimuli.json).\n"
               "  serve: the study page (a rater opens http://ADDR:PORT/?rater=CODE&set=A): each clip beside its\n"
               "  neutral reference, three of the eight emotions ranked, naturalness 1-5, in a shuffled order.\n"
               "  score: ANSWERS.json holds one rater's answers each (format pamor-study-answers). Scores per\n"
               "  method, per method and commanded emotion, and per rater and method; Top-1 and Top-3 with 95 %\n"
               "  Wilson intervals (chance 1/8 and 3/8), kappa weighted by squared steps around the circumplex.\n"});

  namespace ld = lcm_defaults;
  const OptionSpec lcm_url{"--lcm-url", "URL", std::string("the LCM provider (default ") + ld::kUrl +
                                                   ": this host only;\non a robot's network ttl=255, see docs/lcm.md)"};
  t.push_back({"send",
               "pamor send [--lcm-url URL] [--channel C] (--prompt P | --valence V | --arousal A | --guidance T,V,A | --hold | "
               "--resume | --reset | --stop)...",
               "send one command to a running 'pamor serve' over LCM (LCM plugin)",
               {lcm_url,
                {"--channel", "C", std::string("the command channel (default ") + ld::kCommandChannel + ")"},
                {"--prompt", "P", "the new action in words, 1..255 bytes of UTF-8"},
                {"--valence", "V", "the new valence in [-1, 1]"},
                {"--arousal", "A", "the new arousal in [-1, 1]"},
                {"--guidance", "T,V,A", "the new text, valence and arousal guidance weights, each in [0, " +
                                            num(generate_defaults::kMaxGuidance) + "]"},
                {"--hold", "", "stop moving at the next primitive boundary and hold the pose"},
                {"--resume", "", "after --hold: generate again from the held pose"},
                {"--reset", "", "start again from the standing pose"},
                {"--stop", "", "hold, then end the stream ('pamor serve' exits)"}},
               "  The options given go into one pamor.command_t (at most one of --hold, --resume, --reset, --stop,\n"
               "  applied after the values). The message is sent once; LCM does not acknowledge it: watch\n"
               "  the frames' command counter or the status channel (docs/lcm.md).\n"});

  t.push_back({"log2csv", "pamor log2csv IN.lcmlog --out M.csv [--channel C] [--fps F] [--stream S.csv]",
               "the frames of a recorded stream (lcm-logger) as a motion CSV (LCM plugin)",
               {{"--out", "M.csv", "the motion CSV (36 columns) at --fps; a gap in the sequence is interpolated"},
                {"--channel", "C", std::string("the frame channel (default ") + ld::kFrameChannel + ")"},
                {"--fps", "F", "the rate of the CSV, in (0, " + num(kMaxFps) + "] (default " + num(ld::kLogFps) +
                                   ", what 'pamor label' reads);\nthe stream's own rate keeps every frame as sent"},
                {"--stream", "S.csv", "also one row per frame received: sequence,utime,primitive,state,valence,arousal,\n"
                                      "valence_measured,arousal_measured,command"}},
               "  The stream's rate is the status messages' rate_hz when the log has any, else the one measured\n"
               "  from the frames' utime. Prints the frames read, the rate, the gaps in the sequence and what was\n"
               "  skipped (other channels, other types, frames out of order). A truncated or corrupt log is an\n"
               "  error (exit 1) and leaves no CSV.\n"});

  t.push_back({"serve",
               "pamor serve --model DIR --transport lcm (--prompt P | --replay LOG) [--valence V] [--arousal A] [--lcm-url URL] [--rate HZ] "
               "[--seed N] [--threads N] [--duration S] [--frame-channel C] [--command-channel C] [--status-channel C] "
               "[--http [ADDR:]PORT [--http-token T]] [--record LOG | --replay LOG]",
               "generate in real time and stream the frames over LCM (and to a web view), taking commands (LCM plugin)",
               {{"--model", "DIR", "a model folder (weights/pamor-small); checked against its manifest"},
                {"--transport", "lcm", "how the stream leaves the process (lcm: the only one so far)"},
                {"--prompt", "P", "the first action in words"},
                {"--valence", "V", "the first valence in [-1, 1] (default 0)"},
                {"--arousal", "A", "the first arousal in [-1, 1] (default 0)"},
                lcm_url,
                {"--rate", "HZ", "frames per second, in [" + num(ld::kMinRate) + ", " + num(ld::kMaxRate) + "] (default " +
                                     num(ld::kRate) + ")"},
                {"--seed", "N", "the noise seed, a whole number in [0, 2^53] (default " + std::to_string(generate_defaults::kSeed) + ")"},
                {"--threads", "N", "threads for the networks, 1.." + threads_max + " (default " +
                                       std::to_string(generate_defaults::kThreads) + ")"},
                {"--duration", "S", "stop after S seconds, at most " + num(ld::kMaxDuration) + " (default: until a stop command,\nSIGINT or SIGTERM)"},
                {"--frame-channel", "C", std::string("frames (pamor.frame_t) go here (default ") + ld::kFrameChannel + ")"},
                {"--command-channel", "C", std::string("commands (pamor.command_t) are read here (default ") + ld::kCommandChannel + ")"},
                {"--status-channel", "C", std::string("status (pamor.status_t) goes here, per primitive and at exit (default ") +
                                              ld::kStatusChannel + ")"},
                {"--http", "[ADDR:]PORT", "also serve the live web view (web plugin) at http://ADDR:PORT/ (ADDR default\n"
                                          "127.0.0.1; any other address needs --http-token). See docs/web.md"},
                {"--http-token", "T", "the access token every web request must carry (?token=T): letters, digits, '-', '_'"},
                {"--record", "LOG", "write the start settings and every applied command, at the step it took effect, to LOG\n"
                                    "(JSON lines; LOG.partial while running, renamed at the end; docs/runtime.md)"},
                {"--replay", "LOG", "start as LOG says and apply its commands at their steps instead of live ones (which\n"
                                    "are counted and dropped): the same primitives again. --prompt, --valence, --arousal,\n"
                                    "--seed and --threads come from LOG (given as well, they must agree)"}},
               "  Prints one line per primitive: its index, generation time, the commanded and measured\n"
               "  valence/arousal and the deadline misses so far. SIGINT or SIGTERM ends the stream: a final\n"
               "  status is published and it exits 0. Bad command messages are dropped and named on stderr.\n"
               "  See docs/lcm.md.\n"});

  namespace g1d = g1_defaults;
  namespace sd = sim_defaults;
  t.push_back({"g1",
               "pamor g1 --model DIR --prompt P [--mode arm_sdk|lowcmd] [--iface NAME] [--domain N] [--rate HZ] [--valence V] "
               "[--arousal A] [--seed N] [--threads N] [--lcm-url URL] [--duration S] [--max-velocity V] [--max-acceleration A] [--dry-run] "
               "[--affect-loop] [--i-have-a-balance-controller]",
               "drive a Unitree G1 over DDS through the safety filter (DDS plugin; docs/g1.md)",
               {{"--model", "DIR", "a model folder (weights/pamor-small)"},
                {"--prompt", "P", "the first action in words"},
                {"--mode", "M", "arm_sdk (default: waist and arms on rt/arm_sdk over Unitree's own balance controller)\n"
                                "or lowcmd (all 29 joints on rt/lowcmd: only with a balance controller of your own, or 'pamor sim')"},
                {"--iface", "NAME", "the network interface to the robot, e.g. eth0 (default: CycloneDDS's choice)"},
                {"--domain", "N", "the DDS domain (default " + std::to_string(g1d::kDomain) + ", the robot's; 'pamor sim' uses " +
                                      std::to_string(sd::kDomain) + ")"},
                {"--rate", "HZ", "the control rate, in [" + num(g1d::kMinRate) + ", " + num(g1d::kMaxRate) + "] (default " +
                                     num(g1d::kArmSdkRate) + " arm_sdk, " + num(g1d::kLowCmdRate) + " lowcmd)"},
                {"--valence", "V", "the first valence in [-1, 1] (default 0)"},
                {"--arousal", "A", "the first arousal in [-1, 1] (default 0)"},
                {"--seed", "N", "the noise seed (default " + std::to_string(generate_defaults::kSeed) + ")"},
                {"--threads", "N", "threads for the networks (default 1)"},
                {"--lcm-url", "URL", "also take pamor.command_t commands on PAMOR_COMMAND from this LCM provider (LCM plugin)"},
                {"--duration", "S", "then stop in order (default: until 'stop', SIGINT or SIGTERM)"},
                {"--wait-state", "S", "how long to wait for the robot's first rt/lowstate (default " + num(g1d::kWaitState) + ")"},
                {"--max-velocity", "RAD/S", "the per-joint velocity limit, up to " + num(g1d::kMaxVelocity) + " (default 8)"},
                {"--max-acceleration", "RAD/S2", "the per-joint acceleration limit, up to " + num(g1d::kMaxAcceleration) +
                                                     " (default 150)"},
                {"--dry-run", "", "print the first messages it would send (no writer is created) and exit"},
                {"--affect-loop", "", "close the loop on the executed affect: the commanded valence and arousal become the\n"
                                      "target the robot's measured motion is steered to (docs/g1.md)"},
                {"--i-have-a-balance-controller", "", "allow --mode lowcmd on a peer that is not 'pamor sim'"},
                {"--mode-machine", "N", "the robot type rt/lowstate must report (default 5, the 29-DoF G1 rev 1.0); any other\n"
                                        "is refused, since other G1 variants use the motor slots differently"},
                {"--fault-stall-after", "S", "testing: stall the generator after S seconds (the watchdog must hold, damp, release)"}},
               "  Commands on stdin, one per line: valence V, arousal A, prompt P, hold, resume, reset, stop.\n"
               "  It starts from the pose rt/lowstate reports and ramps to the stream over >= 2 s (arm_sdk: after\n"
               "  raising the weight 0 -> 1 over 2 s). Every command is limited in position (URDF - 0.05 rad),\n"
               "  velocity (8 rad/s) and acceleration (150 rad/s^2). No fresh frame for 0.2 s, or rt/lowstate stale\n"
               "  or corrupt for 0.1 s: hold; 0.5 s later: damp (kp -> 0 over 1 s, kd kept; arm_sdk: weight -> 0\n"
               "  over 2 s), then exit. SIGINT, SIGTERM, 'stop' and --duration do the same in order. Safety events\n"
               "  are printed as they happen, a status line each second. Each 400 ms window of the executed motion\n"
               "  is labelled (valence, arousal) and printed beside the commanded and generated values. See docs/g1.md.\n"});

  t.push_back({"sim",
               "pamor sim [--iface NAME] [--domain N] [--band] [--headless | --render OUT.png] [--duration S] [--scene XML] "
               "[--record EXEC.csv] [--record-commanded CMD.csv] [--record-fps F] [--model DIR]",
               "a MuJoCo G1 on the G1's DDS topics, for 'pamor g1' and Unitree SDK programs (MuJoCo and DDS plugins)",
               {{"--iface", "NAME", std::string("the network interface (default ") + sd::kIface + ")"},
                {"--domain", "N", "the DDS domain (default " + std::to_string(sd::kDomain) + ", as Unitree's simulator)"},
                {"--band", "", "an elastic band holds the pelvis, so whole-body commands can be tried without a balance controller"},
                {"--headless", "", "no picture (the default)"},
                {"--render", "OUT.png", "at exit, a picture of the last pose"},
                {"--duration", "S", "simulated seconds, then exit (default: until SIGINT or SIGTERM)"},
                {"--scene", "XML", "the MuJoCo scene (default: the vendored G1 scene)"},
                {"--record", "EXEC.csv", "the executed motion as a motion CSV"},
                {"--record-commanded", "CMD.csv", "the commanded joint angles, on the executed root, as a motion CSV"},
                {"--record-fps", "F", "the rate of both recordings (default " + num(sd::kRecordFps) + ")"},
                {"--model", "DIR", "also print the executed valence and arousal per 400 ms window, with this model's labeller\n"
                                   "statistics and the simulator's true pelvis position"}},
               "  rt/lowcmd (CRC checked) drives all 29 motors; rt/arm_sdk is blended by its weight (motor_cmd[29].q)\n"
               "  over a standing controller. Each 2 ms physics step publishes rt/lowstate (CRC set, the simulator's\n"
               "  signature in reserve[0]). A rejected command leaves the last good one in force. See docs/g1.md.\n"});

  t.push_back({"affect-sim",
               "pamor affect-sim --model DIR --prompt TEXT [--valence V] [--arousal A] [--schedule T:V,A;...] [--duration S] "
               "[--affect-loop] [--loop-kp K] [--loop-ki K] [--root follow|fixed] [--measure-root true|estimated] [--kp-scale X] "
               "[--rate HZ] [--seed N] [--threads N] [--scene XML] [--csv OUT.csv]",
               "the robot bridge and a simulated G1 in one process, faster than real time: executed affect, open or closed loop "
               "(MuJoCo plugin)",
               {{"--model", "DIR", "the model folder"},
                {"--prompt", "TEXT", "the action"},
                {"--valence", "V", "the first target valence in [-1, 1] (default 0)"},
                {"--arousal", "A", "the first target arousal in [-1, 1] (default 0)"},
                {"--schedule", "T:V,A;...", "new targets at simulated times T (s), e.g. '6:0.6,-0.3;12:-0.6,0.6'"},
                {"--duration", "S", "simulated seconds, then the safety filter's orderly stop (default 20)"},
                {"--affect-loop", "", "close the loop: the generator is told what makes the executed affect reach the target"},
                {"--loop-kp", "K", "the loop's proportional gain (default " + num(runtime::AffectLoopGains{}.kp) + ")"},
                {"--loop-ki", "K", "the loop's integral gain per window (default " + num(runtime::AffectLoopGains{}.ki) + ")"},
                {"--root", "follow|fixed", "the band pulls the pelvis along the generated root (follow, the default) or holds it "
                                           "at the stand pose (fixed, as 'pamor sim --band')"},
                {"--measure-root", "true|estimated", "the monitor's pelvis position: the simulator's (default) or its own estimate"},
                {"--kp-scale", "X", "multiply the tracking stiffness kp of every joint (kd unchanged; default 1)"},
                {"--rate", "HZ", "the control rate, dividing the physics' 500 Hz (default 500, as rt/lowcmd)"},
                {"--seed", "N", "the generator's seed (default " + std::to_string(generate_defaults::kSeed) + ")"},
                {"--threads", "N", "the generator's threads (default " + std::to_string(generate_defaults::kThreads) + ")"},
                {"--scene", "XML", "the MuJoCo scene (default: the vendored G1 scene)"},
                {"--csv", "OUT.csv", "one row per 400 ms window: target, commanded, generated, executed, the loop, safety counters"}},
               "  The Player, safety filter, control loop and executed-affect tap of 'pamor g1', with the simulated G1\n"
               "  (rt/lowcmd semantics, the elastic band carrying its weight) in the same process instead of DDS. The\n"
               "  control loop waits for every primitive the stream asks for, so simulated time runs as fast as the\n"
               "  machine allows and the result does not depend on its speed. See docs/closed-loop.md.\n"});
  return t;
}

}  // namespace table_detail

/// Every command, in the order `pamor --help` lists them.
inline const std::vector<CommandSpec>& command_table() {
  static const std::vector<CommandSpec> table = table_detail::make_table();
  return table;
}

/// The spec of a command of the table; a name not in it is a bug.
inline const CommandSpec& command_spec(const std::string& name) {
  for (const CommandSpec& c : command_table())
    if (c.name == name) return c;
  throw std::logic_error("pamor: no command '" + name + "' in the command table");
}

}  // namespace pamor::cli
