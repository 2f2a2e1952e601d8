// Every state file of an interrupted run, corrupted or edited: a resume is refused (InputError)
// or continues to exactly the uninterrupted run (issue 25).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <sstream>

#include "core/errors.hpp"
#include "runs/learning_run.hpp"
#include "core/sha256.hpp"
#include "run_fixture.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

const char* kConfig = R"(layer: q
seed: 7
task: {name: noisy_quadratic, optimum: {x: 3, y: -1}, noise_sd: 1, seconds_per_trial: 2}
space:
  - {name: x, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, initial: 0, increment: 0.5, lower: -1, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 5}
trials_per_policy: 3
budget: {iterations: 6}
final_trials: 4
)";

const std::vector<std::string> kStateFiles = {"config.yaml", "checkpoint.json", "iterations.jsonl",
                                              "trials.jsonl", "timings.jsonl"};

std::vector<std::string> sorted_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  std::sort(out.begin(), out.end());
  return out;
}

class RunStateIntegrity : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    config_ = write("config.yaml", kConfig);
    learn("full", false);
    // The state a SIGKILL in iteration 3 leaves: three checkpointed iterations, the trials of
    // the fourth partly logged, a torn last line in each log.
    std::string three = kConfig;
    three.replace(three.find("iterations: 6"), 13, "iterations: 3");
    const fs::path three_config = write("three.yaml", three);
    std::ostringstream progress;
    LearnRequest request;
    request.config = three_config;
    request.out = dir_ / "killed";
    run_learning(request, progress);
    fs::remove(dir_ / "killed/result.yaml");
    fs::copy_file(dir_ / "full/config.yaml", dir_ / "killed/config.yaml",
                  fs::copy_options::overwrite_existing);
    append("killed/trials.jsonl",
           "{\"iteration\":3,\"policy\":0,\"trial\":0,\"value\":-1,\"robot_seconds\":2,"
           "\"detail\":{}}\n{\"iteration\":3,\"pol");
    append("killed/iterations.jsonl", "{\"iteration\":3,\"lea");
    append("killed/timings.jsonl", "{\"itera");
    for (const std::string& f : kStateFiles) killed_[f] = read(dir_ / "killed" / f);
  }

  void append(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::app | std::ios::binary) << text;
  }
  void learn(const std::string& out, bool resume) {
    std::ostringstream progress;
    LearnRequest request;
    request.config = config_;
    request.out = dir_ / out;
    request.resume = resume;
    run_learning(request, progress);
  }
  // Puts the killed run's files back, with `file` replaced by `text`.
  void restore(const std::string& file = "", const std::string& text = "") {
    fs::remove_all(dir_ / "r");
    fs::create_directories(dir_ / "r");
    for (const auto& [name, bytes] : killed_) write("r/" + name, name == file ? text : bytes);
  }
  enum class Outcome { refused, identical, different, failed };
  Outcome resume(std::string* message = nullptr) {
    try {
      learn("r", true);
    } catch (const InputError& e) {
      if (message) *message = e.what();
      return Outcome::refused;
    } catch (const std::exception& e) {
      if (message) *message = e.what();
      return Outcome::failed;  // exit 1: neither refused as bad input nor finished
    }
    const bool same = read(dir_ / "r/iterations.jsonl") == read(dir_ / "full/iterations.jsonl") &&
                      read(dir_ / "r/result.yaml") == read(dir_ / "full/result.yaml") &&
                      sorted_lines(read(dir_ / "r/trials.jsonl")) ==
                          sorted_lines(read(dir_ / "full/trials.jsonl"));
    return same ? Outcome::identical : Outcome::different;
  }
  nlohmann::json checkpoint() const { return nlohmann::json::parse(killed_.at("checkpoint.json")); }
  // The checkpoint with `edit` made and its digest recomputed, as a careful forger would.
  std::string redigested(const std::function<void(nlohmann::json&)>& edit) const {
    nlohmann::json j = checkpoint();
    edit(j);
    j.erase("sha256");
    j["sha256"] = sha256_hex(j.dump());
    return j.dump(1) + "\n";
  }

  fs::path config_;
  std::map<std::string, std::string> killed_;
};

TEST_F(RunStateIntegrity, TheKilledRunResumesToTheUninterruptedOne) {
  restore();
  EXPECT_EQ(resume(), Outcome::identical);
  // The one repair: torn last lines are gone, timings.jsonl holds whole lines only.
  const std::string timings = read(dir_ / "r/timings.jsonl");
  EXPECT_EQ(timings.find("{\"itera\n"), std::string::npos) << timings;
  EXPECT_NE(timings.find("{\"resumed_after_iteration\":3}\n"), std::string::npos) << timings;
  for (const std::string& line : sorted_lines(timings)) {
    EXPECT_FALSE(nlohmann::json::parse(line, nullptr, false).is_discarded()) << line;
  }
}

