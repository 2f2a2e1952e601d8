#include "report/replay.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "../layered/run_fixture.hpp"
#include "core/errors.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

// Three acquisition trials written by hand in the trace format (helper brief): a capture in the
// open, a failed capture (the ball slips off), a capture near the +y wall.
const fs::path kTrace = fs::path(LAYLEARN_SOURCE_DIR) / "tests/report/data/acquisition-trace.jsonl";

std::string embedded_json(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"trace-data\">";
  const auto a = page.find(open);
  const auto b = page.find("</script>", a);
  if (a == std::string::npos || b == std::string::npos) return "";
  return page.substr(a + open.size(), b - a - open.size());
}

class Replay : public testing::TempDirTest {};

TEST_F(Replay, ThePageIsSelfContainedWithTheTrialsAsValidJson) {
  const fs::path out = dir_ / "replay.html";
  EXPECT_EQ(write_replay({kTrace}, std::nullopt, out, "gait A"), 3u);
  const std::string page = read(out);
  // No network: no URL of any scheme, no external script, style or image.
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_FALSE(std::regex_search(page, std::regex(R"((src|href)\s*=)")));
  EXPECT_EQ(page.find("@import"), std::string::npos);
  const auto data = nlohmann::json::parse(embedded_json(page));
  ASSERT_EQ(data["trials"].size(), 3u);
  EXPECT_EQ(data["title"], "gait A");
  EXPECT_EQ(data["field"]["length_mm"], 4400);
  EXPECT_EQ(data["field"]["camera_hfov_deg"], 56.9);
  // Every frame of the file is in the page, with its events.
  std::size_t frames = 0, successes = 0, failures = 0;
  const auto events = data["events"].get<std::vector<std::string>>();
  const unsigned success_bit = 1u << 2, failure_bit = 1u << 3;
  ASSERT_EQ(events[2], "success");
  ASSERT_EQ(events[3], "failure");
  const int ev = 13;
  ASSERT_EQ(data["columns"][ev], "events");
  for (const auto& t : data["trials"]) {
    for (const auto& f : t["frames"]) {
      ++frames;
      successes += (f[ev].get<unsigned>() & success_bit) ? 1 : 0;
      failures += (f[ev].get<unsigned>() & failure_bit) ? 1 : 0;
    }
  }
  EXPECT_EQ(frames, 393u);
  EXPECT_EQ(successes, 2u);
  EXPECT_EQ(failures, 1u);
  EXPECT_EQ(data["trials"][1]["trial"], 1);
  // The first frame as written: robot (-600, 250) heading 10, head pan -60.
  const auto& first = data["trials"][0]["frames"][0];
  EXPECT_EQ(first[1], -600);
  EXPECT_EQ(first[2], 250);
  EXPECT_EQ(first[3], 10);
  EXPECT_EQ(first[7], -60);
}

TEST_F(Replay, KeepsTheChosenTrialsAndRefusesOnesNotInTheTraces) {
  const fs::path out = dir_ / "one.html";
  EXPECT_EQ(write_replay({kTrace}, std::vector<long>{1, 2}, out, "t"), 2u);
  const auto data = nlohmann::json::parse(embedded_json(read(out)));
  EXPECT_EQ(data["trials"][0]["trial"], 1);
  try {
    write_replay({kTrace}, std::vector<long>{7}, dir_ / "x.html", "t");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 trials, numbered 0 to 2"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.html"));
  EXPECT_EQ(parse_trial_list("0,2,5-7"), (std::vector<long>{0, 2, 5, 6, 7}));
  EXPECT_THROW(parse_trial_list("1,,x"), InputError);
  EXPECT_THROW(parse_trial_list("5-3"), InputError);
}

TEST_F(Replay, TextCannotEndTheDataBlockEarly) {
  const std::string page = replay_page(replay_data({}, "</script><script>alert(1)</script>"));
  EXPECT_EQ(nlohmann::json::parse(embedded_json(page))["title"],
            "</script><script>alert(1)</script>");
}

TEST_F(Replay, ABadFrameIsRefusedNamingTheLineAndKey) {
  std::string text = read(kTrace);
  const auto second = text.find('\n') + 1;
  std::string line2 = text.substr(second, text.find('\n', second) - second);
  line2.replace(line2.find("\"state\":\"search\""), 16, "\"state\":\"dance\"");
  write("bad.jsonl", text.substr(0, second) + line2 + "\n");
  try {
    read_traces({dir_ / "bad.jsonl"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:2: key 'state'"), std::string::npos)
        << e.what();
  }
  write("bad2.jsonl", "{\"t\": 0, \"trial\": 0}\n");
  try {
    read_traces({dir_ / "bad2.jsonl"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'robot'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace laylearn
