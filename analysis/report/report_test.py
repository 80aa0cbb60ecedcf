"""analysis.report end to end on the fixtures: every section, valid figures, numbers traced to
the fixture, nothing hard-coded, and failures that leave the previous report intact."""
from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
from matplotlib.figure import Figure

from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.load import homework
from analysis.report.__main__ import main as report_main
from analysis.tables import expected
from analysis.util import fmt

PNG = b"\x89PNG\r\n\x1a\n"
SCALE = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
IMAGES = ("render-10.png", "render-1000.png", "heatmap-homework-1000.png", "hierarchy-1000.png")


def _args(results: Path, out: Path, images: Path, machine: str = "vm") -> list[str]:
    return ["--results", str(results), "--machine", machine, "--profile", "quick", "--out", str(out),
            "--images", str(images), "--experiments", str(EXPERIMENTS)]


def _run(results: Path, out: Path, images: Path, capsys, machine: str = "vm") -> tuple[int, str]:
    code = report_main(_args(results, out, images, machine))
    return code, capsys.readouterr().err


@pytest.fixture(scope="module")
def made(tmp_path_factory) -> dict:
    """One report from a copy of the fixtures, with a few stand-in images."""
    root = tmp_path_factory.mktemp("report")
    results = root / "results"
    shutil.copytree(RESULTS, results)
    images = root / "images"
    images.mkdir()
    for name in IMAGES:
        fig = Figure(figsize=(1, 1))
        fig.add_subplot().plot([0, 1])
        fig.savefig(images / name)
    out = root / "reports" / "quick"
    assert report_main(_args(results, out, images)) == 0
    return {"root": root, "results": results, "images": images, "out": out,
            "md": (out / "report.md").read_text(), "html": (out / "report.html").read_text()}


def test_every_section_is_there(made):
    md = made["md"]
    for heading in ("## 1. Method", "## 2. The homework's table reproduced", "## 3. The experiments",
                    "## 4. The homework's claims", "## 5. Images", "## 6. Provenance",
                    "### Whole-process times"):
        assert heading in md
    for i in range(1, 12):
        assert f"### 3.{i} " in md
    assert "Not run" not in md.split("## 5. Images")[0] and "**Tuned breakpoint** (" in md
    for key in "abcdefghi":
        assert f"- **({key}) " in md
    assert "512x512 is our assumption" in md and "*debug* build" in md


def test_every_figure_is_a_png(made):
    links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", made["md"])
    figures = [l for l in links if l.startswith("figures/")]
    assert len(figures) == 19
    for name in ("embree", "modern_trees", "threads", "break_even", "rendering", "scale"):
        assert f"figures/{name}.png" in figures
    for link in links:
        path = (made["out"] / link).resolve()
        assert path.is_file(), link
        assert path.read_bytes()[:8] == PNG, link
        if link.startswith("figures/"):
            assert path.with_suffix(".svg").read_text().lstrip().startswith("<?xml"), link
    tables = {p.name for p in (made["out"] / "tables").iterdir()}
    assert {"build_modes.md", "embree.md", "modern_trees.md", "threads.md",
            "break_even.md", "rendering.md"} <= tables


def test_html_is_self_contained(made):
    html = made["html"]
    assert html.startswith("<!DOCTYPE html>")
    assert 'src="figures/' not in html and 'src="../' not in html
    assert html.count('src="data:image/png;base64,') == 19 + len(IMAGES)
    assert "<table>" in html


def test_html_has_a_table_of_contents_linking_every_section(made):
    html = made["html"]
    nav = html.split('<nav class="toc">')[1].split("</nav>")[0]
    ids = re.findall(r'<h[23] id="([^"]+)"', html)
    assert len(ids) > 12
    for heading_id in ids:
        assert f'href="#{heading_id}"' in nav, heading_id


def test_a_machine_without_results_reports_the_committed_ones(made, tmp_path, capsys):
    out = tmp_path / "out"
    code, err = _run(made["results"], out, made["images"], capsys, machine="elsewhere")
    assert code == 0
    assert err.strip().splitlines() == [
        "analysis.report: no results for machine elsewhere; reporting machine vm's committed results"]
    md = (out / "report.md").read_text()
    top = md.split("## 1. Method")[0]
    assert "machine `vm`'s committed results, not `elsewhere`'s" in top
    assert _rows(_section(md)) == _rows(_section(made["md"]))


