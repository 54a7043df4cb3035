// The web view's commands (command_json.hpp) and messages (messages.hpp): what is accepted,
// clamped and refused, and that every message the server writes is JSON the project's strict
// parser reads back with the values it was given.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pamor/io/json.hpp"
#include "pamor/web/command_json.hpp"
#include "pamor/web/messages.hpp"

namespace {

using pamor::runtime::CommandAction;
namespace runtime = pamor::runtime;
namespace web = pamor::web;

TEST(WebCommand, SetsEachFieldAndClampsRanges) {
  web::CommandParse p = web::parse_command(R"({"type":"command","prompt":"wave right hand","valence":0.5,"arousal":-3})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.command.fields, runtime::kSetPrompt | runtime::kSetValence | runtime::kSetArousal);
  EXPECT_STREQ(p.command.prompt.data(), "wave right hand");
  EXPECT_FLOAT_EQ(p.command.valence, 0.5f);
  EXPECT_FLOAT_EQ(p.command.arousal, -1.0f);  // clamped
  p = web::parse_command(R"({"type":"command","guidance":[5, -1, 99]})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.command.fields, runtime::kSetGuidance);
  EXPECT_FLOAT_EQ(p.command.guidance[0], 5.0f);
  EXPECT_FLOAT_EQ(p.command.guidance[1], 0.0f);
  EXPECT_FLOAT_EQ(p.command.guidance[2], web::kMaxGuidanceWeight);
  for (const auto& [name, action] : {std::pair{"hold", CommandAction::hold}, {"resume", CommandAction::resume}, {"reset", CommandAction::reset}}) {
    p = web::parse_command(std::string(R"({"type":"command","action":")") + name + "\"}");
    ASSERT_TRUE(p.ok) << p.error;
    EXPECT_EQ(p.command.action, action);
    EXPECT_EQ(p.command.fields, 0u);
  }
}

TEST(WebCommand, RefusesWhatIsNotACommand) {
  const std::string long_prompt(pamor::runtime::kMaxPromptBytes + 1, 'a');
  const std::pair<std::string, std::string> cases[] = {
      {"", "command: line 1"},
      {"{", "command: line 1"},
      {"[1]", "a command is a JSON object"},
      {R"({"valence":0.1})", "\"type\" must be \"command\""},
      {R"({"type":"frame"})", "\"type\" must be \"command\""},
      {R"({"type":"command"})", "sets nothing"},
      {R"({"type":"command","valence":"high"})", "\"valence\" must be a number"},
      {R"({"type":"command","valence":NaN})", "command: line 1"},
      {R"({"type":"command","prompt":""})", "\"prompt\" must be 1 to 255 bytes"},
      {R"({"type":"command","prompt":")" + long_prompt + "\"}", "\"prompt\" must be 1 to 255 bytes"},
      {R"({"type":"command","prompt":"a\u0000b"})", "NUL"},
      {R"({"type":"command","prompt":7})", "\"prompt\" must be a string"},
      {R"({"type":"command","guidance":[1,2]})", "[text, valence, arousal]"},
      {R"({"type":"command","guidance":[1,2,"x"]})", "three numbers"},
      {R"({"type":"command","action":"stop"})", "\"action\" must be"},
      {R"({"type":"command","action":"jump"})", "\"action\" must be"},
      {R"({"type":"command","speed":1})", "unknown member \"speed\""},
      {R"({"type":"command","valence":1,"valence":2})", "duplicate"},
      {"\xff\xfe", "command: line 1"},
  };
  for (const auto& [text, why] : cases) {
    const web::CommandParse p = web::parse_command(text);
    EXPECT_FALSE(p.ok) << text;
    EXPECT_NE(p.error.find(why), std::string::npos) << text << " -> " << p.error;
  }
}

TEST(WebMessages, FrameReadsBackWithItsValues) {
  runtime::StreamFrame f;
  f.sequence = 42;
  f.primitive = 3;
  f.t = 0.84;
  f.state = runtime::StreamState::held;
  f.pose.root_pos = {0.1f, -0.2f, 0.79f};
  f.pose.root_rot = pamor::Quat<float>(0.5f, 0.5f, 0.5f, 0.5f);  // w, x, y, z
  for (std::size_t i = 0; i < f.pose.q.size(); ++i) f.pose.q[i] = 0.01f * float(i) - 0.1f;
  f.valence = 0.25f;
  f.arousal = -0.5f;
  f.valence_measured = std::nanf("");  // written as null
  f.arousal_measured = 0.125f;
  const pamor::json::Value v = pamor::json::parse(web::frame_json(web::snapshot_of(f)), "frame");
  EXPECT_EQ(v.at("type").as_string(), "frame");
  EXPECT_EQ(v.at("seq").as_number(), 42);
  EXPECT_EQ(v.at("state").as_string(), "held");
  EXPECT_NEAR(v.at("root").as_array()[2].as_number(), 0.79, 1e-6);
  EXPECT_EQ(v.at("quat").as_array().size(), 4u);
  EXPECT_NEAR(v.at("quat").as_array()[3].as_number(), 0.5, 1e-7);
  ASSERT_EQ(v.at("q").as_array().size(), 29u);
  for (std::size_t i = 0; i < 29; ++i) EXPECT_NEAR(v.at("q").as_array()[i].as_number(), double(f.pose.q[i]), 1e-7);
  EXPECT_TRUE(v.at("valence_measured").is_null());
  EXPECT_EQ(v.at("arousal_measured").as_number(), 0.125);
}

TEST(WebMessages, HelloPrimitiveStatusAndErrorAreJson) {
  const pamor::json::Value h = pamor::json::parse(web::hello_json(R"({"model":"m","prompts":["wave right hand"]})", 4096, 20, 30), "hello");
  EXPECT_EQ(h.at("type").as_string(), "hello");
  ASSERT_EQ(h.at("joints").as_array().size(), 29u);
  EXPECT_EQ(h.at("joints").as_array()[0].as_string(), "left_hip_pitch_joint");
  EXPECT_EQ(h.at("limits").at("max_message_bytes").as_number(), 4096);
  EXPECT_EQ(h.at("prompts").as_array()[0].as_string(), "wave right hand");
  runtime::PrimitiveTelemetry t;
  t.primitive = 7;
  t.generation_ms = 12.5f;
  const pamor::json::Value p = pamor::json::parse(web::primitive_json(t), "primitive");
  EXPECT_EQ(p.at("generation_ms").as_number(), 12.5);
  EXPECT_EQ(p.at("deadline_ms").as_number(), 400);
  EXPECT_EQ(pamor::json::parse(web::status_json(runtime::PlayerStatus{}), "status").at("state").as_string(), "playing");
  EXPECT_EQ(pamor::json::parse(web::error_json("bad \"x\"\n"), "error").at("message").as_string(), "bad \"x\"\n");
}

}  // namespace
