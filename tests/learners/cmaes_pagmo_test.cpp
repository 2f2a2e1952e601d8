// Our CMA-ES against pagmo2's cmaes (the 2006 "comparing review" version) on noise-free standard
// functions: both must reach f < 1e-8 and need evaluation counts within a factor 3 of each other.
#include <gtest/gtest.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <cmath>
#include <functional>
#include <memory>

#include "benchmarks.hpp"
#include "learn/cmaes.hpp"

namespace laylearn {
namespace {

using Function = double (*)(const std::vector<double>&);

double sphere(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return s;
}
// Condition number 1e6 (Hansen's "ellipsoid").
double ellipsoid(const std::vector<double>& x) {
  double s = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) s += std::pow(1e6, i / (n - 1)) * x[i] * x[i];
  return s;
}
double rosenbrock(const std::vector<double>& x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    s += 100 * std::pow(x[i] * x[i] - x[i + 1], 2) + std::pow(x[i] - 1, 2);
  }
  return s;
}

constexpr double kTarget = 1e-8;

// Debian's libpagmo is built without AddressSanitizer, and Eigen allocates differently under it
// (EIGEN_MALLOC_ALREADY_ALIGNED is off when __SANITIZE_ADDRESS__ is defined): Eigen vectors that
// libpagmo allocates and pagmo's inline destructors free here do not match. Under ASan only our
// side runs; the comparison itself runs in the release build.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kPagmoUsable = false;
#else
constexpr bool kPagmoUsable = true;
#endif
constexpr double kStart = 3, kSigma0 = 2, kBound = 10;

// Counts evaluations until the first one below kTarget (shared by pagmo's copies of the problem).
struct Recorder {
  long evaluations = 0;
  long first_hit = -1;
  void record(double f) {
    ++evaluations;
    if (f < kTarget && first_hit < 0) first_hit = evaluations;
  }
};

struct PagmoProblem {
  Function f = sphere;
  unsigned n = 5;
  std::shared_ptr<Recorder> recorder = std::make_shared<Recorder>();
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const double v = f(x);
    recorder->record(v);
    return {v};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(n, -kBound), pagmo::vector_double(n, kBound)};
  }
};

long pagmo_evaluations(Function f, unsigned n, unsigned seed) {
  PagmoProblem user{f, n};
  auto recorder = user.recorder;
  pagmo::problem prob{user};
  const unsigned lambda = 4 + static_cast<unsigned>(std::floor(3 * std::log(n)));
  // pagmo's mean starts at the best member: the start point, with the others a hair worse (an
  // all-equal population meets pagmo's ftol exit before the first generation).
  pagmo::population pop{prob, 0u, seed};
  for (unsigned i = 0; i < lambda; ++i) {
    pagmo::vector_double x(n, kStart);
    x[0] += 1e-6 * i;
    pop.push_back(x);
  }
  const long setup = recorder->evaluations;
  // pagmo's step size is relative to the width of the bounds.
  const double sigma0 = kSigma0 / (2 * kBound);
  pagmo::algorithm algo{
      pagmo::cmaes(4000, -1, -1, -1, -1, sigma0, 1e-14, 1e-14, false, false, seed)};
  algo.evolve(pop);
  return recorder->first_hit < 0 ? -1 : recorder->first_hit - setup;
}

long our_evaluations(Function f, int n, std::uint64_t seed) {
  const ParameterSpace space = testing::uniform_space(n, kStart, 1, -kBound, kBound);
  auto l =
      make_cmaes(ConfigNode::parse("{name: cmaes, sigma0: 2}", "test.yaml"), space, Seed(seed));
  long evaluations = 0;
  for (int generation = 0; generation < 4000; ++generation) {
    const auto asked = l->ask();
    std::vector<Evaluated> told;
    for (const auto& c : asked) {
      const double v = f(std::vector<double>(c.values.data(), c.values.data() + c.values.size()));
      ++evaluations;
      if (v < kTarget) return evaluations;
      told.push_back({c, -v});
    }
    l->tell(told);
  }
  return -1;
}

struct Case {
  const char* name;
  Function f;
  int n;
};
std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name << c.n; }

class CmaesAgainstPagmo : public ::testing::TestWithParam<Case> {};

TEST_P(CmaesAgainstPagmo, BothConvergeWithEvaluationCountsOfTheSameOrder) {
  const Case& c = GetParam();
  // Medians over three seeds, each side with its own generator.
  std::vector<long> ours, theirs;
  for (unsigned seed : {1u, 2u, 3u}) {
    ours.push_back(our_evaluations(c.f, c.n, seed));
    if (kPagmoUsable) theirs.push_back(pagmo_evaluations(c.f, static_cast<unsigned>(c.n), seed));
  }
  std::sort(ours.begin(), ours.end());
  ASSERT_GT(ours[1], 0) << "our CMA-ES did not reach f < 1e-8 on two seeds of three";
  if (!kPagmoUsable) GTEST_SKIP() << "pagmo's side needs a build without AddressSanitizer";
  std::sort(theirs.begin(), theirs.end());
  std::printf("%s n=%d: ours %ld %ld %ld, pagmo %ld %ld %ld\n", c.name, c.n, ours[0], ours[1],
              ours[2], theirs[0], theirs[1], theirs[2]);
  ASSERT_GT(theirs[1], 0) << "pagmo's cmaes did not reach f < 1e-8 on two seeds of three";
  const double ratio = static_cast<double>(ours[1]) / static_cast<double>(theirs[1]);
  EXPECT_LT(ratio, 3.0);
  EXPECT_GT(ratio, 1 / 3.0);
}

INSTANTIATE_TEST_SUITE_P(
    Functions, CmaesAgainstPagmo,
    ::testing::Values(Case{"sphere", sphere, 5}, Case{"sphere", sphere, 12},
                      Case{"ellipsoid", ellipsoid, 5}, Case{"ellipsoid", ellipsoid, 10},
                      Case{"rosenbrock", rosenbrock, 5}, Case{"rosenbrock", rosenbrock, 8}),
    [](const auto& p) { return std::string(p.param.name) + std::to_string(p.param.n); });

}  // namespace
}  // namespace laylearn
