// The pamor command line as other tools use it: exact output shapes, and clean failures.
#include <gtest/gtest.h>


#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <vector>
#include <fstream>
#include <sstream>

#include "pamor/io/json.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "test_util.hpp"
#include "../support/cli_runner.hpp"
#include "../../tools/pamor/command_table.hpp"

namespace {

using pamor::test::exists;
using pamor::test::fixture;
using pamor::test::TempDir;

using Result = pamor::test::CliResult;

Result pamor_cli(const std::string& args) { return pamor::test::run_cli(PAMOR_EXE, args); }

const std::string kClip = fixture("B_HandsUp.csv");  // 442 frames at 60 fps -> 148 frames at 20 Hz

TEST(Cli, EveryCommandHasHelp) {
  for (const char* c : {"fk", "features", "label", "stats", "resample"}) {
    const Result r = pamor_cli(std::string(c) + " --help");
    EXPECT_EQ(r.status, 0) << c;
    EXPECT_NE(r.output.find(std::string("pamor ") + c), std::string::npos) << r.output;
  }
  EXPECT_EQ(pamor_cli("--help").status, 0);
  EXPECT_EQ(pamor_cli("frobnicate").status, 2);
}

TEST(Cli, FkWritesFourteenKeypointsPerInputFrame) {
  TempDir dir;
  const Result r = pamor_cli("fk --in " + kClip + " --fps 60 --out " + dir.file("k.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto k = pamor::read_numeric_csv(dir.file("k.csv"), 42, pamor::CsvHeader::kRequired);
  ASSERT_EQ(k.rows(), 442u);
  EXPECT_EQ(k.header[0], "pelvis_x");
  EXPECT_EQ(k.header[41], "right_wrist_z");
  // The pelvis keypoint is the root position of the input.
  const auto in = pamor::read_numeric_csv(kClip, 36, pamor::CsvHeader::kNone);
  for (std::size_t t = 0; t < k.rows(); ++t)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(k.row(t)[c], in.row(t)[c], 1e-12);
}

TEST(Cli, FeaturesAtTwentyHertzAndBack) {
  TempDir dir;
  ASSERT_EQ(pamor_cli("features --in " + kClip + " --fps 60 --out " + dir.file("x.csv")).status, 0);
  const auto x = pamor::read_numeric_csv(dir.file("x.csv"), 69, pamor::CsvHeader::kRequired);
  ASSERT_EQ(x.rows(), 147u);  // 148 frames at 20 Hz give 147 feature frames
  EXPECT_EQ(x.header[10], "root_height");
  EXPECT_EQ(x.header[11], "q_left_hip_pitch");
  const auto in = pamor::read_numeric_csv(kClip, 36, pamor::CsvHeader::kNone);
  // Feature frame k is 20 Hz frame k+1 = input frame 3(k+1): its joint angles and height.
  for (std::size_t k = 0; k < x.rows(); ++k) {
    EXPECT_NEAR(x.row(k)[10], in.row(3 * (k + 1))[2], 1e-12);
    EXPECT_NEAR(x.row(k)[11 + 28], in.row(3 * (k + 1))[7 + 28], 1e-12);
  }
  const Result r = pamor_cli("features --decode --in " + dir.file("x.csv") + " --out " + dir.file("m.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const pamor::Motion m = pamor::read_motion_csv(dir.file("m.csv"), 20);
  ASSERT_EQ(m.frames.size(), 147u);
  for (std::size_t k = 0; k < m.frames.size(); ++k) {
    EXPECT_NEAR(m.frames[k].root_pos.z(), in.row(3 * (k + 1))[2], 1e-9);
    EXPECT_NEAR(m.frames[k].q[3], in.row(3 * (k + 1))[7 + 3], 1e-9);
  }
}

TEST(Cli, LabelAndStats) {
  TempDir dir;
  Result r = pamor_cli("stats --fps 60 --out " + dir.file("s.json") + " " + kClip + " " + fixture("M_ShortMove14.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream sf(dir.file("s.json"));
  std::stringstream text;
  text << sf.rdbuf();
  const pamor::json::Value s = pamor::json::parse(text.str(), "s.json");
  for (const char* key : {"s", "bz", "theta", "speed", "accel"}) {
    EXPECT_TRUE(s.at("mean").at(key).is_number()) << key;
    EXPECT_GT(s.at("std").at(key).as_number(), 0.0) << key;
  }
  ASSERT_EQ(s.at("q_v").as_array().size(), 2u);
  EXPECT_LT(s.at("q_a").as_array()[0].as_number(), s.at("q_a").as_array()[1].as_number());

  // The mean root height over both clips' labelled frames (20 Hz frames 2.., input rows 6, 9, ...),
  // computed here from the raw CSVs.
  double sum = 0;
  std::size_t n = 0;
  for (const std::string& clip : {kClip, fixture("M_ShortMove14.csv")}) {
    const auto in = pamor::read_numeric_csv(clip, 36, pamor::CsvHeader::kNone);
    for (std::size_t row = 6; row < in.rows(); row += 3, ++n) sum += in.row(row)[2];
  }
  EXPECT_NEAR(s.at("mean").at("bz").as_number(), sum / double(n), 1e-9);

  r = pamor_cli("label --in " + kClip + " --fps 60 --stats " + dir.file("s.json") + " --out " + dir.file("l.csv") +
                " --primitives " + dir.file("p.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto l = pamor::read_numeric_csv(dir.file("l.csv"), 8, pamor::CsvHeader::kRequired);
  ASSERT_EQ(l.rows(), 146u);
  EXPECT_EQ(l.header, (std::vector<std::string>{"frame", "s", "bz", "theta", "speed", "accel", "v", "a"}));
  EXPECT_EQ(l.row(0)[0], 2.0);
  EXPECT_EQ(l.row(145)[0], 147.0);
  for (std::size_t t = 0; t < l.rows(); ++t) {
    EXPECT_NEAR(l.row(t)[2], pamor::read_numeric_csv(kClip, 36, pamor::CsvHeader::kNone).row(3 * (t + 2))[2], 1e-12);
    EXPECT_GE(l.row(t)[6], -1.0);
    EXPECT_LE(l.row(t)[6], 1.0);
    EXPECT_GE(l.row(t)[7], -1.0);
    EXPECT_LE(l.row(t)[7], 1.0);
  }
  const auto p = pamor::read_numeric_csv(dir.file("p.csv"), 0, pamor::CsvHeader::kRequired);
  EXPECT_EQ(p.rows(), 146u / 8u);
  EXPECT_EQ(p.header.back(), "a");

  // Without stats: cues only.
  ASSERT_EQ(pamor_cli("label --in " + kClip + " --fps 60 --out " + dir.file("l2.csv")).status, 0);
  EXPECT_EQ(pamor::read_numeric_csv(dir.file("l2.csv"), 0, pamor::CsvHeader::kRequired).cols, 6u);
}

// Bad input: non-zero exit, one message naming the file (and line), and no output file left.
TEST(Cli, ResampleKeepsTheSpanAndGroundsTheFeet) {
  TempDir dir;
  const std::string out = dir.file("r.csv"), k = dir.file("k.csv");
  ASSERT_EQ(pamor_cli("resample --in " + kClip + " --fps 60 --fps-out 20 --out " + out).status, 0);
  const auto in = pamor::read_numeric_csv(kClip, 36, pamor::CsvHeader::kNone);
  auto r = pamor::read_numeric_csv(out, 36, pamor::CsvHeader::kNone);
  ASSERT_EQ(r.rows(), 148u);  // 441 / 3 + 1: frames at t = 0, 0.05, ... 7.35 s
  for (std::size_t t = 0; t < r.rows(); ++t)  // every third input frame, exactly (u = 0)
    for (int c = 7; c < 36; ++c) ASSERT_NEAR(r.row(t)[c], in.row(3 * t)[c], 1e-12);

  // --ground: the 5th percentile over frames of the lower ankle keypoint sits at 0.036 m, and only
  // z moved, by one constant.
  ASSERT_EQ(pamor_cli("resample --in " + kClip + " --fps 60 --fps-out 20 --ground --out " + out).status, 0);
  const auto g = pamor::read_numeric_csv(out, 36, pamor::CsvHeader::kNone);
  ASSERT_EQ(pamor_cli("fk --in " + out + " --fps 20 --out " + k).status, 0);
  const auto kp = pamor::read_numeric_csv(k, 42, pamor::CsvHeader::kRequired);
  std::vector<double> lowest;
  for (std::size_t t = 0; t < kp.rows(); ++t) lowest.push_back(std::min(kp.row(t)[6 * 3 + 2], kp.row(t)[7 * 3 + 2]));
  std::sort(lowest.begin(), lowest.end());
  EXPECT_NEAR(lowest[lowest.size() / 20], 0.036, 1e-9);
  const double dz = g.row(0)[2] - r.row(0)[2];
  EXPECT_GT(std::abs(dz), 1e-3);  // the g1-moves clip floats ~2 cm: it really moved
  for (std::size_t t = 0; t < g.rows(); ++t) {
    EXPECT_NEAR(g.row(t)[2] - r.row(t)[2], dz, 1e-9);
    for (int c : {0, 1, 3, 10, 35}) EXPECT_NEAR(g.row(t)[c], r.row(t)[c], 1e-12);
  }
}

TEST(Cli, BadInputFailsCleanly) {
  TempDir dir;
  const std::string out = dir.file("out.csv");
  std::string good_row;
  for (int c = 0; c < 36; ++c) good_row += (c ? "," : "") + std::string(c == 6 ? "1" : "0.1");
  const std::string short_row = good_row.substr(0, good_row.rfind(','));
  const std::string nan_row = "nan" + good_row.substr(3);
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const std::string cols = dir.write("cols.csv", good_row + "\n" + short_row + "\n");
  const std::string nan = dir.write("nan.csv", good_row + "\n" + good_row + "\n" + nan_row + "\n");
  const std::string tiny = dir.write("tiny.csv", good_row + "\n" + good_row + "\n" + good_row + "\n");
  const std::string empty = dir.write("empty.csv", "");
  const std::string bad_stats = dir.write("bad.json", "{\"mean\": {\"s\": 1}}");
  const std::vector<Case> cases = {
      {"fk --in " + dir.file("missing.csv") + " --fps 60 --out " + out, 1, "missing.csv: cannot open"},
      {"fk --in " + cols + " --fps 60 --out " + out, 1, "cols.csv:2: expected 36 columns, found 35"},
      {"features --in " + nan + " --fps 60 --out " + out, 1, "nan.csv:3: column 1: 'nan' is not a finite number"},
      {"label --in " + kClip + " --fps 0 --out " + out, 2, "--fps must be positive"},
      {"label --in " + kClip + " --fps -20 --out " + out, 2, "--fps must be positive"},
      {"label --in " + kClip + " --fps abc --out " + out, 2, "--fps must be a number"},
      {"label --in " + kClip + " --fps inf --out " + out, 2, "--fps must be a number"},
      {"label --in " + tiny + " --fps 60 --out " + out, 1, "tiny.csv: too short"},
      {"label --in " + empty + " --fps 60 --out " + out, 1, "empty.csv: too short"},
      {"label --in " + kClip + " --fps 60 --stats " + bad_stats + " --out " + out, 1, "bad.json"},
      {"features --decode --in " + kClip + " --out " + out, 1, "B_HandsUp.csv:1: header has 36 columns, expected 69"},
      {"fk --in " + kClip + " --fps 60", 2, "missing --out"},
      {"fk --in " + kClip + " --fps 60 --out " + out + " --bogus 1", 2, "unknown option --bogus"},
      {"stats --fps 60 --out " + out, 2, "give at least one motion CSV"},
      {"resample --in " + kClip + " --fps 60 --out " + out, 2, "missing --fps-out"},
      {"resample --in " + kClip + " --fps 60 --fps-out 0 --out " + out, 2, "--fps-out must be positive"},
      {"resample --in " + empty + " --fps 60 --fps-out 20 --out " + out, 1, "empty.csv: no frames"},
      {"fk --in " + kClip + " --fps 60 --out " + dir.file("no/such/dir/k.csv"), 1, "cannot open for writing"},
  };
  for (const Case& c : cases) {
    const Result r = pamor_cli(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(exists(out)) << c.args;
    EXPECT_FALSE(exists(out + ".partial")) << c.args;
  }
}

// Every option the parser accepts is the command table's (tools/pamor/command_table.hpp): the table
// is enumerated here, each option is shown to be accepted by the tool, and each must appear in its
// command's --help with the value placeholder the table gives it.
TEST(CliHelp, EveryAcceptedOptionIsInItsCommandsHelp) {
  const std::string bogus = "--no-such-option-xyz";
  for (const pamor::cli::CommandSpec& c : pamor::cli::command_table()) {
    const Result help = pamor_cli(c.name + " --help");
    ASSERT_EQ(help.status, 0) << c.name << "\n" << help.output;
    EXPECT_NE(help.output.find("usage: " + c.usage + "\n"), std::string::npos) << c.name << "\n" << help.output;
    EXPECT_EQ(help.output.find(bogus), std::string::npos);
    EXPECT_FALSE(c.options.empty()) << c.name;
    for (const pamor::cli::OptionSpec& o : c.options) {
      EXPECT_FALSE(o.help.empty()) << c.name << " " << o.name;
      // Listed: "\n  --name VALUE" then blanks or a line break before its help.
      const std::string entry = "\n  " + o.name + (o.is_flag() ? "" : " " + o.value);
      const std::size_t at = help.output.find(entry);
      EXPECT_TRUE(at != std::string::npos && (help.output[at + entry.size()] == ' ' || help.output[at + entry.size()] == '\n'))
          << "pamor " << c.name << " --help does not list " << o.name << "\n" << help.output;
      // Accepted: the parser takes it (and its value) and stops at the unknown option after it.
      const Result r = pamor_cli(c.name + " " + o.name + (o.is_flag() ? "" : " 1") + " " + bogus);
      // A command whose plugin this build lacks says so before it parses (check/render: MuJoCo;
      // send/log2csv/serve: LCM; g1: DDS; sim: DDS and MuJoCo).
      if (r.output.find(": this build has no ") != std::string::npos) continue;
      EXPECT_EQ(r.status, 2) << c.name << " " << o.name << "\n" << r.output;
      EXPECT_NE(r.output.find("unknown option " + bogus), std::string::npos) << c.name << " " << o.name << "\n" << r.output;
    }
    // Every option the usage line names is one the parser accepts.
    for (std::size_t at = c.usage.find("--"); at != std::string::npos; at = c.usage.find("--", at + 2)) {
      std::size_t end = at + 2;
      while (end < c.usage.size() && (std::isalnum(static_cast<unsigned char>(c.usage[end])) || c.usage[end] == '-')) ++end;
      const std::string name = c.usage.substr(at, end - at);
      EXPECT_NE(c.find(name), nullptr) << "pamor " << c.name << ": the usage line names " << name << ", which the parser refuses";
      at = end - 2;
    }
  }
}

TEST(CliHelp, OverviewListsEveryCommand) {
  const Result r = pamor_cli("--help");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_GE(pamor::cli::command_table().size(), 12u);
  for (const pamor::cli::CommandSpec& c : pamor::cli::command_table()) {
    EXPECT_NE(r.output.find("\n  " + c.name + " "), std::string::npos) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find(c.summary), std::string::npos) << c.name;
    // ... and the tool runs it (its usage error, not "unknown command").
    const Result u = pamor_cli(c.name + " --no-such-option-xyz");
    EXPECT_EQ(u.output.find("unknown command"), std::string::npos) << c.name << "\n" << u.output;
  }
}

// Numbers in options go through the typed accessors: fractions for counts, junk, NaN/inf and values
// out of range are usage errors naming the option, and nothing runs or is written.
TEST(Cli, BadNumbersInOptionsAreUsageErrors) {
  TempDir dir;
  const std::string out = dir.file("out.csv");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"bench --primitives 0.5", "--primitives must be a whole number, got '0.5'"},
      {"bench --primitives 0", "--primitives must be in [1, "},
      {"bench --primitives 1e3", "--primitives must be a whole number, got '1e3'"},
      {"bench --primitives 99999999999999999999", "--primitives must be a whole number"},
      {"bench --primitives ' 5'", "--primitives must be a whole number"},
      {"bench --threads 65", "--threads must be in [1, 64], got 65"},
      {"bench --threads 2.0", "--threads must be a whole number, got '2.0'"},
      {"bench --threads abc", "--threads must be a whole number, got 'abc'"},
      {"retarget --batch " + dir.write("list.txt", "x.bvh\n") + " --out-dir " + dir.file("") + " --threads 257",
       "--threads must be in [1, 256], got 257"},
      {"retarget --batch " + dir.file("list.txt") + " --out-dir " + dir.file("") + " --threads -1", "--threads must be in [1, 256], got -1"},
      {"fk --in " + kClip + " --fps abc --out " + out, "--fps must be a number, got 'abc'"},
      {"fk --in " + kClip + " --fps 60fps --out " + out, "--fps must be a number, got '60fps'"},
      {"fk --in " + kClip + " --fps nan --out " + out, "--fps must be a number, got 'nan'"},
      {"features --in " + kClip + " --fps -inf --out " + out, "--fps must be a number, got '-inf'"},
      {"resample --in " + kClip + " --fps 60 --fps-out x20 --out " + out, "--fps-out must be a number, got 'x20'"},
      {"resample --in " + kClip + " --fps 60 --fps-out 20001 --out " + out, "--fps-out must be positive and at most 10000, got 20001"},
      {"retarget --in " + dir.file("x.bvh") + " --out " + out + " --fps-out 30Hz", "--fps-out must be a number, got '30Hz'"},
  };
  for (const Case& c : cases) {
    const Result r = pamor_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find("usage: pamor "), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(r.output.find("ms per primitive"), std::string::npos) << c.args << "\n" << r.output;  // bench did not run
    EXPECT_FALSE(exists(out) || exists(out + ".partial")) << c.args;
    EXPECT_FALSE(exists(dir.file("summary.json")) || exists(dir.file(".pamor_write_probe.partial"))) << c.args;
  }
}

// An input with no frames is an error naming the file, never a header-only output.
TEST(Cli, EmptyInputsAreErrors) {
  TempDir dir;
  const std::string out = dir.file("out.csv");
  const std::string empty = dir.write("empty.csv", "");
  const std::string blank = dir.write("blank.csv", "\n");
  const std::string empty_bvh = dir.write("empty.bvh", "");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"fk --in " + empty + " --fps 60 --out " + out, "empty.csv: no frames"},
      {"fk --in " + blank + " --fps 60 --out " + out, "blank.csv"},
      {"features --in " + empty + " --fps 60 --out " + out, "empty.csv: no frames"},
      {"features --decode --in " + empty + " --out " + out, "empty.csv"},
      {"label --in " + empty + " --fps 60 --out " + out, "empty.csv: too short"},
      {"stats --fps 60 --out " + out + " " + kClip + " " + empty, "empty.csv: too short"},
      {"resample --in " + empty + " --fps 60 --fps-out 20 --out " + out, "empty.csv: no frames"},
      {"retarget --in " + empty_bvh + " --out " + out, "empty.bvh"},
  };
  for (const Case& c : cases) {
    const Result r = pamor_cli(c.args);
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(exists(out)) << c.args;
    EXPECT_FALSE(exists(out + ".partial")) << c.args;
  }
}

}  // namespace
