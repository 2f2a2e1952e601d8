#include "report/live_page.hpp"

#include <sstream>

#include "core/duration.hpp"
#include "core/format.hpp"
#include "report/inline_svg.hpp"
#include "report/replay.hpp"
#include "report/report.hpp"

namespace laylearn {
namespace {

std::string iterations_text(const LiveProgress& p) {
  return std::to_string(p.iterations) +
         (p.iterations_budget ? "/" + std::to_string(*p.iterations_budget) : "");
}

std::string trials_text(const LiveProgress& p) {
  std::string s = std::to_string(p.trials);
  if (p.trials_planned) {
    s += "/" + std::to_string(*p.trials_planned) + " (+" + std::to_string(p.final_trials) +
         " final)";
  }
  return s;
}

const char* kStyle = R"(
  body { margin: 0; font: 14px/1.4 sans-serif; background: #f4f4f2; color: #222; }
  header { padding: 8px 14px; background: #33402f; color: #fff; }
  header h1 { font-size: 17px; margin: 0; display: inline; }
  #state { margin-left: 14px; padding: 1px 8px; border-radius: 3px; }
  #state.running { background: #2f6f9f; } #state.finished { background: #2e7d32; }
  #state.stopped { background: #b3261e; }
  #refresh { float: right; opacity: 0.9; }
  main { padding: 10px 14px; }
  .note { color: #555; margin: 4px 0 10px; }
  .box { background: #fff; border: 1px solid #ccc; border-radius: 4px; padding: 8px 10px;
         margin-bottom: 12px; }
  .box h2 { font-size: 15px; margin: 0 0 8px; }
  table { border-collapse: collapse; }
  td, th { padding: 2px 10px 2px 0; text-align: left; vertical-align: top; }
  th { color: #555; font-weight: normal; border-bottom: 1px solid #ddd; }
  td.n { text-align: right; font-variant-numeric: tabular-nums; }
  #warnings { border-color: #d9a400; background: #fff8e1; }
  #warnings li { white-space: pre-wrap; font-family: monospace; }
  .cols { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
  .pending { color: #888; } .status-finished { color: #2e7d32; } .status-running { color: #2f6f9f; }
  iframe { width: 100%; height: 640px; border: 1px solid #ccc; border-radius: 4px; }
)";

void summary_table(std::ostringstream& o, const LivePage& page) {
  o << "<div class=\"box\"><h2>Where the run is</h2><table id=\"summary\"><tr><th>run</th>"
       "<th>status</th><th>iteration</th><th>trials (planned)</th><th>robot time</th>"
       "<th>elapsed</th><th>ETA</th><th>best score</th></tr>";
  for (std::size_t k = 0; k < page.sections.size(); ++k) {
    const LiveSection& s = page.sections[k];
    o << "<tr><td><a href=\"#run-" << k << "\">" << html_escape(s.title) << "</a></td><td class=\"status-"
      << html_escape(s.status) << "\">" << html_escape(s.status) << "</td>";
    if (s.progress) {
      const LiveProgress& p = *s.progress;
      o << "<td class=\"n\">" << iterations_text(p) << "</td><td class=\"n\">" << trials_text(p)
        << "</td><td class=\"n\">" << fmt_fixed(p.robot_seconds, 1) << " s</td><td class=\"n\">"
        << duration_text(p.elapsed_seconds) << "</td><td class=\"n\">"
        << (s.status == "finished" ? std::string("done")
                                   : p.eta_seconds ? duration_text(*p.eta_seconds)
                                                   : std::string("-"))
        << "</td><td class=\"n\">" << (p.best_score ? fmt_sig(*p.best_score, 4) : std::string("-"))
        << "</td>";
    } else {
      o << "<td colspan=\"6\" class=\"pending\">"
        << (s.status == "finished" ? "finished before this process started" : "not begun")
        << "</td>";
    }
    o << "</tr>";
  }
  o << "</table></div>";
}

void section_box(std::ostringstream& o, const LiveSection& s, std::size_t k) {
  o << "<div class=\"box run\" id=\"run-" << k << "\"><h2>" << html_escape(s.title) << " <span class=\"status-"
    << html_escape(s.status) << "\">(" << html_escape(s.status) << ")</span></h2>";
  if (s.layer && !s.layer->task.empty()) {
    o << "<p class=\"note\">task " << html_escape(s.layer->task) << ", learner "
      << html_escape(s.layer->learner) << "</p>";
  }
  o << "<div class=\"cols\"><div>";
  if (s.layer) {
    Plot plot = layer_curve_plot(*s.layer);
    plot.width = 640;
    plot.height = 340;
    o << inline_svg_plot(plot);
  } else {
    o << "<p class=\"pending\">no iteration yet</p>";
  }
  o << "</div>";
  if (!s.base.empty()) {
    o << "<div><table class=\"policy\"><tr><th>parameter</th><th>unit</th><th>initial</th><th>"
      << (s.status == "finished" ? "learned" : "current base") << "</th></tr>";
    for (const LiveParameter& p : s.base) {
      o << "<tr><td>" << html_escape(p.name) << "</td><td>" << html_escape(p.unit)
        << "</td><td class=\"n\">" << fmt_sig(p.initial, 4) << "</td><td class=\"n\">"
        << fmt_sig(p.base, 4) << "</td></tr>";
    }
    o << "</table></div>";
  }
  o << "</div>";
  if (s.trace) {
    const LiveTrace& t = *s.trace;
    o << "<h3>Latest traced trial</h3><p class=\"note\">One trial of the base policy after "
         "iteration "
      << t.after_iteration << " on a seed of its own (value " << fmt_sig(t.value, 4) << ", "
      << fmt_fixed(t.robot_seconds, 1)
      << " s of robot time); never logged, never told to the learner. " << t.traced
      << " traced so far, " << fmt_fixed(t.traced_robot_seconds, 1)
      << " s of robot time apart from the run's.</p>";
    o << "<iframe title=\"replay\" srcdoc=\"" << html_escape(replay_page(t.replay))
      << "\"></iframe>";
  } else if (!s.trace_note.empty()) {
    o << "<p class=\"note\">" << html_escape(s.trace_note) << "</p>";
  }
  o << "</div>";
}

}  // namespace

std::string live_page_html(const LivePage& page) {
  const bool running = page.state == LivePage::State::running;
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  if (running) {
    // Without script the page still reloads; with it, the reader can pause the reloads (say,
    // to watch the replay to its end).
    o << "<noscript><meta http-equiv=\"refresh\" content=\"" << page.refresh_seconds
      << "\"></noscript>\n";
  }
  o << "<title>" << html_escape(page.title) << " - laylearn live</title>\n<style>" << kStyle
    << "</style>\n</head>\n<body>\n<header><h1>" << html_escape(page.title)
    << "</h1><span id=\"state\" class=\"";
  switch (page.state) {
    case LivePage::State::running:
      o << "running\">running, last updated " << html_escape(page.updated);
      break;
    case LivePage::State::finished:
      o << "finished\">finished " << html_escape(page.updated);
      break;
    case LivePage::State::stopped:
      o << "stopped\">stopped " << html_escape(page.updated);
      break;
  }
  o << "</span>";
  if (running) {
    o << "<label id=\"refresh\"><input type=\"checkbox\" id=\"reload\" checked> reload every "
      << page.refresh_seconds << " s</label>";
  }
  o << "</header>\n<main>\n";
  if (page.state == LivePage::State::stopped && !page.stop_reason.empty()) {
    o << "<div class=\"box\" id=\"stop\"><h2>Stopped</h2><pre>" << html_escape(page.stop_reason)
      << "</pre></div>\n";
  }
  if (!page.note.empty()) o << "<p class=\"note\">" << html_escape(page.note) << "</p>\n";
  if (!page.warnings.empty()) {
    o << "<div class=\"box\" id=\"warnings\"><h2>Warnings (" << page.warnings.size()
      << ")</h2><ul>";
    for (const std::string& w : page.warnings) o << "<li>" << html_escape(w) << "</li>";
    o << "</ul></div>\n";
  }
  summary_table(o, page);
  o << "\n";
  for (std::size_t k = 0; k < page.sections.size(); ++k) {
    section_box(o, page.sections[k], k);
    o << "\n";
  }
  o << "</main>\n";
  if (running) {
    o << "<script>\n(function () {\n  const box = document.getElementById('reload');\n"
         "  let timer = null;\n  const arm = () => { timer = box.checked ? setTimeout(() => "
         "location.reload(), "
      << page.refresh_seconds * 1000
      << ") : null; };\n  box.addEventListener('change', () => { if (timer) clearTimeout(timer); "
         "arm(); });\n  arm();\n})();\n</script>\n";
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace laylearn
