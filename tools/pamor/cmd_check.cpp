// pamor check: the MuJoCo plausibility filter on one clip or on a list of clips.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "args.hpp"
#include "commands.hpp"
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

mj::PlausibilityThresholds thresholds_from(const Args& a) {
  mj::PlausibilityThresholds t;
  const auto non_negative = [&](const char* name, double& v) {
    if (!a.has(name)) return;
    v = a.number(name, false);
    if (v < 0) throw UsageError(std::string(name) + " must not be negative, got " + a.str(name));
  };
  if (a.has("--min-root-height")) t.min_root_height = a.number("--min-root-height", false);
  if (a.has("--max-lean")) {
    t.max_lean_deg = a.number("--max-lean", true);
    if (t.max_lean_deg > 180) throw UsageError("--max-lean must be at most 180 degrees, got " + a.str("--max-lean"));
  }
  non_negative("--ground-tol", t.ground_tol);
  non_negative("--self-tol", t.self_tol);
  non_negative("--limit-tol", t.limit_tol);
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

Motion read_clip(const std::string& path, double fps) {
  Motion m = read_motion_csv(path, fps);
  if (m.frames.empty()) throw Error(path + ": no frames");
  return m;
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

// One clip's outcome in a batch: its report, or why it could not be read.
struct BatchItem {
  bool readable = false;
  mj::PlausibilityReport report;
  std::string error;
};

int run_batch(const Args& args, double fps, const mj::PlausibilityThresholds& t, const std::string& scene) {
  if (!args.has("--json")) throw UsageError("--batch needs --json OUT.json");
  const std::string out = args.str("--json");
  int threads = 1;
  if (args.has("--threads")) {
    const double n = args.number("--threads", true);
    if (n != std::floor(n) || n > 64) throw UsageError("--threads must be a whole number from 1 to 64, got " + args.str("--threads"));
    threads = static_cast<int>(n);
  }
  const std::vector<std::string> files = read_list(args.str("--batch"));
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), files.size()));
  // One model per worker (MuJoCo's data is per thread); loaded one after another, as XML loading
  // is not known to be thread-safe in 2.2.2.
  std::vector<std::unique_ptr<mj::PlausibilityFilter>> filters;
  for (int k = 0; k < threads; ++k) filters.push_back(std::make_unique<mj::PlausibilityFilter>(scene));
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<BatchItem> items(files.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&](mj::PlausibilityFilter& filter) {
    try {
      for (std::size_t i; (i = next++) < files.size();) {
        try {
          items[i].report = filter.evaluate(read_clip(files[i], fps), t);
          items[i].readable = true;
        } catch (const Error& e) {
          items[i].error = e.what();
        }
      }
    } catch (...) {  // not a data error (e.g. out of memory): stop and report it from the main thread
      const std::lock_guard<std::mutex> lock(failure_mutex);
      failure = std::current_exception();
      next = files.size();
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work, std::ref(*filters[static_cast<std::size_t>(k)]));
  work(*filters[0]);
  for (std::thread& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);

  Value::Array records;
  std::map<std::string, double> dropped_by;  // a clip that fails several checks counts under each
  std::size_t kept = 0, unreadable = 0, frames = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const BatchItem& it = items[i];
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
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  const Args args(argc, argv,
                  {"--in", "--batch", "--fps", "--json", "--model", "--min-root-height", "--max-lean", "--ground-tol",
                   "--self-tol", "--limit-tol", "--threads"},
                  {});
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  if (args.has("--in") == args.has("--batch")) throw UsageError("give exactly one of --in M.csv and --batch LIST.txt");
  const double fps = args.number("--fps", true);
  const mj::PlausibilityThresholds t = thresholds_from(args);
  if (args.has("--json") && args.str("--json").empty()) throw UsageError("--json needs a file name");
  if (args.has("--in")) {
    if (args.has("--threads")) throw UsageError("--threads is for --batch");
    const std::string in = args.str("--in");
    const Motion m = read_clip(in, fps);  // bad input is reported before the model loads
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
