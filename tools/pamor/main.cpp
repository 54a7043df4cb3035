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
