"""The report against broken inputs: each run ends in one line naming the file, a non-zero exit
(2 bad input, 5 a file it could not read), the previous report as it was, byte for byte, and no
temporary file left; a results file of an unknown experiment is left out with a warning."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import pytest

from faults.report_case import (EXPERIMENTS, PROG, assert_one_line, command, craft_results,
                                edit_runs, environment, results_file, run, temporaries, tree,
                                without_lock)

NOBODY = 65534


@dataclass
class Case:
    results: Path
    experiments: Path
    reports: Path
    out: Path
    cmd: list[str]


@pytest.fixture(scope="module")
def made(tmp_path_factory) -> Path:
    """A results folder and the report made from it: the previous report of every case."""
    root = tmp_path_factory.mktemp("made")
    results = craft_results(root)
    outcome = run(command(results, root / "reports" / "quick"))
    assert outcome.status == 0, outcome.stderr
    return root


def _case(made: Path, root: Path) -> Case:
    shutil.copytree(made / "results", root / "results")
    shutil.copytree(made / "reports" / "quick", root / "reports" / "quick")
    shutil.copytree(EXPERIMENTS, root / "experiments")
    out = root / "reports" / "quick"
    return Case(root / "results", root / "experiments", root / "reports", out,
                command(root / "results", out, root / "experiments"))


@pytest.fixture
def case(made: Path, tmp_path: Path) -> Case:
    return _case(made, tmp_path)


def _set(key: str, value: object) -> Callable[[dict], None]:
    return lambda run_: run_.update({key: value})


def _times(experiment: str, key: str, value: object, shown: str, every: bool = False,
           machine: str = "vm") -> Callable[[Case], tuple[int, list[str]]]:
    def breaker(c: Case) -> tuple[int, list[str]]:
        f = results_file(c.results, experiment, machine)
        name = edit_runs(f, _set(key, value), every)
        return 2, [str(f), f"benchmark {name}: ", shown]
    return breaker


def _missing_time(c: Case) -> tuple[int, list[str]]:
    f = results_file(c.results, "partition_vs_sort")
    name = edit_runs(f, lambda run_: run_.pop("real_time"))
    return 2, [str(f), name, "'real_time' is missing"]


def _write(experiment: str, data: bytes, shown: str) -> Callable[[Case], tuple[int, list[str]]]:
    def breaker(c: Case) -> tuple[int, list[str]]:
        f = results_file(c.results, experiment)
        f.write_bytes(data if data else f.read_bytes()[:3000])
        return 2, [str(f), shown]
    return breaker


def _tuned(c: Case) -> tuple[int, list[str]]:
    f = c.results / "vm" / "tuned.json"
    f.write_text('{"bvhlab_schema": "1", "kind": "tuned_cutoff", "cutoff": ')
    return 2, [str(f), "not valid JSON"]


def _spec(change: Callable[[Path], None]) -> Callable[[Case], tuple[int, list[str]]]:
    # The file is named; what is said of it is the experiment files' reader's to word.
    def breaker(c: Case) -> tuple[int, list[str]]:
        f = c.experiments / "homework_table.json"
        change(f)
        return 2, [f"{PROG}{f}: "]
    return breaker


def _drop_profiles(f: Path) -> None:
    data = json.loads(f.read_text())
    del data["profiles"]
    f.write_text(json.dumps(data))


def _swap_arg(c: Case, flag: str, value: Path) -> None:
    c.cmd[c.cmd.index(flag) + 1] = str(value)


def _no_results(c: Case) -> tuple[int, list[str]]:
    _swap_arg(c, "--results", c.results.parent / "nowhere")
    return 2, [f"{c.results.parent / 'nowhere'}: no such results folder"]


def _results_a_file(c: Case) -> tuple[int, list[str]]:
    shutil.rmtree(c.results)
    c.results.write_text("not a folder\n")
    return 2, [f"{c.results}: no such results folder"]


def _no_machine_folder(c: Case) -> tuple[int, list[str]]:
    shutil.rmtree(c.results / "vm")
    return 2, [f"{c.results / 'vm' / 'quick'}: no such results folder"]


def _no_experiments(c: Case) -> tuple[int, list[str]]:
    _swap_arg(c, "--experiments", c.experiments / "nowhere")
    return 2, [f"{c.experiments / 'nowhere'}: no such folder of experiment files"]


def _out_a_file(c: Case) -> tuple[int, list[str]]:
    f = c.reports / "report-file"
    f.write_text("an existing file\n")
    _swap_arg(c, "--out", f)
    return 2, [f"{f}: exists and is not a folder"]


def _out_under_a_file(c: Case) -> tuple[int, list[str]]:
    _swap_arg(c, "--out", c.out / "report.md" / "inner")
    return 2, [f"{c.out / 'report.md'}: exists and is not a folder"]


def _bad_option(c: Case) -> tuple[int, list[str]]:
    _swap_arg(c, "--profile", Path("slow"))
    return 2, ["argument --profile: invalid choice: 'slow'"]


BREAKERS = {
    "nan": _times("homework_table", "real_time", float("nan"), "'real_time' is nan"),
    "inf": _times("homework_table", "cpu_time", float("inf"), "'cpu_time' is inf"),
    "minus_inf": _times("partition_vs_sort", "real_time", float("-inf"), "'real_time' is -inf"),
    "negative": _times("partition_vs_sort", "real_time", -2.5, "'real_time' is -2.5"),
    "zero": _times("homework_table", "cpu_time", 0, "'cpu_time' is 0"),
    "null": _times("homework_table", "real_time", None, "'real_time' is null"),
    "text": _times("homework_table", "real_time", "fast", '\'real_time\' is "fast"'),
    "missing": _missing_time,
    "all_nan": _times("homework_table", "real_time", float("nan"), "'real_time' is nan", every=True),
    "all_nan_process": _times("process_times", "real_time", float("nan"), "nan", every=True),
    "other_machine_nan": _times("homework_table", "real_time", float("nan"), "nan",
                                machine="lab"),
    "counter_nan": _times("power_of_two", "box_tests_per_ray", float("nan"),
                          "'box_tests_per_ray' is nan"),
    "counter_inf": _times("power_of_two", "sah_cost", float("inf"), "'sah_cost' is inf"),
    "counter_negative": _times("process_times", "user_seconds", -0.25,
                               "'user_seconds' is -0.25"),
    "truncated": _write("homework_table", b"", "not valid JSON"),
    "empty": _write("power_of_two", b" ", "not valid JSON"),
    "binary": _write("partition_vs_sort", b"\xff\xfe\x00\x81", "not UTF-8"),
    "a_list": _write("power_of_two", b"[1, 2, 3]", "not Google Benchmark JSON"),
    "tuned_truncated": _tuned,
    "spec_truncated": _spec(lambda f: f.write_text(f.read_text()[:40])),
    "spec_binary": _spec(lambda f: f.write_bytes(b"\x80\x81{}")),
    "spec_no_profiles": _spec(_drop_profiles),
    "spec_a_folder": _spec(lambda f: (f.unlink(), f.mkdir())),
    "no_results": _no_results,
    "results_a_file": _results_a_file,
    "no_machine_folder": _no_machine_folder,
    "no_experiments": _no_experiments,
    "out_a_file": _out_a_file,
    "out_under_a_file": _out_under_a_file,
    "bad_option": _bad_option,
}


@pytest.mark.parametrize("fault", sorted(BREAKERS))
def test_a_broken_input_leaves_the_previous_report(case: Case, fault: str) -> None:
    status, named = BREAKERS[fault](case)
    before = tree(case.reports)
    outcome = run(case.cmd)
    assert_one_line(outcome, status, *named)
    after = tree(case.reports)
    assert temporaries(after) == []
    assert without_lock(after) == before
    assert outcome.stdout == ""


def _provenance_files(out: Path) -> str:
    return (out / "report.md").read_text().split("## 6. Provenance")[1]


@pytest.mark.parametrize("machine", ["vm", "lab"])
def test_a_results_file_of_an_unknown_experiment_is_left_out_with_a_warning(
        case: Case, machine: str) -> None:
    stray = results_file(case.results, "retired_experiment", machine)
    shutil.copy2(results_file(case.results, "homework_table", machine), stray)
    outcome = run(case.cmd)
    assert outcome.status == 0, outcome.stderr
    assert outcome.message_lines == [
        f"analysis.report: warning: {stray}: no experiment file "
        f"{case.experiments / 'retired_experiment.json'}; left out"]
    assert "retired_experiment" not in (case.out / "report.md").read_text()
    assert "homework_table.json" in _provenance_files(case.out)
    assert temporaries(tree(case.reports)) == []


@pytest.fixture
def unprivileged(made: Path):
    """A case in a folder of its own that user nobody may use, and the command run as nobody
    (root reads any file, so an unreadable one needs another user); as is when not root."""
    root = Path(tempfile.mkdtemp(prefix="bvhlab-report-faults-"))
    try:
        c = _case(made, root)
        (root / "mpl").mkdir()
        if os.geteuid() == 0:
            subprocess.run(["chown", "-R", f"{NOBODY}:{NOBODY}", str(root)], check=True)
            c.cmd = ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
                     *c.cmd]
        os.chmod(root, 0o755)
        yield c
    finally:
        shutil.rmtree(root)


def _unreadable_folder(c: Case) -> Path:
    return c.results / "vm" / "quick"


def _unreadable_machine(c: Case) -> Path:
    return c.results / "lab"


def _unreadable_file(c: Case) -> Path:
    return results_file(c.results, "power_of_two")


def _unreadable_results(c: Case) -> Path:
    return c.results


@pytest.mark.parametrize("target", [_unreadable_folder, _unreadable_machine, _unreadable_file,
                                    _unreadable_results])
def test_an_unreadable_results_folder_or_file_is_one_line(unprivileged: Case, target) -> None:
    c = unprivileged
    path = target(c)
    before = tree(c.reports)
    os.chmod(path, 0)
    try:
        outcome = run(c.cmd, environment(MPLCONFIGDIR=str(c.reports.parent / "mpl"),
                                         HOME=str(c.reports.parent)))
    finally:
        os.chmod(path, 0o755)
    assert_one_line(outcome, 5, f"{path}: cannot be read (Permission denied)")
    after = tree(c.reports)
    assert temporaries(after) == []
    assert without_lock(after) == before
