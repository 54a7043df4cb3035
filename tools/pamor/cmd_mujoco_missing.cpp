// Stand-ins for the MuJoCo commands in a build without the plugin: a clear message, exit 2.
#include <cstdio>

#include "commands.hpp"

namespace pamor::cli {

#if !defined(PAMOR_HAVE_MUJOCO)
int cmd_check(int, char**) {
  std::fprintf(stderr, "pamor check: this build has no MuJoCo plugin (install libmujoco-dev and rebuild with PAMOR_WITH_MUJOCO=ON)\n");
  return 2;
}
#endif

#if !defined(PAMOR_HAVE_MUJOCO)
int cmd_affect_sim(int, char**) {
  std::fprintf(stderr,
               "pamor affect-sim: this build has no MuJoCo plugin (install libmujoco-dev and rebuild with PAMOR_WITH_MUJOCO=ON)\n");
  return 2;
}
#endif

#if !defined(PAMOR_HAVE_MUJOCO_RENDER)
int cmd_render(int, char**) {
  std::fprintf(stderr,
               "pamor render: this build has no MuJoCo renderer (needs the MuJoCo plugin, EGL or OSMesa, and libpng; "
               "see docs/mujoco.md)\n");
  return 2;
}
#endif

}  // namespace pamor::cli