def test_a_results_file_without_registries_is_one_line(made, tmp_path, capsys):
    results = tmp_path / "results"
    shutil.copytree(made["results"], results)
    path = results / "vm" / "quick" / "traversal.json"
    data = json.loads(path.read_text())
    del data["context"]["bvhlab_traversals"]
    path.write_text(json.dumps(data))
    code, err = _run(results, tmp_path / "out", made["images"], capsys)
    assert code == 2
    assert err.strip().splitlines() == [
        f"analysis.report: {path}: context lacks bvhlab_traversals (written before runs recorded their "
        "registries: measure it again)"]


def test_images_are_linked(made):
    md = made["md"]
    assert "(../../images/render-10.png)" in md
    assert "N = 1,000, homework" in md and "Images of the hierarchy" in md


def _medians(results: Path, host: str, experiment: str) -> dict[str, list[float]]:
    data = json.loads((results / host / "quick" / f"{experiment}.json").read_text())
    out: dict[str, list[float]] = {}
    for b in data["benchmarks"]:
        if b["run_type"] == "iteration":
            out.setdefault(b["run_name"], []).append(b["real_time"] * SCALE[b["time_unit"]])
    return out


def _section(md: str) -> str:
    return md.split("## 2. The homework's table reproduced")[1].split("## 3.")[0]


def _rows(text: str) -> dict[str, list[str]]:
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("| ") and re.fullmatch(r"[\d,]+", cells[0]):
            rows.setdefault(cells[0], cells[1:])
    return rows


def _expected_homework_rows(results: Path) -> dict[str, list[str]]:
    rows = {fmt.count(n): [f"{b} s", f"{t} s", f"{tot} s"] for n, b, t, tot in homework.TABLE_TEXT}
    for host in ("vm", "lab"):
        path = results / host / "quick" / "homework_table.json"
        ns = sorted({int(k.split("n:")[1].split("/")[0]) for k in _medians(results, host, "homework_table")})
        for n in ns:
            b = expected.estimate(expected.runs(
                path, f"BM_Build/builder:homework/cutoff:8/mode:cold/n:{n}/manual_time"))
            t = expected.estimate(expected.runs(
                path, f"BM_Trace/builder:homework/traversal:recursive/slab:williams/"
                      f"image:{homework.IMAGE}/n:{n}"))
            rows[fmt.count(n)] += [fmt.seconds_ci(*b), fmt.seconds_ci(*t), fmt.seconds(b[0] + t[0])]
        for n, *_ in homework.TABLE_TEXT:
            if n not in ns:
                rows[fmt.count(n)] += ["not run"] * 3
    return rows


def test_homework_numbers_trace_to_the_fixture(made):
    section = _section(made["md"])
    table = section.split("![")[0]
    assert _rows(table) == _expected_homework_rows(made["results"])
    path = made["results"] / "vm" / "quick" / "process_times.json"
    runs = [b for b in json.loads(path.read_text())["benchmarks"] if b["run_type"] == "iteration"]
    shown = _rows(section.split("### Whole-process times")[1])
    for n in sorted({int(b["run_name"].split("n:")[1]) for b in runs}):
        wall = expected.runs(path, f"BM_Process/n:{n}")
        cells = shown[fmt.count(n)]
        assert cells[0] == str(sum(map(len, wall.values())))
        assert cells[1] == fmt.seconds_ci(*expected.estimate(wall))


def test_changing_a_fixture_changes_the_report(made, tmp_path, capsys):
    results = tmp_path / "results"
    shutil.copytree(made["results"], results)
    path = results / "vm" / "quick" / "homework_table.json"
    data = json.loads(path.read_text())
    for b in data["benchmarks"]:
        if b["run_name"] == "BM_Trace/builder:homework/traversal:recursive/slab:williams/image:512/n:1000":
            b["real_time"] *= 7.0
    path.write_text(json.dumps(data))
    out = tmp_path / "out"
    assert _run(results, out, made["images"], capsys)[0] == 0
    md = (out / "report.md").read_text()
    assert _rows(_section(md).split("![")[0]) == _expected_homework_rows(results)
    assert _rows(_section(md))["1,000"] != _rows(_section(made["md"]))["1,000"]


