"""reports/tables/build_share.md: the build's share of build + trace, the effect of claim (a),
under each image size traced and each cold build (huge pages, 4 KiB pages), at the largest N of
the homework's range each was measured at. Each configuration is judged as (a) is: build ÷
trace per N against the claim's margin, Bonferroni over its N, the verdict over all of them."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.claims.claim import per_n_ratios
from analysis.load.homework import IMAGE
from analysis.util import fmt

NAME = "build_share"
MODES = ("cold", "cold4k")  # the builds that meet fresh memory, as the homework's process did
HOMEWORK_MAX_N = 500_000    # the largest row the homework ran: (a) is about its own table
Result = tuple[int, stats.Estimate, str]


def share(r: float) -> float:
    """build ÷ trace -> build ÷ (build + trace)."""
    return r / (1.0 + r)


def images(df: pd.DataFrame) -> list[int]:
    """The image sizes traced, the homework's assumed size first; [IMAGE] for a file with none."""
    t = df[df["family"] == "BM_Trace"]
    if "image" not in t or t["image"].isna().all():
        return [IMAGE]
    return sorted({int(i) for i in t["image"].dropna()}, key=lambda i: (i != IMAGE, i))


def per_n(df: pd.DataFrame, image: int, mode: str, claimed: stats.Claimed,
          ns: tuple[int, int] = (0, HOMEWORK_MAX_N), level: float | None = None) -> list[Result]:
    """build ÷ trace at each N in [ns] measured with this mode and image, with its verdict, at
    `level` (default: Bonferroni over those N)."""
    build = df[(df["family"] == "BM_Build") & (df["mode"] == mode)]
    trace = df[df["family"] == "BM_Trace"]
    if "image" in trace and trace["image"].notna().any():
        trace = trace[trace["image"] == image]
    within = lambda d: d[d["n"].between(ns[0], ns[1])]  # noqa: E731
    return per_n_ratios(within(build), within(trace), claimed, level)


def table(df: pd.DataFrame, claimed: stats.Claimed) -> pd.DataFrame:
    """One row per image and cold mode measured: the N judged, the share at the largest of
    them with its interval at the configuration's Bonferroni level, and the verdict over N."""
    rows = []
    modes = [m for m in MODES if m in set(df.loc[df["family"] == "BM_Build", "mode"])]
    for image in images(df):
        for mode in modes:
            res = per_n(df, image, mode, claimed)
            if not res:
                continue
            n, r, _ = res[-1]
            rows.append({"image": image, "mode": mode, "ns": len(res), "n": n,
                         "share": share(r.value), "share_lo": share(r.lo),
                         "share_hi": share(r.hi), "level": stats.bonferroni(len(res)),
                         "verdict": stats.every(v for _, _, v in res)})
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["image", "build", "N judged", "largest N", "build ÷ (build + trace) [interval]",
              "level", "verdict over N"]
    rows = [[f"{r.image}×{r.image}" + (" (the homework table's)" if r.image == IMAGE else ""),
             r.mode, str(r.ns), fmt.count(r.n), fmt.percent_ci(r.share, r.share_lo, r.share_hi),
             f"{100 * r.level:.4g}%", r.verdict] for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="llrrrrl")
