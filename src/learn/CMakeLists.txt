add_library(laylearn_learn
  registry.cpp
  # the learners, each behind the ask/tell interface of learner.hpp
  policy_gradient.cpp
  random_search.cpp
  hill_climb.cpp
  nelder_mead.cpp
  genetic.cpp
  cmaes.cpp
  gaussian_process.cpp
  bayes_opt.cpp
  # what the learners share: settings reading, state serialisation
  learner_settings.cpp
  learner_state.cpp)
target_link_libraries(laylearn_learn PUBLIC laylearn_core PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
