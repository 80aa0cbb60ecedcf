"""Where results live: the only module that knows the layout of results/ and experiments/.

    results/COMMITTED                        the machine whose results the repository commits
    results/MACHINE/EXPERIMENT.json          full profile (process_times.json among them)
    results/MACHINE/quick/EXPERIMENT.json    quick profile
    results/MACHINE/replicate/               every experiment measured again (make replicate)
    results/MACHINE/confirm/                 insertion_cutoff measured again to confirm a tuning
    results/MACHINE/quick/{replicate,confirm}/   the same for the quick profile
    results/MACHINE/tuned.json               the tuned cutoff, one per machine (the tools read it)
    experiments/EXPERIMENT.json              what each experiment measures
"""
from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parent.parent.parent
RESULTS = REPO / "results"
EXPERIMENTS = REPO / "experiments"
PROFILES = ("full", "quick")
QUICK = "quick"
PROCESS_TIMES = "process_times"
TUNED = "tuned.json"
COMMITTED = "COMMITTED"
REPLICATE = "replicate"
CONFIRM = "confirm"
# Files in a machine folder that are not benchmark results of the experiments.
NOT_EXPERIMENTS = (TUNED, f"{PROCESS_TIMES}.json")


def machine_dir(results: Path, machine: str, profile: str) -> Path:
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {PROFILES}, not {profile!r}")
    return results / machine / QUICK if profile == QUICK else results / machine


def replicate_dir(results: Path, machine: str, profile: str) -> Path:
    """A second, later measurement of every experiment, kept apart from the first."""
    return machine_dir(results, machine, profile) / REPLICATE


def confirm_dir(results: Path, machine: str, profile: str) -> Path:
    """insertion_cutoff measured again in fresh processes, to test the breakpoint the sweep
    chose on data that did not choose it."""
    return machine_dir(results, machine, profile) / CONFIRM


def results_file(results: Path, machine: str, profile: str, experiment: str) -> Path:
    return machine_dir(results, machine, profile) / f"{experiment}.json"


def experiment_files(folder: Path) -> list[Path]:
    """The experiments' results files in a machine folder (no hidden or temporary files)."""
    return sorted(
        p for p in folder.glob("*.json")
        if p.is_file() and not p.name.startswith(".") and p.name not in NOT_EXPERIMENTS
    )


def process_times_file(results: Path, machine: str, profile: str) -> Path:
    return results_file(results, machine, profile, PROCESS_TIMES)


def tuned_file(results: Path, machine: str) -> Path:
    """One per machine, whatever the profile: the tools read it as their default cutoff."""
    return results / machine / TUNED


def has_results(results: Path, machine: str, profile: str) -> bool:
    folder = machine_dir(results, machine, profile)
    return folder.is_dir() and bool(experiment_files(folder))


def machines(results: Path, profile: str) -> list[str]:
    """Every machine under results/ that has results files of this profile."""
    if not results.is_dir():
        return []
    return sorted(d.name for d in results.iterdir()
                  if d.is_dir() and not d.name.startswith(".") and has_results(results, d.name, profile))


def experiment_file(experiments: Path, experiment: str) -> Path:
    return experiments / f"{experiment}.json"
