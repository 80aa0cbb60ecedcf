"""experiments/run.py against faults: every bad output a binary can give, every bad input, a
full disk, an experiment file that tries to write elsewhere or run another program. Each run
must end in one line and the right exit status, with the previous results file byte for byte
and no temporary file left. (Signals: runner_signal_test.py.)"""
from __future__ import annotations

import ast
import json
import os
from pathlib import Path

import pytest

from faults import fake_bench, sandbox
from faults.lab import (NAME, PROCESSES, REPETITIONS, REPO, Lab, make_lab, previous_kept,
                        quick_profile, refused, run)


@pytest.fixture
def lab(tmp_path: Path) -> Lab:
    return make_lab(tmp_path)


def test_a_good_output_replaces_the_previous_file_whole(lab: Lab) -> None:
    outcome = run(lab)
    assert outcome.status == 0, outcome.stderr
    lab.written()
    assert sorted(os.listdir(lab.results)) == [f"{NAME}.json"]
    assert len(lab.logged()) == PROCESSES
    assert f"wrote {lab.results / NAME}.json ({PROCESSES} processes, 0 run again)" in outcome.stderr


def test_a_bad_output_of_a_later_process_keeps_the_previous_file(lab: Lab) -> None:
    """The first process was good, the second is not: nothing of the first is written."""
    lab.fake(lab.good(), later=(fake_bench.bad_output("nan_real_time", NAME, REPETITIONS), "write"))
    refused(run(lab), 2, fake_bench.BAD_OUTPUTS["nan_real_time"][1],
            f"{lab.results / NAME}.json left as it was")
    assert len(lab.logged()) == 2
    previous_kept(lab)


@pytest.mark.parametrize("fault", sorted(fake_bench.BAD_OUTPUTS))
def test_a_bad_output_is_refused_and_the_previous_file_kept(lab: Lab, fault: str) -> None:
    lab.fake(fake_bench.bad_output(fault, NAME, REPETITIONS))
    line = refused(run(lab), 2, fake_bench.BAD_OUTPUTS[fault][1], str(lab.bin / f"bench_{NAME}"),
                   f"{lab.results / NAME}.json left as it was")
    assert line.startswith("run.py: ")
    previous_kept(lab)


@pytest.mark.parametrize("payload, status, mode, exit_status, words", [
    (None, 0, "write", 2, "it is empty"),  # wrote no results at all
    ("good", 3, "write", 3, "failed with exit status 3"),  # a failed verification
    ("good", 1, "write", 1, "failed with exit status 1"),
    ("good", -11, "write", 245, "failed with exit status 245"),  # sys.exit(-11): status 245
])
def test_a_binary_that_fails_keeps_its_status_and_the_previous_file(
        lab: Lab, payload: str | None, status: int, mode: str, exit_status: int, words: str) -> None:
    lab.fake(lab.good() if payload else None, status, mode)
    refused(run(lab), exit_status, words)
    previous_kept(lab)


def test_a_binary_killed_by_a_signal_exits_128_plus_it(lab: Lab) -> None:
    binary = lab.bin / f"bench_{NAME}"
    binary.write_text("#!/bin/sh\necho crashing >&2\nkill -SEGV $$\n")
    refused(run(lab), 139, "failed with exit status 139")
    previous_kept(lab)


def _directory(lab: Lab) -> None:
    (lab.bin / f"bench_{NAME}").unlink()
    (lab.bin / f"bench_{NAME}").mkdir()


def _not_executable(lab: Lab) -> None:
    (lab.bin / f"bench_{NAME}").chmod(0o644)


def _not_a_program(lab: Lab) -> None:
    (lab.bin / f"bench_{NAME}").write_bytes(b"\x7fELF\x02garbage")


def _link_out(lab: Lab) -> None:
    outside = lab.root / "elsewhere"
    outside.write_text("#!/bin/sh\nexit 0\n")
    outside.chmod(0o755)
    (lab.bin / f"bench_{NAME}").unlink()
    (lab.bin / f"bench_{NAME}").symlink_to(outside)


