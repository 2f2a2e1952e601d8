#include "learn/registry.hpp"

#include <mutex>
#include <stdexcept>
#include <utility>

#include "core/format.hpp"
#include "learn/bayes_opt.hpp"
#include "learn/cmaes.hpp"
#include "learn/genetic.hpp"
#include "learn/hill_climb.hpp"
#include "learn/nelder_mead.hpp"
#include "learn/policy_gradient.hpp"
#include "learn/random_search.hpp"

namespace laylearn {
namespace {

// The shipped learners, then any registered by the program (register_learner).
struct Table {
  std::mutex mutex;
  std::vector<std::pair<std::string, LearnerFactory>> entries;
};

// A new shipped learner is one line here.
Table& table() {
  static Table t{{},
                 {
                     {"policy_gradient", &make_policy_gradient},
                     {"hill_climb", &make_hill_climb},
                     {"nelder_mead", &make_nelder_mead},
                     {"genetic", &make_genetic},
                     {"cmaes", &make_cmaes},
                     {"bayes_opt", &make_bayes_opt},
                     {"random_search", &make_random_search},
                 }};
  return t;
}

}  // namespace

std::vector<std::string> learner_names() {
  Table& t = table();
  std::lock_guard lock(t.mutex);
  std::vector<std::string> out;
  for (const auto& [name, factory] : t.entries) out.push_back(name);
  return out;
}

void register_learner(const std::string& name, LearnerFactory factory) {
  if (name.empty()) throw std::invalid_argument("register_learner: an empty learner name");
  if (!factory) {
    throw std::invalid_argument("register_learner: learner '" + name + "' has no factory");
  }
  Table& t = table();
  std::lock_guard lock(t.mutex);
  for (const auto& [key, f] : t.entries) {
    if (key == name) {
      throw std::invalid_argument("register_learner: learner '" + name + "' exists");
    }
  }
  t.entries.emplace_back(name, std::move(factory));
}

std::unique_ptr<Learner> make_learner(const ConfigNode& learner_node, const ParameterSpace& space,
                                      Seed seed) {
  learner_node.expect_map();
  const ConfigNode name = learner_node.at("name");
  const std::string n = name.as_string();
  LearnerFactory factory;
  {
    Table& t = table();
    std::lock_guard lock(t.mutex);
    for (const auto& [key, f] : t.entries) {
      if (key == n) factory = f;
    }
  }
  if (factory) return factory(learner_node, space, seed);
  name.fail("one of the learners {" + join(learner_names(), ", ") + "}");
}

std::unique_ptr<Learner> make_policy_gradient(const ConfigNode& node, const ParameterSpace& space,
                                              Seed seed) {
  node.check_keys(
      {"name", "policies_per_iteration", "step_size", "include_base", "step_convention"});
  PolicyGradientSettings s;
  s.include_base = node.get_bool("include_base", s.include_base);
  const std::int64_t minimum = s.include_base ? 3 : 2;
  const std::int64_t t = node.get_int("policies_per_iteration", s.policies_per_iteration);
  if (t < minimum || t > 100000) {
    node.at("policies_per_iteration")
        .fail(s.include_base
                  ? "a whole number from 3 to 100000 (the base and at least two perturbations)"
                  : "a whole number from 2 to 100000");
  }
  s.policies_per_iteration = static_cast<int>(t);
  s.step_size = node.get_double("step_size", s.step_size);
  if (!(s.step_size > 0)) node.at("step_size").fail("a number > 0");
  if (auto c = node.get("step_convention")) {
    try {
      s.step_convention = step_convention_from_string(c->as_string());
    } catch (const std::invalid_argument&) {
      c->fail("per_increment or unit");
    }
  }
  return std::make_unique<PolicyGradient>(space, s, seed);
}

}  // namespace laylearn
