// `pamor generate` on a random tiny model (the golden fixture's): the script's edits land on the
// right primitives, the measured affect it prints is the labeller's on the motion it wrote, the
// output is deterministic per seed, and bad input fails cleanly without output.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pamor/affect/va_labeller.hpp"
#include "pamor/io/json.hpp"
#include "pamor/io/safetensors.hpp"
#include "pamor/kinematics/ground_contact.hpp"
#include "pamor/model/model_folder.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/util/sha256.hpp"
#include "../support/cli_runner.hpp"

namespace {

const std::string kModel = std::string(PAMOR_GOLDEN_DIR) + "/tiny";

using Result = pamor::test::CliResult;

Result run(const std::string& args, const char* command = "generate") {
  return pamor::test::run_cli(PAMOR_EXE, std::string(command) + " " + args);
}

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/pamor-generate-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf " + path).c_str()); }
  std::string file(const std::string& name) const { return path + "/" + name; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }
};

bool exists(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Row {
  int k;
  double t, v_cmd, v_meas, a_cmd, a_meas;
  std::string prompt;
};

std::vector<Row> table(const std::string& out) {
  std::vector<Row> rows;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    Row r;
    char prompt[256] = "";
    if (std::sscanf(line.c_str(), "%d %lf %lf / %lf %lf / %lf %255[^\n]", &r.k, &r.t, &r.v_cmd, &r.v_meas, &r.a_cmd, &r.a_meas, prompt) >= 6) {
      r.prompt = prompt;
      while (!r.prompt.empty() && r.prompt.front() == ' ') r.prompt.erase(r.prompt.begin());
      rows.push_back(r);
    }
  }
  return rows;
}

