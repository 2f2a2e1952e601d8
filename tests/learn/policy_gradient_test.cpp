#include "learn/policy_gradient.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace laylearn {
namespace {

// Two dimensions, base (10, 20), eps (1, 2), eta 2: the hand-worked examples of
// docs/policy-gradient.md.
ParameterSpace two_dims(double upper0 = 100) {
  return ParameterSpace({{"a", "mm", 10, 1, 0, upper0}, {"b", "deg", 20, 2, 0, 100}});
}

Signs signs(int a, int b) { return (Signs(2) << a, b).finished(); }

// Four perturbations with A = (3, 4) (so |A| = 5) and the base, scored `base_score`:
//   a: S+ = {7, 1} avg 4, S- = {0, 2} avg 1;  b: S+ = {7, 2} avg 4.5, S- = {0, 1} avg 0.5.
std::vector<Signs> example_signs() {
  return {signs(0, 0), signs(1, 1), signs(-1, -1), signs(1, -1), signs(-1, 1)};
}
std::vector<double> example_scores(double base_score) { return {base_score, 7, 0, 1, 2}; }

Policy next_base(const std::vector<Signs>& s, const std::vector<double>& scores,
                 PolicyGradientSettings settings = {}, double upper0 = 100) {
  const ParameterSpace space = two_dims(upper0);
  return policy_gradient_step(space, space.initial(), policy_gradient_adjustment(s, scores),
                              settings);
}

TEST(PolicyGradient, StepsEtaIncrementsAlongTheNormalisedAdjustment) {
  const auto a = policy_gradient_adjustment(example_signs(), example_scores(3));
  EXPECT_EQ(a, Eigen::Vector2d(3, 4));
  // theta + eta * eps .* A/|A| = (10 + 2*1*0.6, 20 + 2*2*0.8)
  const Policy next = next_base(example_signs(), example_scores(3));
  EXPECT_DOUBLE_EQ(next[0], 11.2);
  EXPECT_DOUBLE_EQ(next[1], 23.2);
}

TEST(PolicyGradient, UnitConventionStepsEtaInParameterUnits) {
  PolicyGradientSettings s;
  s.step_convention = StepConvention::unit;
  const Policy next = next_base(example_signs(), example_scores(3), s);
  EXPECT_DOUBLE_EQ(next[0], 11.2);  // 10 + 2*0.6
  EXPECT_DOUBLE_EQ(next[1], 21.6);  // 20 + 2*0.8
}

TEST(PolicyGradient, BaseBetterThanBothNeighboursEverywhereLeavesTheBaseUnchanged) {
  // avg(S0) = 5 beats 4 and 1 in a, 4.5 and 0.5 in b: A = 0.
  EXPECT_EQ(policy_gradient_adjustment(example_signs(), example_scores(5)), Eigen::Vector2d(0, 0));
  EXPECT_EQ(next_base(example_signs(), example_scores(5)), Eigen::Vector2d(10, 20));
}

TEST(PolicyGradient, BaseBetterInOneDimensionOnlyStepsAlongTheOther) {
  // 4.2 beats a's 4 and 1 (A_a = 0) but not b's 4.5 (A_b = 4): the whole step goes to b.
  EXPECT_EQ(policy_gradient_adjustment(example_signs(), example_scores(4.2)),
            Eigen::Vector2d(0, 4));
  EXPECT_EQ(next_base(example_signs(), example_scores(4.2)), Eigen::Vector2d(10, 24));
}

TEST(PolicyGradient, AZeroNeedsS0StrictlyGreaterThanBoth) {
  // avg(S0) = 4 equals avg(S+_a) = 4: not greater, so A_a = avg(S+) - avg(S-) = 3.
  EXPECT_EQ(policy_gradient_adjustment(example_signs(), example_scores(4)), Eigen::Vector2d(3, 4));
}

TEST(PolicyGradient, AnEmptySPlusOrSMinusGivesNoEvidence) {
  // Nobody drew a = +1: A_a = 0. b: S+ = {5}, S- = {3}, S0 = {1}: A_b = 2.
  const std::vector<Signs> s = {signs(0, 0), signs(-1, 1), signs(-1, -1)};
  const std::vector<double> scores = {1, 5, 3};
  EXPECT_EQ(policy_gradient_adjustment(s, scores), Eigen::Vector2d(0, 2));
  EXPECT_EQ(next_base(s, scores), Eigen::Vector2d(10, 24));
}

TEST(PolicyGradient, AnEmptyS0NeverHoldsTheBaseBack) {
  // include_base false (Kohl & Stone): the four perturbations alone, nobody at 0.
  const std::vector<Signs> s = {signs(1, 1), signs(-1, -1), signs(1, -1), signs(-1, 1)};
  const std::vector<double> scores = {7, 0, 1, 2};
  EXPECT_EQ(policy_gradient_adjustment(s, scores), Eigen::Vector2d(3, 4));
  const Policy next = next_base(s, scores);
  EXPECT_DOUBLE_EQ(next[0], 11.2);
  EXPECT_DOUBLE_EQ(next[1], 23.2);
}

TEST(PolicyGradient, TheNextBaseIsClampedToTheBounds) {
  // a's upper bound is 11: 11.2 becomes 11, b is unaffected.
  const Policy next = next_base(example_signs(), example_scores(3), {}, 11);
  EXPECT_EQ(next[0], 11);
  EXPECT_DOUBLE_EQ(next[1], 23.2);
}

TEST(PolicyGradient, AskMakesTheBaseAndPerturbationsOfOneIncrement) {
  PolicyGradientSettings s;
  s.policies_per_iteration = 8;
  PolicyGradient pg(two_dims(), s, Seed(5));
  const auto batch = pg.ask();
  ASSERT_EQ(batch.size(), 8u);
  EXPECT_EQ(batch[0].values, Eigen::Vector2d(10, 20));
  EXPECT_EQ(batch[0].annotations["signs"], (nlohmann::json{{"a", 0}, {"b", 0}}));
  for (const auto& c : batch) {
    const int sa = c.annotations["signs"]["a"], sb = c.annotations["signs"]["b"];
    EXPECT_EQ(c.values, Eigen::Vector2d(10 + sa * 1.0, 20 + sb * 2.0));
  }
}

TEST(PolicyGradient, PerturbationSignsAreUniformAndIndependent) {
  PolicyGradientSettings s;
  s.policies_per_iteration = 10;
  s.include_base = false;
  PolicyGradient pg(two_dims(), s, Seed(11));
  int joint[3][3] = {};
  int n = 0;
  for (int it = 0; it < 900; ++it) {
    for (const auto& c : pg.ask()) {
      joint[int(c.annotations["signs"]["a"]) + 1][int(c.annotations["signs"]["b"]) + 1]++;
      ++n;
    }
  }
  // Each of the 9 sign pairs has probability 1/9: 1000 expected, sd about 31.
  for (auto& row : joint)
    for (int count : row) EXPECT_NEAR(count, n / 9.0, 130);
}

TEST(PolicyGradient, EvaluatedValuesAreClampedButGroupedByTheSignDrawn) {
  // The base sits on a's upper bound: a drawn +1 is evaluated at the bound itself.
  const ParameterSpace space({{"a", "", 10, 1, 0, 10}, {"b", "", 20, 2, 0, 100}});
  PolicyGradientSettings s;
  s.policies_per_iteration = 12;
  PolicyGradient pg(space, s, Seed(3));
  const auto batch = pg.ask();
  std::vector<Evaluated> told;
  std::vector<Signs> drawn;
  std::vector<double> scores;
  int plus = 0;
  for (const auto& c : batch) {
    const int sa = c.annotations["signs"]["a"], sb = c.annotations["signs"]["b"];
    EXPECT_EQ(c.values[0], sa == 1 ? 10 : 10 + sa);
    plus += sa == 1;
    // Scored as if raising a helped: a tell that grouped by value would put these in S0.
    const double score = sa == 1 ? 1.0 : 0.0;
    told.push_back({c, score});
    drawn.push_back(signs(sa, sb));
    scores.push_back(score);
  }
  ASSERT_GT(plus, 0);
  pg.tell(told);
  const Policy expected =
      policy_gradient_step(space, space.initial(), policy_gradient_adjustment(drawn, scores), s);
  EXPECT_EQ(pg.recommend(), expected);
  EXPECT_EQ(pg.recommend()[0], 10);  // pushed up, clamped to the bound
}

TEST(PolicyGradient, WithoutTheBaseEveryPolicyIsRandom) {
  PolicyGradientSettings s;
  s.policies_per_iteration = 3;
  s.include_base = false;
  PolicyGradient pg(two_dims(), s, Seed(1));
  int first_is_base = 0;
  for (int it = 0; it < 30; ++it) {
    const auto batch = pg.ask();
    ASSERT_EQ(batch.size(), 3u);
    first_is_base += batch[0].values == Eigen::Vector2d(10, 20);
  }
  EXPECT_LT(first_is_base, 10);  // 1/9 expected, not always
}

TEST(PolicyGradient, StateRestoresBaseAndRandomStreamExactly) {
  PolicyGradientSettings s;
  PolicyGradient a(two_dims(), s, Seed(21));
  for (int it = 0; it < 4; ++it) {
    auto batch = a.ask();
    std::vector<Evaluated> told;
    for (std::size_t p = 0; p < batch.size(); ++p)
      told.push_back({batch[p], batch[p].values[0] - 0.1 * p});
    a.tell(told);
  }
  PolicyGradient b(two_dims(), s, Seed(999));
  b.restore(a.state());
  EXPECT_EQ(b.recommend(), a.recommend());
  EXPECT_EQ(b.state(), a.state());
  const auto ba = a.ask(), bb = b.ask();
  ASSERT_EQ(ba.size(), bb.size());
  for (std::size_t p = 0; p < ba.size(); ++p) EXPECT_EQ(ba[p].values, bb[p].values);
  // Between ask and tell the pending batch is part of the state too.
  PolicyGradient c(two_dims(), s, Seed(7));
  c.restore(a.state());
  std::vector<Evaluated> told;
  for (std::size_t p = 0; p < ba.size(); ++p) told.push_back({ba[p], double(p % 3)});
  a.tell(told);
  c.tell(told);
  EXPECT_EQ(c.recommend(), a.recommend());
}

TEST(PolicyGradient, RestoreRefusesAStateThatDoesNotFit) {
  PolicyGradient pg(two_dims(), {}, Seed(1));
  const nlohmann::json good = pg.state();
  nlohmann::json bad = good;
  bad["rng"] = "garbage";
  EXPECT_THROW(pg.restore(bad), std::invalid_argument);
  bad = good;
  bad["base"] = {{"a", 10}};
  EXPECT_THROW(pg.restore(bad), std::invalid_argument);
  bad = good;
  bad["pending"] = {{1, 2}};
  EXPECT_THROW(pg.restore(bad), std::invalid_argument);
  EXPECT_THROW(pg.restore(nlohmann::json::array()), std::invalid_argument);
  EXPECT_EQ(pg.state(), good);  // a refused state changes nothing
}

TEST(PolicyGradient, ItsStateNamesTheLearnerSettingsAndSpaceAndRestoreChecksThem) {
  PolicyGradientSettings s;
  PolicyGradient pg(two_dims(), s, Seed(3));
  pg.tell([&] {
    std::vector<Evaluated> told;
    for (const Candidate& c : pg.ask()) told.push_back({c, c.values[0]});
    return told;
  }());
  const nlohmann::json state = pg.state();
  EXPECT_EQ(state.at("learner"), "policy_gradient");
  EXPECT_EQ(state.at("settings"), pg.settings());
  EXPECT_TRUE(state.contains("space") && state.contains("base") && state.contains("rng"));
  // Other settings, another learner's name: refused, and nothing changes.
  PolicyGradientSettings other = s;
  other.step_size = 3;
  PolicyGradient b(two_dims(), other, Seed(3));
  const nlohmann::json before = b.state();
  EXPECT_THROW(b.restore(state), std::invalid_argument);
  EXPECT_EQ(b.state(), before);
  nlohmann::json renamed = state;
  renamed["learner"] = "hill_climb";
  EXPECT_THROW(pg.restore(renamed), std::invalid_argument);
  // A checkpoint written before states had the header (its three fields alone) still restores.
  nlohmann::json legacy = {{"base", state["base"]}, {"rng", state["rng"]}, {"pending", state["pending"]}};
  PolicyGradient c(two_dims(), s, Seed(99));
  c.restore(legacy);
  EXPECT_EQ(c.state(), state);
}

TEST(PolicyGradient, TellChecksTheBatch) {
  PolicyGradient pg(two_dims(), {}, Seed(1));
  EXPECT_THROW(pg.tell({}), std::logic_error);
  auto batch = pg.ask();
  std::vector<Evaluated> told = {{batch[0], 1.0}};
  EXPECT_THROW(pg.tell(told), std::invalid_argument);
}

}  // namespace
}  // namespace laylearn
