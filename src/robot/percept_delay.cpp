#include "robot/percept_delay.hpp"

#include <stdexcept>

namespace laylearn {

PerceptDelay::PerceptDelay(double latency_s) : latency_s_(latency_s) {
  if (!(latency_s >= 0)) throw std::invalid_argument("PerceptDelay: latency must be >= 0");
}

void PerceptDelay::push(const BallPercept& p) { pending_.push_back(p); }

std::optional<BallPercept> PerceptDelay::ready(double t_s) {
  std::optional<BallPercept> out;
  while (!pending_.empty() && pending_.front().time_s + latency_s_ <= t_s + 1e-9) {
    out = pending_.front();
    pending_.pop_front();
  }
  return out;
}

}  // namespace laylearn
