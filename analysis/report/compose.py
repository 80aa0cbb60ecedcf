"""The whole report from the loaded inputs: every section in order, and everything they made.
Pure: nothing is written here."""
from __future__ import annotations

from analysis.claims.evaluate import evaluate
from analysis.load import paths
from analysis.report.claims_section import claims_section
from analysis.report.experiments import experiments
from analysis.report.homework_section import homework_section
from analysis.report.images_section import images_section
from analysis.report.inputs import Inputs
from analysis.report.method import method
from analysis.report.part import Part
from analysis.report.provenance import provenance
from analysis.report.replication import replication_section
from analysis.report.threats import threats_section

TITLE = "bvhlab: a naive BVH for ray tracing spheres, measured"


def whose(inp: Inputs) -> list[str]:
    """When the machine asked for has no results, the report says plainly whose it shows."""
    if not inp.substituted:
        return []
    return [f"**These are machine `{inp.machine}`'s committed results, not `{inp.asked}`'s.** "
            f"`{inp.results}/{inp.asked}/` holds no results of its own, so this report is made "
            f"from those of `{inp.machine}`, the machine named in `{inp.results}/COMMITTED`. "
            "Run `make report` on this machine to measure its own.", ""]


def compose(inp: Inputs) -> Part:
    claims = evaluate(inp.frames, inp.registries)
    again = inp.replicate_frames
    replicate = None if again is None else evaluate(again, inp.replicate_registries)
    folder = paths.replicate_dir(inp.results, inp.machine, inp.profile)
    report = Part([f"# {TITLE}", "", *whose(inp),
                   "A reproduction of an old homework report (Mike Stark, *Efficiency Structures for "
                   "Ray-Tracing*): a complete binary tree of bounding boxes over N spheres, built by "
                   "median partitioning with cycling split axes, traced recursively. Every number "
                   "below comes from a results file listed in section 6, except the homework's own "
                   "table.", ""])
    for section in (method(inp), homework_section(inp), experiments(inp, claims),
                    claims_section(claims, replicate, folder, inp.replicate_stale),
                    replication_section(inp),
                    threats_section(inp), images_section(inp), provenance(inp)):
        report.extend(section)
    return report