TEST(GenerateCli, ScriptEditsMeasuredAffectAndDeterminism) {
  TempDir dir;
  const std::string script = dir.write("e.json", R"([{"t": 2.0, "valence": -0.6, "arousal": 3}, {"t": 1.1, "prompt": "bow"}])");
  const std::string base = "--model " + kModel + " --prompt \"wave right hand\" --valence 0.7 --arousal 0.5 --seconds 3 --script " + script;
  const Result r = run(base + " --seed 3 --out " + dir.file("a.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<Row> rows = table(r.output);
  ASSERT_EQ(rows.size(), 8u) << r.output;  // ceil(3 / 0.4)
  for (const Row& row : rows) {
    EXPECT_NEAR(row.t, 0.4 * row.k, 1e-9);
    // Edits apply at the first primitive starting at or after their time: bow at 1.2 s, affect at 2.0 s.
    EXPECT_EQ(row.v_cmd, row.k < 5 ? 0.7 : -0.6) << row.k;
    EXPECT_EQ(row.a_cmd, row.k < 5 ? 0.5 : 1.0) << row.k;  // 3 is clamped to 1
    EXPECT_EQ(row.prompt, row.k == 0 ? "wave right hand" : row.k == 3 ? "bow" : "") << row.k;
  }

  // What it printed as measured is the labeller on the motion it wrote (history = the standing start).
  const pamor::Motion m = pamor::read_motion_csv(dir.file("a.csv"), 20.0);
  ASSERT_EQ(m.frames.size(), 64u);
  const pamor::affect::VaStats stats = pamor::model::ModelFolder::open(kModel).va_stats;
  pamor::Pose start;
  start.root_pos = pamor::Vec3<double>(0, 0, 0.793f);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::vector<pamor::Pose> w;
    for (int h = 2; h > 0; --h) w.push_back(k == 0 ? start : m.frames[8 * k - std::size_t(h)]);
    for (std::size_t f = 0; f < 8; ++f) w.push_back(m.frames[8 * k + f]);
    double v = 0, a = 0;
    for (const auto& c : pamor::affect::compute_cues(w, 20.0)) {
      const auto l = pamor::affect::label_frame(c, stats);
      v += l.v / 8.0, a += l.a / 8.0;
    }
    EXPECT_NEAR(rows[k].v_meas, v, 0.006) << k;  // printed with 2 decimals; the CSV holds 9 digits
    EXPECT_NEAR(rows[k].a_meas, a, 0.006) << k;
  }

  ASSERT_EQ(run(base + " --seed 3 --out " + dir.file("b.csv")).status, 0);
  EXPECT_EQ(slurp(dir.file("a.csv")), slurp(dir.file("b.csv")));
  ASSERT_EQ(run(base + " --seed 4 --out " + dir.file("c.csv")).status, 0);
  EXPECT_NE(slurp(dir.file("a.csv")), slurp(dir.file("c.csv")));

  // --fps resamples: 64 frames at 20 Hz span 3.15 s -> 158 frames at 50 Hz.
  ASSERT_EQ(run(base + " --seed 3 --fps 50 --out " + dir.file("d.csv")).status, 0);
  EXPECT_EQ(pamor::read_motion_csv(dir.file("d.csv"), 50.0).frames.size(), 158u);
}

// By default every written frame stands on or above the floor; --no-ground-correction writes the
// poses as decoded (the same motion but for the root heights of the frames that were lifted).
TEST(GenerateCli, GroundCorrection) {
  TempDir dir;
  const std::string base = "--model " + kModel + " --prompt walk --seconds 4 --seed 5 --valence -0.3";
  const Result on = run(base + " --out " + dir.file("on.csv"));
  ASSERT_EQ(on.status, 0) << on.output;
  const std::size_t at = on.output.find("frames lifted onto the floor by up to ");
  ASSERT_NE(at, std::string::npos) << on.output;
  const double most = std::stod(on.output.substr(at + std::strlen("frames lifted onto the floor by up to ")));
  const Result off = run(base + " --no-ground-correction --out " + dir.file("off.csv"));
  ASSERT_EQ(off.status, 0) << off.output;
  EXPECT_NE(off.output.find("ground correction off"), std::string::npos) << off.output;
  const pamor::Motion a = pamor::read_motion_csv(dir.file("on.csv"), 20.0), b = pamor::read_motion_csv(dir.file("off.csv"), 20.0);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  const pamor::G1Kinematics<double> fk;
  double lift = 0.0, below = 0.0;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    EXPECT_GE(pamor::lowest_sole_point(a.frames[i], fk), -1e-5) << i;
    below = std::min(below, pamor::lowest_sole_point(b.frames[i], fk));
    EXPECT_EQ(a.frames[i].q, b.frames[i].q) << i;
    lift = std::max(lift, a.frames[i].root_pos.z() - b.frames[i].root_pos.z());
  }
  EXPECT_LT(below, -1e-3) << "the uncorrected rollout never sank a sole: nothing was tested";
  EXPECT_NEAR(most, lift, 1e-4);  // printed with 4 decimals
  EXPECT_NEAR(lift, -below, 1e-5);

  // A batch applies it the same way, and reports it per job.
  const std::string jobs = dir.write("j.jsonl", "{\"prompt\": \"walk\", \"seconds\": 4, \"seed\": 5, \"valence\": -0.3, \"out\": \"" +
                                                  dir.file("batch.csv") + "\"}\n");
  ASSERT_EQ(run("--model " + kModel + " --batch " + jobs + " --results " + dir.file("r.jsonl")).status, 0);
  EXPECT_EQ(slurp(dir.file("batch.csv")), slurp(dir.file("on.csv")));
  EXPECT_NEAR(pamor::json::parse(slurp(dir.file("r.jsonl"))).at("ground_lift").as_number(), lift, 1e-6);
  ASSERT_EQ(run("--model " + kModel + " --no-ground-correction --batch " + jobs + " --results " + dir.file("r.jsonl")).status, 0);
  EXPECT_EQ(slurp(dir.file("batch.csv")), slurp(dir.file("off.csv")));
}

