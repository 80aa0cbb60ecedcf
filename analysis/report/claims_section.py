"""Section 4 of the report: every claim, its margin, verdict, effect and generated sentence; with
a replicate (`make replicate`), each claim's verdict and effect in both runs and the ratio of
the two effects, and whether every verdict replicated."""
from __future__ import annotations

import math
from pathlib import Path

from analysis import stats
from analysis.claims.claim import Claim, level_text
from analysis.claims.margins import EQUIVALENT_TEXT
from analysis.report.part import Part
from analysis.util import fmt

NAME = "claims"


def _value(c: Claim) -> str:
    text = c.effect_text()
    return text if text == "–" else f"{text} ({level_text(c.level)})"


def effect_ratio(first: Claim, again: Claim | None) -> float:
    """The replicate's effect ÷ the first run's; NaN when either has none or they measure
    different things (e.g. another rival breakpoint)."""
    if again is None or first.effect != again.effect:
        return math.nan
    if not (math.isfinite(first.value) and math.isfinite(again.value)) or first.value == 0:
        return math.nan
    return again.value / first.value


def _ratio_cell(first: Claim, again: Claim | None) -> str:
    if again is not None and first.effect != again.effect and again.effect != "–" \
            and first.effect != "–":
        return f"– (the replicate measures {again.effect})"
    return fmt.ratio(effect_ratio(first, again))


def markdown(claims: list[Claim], replicate: list[Claim] | None = None) -> str:
    if replicate is None:
        header = ["", "the homework's claim", "margin", "verdict", "effect", "value [interval]"]
        rows = [[f"({c.key})", c.hypothesis, c.margin or "–", f"**{c.verdict}**", c.effect,
                 _value(c)] for c in claims]
        return fmt.markdown_table(header, rows, align="llllll")
    again = {c.key: c for c in replicate}
    header = ["", "the homework's claim", "margin", "effect", "first run: verdict",
              "first run: value [interval]", "replicate: verdict", "replicate: value [interval]",
              "replicate ÷ first"]
    rows = []
    for c in claims:
        r = again.get(c.key)
        rows.append([f"({c.key})", c.hypothesis, c.margin or "–", c.effect, f"**{c.verdict}**",
                     _value(c), "–" if r is None else f"*{r.verdict}*",
                     "–" if r is None else _value(r), _ratio_cell(c, r)])
    return fmt.markdown_table(header, rows, align="llllllll" + "r")


def replicated_line(claims: list[Claim], replicate: list[Claim]) -> str:
    """Whether every verdict of the first run is the replicate's too, and which are not."""
    again = {c.key: c for c in replicate}
    compared, differ = 0, []
    for c in claims:
        r = again.get(c.key)
        verdict = stats.UNTESTED if r is None else r.verdict
        if c.verdict == stats.UNTESTED and verdict == stats.UNTESTED:
            continue
        compared += 1
        if verdict != c.verdict:
            differ.append(f"({c.key}) *{c.verdict}* in the first run, *{verdict}* in the "
                          "replicate")
    if compared == 0:
        return "**No verdict to replicate**: no claim was tested in either run."
    if not differ:
        return (f"**Every verdict replicated**: the replicate gives the same verdict on all "
                f"{compared} claims tested.")
    return (f"**Not every verdict replicated**: {compared - len(differ)} of {compared} the "
            f"same; {'; '.join(differ)}.")


def no_replicate(folder: Path, stale: str | None = None) -> str:
    why = "does not exist" if stale is None else \
        f"holds a run measured otherwise than the experiment files now ask ({stale})"
    return (f"*No replicate*: `{folder}/` {why}, so this report shows the first run "
            "only. `make replicate` (with the same `PROFILE` and `MACHINE`) measures every "
            "experiment again into it, keeping the first run, and the report then sets each "
            "verdict and effect beside the replicate's.")


def claims_section(claims: list[Claim], replicate: list[Claim] | None = None,
                   replicate_folder: Path | None = None, stale: str | None = None) -> Part:
    part = Part(["## 4. The homework's claims", "",
                 "Each claim as a hypothesis with its practical margin (the effects it predicts), "
                 "its verdict from the process-level interval, the effect measured and one "
                 "sentence generated from the numbers. *Supported*: the whole interval inside "
                 "the margin; *equivalent within the margin*: the whole interval inside the "
                 f"no-difference band {EQUIVALENT_TEXT}; *refuted*: the whole interval outside "
                 "the margin and not inside the band; *inconclusive*: anything else. Where a "
                 "claim is judged over k comparisons (one per N, say) its intervals are at "
                 f"1 − {1 - stats.LEVEL:.2f}/k (Bonferroni), the level shown beside the value. "
                 "A claim made at every N is refuted by the one comparison that excludes it, "
                 "which need not be the one shown (the largest N's): the sentence names them.",
                 ""])
    if replicate is not None:
        part.add("Beside the first run, the replicate (`make replicate`: every experiment "
                 "measured again later, in processes of its own) judged the same way, and the "
                 "ratio of the two effects, replicate ÷ first (the ratio of the medians between "
                 "replicates).", "")
    part.add(part.table(NAME, markdown(claims, replicate)), "")
    if replicate is not None:
        part.add(replicated_line(claims, replicate), "")
    elif replicate_folder is not None:
        part.add(no_replicate(replicate_folder, stale), "")
    for c in claims:
        part.add(f"- **({c.key}) {c.hypothesis}** *{c.verdict}.* {c.sentence}")
    part.add("")
    return part