def _bad_build_file(lab: Lab) -> None:
    (lab.bin / "bvhlab_build.json").write_text("{ half")


@pytest.mark.parametrize("spoil, words", [
    (_directory, f"binary 'bench_{NAME}' is not a file in"),
    (_not_executable, "not executable"),
    (_not_a_program, "cannot run it: Exec format error"),
    (_link_out, "a link out of"),
    (_bad_build_file, "bvhlab_build.json: not readable JSON"),
], ids=lambda v: v.__name__.strip("_") if callable(v) else "")
def test_a_binary_that_cannot_be_run_is_one_line(lab: Lab, spoil, words: str) -> None:
    spoil(lab)
    refused(run(lab), 2, words)
    previous_kept(lab)
    assert lab.logged() == []


@pytest.mark.parametrize("text, words", [
    ("{ not json", "not valid JSON"),
    ("[1, 2]", "must be a JSON object"),
    ('{"name": "alpha"}', "missing field 'profiles'"),
    ("\udcff", "not UTF-8"),
])
def test_a_malformed_experiment_file_is_one_line(lab: Lab, text: str, words: str) -> None:
    lab.experiment.write_bytes(text.encode(errors="surrogateescape"))
    refused(run(lab), 2, str(lab.experiment), words)
    previous_kept(lab)


@pytest.mark.parametrize("changes, words", [
    ({"binary": None}, "missing field 'binary'"),
    ({"profiles": None}, "missing field 'profiles'"),
    ({"output": None}, "missing field 'output'"),
    ({"binary": "/bin/true"}, "field 'binary' must name a file of the build's bin folder"),
    ({"binary": "../elsewhere"}, "field 'binary' must name a file of the build's bin folder"),
    ({"output": "../alpha.json"}, "field 'output' must be a file name"),
])
def test_an_experiment_that_lacks_a_field_or_leaves_its_folders_is_refused(
        lab: Lab, changes: dict, words: str) -> None:
    lab.write_experiment(**changes)
    refused(run(lab), 2, str(lab.experiment), words)
    previous_kept(lab)
    assert lab.logged() == []


@pytest.mark.parametrize("flag", ["benchmark_out", "benchmark_out_format", "benchmark_format",
                                  "benchmark_repetitions"])
def test_an_experiment_cannot_set_google_benchmarks_flags(lab: Lab, flag: str) -> None:
    escape = lab.root / "escaped.json"
    profile = quick_profile({flag: [str(escape)]})
    lab.write_experiment(profiles={"full": profile | {"processes": 4}, "quick": profile})
    refused(run(lab), 2, f"'args.{flag}'")
    assert not escape.exists() and lab.logged() == []
    previous_kept(lab)


def test_the_binary_gets_one_output_flag_the_runners_own(lab: Lab) -> None:
    assert run(lab).status == 0
    argvs = [entry["argv"] for entry in lab.logged()]
    assert len(argvs) == PROCESSES
    for argv in argvs:
        outputs = [a for a in argv if a.startswith(("--benchmark_out", "--benchmark_format"))]
        assert len(outputs) == 2 and outputs[0].startswith("--benchmark_out=/dev/fd/")
        assert outputs[1] == "--benchmark_out_format=json"
        assert f"--benchmark_repetitions={REPETITIONS}" in argv


