// `laylearn reproduce` (docs/reproduce.md): Fidelman & Stone (2004) end to end. The plan's stack
// is learned for gaits A, B and C as one six-layer stack (run_stack: resume, freezing and the
// manifest as for `laylearn run`), then every fresh evaluation of Tables III and IV and Fig. 5
// runs and is logged, and the report gets the paper's tables beside the paper's numbers.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>

#include "eval/backend.hpp"

namespace laylearn {

class LearningObserver;

struct ReproduceRequest {
  std::filesystem::path plan;  // configs/reproduce.yaml, reproduce-quick.yaml or --plan FILE
  std::filesystem::path out;
  std::optional<std::uint64_t> seed;  // overrides the stack file's seed
  std::optional<int> robots;          // overrides the stack file's robots
  bool resume = false;
  BackendOverride backend;  // over the stack file's backend: for every layer and evaluation
};

struct ReproduceSummary {
  std::filesystem::path dir, report;  // report: DIR/report.md
};

// Bad input (the plan, its stack, a --resume that does not fit) is an InputError; those found
// in the plan and stack files are thrown before DIR is created or changed.
ReproduceSummary run_reproduction(const ReproduceRequest& request, std::ostream& progress,
                                   LearningObserver* observer = nullptr);

}  // namespace laylearn
