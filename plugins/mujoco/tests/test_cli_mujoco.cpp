// pamor check and pamor render as the corpus builder calls them, and pamor affect-sim as the
// closed-loop experiments call it: exit codes, messages, file shapes, and no half-written output on
// failure.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/runtime/affect_loop.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "../../../tests/support/cli_runner.hpp"
#if defined(PAMOR_TEST_RENDER)
#include "pamor/mujoco/image.hpp"
#endif

namespace {

using Result = pamor::test::CliResult;

Result pamor_cli(const std::string& args) { return pamor::test::run_cli(PAMOR_EXE, args); }

bool exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/pamor_mjcli_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }

 private:
  std::string path_;
};

pamor::json::Value read_json(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return pamor::json::parse(ss.str(), path);
}

const std::string kClip = std::string(PAMOR_ASSETS_DIR) + "/motions/g1-moves/B_HandsUp.csv";

// The real clip with its root lowered 12 cm: the feet go into the floor.
std::string sunk_clip(const TempDir& dir) {
  pamor::Motion m = pamor::read_motion_csv(kClip, 60);
  for (pamor::Pose& p : m.frames) p.root_pos.z() -= 0.12;
  pamor::write_motion_csv(dir.file("sunk.csv"), m);
  return dir.file("sunk.csv");
}

