// Durations for people, in progress lines and the live page.
#pragma once

#include <string>

namespace laylearn {

// "42 s", "3 min 05 s", "2 h 07 min": rounded to the second (to the minute past an hour).
std::string duration_text(double seconds);

}  // namespace laylearn
