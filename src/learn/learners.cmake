# The learners beside the policy gradient (issue 7): library laylearn_learners.
add_library(laylearn_learners
  ${CMAKE_CURRENT_LIST_DIR}/learner_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/learner_state.cpp
  ${CMAKE_CURRENT_LIST_DIR}/random_search.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hill_climb.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nelder_mead.cpp
  ${CMAKE_CURRENT_LIST_DIR}/genetic.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmaes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gaussian_process.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bayes_opt.cpp)
target_link_libraries(laylearn_learners
  PUBLIC laylearn_core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE laylearn_warnings)
