// A Plot (report/plot.hpp) drawn as an inline SVG element by C++ itself: the live page redraws
// its curves after every iteration, where running gnuplot each time would cost more than the
// page is worth. Axes with round ticks, lines, points, error bars and a legend; no script.
#pragma once

#include <string>

#include "report/plot.hpp"

namespace laylearn {

// "<svg ...>...</svg>", plot.width x plot.height, every text escaped. A plot without points
// still gets its frame and a "no points yet" note.
std::string inline_svg_plot(const Plot& plot);

// Text as HTML/SVG character data or attribute value: & < > " ' escaped.
std::string html_escape(const std::string& text);

}  // namespace laylearn
