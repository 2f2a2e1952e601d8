#include "core/rng.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace laylearn {

double Rng::uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

std::uint64_t Rng::below(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("Rng::below(0)");
  // Rejection of the top partial range keeps every value equally likely.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do {
    x = engine_();
  } while (x >= limit);
  return x % n;
}

int Rng::sign() { return static_cast<int>(below(3)) - 1; }

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double m = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * m;
  has_spare_ = true;
  return u * m;
}

std::string Rng::save() const {
  std::ostringstream out;
  out << engine_ << ' ' << (has_spare_ ? 1 : 0) << ' ' << std::bit_cast<std::uint64_t>(spare_);
  return out.str();
}

void Rng::load(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 e;
  int spare_flag = 0;
  std::uint64_t spare_bits = 0;
  in >> e >> spare_flag >> spare_bits;
  if (in.fail() || (spare_flag != 0 && spare_flag != 1)) {
    throw std::invalid_argument("not a saved random generator state");
  }
  in >> std::ws;
  if (!in.eof()) throw std::invalid_argument("trailing text after a random generator state");
  engine_ = e;
  has_spare_ = spare_flag == 1;
  spare_ = std::bit_cast<double>(spare_bits);
}

bool Rng::operator==(const Rng& o) const {
  return engine_ == o.engine_ && has_spare_ == o.has_spare_ && std::bit_cast<std::uint64_t>(spare_) == std::bit_cast<std::uint64_t>(o.spare_);
}

}  // namespace laylearn
