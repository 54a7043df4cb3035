// pamor retarget as the corpus builder uses it: output shapes, batch mode, and clean failures.
#include <gtest/gtest.h>


#include <cstdio>

#include "bandai_fixture.hpp"
#include "pamor/io/json.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "test_util.hpp"
#include "../support/cli_runner.hpp"

namespace {

using pamor::test::bandai;
using pamor::test::exists;
using pamor::test::TempDir;

using Result = pamor::test::CliResult;

Result pamor_cli(const std::string& args) { return pamor::test::run_cli(PAMOR_EXE, args); }

const std::string kBow = bandai("dataset-1_bow_happy_001.bvh");  // 138 frames at 30 fps -> 92 at 20 fps

TEST(RetargetCli, HelpStatesTheThresholds) {
  const Result r = pamor_cli("retarget --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("pamor retarget --in X.bvh --out Y.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("penetration <= 0.005 m"), std::string::npos) << r.output;
}

TEST(RetargetCli, OneClipWithReportAndTargets) {
  TempDir dir;
  const Result r = pamor_cli("retarget --in " + kBow + " --out " + dir.file("m.csv") + " --report " + dir.file("r.json") +
                             " --targets " + dir.file("k.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const pamor::Motion m = pamor::read_motion_csv(dir.file("m.csv"), 20);
  EXPECT_EQ(m.frames.size(), 92u);
  const auto k = pamor::read_numeric_csv(dir.file("k.csv"), 42, pamor::CsvHeader::kRequired);
  EXPECT_EQ(k.rows(), 92u);
  EXPECT_EQ(k.header[0], "pelvis_x");  // the layout of 'pamor fk'
  EXPECT_EQ(k.header[41], "right_wrist_z");
  const pamor::json::Value rep = pamor::json::parse(pamor::test::slurp(dir.file("r.json")), "r.json");
  EXPECT_EQ(rep.at("frames_in").as_number(), 138.0);
  EXPECT_EQ(rep.at("frames_out").as_number(), 92.0);
  EXPECT_TRUE(rep.at("pass").as_bool());
  for (const char* key : {"scale", "keypoint_error_mean_m", "keypoint_error_max_m", "foot_slide_mean_mps", "foot_slide_max_mps",
                          "penetration_max_m", "contact_float_max_m", "joint_limit_hits", "joint_limit_frame_fraction",
                          "jitter_mean_radps2", "jitter_ratio"})
    EXPECT_TRUE(rep.at(key).is_number()) << key;
  // Another output rate.
  ASSERT_EQ(pamor_cli("retarget --in " + kBow + " --out " + dir.file("m50.csv") + " --fps-out 50").status, 0);
  EXPECT_EQ(pamor::read_motion_csv(dir.file("m50.csv"), 50).frames.size(), 229u);  // floor(137 * 50 / 30.00003) + 1
}

TEST(RetargetCli, BadInputLeavesNothingBehind) {
  TempDir dir;
  const std::string bad = dir.write("bad.bvh", "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation\n}\n");
  Result r = pamor_cli("retarget --in " + bad + " --out " + dir.file("m.csv") + " --report " + dir.file("r.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(bad + ":6: joint 'Hips' declares 3 channels but names 2"), std::string::npos) << r.output;
  for (const char* f : {"m.csv", "m.csv.partial", "r.json", "r.json.partial"}) EXPECT_FALSE(exists(dir.file(f))) << f;
  r = pamor_cli("retarget --in " + dir.file("missing.bvh") + " --out " + dir.file("m.csv"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("missing.bvh: cannot open"), std::string::npos) << r.output;
  EXPECT_FALSE(exists(dir.file("m.csv")));
}

TEST(RetargetCli, UsageErrors) {
  TempDir dir;
  for (const std::string& args :
       {std::string("retarget --in ") + kBow, "retarget --out " + dir.file("m.csv"),
        "retarget --in " + kBow + " --out " + dir.file("m.csv") + " --fps-out 0",
        "retarget --in " + kBow + " --out " + dir.file("m.csv") + " --fps-out abc",
        "retarget --in " + kBow + " --out " + dir.file("m.csv") + " --frobnicate",
        "retarget --in " + kBow + " --out " + dir.file("m.csv") + " --threads 2",
        "retarget --in " + kBow + " --out " + dir.file("m.csv") + " extra",
        "retarget --batch " + kBow, "retarget --batch " + kBow + " --out-dir " + dir.file("") + " --threads 1.5",
        "retarget --batch " + kBow + " --out-dir " + dir.file("") + " --out " + dir.file("m.csv")}) {
    const Result r = pamor_cli(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("usage: pamor retarget"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(exists(dir.file("m.csv")));
}

TEST(RetargetCli, BatchContinuesPastBadFiles) {
  TempDir dir;
  const std::string bad = dir.write("broken.bvh", "HIERARCHY\n");
  const std::string list = dir.write("list.txt", kBow + "\n\n# a comment\n" + bad + "\n" +
                                                     bandai("dataset-1_walk-back_normal_001.bvh") + "\n");
  const std::string out = dir.file("out");
  ASSERT_EQ(std::system(("mkdir " + out).c_str()), 0);
  const Result r = pamor_cli("retarget --batch " + list + " --out-dir " + out + " --threads 2");
  EXPECT_EQ(r.status, 1) << r.output;  // one file could not be read
  EXPECT_NE(r.output.find("3/3 clips"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("broken.bvh"), std::string::npos) << r.output;
  for (const char* stem : {"dataset-1_bow_happy_001", "dataset-1_walk-back_normal_001"}) {
    EXPECT_TRUE(exists(out + "/" + stem + ".csv")) << stem;
    EXPECT_TRUE(exists(out + "/" + stem + ".report.json")) << stem;
  }
  EXPECT_FALSE(exists(out + "/broken.csv"));
  EXPECT_FALSE(exists(out + "/broken.report.json"));
  const pamor::json::Value s = pamor::json::parse(pamor::test::slurp(out + "/summary.json"), "summary.json");
  EXPECT_EQ(s.at("clips").as_number(), 3.0);
  EXPECT_EQ(s.at("retargeted").as_number(), 2.0);
  EXPECT_EQ(s.at("errors").as_number(), 1.0);
  EXPECT_EQ(s.at("pass").as_number() + s.at("fail").as_number(), 2.0);
  EXPECT_EQ(s.at("frames_in").as_number(), 138.0 + 31.0);
  EXPECT_EQ(s.at("checks").at("penetration_max").at("pass").as_number() +
                s.at("checks").at("penetration_max").at("fail").as_number(), 2.0);
  EXPECT_NE(s.at("error_list").as_array().at(0).at("error").as_string().find("broken.bvh"), std::string::npos);
  EXPECT_GE(s.at("wall_time_s").as_number(), 0.0);
  // Two paths with the same stem would overwrite each other: refused before anything runs.
  const std::string dup = dir.write("dup.txt", kBow + "\n" + kBow + "\n");
  const Result d = pamor_cli("retarget --batch " + dup + " --out-dir " + out);
  EXPECT_EQ(d.status, 1);
  EXPECT_NE(d.output.find("dup.txt:2:"), std::string::npos) << d.output;
  // A missing output folder is one clear error, not one per clip.
  const Result m = pamor_cli("retarget --batch " + list + " --out-dir " + dir.file("nope"));
  EXPECT_EQ(m.status, 1);
  EXPECT_NE(m.output.find("cannot open for writing"), std::string::npos) << m.output;
}

}  // namespace
