"""Section 4 of the report: every claim, its verdict, effect and generated sentence."""
from __future__ import annotations

from analysis.claims.claim import Claim
from analysis.report.part import Part
from analysis.util import fmt

NAME = "claims"


def markdown(claims: list[Claim]) -> str:
    header = ["", "the homework's claim", "verdict", "effect", "value [95% CI]"]
    rows = [[f"({c.key})", c.hypothesis, f"**{c.verdict}**", c.effect, c.effect_text()]
            for c in claims]
    return fmt.markdown_table(header, rows, align="lllll")


def claims_section(claims: list[Claim]) -> Part:
    part = Part(["## 4. The homework's claims", "",
                 "Each claim as a hypothesis, its verdict from the intervals, the effect measured "
                 "and one sentence generated from the numbers.", ""])
    part.add(part.table(NAME, markdown(claims)), "")
    for c in claims:
        part.add(f"- **({c.key}) {c.hypothesis}** *{c.verdict}.* {c.sentence}")
    part.add("")
    return part
