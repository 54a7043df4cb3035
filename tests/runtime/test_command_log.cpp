// The command log of `pamor serve --record` / `--replay` (runtime/command_log.hpp): every command
// reads back exactly as written, floats to the bit; a log cut mid-line reads as incomplete up to
// the cut; malformed logs are refused with the line named. (The round trip through a real serve,
// frame for frame, is the LCM plugin's record_replay test.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pamor/runtime/command_log.hpp"

namespace {

using namespace pamor::runtime;

std::string header() {
  CommandLogHeader h;
  h.model = "weights/pamor-small", h.preset = "small", h.prompt = "walk \"forward\"";
  h.valence = 0.1f, h.arousal = -1.0f / 3.0f, h.seed = 9007199254740992ull, h.rate_hz = 50, h.threads = 2;
  return command_log_header_line(h);
}

TEST(CommandLog, EveryCommandReadsBackExactly) {
  AppliedCommand a{3, Command::affect(0.7f, std::nextafter(-0.2f, 0.0f))};
  a.command.utime = 1734870000123456ull;
  AppliedCommand b{5, Command::of(CommandAction::hold)};
  ASSERT_TRUE(b.command.set_prompt("wave ünïcode hand"));
  b.command.fields |= kSetGuidance;
  b.command.guidance = {3.0f, 1e-7f, 20.0f};
  AppliedCommand c{5, Command::of(CommandAction::resume)};
  const std::string text = header() + command_log_line(a) + command_log_start_line({4, 77}) + command_log_line(b) +
                           command_log_line(c) + command_log_end_line(12, 3, 0);
  const CommandLog log = parse_command_log(text, "log");
  EXPECT_TRUE(log.complete);
  EXPECT_EQ(log.steps, 12u);
  EXPECT_EQ(log.header.prompt, "walk \"forward\"");
  EXPECT_EQ(log.header.arousal, -1.0f / 3.0f);
  EXPECT_EQ(log.header.seed, 9007199254740992ull);
  EXPECT_EQ(log.header.threads, 2u);
  ASSERT_EQ(log.commands.size(), 3u);
  EXPECT_EQ(log.commands[0].step, 3u);
  EXPECT_EQ(log.commands[0].command.utime, 1734870000123456ull);
  EXPECT_EQ(log.commands[0].command.fields, std::uint32_t(kSetValence | kSetArousal));
  EXPECT_EQ(log.commands[0].command.valence, 0.7f);
  EXPECT_EQ(log.commands[0].command.arousal, std::nextafter(-0.2f, 0.0f));
  EXPECT_EQ(std::string(log.commands[1].command.prompt.data()), "wave ünïcode hand");
  EXPECT_EQ(log.commands[1].command.action, CommandAction::hold);
  EXPECT_EQ(log.commands[1].command.guidance[1], 1e-7f);
  EXPECT_EQ(log.commands[2].command.action, CommandAction::resume);
  ASSERT_EQ(log.starts.size(), 1u);
  EXPECT_EQ(log.starts[0].primitive, 4u);
  EXPECT_EQ(log.starts[0].first_frame, 77u);
}

TEST(CommandLog, ALogCutMidLineReadsAsIncompleteUpToTheCut) {
  const std::string whole = header() + command_log_line({2, Command::affect(0.5f, 0.5f)});
  const CommandLog log = parse_command_log(whole + "{\"step\":3,\"vale", "log");
  EXPECT_FALSE(log.complete);
  EXPECT_EQ(log.commands.size(), 1u);
  EXPECT_FALSE(parse_command_log(whole, "log").complete);
}

TEST(CommandLog, MalformedLogsAreRefusedWithTheLineNamed) {
  const std::string h = header();
  const std::string cmd = command_log_line({2, Command::affect(0.5f, 0.5f)});
  struct Case {
    std::string text, message;
  } cases[] = {
      {"", "empty"},
      {"{\"format\":\"other\"}\n", "log:1: not a pamor command log"},
      {"[1,2]\n", "log:1: not a JSON object"},
      {h + "\n", "log:2: an empty line"},
      {h + "{\"step\":0,\"valence\":1}\n", "log:2: step 0"},
      {h + "{\"step\":2}\n", "log:2: a command that sets nothing"},
      {h + "{\"step\":2,\"valence\":1,\"colour\":\"red\"}\n", "log:2: unknown member \"colour\""},
      {h + "{\"step\":2,\"action\":\"dance\"}\n", "log:2: unknown action"},
      {h + "{\"step\":2.5,\"valence\":1}\n", "log:2: step must be a whole number"},
      {h + "{\"step\":2,\"valence\":1e39}\n", "log:2: valence is out of a float's range"},
      {h + "{\"step\":2,\"guidance\":[1,2]}\n", "log:2: guidance must hold 3 numbers"},
      {h + "{\"step\":2,\"prompt\":\"\"}\n", "log:2: the prompt must be"},
      {h + "{\"step\":2,\"prompt\":\"" + std::string(300, 'a') + "\"}\n", "log:2: the prompt must be"},
      {h + "{\"step\":2,\"valence\":\"high\"}\n", "log:2:"},
      {h + "{\"step\":3,\"valence\":1}\n" + cmd, "log:3: steps out of order"},
      {h + command_log_start_line({5, 1}) + command_log_start_line({5, 2}), "log:3: primitives out of order"},
      {h + cmd + command_log_end_line(3, 2, 0), "log:3: the end line counts 2 commands, the log holds 1"},
      {h + command_log_end_line(3, 0, 0) + cmd, "log:3: a line after the end line"},
      {h + "{\"step\":2,\"valence\":1,\"valence\":2}\n", "log:2"},
  };
  for (const Case& c : cases) {
    try {
      parse_command_log(c.text, "log");
      ADD_FAILURE() << "accepted: " << c.text.substr(0, 200);
    } catch (const pamor::Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what() << "\n  wanted: " << c.message;
    }
  }
}

TEST(CommandLog, CommandsAPlayerWouldRefuseAreNeverWritten) {
  Command nan = Command::affect(std::nanf(""), 0.0f);
  EXPECT_THROW(command_log_line({2, nan}), pamor::Error);
}

}  // namespace
