"""Statistics from repetitions, on scipy and statsmodels: intervals, tests, verdicts."""
from analysis.stats.hypothesis_tests import ALPHA, holm, mann_whitney
from analysis.stats.intervals import (LEVEL, RESAMPLES, SEED, Estimate, mean_ratio_ci, median,
                                      median_ci, ratio_ci, ratio_of_sums_ci, speedup, sum_ci,
                                      weighted_sum_ci)
from analysis.stats.relative import relative
from analysis.stats.verdicts import (REFUTED, SUPPORTED, UNCLEAR, UNTESTED, combine, verdict)

__all__ = ["ALPHA", "LEVEL", "RESAMPLES", "SEED", "Estimate", "REFUTED", "SUPPORTED", "UNCLEAR",
           "UNTESTED", "combine", "holm", "mann_whitney", "mean_ratio_ci", "median", "median_ci",
           "ratio_ci", "ratio_of_sums_ci", "relative", "speedup", "sum_ci", "verdict",
           "weighted_sum_ci"]
