"""analysis.report's command line: every way it can fail ends in one line `analysis.report: ...`
and the exit status of its kind, before anything is written when the command line is wrong."""
from __future__ import annotations

from pathlib import Path

import pytest

from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.load.errors import LoadError, ReadError
from analysis.report import __main__ as report

PROG = "analysis.report: "


def _args(tmp_path: Path, **change: str) -> list[str]:
    args = {"--results": str(RESULTS), "--machine": "vm", "--profile": "quick",
            "--out": str(tmp_path / "reports"), "--images": str(tmp_path / "images"),
            "--experiments": str(EXPERIMENTS)}
    args.update(change)
    return [x for kv in args.items() for x in kv]


def _one_line(capsys, status: int, code: int) -> str:
    err = capsys.readouterr().err
    assert status == code, err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith(PROG), err
    return lines[0]


def test_an_out_that_is_a_file_is_refused_before_anything(tmp_path, capsys):
    (tmp_path / "file").write_text("mine\n")
    status = report.main(_args(tmp_path, **{"--out": str(tmp_path / "file")}))
    line = _one_line(capsys, status, 2)
    assert line == f"{PROG}{tmp_path / 'file'}: exists and is not a folder, so no report can be " \
                   f"written in {tmp_path / 'file'}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]
    assert (tmp_path / "file").read_text() == "mine\n"


def test_a_missing_folder_of_experiment_files(tmp_path, capsys):
    status = report.main(_args(tmp_path, **{"--experiments": str(tmp_path / "none")}))
    assert _one_line(capsys, status, 2).endswith(f"{tmp_path / 'none'}: no such folder of "
                                                 "experiment files")


def test_a_bad_option_is_one_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        report.main([*_args(tmp_path), "--colour", "red"])
    assert "unrecognized arguments: --colour red" in _one_line(capsys, e.value.code, 2)


def _failing(error: BaseException):
    def make_report(*args, **kwargs):
        raise error
    return make_report


@pytest.mark.parametrize("error, code, line", [
    (LoadError("results/vm/x.json: benchmark B has real_time nan"), 2,
     "results/vm/x.json: benchmark B has real_time nan"),
    (ReadError("results/vm: cannot be read (Permission denied)"), 5,
     "results/vm: cannot be read (Permission denied)"),
    (OSError(28, "No space left on device", "reports/.x/report.md"), 5,
     "reports/.x/report.md: No space left on device"),
    (OSError(18, "Invalid cross-device link", "a", None, "b"), 5,
     "a -> b: Invalid cross-device link"),
    (OSError("reports/report.md: cannot write: Disk quota exceeded"), 5,
     "reports/report.md: cannot write: Disk quota exceeded"),
    (MemoryError(), 4, "out of memory; {out} is left as it was"),
    (KeyboardInterrupt(), 130, "interrupted; {out} is left as it was"),
    (report.Terminated(), 143, "interrupted; {out} is left as it was"),
    (ValueError("a bug\nover two lines"), 1, "internal error: ValueError: a bug over two lines"),
])
def test_each_failure_is_one_line_and_its_status(tmp_path, capsys, monkeypatch, error, code, line):
    monkeypatch.setattr(report, "make_report", _failing(error))
    status = report.main(_args(tmp_path))
    assert _one_line(capsys, status, code) == PROG + line.format(out=tmp_path / "reports")
