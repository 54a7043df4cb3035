// pamor retarget: human BVH (Bandai-Namco skeleton) -> G1 motion CSV, one clip or a batch.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "args.hpp"
#include "batch_runner.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "pamor/io/json.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/mocap/bvh.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/retarget/retarget.hpp"

namespace pamor::cli {
namespace {

void write_targets_csv(const std::string& path, const std::vector<Keypoints<double>>& targets) {
  std::vector<std::string> header;  // the layout of 'pamor fk'
  for (const char* name : kKeypointNames)
    for (const char* axis : {"_x", "_y", "_z"}) header.push_back(std::string(name) + axis);
  std::vector<double> values;
  values.reserve(targets.size() * 3 * kNumKeypoints);
  for (const Keypoints<double>& k : targets)
    for (const Vec3<double>& p : k) values.insert(values.end(), {p.x(), p.y(), p.z()});
  write_numeric_csv(path, header, values, 3 * kNumKeypoints);
}

void write_json(const std::string& path, const json::Value& v) {
  AtomicFileWriter w(path);
  w.stream() << json::dump(v, 2) << '\n';
  w.commit();
}

/// Retargets one file and writes its outputs (each atomically); returns the quality.
retarget::QualityMetrics retarget_file(const std::string& in, const std::string& out_csv, const std::string& report,
                                       const std::string& targets, double fps_out) {
  const mocap::BvhClip clip = mocap::read_bvh(in);
  retarget::RetargetOptions opt;
  opt.fps_out = fps_out;
  const retarget::RetargetResult r = retarget::retarget_clip(clip, in, opt);
  write_motion_csv(out_csv, r.motion);
  if (!report.empty()) write_json(report, retarget::quality_to_json(r.quality, in, opt.thresholds));
  if (!targets.empty()) write_targets_csv(targets, r.targets);
  return r.quality;
}

std::string stem_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

int run_batch(const Args& args) {
  for (const char* o : {"--in", "--out", "--report", "--targets"})
    if (args.has(o)) throw UsageError(std::string(o) + " is for a single clip; --batch writes into --out-dir");
  const std::string list_path = args.str("--batch");
  const std::string dir = args.str("--out-dir");
  const double fps_out = args.get_double("--fps-out", retarget_defaults::kFpsOut, Range::positive(kMaxFps));
  BatchOptions batch;
  batch.threads = args.get_size("--threads", retarget_defaults::kThreads, 1, kMaxBatchThreads);
  batch.progress = "pamor retarget";
  batch.unit = "clips";
  std::ifstream list(list_path);
  if (!list) throw Error(list_path + ": cannot open for reading");
  std::vector<std::string> paths;
  std::map<std::string, std::size_t> stems;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(list, line)) {
    ++line_no;
    const std::string_view t = pamor::detail::trim(line);
    if (t.empty() || t.front() == '#') continue;
    const std::string path(t);
    const auto [it, fresh] = stems.emplace(stem_of(path), line_no);
    if (!fresh)
      throw Error(list_path + ":" + std::to_string(line_no) + ": '" + stem_of(path) + "' again (first on line " +
                  std::to_string(it->second) + "): the outputs would overwrite each other");
    paths.push_back(path);
  }
  if (paths.empty()) throw Error(list_path + ": no BVH paths listed");
  {  // the output folder must exist and be writable: probe it once instead of failing every clip
    AtomicFileWriter probe(dir + "/.pamor_write_probe");
  }

  const BatchResult<retarget::QualityMetrics> outcome = run_jobs<retarget::QualityMetrics>(paths.size(), batch, [&](std::size_t i) {
    const std::string base = dir + "/" + stem_of(paths[i]);
    return retarget_file(paths[i], base + ".csv", base + ".report.json", "", fps_out);
  });
  const double wall = outcome.wall_s;

