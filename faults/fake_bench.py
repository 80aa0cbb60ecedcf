"""Stand-ins for benchmark binaries: small scripts that print what a test tells them, so the
runner meets every output a binary could give. `document` is what a good binary writes with
--benchmark_repetitions=R (two benchmarks, each R runs and its mean, median, stddev and cv);
`BAD_OUTPUTS` are the ways it can go wrong, each with words the runner's refusal must say."""
from __future__ import annotations

import copy
import json
import math
import textwrap
from collections.abc import Callable
from pathlib import Path

NAMES = ("BM_Build/n:10", "BM_Build/n:100")
AGGREGATES = {"mean": 1.1, "median": 1.1, "stddev": 0.1, "cv": 0.09}
ARGS = {"spheres": [10, 100]}  # what the lab's experiment files ask, and the stand-ins record


def document(experiment: str, repetitions: int) -> dict:
    entries: list[dict] = []
    for index, name in enumerate(NAMES):
        common = {"run_name": name, "family_index": 0, "per_family_instance_index": index,
                  "repetitions": repetitions, "threads": 1, "time_unit": "ms"}
        for r in range(repetitions):
            entries.append({"name": name, "run_type": "iteration", "repetition_index": r,
                            "iterations": 10, "real_time": 1.0 + r / 10, "cpu_time": 1.0 + r / 10,
                            "nodes": 7.0, "misses": 0.0} | common)
        for aggregate, value in AGGREGATES.items():
            spread = aggregate in ("stddev", "cv")
            entries.append({"name": f"{name}_{aggregate}", "run_type": "aggregate",
                            "aggregate_name": aggregate,
                            "aggregate_unit": "percentage" if aggregate == "cv" else "time",
                            "iterations": repetitions, "real_time": value, "cpu_time": value,
                            "nodes": 0.0 if spread else 7.0,
                            "misses": math.nan if aggregate == "cv" else 0.0} | common)
    recorded = json.dumps({k: [str(v) for v in vs] for k, vs in ARGS.items()})
    return {"context": {"bvhlab_experiment": experiment, "bvhlab_profile": "quick",
                        "bvhlab_args": recorded},
            "benchmarks": entries}


def text(doc: object) -> bytes:
    """As Google Benchmark writes it: NaN and Infinity as bare words."""
    return json.dumps(doc, indent=2).encode()


def _first(doc: dict, run_type: str = "iteration", aggregate: str | None = None) -> dict:
    return next(e for e in doc["benchmarks"] if e["run_type"] == run_type
                and e.get("aggregate_name") == aggregate)


def _set(field: str, value: object, run_type: str = "iteration",
         aggregate: str | None = None) -> Callable[[dict], object]:
    def change(doc: dict) -> dict:
        _first(doc, run_type, aggregate)[field] = value
        return doc
    return change


def _drop(field: str) -> Callable[[dict], object]:
    def change(doc: dict) -> dict:
        del _first(doc)[field]
        return doc
    return change


def _remove(pick: Callable[[dict], bool]) -> Callable[[dict], object]:
    def change(doc: dict) -> dict:
        doc["benchmarks"].remove(next(e for e in doc["benchmarks"] if pick(e)))
        return doc
    return change


def _extra_median(doc: dict) -> dict:
    doc["benchmarks"].append(copy.deepcopy(_first(doc, "aggregate", "median")))
    return doc


def _same_index(doc: dict) -> dict:
    doc["benchmarks"][1]["repetition_index"] = 0
    return doc


def _failed(doc: dict) -> dict:
    _first(doc).update(error_occurred=True, error_message="variant disagrees")
    return doc


