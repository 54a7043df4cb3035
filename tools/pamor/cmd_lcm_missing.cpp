// Stand-ins for the LCM commands in a build without the plugin: a clear message, exit 2.
#include <cstdio>

#include "commands.hpp"

namespace pamor::cli {

#if !defined(PAMOR_HAVE_LCM)
namespace {
int no_lcm(const char* name) {
  std::fprintf(stderr,
               "pamor %s: this build has no LCM plugin (install liblcm-dev liblcm-bin and rebuild with PAMOR_WITH_LCM=ON; "
               "see docs/lcm.md)\n",
               name);
  return 2;
}
}  // namespace
int cmd_send(int, char**) { return no_lcm("send"); }
int cmd_log2csv(int, char**) { return no_lcm("log2csv"); }
int cmd_serve(int, char**) { return no_lcm("serve"); }
#endif

#if defined(PAMOR_HAVE_LCM) && !defined(PAMOR_HAVE_LCM_SERVE)
int cmd_serve(int, char**) {
  std::fprintf(stderr, "pamor serve: this build has no runtime player (include/pamor/runtime/player.hpp was absent when it was configured)\n");
  return 2;
}
#endif

}  // namespace pamor::cli
