// What every learner must do, whatever its method: stay within the bounds, be a pure function
// of its seed, save and restore everything, resume exactly, refuse what is not its own.
#include <gtest/gtest.h>

#include "benchmarks.hpp"
#include "core/errors.hpp"
#include "learn/bayes_opt.hpp"
#include "learn/cmaes.hpp"
#include "learn/genetic.hpp"
#include "learn/hill_climb.hpp"
#include "learn/nelder_mead.hpp"
#include "learn/random_search.hpp"

namespace laylearn {
namespace {

using testing::Driver;
using testing::Factory;

struct Kind {
  std::string name;
  Factory factory;
  std::string yaml;      // settings kept small so the tests stay fast
  bool uses_randomness;  // Nelder-Mead draws nothing: its runs do not depend on the seed
  std::string bad_yaml;  // a setting out of range
};

std::ostream& operator<<(std::ostream& os, const Kind& k) { return os << k.name; }

const Kind kKinds[] = {
    {"random_search", make_random_search,
     "{name: random_search, policies_per_iteration: 5, reevaluate_best: true}", true,
     "{name: random_search, policies_per_iteration: 0}"},
    {"hill_climb", make_hill_climb, "{name: hill_climb, policies_per_iteration: 5}", true,
     "{name: hill_climb, step: -1}"},
    {"nelder_mead", make_nelder_mead, "{name: nelder_mead}", false,
     "{name: nelder_mead, contraction: 1.5}"},
    {"genetic", make_genetic, "{name: genetic, policies_per_iteration: 6, crossover: blend}", true,
     "{name: genetic, crossover: single_point}"},
    {"cmaes", make_cmaes, "{name: cmaes}", true, "{name: cmaes, sigma0: 0}"},
    {"bayes_opt", make_bayes_opt, "{name: bayes_opt, policies_per_iteration: 3, candidates: 60}",
     true, "{name: bayes_opt, acquisition: pi}"},
};

class EveryLearner : public ::testing::TestWithParam<Kind> {
 protected:
  // Three dimensions; the optimum of the first lies beyond its upper bound so learners press on it.
  ParameterSpace space_ = ParameterSpace(
      {{"a", "mm", 5, 1, 0, 8}, {"b", "deg", 0, 2, -10, 10}, {"c", "", 0.5, 0.05, 0, 1}});
  Policy optimum_ = (Policy(3) << 10, 4, 0.7).finished();
  testing::Objective objective() const {
    return testing::NoisySphere{optimum_, space_.increments(), 0.5}.objective();
  }
  std::unique_ptr<Learner> make(Seed seed) const {
    return testing::make(GetParam().factory, GetParam().yaml, space_, seed);
  }
};

bool same_asks(const std::vector<Candidate>& a, const std::vector<Candidate>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].values != b[k].values) return false;  // exact, not approximate
  }
  return true;
}

TEST_P(EveryLearner, AsksOnlyPoliciesWithinTheBounds) {
  auto l = make(Seed(1));
  Driver d(objective(), Seed(2));
  for (int it = 0; it < 25; ++it) {
    for (const auto& c : d.step(*l, space_)) ASSERT_TRUE(space_.contains(c.values));
    ASSERT_TRUE(space_.contains(l->recommend()));
  }
}

TEST_P(EveryLearner, IsAPureFunctionOfItsSeed) {
  auto a = make(Seed(11)), b = make(Seed(11)), c = make(Seed(12));
  Driver da(objective(), Seed(3)), db(objective(), Seed(3)), dc(objective(), Seed(3));
  bool differs = false;
  for (int it = 0; it < 8; ++it) {
    const auto qa = da.step(*a, space_), qb = db.step(*b, space_), qc = dc.step(*c, space_);
    ASSERT_TRUE(same_asks(qa, qb)) << "iteration " << it;
    differs = differs || !same_asks(qa, qc);
  }
  EXPECT_EQ(a->recommend(), b->recommend());
  EXPECT_EQ(differs, GetParam().uses_randomness);
}

TEST_P(EveryLearner, StateRoundTripsThroughJsonText) {
  auto a = make(Seed(5));
  Driver d(objective(), Seed(6));
  for (int it = 0; it < 6; ++it) d.step(*a, space_);
  a->ask();  // a batch in flight is part of the state too
  const std::string text = a->state().dump();
  auto b = make(Seed(999));
  b->restore(nlohmann::json::parse(text));
  EXPECT_EQ(b->state().dump(), text);
  EXPECT_EQ(b->recommend(), a->recommend());
  EXPECT_EQ(b->settings(), a->settings());
}

