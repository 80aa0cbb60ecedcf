"""The insertion-cutoff subsection's lines about tuned.json: the breakpoint the tools now take,
how `make tune-cutoff` decided it, and, when it was not made from the insertion_cutoff results
the report shows (another commit, another run or profile), that it is not their conclusion."""
from __future__ import annotations

from analysis.report.inputs import Inputs
from analysis.load import paths
from analysis.util import fmt

NONE = "**Tuned breakpoint**: not run (no tuned.json; `make tune-cutoff` writes it)."


def _commit(c: object) -> str:
    text = f"`{c}`"
    if str(c).endswith("-dirty"):
        text += " (a working tree with uncommitted changes: one name, not necessarily one code)"
    return text


def differences(inp: Inputs) -> list[str]:
    """How the tuned file's sweep differs from the insertion_cutoff results shown; [] when it was
    made from them."""
    tuned = inp.tuned or {}
    loaded = inp.ours.files.get("insertion_cutoff")
    if loaded is None:
        return ["this report shows no insertion_cutoff results"]
    c = loaded.context
    out = []
    if tuned.get("git_commit") != c.get("git_commit"):
        out.append(f"commit `{tuned.get('git_commit', '?')}`, not the results' "
                   f"`{c.get('git_commit', '?')}`")
    if tuned.get("profile") != c.get("bvhlab_profile"):
        out.append(f"profile *{tuned.get('profile', '?')}*, not *{c.get('bvhlab_profile', '?')}*")
    if not out and tuned.get("date") != c.get("date"):
        out.append(f"the run of {tuned.get('date', '?')}, not the one shown ({c.get('date', '?')})")
    return out


def current_cutoff(inp: Inputs) -> int | None:
    """The tuned cutoff, to mark on the figure, only when made from the results shown."""
    if not inp.tuned or differences(inp):
        return None
    return inp.tuned.get("cutoff")


def _decision(t: dict) -> str:
    conf = t.get("confirmation", {})
    lo, hi = conf.get("ratio_ci", [None, None])
    ratio = "–" if conf.get("ratio") is None else fmt.ratio_ci(
        conf["ratio"], float("nan") if lo is None else lo, float("nan") if hi is None else hi)
    same = ", ".join(map(str, t.get("equivalent", []))) or "–"
    return (f"The sweep's winner was {t.get('winner', '?')}; on the confirmation run "
            f"(`{t.get('confirm_source', '?')}`, commit {_commit(t.get('confirm_git_commit'))}, "
            f"{t.get('confirm_date', '?')}: fresh processes) {t.get('winner', '?')} ÷ "
            f"{t.get('default', 8)} = {ratio}, so {t.get('reason', '?')}. Equivalent within the "
            f"margin to that run's best, {conf.get('best', '?')}: {same}.")


def tuned_lines(inp: Inputs) -> list[str]:
    t = inp.tuned
    if not t:
        return [NONE, ""]
    path = paths.tuned_file(inp.results, inp.machine)
    ns = ", ".join(fmt.count(n) for n in t.get("n", []))
    lines = [f"**Tuned breakpoint** (`make tune-cutoff`, `{path}`): {t.get('cutoff')}, from the "
             f"sweep `{t.get('source', '?')}` at commit {_commit(t.get('git_commit', '?'))}, "
             f"{t.get('date', '?')}, profile *{t.get('profile', '?')}*, over N = {ns}."]
    if "decision" in t:
        lines.append(_decision(t))
    else:
        same = ", ".join(map(str, t.get("indistinguishable", []))) or "–"
        lines.append("This file predates the confirmation run: its breakpoint was picked and "
                     "judged on the same sweep, whose winner's lead the pick itself inflates; "
                     f"not distinguishable from it there: {same}. `make tune-cutoff` makes it "
                     "again, tested on a run of its own.")
    if (diff := differences(inp)):
        lines.append(f"**It was not made from the insertion_cutoff results shown here** "
                     f"({'; '.join(diff)}): it is the setting the tools read now, not a "
                     "conclusion of these results, and the figure does not mark it.")
    return [" ".join(lines), ""]
