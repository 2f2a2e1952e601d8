"""95% t-intervals for the scripts' tables: two-sided Student t quantiles over a few samples."""
import math
import statistics

T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
       10: 2.228, 14: 2.145, 19: 2.093, 29: 2.045}


def t95(df):
    """The 0.975 quantile of Student's t with df degrees of freedom (the next tabulated df below)."""
    keys = sorted(k for k in T95 if k <= df)
    return T95[keys[-1]] if keys else T95[1]


def mean_ci95(xs):
    """(mean, [lo, hi]): the mean and its 95% t-interval; one sample gives [mean, mean]."""
    m = statistics.mean(xs)
    if len(xs) < 2:
        return m, [m, m]
    half = t95(len(xs) - 1) * statistics.stdev(xs) / math.sqrt(len(xs))
    return m, [m - half, m + half]
