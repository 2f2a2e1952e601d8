add_library(laylearn_eval evaluator.cpp)
target_link_libraries(laylearn_eval PUBLIC laylearn_core Threads::Threads PRIVATE laylearn_warnings)
