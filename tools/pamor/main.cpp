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
};

const Command kCommands[] = {
    {"fk", pamor::cli::cmd_fk, "pamor fk --in M.csv --fps F --out K.csv",
     "forward kinematics: the 14 keypoints (42 columns, world frame) of every frame"},
    {"features", pamor::cli::cmd_features,
     "pamor features --in M.csv --fps F --out X.csv | pamor features --decode --in X.csv --out M.csv",
     "69-d motion features at 20 Hz (and back to a 20 Hz motion CSV)"},
    {"label", pamor::cli::cmd_label,
     "pamor label --in M.csv --fps F [--stats S.json] --out L.csv [--primitives P.csv]",
     "per-frame affect cues at 20 Hz (and valence/arousal with corpus statistics)"},
    {"stats", pamor::cli::cmd_stats, "pamor stats --fps F --out S.json M1.csv [M2.csv ...]",
     "cue statistics of a set of clips, as JSON"},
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
          std::printf("%s\n  %s\n", c.usage, c.summary);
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
