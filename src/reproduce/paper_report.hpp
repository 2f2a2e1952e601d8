// The paper's numbers measured by `laylearn reproduce`, beside the paper's own (facts section 4):
// the "gaits" and "cross_gait" keys of report.json, Tables III and IV, the gait speeds and Fig. 5
// for report.md, and the Fig. 5 plot.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "report/plot.hpp"
#include "report/report.hpp"
#include "reproduce/evaluations.hpp"
#include "reproduce/plan.hpp"

namespace laylearn {

// `lines` are the evaluations' log lines, in plan order (one per planned evaluation).
// `fig5_svg` is the plot's path relative to DIR ("" when it could not be made).
ReportExtras paper_report(const ReproducePlan& plan, const EvaluationPlan& evaluations,
                          const std::vector<nlohmann::ordered_json>& lines,
                          const StackResults& results, const std::string& fig5_svg);

// Fig. 5 for gait A: each iteration's base policy (Wilson 95% bars), the initial and best policy
// as the mean of their repeated evaluations (t 95% bars), and the paper's two end points.
Plot fig5_plot(const ReproducePlan& plan, const EvaluationPlan& evaluations,
               const std::vector<nlohmann::ordered_json>& lines);

}  // namespace laylearn
