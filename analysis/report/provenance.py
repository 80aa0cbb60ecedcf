"""Section 6 of the report: every file it was made from, and when and by what it was made."""
from __future__ import annotations

import datetime as dt
import os
import subprocess

from analysis.load import paths
from analysis.load.benchmark_file import Loaded
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.util import fmt


def _analysis_commit() -> str:
    try:
        r = subprocess.run(["git", "-C", str(paths.REPO), "rev-parse", "HEAD"], text=True,
                           capture_output=True, timeout=10)
        return r.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def generated_at() -> str:
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    when = dt.datetime.fromtimestamp(int(epoch), dt.timezone.utc) if epoch else \
        dt.datetime.now(dt.timezone.utc)
    return when.strftime("%Y-%m-%dT%H:%M:%SZ")


def _row(loaded: Loaded, experiment: str, machine: str) -> list[str]:
    c = loaded.context
    return [f"`{loaded.path}`", experiment, machine, str(c.get("bvhlab_profile", "?")),
            f"`{c.get('git_commit', '?')}`", str(c.get("date", "?")), str(len(loaded.frame))]


def provenance(inp: Inputs) -> Part:
    rows = []
    for machine in [inp.machine] + sorted(inp.others):
        res = inp.ours if machine == inp.machine else inp.others[machine]
        rows += [_row(f, name, machine) for name, f in sorted(res.files.items())]
    if inp.process is not None:
        rows.append(_row(inp.process, "process_times", inp.machine))
    if inp.replicate is not None:
        rows += [_row(f, f"{name} (replicate)", inp.machine)
                 for name, f in sorted(inp.replicate.files.items())]
    if inp.confirm is not None:
        rows.append(_row(inp.confirm, "insertion_cutoff (confirmation)", inp.machine))
    if inp.replicate_process is not None:
        rows.append(_row(inp.replicate_process, "process_times (replicate)", inp.machine))
    if inp.tuned is not None:
        rows.append([f"`{paths.tuned_file(inp.results, inp.machine)}`", "tuned_cutoff",
                     inp.machine, str(inp.tuned.get("profile", "?")),
                     f"`{inp.tuned.get('git_commit', '?')}`", str(inp.tuned.get("date", "?")), "1"])
    return Part([
        "## 6. Provenance", "",
        fmt.markdown_table(["file", "experiment", "machine", "profile", "git commit", "date",
                            "rows"], rows, align="lllllll"),
        f"Generated {generated_at()} by `python3 -m analysis.report` at commit "
        f"`{_analysis_commit()}`, from `{inp.results}` (machine `{inp.machine}`, profile "
        f"*{inp.profile}*).", ""])
