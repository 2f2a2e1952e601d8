// Small text helpers shared by messages and reports.
#pragma once

#include <string>
#include <vector>

namespace laylearn {

// The shortest text that reads back as the same double ("0.1", "245", "1e-09").
std::string fmt_num(double v);
std::string join(const std::vector<std::string>& parts, const std::string& sep);

}  // namespace laylearn