TEST_F(RunStateIntegrity, EverySingleBitFlipInAnyStateFileIsRefusedOrChangesNothing) {
  std::mt19937_64 rng(25);
  std::map<Outcome, int> total;
  for (const std::string& file : kStateFiles) {
    const std::string good = killed_.at(file);
    ASSERT_FALSE(good.empty()) << file;
    for (int k = 0; k < 40; ++k) {
      std::string bad = good;
      const std::size_t bit = rng() % (bad.size() * 8);
      bad[bit / 8] = static_cast<char>(bad[bit / 8] ^ (1 << (bit % 8)));
      restore(file, bad);
      std::string message;
      const Outcome o = resume(&message);
      ++total[o];
      EXPECT_TRUE(o == Outcome::refused || o == Outcome::identical)
          << file << " bit " << bit << ": " << (o == Outcome::different ? "a different run" : "")
          << message;
      // A refusal names a file of the run.
      if (o == Outcome::refused) {
        EXPECT_NE(message.find((dir_ / "r").string()), std::string::npos) << message;
      }
    }
  }
  EXPECT_GT(total[Outcome::refused], 100);
  std::cout << "200 flips: " << total[Outcome::refused] << " refused, " << total[Outcome::identical]
            << " identical\n";
}

TEST_F(RunStateIntegrity, AHandEditedCheckpointIsRefusedEvenWithItsDigestRecomputed) {
  const std::string prefix = (dir_ / "r/checkpoint.json").string() + ": key '";
  struct Edit {
    const char* what;
    std::function<void(nlohmann::json&)> edit;
    std::string message;
  };
  const std::vector<Edit> edits = {
      {"base moved", [](nlohmann::json& j) { j["learner_state"]["base"]["x"] = 2.75; },
       prefix + "learner_state': expected a state recommending the last next_base"},
      {"one more trial", [](nlohmann::json& j) { j["trials"] = j["trials"].get<int>() + 1; },
       prefix + "trials': expected 45 (from the 3 iterations of iterations.jsonl it vouches for), "
                "found 46"},
      {"robot time", [](nlohmann::json& j) { j["robot_seconds"] = 1; },
       prefix + "robot_seconds': expected 90 (from the 3 iterations"},
      {"best score", [](nlohmann::json& j) { j["best_score"] = 0; },
       prefix + "best_score': expected "},
      {"trials cut mid-line", [](nlohmann::json& j) { j["trials_bytes"] = 100; },
       (dir_ / "r/trials.jsonl").string() + ":2: expected a whole line"},
      {"a log digest",
       [](nlohmann::json& j) { j["iterations_sha256"] = sha256_hex("something else"); },
       (dir_ / "r/iterations.jsonl").string() + ": expected its first "},
  };
  for (const Edit& e : edits) {
    restore("checkpoint.json", redigested(e.edit));
    std::string message;
    EXPECT_EQ(resume(&message), Outcome::refused) << e.what;
    EXPECT_EQ(message.rfind(e.message, 0), 0u) << e.what << ": " << message;
  }
  // An edit no log can contradict (the random generator's state, one digit changed) is refused
  // by the digest.
  nlohmann::json j = checkpoint();
  std::string rng = j["learner_state"]["rng"];
  rng.back() = rng.back() == '1' ? '2' : '1';
  j["learner_state"]["rng"] = rng;
  restore("checkpoint.json", j.dump(1));
  std::string message;
  EXPECT_EQ(resume(&message), Outcome::refused);
  EXPECT_NE(message.find("the file was changed after it was written"), std::string::npos)
      << message;
}

TEST_F(RunStateIntegrity, AChangedLogPrefixIsRefusedNamingTheLog) {
  for (const char* log : {"iterations.jsonl", "trials.jsonl", "timings.jsonl"}) {
    std::string text = killed_.at(log);
    // A value changed inside the first line, the line still valid JSON.
    const std::size_t digit = text.find_first_of("123456789");
    text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
    restore(log, text);
    std::string message;
    EXPECT_EQ(resume(&message), Outcome::refused) << log;
    EXPECT_EQ(message.rfind((dir_ / "r" / log).string(), 0), 0u) << message;
  }
}

}  // namespace
}  // namespace laylearn