TEST(CliCheck, CleanClipPasses) {
  TempDir dir;
  const Result r = pamor_cli("check --in " + kClip + " --fps 60 --json " + dir.file("r.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("plausible"), std::string::npos) << r.output;
  const auto j = read_json(dir.file("r.json"));
  EXPECT_TRUE(j.at("pass").as_bool());
  EXPECT_EQ(j.at("frames").as_number(), 442);
  EXPECT_EQ(j.at("fps").as_number(), 60);
  EXPECT_TRUE(j.at("failed").as_array().empty());
  const auto& ground = j.at("checks").at("ground_penetration");
  EXPECT_GT(ground.at("worst").as_number(), 0.0);
  EXPECT_EQ(ground.at("threshold").as_number(), 0.02);
  EXPECT_EQ(j.at("thresholds").at("max_lean_deg").as_number(), 60);
  EXPECT_FALSE(exists(dir.file("r.json.partial")));
}

TEST(CliCheck, SunkClipIsImplausibleWithExitThree) {
  TempDir dir;
  const std::string sunk = sunk_clip(dir);
  const Result r = pamor_cli("check --in " + sunk + " --fps 60 --json " + dir.file("r.json"));
  ASSERT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("IMPLAUSIBLE"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ground_penetration  FAIL"), std::string::npos) << r.output;
  const auto j = read_json(dir.file("r.json"));
  EXPECT_FALSE(j.at("pass").as_bool());
  ASSERT_EQ(j.at("failed").as_array().size(), 1u);
  EXPECT_EQ(j.at("failed").as_array()[0].as_string(), "ground_penetration");
  EXPECT_NE(j.at("reasons").as_array()[0].as_string().find("ground_penetration: 0.12"), std::string::npos);
  EXPECT_GT(j.at("checks").at("ground_penetration").at("worst").as_number(), 0.115);
  // A looser tolerance lets it through; the threshold is in the report.
  const Result loose = pamor_cli("check --in " + sunk + " --fps 60 --ground-tol 0.2 --json " + dir.file("l.json"));
  EXPECT_EQ(loose.status, 0) << loose.output;
  EXPECT_EQ(read_json(dir.file("l.json")).at("checks").at("ground_penetration").at("threshold").as_number(), 0.2);
  // A stricter root height fails the clean clip.
  EXPECT_EQ(pamor_cli("check --in " + kClip + " --fps 60 --min-root-height 0.85").status, 3);
}

TEST(CliCheck, BadInputIsExitOneWithTheFileAndLine) {
  TempDir dir;
  const std::string out = dir.file("r.json");
  const auto no_output = [&] { return !exists(out) && !exists(out + ".partial"); };

  Result r = pamor_cli("check --in " + dir.file("missing.csv") + " --fps 60 --json " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("missing.csv: cannot open"), std::string::npos) << r.output;
  EXPECT_TRUE(no_output());

  std::string row = "0,0,0.79,0,0,0,1";
  for (int j = 0; j < 29; ++j) row += ",0";
  const std::string bad = dir.write("bad.csv", row + "\n" + row.substr(0, row.size() - 2) + "\n");
  r = pamor_cli("check --in " + bad + " --fps 60 --json " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.csv:2: expected 36 columns, found 35"), std::string::npos) << r.output;
  EXPECT_TRUE(no_output());

  const std::string nan = dir.write("nan.csv", row + "\n" + "0,0,nan" + row.substr(8) + "\n");
  r = pamor_cli("check --in " + nan + " --fps 60 --json " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("nan.csv:2: column 3"), std::string::npos) << r.output;
  EXPECT_TRUE(no_output());

  r = pamor_cli("check --in " + dir.write("empty.csv", "") + " --fps 60 --json " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no frames"), std::string::npos) << r.output;
  EXPECT_TRUE(no_output());

  r = pamor_cli("check --in " + kClip + " --fps 60 --model " + dir.file("none.xml") + " --json " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("none.xml"), std::string::npos) << r.output;
  EXPECT_TRUE(no_output());

  r = pamor_cli("check --in " + kClip + " --fps 60 --json " + dir.file("no/such/dir.json"));
  EXPECT_EQ(r.status, 1) << r.output;
}

TEST(CliCheck, UsageErrorsAreExitTwo) {
  for (const std::string& args : std::vector<std::string>{"check --in " + kClip, "check --fps 60", "check --in " + kClip + " --batch x.txt --fps 60",
        "check --in " + kClip + " --fps 60 --ground-tol -1", "check --in " + kClip + " --fps 60 --max-lean 0",
        "check --in " + kClip + " --fps 60 --self-tol abc", "check --batch x.txt --fps 60",
        "check --in " + kClip + " --fps 60 --frobnicate 1", "check --in " + kClip + " --fps -60",
        "check --in " + kClip + " --fps 60 --threads 2", "check --batch x.txt --fps 60 --json o.json --threads 0",
        "check --batch x.txt --fps 60 --json o.json --threads 1.5"}) {
    const Result r = pamor_cli(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("usage: pamor check"), std::string::npos) << r.output;
  }
  EXPECT_EQ(pamor_cli("check --help").status, 0);
}

TEST(CliCheck, BatchRecordsEveryClipAndWhyItWasDropped) {
  TempDir dir;
  const std::string sunk = sunk_clip(dir);
  const std::string list = dir.write("list.txt", "# a corpus\n" + kClip + "\n\n" + sunk + "\n" + dir.file("gone.csv") +
                                                      "\n  " + kClip + "  \n");
  const Result r = pamor_cli("check --batch " + list + " --fps 60 --json " + dir.file("b.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 clips: 2 kept, 2 dropped (1 unreadable)"), std::string::npos) << r.output;
  const auto j = read_json(dir.file("b.json"));
  const auto& s = j.at("summary");
  EXPECT_EQ(s.at("clips").as_number(), 4);
  EXPECT_EQ(s.at("kept").as_number(), 2);
  EXPECT_EQ(s.at("dropped").as_number(), 2);
  EXPECT_EQ(s.at("dropped_by").at("input").as_number(), 1);
  EXPECT_EQ(s.at("dropped_by").at("ground_penetration").as_number(), 1);
  EXPECT_EQ(s.at("frames_checked").as_number(), 3 * 442);
  const auto& clips = j.at("files").as_array();
  ASSERT_EQ(clips.size(), 4u);
  EXPECT_EQ(clips[0].at("path").as_string(), kClip);
  EXPECT_TRUE(clips[0].at("pass").as_bool());
  EXPECT_EQ(clips[1].at("path").as_string(), sunk);
  EXPECT_EQ(clips[1].at("failed").as_array()[0].as_string(), "ground_penetration");
  EXPECT_NE(clips[2].at("error").as_string().find("gone.csv: cannot open"), std::string::npos);
  EXPECT_EQ(clips[2].at("failed").as_array()[0].as_string(), "input");
  EXPECT_NE(clips[2].at("reasons").as_array()[0].as_string().find("input: "), std::string::npos);
  EXPECT_EQ(clips[3].at("path").as_string(), kClip);  // surrounding blanks trimmed

  // Workers change nothing but the time: the same records in the same order.
  const Result r2 = pamor_cli("check --batch " + list + " --fps 60 --threads 3 --json " + dir.file("b2.json"));
  ASSERT_EQ(r2.status, 0) << r2.output;
  const auto j2 = read_json(dir.file("b2.json"));
  EXPECT_EQ(j2.at("summary").at("threads").as_number(), 3);
  EXPECT_EQ(pamor::json::dump(j2.at("files")), pamor::json::dump(j.at("files")));
  EXPECT_EQ(pamor::json::dump(j2.at("summary").at("dropped_by")), pamor::json::dump(s.at("dropped_by")));

  // An unreadable or empty list is bad input: no report.
  EXPECT_EQ(pamor_cli("check --batch " + dir.file("nolist.txt") + " --fps 60 --json " + dir.file("c.json")).status, 1);
  EXPECT_EQ(pamor_cli("check --batch " + dir.write("e.txt", "# nothing\n") + " --fps 60 --json " + dir.file("c.json")).status, 1);
  EXPECT_FALSE(exists(dir.file("c.json")) || exists(dir.file("c.json.partial")));
}

// --- pamor affect-sim ---------------------------------------------------------------------------

// A CSV with a header: one map per row (numbers; a text column reads as NaN and is kept as text).
struct CsvRow {
  std::map<std::string, double> num;
  std::map<std::string, std::string> text;
};
std::vector<CsvRow> read_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> head;
  std::vector<CsvRow> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    return f;
  };
  if (!std::getline(in, line)) return rows;
  head = split(line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    CsvRow r;
    for (std::size_t i = 0; i < f.size() && i < head.size(); ++i) {
      r.text[head[i]] = f[i];
      char* end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      r.num[head[i]] = (end && *end == '\0' && !f[i].empty()) ? v : std::nan("");
    }
    rows.push_back(r);
  }
  return rows;
}

const std::string kModel = PAMOR_SHIPPED_MODEL;
double runtime_gains_kp() { return pamor::runtime::AffectLoopGains{}.kp; }
double runtime_gains_ki() { return pamor::runtime::AffectLoopGains{}.ki; }

TEST(CliAffectSim, ClosedLoopOnSimulatedTimeOneRowPerWindowAndTheStatedLaw) {
  TempDir dir;
  const Result r = pamor_cli("affect-sim --model " + kModel + " --prompt 'wave right hand' --valence 0.5 --arousal 0 --schedule '3:-0.5,0.4' "
                             "--duration 5 --affect-loop --csv " + dir.file("w.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("closed loop"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("deadline misses 0"), std::string::npos) << r.output;  // it waited for every primitive
  EXPECT_FALSE(exists(dir.file("w.csv.partial")));
  const auto rows = read_rows(dir.file("w.csv"));
  // 5 s, then the orderly stop (hold 0.5 s, damp 1 s, 0.2 s more): 400 ms windows from t = 0.
  ASSERT_GE(rows.size(), 15u);
  ASSERT_LE(rows.size(), 18u);
  const double kp = runtime_gains_kp(), ki = runtime_gains_ki();
  double integral_v = 0.0;
  bool by_hand = true;
  int checked = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& w = rows[k].num;
    EXPECT_EQ(w.at("window"), double(k));
    if (k > 0) {
      EXPECT_NEAR(w.at("t_end") - rows[k - 1].num.at("t_end"), 0.4, 1e-6);
    }
    for (const char* c : {"executed_v", "executed_a", "generated_v", "generated_a", "loop_v", "loop_a"}) {
      EXPECT_TRUE(std::isfinite(w.at(c))) << c << " in window " << k;
      EXPECT_LE(std::abs(w.at(c)), 1.0) << c;
    }
    // The operator's target: the first until 3 s, the scheduled one after.
    const bool later = w.at("t_end") > 3.01;
    EXPECT_NEAR(w.at("target_v"), later ? -0.5 : 0.5, 1e-6) << k;
    EXPECT_NEAR(w.at("target_a"), later ? 0.4 : 0.0, 1e-6) << k;
    // The law, by hand, on valence: e = target - executed; i += ki e; u = target + kp e + i. The
    // anti-windup only binds at the limits; once there the integral is held and the hand
    // calculation stops.
    const double e = w.at("target_v") - w.at("executed_v");
    integral_v += ki * e;
    const double u = w.at("target_v") + kp * e + integral_v;
    by_hand = by_hand && std::abs(u) < 0.99 && w.at("saturated_v") == 0.0;
    if (by_hand) {
      EXPECT_NEAR(w.at("loop_v"), u, 2e-3) << k;
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
  // The end is the safety filter's orderly stop: one hold, one damp.
  EXPECT_NE(r.output.find("holds 1, damps 1"), std::string::npos) << r.output;
  const std::string last = rows.back().text.at("safety_state");
  EXPECT_TRUE(last == "damping" || last == "stopped") << last;
  bool tracked = false;
  for (const auto& w : rows) tracked |= w.text.at("safety_state") == "tracking";
  EXPECT_TRUE(tracked);
}

TEST(CliAffectSim, OpenLoopLeavesTheLoopColumnsAtZeroAndBadArgumentsAreRefused) {
  TempDir dir;
  const Result r = pamor_cli("affect-sim --model " + kModel + " --prompt 'walk forward' --duration 2 --root fixed --measure-root estimated "
                             "--kp-scale 0.5 --rate 50 --csv " + dir.file("o.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("open loop, root fixed (measured: estimated), tracking kp x 0.5, 50 Hz"), std::string::npos) << r.output;
  const auto rows = read_rows(dir.file("o.csv"));
  ASSERT_GE(rows.size(), 5u);
  for (const auto& w : rows) {
    EXPECT_EQ(w.num.at("loop_v"), 0.0);
    EXPECT_EQ(w.num.at("loop_a"), 0.0);
  }

  for (const std::string bad : {"--schedule '3:2,0'", "--schedule 'abc'", "--schedule '3:0,0;2:0,0'", "--root sideways",
                                "--measure-root guess", "--rate 300", "--kp-scale 0"}) {
    const Result u = pamor_cli("affect-sim --model " + kModel + " --prompt bow " + bad + " --csv " + dir.file("u.csv"));
    EXPECT_EQ(u.status, 2) << bad << ": " << u.output;
    EXPECT_FALSE(exists(dir.file("u.csv"))) << bad;
  }
  const Result missing = pamor_cli("affect-sim --model " + dir.file("nosuch") + " --prompt bow --csv " + dir.file("m.csv"));
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_FALSE(exists(dir.file("m.csv")));
  EXPECT_FALSE(exists(dir.file("m.csv.partial")));
}

#if defined(PAMOR_TEST_RENDER)
TEST(CliRender, ContactSheetOfTheRequestedSize) {
  TempDir dir;
  const std::string out = dir.file("s.png");
  const Result r = pamor_cli("render --in " + kClip + " --fps 60 --out " + out + " --frames 5 --cols 3 --size 96x120 --title test");
  ASSERT_EQ(r.status, 0) << r.output;
  const pamor::mujoco::Image img = pamor::mujoco::read_png(out);
  EXPECT_EQ(img.width, 3 * 96);
  EXPECT_EQ(img.height, 2 * 120);
  EXPECT_FALSE(exists(out + ".partial"));
  // The sixth cell is empty (white); the tiles are not.
  EXPECT_EQ(img.pixel(2 * 96 + 50, 120 + 60)[0], 255);
  EXPECT_NE(img.pixel(48, 60)[0] + img.pixel(48, 60)[1] + img.pixel(48, 60)[2], 3 * 255);
}

TEST(CliRender, SeveralClipsAreOneRowEach) {
  TempDir dir;
  // A second clip: the first with every joint moved, so its tiles must differ from the first's.
  pamor::Motion m = pamor::read_motion_csv(kClip, 60.0);
  for (auto& f : m.frames) f.q[18] = f.q[25] = 1.2;  // both elbows bent
  const std::string bent = dir.file("bent.csv");
  pamor::write_motion_csv(bent, m);
  const std::string out = dir.file("rows.png");
  Result r = pamor_cli("render --in " + kClip + "," + bent + "," + kClip + " --fps 60 --out " + out +
                       " --frames 3 --size 80x100 --title 'as recorded|elbows bent|again'");
  ASSERT_EQ(r.status, 0) << r.output;
  const pamor::mujoco::Image img = pamor::mujoco::read_png(out);
  ASSERT_EQ(img.width, 3 * 80);
  ASSERT_EQ(img.height, 3 * 100);
  std::size_t same_1_3 = 0, diff_1_2 = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < img.width; ++x) {
      int d12 = 0, d13 = 0;
      for (int c = 0; c < 3; ++c) {
        d12 += std::abs(int(img.pixel(x, y)[c]) - int(img.pixel(x, y + 100)[c]));
        d13 += std::abs(int(img.pixel(x, y)[c]) - int(img.pixel(x, y + 200)[c]));
      }
      diff_1_2 += d12 > 30;
      same_1_3 += d13 == 0;
    }
  // Rows 1 and 3 show the same clip (titles differ, so not every pixel), row 2 another one.
  EXPECT_GT(same_1_3, std::size_t(0.9 * 100 * img.width));
  EXPECT_GT(diff_1_2, std::size_t(200));
  // Bad combinations are usage errors, and nothing is written.
  const std::string bad = dir.file("bad.png");
  EXPECT_EQ(pamor_cli("render --in " + kClip + "," + bent + " --fps 60 --out " + bad + " --frames 3 --cols 2").status, 2);
  EXPECT_EQ(pamor_cli("render --in " + kClip + "," + bent + " --fps 60 --out " + bad + " --frames 3 --title 'a|b|c'").status, 2);
  EXPECT_EQ(pamor_cli("render --in " + kClip + ", --fps 60 --out " + bad + " --frames 3").status, 2);
  EXPECT_EQ(pamor_cli("render --in " + kClip + "," + dir.file("missing.csv") + " --fps 60 --out " + bad).status, 1);
  EXPECT_FALSE(exists(bad));
}

// Pixels of two same-sized images that differ clearly, split at the middle column.
std::pair<std::size_t, std::size_t> changed_left_right(const pamor::mujoco::Image& a, const pamor::mujoco::Image& b) {
  std::size_t left = 0, right = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
      if (d > 30) (x < a.width / 2 ? left : right) += 1;
    }
  return {left, right};
}

TEST(CliRender, OverlayFromFkAppearsBesideTheRobotAndOnItAtZeroOffset) {
  TempDir dir;
  ASSERT_EQ(pamor_cli("fk --in " + kClip + " --fps 60 --out " + dir.file("k.csv")).status, 0);
  // The same keypoints 100 m away: the camera frames the scene exactly as with the real ones.
  auto k = pamor::read_numeric_csv(dir.file("k.csv"), 42, pamor::CsvHeader::kRequired);
  for (std::size_t i = 1; i < k.values.size(); i += 3) k.values[i] += 100.0;
  pamor::write_numeric_csv(dir.file("far.csv"), k.header, k.values, 42);
  const std::string common = "render --in " + kClip + " --fps 60 --frames 1 --size 160x200 --camera 180,0,3 ";
  const auto render = [&](const std::string& name, const std::string& extra) {
    const Result r = pamor_cli(common + "--out " + dir.file(name) + " " + extra);
    EXPECT_EQ(r.status, 0) << r.output;
    return pamor::mujoco::read_png(dir.file(name));
  };
  // The default offset puts the figure 1 m to the robot's left: the right half of this front view.
  const auto beside = changed_left_right(render("far.png", "--overlay " + dir.file("far.csv")),
                                         render("fig.png", "--overlay " + dir.file("k.csv")));
  EXPECT_GT(beside.second, 200u);
  EXPECT_LT(beside.first, beside.second / 20);
  // At offset 0 the figure lies on the robot, which stands in the middle of the view.
  const auto plain = render("plain.png", "");
  const auto on = render("on.png", "--overlay " + dir.file("k.csv") + " --overlay-offset 0,0,0");
  std::size_t changed = 0, off_centre = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(int(plain.pixel(x, y)[c]) - int(on.pixel(x, y)[c]));
      if (d <= 30) continue;
      ++changed;
      off_centre += std::abs(x - plain.width / 2) > plain.width / 4;
    }
  EXPECT_GT(changed, 50u);
  EXPECT_LT(off_centre, changed / 20);
}

TEST(CliRender, FailuresLeaveNoFile) {
  TempDir dir;
  const std::string out = dir.file("s.png");
  const auto none = [&] { return !exists(out) && !exists(out + ".partial"); };
  const std::string k = dir.write("k.csv", "a,b\n1,2\n");
  Result r = pamor_cli("render --in " + kClip + " --fps 60 --out " + out + " --overlay " + k);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("k.csv:1: header has 2 columns, expected 42"), std::string::npos) << r.output;
  EXPECT_TRUE(none());
  ASSERT_EQ(pamor_cli("fk --in " + kClip + " --fps 60 --out " + dir.file("k2.csv")).status, 0);
  const std::string m2 = dir.file("short.csv");
  {
    std::ifstream in(kClip);
    std::ofstream o(m2);
    std::string line;
    for (int i = 0; i < 10 && std::getline(in, line); ++i) o << line << "\n";
  }
  r = pamor_cli("render --in " + m2 + " --fps 60 --out " + out + " --overlay " + dir.file("k2.csv"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("442 keypoint rows"), std::string::npos) << r.output;
  r = pamor_cli("render --in " + m2 + " --fps 60 --out " + out + " --frames 11");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("fewer than --frames 11"), std::string::npos) << r.output;
  EXPECT_TRUE(none());
  for (const std::string& bad : std::vector<std::string>{"--size 100", "--size 10x10", "--size 100x2.5", "--frames 0", "--camera 1,2",
                                "--overlay-offset 1,2,x", "--cols -1"}) {
    r = pamor_cli("render --in " + kClip + " --fps 60 --out " + out + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.output;
  }
  EXPECT_TRUE(none());
  r = pamor_cli("render --in " + kClip + " --fps 60 --out " + dir.file("no/dir/s.png") + " --frames 1 --size 32x32");
  EXPECT_EQ(r.status, 1) << r.output;
}
#endif

}  // namespace
