// pamor: the command-line front end of the PAMoR core.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "pamor/util/error.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* usage;
  const char* summary;
  const char* details;
};

const Command kCommands[] = {
    {"fk", pamor::cli::cmd_fk, "pamor fk --in M.csv --fps F --out K.csv",
     "forward kinematics: the 14 keypoints (42 columns, world frame) of every frame",
     "  --in M.csv   motion CSV: 36 columns, no header (root xyz, quaternion xyzw, 29 joint angles)\n"
     "  --fps F      its frame rate (the CSV carries none)\n"
     "  --out K.csv  a header line, then one row per input frame: x,y,z of pelvis, chest, left/right hip,\n"
     "               knee, ankle, shoulder, elbow, wrist (metres, world frame)\n"},
    {"features", pamor::cli::cmd_features,
     "pamor features --in M.csv --fps F --out X.csv | pamor features --decode --in X.csv --out M.csv",
     "69-d motion features at 20 Hz (and back to a 20 Hz motion CSV)",
     "  --in M.csv --fps F   the motion is resampled to 20 Hz first\n"
     "  --out X.csv          a header line, then N-1 rows of 69 features for N frames at 20 Hz\n"
     "  --decode             read a feature CSV instead and write a 20 Hz motion CSV; the decoded clip\n"
     "                       starts at the origin facing +x (yaw and x, y are integrated from the deltas)\n"},
    {"label", pamor::cli::cmd_label,
     "pamor label --in M.csv --fps F [--stats S.json] --out L.csv [--primitives P.csv]",
     "per-frame affect cues at 20 Hz (and valence/arousal with corpus statistics)",
     "  --in M.csv --fps F   the motion is resampled to 20 Hz first\n"
     "  --stats S.json       corpus statistics from 'pamor stats': adds the v, a columns in [-1, 1]\n"
     "  --out L.csv          frame,s,bz,theta,speed,accel[,v,a], one row per 20 Hz frame from frame 2\n"
     "  --primitives P.csv   primitive,first_frame,<cue means>[,v,a]: windows of 2 history + 8 future\n"
     "                       frames, stride 8; each value is the mean over the 8 future frames\n"},
    {"stats", pamor::cli::cmd_stats, "pamor stats --fps F --out S.json M1.csv [M2.csv ...]",
     "cue statistics of a set of clips, as JSON",
     "  --fps F      the rate of every listed clip; each is resampled to 20 Hz first\n"
     "  --out S.json {\"mean\":{\"s\",\"bz\",\"theta\",\"speed\",\"accel\"},\"std\":{...},\"q_v\":[q10,q90],\"q_a\":[q10,q90]}\n"},
    {"resample", pamor::cli::cmd_resample, "pamor resample --in M.csv --fps F --fps-out R --out M2.csv [--ground]",
     "resample a motion CSV (linear for positions and angles, slerp for the root orientation)",
     "  --in M.csv --fps F   the input and its rate\n"
     "  --fps-out R          the output rate; frames at t = k / R for every k with t within the clip\n"
     "  --ground             shift the clip vertically so its feet stand on z = 0: the 5th percentile over\n"
     "                       frames of the lower ankle keypoint is put at 0.036 m, its height standing flat\n"},
    {"generate", pamor::cli::cmd_generate,
     "pamor generate --model DIR --prompt TEXT [--valence V] [--arousal A] [--seconds S] [--seed N] --out M.csv [--fps F] [--script E.json] [--guidance T,V,A] [--guidance-steps K] [--guidance-rescale PHI] [--no-ground-correction] [--boundary-blend N] [--strict-prompt] | "
     "pamor generate --model DIR --batch JOBS.jsonl --results OUT.jsonl [--fps F] [--threads N] [--no-ground-correction] [--boundary-blend N] [--strict-prompt]",
     "roll a model out: whole-body G1 motion for an action and an affect, with edits while it moves",
     "  --model DIR          a model folder (weights/pamor-small); every file is checked against its manifest\n"
     "  --prompt TEXT        the action in words, e.g. \"wave right hand\"\n"
     "  --valence, --arousal the affect in [-1, 1] (default 0, 0)\n"
     "  --seconds S          how much motion (default 10), in whole 400 ms primitives\n"
     "  --seed N             the noise seed (default 1): same seed, same machine -> the same motion\n"
     "  --out M.csv          a motion CSV (36 columns) at --fps (default 20; resampled otherwise)\n"
     "  --script E.json      edits during the rollout, each applied at the first primitive starting at or after\n"
     "                       its time: [{\"t\": 4.0, \"prompt\": \"bow\"}, {\"t\": 6.0, \"valence\": -0.6}]; values\n"
     "                       outside [-1, 1] are clamped, as live commands are\n"
     "  --guidance T,V,A     the composer's weights of the text, valence and arousal priors, each in [0, 20]\n"
     "                       (default: the model's, 5,2,2); a prior with weight 0 is not evaluated\n"
     "  --guidance-steps K   the valence and arousal guidance only on the first K of the 10 denoising steps,\n"
     "                       from the noisiest, K in [1, 10] (default: the model's, 10); on the later steps\n"
     "                       those priors are not evaluated\n"
     "  --guidance-rescale PHI  guidance rescaling (Lin et al. 2024) of the composed x0 prediction towards the\n"
     "                       spread of the text prior's conditional one, PHI in [0, 1] (default: the model's, 0: off)\n"
     "  --threads N          threads for the networks (default 1)\n"
     "  --tokenizer FILE     CLIP merges (default: the model folder's clip_bpe_merges.txt)\n"
     "  --no-ground-correction  write the poses as decoded: by default each frame whose lowest sole point is\n"
     "                       below z = 0 is raised until it is not (the model's own history is unchanged)\n"
     "  --boundary-blend N   blend the first N frames of each primitive into the velocity of the frames\n"
     "                       before it (position and velocity, a Hermite fade), so that boundaries carry no jerk spike (0..8,\n"
     "                       default 8: the whole primitive; 0: off)\n"
     "  --strict-prompt      refuse (exit 1) a prompt with words outside the model's vocabulary; by default\n"
     "                       they are named on stderr, with the actions the model knows, and it generates anyway\n"
     "  Prints, per primitive, the commanded valence/arousal and those the labeller measures on the motion\n"
     "  generated (with the model's own statistics), then the time per primitive.\n"
     "  --batch JOBS.jsonl   many rollouts on one loaded model: one JSON object per line, {\"prompt\": TEXT,\n"
     "                       \"valence\": V, \"arousal\": A, \"seed\": N, \"seconds\": S, \"guidance\": [T, V, A],\n"
     "                       \"guidance_steps\": K, \"guidance_rescale\": PHI, \"out\": \"M.csv\"}, all but prompt\n"
     "                       optional (defaults as above; out: no CSV). The whole file is checked first.\n"
     "                       Each job starts from the standing pose with its seed:\n"
     "                       the same motion and measures as the single run with those arguments\n"
     "  --results OUT.jsonl  one line per job, in order: {\"job\", \"prompt\", \"valence\", \"arousal\", \"seed\",\n"
     "                       \"guidance\", \"guidance_steps\", \"guidance_rescale\", \"clamped\", \"ground_lift\",\n"
     "                       \"ms\": [min, median, max], \"primitives\": [{\"v\", \"a\"}]}\n"
     "                       (measured as printed above, unrounded); written once all jobs ran\n"},
    {"info", pamor::cli::cmd_info, "pamor info --model DIR [--va-stats] [--selftest]",
     "what a model folder holds (checked against its manifest), the actions it knows, its V-A statistics, its self-test",
     "  --model DIR   a model folder; every file is re-hashed against the manifest first\n"
     "  --va-stats    print only the labeller statistics the model was trained with, as 'pamor stats' writes them\n"
     "  --selftest    re-run the stored self-test vectors (prompt embeddings and a 3-primitive rollout with\n"
     "                injected noise, computed by PyTorch); exit 3 if this build does not reproduce them to 1e-4\n"},
    {"check", pamor::cli::cmd_check,
     "pamor check --in M.csv --fps F [--json OUT.json] [thresholds] | pamor check --batch LIST.txt --fps F --json OUT.json [--threads N] [thresholds]",
     "physical plausibility by kinematic replay in MuJoCo (MuJoCo plugin): exit 0 plausible, 3 implausible",
     "  --in M.csv            one motion CSV; prints a summary, exit 0 if plausible, 3 if not (1 bad input, 2 usage)\n"
     "  --batch LIST.txt      one motion CSV path per line ('#' comments, blank lines skipped; relative paths from\n"
     "                        the current folder); exit 0 once the JSON is written, whatever was dropped\n"
     "  --fps F               the clips' frame rate (frames are reported with their time)\n"
     "  --json OUT.json       the report (batch: a record per clip and a summary of what was dropped and why)\n"
     "  --threads N           batch only: clips checked by N workers, each with its own model (default 1)\n"
     "  --model scene.xml     the G1 MuJoCo scene (default: the shipped assets/g1/mjcf/scene.xml)\n"
     "  --min-root-height H   fail if the pelvis is below H m (default 0.40)\n"
     "  --max-lean DEG        fail if the pelvis or torso z axis tilts more than DEG from vertical (default 60)\n"
     "  --ground-tol M        fail if the robot penetrates the floor deeper than M m (default 0.02)\n"
     "  --self-tol M          fail if two robot links interpenetrate deeper than M m (default 0.01)\n"
     "  --limit-tol RAD       fail if a joint is more than RAD beyond its URDF limit (default 0.02)\n"},
    {"render", pamor::cli::cmd_render,
     "pamor render --in M.csv[,M2.csv...] --fps F --out sheet.png [--frames N] [--cols C] [--size WxH] [--camera AZ,EL,DIST] "
     "[--overlay K.csv] [--overlay-offset DX,DY,DZ] [--title TEXT[|TEXT2...]]",
     "offscreen contact sheet of a clip, or of several clips one row each (MuJoCo plugin; EGL or OSMesa, no display needed)",
     "  --in M.csv --fps F          the clip; several comma-separated clips are one row of N tiles each\n"
     "  --out sheet.png             the PNG (written atomically)\n"
     "  --frames N                  tiles, evenly spaced from the first to the last frame (default 8)\n"
     "  --cols C                    tiles per row (default min(N, 4))\n"
     "  --size WxH                  pixels per tile (default 320x400)\n"
     "  --camera AZ,EL,DIST         fixed azimuth and elevation (deg) and distance (m) of the camera, which\n"
     "                              tracks the pelvis (default 150,-15,3)\n"
     "  --overlay K.csv             keypoints as 'pamor fk' writes them (header, 42 columns, one row per clip\n"
     "                              frame), drawn as a stick figure\n"
     "  --overlay-offset DX,DY,DZ   added to the stick figure (default 0,1,0: 1 m to the robot's left; 0,0,0\n"
     "                              draws it on the robot)\n"
     "  --title TEXT                a line of text at the bottom of the first tile (clipped to its width);\n"
     "                              with several clips, TEXT1|TEXT2|... titles each row's first tile\n"
     "  --model scene.xml           the G1 MuJoCo scene (default: the shipped assets/g1/mjcf/scene.xml)\n"},
    {"bench", pamor::cli::cmd_bench,
     "pamor bench [--preset small|paper] [--threads N] [--precision fp32|bf16|int8] [--primitives K] [--json] [--baselines]",
     "time whole primitives on random weights against the read-bandwidth floor measured in the same run",
     "  --preset      network size (default small)\n"
     "  --precision   how the Linear weights are stored (default fp32); with AVX512-BF16 / VNNI the inputs\n"
     "                of bf16 / int8 Linears are rounded to bf16 / quantised to int8 per row as well\n"
     "  --primitives  timed primitives after 2 warm-up ones (default 20)\n"
     "  --json        one JSON object: preset, threads, precision, primitives, ms_per_primitive{min,median,max},\n"
     "                weight_bytes_per_primitive, read_bandwidth_gbs, floor_ms, ratio_to_floor, realtime_factor, baselines\n"
     "  --baselines   also run PyTorch and ONNX Runtime on the same workload (bench/baselines/run.sh; sets up\n"
     "                OpenBLAS and onnxruntime-node when missing) and report them beside these numbers\n"},
    {"quantize", pamor::cli::cmd_quantize, "pamor quantize --model DIR --precision fp32|bf16|int8 --out DIR2",
     "store a model's Linear weights in bf16 or int8 (per-row scales); the rest is copied",
     "  --model DIR      a model folder (checked against its manifest first)\n"
     "  --precision P    bf16 (round to nearest even) or int8 (symmetric, one fp32 scale per output row)\n"
     "  --out DIR2       the new folder, with a manifest listing the new files' SHA-256\n"},
    {"retarget", pamor::cli::cmd_retarget,
     "pamor retarget --in X.bvh --out Y.csv [--fps-out F] [--report R.json] [--targets K.csv] | "
     "pamor retarget --batch LIST.txt --out-dir DIR [--fps-out F] [--threads N]",
     "human BVH (Bandai-Namco skeleton: 30 fps, Y-up, cm) -> G1 motion CSV, with a quality report",
     "  --in X.bvh       the clip; --out Y.csv  the 36-column motion CSV at --fps-out (default 20)\n"
     "  --report R.json  quality: frames, scale, keypoint error (m), foot slide in contact (m/s), ground\n"
     "                   penetration and contact floating (m), joint-limit hits, jitter; pass + failed checks\n"
     "  --targets K.csv  the scaled human keypoint targets at --fps-out, in the layout of 'pamor fk'\n"
     "  --batch LIST     one BVH path per line (blank lines and '#' lines skipped); writes DIR/<stem>.csv,\n"
     "                   DIR/<stem>.report.json and DIR/summary.json; bad files are reported and skipped\n"
     "                   (exit 1 if any); progress on stderr. --threads N clips in parallel (default 1)\n"
     "  checks (a clip passes when all hold): keypoint error mean <= 0.05 m, max <= 0.20 m; foot slide\n"
     "  mean <= 0.05 m/s, max <= 0.40 m/s; penetration <= 0.005 m; contact floating <= 0.04 m; frames with\n"
     "  a joint at a limit <= 50 %; jitter ratio (robot / target keypoint acceleration) <= 1.5.\n"
     "  See docs/retargeting.md.\n"},
};

void print_overview() {
  std::printf("pamor: real-time affective motion for the Unitree G1\n\nusage: pamor <command> [options]\n\ncommands:\n");
  for (const Command& c : kCommands) std::printf("  %-9s %s\n", c.name, c.summary);
  std::printf("\nRun 'pamor <command> --help' for a command's options.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    print_overview();
    return argc < 2 ? 2 : 0;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
          std::printf("usage: %s\n\n%s\n\n%s", c.usage, c.summary, c.details);
          return 0;
        }
      return c.run(argc - 2, argv + 2);
    } catch (const pamor::cli::UsageError& e) {
      std::fprintf(stderr, "pamor %s: %s\nusage: %s\n", c.name, e.what(), c.usage);
      return 2;
    } catch (const pamor::Error& e) {
      std::fprintf(stderr, "pamor %s: %s\n", c.name, e.what());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pamor %s: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "pamor: unknown command '%s'\n", argv[1]);
  print_overview();
  return 2;
}
