"""The replicate in the report: each claim's verdict and effect in both runs, whether every verdict
replicated, the homework tree's trace times replicate ÷ first (unpaired: the runs share no
process) against the [0.97, 1.03] goal, and the speed goals in both runs."""
from __future__ import annotations

import json
import math
import shutil
from pathlib import Path
from typing import Callable

import pytest

from analysis import stats
from analysis.claims.claim import Claim
from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.load.machine import load_machine, load_replicate
from analysis.load.names import parse_name
from analysis.report import replication
from analysis.report.__main__ import main as report_main
from analysis.report.claims_section import effect_ratio, replicated_line
from analysis.stats import goals
from analysis.stats.process_level import ratio as process_ratio


def make_replicate(results: Path, scale: float = 1.1,
                   extra: Callable[[str, dict], float] = lambda experiment, fields: 1.0) -> Path:
    """results/vm/quick/replicate/: every fixture of vm/quick with its times × scale, and
    × extra(experiment, the benchmark's fields) as well."""
    folder = results / "vm" / "quick" / "replicate"
    folder.mkdir()
    for path in sorted((results / "vm" / "quick").glob("*.json")):
        data = json.loads(path.read_text())
        for b in data["benchmarks"]:
            factor = scale * extra(path.stem, parse_name(b["run_name"])[1])
            b["real_time"] *= factor
            b["cpu_time"] *= factor
        (folder / path.name).write_text(json.dumps(data))
    return folder


def _report(results: Path, out: Path) -> str:
    assert report_main(["--results", str(results), "--machine", "vm", "--profile", "quick",
                        "--out", str(out), "--images", str(out.parent / "no-images"),
                        "--experiments", str(EXPERIMENTS)]) == 0
    return (out / "report.md").read_text()


@pytest.fixture(scope="module")
def slower(tmp_path_factory) -> dict:
    root = tmp_path_factory.mktemp("replicate")
    results = root / "results"
    shutil.copytree(RESULTS, results)
    make_replicate(results, 1.1)
    return {"results": results, "md": _report(results, root / "out")}


def _section(md: str) -> str:
    return md.split("## 4. The homework's claims")[1].split("### 4.2")[0]


def test_a_replicate_a_tenth_slower_gives_ratio_1_1_and_the_same_verdicts(slower):
    first = load_machine(slower["results"], "vm", "quick", EXPERIMENTS)
    again = load_replicate(slower["results"], "vm", "quick", EXPERIMENTS)
    table, level = replication.rows(first, again)
    assert [(r.experiment, r.n) for r in table] == [
        ("homework_table", 10_000), ("homework_table", 100_000), ("traversal", 1_000),
        ("traversal", 10_000)]
    assert level == pytest.approx(1 - 0.05 / 4)
    for r in table:
        assert r.ratio.value == pytest.approx(1.1)
        assert r.ratio.lo < 1.1 < r.ratio.hi and r.status != goals.MET
    md = _section(slower["md"])
    assert "**Every verdict replicated**" in md and "replicate: verdict" in md
    assert "replicate ÷ first within [0.97, 1.03]" in md and "**met**" not in md
    # Times ratios, so the scale cancels in every effect: each tested claim's ratio is 1.
    rows = [line.split(" | ") for line in md.splitlines() if line.startswith("| (")]
    tested = [r for r in rows if "not tested yet" not in r[4]]
    assert tested and all(r[-1].strip(" |") == "1.000×" for r in tested)


def test_the_runs_share_no_process_so_the_ratio_is_unpaired(slower):
    first = load_machine(slower["results"], "vm", "quick", EXPERIMENTS)
    again = load_replicate(slower["results"], "vm", "quick", EXPERIMENTS)
    a = replication._traces(first)["traversal", 10_000]
    b = replication._traces(again)["traversal", 10_000]
    assert not set(a.index) & set(b.index)
    assert process_ratio(b, a).method == "Welch t over processes"


