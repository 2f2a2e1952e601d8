#include "core/policy_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace laylearn {
namespace {

const ParameterSpace kSpace({{"slowdown_dist", "mm", 200, 10, 0, 1000},
                             {"slowdown_factor", "", 0.8, 0.05, 0, 1},
                             {"odd name", "deg", 0, 1, -1e300, 1e300}});

class PolicyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("laylearn-policy-file-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text) {
    const auto p = dir_ / "p.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string error_of(const std::string& text) {
    try {
      read_policy_file(write(text), kSpace);
    } catch (const InputError& e) {
      return std::string(e.what()).substr((dir_ / "p.yaml").string().size());
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(PolicyFile, WritesNumbersThatReadBackExactly) {
  const Policy p = Eigen::Vector3d(0.1 + 0.2, 1.0 / 3.0, -1.2345678901234567e-250);
  const auto path = dir_ / "result.yaml";
  write_policy_file(path, kSpace, p,
                    {{"task", std::string("ball \"acquisition\"")},
                     {"score", 0.77},
                     {"trials", std::int64_t{768}}});
  EXPECT_EQ(read_policy_file(path.string(), kSpace), p);
  const std::string text = format_policy_file(kSpace, p,
                                              {{"task", std::string("ball \"acquisition\"")},
                                               {"score", 0.77},
                                               {"trials", std::int64_t{768}}});
  EXPECT_EQ(text,
            "policy:\n"
            "  slowdown_dist: 0.30000000000000004\n"
            "  slowdown_factor: 0.3333333333333333\n"
            "  \"odd name\": -1.2345678901234568e-250\n"
            "task: \"ball \\\"acquisition\\\"\"\n"
            "score: 0.77\n"
            "trials: 768\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "result.yaml.tmp"));
}

TEST_F(PolicyFile, RefusesPoliciesThatDoNotFitTheSpace) {
  EXPECT_EQ(error_of("score: 1\n"),
            ":1: key 'policy': expected a value, found nothing (the key is missing)");
  EXPECT_EQ(error_of("policy: 3\n"),
            ":1: key 'policy': expected a map of keys to values, found '3'");
  EXPECT_EQ(error_of("policy: {slowdown_dist: 190, slowdown_factor: 1}\n"),
            ":1: key 'policy.odd name': expected a value, found nothing (the key is missing)");
  EXPECT_EQ(error_of("policy: {slowdown_dist: 190, slowdown_factor: 1.5, odd name: 0}\n"),
            ":1: key 'policy.slowdown_factor': expected a number within [0, 1], found '1.5'");
  EXPECT_EQ(error_of("policy: {slowdown_dist: 190, slowdown_factor: 1, odd name: 0, speed: 3}\n"),
            ":1: key 'policy.speed': expected one of the keys {slowdown_dist, slowdown_factor, odd "
            "name}, found "
            "the unknown key 'speed'");
  EXPECT_EQ(error_of("policy: {slowdown_dist: fast, slowdown_factor: 1, odd name: 0}\n"),
            ":1: key 'policy.slowdown_dist': expected a number, found 'fast'");
  EXPECT_EQ(error_of("policy:\n  slowdown_dist: 1\n  slowdown_factor: .inf\n  odd name: 0\n"),
            ":3: key 'policy.slowdown_factor': expected a finite number, found '.inf'");
  EXPECT_EQ(error_of(""), ": expected a YAML document, found nothing");
  EXPECT_EQ(error_of("- 1\n"), ":1: expected a map of keys to values, found a list");
}

TEST_F(PolicyFile, TheDocumentedExampleReads) {
  std::ifstream doc(std::string(LAYLEARN_SOURCE_DIR) + "/docs/policy-file.md");
  std::string text((std::istreambuf_iterator<char>(doc)), {});
  const auto start = text.find("```yaml\n") + 8;
  const ParameterSpace acquisition({{"slowdown_dist", "mm", 200, 10, 50, 500},
                                    {"slowdown_factor", "", 0.8, 0.05, 0, 1},
                                    {"capture_angle", "deg", 15, 5, 0, 90},
                                    {"capture_dist", "mm", 110, 10, 50, 300},
                                    {"turn_cutoff", "deg", 90, 10, 0, 180}});
  const Policy p =
      read_policy_file(write(text.substr(start, text.find("```", start) - start)), acquisition);
  EXPECT_EQ(p, (Eigen::Matrix<double, 5, 1>() << 193, 1, 32, 155, 80).finished());
}

TEST_F(PolicyFile, AtomicWriteReplacesTheWholeFile) {
  const auto path = dir_ / "f.txt";
  write_file_atomically(path, "first version, longer\n");
  write_file_atomically(path, "second\n");
  std::ifstream in(path);
  std::string all((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(all, "second\n");
  EXPECT_THROW(write_file_atomically(dir_ / "no/such/dir/f.txt", "x"), std::system_error);
}

}  // namespace
}  // namespace laylearn
