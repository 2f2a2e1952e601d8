// `laylearn compare`: several learners on one layer, the same trial budget and seeds for each,
// through the shared bookkeeping (run_learning), measured on the same fresh trials
// (docs/comparison.md).
#pragma once

#include <filesystem>
#include <ostream>

#include "compare/comparison_plan.hpp"

namespace laylearn {

class LearningObserver;

struct ComparisonFiles {
  std::filesystem::path json, markdown, svg;
};

// Runs (or, with request.resume, continues) the comparison of `request` in request.out:
//   comparison-plan.yaml               what is compared (--resume must match it)
//   runs/<learner>/seed-<k>/           one run directory each (docs/run-directory.md)
//   measures/<learner>/seed-<k>.json   each finished run's curve and final score
//   measures/initial-policy/seed-<k>.json
//   comparison.json, comparison.md, comparison.svg, plot/ (gnuplot script and data)
// Bad input is an InputError and a missing gnuplot a std::runtime_error, both before out is
// created or changed. Progress (learner, seed, iteration) goes to `progress`.
// An observer checks every run's config first and is told about every run's iterations.
ComparisonFiles run_comparison(const CompareRequest& request, std::ostream& progress,
                               LearningObserver* observer = nullptr);

}  // namespace laylearn
