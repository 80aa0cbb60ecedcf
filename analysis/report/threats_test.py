"""The threats to validity: one bullet each, every number read from the results."""
from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.report.inputs import Inputs, load_inputs
from analysis.report.threats import threats_section
from analysis.tables import host as host_table
from analysis.util import fmt


def _inputs(results, tmp_path) -> Inputs:
    return load_inputs(results, "vm", "vm", "quick", tmp_path / "out", tmp_path / "images",
                       EXPERIMENTS)


@pytest.fixture(scope="module")
def fixture_inputs(tmp_path_factory) -> Inputs:
    return _inputs(RESULTS, tmp_path_factory.mktemp("threats"))


def _bullet(text: str, head: str) -> str:
    return next(line for line in text.splitlines() if line.startswith(f"- **{head}"))


def test_every_threat_is_one_bullet(fixture_inputs):
    text = threats_section(fixture_inputs).text
    assert text.startswith("### 4.2 Threats to validity")
    heads = ["The host.", "Steal time.", "Rejected measurements.", "Timer resolution.",
             "Page sizes.", "Compiler flags.", "Google Benchmark", "Whole process",
             "Layout effects", "The image size."]
    assert [line for line in text.splitlines() if line.startswith("- ")] == \
        [_bullet(text, h) for h in heads]


def test_the_numbers_come_from_the_files(fixture_inputs):
    inp = fixture_inputs
    text = threats_section(inp).text
    c = inp.ours.context
    assert f"{c['num_cpus']} vCPUs ({c['cpu_model']}" in _bullet(text, "The host.")
    assert f"`{c['cxx_flags']}`" in _bullet(text, "Compiler flags.") and "`-O2`" in text
    hosts = [f.host for f in inp.ours.files.values()]
    kept = [h[h["left_out"] != "replaced"] for h in hosts]
    disturbed = sum(int((k["left_out"] == "disturbed").sum()) for k in kept)
    replaced = sum(p["status"] == "replaced" for f in inp.ours.files.values() for p in f.processes)
    rejected = _bullet(text, "Rejected measurements.")
    assert f"{disturbed} of {sum(map(len, kept))} repetitions" in rejected
    assert f"{replaced} of " in rejected
    rows = [f.frame for f in inp.ours.files.values()]
    spans = [(r["seconds"] * r["builds_per_reading"]).min() for r in rows
             if "builds_per_reading" in r]
    assert f"the shortest span is {fmt.seconds(float(np.nanmin(spans)))}" in text
    cv = host_table.table(inp.ours.files)["cv_between"].dropna()
    assert f"{100 * float(np.median(cv)):.3g}% at the median" in _bullet(text, "Layout effects")
    assert "transparent_hugepage" in text and "no cold4k builds" in text  # quick has none
    assert "512² ÷ 256²" in _bullet(text, "The image size.")


def test_steal_follows_the_probe(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    path = results / "vm" / "quick" / "homework_table.json"
    data = json.loads(path.read_text())
    for b in data["benchmarks"][:3]:
        b["host_steal_s"] = 0.25
    path.write_text(json.dumps(data))
    text = threats_section(_inputs(results, tmp_path)).text
    assert _bullet(text, "Steal time.").startswith("- **Steal time.** 750 ms of steal over ")
    assert "in 3 of " in _bullet(text, "Steal time.")


def test_the_flags_are_sized_by_the_o2_build_when_it_ran(tmp_path):
    """A homework_table_o2 that takes 1.3 times as long at every benchmark: the bullet says so."""
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    quick = results / "vm" / "quick"
    data = json.loads((quick / "homework_table.json").read_text())
    data["context"]["bvhlab_experiment"] = "homework_table_o2"
    data["context"]["cxx_flags"] = "-O2 -DNDEBUG"
    for b in data["benchmarks"]:
        b["real_time"] *= 1.3
    (quick / "homework_table_o2.json").write_text(json.dumps(data))
    grids = tmp_path / "experiments"
    shutil.copytree(EXPERIMENTS, grids)
    spec = json.loads((grids / "homework_table.json").read_text())
    spec["name"], spec["binary"], spec["output"] = ("homework_table_o2", "bench_homework_table_o2",
                                                    "homework_table_o2.json")
    (grids / "homework_table_o2.json").write_text(json.dumps(spec))
    inp = load_inputs(results, "vm", "vm", "quick", tmp_path / "out", tmp_path / "images", grids)
    flags = _bullet(threats_section(inp).text, "Compiler flags.")
    assert "`-O2 -DNDEBUG` (homework_table_o2)" in flags
    assert flags.count("1.30× [") == 2, flags
