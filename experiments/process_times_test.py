"""Whole-process times with a stand-in tool: a document the runner accepts, and a tool that
fails or prints no JSON is one error naming it."""
from __future__ import annotations

import json
import os
import sys
import textwrap
from dataclasses import replace
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import process_times  # noqa: E402
from results_check import check_document  # noqa: E402
from spec import Experiment, ExperimentError, load_experiment  # noqa: E402

EXP = load_experiment(HERE / "process_times.json")
TOOL = textwrap.dedent("""\
    #!/usr/bin/python3
    import json, sys
    if "--list" in sys.argv:
        print(LIST)
    else:
        print(RENDER)
        if STATUS:
            print("bvhlab-render: out of sorts", file=sys.stderr)
        sys.exit(STATUS)
    """)
GOOD_LIST = '\'{"registries": {"bvhlab_builders": "homework"}}\''
GOOD_RENDER = '\'{"scene": "uniform", "build_seconds": 0.001, "checksum": 7, "depth": null}\''


def tool(tmp_path: Path, listed: str = GOOD_LIST, render: str = GOOD_RENDER, status: int = 0) -> Path:
    path = tmp_path / "bvhlab-render"
    path.write_text(TOOL.replace("LIST", listed).replace("RENDER", render)
                    .replace("STATUS", str(status)))
    path.chmod(0o755)
    return path


def small(exp: Experiment = EXP) -> Experiment:
    quick = replace(exp.profiles["quick"], args={"spheres": [1, 10]})
    return replace(exp, profiles=exp.profiles | {"quick": quick})


def test_the_times_are_google_benchmark_json_the_runner_accepts(tmp_path: Path) -> None:
    lines: list[str] = []
    text = process_times.measure(small(), "quick", tool(tmp_path), lines.append)
    check_document(text, small(), "quick", "process_times")
    assert lines[0] == f"timing 2 benchmarks x {EXP.profiles['quick'].repetitions} repetitions"


def test_every_run_of_the_tool_is_pinned_to_the_cpus_given(tmp_path: Path) -> None:
    binary = tool(tmp_path)
    pinned = tmp_path / "pinned"
    binary.write_text(binary.read_text().replace(
        "else:\n", f"else:\n    open({str(pinned)!r}, 'a').write(repr(sorted(__import__('os')"
        ".sched_getaffinity(0))) + '\\n')\n", 1))
    last = sorted(os.sched_getaffinity(0))[-1:]
    process_times.measure(small(), "quick", binary, lambda line: None, last)
    runs = pinned.read_text().splitlines()
    assert len(runs) == 2 * EXP.profiles["quick"].repetitions and set(runs) == {repr(last)}


@pytest.mark.parametrize("changes, words", [
    ({"listed": "'not json'"}, "--list printed no JSON object on stdout"),
    ({"listed": "'[1]'"}, "--list printed no JSON object on stdout"),
    ({"render": "'garbage'"}, "printed no JSON object on stdout"),  # the first N of a shuffle
    ({"status": 3}, "failed with exit status 3: bvhlab-render: out of sorts"),
])
def test_a_tool_that_fails_or_prints_no_json_is_one_error(tmp_path: Path, changes: dict,
                                                          words: str) -> None:
    binary = tool(tmp_path, **changes)
    with pytest.raises(ExperimentError) as error:
        process_times.measure(small(), "quick", binary, lambda line: None)
    assert words in str(error.value) and str(binary) in str(error.value)
    assert "\n" not in str(error.value)
    assert error.value.exit_status == changes.get("status", 2)


def test_listed_builders_and_threads_make_one_benchmark_each_with_the_tools_options(
        tmp_path: Path) -> None:
    scale = load_experiment(HERE / "scale.json")
    args = {"spheres": [1, 10], "builders": ["homework", "pkd"], "threads": [2]}
    exp = replace(scale, profiles=scale.profiles | {
        "quick": replace(scale.profiles["quick"], args=args)})
    binary = tool(tmp_path, render='json.dumps({"builder": sys.argv[sys.argv.index("--builder")'
                                   ' + 1], "cutoff": 8, "build_seconds": 0.001})')
    seen = tmp_path / "argv"
    binary.write_text(binary.read_text().replace(
        "else:\n", f"else:\n    open({str(seen)!r}, 'a').write(' '.join(sys.argv[1:]) + '\\n')\n", 1))
    text = process_times.measure(exp, "quick", binary, lambda line: None)
    check_document(text, exp, "quick", "scale")
    names = [b["name"] for b in json.loads(text)["benchmarks"]]
    assert list(dict.fromkeys(names)) == process_times.benchmark_names(args) == [
        "BM_Process/builder:homework/threads:2/n:1", "BM_Process/builder:homework/threads:2/n:10",
        "BM_Process/builder:pkd/threads:2/n:1", "BM_Process/builder:pkd/threads:2/n:10"]
    # The tool's defaults hold: no homework breakpoint is forced on a listed builder.
    runs = seen.read_text().splitlines()
    assert all("--threads 2" in r and "--cutoff" not in r for r in runs)
    assert {r.split("--builder ")[1].split()[0] for r in runs} == {"homework", "pkd"}
    # What every run shared goes into the context, what differed into each label.
    data = json.loads(text)
    assert data["context"]["render_cutoff"] == "8" and "render_builder" not in data["context"]
    assert {b["label"] for b in data["benchmarks"]} == {"builder homework", "builder pkd"}
    assert int(data["context"]["memory_total_kb"]) > 0


def test_without_listed_options_a_run_is_the_homeworks_program(tmp_path: Path) -> None:
    seen = tmp_path / "argv"
    binary = tool(tmp_path)
    binary.write_text(binary.read_text().replace(
        "else:\n", f"else:\n    open({str(seen)!r}, 'a').write(' '.join(sys.argv[1:]) + '\\n')\n", 1))
    process_times.measure(small(), "quick", binary, lambda line: None)
    assert all("--cutoff 8" in r and "--builder" not in r for r in seen.read_text().splitlines())