  // Summary: counts, pass/fail per check, mean/max of every metric over the clips that ran.
  using json::Value;
  std::size_t ok = 0, pass = 0, frames_in = 0, frames_out = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t>> per_check;  // name -> pass, fail
  std::vector<std::string> check_order;
  std::map<std::string, std::pair<double, double>> metric;               // name -> sum, max
  std::vector<std::string> metric_order;
  Value::Array errors, failed_clips;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const JobOutcome<retarget::QualityMetrics>& o = outcome.jobs[i];
    if (!o.ok()) {
      errors.push_back(Value::from_object({{"path", Value::from_string(paths[i])}, {"error", Value::from_string(o.error)}}));
      continue;
    }
    ++ok;
    const retarget::QualityMetrics& quality = *o.result;
    frames_in += quality.frames_in;
    frames_out += quality.frames_out;
    const bool p = retarget::quality_pass(quality);
    pass += p ? 1 : 0;
    if (!p) failed_clips.push_back(Value::from_string(stem_of(paths[i])));
    for (const retarget::QualityCheck& c : retarget::quality_checks(quality)) {
      if (!per_check.count(c.name)) check_order.push_back(c.name);
      auto& pc = per_check[c.name];
      (c.pass() ? pc.first : pc.second) += 1;
      if (!metric.count(c.name)) metric_order.push_back(c.name), metric[c.name] = {0.0, 0.0};
      metric[c.name].first += c.value;
      metric[c.name].second = std::max(metric[c.name].second, c.value);
    }
  }
  Value::Object checks, metrics;
  for (const std::string& n : check_order)
    checks.emplace_back(n, Value::from_object({{"pass", Value::from_number(double(per_check[n].first))},
                                               {"fail", Value::from_number(double(per_check[n].second))}}));
  for (const std::string& n : metric_order)
    metrics.emplace_back(n, Value::from_object({{"mean", Value::from_number(ok ? metric[n].first / double(ok) : 0.0)},
                                                {"max", Value::from_number(metric[n].second)}}));
  const Value summary = Value::from_object({{"list", Value::from_string(list_path)},
                                            {"clips", Value::from_number(double(paths.size()))},
                                            {"retargeted", Value::from_number(double(ok))},
                                            {"errors", Value::from_number(double(paths.size() - ok))},
                                            {"pass", Value::from_number(double(pass))},
                                            {"fail", Value::from_number(double(ok - pass))},
                                            {"frames_in", Value::from_number(double(frames_in))},
                                            {"frames_out", Value::from_number(double(frames_out))},
                                            {"fps_out", Value::from_number(fps_out)},
                                            {"threads", Value::from_number(double(outcome.threads))},
                                            {"wall_time_s", Value::from_number(wall)},
                                            {"checks", Value::from_object(std::move(checks))},
                                            {"metrics", Value::from_object(std::move(metrics))},
                                            {"failed_clips", Value::from_array(std::move(failed_clips))},
                                            {"error_list", Value::from_array(std::move(errors))}});
  write_json(dir + "/summary.json", summary);
  std::printf("pamor retarget: %zu clips in %.1f s: %zu retargeted (%zu pass all checks), %zu errors -> %s/summary.json\n",
              paths.size(), wall, ok, pass, paths.size() - ok, dir.c_str());
  return outcome.exit_status();
}

}  // namespace

int cmd_retarget(int argc, char** argv) {
  const Args args(argc, argv, command_spec("retarget"));
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  if (args.has("--batch") || args.has("--out-dir")) return run_batch(args);
  if (args.has("--threads")) throw UsageError("--threads is for --batch");
  const std::string in = args.str("--in"), out = args.str("--out");
  const double fps_out = args.get_double("--fps-out", retarget_defaults::kFpsOut, Range::positive(kMaxFps));
  const retarget::QualityMetrics q = retarget_file(in, out, args.has("--report") ? args.str("--report") : "",
                                                   args.has("--targets") ? args.str("--targets") : "", fps_out);
  std::printf("pamor retarget: %s: %zu frames at %.4g fps -> %zu frames at %.4g fps, %s\n", in.c_str(), q.frames_in, q.fps_in,
              q.frames_out, q.fps_out, retarget::quality_pass(q) ? "passes all checks" : "FAILS some checks (see --report)");
  return 0;
}

}  // namespace pamor::cli
