// pamor check: the MuJoCo plausibility filter on one clip or on a list of clips.
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>

#include "args.hpp"
#include "batch_runner.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "motion_input.hpp"
#include "mujoco_assets.hpp"
#include "pamor/io/json.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/mujoco/plausibility.hpp"

namespace pamor::cli {
namespace {

namespace mj = pamor::mujoco;
using json::Value;

constexpr int kImplausible = 3;

// The defaults `pamor check --help` states are the plugin's.
constexpr mj::PlausibilityThresholds kPluginDefaults{};
static_assert(kPluginDefaults.min_root_height == check_defaults::kMinRootHeight && kPluginDefaults.max_lean_deg == check_defaults::kMaxLeanDeg &&
              kPluginDefaults.ground_tol == check_defaults::kGroundTol && kPluginDefaults.self_tol == check_defaults::kSelfTol &&
              kPluginDefaults.limit_tol == check_defaults::kLimitTol);

mj::PlausibilityThresholds thresholds_from(const Args& a) {
  namespace cd = check_defaults;
  mj::PlausibilityThresholds t;
  t.min_root_height = a.get_double("--min-root-height", cd::kMinRootHeight, Range::any());
  t.max_lean_deg = a.get_double("--max-lean", cd::kMaxLeanDeg, Range::positive(180.0));
  t.ground_tol = a.get_double("--ground-tol", cd::kGroundTol, Range::at_least(0.0));
  t.self_tol = a.get_double("--self-tol", cd::kSelfTol, Range::at_least(0.0));
  t.limit_tol = a.get_double("--limit-tol", cd::kLimitTol, Range::at_least(0.0));
  return t;
}

Value thresholds_json(const mj::PlausibilityThresholds& t) {
  return Value::from_object({{"min_root_height", Value::from_number(t.min_root_height)},
                             {"max_lean_deg", Value::from_number(t.max_lean_deg)},
                             {"ground_tol", Value::from_number(t.ground_tol)},
                             {"self_tol", Value::from_number(t.self_tol)},
                             {"limit_tol", Value::from_number(t.limit_tol)}});
}

Value report_json(const std::string& file, const mj::PlausibilityReport& r, double fps) {
  Value::Object checks;
  for (std::size_t i = 0; i < mj::kNumChecks; ++i) {
    const auto id = static_cast<mj::Check>(i);
    const mj::CheckOutcome& c = r.checks[i];
    Value::Object o{{"pass", Value::from_bool(!c.failed)},
                    {"worst", Value::from_number(c.worst)},
                    {"unit", Value::from_string(mj::check_unit(id))},
                    {"frame", c.frame >= 0 ? Value::from_number(static_cast<double>(c.frame)) : Value()},
                    {"time_s", c.frame >= 0 ? Value::from_number(static_cast<double>(c.frame) / fps) : Value()},
                    {"where", Value::from_string(c.where)},
                    {"frames_failed", Value::from_number(static_cast<double>(c.frames_failed))}};
    if (id != mj::Check::kFinite) o.emplace_back("threshold", Value::from_number(c.threshold));
    checks.emplace_back(mj::check_name(id), Value::from_object(std::move(o)));
  }
  Value::Array reasons, failed;
  for (const std::string& s : r.reasons(fps)) reasons.push_back(Value::from_string(s));
  for (std::size_t i = 0; i < mj::kNumChecks; ++i)
    if (r.checks[i].failed) failed.push_back(Value::from_string(mj::check_name(static_cast<mj::Check>(i))));
  return Value::from_object({{"path", Value::from_string(file)},
                             {"frames", Value::from_number(static_cast<double>(r.frames))},
                             {"pass", Value::from_bool(r.pass)},
                             {"failed", Value::from_array(std::move(failed))},
                             {"reasons", Value::from_array(std::move(reasons))},
                             {"checks", Value::from_object(std::move(checks))}});
}

void write_json(const std::string& path, const Value& v) {
  AtomicFileWriter w(path);
  w.stream() << json::dump(v, 1) << '\n';
  w.commit();
}

void print_summary(const std::string& file, const mj::PlausibilityReport& r, double fps) {
  std::printf("%s: %zu frames (%.2f s at %g fps): %s\n", file.c_str(), r.frames, static_cast<double>(r.frames) / fps, fps,
              r.pass ? "plausible" : "IMPLAUSIBLE");
  for (std::size_t i = 0; i < mj::kNumChecks; ++i) {
    const auto id = static_cast<mj::Check>(i);
    const mj::CheckOutcome& c = r.checks[i];
    const char* verdict = c.failed ? "FAIL" : "ok";
    if (id == mj::Check::kFinite) {
      std::printf("  %-19s %-4s %zu non-finite frame(s)\n", mj::check_name(id), verdict, c.frames_failed);
      continue;
    }
    const char* bound = id == mj::Check::kRootHeight ? ">=" : "<=";
    const char* agg = id == mj::Check::kRootHeight ? "min" : "max";
    if (c.frame < 0)
      std::printf("  %-19s %-4s none (%s %g %s)\n", mj::check_name(id), verdict, bound, c.threshold, mj::check_unit(id));
    else
      std::printf("  %-19s %-4s %s %.4g %s at frame %ld (t=%.2f s)%s%s; %s %g, %zu frame(s) fail\n", mj::check_name(id), verdict,
                  agg, c.worst, mj::check_unit(id), c.frame, static_cast<double>(c.frame) / fps, c.where.empty() ? "" : ", ",
                  c.where.c_str(), bound, c.threshold, c.frames_failed);
  }
}

std::vector<std::string> read_list(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open for reading");
  std::vector<std::string> files;
  std::string line;
  while (std::getline(in, line)) {
    const auto a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos || line[a] == '#') continue;
    const auto b = line.find_last_not_of(" \t\r");
    files.push_back(line.substr(a, b - a + 1));
  }
  if (in.bad()) throw Error(path + ": read error");
  if (files.empty()) throw Error(path + ": lists no clips");
  return files;
}

// One clip's outcome in a batch: its report, or why it could not be read. An unreadable clip is
// an outcome (dropped for its input), not a failed job (batch_runner.hpp).
struct BatchItem {
  bool readable = false;
  mj::PlausibilityReport report;
  std::string error;
};

int run_batch(const Args& args, double fps, const mj::PlausibilityThresholds& t, const std::string& scene) {
  if (!args.has("--json")) throw UsageError("--batch needs --json OUT.json");
  const std::string out = args.str("--json");
  BatchOptions batch;
  batch.threads = args.get_size("--threads", check_defaults::kThreads, 1, kMaxBatchThreads);
  batch.progress = "pamor check";
  batch.unit = "clips";
  const std::vector<std::string> files = read_list(args.str("--batch"));
  // One model per worker (MuJoCo's data is per thread); loaded one after another, as XML loading
  // is not known to be thread-safe in 2.2.2.
  const BatchResult<BatchItem> result = run_jobs_with_state<BatchItem>(
      files.size(), batch, [&](std::size_t) { return std::make_unique<mj::PlausibilityFilter>(scene); },
      [&](std::size_t i, std::unique_ptr<mj::PlausibilityFilter>& filter) {
        BatchItem item;
        try {  // bad data is the clip's outcome; any other exception fails the job
          item.report = filter->evaluate(read_motion_input(files[i], fps), t);
          item.readable = true;
        } catch (const Error& e) {
          item.error = e.what();
        }
        return item;
      });
  if (result.exit_status() != 0)
    throw Error(std::to_string(result.failed) + " of " + std::to_string(files.size()) + " clips could not be checked (see above); no report written");
  const int threads = static_cast<int>(result.threads);

  Value::Array records;
  std::map<std::string, double> dropped_by;  // a clip that fails several checks counts under each
  std::size_t kept = 0, unreadable = 0, frames = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const BatchItem& it = *result.jobs[i].result;
    if (!it.readable) {
      ++unreadable;
      records.push_back(Value::from_object({{"path", Value::from_string(files[i])},
                                            {"pass", Value::from_bool(false)},
                                            {"failed", Value::from_array({Value::from_string("input")})},
                                            {"reasons", Value::from_array({Value::from_string("input: " + it.error)})},
                                            {"error", Value::from_string(it.error)}}));
      continue;
    }
    frames += it.report.frames;
    if (it.report.pass) ++kept;
    for (std::size_t c = 0; c < mj::kNumChecks; ++c)
      if (it.report.checks[c].failed) dropped_by[mj::check_name(static_cast<mj::Check>(c))] += 1;
    records.push_back(report_json(files[i], it.report, fps));
  }
  const double secs = result.wall_s;
  Value::Object by;
  if (unreadable) by.emplace_back("input", Value::from_number(static_cast<double>(unreadable)));
  for (const auto& [name, n] : dropped_by) by.emplace_back(name, Value::from_number(n));
  const std::size_t dropped = files.size() - kept;
  const Value summary = Value::from_object({{"clips", Value::from_number(static_cast<double>(files.size()))},
                                            {"kept", Value::from_number(static_cast<double>(kept))},
                                            {"dropped", Value::from_number(static_cast<double>(dropped))},
                                            {"dropped_by", Value::from_object(std::move(by))},
                                            {"frames_checked", Value::from_number(static_cast<double>(frames))},
                                            {"seconds", Value::from_number(secs)},
                                            {"threads", Value::from_number(threads)}});
  write_json(out, Value::from_object({{"fps", Value::from_number(fps)},
                                      {"thresholds", thresholds_json(t)},
                                      {"summary", summary},
                                      {"files", Value::from_array(std::move(records))}}));
  std::printf("%zu clips: %zu kept, %zu dropped (%zu unreadable)", files.size(), kept, dropped, unreadable);
  for (const auto& [name, n] : dropped_by) std::printf(", %s %g", name.c_str(), n);
  std::printf("; %.1f clips/s, %.0f frames/s (%d thread%s)\n", static_cast<double>(files.size()) / secs,
              static_cast<double>(frames) / secs, threads, threads == 1 ? "" : "s");
  return 0;
}

}  // namespace

