// The JSON documents the tools read, each through its own reader on the same input: labeller
// statistics (`pamor label --stats`, include/pamor/affect/va_stats.hpp), the edit script of
// `pamor generate --script`, the jobs of `pamor generate --batch` (one object per line) and a
// rater's answers for `pamor study score` (tools/pamor/). Their checks come after the JSON parser's.
#include <cmath>

#include "fuzz_common.hpp"
#include "generate_jobs.hpp"
#include "generate_script.hpp"
#include "pamor/affect/va_stats.hpp"
#include "study_score.hpp"

namespace {

template <class F> void refused_or_ok(F&& f) {
  try {
    f();
  } catch (const pamor::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor;
  const std::string_view text = fuzz::as_text(data, size);
  refused_or_ok([&] {
    const affect::VaStats st = affect::parse_va_stats(text, "fuzz stats");
    for (std::size_t i = 0; i < affect::kNumCues; ++i)
      if (!(affect::cue(st.std, i) >= 0.0)) fuzz::finding("va stats: a negative std was accepted");
  });
  refused_or_ok([&] { (void)cli::study::parse_answers(text, "fuzz answers"); });
  static const std::string path = fuzz::scratch_dir() + "/fuzz.json";
  fuzz::write_file(path, text);
  refused_or_ok([&] {
    for (const auto& e : cli::generate_detail::read_script(path))
      if (!(e.t >= 0.0) || !std::isfinite(e.t)) fuzz::finding("script: a bad time was accepted");
  });
  refused_or_ok([&] {
    for (const cli::GenerateJob& j : cli::read_jobs(path))
      if (j.prompt.empty() || !(j.seconds > 0.0) || std::abs(j.valence) > 1.0 || std::abs(j.arousal) > 1.0)
        fuzz::finding("jobs: a job outside its ranges was accepted");
  });
  return 0;
}
