#include "core/format.hpp"

#include <charconv>
#include <iomanip>
#include <sstream>

namespace laylearn {

std::string fmt_num(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string fmt_sig(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string fmt_fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string fmt_trimmed(double v, int digits) {
  std::string t = fmt_fixed(v, digits);
  if (t.find('.') == std::string::npos) return t;
  t.erase(t.find_last_not_of('0') + 1);
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

namespace {
bool word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         static_cast<unsigned char>(c) >= 0x80;
}
}  // namespace

std::string markdown_text(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '\n':
      case '\r': out += ' '; break;
      case '_': {
        // Inside a word an underscore is plain text; at a word's edge it could be emphasis.
        const bool inside = i > 0 && i + 1 < text.size() && word_char(text[i - 1]) &&
                            (word_char(text[i + 1]) || text[i + 1] == '_');
        out += inside ? "_" : "\\_";
        break;
      }
      case '\\': case '`': case '*': case '[': case ']': case '|': case '~': case '#':
        out += '\\';
        out += c;
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string markdown_code(std::string_view text) {
  for (char c : text) {
    const bool plain = word_char(c) || c == '_' || c == '-' || c == '.' || c == '/';
    if (!plain) return markdown_text(text);
  }
  return "`" + std::string(text) + "`";
}

bool is_plain_folder_name(std::string_view s) {
  if (s.empty() || s.size() > 64 || s == "." || s == "..") return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

}  // namespace laylearn
