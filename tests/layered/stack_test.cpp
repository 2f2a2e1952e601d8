#include "layered/stack.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/sha256.hpp"
#include "run_fixture.hpp"
#include "stack_fixture.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

class Stack : public testing::TempDirTest {
 protected:
  StackSummary run(const std::string& config, const std::string& out, bool resume = false) {
    std::ostringstream progress;
    StackSummary s = run_stack(
        {.config = dir_ / config, .out = dir_ / out, .seed = {}, .robots = {}, .resume = resume},
        progress);
    progress_ = progress.str();
    return s;
  }
  std::string error_of(const std::string& experiment, const std::string& out = "out") {
    const auto file = write("bad.yaml", experiment);
    try {
      std::ostringstream progress;
      run_stack({.config = file, .out = dir_ / out, .seed = {}, .robots = {}, .resume = false},
                progress);
    } catch (const InputError& e) {
      EXPECT_FALSE(fs::exists(dir_ / out)) << "a refused experiment left a directory behind";
      return e.what();
    }
    return "";
  }
  nlohmann::json manifest(const std::string& out) {
    return nlohmann::json::parse(read(dir_ / out / "manifest.json"));
  }
  double policy_value(const fs::path& result, const std::string& name) {
    return ConfigNode::load_file(result.string()).at("policy").at(name).as_double();
  }
  std::string progress_;
};

TEST_F(Stack, TrainsBottomUpAndHandsTheFrozenLowerResultToTheUpperTask) {
  write("two.yaml", testing::two_layer_experiment());
  const StackSummary s = run("two.yaml", "out");
  ASSERT_EQ(s.layers.size(), 2u);
  const fs::path base = dir_ / "out/layers/base/result.yaml";
  const fs::path top = dir_ / "out/layers/top/result.yaml";
  // The upper layer's task was given the lower layer's result file.
  const ConfigNode top_config =
      ConfigNode::load_file((dir_ / "out/layers/top/config.yaml").string());
  EXPECT_EQ(fs::path(top_config.at("task").at("lower").as_string()), fs::absolute(base));
  // ... and learned around it: its optimum is (a + 1, b) of the base policy.
  const double a = policy_value(base, "a"), b = policy_value(base, "b");
  EXPECT_NEAR(a, 3, 1.0);
  EXPECT_NEAR(policy_value(top, "x"), a + 1, 1.0);
  EXPECT_NEAR(policy_value(top, "y"), b, 1.0);
  // Frozen: read-only, fingerprinted in the manifest, in training order.
  const nlohmann::json m = manifest("out");
  ASSERT_EQ(m["layers"].size(), 2u);
  EXPECT_EQ(m["layers"][0]["name"], "base");
  EXPECT_EQ(m["layers"][1]["uses"][0], (nlohmann::json{{"layer", "base"}, {"as", "lower"}}));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(m["layers"][i]["status"], "finished");
    const fs::path result = dir_ / "out" / m["layers"][i]["result"].get<std::string>();
    EXPECT_EQ(m["layers"][i]["result_sha256"], sha256_file(result));
    EXPECT_EQ(fs::status(result).permissions() & fs::perms::owner_write, fs::perms::none);
  }
  EXPECT_NE(progress_.find("layer 2/2 'top': task shifted_quadratic, learner policy_gradient, "
                           "lower <- layer 'base'"),
            std::string::npos)
      << progress_;
  // The resolved experiment is itself an experiment that gives the same run.
  fs::copy_file(dir_ / "out/experiment.yaml", dir_ / "resolved.yaml");
  run("resolved.yaml", "again");
  EXPECT_EQ(read(dir_ / "again/layers/top/result.yaml"), read(top));
}

TEST_F(Stack, ListsLayersTopDownAreTrainedBottomUp) {
  std::string text = testing::two_layer_experiment();
  // Move the top layer first in the file.
  const auto top_at = text.find("  - name: top");
  const std::string top = text.substr(top_at);
  text = text.substr(0, top_at);
  text.insert(text.find("  - name: base"), top);
  write("down.yaml", text);
  write("up.yaml", testing::two_layer_experiment());
  run("down.yaml", "down");
  run("up.yaml", "up");
  EXPECT_EQ(manifest("down")["layers"][0]["name"], "base");
  EXPECT_EQ(read(dir_ / "down/layers/top/result.yaml"), read(dir_ / "up/layers/top/result.yaml"));
}

