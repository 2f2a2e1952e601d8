"""95% t-intervals for the scripts' tables, by the rule of src/core/stats.hpp: mean +- t(0.975, n-1)
s / sqrt(n), the t quantile from SciPy (Debian's python3-scipy), as the C++ side takes it from
Boost.Math; not a table."""
import math
import statistics
import sys

try:
    from scipy.stats import t as student_t
except ImportError:
    print(f"{sys.argv[0]}: this script needs SciPy (Debian's python3-scipy, which "
          f"scripts/install-deps.sh installs), and {sys.executable} cannot import it",
          file=sys.stderr)
    sys.exit(2)


def t95(df):
    """The 0.975 quantile of Student's t with df > 0 degrees of freedom."""
    if df <= 0:
        raise ValueError(f"t95: degrees of freedom must be positive, got {df}")
    return float(student_t.ppf(0.975, df))


def mean_ci95(xs):
    """(mean, [lo, hi]): the mean and its 95% t-interval; one sample gives [mean, mean]."""
    m = statistics.mean(xs)
    if len(xs) < 2:
        return m, [m, m]
    half = t95(len(xs) - 1) * statistics.stdev(xs) / math.sqrt(len(xs))
    return m, [m - half, m + half]
