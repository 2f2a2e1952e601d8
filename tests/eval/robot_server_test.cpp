#include "eval/robot_server.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

using nlohmann::json;

const ParameterSpace kSpace{{{"x", "", 0, 1, -5, 5}, {"y", "", 0, 1, -5, 5}}};

std::string request(std::uint64_t id, const std::string& task_yaml, int trials) {
  EvaluateRequest r{id, make_remote_task(ConfigNode::parse(task_yaml, "t"), kSpace, "/tmp"),
                    json{{"x", 1.0}, {"y", 0.5}}, Seed(99), trials};
  return to_line(r);
}

TEST(RobotServer, RunsARequestWithTheTaskRegistryOneLinePerTrialThenDone) {
  const std::string task = "{name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 1}";
  RobotServer server(&make_task, task_names(), "sim");
  std::stringstream in(request(5, task, 3) + "\n\n" + request(6, task, 1) + "\n");
  std::vector<std::string> out;
  serve_robot_stream(server, in, [&](const std::string& l) { out.push_back(l); });
  ASSERT_EQ(out.size(), 1u + 4 + 2) << out.back();
  EXPECT_EQ(parse_hello(out[0]).robot, "sim");
  EXPECT_EQ(parse_hello(out[0]).tasks, task_names());
  // The same outcomes as the task's own worker gives in this process.
  const auto t = make_task(ConfigNode::parse(task, "t"), kSpace, "/tmp");
  Policy p(2);
  p << 1.0, 0.5;
  const auto expected = t->make_worker()->evaluate(p, 3, Seed(99), {});
  for (int k = 0; k < 3; ++k) {
    const RobotReply r = parse_reply(out[static_cast<std::size_t>(1 + k)]);
    EXPECT_EQ(r.kind, RobotReply::Kind::trial);
    EXPECT_EQ(r.id, 5u);
    EXPECT_EQ(r.trial, k);
    EXPECT_EQ(r.outcome, expected[static_cast<std::size_t>(k)]);
  }
  EXPECT_EQ(parse_reply(out[4]).kind, RobotReply::Kind::done);
  EXPECT_EQ(parse_reply(out[5]).id, 6u);
  EXPECT_EQ(parse_reply(out[5]).outcome, expected[0]);
}

TEST(RobotServer, BadRequestsGetAnErrorLineAndTheServerGoesOn) {
  RobotServer server(&make_task, task_names(), "sim");
  std::vector<std::string> out;
  const auto emit = [&](const std::string& l) { out.push_back(l); };
  server.handle("{oops", emit);
  server.handle(request(8, "{name: juggling}", 1), emit);
  server.handle(request(9, "{name: bernoulli, optimum: {x: 0, y: 0}, p_max: 2}", 1), emit);
  ASSERT_EQ(out.size(), 3u);
  const RobotReply a = parse_reply(out[0]), b = parse_reply(out[1]), c = parse_reply(out[2]);
  EXPECT_EQ(a.kind, RobotReply::Kind::error);
  EXPECT_EQ(a.message, "not JSON");
  EXPECT_EQ(b.id, 8u);
  EXPECT_NE(b.message.find("request.task:1: key 'name': expected one of the tasks {"),
            std::string::npos)
      << b.message;
  EXPECT_NE(c.message.find("key 'p_max'"), std::string::npos) << c.message;
}

}  // namespace
}  // namespace laylearn