TEST_F(Stack, ResumeFinishesFromBetweenLayersAndAfterAnUnrecordedResultAsAnUninterruptedRun) {
  write("two.yaml", testing::two_layer_experiment());
  run("two.yaml", "whole");
  const std::string whole_manifest = read(dir_ / "whole/manifest.json");
  const std::string whole_top = read(dir_ / "whole/layers/top/result.yaml");

  // Between layers: the base frozen, the top not begun.
  fs::copy(dir_ / "whole", dir_ / "between", fs::copy_options::recursive);
  fs::remove_all(dir_ / "between/layers/top");
  nlohmann::json m = manifest("whole");
  m["layers"][1]["status"] = "pending";
  m["layers"][1]["result_sha256"] = nullptr;
  write("between/manifest.json", m.dump(2));
  const std::string base_before = read(dir_ / "between/layers/base/iterations.jsonl");
  const StackSummary s = run("two.yaml", "between", true);
  EXPECT_FALSE(s.layers[0].learned_now);
  EXPECT_TRUE(s.layers[1].learned_now);
  EXPECT_EQ(read(dir_ / "between/layers/base/iterations.jsonl"), base_before);
  EXPECT_EQ(read(dir_ / "between/layers/top/result.yaml"), whole_top);
  EXPECT_EQ(read(dir_ / "between/manifest.json"), whole_manifest);

  // Ended after the top's result was written, before the manifest said so.
  fs::copy(dir_ / "whole", dir_ / "unrecorded", fs::copy_options::recursive);
  m = manifest("whole");
  m["layers"][1]["status"] = "running";
  m["layers"][1]["result_sha256"] = nullptr;
  write("unrecorded/manifest.json", m.dump(2));
  EXPECT_FALSE(run("two.yaml", "unrecorded", true).layers[1].learned_now);
  EXPECT_EQ(read(dir_ / "unrecorded/manifest.json"), whole_manifest);

  // A finished stack resumes to itself.
  run("two.yaml", "whole", true);
  EXPECT_EQ(read(dir_ / "whole/manifest.json"), whole_manifest);
}

TEST_F(Stack, RefusesToOverwriteAStackOrResumeOneWhoseFrozenResultOrConfigChanged) {
  write("two.yaml", testing::two_layer_experiment());
  run("two.yaml", "out");
  try {
    run("two.yaml", "out");
    ADD_FAILURE() << "an existing stack was overwritten";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("add --resume"), std::string::npos) << e.what();
  }
  const fs::path base = dir_ / "out/layers/base/result.yaml";
  fs::permissions(base, fs::perms::owner_write, fs::perm_options::add);
  std::ofstream(base, std::ios::app) << "# changed\n";
  try {
    run("two.yaml", "out", true);
    ADD_FAILURE() << "a changed frozen result was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the frozen result recorded in manifest.json"),
              std::string::npos)
        << e.what();
  }
  std::string changed = testing::two_layer_experiment();
  changed.replace(changed.find("final_trials: 20"), 16, "final_trials: 21");
  write("changed.yaml", changed);
  try {
    run("changed.yaml", "out", true);
    ADD_FAILURE() << "a changed experiment was resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("layers[0].final_trials"), std::string::npos) << e.what();
  }
}

struct BadGraph {
  const char* what;
  std::string from, to;               // the change to the good experiment
  std::vector<std::string> messages;  // parts of the message
};