def test_absent_experiments_are_not_run(made, tmp_path, capsys):
    results = tmp_path / "results"
    shutil.copytree(made["results"], results)
    for name in ("slab_test.json", "traversal.json", "process_times.json", "embree.json",
                 "modern_trees.json", "threads.json", "secondary.json", "scene_families.json"):
        (results / "vm" / "quick" / name).unlink()
    (results / "vm" / "tuned.json").unlink()
    out = tmp_path / "out"
    assert _run(results, out, tmp_path / "no-images", capsys)[0] == 0
    md = (out / "report.md").read_text()
    assert f"Not run: {results / 'vm' / 'quick' / 'slab_test.json'} is absent." in md
    assert f"Not run: {results / 'vm' / 'quick' / 'traversal.json'} is absent." in md
    for name in ("embree", "modern_trees", "threads", "secondary", "scene_families"):
        assert f"Not run: {results / 'vm' / 'quick' / name}.json is absent." in md
    assert "**Tuned breakpoint**: not run" in md
    assert md.count("**not tested yet**") == 6  # d, e, f, i, k, l
    assert not (out / "figures" / "traversal.png").exists()


def test_sections_beyond_the_homework_follow_the_fixture(made):
    md = made["md"]
    embree = md.split("### 3.8 Embree alongside")[1].split("### 3.9")[0]
    assert "**not measured**" in embree and "at the largest N measured (100,000)" in embree
    threads = md.split("### 3.10 Every core")[1].split("### 3.11")[0]
    secondary = md.split("### 3.11 Secondary rays")[1].split("### 3.12")[0]
    # Embree's goals need N = 10^6 and 10^7; the quick run measures the thread goals only.
    assert secondary.count("- [") == 6 and secondary.count("**not measured**") == 4
    assert "occlusion: bvhlab's fastest on one thread >= 1.8x on 2 threads" in secondary
    # One goal line per configuration: the builds of the homework tree, sweep and hybrid SAH and
    # the P-k-d tree, the homework's recursive trace, the packets', the two traces of the diffuse
    # rays; and the best-quality build's share on 2 threads, which needs N = 10^6.
    assert threads.count("- [") == 9 and "build speedup >= 1.8x on 2 cores (homework" in threads
    assert ("sah_hybrid build on 2 threads <= 0.55x its one-thread time at N = 1,000,000 — "
            "**not measured**") in threads
    modern = md.split("### 3.9 ")[1].split("### 3.10")[0]
    assert "The homework tree without boxes" in modern and "| 100,000 | pkd |" in modern
    assert "P-k-d single ray <= 1.5x the fastest BVH's single ray at N = 1,000,000" in modern
    assert "trace speedup >= 1.8x on 2 cores (sah_binned / packet16_avx512" in threads
    assert "secondary trace speedup >= 1.8x on 2 cores (sah_binned / packet16_avx512, 1 spp" \
        in threads
    scenes = md.split("### 3.12 Scene families and break-even")[1].split("## 4.")[0]
    assert "ground: lbvh never" in scenes and "sah_binned at k >= 2.9 spp" in scenes
    assert "against homework_bvh" in scenes
    assert "The realistic render, measured." in scenes and "figures/rendering.png" in scenes
    assert "homework_bvh ÷ sah_binned" in scenes.split("Verdict on (i)")[1]
    assert (made["out"] / "tables" / "break_even_same_traversal.md").is_file()
    assert "Spearman" in md and "- **(i) " in md and "homework ÷ sah_binned" in md


def _break_truncated(p: Path) -> str:
    f = p / "vm" / "quick" / "split_axis.json"
    f.write_text(f.read_text()[:5000])
    return str(f)


def _break_foreign(p: Path) -> str:
    f = p / "vm" / "quick" / "power_of_two.json"
    f.write_text(json.dumps({"tool": "something else", "values": [1, 2]}))
    return str(f)


def _break_missing(p: Path) -> str:
    f = p / "vm" / "quick" / "homework_table.json"
    data = json.loads(f.read_text())
    gone = "BM_Trace/builder:homework/traversal:recursive/slab:williams/image:512/n:100"
    data["benchmarks"] = [b for b in data["benchmarks"] if b["run_name"] != gone]
    f.write_text(json.dumps(data))
    return f"{f}: benchmark {gone} missing"


def _break_folder(p: Path) -> str:
    shutil.rmtree(p / "vm")
    return str(p / "vm" / "quick")


@pytest.mark.parametrize("breaker", [_break_truncated, _break_foreign, _break_missing,
                                     _break_folder])
def test_failures_leave_the_previous_report(made, tmp_path, capsys, breaker):
    results = tmp_path / "results"
    shutil.copytree(made["results"], results)
    out = tmp_path / "out"
    shutil.copytree(made["out"], out)
    before = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    named = breaker(results)
    code, err = _run(results, out, made["images"], capsys)
    assert code != 0
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("analysis.report: ") and named in lines[0]
    after = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert after == before
    # Only the lock, which stays as results/.measure.lock does: no temporary file or folder.
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] in ([], [".out.report.lock"])