B = NAMES[0]
# name: (the output, as a document to change or bytes, and what the refusal must name)
BAD_OUTPUTS: dict[str, tuple[Callable[[dict], object] | bytes, str]] = {
    "nan_real_time": (_set("real_time", math.nan), f"{B}: 'real_time' is nan"),
    "inf_cpu_time": (_set("cpu_time", math.inf), f"{B}: 'cpu_time' is inf"),
    "negative_real_time": (_set("real_time", -1.5), f"{B}: 'real_time' is -1.5"),
    "zero_cpu_time": (_set("cpu_time", 0), f"{B}: 'cpu_time' is 0"),
    "text_real_time": (_set("real_time", "1.0"), f"{B}: 'real_time' is \"1.0\""),
    "missing_real_time": (_drop("real_time"), f"{B}: 'real_time' is missing"),
    "nan_mean": (_set("real_time", math.nan, "aggregate", "mean"), f"{B}_mean: 'real_time' is nan"),
    "negative_stddev": (_set("cpu_time", -0.1, "aggregate", "stddev"), f"{B}_stddev: 'cpu_time'"),
    "nan_counter": (_set("nodes", math.nan), f"{B}: 'nodes' is nan"),
    "inf_counter": (_set("nodes", -math.inf), f"{B}: 'nodes' is -inf"),
    "negative_counter": (_set("nodes", -3), f"{B}: 'nodes' is -3"),
    "nan_cv_of_nonzero_counter": (_set("nodes", math.nan, "aggregate", "cv"), f"{B}_cv: 'nodes' is nan"),
    "unknown_time_unit": (_set("time_unit", "fortnights"), f"{B}: 'time_unit' must be one of"),
    "missing_time_unit": (_drop("time_unit"), f"{B}: 'time_unit' must be one of"),
    "missing_repetition": (_remove(lambda e: e["name"] == B), f"{B} has 2 repetitions, not 3"),
    "repeated_repetition": (_same_index, f"{B}: 'repetition_index' is not each of 0 to 2"),
    "missing_aggregate": (_remove(lambda e: e["name"] == f"{B}_stddev"), f"{B} has 0 'stddev' aggregates"),
    "doubled_aggregate": (_extra_median, f"{B} has 2 'median' aggregates"),
    "error_occurred": (_failed, f"{B}: failed: variant disagrees"),
    "wrong_experiment": (lambda d: d | {"context": {"bvhlab_experiment": "other"}}, "names experiment 'other'"),
    "no_recorded_args": (lambda d: d | {"context": {"bvhlab_experiment": d["context"]["bvhlab_experiment"]}},
                         "context lacks bvhlab_args"),
    "other_args": (lambda d: d | {"context": d["context"] | {"bvhlab_args": '{"spheres": ["10"]}'}},
                   "measured with --spheres 10, but the experiment file asks for 10,100"),
    "no_context": (lambda d: {"benchmarks": d["benchmarks"]}, "no 'context' object"),
    "no_benchmarks": (lambda d: d | {"benchmarks": []}, "no 'benchmarks' list"),
    "json_array": (lambda d: d["benchmarks"], "no 'context' object"),
    "garbage": (b"\x7fELF this is not json", "not a complete JSON results file"),
    "not_utf8": (b'{"context": "\xff\xfe"}', "not a complete JSON results file"),
    "truncated": (b'{"context": {}, "benchmarks": [{"name": "BM_Bu', "not a complete JSON results file"),
    "empty": (b"", "it is empty"),
}


def bad_output(fault: str, experiment: str, repetitions: int) -> bytes:
    made, _ = BAD_OUTPUTS[fault]
    if isinstance(made, bytes):
        return made
    return text(made(document(experiment, repetitions)))


SCRIPT = textwrap.dedent("""\
    #!/usr/bin/python3
    import os, signal, subprocess, sys, time
    PAYLOAD, STATUS, MODE, LATER = {payload!r}, {status!r}, {mode!r}, {later!r}
    flags = dict(a[2:].split("=", 1) for a in sys.argv[1:] if "=" in a)
    seen = os.environ.get("FAKE_SEEN")
    if seen:  # what it was asked to do, and who it is, for the test to look at
        with open(seen, "a") as f:
            f.write(repr({{"argv": sys.argv, "pid": os.getpid(), "ppid": os.getppid()}}) + "\\n")
    if seen and LATER is not None and len(open(seen).readlines()) > 1:
        PAYLOAD, MODE = LATER  # the runner's second run of it, or a later one
    signal.signal(signal.SIGINT, signal.SIG_DFL)  # dies of it quietly, as a C++ binary does
    print("timing 2 benchmarks x 3 repetitions, in random order", file=sys.stderr, flush=True)
    if MODE == "stubborn":
        for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
            signal.signal(s, signal.SIG_IGN)
    if MODE == "parent":
        kid = subprocess.Popen(["sleep", "1000"])
        with open(seen, "a") as f:
            f.write(repr({{"argv": ["sleep"], "pid": kid.pid, "ppid": os.getpid()}}) + "\\n")
    if MODE in ("sleep", "stubborn", "parent"):
        print("fake: sleeping", file=sys.stderr, flush=True)
        time.sleep(1000)
    if PAYLOAD is not None:
        with open(flags["benchmark_out"], "wb") as out:
            out.write(PAYLOAD)
    print("  [6/6 repetitions, 2/2 benchmarks done]", file=sys.stderr, flush=True)
    sys.exit(STATUS)
    """)


def install(bin_dir: Path, name: str, payload: bytes | None, status: int = 0,
            mode: str = "write", later: tuple[bytes | None, str] | None = None) -> Path:
    """Writes the stand-in `bin_dir/name`: it writes `payload` to --benchmark_out (nothing if
    None) and exits `status`; mode "sleep" sleeps first, "stubborn" ignores SIGTERM too,
    "parent" starts a `sleep` child first. $FAKE_SEEN names a file it logs its argv and pid in;
    `later`, if given, is the payload and mode of every run of it but the first it logged."""
    bin_dir.mkdir(parents=True, exist_ok=True)
    binary = bin_dir / name
    binary.write_text(SCRIPT.format(payload=payload, status=status, mode=mode, later=later))
    binary.chmod(0o755)
    return binary
