// Acquisition traces (the JSONL format of helper-brief "trace format", docs/report.md): one
// object per camera frame, read and checked for the replay page.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace laylearn {

inline const std::vector<std::string> kTraceStates = {
    "search", "turn_in_place", "walk_fast", "walk_slow", "capture", "sense", "kick", "turn_180"};
inline const std::vector<std::string> kTraceEvents = {
    "slowdown", "capture_attempt", "success", "failure", "kick", "turn"};

struct TraceFrame {
  double t = 0;
  double x_mm = 0, y_mm = 0, heading_deg = 0;
  double ball_x_mm = 0, ball_y_mm = 0;
  double tilt_deg = 0, pan_deg = 0, nod_deg = 0;
  bool seen = false;
  std::optional<double> angle_deg, distance_mm;  // of the ball as perceived, when seen
  int state = 0;                                 // index into kTraceStates
  unsigned events = 0;                           // bit i: kTraceEvents[i]
};

struct TraceTrial {
  std::string source;  // the trace file's name
  long trial = 0;
  std::vector<TraceFrame> frames;
};

// Trials in file order, then in the order they appear. A line that is not a frame of the format
// is an InputError naming the file, the line and the key.
std::vector<TraceTrial> read_traces(const std::vector<std::filesystem::path>& files);

// "3", "0,2,5-7": trial numbers. InputError for anything else.
std::vector<long> parse_trial_list(const std::string& text);

}  // namespace laylearn
