// The model folder changed on disk while a Player runs from it (docs/reliability.md): the weights
// are read whole at load (no memory map), so a running player is not affected by files rewritten,
// truncated or removed under it: its frames stay those of a player whose folder was left alone.
// Loading the changed folder again is refused with a clear error (its digests no longer match).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pamor/runtime/player.hpp"
#include "test_util.hpp"

namespace {

using namespace pamor;
using Player = runtime::Player<model::SmallPreset>;
namespace fs = std::filesystem;

Player::Options options() {
  Player::Options o;
  o.rate_hz = 20.0;
  o.lead_s = 0.35;
  o.prompt = "wave right hand";
  o.seed = 3;
  return o;
}

// Steps at the model's rate, waiting for a primitive still being made (see test_player.cpp).
const runtime::StreamFrame& step_paced(Player& p) {
  const runtime::StreamFrame& f = p.step();
  const auto t0 = std::chrono::steady_clock::now();
  while (f.state == runtime::StreamState::playing && p.generating() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  return f;
}

TEST(ModelChangedOnDisk, ARunningPlayerIsUnaffectedAndAReloadIsRefused) {
  test::TempDir dir;
  const std::string copy = dir.file("model");
  fs::copy(PAMOR_SHIPPED_MODEL, copy, fs::copy_options::recursive);
  auto changed = Player::load(copy, options());
  auto untouched = Player::load(PAMOR_SHIPPED_MODEL, options());
  changed->start();
  untouched->start();
  for (int i = 0; i < 40; ++i) step_paced(*changed), step_paced(*untouched);
  // Under the running player: every weights file overwritten with garbage of another length, one
  // removed, the manifest truncated.
  std::size_t rewritten = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(copy)) {
    if (e.path().extension() != ".safetensors") continue;
    std::ofstream(e.path(), std::ios::binary | std::ios::trunc) << std::string(1000, '\x5a');
    ++rewritten;
  }
  ASSERT_GE(rewritten, 3u);
  fs::remove(copy + "/mvae.safetensors");
  fs::resize_file(copy + "/manifest.json", 10);
  for (int i = 0; i < 120; ++i) {
    const runtime::StreamFrame& a = step_paced(*changed);
    const runtime::StreamFrame& b = step_paced(*untouched);
    ASSERT_EQ(a.sequence, b.sequence);
    ASSERT_EQ(a.pose.q, b.pose.q) << "frame " << a.sequence;
    ASSERT_EQ(a.pose.root_pos, b.pose.root_pos) << "frame " << a.sequence;
  }
  EXPECT_EQ(changed->status().deadline_misses, 0u);
  EXPECT_EQ(changed->non_finite_frames(), 0u);
  try {
    Player::load(copy, options());
    ADD_FAILURE() << "the damaged folder loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.json"), std::string::npos) << e.what();
  }
}

}  // namespace
