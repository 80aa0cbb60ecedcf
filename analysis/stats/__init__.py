"""Process-level statistics on scipy and statsmodels: intervals, tests, verdicts."""
from analysis.stats.hypothesis_tests import ALPHA, holm, ratio_p
from analysis.stats.intervals import (LEVEL, RESAMPLES, SEED, Estimate, bonferroni, by_process,
                                      mean_ratio_ci, median, median_ci, ratio_ci,
                                      ratio_of_sums_ci, speedup, sum_ci, weighted_sum_ci)
from analysis.stats.relative import relative
from analysis.stats.verdicts import (BOTTLENECK, DOMINATES, EQUIVALENCE, EQUIVALENT, EXCITING,
                                     FASTER, INCONCLUSIVE, MORE, MUCH_FASTER, OUTCOMES, REFUTED,
                                     SUPPORTED, UNTESTED, Claimed, above, band, below, between,
                                     every, faster, share_above, slower, some, verdict)

__all__ = ["ALPHA", "BOTTLENECK", "DOMINATES", "EQUIVALENCE", "EQUIVALENT", "EXCITING", "FASTER",
           "INCONCLUSIVE", "LEVEL", "MORE", "MUCH_FASTER", "OUTCOMES", "REFUTED", "RESAMPLES",
           "SEED", "SUPPORTED", "UNTESTED", "Claimed", "Estimate", "above", "band", "below",
           "between", "bonferroni", "by_process", "every", "faster", "holm", "mean_ratio_ci",
           "median", "median_ci", "ratio_ci", "ratio_of_sums_ci", "ratio_p", "relative",
           "share_above", "slower", "some", "speedup", "sum_ci", "verdict", "weighted_sum_ci"]
