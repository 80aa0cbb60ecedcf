"""Experiment files: every shipped one is valid; a broken one is refused in one line, exit 2."""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from spec import ExperimentError, load_experiment  # noqa: E402

SHIPPED = sorted(HERE.glob("*.json"))
GOOD = json.loads((HERE / "homework_table.json").read_text())


def run_py(*args: str) -> subprocess.CompletedProcess:
    """run.py with a lock of its own, so a test never waits for a measurement on this machine."""
    lock = Path(tempfile.gettempdir()) / "bvhlab-spec-test.lock"
    return subprocess.run(["/usr/bin/python3", str(HERE / "run.py"), *args, "--lock", str(lock)],
                          capture_output=True, text=True)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_experiment_files_are_valid(path: Path) -> None:
    exp = load_experiment(path)
    assert exp.name == path.stem
    assert exp.profiles["full"].processes >= 4 and exp.profiles["full"].repetitions >= 2
    assert exp.profiles["quick"].processes >= 2 and exp.profiles["quick"].repetitions >= 2


def write(tmp_path: Path, obj: object, name: str = "homework_table") -> Path:
    path = tmp_path / f"{name}.json"
    if isinstance(obj, bytes):
        path.write_bytes(obj)
    else:
        path.write_text(obj if isinstance(obj, str) else json.dumps(obj))
    return path


def broken(**changes: object) -> dict:
    obj = json.loads(json.dumps(GOOD))
    for dotted, value in changes.items():
        *parents, last = dotted.split("__")
        target = obj
        for p in parents:
            target = target[p]
        if value is None:
            del target[last]
        else:
            target[last] = value
    return obj


@pytest.mark.parametrize("obj, words", [
    ("{ not json", "not valid JSON"),
    ([1, 2], "must be a JSON object"),
    (broken(binary=None), "missing field 'binary'"),
    (broken(name="other"), "field 'name' is 'other'"),
    (broken(profiles__full__repetitions=1), "profiles.full: field 'repetitions' must be at least 2"),
    (broken(profiles__full__processes=1), "profiles.full: field 'processes' must be at least 4"),
    (broken(profiles__quick__processes=None), "profiles.quick: missing field 'processes'"),
    (broken(profiles__quick__repetitions="three"), "field 'repetitions' must be int"),
    (broken(profiles__quick__min_time=0), "field 'min_time' must be positive"),
    (broken(profiles__quick=None), "missing field 'quick'"),
    (broken(profiles__full__args={"spheres": []}), "field 'args.spheres' must be a non-empty list"),
    (broken(output="../elsewhere.json"), "field 'output' must be a file name"),
    (broken(kind="shell"), "field 'kind' must be one of"),
    (broken(kind=["benchmark"]), "field 'kind' must be one of"),
    (b'{"name": "\xff"}', "not valid JSON (not UTF-8 at byte 10)"),
    ("[" * 100000, "not valid JSON"),
    # What reaches the binary's command line: Google Benchmark's flags are the runner's.
    (broken(profiles__quick__args={"benchmark_out": ["/tmp/x.json"]}), "'args.benchmark_out' is Google Benchmark's"),
    (broken(profiles__full__args={"benchmark_format": ["json"]}), "'args.benchmark_format' is Google Benchmark's"),
    (broken(profiles__quick__args={"Benchmark_out": ["x"]}), "'args.Benchmark_out' is not a flag name"),
    (broken(profiles__quick__args={"spheres=1 --benchmark_out": [1]}), "is not a flag name"),
    (broken(profiles__quick__args={"modes": ["warm,cold"]}), "'warm,cold' is not a name"),
    (broken(profiles__quick__args={"modes": ["warm --benchmark_out=x"]}), "is not a name"),
    (broken(binary="/bin/sh"), "field 'binary' must name a file of the build's bin folder, not the path '/bin/sh'"),
    (broken(binary="../../bin/sh"), "field 'binary' must name a file"),
    (broken(binary=".."), "field 'binary' must name a file"),
    (broken(output=".hidden.json"), "field 'output' must be a file name"),
    (broken(profiles__quick__min_time=float("nan")), "field 'min_time' must be a finite number"),
    (broken(profiles__quick__min_time=float("inf")), "field 'min_time' must be a finite number"),
    (broken(description="two\nlines"), "field 'description' must be one line"),
    (broken(filter=[".*"]), "field 'filter' must be str"),
])
def test_a_broken_file_is_named_with_its_field(tmp_path: Path, obj: object, words: str) -> None:
    path = write(tmp_path, obj)
    with pytest.raises(ExperimentError, match=None) as error:
        load_experiment(path)
    assert str(path) in str(error.value) and words in str(error.value)
    result = run_py(str(path), "--check", "--results", str(tmp_path))
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and words in result.stderr


def test_a_folder_given_as_an_experiment_file_is_refused(tmp_path: Path) -> None:
    result = run_py(str(tmp_path), "--check", "--results", str(tmp_path))
    assert result.returncode == 2
    assert result.stderr == f"run.py: {tmp_path}: not an experiment file (not a regular file)\n"


def test_the_shipped_files_give_the_binary_only_its_own_flags() -> None:
    for path in SHIPPED:
        for profile in load_experiment(path).profiles.values():
            assert not any(key.startswith("benchmark") for key in profile.args), path


def test_an_unknown_experiment_is_refused(tmp_path: Path) -> None:
    result = run_py(str(tmp_path / "no_such.json"), "--results", str(tmp_path))
    assert result.returncode == 2 and "no such experiment file" in result.stderr


def test_a_missing_binary_is_refused_and_nothing_is_written(tmp_path: Path) -> None:
    path = write(tmp_path, broken(binary="bench_missing"))
    result = run_py(str(path), "--profile", "quick", "--bin", str(tmp_path), "--results",
                    str(tmp_path / "results"))
    assert result.returncode == 2 and "binary 'bench_missing' not found" in result.stderr
    assert not list((tmp_path / "results").glob("*.json"))


def test_a_failing_run_keeps_the_previous_results(tmp_path: Path) -> None:
    fake = tmp_path / "bench_fails"
    fake.write_text("#!/bin/sh\necho 'half a file' > \"${1#--benchmark_out=}\"\nexit 3\n")
    fake.chmod(0o755)
    results = tmp_path / "results"
    results.mkdir()
    (results / "homework_table.json").write_text('{"previous": true}')
    path = write(tmp_path, broken(binary="bench_fails"))
    result = run_py(str(path), "--profile", "quick", "--bin", str(tmp_path), "--results", str(results))
    assert result.returncode == 3 and "failed with exit status 3" in result.stderr
    assert json.loads((results / "homework_table.json").read_text()) == {"previous": True}
    assert [p.name for p in results.iterdir()] == ["homework_table.json"]
