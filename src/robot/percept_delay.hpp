// The time from a camera frame's exposure to the moment its percept acts on the joints.
//
// On the ERS-7 a frame is processed (colour segmentation, blob detection, the behaviour's
// decision) while the next one is exposed, and the joint commands that decision writes go into
// OPEN-R's command buffer of 4 frames of 8 ms before the servos see them (facts.md section 6).
// A percept therefore acts about one camera frame (33 ms) plus 32 ms after the light left the
// ball. The simulation computes each percept from the world at its exposure and hands it to
// the behaviour `latency_s` later; delaying the percept by the whole pipeline and applying the
// commands at once is the same, for the behaviour's decisions, as delaying both halves.
#pragma once

#include <deque>
#include <optional>

#include "robot/perception.hpp"

namespace laylearn {

class PerceptDelay {
 public:
  explicit PerceptDelay(double latency_s);

  // A percept of a frame exposed at p.time_s.
  void push(const BallPercept& p);
  // The newest percept whose latency has elapsed by time t, if one became ready since the last
  // call (older ready ones are superseded by it).
  std::optional<BallPercept> ready(double t_s);
  void clear() { pending_.clear(); }
  double latency_s() const { return latency_s_; }

 private:
  double latency_s_;
  std::deque<BallPercept> pending_;
};

}  // namespace laylearn
