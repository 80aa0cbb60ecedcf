"""Each claim's practical margin: the range of the effect it predicts, from the named thresholds
of analysis.stats.verdicts, with the numbers in words for the report's claims table."""
from __future__ import annotations

from analysis import stats
from analysis.stats import verdicts as v
from analysis.tables.power_of_two import THIN_ASPECT


def _share(r: float) -> str:
    return f"{100 * r / (1 + r):.1f}%"


A = stats.above(v.DOMINATES, f"build ÷ trace > {v.DOMINATES:g} (build > {_share(v.DOMINATES)} "
                             "of build + trace) at every N")
B = stats.above(v.MUCH_FASTER, f"sort ÷ quickselect > {v.MUCH_FASTER:g} at every N")
C = stats.below(1 / v.FASTER, f"build at 8 ÷ at the fastest other breakpoint < 1/{v.FASTER:g} = "
                              f"{1 / v.FASTER:.3f}")
# (d)'s share, (T_twice - T_once) / T_once, may exceed 1 (it counts one call per test too).
D = stats.Claimed(v.BOTTLENECK, v.INF, None,
                  f"box-test share (twice − once) ÷ once > {100 * v.BOTTLENECK:g}% of the trace "
                  "time at every N")
E = stats.between(v.FASTER, v.EXCITING, f"{v.FASTER:g} < smits ÷ williams < {v.EXCITING:g} "
                                        "at every N (a small effect)")
F = stats.below(1 / v.FASTER, f"a non-recursive traversal ÷ recursive < 1/{v.FASTER:g} = "
                              f"{1 / v.FASTER:.3f} at every N (for one of them, at least)")
# (g) at 2^k + m, 1 << m << 2^k: the right spine thin, and rays paying for it against 2^(k+1).
G_THIN = THIN_ASPECT
G = stats.above(v.MORE, f"at 2^k + m, m = 2^(k−8) and 2^(k−4): right-spine aspect > "
                        f"{G_THIN:g}, and box tests per ray and trace time ÷ 2^(k+1)'s > "
                        f"{v.MORE:g}")
# (h) "improved somewhat": faster by at least 2% but not "much" (1.5x, as in (b)); "slightly
# worse": slower by at least 2% (past the no-difference band) but by less than 10%.
SLIGHTLY = 1.10
H_TRACE = stats.between(1 / v.MUCH_FASTER, 1 / v.FASTER,
                        f"{1 / v.MUCH_FASTER:.3f} < trace ÷ cycling < {1 / v.FASTER:.3f}")
H_TOTAL = stats.between(v.FASTER, SLIGHTLY, f"{v.FASTER:g} < total ÷ cycling < {SLIGHTLY:g}")
H_TEXT = f"{H_TRACE.text} and {H_TOTAL.text} at every N"
H_RESOLUTION = v.EQUIVALENCE  # an interval wider than ±2% cannot tell "somewhat" from nothing
I = stats.above(v.MANY_TIMES, f"the homework tree's total ÷ some better tree's, a render "
                               "of many diffuse rays a hit pixel (scene_families' spp: cold "
                               "build + primary image + diffuse rays), > "
                               f"{v.MANY_TIMES:g} in every scene family, against the homework "
                               "tree at its own traversal and as a BVH at the same one")
EQUIVALENT_TEXT = (f"[1/{1 + v.EQUIVALENCE:g}, {1 + v.EQUIVALENCE:g}] = "
                   f"[{1 / (1 + v.EQUIVALENCE):.3f}, {1 + v.EQUIVALENCE:g}]")