TEST(GenerateCli, GuidanceWeightsSelectThePriors) {
  TempDir dir;
  const std::string base = "--model " + kModel + " --prompt walk --seconds 2 --seed 2 --arousal 0.3";
  // With the valence prior's weight 0 it is not evaluated: the commanded valence changes nothing.
  Result r = run(base + " --guidance 5,0,2 --valence -0.8 --out " + dir.file("a.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("guidance: text 5, valence 0, arousal 2"), std::string::npos) << r.output;
  ASSERT_EQ(run(base + " --guidance 5,0,2 --valence 0.8 --out " + dir.file("b.csv")).status, 0);
  EXPECT_EQ(slurp(dir.file("a.csv")), slurp(dir.file("b.csv")));
  // With the model's default weights (5, 2, 2) it does.
  r = run(base + " --valence -0.8 --out " + dir.file("c.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("guidance: text 5, valence 2, arousal 2"), std::string::npos) << r.output;
  ASSERT_EQ(run(base + " --valence 0.8 --out " + dir.file("d.csv")).status, 0);
  EXPECT_NE(slurp(dir.file("c.csv")), slurp(dir.file("d.csv")));
}

// --guidance-steps and --guidance-rescale (the composer's variants): printed, they change the
// motion, and at their defaults (10, 0) it is the motion without them, byte for byte.
TEST(GenerateCli, GuidanceVariants) {
  TempDir dir;
  const std::string base = "--model " + kModel + " --prompt walk --seconds 1.2 --seed 4 --valence 0.6 --arousal -0.5";
  Result r = run(base + " --out " + dir.file("plain.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("guidance: text 5, valence 2, arousal 2, affect steps 10 of 10, rescale 0\n"), std::string::npos) << r.output;
  r = run(base + " --guidance-steps 10 --guidance-rescale 0 --out " + dir.file("defaults.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(slurp(dir.file("defaults.csv")), slurp(dir.file("plain.csv")));
  r = run(base + " --guidance-steps 3 --out " + dir.file("steps.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("guidance: text 5, valence 2, arousal 2, affect steps 3 of 10, rescale 0\n"), std::string::npos) << r.output;
  EXPECT_NE(slurp(dir.file("steps.csv")), slurp(dir.file("plain.csv")));
  r = run(base + " --guidance 4,1,3 --guidance-rescale 0.5 --out " + dir.file("rescale.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("guidance: text 4, valence 1, arousal 3, affect steps 10 of 10, rescale 0.5\n"), std::string::npos) << r.output;
  // Without affect weights the affect priors never run, whatever the steps: the commanded affect changes nothing.
  const std::string walk = "--model " + kModel + " --prompt walk --seconds 1.2 --seed 4 --guidance 5,0,0 --guidance-rescale 0.3";
  ASSERT_EQ(run(walk + " --guidance-steps 1 --valence 0.6 --out " + dir.file("a.csv")).status, 0);
  ASSERT_EQ(run(walk + " --valence -0.9 --out " + dir.file("b.csv")).status, 0);
  EXPECT_EQ(slurp(dir.file("a.csv")), slurp(dir.file("b.csv")));
}

// --batch runs each job as the single command with the same arguments would: the same CSV, byte
// for byte, and the same measured affect (printed there with 2 decimals) and clamped count.
TEST(GenerateCli, BatchEqualsSingleRuns) {
  TempDir dir;
  struct Job {
    std::string json, single;
  };
  const std::vector<Job> jobs = {
      {R"({"prompt": "wave right hand", "valence": 0.7, "arousal": -0.4, "seed": 3, "seconds": 2, "out": ")" + dir.file("b0.csv") + "\"}",
       "--prompt \"wave right hand\" --valence 0.7 --arousal -0.4 --seed 3 --seconds 2"},
      {R"({"prompt": "walk", "arousal": 0.5, "seed": 8, "seconds": 1.6, "guidance": [3, 0, 4.5], "out": ")" + dir.file("b1.csv") + "\"}",
       "--prompt walk --arousal 0.5 --seed 8 --seconds 1.6 --guidance 3,0,4.5"},
      {R"({"prompt": "wave right hand", "valence": -0.2, "out": ")" + dir.file("b2.csv") + "\"}", "--prompt \"wave right hand\" --valence -0.2"},
      {R"({"prompt": "walk", "valence": 0.6, "seconds": 1.2, "guidance": [4, 1, 3], "guidance_steps": 3, "guidance_rescale": 0.5, "out": ")" +
           dir.file("b3.csv") + "\"}",
       "--prompt walk --valence 0.6 --seconds 1.2 --guidance 4,1,3 --guidance-steps 3 --guidance-rescale 0.5"},
      {R"({"prompt": "walk", "arousal": -0.7, "seconds": 0.8, "guidance_rescale": 0.25, "out": ")" + dir.file("b4.csv") + "\"}",
       "--prompt walk --arousal -0.7 --seconds 0.8 --guidance-rescale 0.25"},
  };
  std::string text;
  for (const Job& j : jobs) text += j.json + "\n";
  const std::string results = dir.file("r.jsonl");
  const Result b = run("--model " + kModel + " --batch " + dir.write("jobs.jsonl", text) + " --results " + results);
  ASSERT_EQ(b.status, 0) << b.output;
  std::istringstream lines(slurp(results));
  std::string line;
  std::size_t i = 0;
  for (; std::getline(lines, line); ++i) {
    ASSERT_LT(i, jobs.size()) << line;
    const pamor::json::Value rec = pamor::json::parse(line, "results line");
    EXPECT_EQ(rec.at("job").as_number(), double(i));
    const std::string csv = dir.file("s" + std::to_string(i) + ".csv");
    const Result s = run("--model " + kModel + " " + jobs[i].single + " --out " + csv);
    ASSERT_EQ(s.status, 0) << s.output;
    EXPECT_EQ(slurp(csv), slurp(dir.file("b" + std::to_string(i) + ".csv"))) << i;
    const std::vector<Row> rows = table(s.output);
    const pamor::json::Value::Array& prims = rec.at("primitives").as_array();
    ASSERT_EQ(prims.size(), rows.size()) << i;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_NEAR(prims[k].at("v").as_number(), rows[k].v_meas, 0.005 + 1e-9) << i << " " << k;
      EXPECT_NEAR(prims[k].at("a").as_number(), rows[k].a_meas, 0.005 + 1e-9) << i << " " << k;
    }
    const std::size_t at = s.output.find(" joint values clamped");
    ASSERT_NE(at, std::string::npos) << s.output;
    const std::size_t from = s.output.rfind(' ', at - 1) + 1;
    EXPECT_EQ(rec.at("clamped").as_number(), std::stod(s.output.substr(from, at - from))) << i;
    EXPECT_NE(s.output.find("guidance: text " + pamor::json::number(rec.at("guidance").as_array()[0].as_number())), std::string::npos)
        << s.output;
    EXPECT_EQ(rec.at("ms").as_array().size(), 3u);
    // The variants are echoed (the model's defaults where the job sets none), as the single run prints them.
    const double steps = rec.at("guidance_steps").as_number(), phi = rec.at("guidance_rescale").as_number();
    EXPECT_EQ(steps, i == 3 ? 3.0 : 10.0) << line;
    EXPECT_EQ(phi, i == 3 ? 0.5 : i == 4 ? 0.25 : 0.0) << line;
    EXPECT_NE(s.output.find("affect steps " + std::to_string(int(steps)) + " of 10, rescale " + pamor::json::number(phi) + "\n"),
              std::string::npos)
        << s.output;
  }
  EXPECT_EQ(i, jobs.size());
  EXPECT_EQ(pamor::json::parse(slurp(results).substr(0, slurp(results).find('\n'))).at("guidance").as_array()[1].as_number(), 2.0);
}

TEST(GenerateCli, BadBatchFilesFailCleanly) {
  TempDir dir;
  const std::string results = dir.file("r.jsonl");
  struct Case {
    std::string jobs;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"{\"prompt\": \"walk\"}\nnot json\n", "b.jsonl:2: column 1"},
      {"{\"prompt\": \"walk\", \"speed\": 2}\n", "b.jsonl:1: unknown key \"speed\""},
      {"{\"prompt\": \"walk\"}\n\n{\"prompt\": \"walk\", \"valence\": 3}\n", "b.jsonl:3: \"valence\" must be a number in [-1, 1]"},
      {"{\"valence\": 0.5}\n", "b.jsonl:1: no \"prompt\""},
      {"", "b.jsonl: no jobs"},
      {"[1, 2]\n", "b.jsonl:1: a job is a JSON object"},
      {"{\"prompt\": \"walk\", \"guidance\": [5, 2]}\n", "\"guidance\" must be [text, valence, arousal]"},
      {"{\"prompt\": \"walk\", \"seed\": 1.5}\n", "\"seed\" must be a whole number"},
      {"{\"prompt\": \"walk\", \"guidance_steps\": 0}\n", "b.jsonl:1: \"guidance_steps\" must be a whole number in [1, 10]"},
      {"{\"prompt\": \"walk\"}\n{\"prompt\": \"walk\", \"guidance_steps\": 11}\n", "b.jsonl:2: \"guidance_steps\" must be a whole number in [1, 10]"},
      {"{\"prompt\": \"walk\", \"guidance_steps\": 2.5}\n", "\"guidance_steps\" must be a whole number in [1, 10]"},
      {"{\"prompt\": \"walk\", \"guidance_steps\": \"3\"}\n", "\"guidance_steps\" must be a whole number in [1, 10]"},
      {"{\"prompt\": \"walk\", \"guidance_rescale\": -0.1}\n", "b.jsonl:1: \"guidance_rescale\" must be a number in [0, 1]"},
      {"{\"prompt\": \"walk\", \"guidance_rescale\": 1.5}\n", "\"guidance_rescale\" must be a number in [0, 1]"},
      {"{\"prompt\": \"walk\", \"guidance_rescale\": null}\n", "\"guidance_rescale\" must be a number in [0, 1]"},
  };
  for (const Case& c : cases) {
    const Result r = run("--model " + kModel + " --batch " + dir.write("b.jsonl", c.jobs) + " --results " + results);
    EXPECT_EQ(r.status, 1) << c.jobs << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.jobs << "\n" << r.output;
    EXPECT_FALSE(exists(results)) << c.jobs;
    EXPECT_FALSE(exists(results + ".partial")) << c.jobs;
  }
  const std::string ok = "--model " + kModel + " --batch " + dir.write("ok.jsonl", "{\"prompt\": \"walk\"}\n");
  for (const std::string& extra : {std::string(" --results " + results + " --prompt walk"), " --results " + results + " --out x.csv",
                                   std::string(" --results " + results + " --seed 2"), " --results " + results + " --guidance-steps 3",
                                   " --results " + results + " --guidance-rescale 0.5", std::string("")}) {
    const Result r = run(ok + extra);
    EXPECT_EQ(r.status, 2) << extra << "\n" << r.output;
    EXPECT_FALSE(exists(results)) << extra;
  }
  EXPECT_EQ(run("--model " + kModel + " --prompt walk --out " + dir.file("o.csv") + " --results " + results).status, 2);
}

// The shipped trained model through the README's Quick start command: plausible motion, and the
// commanded arousal measured back on it (docs/results.md has the full evaluation; this is the
// smoke test that it still holds: the margin is a fraction of what was measured there).
TEST(ShippedModel, QuickStartRollsOutAndFollowsArousal) {
  TempDir dir;
  const std::string model = PAMOR_SHIPPED_MODEL;
  double sum[2] = {0.0, 0.0};  // measured arousal at -0.8, at +0.8
  int count[2] = {0, 0};
  for (int seed = 1; seed <= 2; ++seed) {
    for (const double arousal : {-0.8, 0.8}) {
      const std::string out = dir.file("walk" + std::to_string(seed) + std::to_string(arousal > 0) + ".csv");
      const Result r = run("--model " + model + " --prompt \"walk forward\" --valence 0 --arousal " + std::to_string(arousal) +
                           " --seconds 4 --seed " + std::to_string(seed) + " --out " + out);
      ASSERT_EQ(r.status, 0) << r.output;
      const std::vector<Row> rows = table(r.output);
      ASSERT_EQ(rows.size(), 10u) << r.output;
      for (std::size_t k = 2; k < rows.size(); ++k) sum[arousal > 0] += rows[k].a_meas, ++count[arousal > 0];  // after the start
      const pamor::Motion m = pamor::read_motion_csv(out, 20.0);
      ASSERT_EQ(m.frames.size(), 80u);
      for (const pamor::Pose& f : m.frames) {
        ASSERT_TRUE(f.root_pos.allFinite());
        EXPECT_GT(f.root_pos.z(), 0.55);  // standing height 0.79 m: not fallen, not crouched to the floor
        EXPECT_LT(f.root_pos.z(), 1.0);
      }
    }
  }
  const double low = sum[0] / count[0], high = sum[1] / count[1];
  // docs/results.md: "walk forward" arousal slope +0.99, i.e. ~1.6 between -0.8 and +0.8; 1.47 here
  // when this test was written. A model whose arousal prior did nothing would give ~0.
  EXPECT_GT(high - low, 0.6) << "measured arousal at -0.8: " << low << ", at +0.8: " << high;
}

TEST(GenerateCli, BadInputFailsCleanly) {
  TempDir dir;
  const std::string out = dir.file("out.csv");
  const std::string ok = "--model " + kModel + " --prompt walk --out " + out;
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"--model " + dir.file("none") + " --prompt walk --out " + out, 1, "none/manifest.json: cannot open"},
      {ok + " --valence 1.5", 2, "--valence must be in [-1, 1]"},
      {ok + " --arousal nan", 2, "--arousal must be a number"},
      {ok + " --seed -1", 2, "--seed must be in"},
      {ok + " --seconds 0", 2, "--seconds must be positive"},
      {"--model " + kModel + " --out " + out, 2, "missing --prompt"},
      {ok + " --script " + dir.write("s1.json", "{\"t\": 1}"), 1, "a script is a JSON array"},
      {ok + " --script " + dir.write("s2.json", "[{\"prompt\": \"bow\"}]"), 1, "edit 0 has no \"t\""},
      {ok + " --script " + dir.write("s3.json", "[{\"t\": 1, \"speed\": 2}]"), 1, "unknown key \"speed\""},
      {ok + " --script " + dir.write("s4.json", "[{\"t\": -1, \"valence\": 0}]"), 1, "\"t\" must be a number >= 0"},
      {ok + " --script " + dir.write("s5.json", "[{\"t\": 1}]"), 1, "changes nothing"},
      {ok + " --script " + dir.write("s6.json", "[{\"t\": 1, \"valence\": 0"), 1, "s6.json"},
      {ok + " --guidance 5,2", 2, "--guidance needs 3 numbers"},
      {ok + " --guidance 5,2,-1", 2, "--guidance: each number must be in [0, 20]"},
      {ok + " --guidance 5,2,nan", 2, "--guidance needs 3 numbers"},
      {ok + " --guidance-steps 0", 2, "--guidance-steps must be in [1, 10], got 0"},
      {ok + " --guidance-steps 11", 2, "--guidance-steps must be in [1, 10], got 11"},
      {ok + " --guidance-steps 2.5", 2, "--guidance-steps must be a whole number"},
      {ok + " --guidance-steps many", 2, "--guidance-steps must be a whole number"},
      {ok + " --guidance-rescale 1.5", 2, "--guidance-rescale must be in [0, 1]"},
      {ok + " --guidance-rescale -0.1", 2, "--guidance-rescale must be in [0, 1]"},
      {ok + " --guidance-rescale nan", 2, "--guidance-rescale must be a number"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(exists(out)) << c.args;
    EXPECT_FALSE(exists(out + ".partial")) << c.args;
  }
}

// Words outside a compact vocabulary: a warning naming them and the actions the model knows, and
// the motion all the same; --strict-prompt refuses them and writes nothing. `pamor info` lists the
// actions. (The tiny compact fixture, given an "actions" key: the manifest is not in its own digests.)
TEST(GenerateCli, PromptsOutsideTheVocabulary) {
  TempDir dir;
  const std::string model = dir.file("compact");
  ASSERT_EQ(std::system(("cp -r " + std::string(PAMOR_GOLDEN_DIR) + "/tiny-compact " + model).c_str()), 0);
  std::string manifest = slurp(model + "/manifest.json");
  manifest = manifest.substr(0, manifest.rfind('}')) +
             R"(, "actions": [{"name": "wave right hand", "prompts": ["wave right hand", "wave"]}, {"name": "cat", "prompts": ["a photo of a cat"]}]})";
  std::ofstream(model + "/manifest.json") << manifest;
  const std::string out = dir.file("o.csv");
  const std::string base = "--model " + model + " --seconds 0.8 --out " + out;

  Result r = run(base + " --prompt \"wave right hand\"");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  r = run(base + " --prompt \"juggle right hand\" --script " + dir.write("s.json", R"([{"t": 0.4, "prompt": "juggle flaming torches"}])"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: prompt 'juggle right hand': not in the model's vocabulary: juggle ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("prompt 'juggle flaming torches': not in the model's vocabulary: juggle, flaming, torches"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("the model knows these actions: wave right hand, cat"), std::string::npos) << r.output;
  EXPECT_TRUE(exists(out));
  std::remove(out.c_str());
  r = run(base + " --prompt \"juggle right hand\" --strict-prompt");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("not in the model's vocabulary: juggle (--strict-prompt"), std::string::npos) << r.output;
  EXPECT_FALSE(exists(out));

  const std::string jobs = dir.write("j.jsonl", "{\"prompt\": \"a photo of a cat\", \"seconds\": 0.4}\n{\"prompt\": \"a photo of a dog\", \"seconds\": 0.4}\n");
  r = run("--model " + model + " --batch " + jobs + " --results " + dir.file("r.jsonl"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("prompt 'a photo of a dog': not in the model's vocabulary: dog ("), std::string::npos) << r.output;
  r = run("--model " + model + " --strict-prompt --batch " + jobs + " --results " + dir.file("r2.jsonl"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_FALSE(exists(dir.file("r2.jsonl")));

  r = run("--model " + model, "info");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("actions    2,"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  wave right hand    wave right hand | wave\n"), std::string::npos) << r.output;
  r = run("--model " + kModel, "info");
  EXPECT_NE(r.output.find("actions    (not stated)"), std::string::npos) << r.output;
}

// The shipped model knows every prompt of every action it lists, and not a juggler's.
TEST(ShippedModel, VocabularyCoversItsActions) {
  TempDir dir;
  const std::string model = PAMOR_SHIPPED_MODEL;
  Result r = run("--model " + model, "info");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("actions    18,"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  wave right hand    wave right hand | wave with the right hand"), std::string::npos) << r.output;
  std::string jobs;
  const pamor::json::Value manifest = pamor::json::parse(slurp(model + "/manifest.json"), "manifest");
  for (const pamor::json::Value& a : manifest.at("actions").as_array())
    for (const pamor::json::Value& p : a.at("prompts").as_array()) jobs += "{\"prompt\": " + pamor::json::quote(p.as_string()) + ", \"seconds\": 0.4}\n";
  r = run("--model " + model + " --strict-prompt --batch " + dir.write("j.jsonl", jobs) + " --results " + dir.file("r.jsonl"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  r = run("--model " + model + " --prompt \"juggle flaming torches\" --seconds 0.4 --out " + dir.file("j.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: prompt 'juggle flaming torches': not in the model's vocabulary: juggle"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the model knows these actions: walk, walk backward,"), std::string::npos) << r.output;
}

TEST(InfoCli, DescribesChecksAndSelfTests) {
  const std::string model = std::string(PAMOR_GOLDEN_DIR) + "/tiny-selftest";
  Result r = run("--model " + model, "info");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* s : {"preset     tiny", "mvae.safetensors", "prior arousal", "selftest.safetensors",
                        "guidance   text 5, valence 2, arousal 2, affect steps 10 of 10, rescale 0 (defaults"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  r = run("--model " + model + " --selftest", "info");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("self-test  PASSED"), std::string::npos) << r.output;
  r = run("--model " + model + " --va-stats", "info");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto stats = pamor::affect::parse_va_stats(r.output, "info --va-stats");
  EXPECT_EQ(stats.q_v, pamor::model::ModelFolder::open(model).va_stats.q_v);
  EXPECT_EQ(run("--model " + kModel + " --selftest", "info").status, 1);  // the plain fixture stores none

  // A self-test whose expectations were altered (digest updated, so only the numbers are wrong)
  // fails with exit 3; a self-test file altered behind the manifest's back fails to load (1).
  TempDir dir;
  ASSERT_EQ(std::system(("cp -r " + model + " " + dir.file("m")).c_str()), 0);
  const std::string st = dir.file("m/selftest.safetensors");
  std::string bytes = slurp(st);
  {  // the top exponent bits of the first expected frame value
    std::uint64_t header = 0;
    for (int i = 7; i >= 0; --i) header = (header << 8) | std::uint8_t(bytes[std::size_t(i)]);
    const std::size_t at = 8 + std::size_t(header) + pamor::io::SafeTensors::load(st).info("rollout.frames").begin;
    bytes[at + 7] = char(bytes[at + 7] ^ 0x30);
  }
  std::ofstream(st, std::ios::binary) << bytes;
  r = run("--model " + dir.file("m") + " --selftest", "info");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("SHA-256 does not match"), std::string::npos) << r.output;
  std::string manifest = slurp(dir.file("m/manifest.json"));
  const std::string old_digest = pamor::Sha256::of_file(model + "/selftest.safetensors");
  manifest.replace(manifest.find(old_digest), old_digest.size(), pamor::Sha256::of_file(st));
  std::ofstream(dir.file("m/manifest.json")) << manifest;
  r = run("--model " + dir.file("m") + " --selftest", "info");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("self-test  FAILED"), std::string::npos) << r.output;
}

}  // namespace
