// Small text helpers shared by messages and reports.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace laylearn {

// The number formats of the program's messages, logs and reports, one place for each:
// the shortest text that reads back as the same double ("0.1", "245", "1e-09");
std::string fmt_num(double v);
// `digits` significant digits, as a C++ stream writes them (%g: "0.1667", "372.5", "1e-05");
std::string fmt_sig(double v, int digits);
// `digits` digits after the point (%f: fmt_fixed(2.5, 1) is "2.5", fmt_fixed(0.25, 0) is "0");
std::string fmt_fixed(double v, int digits);
// fmt_fixed without trailing zeros or a trailing point ("2.5", "60", "0.008").
std::string fmt_trimmed(double v, int digits);
std::string join(const std::vector<std::string>& parts, const std::string& sep);

// Text from input (names, units, task names) as Markdown that shows exactly that text: HTML and
// Markdown's own marks escaped ('<' as &lt;, '|' as \|, '*' as \*, an '_' that could start or end
// emphasis), line breaks as spaces. Plain names ("gait_A", "mm/s") come out as they are.
std::string markdown_text(std::string_view text);
// The same as a code span: `text` when that shows it exactly, else markdown_text(text).
std::string markdown_code(std::string_view text);

// Names that become folder or file names (layers: DIR/layers/<name>, plots/<name>.svg): 1 to 64
// of letters, digits, '_', '-' and '.', and neither "." nor "..".
bool is_plain_folder_name(std::string_view name);
inline constexpr const char* kFolderNameRule =
    "a layer name of letters, digits, '_', '-' or '.' (a folder name)";

}  // namespace laylearn
