// pamor: the command-line front end of the PAMoR core.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "kernel_description.hpp"
#include "pamor/util/error.hpp"

namespace {

// The command table (command_table.hpp) holds each command's options and help; this maps its names
// to the functions that run them.
struct Runner {
  const char* name;
  int (*run)(int, char**);
};

const Runner kRunners[] = {
    {"fk", pamor::cli::cmd_fk},         {"features", pamor::cli::cmd_features}, {"label", pamor::cli::cmd_label},
    {"stats", pamor::cli::cmd_stats},   {"resample", pamor::cli::cmd_resample}, {"generate", pamor::cli::cmd_generate},
    {"info", pamor::cli::cmd_info},     {"check", pamor::cli::cmd_check},       {"render", pamor::cli::cmd_render},
    {"bench", pamor::cli::cmd_bench},   {"quantize", pamor::cli::cmd_quantize}, {"retarget", pamor::cli::cmd_retarget},
    {"send", pamor::cli::cmd_send},     {"log2csv", pamor::cli::cmd_log2csv},   {"serve", pamor::cli::cmd_serve},
    {"g1", pamor::cli::cmd_g1},         {"sim", pamor::cli::cmd_sim},
    {"affect-sim", pamor::cli::cmd_affect_sim}, {"study", pamor::cli::cmd_study},
};

void print_overview() {
  std::printf("pamor: real-time affective motion for the Unitree G1\n\nusage: pamor <command> [options]\n\ncommands:\n");
  for (const pamor::cli::CommandSpec& c : pamor::cli::command_table()) std::printf("  %-9s %s\n", c.name.c_str(), c.summary.c_str());
  std::printf("\nRun 'pamor <command> --help' for a command's options.\n");
}

int run(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    print_overview();
    return argc < 2 ? 2 : 0;
  }
  for (const Runner& c : kRunners) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    const pamor::cli::CommandSpec& spec = pamor::cli::command_spec(c.name);
    try {
      for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
          std::fputs(pamor::cli::help_text(spec).c_str(), stdout);
          return 0;
        }
      return c.run(argc - 2, argv + 2);
    } catch (const pamor::cli::UsageError& e) {
      std::fprintf(stderr, "pamor %s: %s\nusage: %s\n", c.name, e.what(), spec.usage.c_str());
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

}  // namespace

#if defined(PAMOR_CLI_MODULE)
// The entry a dispatching launcher (launcher.cpp) calls in the variant it chose; module.map keeps
// every other symbol of the module to itself.
extern "C" __attribute__((visibility("default"))) int pamor_cli_main(int argc, char** argv, const char* cpu_variant) {
  pamor::cli::cpu_variant_note() = cpu_variant ? cpu_variant : "";
  return run(argc, argv);
}
#else
int main(int argc, char** argv) { return run(argc, argv); }
#endif
