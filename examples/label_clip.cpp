// Measuring affect on a G1 clip: read a motion CSV, resample to 20 Hz, compute the kinematic cues
// and label every 400 ms primitive with valence and arousal.
//   example_label_clip <motion.csv> <fps>
// Real models ship their corpus statistics; here the clip's own statistics stand in for them.
#include <cstdio>
#include <cstdlib>

#include <pamor/affect/va_labeller.hpp>
#include <pamor/motion/motion_csv.hpp>
#include <pamor/motion/resample.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <motion.csv> <fps>\n", argv[0]);
    return 2;
  }
  try {
    const pamor::Motion clip = pamor::resample(pamor::read_motion_csv(argv[1], std::atof(argv[2])), 20.0);
    const std::vector<pamor::affect::Cues> cues = pamor::affect::compute_cues(clip.frames, clip.fps, argv[1]);
    const pamor::affect::VaStats stats = pamor::affect::compute_va_stats(cues);
    const std::vector<pamor::affect::VaLabel> labels = pamor::affect::label_primitives(cues, stats);
    for (std::size_t k = 0; k < labels.size(); ++k)
      std::printf("primitive %-3zu  valence %+.2f  arousal %+.2f\n", k, labels[k].v, labels[k].a);
  } catch (const pamor::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