def test_a_verdict_that_does_not_replicate_is_named(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    # In the replicate every non-recursive traversal is 1.6 times slower: (f) no longer holds.
    make_replicate(results, 1.0, lambda experiment, fields: 1.6 if experiment == "traversal"
                   and fields.get("traversal") != "recursive" else 1.0)
    md = _section(_report(results, tmp_path / "out"))
    assert "**Not every verdict replicated**" in md
    assert "(f) *supported* in the first run, *refuted* in the replicate" in md


def test_without_a_replicate_the_report_says_how_to_make_one(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    md = _report(results, tmp_path / "out")
    assert "replicate: verdict" not in md and "Every verdict replicated" not in md
    assert f"*No replicate*: `{results / 'vm' / 'quick' / 'replicate'}/` does not exist" in md
    assert "`make replicate`" in md and "(replicate)" not in md.split("## 6. Provenance")[1]


def test_a_replicate_measured_otherwise_is_left_out_and_named(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    folder = make_replicate(results, 1.0)
    data = json.loads((folder / "threads.json").read_text())
    data["context"]["bvhlab_args"] = data["context"]["bvhlab_args"].replace(
        '"spp": ["1"]', '"spp": ["2"]')
    (folder / "threads.json").write_text(json.dumps(data))
    md = _report(results, tmp_path / "out")
    assert "replicate: verdict" not in md
    assert f"*No replicate*: `{folder}/` holds a run measured otherwise" in md
    assert "threads.json: measured with --spp 2, but the experiment file asks for 1" in md
    assert "Not compared: the replicate there was measured otherwise" in md


def test_a_replicate_of_whole_processes_measured_otherwise_is_left_out_too(tmp_path, capsys):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    folder = make_replicate(results, 1.0)
    path = folder / "process_times.json"
    data = json.loads(path.read_text())
    args = json.loads(data["context"]["bvhlab_args"])
    args["spheres"] = args["spheres"][:-1]
    data["context"]["bvhlab_args"] = json.dumps(args)
    path.write_text(json.dumps(data))
    md = _report(results, tmp_path / "out")
    assert f"*No replicate*: `{folder}/` holds a run measured otherwise" in md
    assert "process_times.json" in md.split("*No replicate*")[1].split("\n")[0]
    assert "the replicate is left out" in capsys.readouterr().err


def test_provenance_lists_the_replicate_files(slower):
    prov = slower["md"].split("## 6. Provenance")[1]
    folder = slower["results"] / "vm" / "quick" / "replicate"
    for name in ("homework_table", "traversal", "process_times"):
        assert f"| `{folder / name}.json` | {name} (replicate) |" in prov


@pytest.mark.parametrize("interval, want", [((0.98, 1.02), goals.MET), ((1.04, 1.1), goals.MISSED),
                                            ((0.9, 0.96), goals.MISSED),
                                            ((0.96, 1.0), goals.UNDECIDED),
                                            ((math.nan, math.nan), goals.UNDECIDED)])
def test_the_replication_goal_counts_the_interval(interval, want):
    assert replication.status(stats.Estimate(1.0, *interval)) == want


def _claim(key: str, verdict: str, value: float, effect: str = "x ÷ y") -> Claim:
    return Claim(key, "h", verdict, effect, value, value, value, "s", ())


def test_the_replicated_line_and_the_effect_ratio():
    first = [_claim("a", stats.SUPPORTED, 2.0), _claim("b", stats.UNTESTED, math.nan),
             _claim("c", stats.REFUTED, 1.0)]
    assert replicated_line(first, [_claim("a", stats.SUPPORTED, 2.2),
                                   _claim("b", stats.UNTESTED, math.nan),
                                   _claim("c", stats.REFUTED, 1.0)]).startswith(
        "**Every verdict replicated**: the replicate gives the same verdict on all 2 claims")
    line = replicated_line(first, [_claim("a", stats.INCONCLUSIVE, 2.2)])
    assert "0 of 2 the same" in line and "(c) *refuted* in the first run, *not tested yet*" in line
    assert effect_ratio(first[0], _claim("a", stats.SUPPORTED, 2.2)) == pytest.approx(1.1)
    assert math.isnan(effect_ratio(first[0], _claim("a", stats.SUPPORTED, 2.2, "x ÷ z")))
