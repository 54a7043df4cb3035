// The user study's scorer (tools/pamor/study_score.hpp, `pamor study score`) against hand-made
// answer sets with hand-worked scores, and its refusals of malformed answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../../tools/pamor/study_score.hpp"
#include "../../tools/pamor/study_stimuli.hpp"
#include "../support/cli_runner.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/io/json.hpp"
#include "test_util.hpp"

namespace {

namespace study = pamor::cli::study;
using pamor::test::exists;
using pamor::test::TempDir;

study::Trial trial(int commanded, std::array<int, 3> ranked, int naturalness = 3, std::string method = "m") {
  study::Trial t;
  t.rater = "r";
  t.clip = "c";
  t.method = std::move(method);
  t.action = "wave";
  t.emotion = commanded;
  t.ranked = ranked;
  t.naturalness = naturalness;
  return t;
}

std::vector<const study::Trial*> pointers(const std::vector<study::Trial>& t) {
  std::vector<const study::Trial*> p;
  for (const study::Trial& x : t) p.push_back(&x);
  return p;
}

/// Every emotion commanded `per` times; the first pick `shift` wedges clockwise of it, then two
/// other distinct emotions.
std::vector<study::Trial> shifted(int shift, int per) {
  std::vector<study::Trial> t;
  for (int e = 0; e < 8; ++e)
    for (int k = 0; k < per; ++k) t.push_back(trial(e, {(e + shift) % 8, (e + shift + 4) % 8, (e + shift + 5) % 8}));
  return t;
}

TEST(StudyScore, TheCircleHasEightWedgesInRussellsOrder) {
  EXPECT_EQ(study::circumplex_steps(0, 1), 1);  // happy, excited
  EXPECT_EQ(study::circumplex_steps(0, 4), 4);  // happy, sad: opposite
  EXPECT_EQ(study::circumplex_steps(1, 4), 3);  // excited, sad
  EXPECT_EQ(study::circumplex_steps(0, 7), 1);  // happy, content: neighbours across 0 degrees
  EXPECT_EQ(study::circumplex_steps(2, 6), 4);  // tense, relaxed
  EXPECT_EQ(study::emotion_index("distressed"), 3);
  EXPECT_EQ(study::emotion_index("angry"), -1);
  // Wedge centres 45 degrees apart; the signs put each emotion in its quadrant.
  for (std::size_t i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(study::kWedgeCentreDeg[i], 22.5 + 45.0 * double(i));
  const auto at = [](const char* name) { return study::kWedgeCentreDeg[std::size_t(study::emotion_index(name))] * M_PI / 180; };
  EXPECT_GT(std::cos(at("happy")), 0);
  EXPECT_LT(std::sin(at("sad")), 0);
  EXPECT_LT(std::cos(at("sad")), 0);
  EXPECT_GT(std::sin(at("tense")), 0);
  EXPECT_LT(std::cos(at("tense")), 0);
  EXPECT_LT(std::sin(at("relaxed")), 0);
  EXPECT_GT(std::cos(at("relaxed")), 0);
}

TEST(StudyScore, PerfectRatersScoreOne) {
  const std::vector<study::Trial> t = shifted(0, 3);
  const study::Scores s = study::score(pointers(t));
  EXPECT_EQ(s.trials, 24u);
  EXPECT_DOUBLE_EQ(s.top1, 1.0);
  EXPECT_DOUBLE_EQ(s.top3, 1.0);
  EXPECT_DOUBLE_EQ(s.kappa, 1.0);
  EXPECT_TRUE(std::isnan(s.miss_steps));
  for (int i = 0; i < 8; ++i) EXPECT_EQ(s.confusion[std::size_t(i)][std::size_t(i)], 3.0);
}

TEST(StudyScore, AOneStepMissCostsANinthOfAThreeStepMiss) {
  // Uniform rows and columns: sum d^2 e = N/64 * 8 * (0+1+4+9+16+9+4+1) = 5.5 N.
  const std::vector<study::Trial> one = shifted(1, 2), three = shifted(3, 2);
  const study::Scores s1 = study::score(pointers(one)), s3 = study::score(pointers(three));
  EXPECT_NEAR(s1.kappa, 1.0 - 1.0 / 5.5, 1e-12);  // 9/11
  EXPECT_NEAR(s3.kappa, 1.0 - 9.0 / 5.5, 1e-12);  // -7/11
  EXPECT_NEAR((1.0 - s1.kappa) / (1.0 - s3.kappa), 1.0 / 9.0, 1e-12);
  EXPECT_DOUBLE_EQ(s1.top1, 0.0);
  EXPECT_DOUBLE_EQ(s1.miss_steps, 1.0);
  EXPECT_DOUBLE_EQ(s3.miss_steps, 3.0);
}

TEST(StudyScore, HandWorkedFourTrials) {
  // happy->happy, happy->excited (1 step), sad->sad, sad->happy (4 steps). Observed sum d^2 n = 17.
  // Rows happy 2, sad 2; columns happy 2, excited 1, sad 1; e = row * col / 4:
  // happy row: 0*1 + 1*0.5 + 16*0.5 = 8.5; sad row: 16*1 + 9*0.5 + 0 = 20.5; sum 29.
  const int happy = 0, excited = 1, sad = 4, content = 7, bored = 5;
  const std::vector<study::Trial> t = {trial(happy, {happy, excited, content}, 5), trial(happy, {excited, happy, content}, 4),
                                       trial(sad, {sad, bored, content}, 2), trial(sad, {happy, content, excited}, 1)};
  const study::Scores s = study::score(pointers(t));
  EXPECT_NEAR(s.kappa, 1.0 - 17.0 / 29.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.top1, 0.5);
  EXPECT_DOUBLE_EQ(s.top3, 0.75);  // the last trial's three miss sad
  EXPECT_DOUBLE_EQ(s.miss_steps, 2.5);
  EXPECT_DOUBLE_EQ(s.naturalness_mean, 3.0);
  EXPECT_NEAR(s.naturalness_sd, std::sqrt(10.0 / 3.0), 1e-12);  // (4+1+1+4) / 3
}

TEST(StudyScore, UniformlyRandomRatersScoreChance) {
  // 8,000 trials, the commanded emotion and the three picks drawn uniformly (a fixed seed). Under
  // chance the sampling sd is ~0.004 for Top-1, ~0.005 for Top-3 and ~0.01 for kappa: the
  // tolerances are about 4 sd.
  std::vector<study::Trial> t;
  std::uint64_t x = 0x9E3779B97F4A7C15ull;
  auto next = [&](int n) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return int(x % std::uint64_t(n));
  };
  for (int k = 0; k < 8000; ++k) {
    std::array<int, 3> r{};
    r[0] = next(8);
    do r[1] = next(8); while (r[1] == r[0]);
    do r[2] = next(8); while (r[2] == r[0] || r[2] == r[1]);
    t.push_back(trial(next(8), r));
  }
  const study::Scores s = study::score(pointers(t));
  EXPECT_NEAR(s.top1, 0.125, 0.015);
  EXPECT_NEAR(s.top3, 0.375, 0.02);
  EXPECT_NEAR(s.kappa, 0.0, 0.04);
  EXPECT_NEAR(s.miss_steps, study::kRandomMissSteps, 0.05);
}

TEST(StudyScore, WilsonIntervalAsThePaperReportsIt) {
  // 129 of 336 (0.384): 0.334 to 0.437, the paper's "0.33 to 0.44".
  const auto [lo, hi] = study::wilson_interval(129, 336);
  EXPECT_NEAR(lo, 0.3335168, 1e-6);
  EXPECT_NEAR(hi, 0.4369644, 1e-6);
  const auto [lo0, hi0] = study::wilson_interval(0, 10);
  EXPECT_NEAR(lo0, 0.0, 1e-15);
  EXPECT_NEAR(hi0, 0.2775328, 1e-6);
  EXPECT_TRUE(std::isnan(study::wilson_interval(0, 0).first));
}

std::string answers(const std::string& rater, const std::string& trials) {
  return "{\"format\": \"pamor-study-answers\", \"version\": 1, \"rater\": \"" + rater + "\", \"trials\": [" + trials + "]}";
}
std::string answer(const std::string& clip, const std::string& method, const std::string& emotion, const std::string& ranked,
                   const std::string& naturalness = "3") {
  return "{\"clip\": \"" + clip + "\", \"method\": \"" + method + "\", \"action\": \"wave both hands\", \"emotion\": \"" +
         emotion + "\", \"ranked\": [" + ranked + "], \"naturalness\": " + naturalness + "}";
}

TEST(StudyScore, MalformedAnswersAreRefusedWithTheTrialNamed) {
  const std::string good = answer("c1", "pamor", "sad", "\"sad\", \"bored\", \"tense\"");
  EXPECT_EQ(study::parse_answers(answers("r1", good), "a.json").size(), 1u);
  const auto refused = [](const std::string& text, const std::string& why) {
    try {
      study::parse_answers(text, "a.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const pamor::Error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused("{", "a.json: line 1");
  refused("[]", "expected a JSON object");
  refused("{\"format\": \"other\"}", "not a study answers file");
  refused(answers("r1", ""), "non-empty array");
  refused(answers("", good), "\"rater\": must be 1 to");
  refused(answers("r1", answer("c1", "pamor", "angry", "\"sad\", \"bored\", \"tense\"")), "trial 1: \"emotion\": not one of");
  refused(answers("r1", answer("c1", "pamor", "sad", "\"sad\", \"sad\", \"tense\"")), "names sad twice");
  refused(answers("r1", answer("c1", "pamor", "sad", "\"sad\", \"bored\"")), "array of three");
  refused(answers("r1", answer("c1", "pamor", "sad", "\"sad\", \"bored\", \"tense\"", "6")), "integer 1 to 5");
  refused(answers("r1", answer("c1", "pamor", "sad", "\"sad\", \"bored\", \"tense\"", "3.5")), "integer 1 to 5");
  refused(answers("r1", good + ", " + good), "trial 2: clip \"c1\" answered twice");
  refused(answers("r1", "{\"clip\": \"c1\"}"), "trial 1: missing \"method\"");
}

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir.file(name)) << text;
  return dir.file(name);
}

TEST(StudyCommand, ScoresTwoRatersPerMethodAndWritesEveryFile) {
  TempDir dir;
  // Rater 1: pamor right twice; the baseline misses by one step once and three steps once.
  const std::string r1 = write(dir, "r1.json",
                               answers("r1", answer("a", "pamor", "happy", "\"happy\", \"excited\", \"content\"", "5") + ", " +
                                                 answer("b", "pamor", "sad", "\"sad\", \"bored\", \"tense\"", "4") + ", " +
                                                 answer("c", "prompt", "happy", "\"excited\", \"happy\", \"content\"", "3") + ", " +
                                                 answer("d", "prompt", "sad", "\"excited\", \"tense\", \"bored\"", "2")));
  const std::string r2 = write(dir, "r2.json", answers("r2", answer("a", "pamor", "happy", "\"content\", \"happy\", \"excited\"", "4")));
  const pamor::test::CliResult r = pamor::test::run_cli(PAMOR_EXE, "study score " + r1 + " " + r2 + " --out " + dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir.file("out/scores.json"));
  std::stringstream text;
  text << in.rdbuf();
  const pamor::json::Value doc = pamor::json::parse(text.str(), "scores.json");
  EXPECT_EQ(doc.at("trials").as_number(), 5);
  EXPECT_EQ(doc.at("raters").as_number(), 2);
  const pamor::json::Value& pamor_scores = doc.at("methods").at("pamor");
  EXPECT_EQ(pamor_scores.at("trials").as_number(), 3);
  EXPECT_NEAR(pamor_scores.at("top1").as_number(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(pamor_scores.at("top3").as_number(), 1.0, 1e-12);
  const pamor::json::Value& prompt = doc.at("methods").at("prompt");
  EXPECT_EQ(prompt.at("top1").as_number(), 0);
  EXPECT_EQ(prompt.at("miss_steps").as_number(), 2);  // (1 + 3) / 2
  EXPECT_EQ(prompt.at("naturalness_mean").as_number(), 2.5);
  EXPECT_EQ(doc.at("by_rater").at("r2").at("pamor").at("top1").as_number(), 0);
  EXPECT_EQ(doc.at("by_emotion").at("prompt").at("sad").at("trials").as_number(), 1);
  EXPECT_TRUE(exists(dir.file("out/scores.md")));
  EXPECT_TRUE(exists(dir.file("out/confusion-pamor.svg")));
  EXPECT_TRUE(exists(dir.file("out/confusion-prompt.svg")));
}

TEST(StudyCommand, BadAnswersWriteNothing) {
  TempDir dir;
  const std::string good = write(dir, "r1.json", answers("r1", answer("a", "pamor", "happy", "\"happy\", \"excited\", \"content\"")));
  const std::string bad = write(dir, "r2.json", answers("r2", answer("a", "pamor", "happy", "\"happy\", \"happy\", \"content\"")));
  const pamor::test::CliResult r = pamor::test::run_cli(PAMOR_EXE, "study score " + good + " " + bad + " --out " + dir.file("out"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("r2.json: trial 1: \"ranked\" names happy twice"), std::string::npos) << r.output;
  EXPECT_FALSE(exists(dir.file("out/scores.json")));
  // The same rater twice, and a missing file.
  const std::string again = write(dir, "r1b.json", answers("r1", answer("b", "pamor", "sad", "\"sad\", \"bored\", \"tense\"")));
  EXPECT_NE(pamor::test::run_cli(PAMOR_EXE, "study score " + good + " " + again + " --out " + dir.file("out")).output.find(
                "rater r1 has a second answers file"),
            std::string::npos);
  EXPECT_NE(pamor::test::run_cli(PAMOR_EXE, "study score " + dir.file("none.json") + " --out " + dir.file("out")).status, 0);
  EXPECT_EQ(pamor::test::run_cli(PAMOR_EXE, "study frobnicate --out " + dir.file("out")).status, 2);
  EXPECT_FALSE(exists(dir.file("out/scores.json")));
}

TEST(StudyStimuli, EveryActionTimesEveryEmotionPlusANeutral) {
  const std::vector<study::Stimulus> s = study::plan_stimuli({"wave both hands", "Walk, forward!"}, 0.8, 10);
  ASSERT_EQ(s.size(), 18u);
  EXPECT_EQ(s[0].id, "wave-both-hands-happy");
  EXPECT_EQ(s[8].id, "wave-both-hands-neutral");
  EXPECT_EQ(s[8].emotion, -1);
  EXPECT_EQ(s[9].id, "walk-forward-happy");
  EXPECT_EQ(s[9].action, "Walk, forward!");  // the prompt as given; the slug only names files
  for (const study::Stimulus& x : s) {
    EXPECT_EQ(x.seed, x.action == "wave both hands" ? 10u : 11u);  // one seed per action
    if (x.emotion < 0) {
      EXPECT_EQ(x.valence, 0.0);
      EXPECT_EQ(x.arousal, 0.0);
      continue;
    }
    EXPECT_NEAR(std::hypot(x.valence, x.arousal), 0.8, 1e-12);
    EXPECT_NEAR(std::atan2(x.arousal, x.valence) * 180 / M_PI, study::kWedgeCentreDeg[std::size_t(x.emotion)] - (x.emotion >= 4 ? 360 : 0), 1e-9);
  }
  // sad: 202.5 degrees, valence and arousal both negative.
  EXPECT_NEAR(s[4].valence, 0.8 * std::cos(202.5 * M_PI / 180), 1e-12);
  EXPECT_LT(s[4].arousal, 0);
  EXPECT_THROW(study::plan_stimuli({}, 0.8, 1), pamor::Error);
  EXPECT_THROW(study::plan_stimuli({"wave", "Wave"}, 0.8, 1), pamor::Error);  // the same file name
  EXPECT_THROW(study::plan_stimuli({"!!"}, 0.8, 1), pamor::Error);
  EXPECT_THROW(study::plan_stimuli({"wave"}, 0.0, 1), pamor::Error);
}

TEST(StudyStimuli, SetsHoldHalfOfEveryActionAndEmotionsAsEvenlyAsPossible) {
  // The paper's seven actions: 56 clips, 28 a set.
  std::vector<std::string> actions;
  for (int i = 0; i < 7; ++i) actions.push_back("action " + std::to_string(i));
  std::vector<study::Stimulus> s = study::plan_stimuli(actions, 0.8, 1);
  study::assign_sets(s);
  int per_set[2] = {0, 0};
  int per_action[7][2] = {}, per_emotion[8][2] = {};
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k].emotion < 0) {
      EXPECT_EQ(s[k].set, -1);  // neutral references go with both sets
      continue;
    }
    ASSERT_TRUE(s[k].set == 0 || s[k].set == 1);
    ++per_set[s[k].set];
    ++per_action[k / 9][s[k].set];
    ++per_emotion[s[k].emotion][s[k].set];
  }
  EXPECT_EQ(per_set[0], 28);
  EXPECT_EQ(per_set[1], 28);
  for (auto& a : per_action) {
    EXPECT_EQ(a[0], 4);
    EXPECT_EQ(a[1], 4);
  }
  for (auto& e : per_emotion) EXPECT_LE(std::abs(e[0] - e[1]), 1);  // 7 actions: 4 and 3
}

TEST(StudyCommand, MakesStimuliThatCarryTheirAffect) {
  TempDir dir;
  const std::string out = dir.file("stimuli");
  const pamor::test::CliResult r = pamor::test::run_cli(
      PAMOR_EXE, "study make --model " + std::string(PAMOR_SOURCE_DIR) + "/weights/pamor-small --actions \"wave both hands, walk forward\" --seconds 2 --video off --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out + "/stimuli.json");
  std::stringstream text;
  text << in.rdbuf();
  const pamor::json::Value doc = pamor::json::parse(text.str(), "stimuli.json");
  EXPECT_EQ(doc.at("format").as_string(), "pamor-study-stimuli");
  const auto& clips = doc.at("clips").as_array();
  ASSERT_EQ(clips.size(), 16u);
  ASSERT_EQ(doc.at("neutral").as_array().size(), 2u);
  EXPECT_EQ(doc.at("sets").as_array()[0].at("clips").as_array().size(), 8u);
  // Every clip is a 2 s motion CSV at 20 Hz, and the labeller's reading follows the command:
  // the correlation over the 16 clips of commanded and measured valence, and of arousal.
  std::vector<double> cv, mv, ca, ma;
  for (const pamor::json::Value& c : clips) {
    EXPECT_TRUE(exists(out + "/" + c.at("motion").as_string()));
    EXPECT_TRUE(exists(out + "/" + c.at("neutral").as_string()));
    EXPECT_EQ(pamor::read_motion_csv(out + "/" + c.at("motion").as_string(), 20).frames.size(), 40u);
    cv.push_back(c.at("valence").as_number()), mv.push_back(c.at("measured_valence").as_number());
    ca.push_back(c.at("arousal").as_number()), ma.push_back(c.at("measured_arousal").as_number());
  }
  auto corr = [](const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / double(x.size()), my += y[i] / double(y.size());
    for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx), syy += (y[i] - my) * (y[i] - my);
    return sxy / std::sqrt(sxx * syy);
  };
  EXPECT_GT(corr(cv, mv), 0.6);
  EXPECT_GT(corr(ca, ma), 0.6);
  // A second make into the same folder is refused; an action with words the model does not know
  // is refused and leaves no folder behind.
  EXPECT_NE(pamor::test::run_cli(PAMOR_EXE, "study make --model " + std::string(PAMOR_SOURCE_DIR) +
                                                "/weights/pamor-small --actions walk --out " + out).status, 0);
  const pamor::test::CliResult bad = pamor::test::run_cli(
      PAMOR_EXE, "study make --model " + std::string(PAMOR_SOURCE_DIR) + "/weights/pamor-small --actions \"juggle flaming torches\" --out " + dir.file("bad"));
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.output.find("not in the model's vocabulary"), std::string::npos) << bad.output;
  EXPECT_FALSE(exists(dir.file("bad")));
  EXPECT_FALSE(exists(dir.file("bad.partial")));
}

#if defined(PAMOR_HAVE_MUJOCO_RENDER)
/// One frame of a video as RGB bytes, decoded by ffmpeg (not by anything of ours).
std::vector<unsigned char> decoded_frame(const std::string& video, double at_s) {
  const pamor::test::CliResult r = pamor::test::run_cli(
      "ffmpeg", "-v error -ss " + std::to_string(at_s) + " -i " + video + " -frames:v 1 -f rawvideo -pix_fmt rgb24 - 2>/dev/null");
  return std::vector<unsigned char>(r.output.begin(), r.output.end());
}

TEST(StudyCommand, MakesAVideoOfEveryClipThatFfmpegReadsBack) {
  if (pamor::test::run_cli("command -v ffprobe >/dev/null && command -v", "ffmpeg").status != 0)
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (scripts/setup-debian.sh mujoco installs them)";
  TempDir dir;
  const std::string out = dir.file("stimuli");
  const pamor::test::CliResult r = pamor::test::run_cli(
      PAMOR_EXE, "study make --model " + std::string(PAMOR_SOURCE_DIR) +
                     "/weights/pamor-small --actions \"wave both hands\" --seconds 0.8 --video on --video-size 96x120 --video-fps 10 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out + "/stimuli.json");
  std::stringstream text;
  text << in.rdbuf();
  const pamor::json::Value doc = pamor::json::parse(text.str(), "stimuli.json");
  EXPECT_EQ(doc.at("video").at("codec").as_string(), "h264");
  EXPECT_EQ(doc.at("video").at("width").as_number(), 96);
  std::string happy, sad;
  for (const pamor::json::Value& c : doc.at("clips").as_array()) {
    const std::string v = out + "/" + c.at("video").as_string();
    ASSERT_TRUE(exists(v)) << v;
    EXPECT_TRUE(exists(out + "/" + c.at("neutral_video").as_string()));
    // What ffprobe finds in the file: H.264, 4:2:0, the size asked for, and the clip's 0.8 s
    // (16 frames at 20 Hz, spanning 0.75 s) resampled to 10 frames a second: 8 frames.
    const pamor::test::CliResult probe = pamor::test::run_cli(
        "ffprobe", "-v error -select_streams v:0 -count_frames -show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 " + v);
    EXPECT_EQ(probe.output, "h264,96,120,yuv420p,8\n") << v;
    if (c.at("emotion").as_string() == "happy") happy = v;
    if (c.at("emotion").as_string() == "sad") sad = v;
  }
  // The pictures show something (not one flat colour), and a happy clip is not a sad one.
  const std::vector<unsigned char> h = decoded_frame(happy, 0.5), s = decoded_frame(sad, 0.5);
  ASSERT_EQ(h.size(), 96u * 120u * 3u);
  ASSERT_EQ(s.size(), h.size());
  double mean = 0, var = 0, diff = 0;
  for (unsigned char x : h) mean += x / double(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) var += (h[i] - mean) * (h[i] - mean) / double(h.size()), diff += std::abs(int(h[i]) - int(s[i]));
  EXPECT_GT(std::sqrt(var), 10.0);
  EXPECT_GT(diff / double(h.size()), 0.5);
  // --video on where ffmpeg cannot be found: refused before any clip is generated, nothing written.
  const pamor::test::CliResult no_ffmpeg = pamor::test::run_cli(
      "env PATH=/nonexistent " + std::string(PAMOR_EXE), "study make --model " + std::string(PAMOR_SOURCE_DIR) +
                                                            "/weights/pamor-small --actions walk --video on --out " + dir.file("nov"));
  EXPECT_NE(no_ffmpeg.status, 0);
  EXPECT_NE(no_ffmpeg.output.find("ffmpeg is not on PATH"), std::string::npos) << no_ffmpeg.output;
  EXPECT_EQ(no_ffmpeg.output.find("clips,"), std::string::npos) << no_ffmpeg.output;
  EXPECT_FALSE(exists(dir.file("nov")));
}
#endif

}  // namespace
