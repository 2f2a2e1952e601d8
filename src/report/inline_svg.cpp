#include "report/inline_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "core/format.hpp"

namespace laylearn {
namespace {

// Colours that stay apart for the colour-blind (Okabe-Ito).
const char* const kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9"};

std::string num(double v) { return fmt_fixed(v, 1); }

// A tick label: as few digits as the step needs.
std::string tick_label(double v, double step) {
  const int digits = std::clamp(static_cast<int>(std::ceil(-std::log10(step))), 0, 6);
  return fmt_fixed(std::abs(v) < step * 1e-9 ? 0.0 : v, digits);
}

// 1, 2 or 5 times a power of ten, giving about `target` ticks over [lo, hi].
double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  // A single value (or none) gets a unit-wide range around it; others 5% room each side.
  void settle(bool pad) {
    if (empty()) lo = 0, hi = 1;
    if (hi - lo < 1e-12) {
      lo -= 0.5, hi += 0.5;
    } else if (pad) {
      const double m = 0.05 * (hi - lo);
      lo -= m, hi += m;
    }
  }
};

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string inline_svg_plot(const Plot& plot) {
  const double w = plot.width, h = plot.height;
  const double left = 64, right = 16, top = 28, bottom = 72;  // legend under the axis
  const double pw = w - left - right, ph = h - top - bottom;
  Range xr, yr;
  std::size_t points = 0;
  for (const PlotSeries& s : plot.series) {
    for (const PlotPoint& p : s.points) {
      ++points;
      xr.add(p.x);
      yr.add(p.y);
      if (p.lo && p.hi) yr.add(*p.lo), yr.add(*p.hi);
    }
  }
  xr.settle(false);
  if (plot.y_range) {
    yr.lo = plot.y_range->first, yr.hi = plot.y_range->second;
  } else {
    yr.settle(true);
  }
  // Half a step of room left and right, so the first and last points are off the frame.
  const double xpad = std::max(0.5, 0.03 * (xr.hi - xr.lo));
  xr.lo -= xpad, xr.hi += xpad;
  const auto sx = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * pw; };
  const auto sy = [&](double y) { return top + (yr.hi - y) / (yr.hi - yr.lo) * ph; };

  std::ostringstream o;
  o << "<svg class=\"curve\" width=\"" << plot.width
    << "\" height=\"" << plot.height << "\" viewBox=\"0 0 " << plot.width << ' ' << plot.height
    << "\" role=\"img\" aria-label=\"" << html_escape(plot.title) << "\">";
  o << "<rect x=\"0\" y=\"0\" width=\"" << plot.width << "\" height=\"" << plot.height
    << "\" fill=\"#fff\"/>";
  o << "<text x=\"" << num(w / 2) << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">"
    << html_escape(plot.title) << "</text>";
  // Ticks and grid.
  o << "<g font-size=\"11\" fill=\"#333\">";
  const double ystep = nice_step(yr.lo, yr.hi, 5);
  for (double v = std::ceil(yr.lo / ystep - 1e-9) * ystep; v <= yr.hi + ystep * 1e-9; v += ystep) {
    o << "<line x1=\"" << num(left) << "\" x2=\"" << num(left + pw) << "\" y1=\"" << num(sy(v))
      << "\" y2=\"" << num(sy(v)) << "\" stroke=\"#e4e4e4\"/>";
    o << "<text x=\"" << num(left - 6) << "\" y=\"" << num(sy(v) + 4)
      << "\" text-anchor=\"end\">" << tick_label(v, ystep) << "</text>";
  }
  // Whole iterations: the x step is at least 1.
  const double xstep = std::max(1.0, nice_step(xr.lo, xr.hi, 8));
  for (double v = std::ceil(xr.lo / xstep - 1e-9) * xstep; v <= xr.hi + xstep * 1e-9; v += xstep) {
    o << "<line x1=\"" << num(sx(v)) << "\" x2=\"" << num(sx(v)) << "\" y1=\"" << num(top + ph)
      << "\" y2=\"" << num(top + ph + 4) << "\" stroke=\"#333\"/>";
    o << "<text x=\"" << num(sx(v)) << "\" y=\"" << num(top + ph + 16)
      << "\" text-anchor=\"middle\">" << tick_label(v, xstep) << "</text>";
  }
  o << "</g>";
  o << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(pw)
    << "\" height=\"" << num(ph) << "\" fill=\"none\" stroke=\"#333\"/>";
  o << "<text x=\"" << num(left + pw / 2) << "\" y=\"" << num(top + ph + 32)
    << "\" text-anchor=\"middle\" font-size=\"12\">" << html_escape(plot.x_label) << "</text>";
  o << "<text transform=\"translate(14 " << num(top + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">" << html_escape(plot.y_label)
    << "</text>";
  if (points == 0) {
    o << "<text x=\"" << num(left + pw / 2) << "\" y=\"" << num(top + ph / 2)
      << "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#777\">no points yet</text>";
  }
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const std::string colour = kColours[k % std::size(kColours)];
    o << "<g class=\"series\" data-title=\"" << html_escape(s.title) << "\" stroke=\"" << colour
      << "\" fill=\"" << colour << "\">";
    for (const PlotPoint& p : s.points) {
      if (p.lo && p.hi) {
        o << "<line x1=\"" << num(sx(p.x)) << "\" x2=\"" << num(sx(p.x)) << "\" y1=\""
          << num(sy(*p.lo)) << "\" y2=\"" << num(sy(*p.hi)) << "\" stroke-width=\"1\"/>";
      }
    }
    if (s.connect && s.points.size() > 1) {
      o << "<polyline fill=\"none\" stroke-width=\"1.8\" points=\"";
      for (const PlotPoint& p : s.points) o << num(sx(p.x)) << ',' << num(sy(p.y)) << ' ';
      o << "\"/>";
    }
    for (const PlotPoint& p : s.points) {
      o << "<circle cx=\"" << num(sx(p.x)) << "\" cy=\"" << num(sy(p.y)) << "\" r=\""
        << (s.connect ? "2.5" : "4") << "\" data-x=\"" << p.x << "\" data-y=\"" << p.y
        << "\"/>";
    }
    o << "</g>";
    // The legend, one row per series under the x axis label.
    const double ly = top + ph + 50 + 14 * static_cast<double>(k);
    o << "<line x1=\"" << num(left) << "\" x2=\"" << num(left + 18) << "\" y1=\"" << num(ly - 4)
      << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>";
    o << "<text x=\"" << num(left + 24) << "\" y=\"" << num(ly) << "\" font-size=\"11\">"
      << html_escape(s.title) << "</text>";
  }
  o << "</svg>";
  return o.str();
}

}  // namespace laylearn
