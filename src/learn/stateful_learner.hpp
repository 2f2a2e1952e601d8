// What every learner's state() and restore() share, written once: the header that ties a state
// to one learner, its settings and its space (learn/learner_state.hpp), and restore() as a
// transaction (a refused state leaves the learner as it was).
//
//   class MyLearner final : public StatefulLearner<MyLearner> {
//     ...
//    private:
//     friend class StatefulLearner<MyLearner>;
//     const ParameterSpace& state_space() const;       // the space the state belongs to
//     nlohmann::json state_fields() const;             // the learner's own fields, an object
//     void restore_fields(const nlohmann::json& s);    // reads them back; may throw
//   };
//
// state() is the header with the fields beside it (one object; the fields must not be named
// learner, settings or space). restore() checks the header, then calls restore_fields on the whole
// state; if that throws, the learner is put back as it was (a copy is taken first: the learner
// must be copyable) and the error is a std::invalid_argument (others are turned into one). A
// learner whose older states had no header may say
// `static constexpr bool kHeaderlessStatesAccepted = true;`: a state without the header's
// "learner" key then skips the check.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "learn/learner.hpp"
#include "learn/learner_state.hpp"

namespace laylearn {

template <class Derived>
class StatefulLearner : public Learner {
 public:
  nlohmann::json state() const final {
    nlohmann::json s = state_header(name(), settings(), self().state_space());
    const nlohmann::json fields = self().state_fields();
    for (const auto& [key, value] : fields.items()) {
      if (s.contains(key)) throw std::logic_error(name() + " state: a field named " + key);
      s[key] = value;
    }
    return s;
  }

  void restore(const nlohmann::json& s) final {
    if (!(headerless_accepted() && s.is_object() && !s.contains("learner")))
      check_state_header(s, name(), settings(), self().state_space());
    Derived& me = static_cast<Derived&>(*this);
    const Derived backup = me;
    try {
      me.restore_fields(s);
    } catch (const std::invalid_argument&) {
      me = backup;
      throw;
    } catch (const std::exception& e) {  // a JSON type error, a policy that does not fit, ...
      me = backup;
      throw std::invalid_argument(name() + " state: " + e.what());
    } catch (...) {
      me = backup;
      throw;
    }
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
  static constexpr bool headerless_accepted() {
    if constexpr (requires { Derived::kHeaderlessStatesAccepted; })
      return Derived::kHeaderlessStatesAccepted;
    else
      return false;
  }
};

}  // namespace laylearn
