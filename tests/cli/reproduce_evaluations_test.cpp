// The evaluation plan of `laylearn reproduce` without robots: which evaluations, shared where
// identical, seeded from the run seed and labels only, and a log that must fit the plan.
#include <gtest/gtest.h>

#include <fstream>

#include "../layered/run_fixture.hpp"
#include "core/errors.hpp"
#include "reproduce/evaluations.hpp"
#include "robot/gait_file.hpp"
#include "tasks/ball_acquisition.hpp"

namespace laylearn {
namespace {

StackResults results() {
  StackResults r;
  r.gait_space = gait_space();
  r.acquisition_space = acquisition_space();
  Policy learned = r.acquisition_space.initial();
  learned[0] += 10;  // slowdown_dist
  for (const std::string& g : kReproduceGaits) {
    r.gait[g] = r.gait_space.initial();
    r.best[g] = learned;
  }
  r.best["C"][1] = 1.0;  // slowdown_factor
  Policy middle = r.acquisition_space.initial();
  middle[2] += 5;
  r.curve_a.recommendations = {r.acquisition_space.initial(), middle, learned};
  r.curve_a.points = {{0, 0, 0, 0}, {1, 96, 2000, 0}, {2, 192, 4100, 0}};
  return r;
}

TEST(ReproduceEvaluations, IdenticalEvaluationsArePlannedOnceAndServeEveryRole) {
  const EvaluationSizes sizes;  // the paper's: curve and repeats both of 100 trials
  const EvaluationPlan plan = plan_evaluations(sizes, results());
  // Fig. 5's first and last points are the initial and best policy's first evaluation.
  EXPECT_EQ(plan.roles.at("curve/A/0"), plan.roles.at("initial/A/r0"));
  EXPECT_EQ(plan.roles.at("curve/A/2"), plan.roles.at("best/A/r0"));
  EXPECT_NE(plan.roles.at("curve/A/1"), plan.roles.at("initial/A/r0"));
  // Gait B's best is gait A's best: Table IV's cross evaluation is B's native one.
  EXPECT_EQ(plan.roles.at("cross/A/B"), plan.roles.at("best/B/r0"));
  EXPECT_NE(plan.roles.at("cross/A/C"), plan.roles.at("best/C/r0"));
  // A speed evaluation is named by its gait: four, though the gaits are equal here.
  EXPECT_NE(plan.roles.at("speed/A"), plan.roles.at("speed/initial"));
  // 4 speeds + 5 + 5 initial/best on A + 1 curve + B: 2 + C: 3 + the traces.
  EXPECT_EQ(plan.evaluations.size(), 4u + 10u + 1u + 2u + 3u + 1u);
  EXPECT_EQ(plan.at("traces/A").kind, EvaluationKind::trace);
  ASSERT_EQ(plan.curve.size(), 3u);
  EXPECT_EQ(plan.curve[2].learning_trials, 192);
  EXPECT_EQ(plan.at("initial/A/r3").trial_set, 3);
  EXPECT_EQ(plan.at("best/C/r0").trials, 100);
}

TEST(ReproduceEvaluations, TrialsAreSeededFromTheRunSeedAndLabelsOnly) {
  const EvaluationPlan plan = plan_evaluations(EvaluationSizes{}, results());
  const auto jobs = evaluation_jobs(plan.at("best/A/r2"), 7);
  ASSERT_EQ(jobs.size(), 9u);  // 8 jobs of 12 and one of 4
  EXPECT_EQ(jobs[0].trials, 12);
  EXPECT_EQ(jobs[8].trials, 4);
  const Seed set2 = Seed(7).child("reproduce").child("trials").child(2);
  EXPECT_EQ(jobs[5].seed, set2.child(5));
  // Every policy on a set sees the same trials; the speed traversals come 3 to a job.
  EXPECT_EQ(evaluation_jobs(plan.at("initial/A/r2"), 7)[5].seed, set2.child(5));
  const auto speed = evaluation_jobs(plan.at("speed/initial"), 7);
  ASSERT_EQ(speed.size(), 10u);
  EXPECT_EQ(speed[9].seed, Seed(7).child("reproduce").child("speed").child(9));
  // Never a learning seed: those start Seed(S).child(layer name).
  EXPECT_NE(jobs[0].seed, Seed(7).child("acquisition_A").child(0).child(0));
}

class ReproduceLog : public testing::TempDirTest {};

TEST_F(ReproduceLog, KeepsThePlansFinishedLinesCutsATornOneAndRefusesAnother) {
  const EvaluationPlan plan = plan_evaluations(EvaluationSizes{}, results());
  const auto file = dir_ / "evaluations.jsonl";
  nlohmann::ordered_json line = plan.evaluations[0].spec();
  line["speed_mm_s"] = 200;
  std::ofstream(file, std::ios::binary) << line.dump() << "\n{\"id\":\"to";
  {
    const EvaluationLog log(file, plan);
    EXPECT_EQ(log.done(), 1u);
  }
  EXPECT_EQ(read(file), line.dump() + "\n");
  nlohmann::ordered_json wrong = plan.evaluations[1].spec();
  wrong["trials"] = 99;
  std::ofstream(file, std::ios::binary | std::ios::app) << wrong.dump() << "\n";
  try {
    const EvaluationLog log(file, plan);
    FAIL() << "accepted a line the plan does not hold";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "trials");
    EXPECT_NE(std::string(e.what()).find(":2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace laylearn
