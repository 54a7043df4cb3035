#pragma once

namespace pamor::cli {

// Each command gets the arguments after its name and returns the exit status. Errors are thrown
// (pamor::Error for bad data, UsageError for bad arguments) and reported by main().
int cmd_fk(int argc, char** argv);
int cmd_features(int argc, char** argv);
int cmd_label(int argc, char** argv);
int cmd_stats(int argc, char** argv);
int cmd_resample(int argc, char** argv);
int cmd_generate(int argc, char** argv);
int cmd_info(int argc, char** argv);
int cmd_bench(int argc, char** argv);
int cmd_quantize(int argc, char** argv);
int cmd_retarget(int argc, char** argv);
int cmd_study(int argc, char** argv);
// MuJoCo plugin commands; in a build without the plugin (or without a GL back end for render)
// they report that and return 2 (cmd_mujoco_missing.cpp).
int cmd_check(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_affect_sim(int argc, char** argv);
// LCM plugin commands; in a build without the plugin they report that and return 2
// (cmd_lcm_missing.cpp).
int cmd_send(int argc, char** argv);
int cmd_log2csv(int argc, char** argv);
int cmd_serve(int argc, char** argv);
// DDS plugin commands (sim also needs the MuJoCo plugin); without them they report that and
// return 2 (cmd_dds_missing.cpp).
int cmd_g1(int argc, char** argv);
int cmd_sim(int argc, char** argv);

}  // namespace pamor::cli
