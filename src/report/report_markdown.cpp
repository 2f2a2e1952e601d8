#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/format.hpp"
#include "report/report.hpp"

namespace laylearn {
namespace {

std::string num(double v, int digits = 4) { return fmt_sig(v, digits); }

std::string interval_text(const std::optional<Interval>& i) {
  if (!i) return "-";
  return "[" + num(i->lo) + ", " + num(i->hi) + "]";
}

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  std::ostringstream o;
  o << num(seconds, 6) << " s (" << s / 3600 << " h " << std::setw(2) << std::setfill('0')
    << (s % 3600) / 60 << " min)";
  return o.str();
}

std::string method_text(const Interval& i) {
  return i.method == "wilson" ? "Wilson 95% interval" : "95% t-interval";
}

void layer_section(std::ostringstream& md, const LayerReport& l, std::size_t k,
                   const std::string& plot, const std::string& replay) {
  const std::string name = markdown_text(l.name);
  md << "## Layer " << k << ": " << name << "\n\n";
  if (l.task.empty()) {
    md << "Status: " << markdown_text(l.status) << " (not begun).\n\n";
    return;
  }
  md << "- task: " << markdown_code(l.task) << "; learner: " << markdown_code(l.learner)
     << "; status: " << markdown_text(l.status) << "\n";
  md << "- uses: "
     << (l.uses.empty() ? std::string("nothing (a bottom layer)")
                        : markdown_text(join(l.uses, ", ")))
     << "\n";
  if (!l.reopened.empty() && !l.held.empty()) {
    md << "- a refinement: learned only lower parameters, " << markdown_text(join(l.reopened, ", "))
       << ", in this task with the task's own parameters held at " << markdown_code(l.held)
       << " (the refined lower result and the held policy are in its parts/ folder in a "
          "stack)\n";
  } else if (!l.reopened.empty()) {
    md << "- re-opened from below, learned with its own parameters: "
       << markdown_text(join(l.reopened, ", "))
       << " (the refined lower result and the layer's own part are in its parts/ folder in a "
          "stack)\n";
  }
  if (!l.concurrent.empty()) {
    md << "- concurrent: each candidate's lower policy also scored in that layer's own task ("
       << markdown_text(join(l.concurrent, "; "))
       << "); the score is the layer's own plus the weight times the lower task's\n";
  }
  for (const LayerReport::Refined& f : l.refined) {
    md << "- layer " << markdown_text(f.layer) << " as this layer refined it: **"
       << num(f.score) << "** (" << markdown_text(f.score_unit) << ") over " << f.trials
       << " trials of its final evaluation, against " << num(f.score_of_the_original)
       << " for its own result\n";
  }
  if (l.final_score) {
    md << "- final score: **" << num(l.final_score->value) << "** (" << markdown_text(l.score_unit)
       << ") over "
       << l.final_score->trials << " fresh trials of the learned policy";
    if (l.final_score->ci95) {
      md << ", " << method_text(*l.final_score->ci95) << " " << interval_text(l.final_score->ci95);
    }
    md << "\n";
  }
  md << "- iterations: " << l.iterations << "; trials: " << l.trials
     << (l.final_score ? " (final evaluation included)" : " (so far)")
     << "; robot time: " << duration(l.robot_seconds) << "\n\n";
  md << "| parameter | unit | initial | learned |\n|---|---|---|---|\n";
  for (const PolicyRow& p : l.policy) {
    md << "| " << markdown_text(p.name) << " | " << markdown_text(p.unit) << " | "
       << num(p.initial, 6) << " | "
       << (p.final_value ? num(*p.final_value, 6) : std::string("-")) << " |\n";
  }
  md << "\n";
  if (!plot.empty()) md << "![learning curve of " << name << "](" << plot << ")\n\n";
  if (!replay.empty()) md << "Trial replay: [" << replay << "](" << replay << ")\n\n";
  md << "Learning curve (the score of each iteration's base policy; \"batch mean\" where the base "
        "itself was not evaluated)"
     << (l.binary ? ", Wilson 95% intervals over the trials behind each point"
                  : ", 95% t-intervals over the trials behind each point")
     << ":\n\n| iteration | score | source | trials | 95% interval |\n|---|---|---|---|---|\n";
  for (const CurvePoint& c : l.curve) {
    md << "| " << c.iteration + 1 << " | " << num(c.score) << " | " << c.source << " | " << c.trials
       << " | " << interval_text(c.ci95) << " |\n";
  }
  md << "\n";
  if (!l.outcomes.empty()) {
    md << "Trial outcomes (the yes/no flags of the trial records, trials.jsonl):\n\n"
          "| outcome | learning trials | final evaluation |\n|---|---|---|\n";
    const auto count = [](long hits, long n) {
      return n > 0 ? std::to_string(hits) + " of " + std::to_string(n) : std::string("-");
    };
    for (const OutcomeCount& o : l.outcomes) {
      md << "| " << markdown_text(o.name) << " | " << count(o.learning, o.learning_trials) << " | "
         << count(o.final_count, o.final_trials) << " |\n";
    }
    md << "\n";
  }
}

}  // namespace

std::string report_markdown(const RunReport& run, const std::vector<std::string>& plots,
                            const std::vector<std::string>& replays) {
  std::ostringstream md;
  md << "# Report: " << markdown_text(run.dir.filename().string()) << "\n\n";
  md << (run.kind == "stack" ? "A stack of " + std::to_string(run.layers.size()) +
                                   " layers, trained bottom-up (experiment.yaml, manifest.json)"
                             : std::string("One learning run (config.yaml)"))
     << "; run seed " << (run.seed ? std::to_string(*run.seed) : std::string("?")) << ".\n\n";
  md << "| layer | task | learner | status | final score | 95% interval | trials | robot time (s) "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (const LayerReport& l : run.layers) {
    md << "| " << markdown_text(l.name) << " | " << markdown_text(l.task) << " | "
       << markdown_text(l.learner) << " | " << markdown_text(l.status) << " | "
       << (l.final_score ? num(l.final_score->value) : std::string("-")) << " | "
       << (l.final_score ? interval_text(l.final_score->ci95) : std::string("-")) << " | "
       << l.trials << " | " << num(l.robot_seconds, 6) << " |\n";
  }
  md << "\n";
  for (std::size_t k = 0; k < run.layers.size(); ++k) {
    layer_section(md, run.layers[k], k + 1, k < plots.size() ? plots[k] : "",
                  k < replays.size() ? replays[k] : "");
  }
  return md.str();
}

}  // namespace laylearn
