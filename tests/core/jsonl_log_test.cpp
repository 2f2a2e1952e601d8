#include "core/jsonl_log.hpp"

#include <gtest/gtest.h>

#include "../layered/run_fixture.hpp"

namespace laylearn {
namespace {

class Jsonl : public testing::TempDirTest {};

TEST_F(Jsonl, TheLogKeepsTheDigestOfItsBytesAcrossReopening) {
  const auto file = dir_ / "log.jsonl";
  {
    JsonlLog log(file);
    EXPECT_EQ(log.sha256(), sha256_hex(""));
    log.append("{\"a\":1}");
    log.append("{\"b\":2}");
    EXPECT_EQ(log.size(), 16u);
    EXPECT_EQ(log.sha256(), sha256_file(file));
  }
  JsonlLog again(file);  // an existing log is read once for its digest
  EXPECT_EQ(again.size(), 16u);
  EXPECT_EQ(again.sha256(), sha256_hex("{\"a\":1}\n{\"b\":2}\n"));
  again.append(std::string(100000, 'x'));
  EXPECT_EQ(again.sha256(), sha256_file(file));
}

TEST_F(Jsonl, OnlyATornLastLineIsCut) {
  EXPECT_EQ(whole_lines_length(""), 0u);
  EXPECT_EQ(whole_lines_length("{}\n{\"a"), 3u);
  EXPECT_EQ(whole_lines_length("{}\n{}\n"), 6u);
  EXPECT_EQ(whole_lines_length("{\"a"), 0u);
  EXPECT_EQ(cut_torn_last_line(dir_ / "missing.jsonl"), 0u);
  const std::string whole = "{\"a\":1}\n{\"b\":2}\n";
  write("whole.jsonl", whole);
  EXPECT_EQ(cut_torn_last_line(dir_ / "whole.jsonl"), 0u);
  EXPECT_EQ(read(dir_ / "whole.jsonl"), whole);
  write("torn.jsonl", whole + "{\"c\":");
  EXPECT_EQ(cut_torn_last_line(dir_ / "torn.jsonl"), 5u);
  EXPECT_EQ(read(dir_ / "torn.jsonl"), whole);
  // A torn line longer than the first look back, and a file that is nothing but one.
  write("long.jsonl", whole + std::string(50000, 'y'));
  EXPECT_EQ(cut_torn_last_line(dir_ / "long.jsonl"), 50000u);
  EXPECT_EQ(read(dir_ / "long.jsonl"), whole);
  write("only.jsonl", std::string(9000, 'z'));
  EXPECT_EQ(cut_torn_last_line(dir_ / "only.jsonl"), 9000u);
  EXPECT_EQ(read(dir_ / "only.jsonl"), "");
}

// The one reading rule: whole lines are objects, a torn last line is never data.
TEST(JsonlReading, ReadsWholeLinesSkipsATornLastOneAndNamesABadLine) {
  std::vector<std::pair<int, std::int64_t>> seen;
  const auto each = [&](nlohmann::json&& j, std::int64_t n) {
    seen.emplace_back(j.at("a").get<int>(), n);
  };
  for_each_jsonl_object<nlohmann::json>("{\"a\":1}\n{\"a\":2}\n{\"a\":", "f.jsonl", "a record",
                                        each);
  EXPECT_EQ(seen, (std::vector<std::pair<int, std::int64_t>>{{1, 1}, {2, 2}}));
  seen.clear();
  for_each_jsonl_object<nlohmann::json>("", "f.jsonl", "a record", each);
  for_each_jsonl_object<nlohmann::json>("{\"a\":3", "f.jsonl", "a record", each);
  EXPECT_TRUE(seen.empty());
  try {
    for_each_jsonl_object<nlohmann::json>("{\"a\":1}\n[1]\n", "f.jsonl", "a record", each);
    ADD_FAILURE() << "a line that is not an object was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.jsonl:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a record"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace laylearn