int cmd_check(int argc, char** argv) {
  const Args args(argc, argv, command_spec("check"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  if (args.has("--in") == args.has("--batch")) throw UsageError("give exactly one of --in M.csv and --batch LIST.txt");
  const double fps = args.get_double("--fps", Range::positive(kMaxFps));
  const mj::PlausibilityThresholds t = thresholds_from(args);
  if (args.has("--json") && args.str("--json").empty()) throw UsageError("--json needs a file name");
  if (args.has("--in")) {
    if (args.has("--threads")) throw UsageError("--threads is for --batch");
    const std::string in = args.str("--in");
    const Motion m = read_motion_input(in, fps);  // bad input is reported before the model loads
    mj::PlausibilityFilter filter(args.has("--model") ? args.str("--model") : default_g1_scene());
    const mj::PlausibilityReport r = filter.evaluate(m, t);
    if (args.has("--json")) {
      Value v = report_json(in, r, fps);
      Value::Object o = v.as_object();
      o.insert(o.begin() + 2, {"fps", Value::from_number(fps)});
      o.emplace_back("thresholds", thresholds_json(t));
      write_json(args.str("--json"), Value::from_object(std::move(o)));
    }
    print_summary(in, r, fps);
    return r.pass ? 0 : kImplausible;
  }
  return run_batch(args, fps, t, args.has("--model") ? args.str("--model") : default_g1_scene());
}

}  // namespace pamor::cli