TEST_P(EveryLearner, ResumedRunContinuesExactlyAsTheUninterruptedOne) {
  const int k = 5, m = 7;
  auto whole = make(Seed(21));
  Driver dw(objective(), Seed(22));
  std::vector<std::vector<Candidate>> expected;
  for (int it = 0; it < k + m; ++it) {
    auto asked = dw.step(*whole, space_);
    if (it >= k) expected.push_back(asked);
  }

  auto first = make(Seed(21));
  Driver d1(objective(), Seed(22));
  for (int it = 0; it < k; ++it) d1.step(*first, space_);
  const std::string checkpoint = first->state().dump();
  first.reset();

  auto resumed = make(Seed(21));
  resumed->restore(nlohmann::json::parse(checkpoint));
  Driver d2(objective(), Seed(22));
  d2.set_evaluations(d1.evaluations());
  for (int it = 0; it < m; ++it) {
    ASSERT_TRUE(same_asks(d2.step(*resumed, space_), expected[static_cast<std::size_t>(it)]))
        << "iteration " << k + it;
  }
  EXPECT_EQ(resumed->recommend(), whole->recommend());
  EXPECT_EQ(resumed->state().dump(), whole->state().dump());
}

TEST_P(EveryLearner, ResumesWithABatchInFlight) {
  auto whole = make(Seed(31));
  Driver dw(objective(), Seed(32));
  for (int it = 0; it < 4; ++it) dw.step(*whole, space_);
  const auto asked = whole->ask();
  auto resumed = make(Seed(31));
  resumed->restore(whole->state());
  std::vector<Evaluated> told;
  for (std::size_t i = 0; i < asked.size(); ++i)
    told.push_back({asked[i], -static_cast<double>(i)});
  whole->tell(told);
  resumed->tell(told);
  EXPECT_TRUE(same_asks(whole->ask(), resumed->ask()));
  EXPECT_EQ(whole->recommend(), resumed->recommend());
}

TEST_P(EveryLearner, RefusesStateOfAnotherLearnerSpaceOrSettings) {
  auto a = make(Seed(1));
  const nlohmann::json s = a->state();
  for (const Kind& other : kKinds) {
    if (other.name == GetParam().name) continue;
    auto o = testing::make(other.factory, other.yaml, space_, Seed(1));
    EXPECT_THROW(a->restore(o->state()), std::invalid_argument) << other.name;
  }
  const ParameterSpace wider(
      {{"a", "mm", 5, 1, 0, 9}, {"b", "deg", 0, 2, -10, 10}, {"c", "", 0.5, 0.05, 0, 1}});
  auto w = testing::make(GetParam().factory, GetParam().yaml, wider, Seed(1));
  EXPECT_THROW(w->restore(s), std::invalid_argument);
  nlohmann::json changed = s;
  changed["settings"]["extra"] = 1;
  EXPECT_THROW(a->restore(changed), std::invalid_argument);
  nlohmann::json broken = s;
  broken.erase(broken.begin());  // drop the alphabetically first field
  EXPECT_THROW(a->restore(broken), std::invalid_argument);
  EXPECT_THROW(a->restore(nlohmann::json::array()), std::invalid_argument);
  // A refused state leaves the learner as it was.
  EXPECT_EQ(a->state(), s);
}

TEST_P(EveryLearner, RefusesUnknownKeysAndBadValues) {
  EXPECT_THROW(testing::make(GetParam().factory, "{name: x, step_sise: 2}", space_, Seed(1)),
               InputError);
  EXPECT_THROW(testing::make(GetParam().factory, GetParam().bad_yaml, space_, Seed(1)), InputError);
  EXPECT_THROW(testing::make(GetParam().factory, "[1, 2]", space_, Seed(1)), InputError);
}

TEST_P(EveryLearner, RefusesABatchOfTheWrongSizeOrANonFiniteScore) {
  auto l = make(Seed(1));
  EXPECT_THROW(l->tell({}), std::invalid_argument);
  auto asked = l->ask();
  std::vector<Evaluated> told;
  for (const auto& c : asked) told.push_back({c, 1.0});
  told.pop_back();
  EXPECT_THROW(l->tell(told), std::invalid_argument);
  told.push_back({asked.back(), std::nan("")});
  EXPECT_THROW(l->tell(told), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Learners, EveryLearner, ::testing::ValuesIn(kKinds),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace laylearn
