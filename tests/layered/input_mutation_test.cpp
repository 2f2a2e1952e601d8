// A bounded random-mutation test of the readers that take input from outside (docs/reliability.md,
// "Keep it tested"): the learn-config reader, the experiment reader, the policy-file reader and
// the robot-protocol line parser, fed thousands of mutations (bit flips, cut and repeated spans,
// YAML and JSON punctuation dropped in) of the files in tests/layered/data/mutation-corpus/ and of
// protocol lines. Each input must be read or refused with the reader's own error (InputError,
// ProtocolError); any other exception fails the test, and a crash or undefined behaviour fails
// it under the sanitizer preset. Fixed seeds: the same inputs every run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/policy_file.hpp"
#include "eval/robot_protocol.hpp"
#include "layered/experiment.hpp"
#include "runs/learn_config.hpp"
#include "run_fixture.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = fs::path(LAYLEARN_SOURCE_DIR) / "tests/layered/data/mutation-corpus";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string mutate(std::string s, std::mt19937_64& rng) {
  static const std::vector<std::string> pieces = {
      ":", "-", "- ", "{", "}", "[", "]", "'", "\"", "\n", "\t", "&a ", "*a", "!!str ", "!!int ",
      "#", std::string(1, '\0'), "\xff", "\xc3", "1e999", "-1", "nan", ".inf", "null", "~", ",",
      "? ", "|", ">", "---\n", "%YAML 1.2\n", "\\u0000", "0x10", "99999999999999999999"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 5) {
      case 0:
        s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        break;
      case 1:
        s.erase(at, 1 + rng() % 16);
        break;
      case 2:
        s.insert(at, pieces[rng() % pieces.size()]);
        break;
      case 3: {
        const std::size_t n = 1 + rng() % 24;
        s.insert(at, s.substr(at, n));
        break;
      }
      default:
        s.insert(at, 1, static_cast<char>(rng() % 256));
    }
  }
  return s;
}

// Runs `read` on `mutations` mutations of `seed`; every failure that is not the reader's own
// error is reported with the input that caused it.
template <class Expected>
void mutate_and_read(const std::string& seed, int mutations, std::uint64_t rng_seed,
                     const std::function<void(const std::string&)>& read) {
  std::mt19937_64 rng(rng_seed);
  int refused = 0;
  for (int k = 0; k < mutations; ++k) {
    const std::string input = mutate(seed, rng);
    try {
      read(input);
    } catch (const Expected&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutation " << k << ": " << typeid(e).name() << ": " << e.what()
                    << "\ninput:\n" << input;
      return;
    }
  }
  // The mutations are not all harmless, or the test would prove little.
  EXPECT_GT(refused, mutations / 10);
}

class InputMutation : public testing::TempDirTest {};

TEST_F(InputMutation, LearnConfigsAndExperimentsAreReadOrRefusedWithAnInputError) {
  const fs::path file = dir_ / "c.yaml";
  const auto as_config = [&](const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
    read_learn_config(file);
  };
  const auto as_experiment = [&](const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
    read_experiment(file);
  };
  mutate_and_read<InputError>(slurp(kCorpus / "quadratic.yaml"), 1500, 1, as_config);
  mutate_and_read<InputError>(slurp(kCorpus / "bernoulli.yaml"), 1500, 2, as_config);
  mutate_and_read<InputError>(slurp(kCorpus / "layered-quadratic.yaml"), 1500, 3, as_experiment);
}

TEST_F(InputMutation, PolicyFilesAreReadOrRefusedWithAnInputError) {
  const ParameterSpace space = read_learn_config(kCorpus / "quadratic.yaml").space;
  const fs::path file = dir_ / "p.yaml";
  mutate_and_read<InputError>(slurp(kCorpus / "policy.yaml"), 3000, 4, [&](const std::string& t) {
    std::ofstream(file, std::ios::binary) << t;
    read_policy_file(file.string(), space);
  });
}

TEST_F(InputMutation, RobotRepliesAreParsedOrRefusedWithAProtocolError) {
  RobotReply trial;
  trial.kind = RobotReply::Kind::trial;
  trial.id = 7;
  trial.trial = 2;
  trial.outcome.value = 1;
  trial.outcome.robot_seconds = 12.5;
  RobotReply done;
  done.kind = RobotReply::Kind::done;
  done.id = 7;
  RobotReply error;
  error.kind = RobotReply::Kind::error;
  error.id = 7;
  error.message = "the ball left the field";
  std::uint64_t s = 5;
  for (const RobotReply& r : {trial, done, error}) {
    mutate_and_read<ProtocolError>(to_line(r), 3000, s++,
                                   [](const std::string& line) { parse_reply(line); });
  }
}

}  // namespace
}  // namespace laylearn