def test_the_runner_reaches_no_shell() -> None:
    """Every process the runner starts is given a list, never shell=True or a command string."""
    for path in sorted((REPO / "experiments").glob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if not isinstance(node, ast.Call):
                continue
            name = getattr(node.func, "attr", getattr(node.func, "id", ""))
            assert name not in ("system", "popen", "getoutput", "getstatusoutput"), path
            if name in ("run", "Popen", "call", "check_call", "check_output") and node.args:
                assert not isinstance(node.args[0], (ast.Constant, ast.JoinedStr)), (path, node.lineno)
            assert not any(k.arg == "shell" for k in node.keywords), (path, node.lineno)


def test_a_results_path_that_is_a_file_is_one_line(lab: Lab) -> None:
    target = lab.root / "a_file"
    target.write_text("not a folder")
    refused(run(lab, "--results", target), 2, str(target), "not a folder")
    assert target.read_text() == "not a folder"
    previous_kept(lab)


def test_a_results_path_that_is_a_dangling_link_is_one_line(lab: Lab) -> None:
    link = lab.root / "dangling"
    link.symlink_to(lab.root / "nowhere")
    refused(run(lab, "--results", link), 2, str(link), "symbolic link to nothing")
    assert not (lab.root / "nowhere").exists()


def test_a_results_path_under_a_file_is_one_line(lab: Lab) -> None:
    (lab.root / "a_file").write_text("x")
    refused(run(lab, "--results", lab.root / "a_file" / "results"), 2, "a part of its path is a file")


@pytest.mark.parametrize("where", ["missing", "a_file"])
def test_a_bin_folder_that_is_not_one_is_one_line(lab: Lab, where: str) -> None:
    (lab.root / "a_file").write_text("x")
    refused(run(lab, "--bin", lab.root / where), 2, str(lab.root / where), "no such folder of binaries")
    previous_kept(lab)


def test_a_bad_command_line_is_one_line(lab: Lab) -> None:
    refused(run(lab, "--no-such-option"), 2, "unrecognized arguments: --no-such-option")


def test_a_full_disk_keeps_the_previous_file(lab: Lab) -> None:
    # Bigger than the room left, so the results file cannot be written whole.
    doc = fake_bench.document(NAME, REPETITIONS)
    doc["context"]["padding"] = "x" * 200_000
    lab.fake(fake_bench.text(doc))
    outcome, files = sandbox.run_on_full_disk(lab.command(), lab.results, free_bytes=8192,
                                              env=lab.env())
    refused(outcome, 5, f"{lab.results / NAME}.json: cannot write", "previous file is left as it was")
    assert "No space left on device" in outcome.stderr or "File too large" in outcome.stderr
    previous_kept(lab, files)
    previous_kept(lab)  # and the real folder was not touched


def test_a_file_size_limit_keeps_the_previous_file(lab: Lab) -> None:
    doc = fake_bench.document(NAME, REPETITIONS)
    doc["context"]["padding"] = "x" * 8192
    lab.fake(fake_bench.text(doc))
    outcome = sandbox.run_with_file_limit(lab.command(), 4096, env=lab.env())
    refused(outcome, 5, f"{lab.results / NAME}.json: cannot write: File too large")
    previous_kept(lab)


def test_a_read_only_results_folder_keeps_the_previous_file(lab: Lab) -> None:
    outcome = sandbox.run_on_read_only(lab.command(), lab.results, env=lab.env())
    refused(outcome, 5, f"{lab.results / NAME}.json: cannot create a temporary file beside it")
    previous_kept(lab)


def test_a_stale_temporary_is_removed_by_the_next_run(lab: Lab) -> None:
    stale = lab.results / f".{NAME}.json.999999999.abcdefgh.tmp"  # a pid beyond pid_max: dead
    other = lab.results / f".tuned.json.{os.getppid()}.abcdefgh.tmp"  # a live writer's
    stale.write_text("half")
    other.write_text("being written")
    outcome = run(lab)
    assert outcome.status == 0, outcome.stderr
    assert f"removed {stale}" in outcome.stderr
    assert not stale.exists() and other.read_text() == "being written"
    lab.written()
    assert sorted(os.listdir(lab.results)) == sorted([f"{NAME}.json", other.name])


def test_a_committed_results_file_names_a_real_benchmark() -> None:
    """The stand-in's document has the shape of the real ones (a sanity check of the fake)."""
    real = json.loads((REPO / "results" / "vm" / "split_axis.json").read_text())
    keys = {k for e in real["benchmarks"] for k in e}
    fake = {k for e in fake_bench.document(NAME, 3)["benchmarks"] for k in e}
    assert {"name", "run_name", "run_type", "repetition_index", "real_time", "cpu_time",
            "time_unit"} <= keys & fake
    # One process writes aggregates; the runner's merge of them keeps repetitions only.
    assert "aggregate_name" in fake and "bvhlab_process" in keys and "aggregate_name" not in keys
