// Stand-ins for the DDS commands in a build without the plugins they need: a clear message, exit 2.
#include <cstdio>

#include "commands.hpp"

namespace pamor::cli {

#if !defined(PAMOR_HAVE_DDS)
int cmd_g1(int, char**) {
  std::fprintf(stderr, "pamor g1: this build has no DDS plugin (install cyclonedds-dev cyclonedds-tools and rebuild; see docs/g1.md)\n");
  return 2;
}
#endif

#if !defined(PAMOR_HAVE_DDS) || !defined(PAMOR_HAVE_MUJOCO)
int cmd_sim(int, char**) {
  std::fprintf(stderr,
               "pamor sim: this build has no DDS plugin or no MuJoCo plugin, and needs both (install cyclonedds-dev "
               "cyclonedds-tools libmujoco-dev and rebuild; see docs/g1.md)\n");
  return 2;
}
#endif

}  // namespace pamor::cli
