"""Where files live: the only module that knows the layout of results/ and reports/.

    results/HOST/EXPERIMENT.json          full profile
    results/HOST/quick/EXPERIMENT.json    quick profile
    results/HOST[/quick]/process_times.json
    results/HOST/tuned.json               the tuned cutoff, one per machine (the tools read it)
    reports/report.md, report.html, figures/NAME.png, tables/NAME.md, images/*.png
"""
from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
RESULTS = REPO / "results"
REPORTS = REPO / "reports"
IMAGES = REPORTS / "images"
PROFILES = ("full", "quick")
QUICK = "quick"
PROCESS_TIMES = "process_times.json"
TUNED = "tuned.json"
# Files in a host folder that are not Google Benchmark results.
NOT_EXPERIMENTS = (PROCESS_TIMES, TUNED)


def host_dir(results: Path, host: str, profile: str) -> Path:
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {PROFILES}, not {profile!r}")
    return results / host / QUICK if profile == QUICK else results / host


def results_file(results: Path, host: str, profile: str, experiment: str) -> Path:
    return host_dir(results, host, profile) / f"{experiment}.json"


def experiment_files(folder: Path) -> list[Path]:
    """The experiments' results files in a host folder (no hidden or temporary files)."""
    return sorted(
        p for p in folder.glob("*.json")
        if p.is_file() and not p.name.startswith(".") and p.name not in NOT_EXPERIMENTS
    )


def process_times_file(results: Path, host: str, profile: str) -> Path:
    return host_dir(results, host, profile) / PROCESS_TIMES


def tuned_file(results: Path, host: str, profile: str) -> Path:
    """One per machine, whatever the profile: the tools read it as their default cutoff."""
    return results / host / TUNED


def hosts(results: Path, profile: str) -> list[str]:
    """Every host under results/ that has results files of this profile."""
    if not results.is_dir():
        return []
    return sorted(
        d.name for d in results.iterdir()
        if d.is_dir() and not d.name.startswith(".")
        and host_dir(results, d.name, profile).is_dir()
        and experiment_files(host_dir(results, d.name, profile))
    )


def figures_dir(out: Path) -> Path:
    return out / "figures"


def tables_dir(out: Path) -> Path:
    return out / "tables"


def figure_path(out: Path, name: str) -> Path:
    return figures_dir(out) / f"{name}.png"


def table_path(out: Path, name: str) -> Path:
    return tables_dir(out) / f"{name}.md"


def report_md(out: Path) -> Path:
    return out / "report.md"


def report_html(out: Path) -> Path:
    return out / "report.html"


# What the report writes into its output folder; swapped in together when all succeeded.
GENERATED = ("figures", "tables", "report.html", "report.md")