TEST_F(Stack, RefusesABadGraphBeforeAnyWorkNamingTheKey) {
  const std::string good = testing::two_layer_experiment();
  const std::vector<BadGraph> cases = {
      {"unknown layer in uses",
       "uses: [base]",
       "uses: [bottom]",
       {"layers[1].uses[0]", "the name of a layer of this file {base, top}", "found 'bottom'"}},
      {"duplicate name",
       "name: top",
       "name: base",
       {"layers[1].name", "a name no other layer has", "'base' again (also layer 1)"}},
      {"a use the task cannot take",
       "  - name: base\n",
       "  - name: base\n    uses: [{layer: top, as: lower}]\n",
       {"no use: task 'noisy_quadratic' takes no lower-layer results"}},
      {"a layer using itself",
       "uses: [base]\n    task: {name: shifted_quadratic",
       "uses: [top]\n    task: {name: shifted_quadratic",
       {"layers[1].uses[0]", "the layer itself (a cycle: top uses itself)"}},
      {"unknown task",
       "name: noisy_quadratic",
       "name: noisy_cubic",
       {"layers[0].task.name", "one of the tasks {noisy_quadratic, bernoulli, shifted_quadratic"}},
      {"unknown learner",
       "learner: {name: policy_gradient",
       "learner: {name: gradient_descent",
       {"layers[0].learner.name", "gradient_descent"}},
      {"a setting given twice",
       "offset: {x: 1}",
       "lower: elsewhere.yaml, offset: {x: 1}",
       {"layers[1].task.lower", "uses: hands this setting the result of layer 'base'"}},
      {"a setting the task does not have",
       "uses: [base]",
       "uses: [{layer: base, as: gait}]",
       {"layers[1].uses[0].as", "one of {lower}"}},
      {"the upper task refuses what it is given",
       "shift: {x: a, y: b}",
       "shift: {x: a, y: c}",
       {"layers[1].task.shift.y", "a parameter of the lower policy {a, b}"}},
      {"unknown key",
       "trials_per_policy: 2\n    budget: {iterations: 8}\n    final_trials: 20\n  - name: top",
       "trials_per_policy: 2\n    budget: {iterations: 8}\n    final_trials: 20\n    seed: 3\n  - "
       "name: top",
       {"layers[0]", "seed"}},
      {"a name that is not a folder name", "name: top", "name: ../top", {"layers[1].name"}},
  };
  for (const BadGraph& c : cases) {
    std::string text = good;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.what;
    text.replace(at, c.from.size(), c.to);
    const std::string message = error_of(text);
    ASSERT_FALSE(message.empty()) << c.what << " was accepted";
    EXPECT_NE(message.find("bad.yaml"), std::string::npos) << c.what << ": " << message;
    for (const std::string& part : c.messages) {
      EXPECT_NE(message.find(part), std::string::npos) << c.what << ": " << message;
    }
  }
}

TEST_F(Stack, RefusesALowerResultTheUpperTaskCannotTakeNamingBothLayersNotATemporaryFile) {
  // Ball acquisition takes a gait; the base layer learns a quadratic's (a, b). The check builds
  // every task before any learning, on the lower layers' initial policies standing in.
  std::string text = testing::two_layer_experiment();
  const std::string from = text.substr(text.find("    task: {name: shifted_quadratic"));
  text.replace(text.find(from), from.size(),
               "    task: {name: ball_acquisition}\n"
               "    space_file: " LAYLEARN_SOURCE_DIR
               "/configs/acquisition-space.yaml\n"
               "    learner: {name: policy_gradient}\n"
               "    trials_per_policy: 12\n"
               "    budget: {trials: 24}\n");
  const std::string message = error_of(text);
  ASSERT_FALSE(message.empty()) << "a quadratic's policy was accepted as a gait";
  for (const std::string part :
       {"bad.yaml:", "layer 'top' (task ball_acquisition) cannot take the result of layer 'base'",
        "as its 'gait'", "key 'policy.a'", "found the unknown key 'a'"}) {
    EXPECT_NE(message.find(part), std::string::npos) << part << " not in: " << message;
  }
  EXPECT_EQ(message.find("laylearn-check"), std::string::npos) << message;
}

TEST_F(Stack, RefusesACycleNamingIt) {
  // Two layers of a task that takes a lower result, each using the other.
  std::string text = testing::two_layer_experiment();
  text.replace(text.find("  - name: base\n"), 15,
               "  - name: base\n    uses: [{layer: top, as: lower}]\n");
  text.replace(text.find("name: noisy_quadratic, optimum: {a: 3, b: -2}"), 45,
               "name: shifted_quadratic, shift: {a: x}");
  const std::string message = error_of(text);
  EXPECT_NE(message.find("layers[0].uses"), std::string::npos) << message;
  EXPECT_NE(message.find("a cycle: base uses top uses base"), std::string::npos) << message;
}

TEST(Sha256, MatchesTheStandardTestVectors) {
  // FIPS 180-2 appendix B examples.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

}  // namespace
}  // namespace laylearn
