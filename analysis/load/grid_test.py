"""load.grid: a results file against its experiment file; what is missing is named in one line."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from analysis.conftest import EXPERIMENTS, QUICK
from analysis.load.benchmark_file import load_file
from analysis.load.errors import LoadError


def _without(experiment: str, drop) -> dict:
    data = json.loads((QUICK / f"{experiment}.json").read_text())
    data["benchmarks"] = [b for b in data["benchmarks"] if not drop(b["run_name"])]
    return data


def _load(tmp_path: Path, experiment: str, data: dict, grids: Path = EXPERIMENTS):
    path = tmp_path / f"{experiment}.json"
    path.write_text(json.dumps(data))
    return path, lambda: load_file(path, grids=grids)


def _with_args(data: dict, **args: list) -> dict:
    """A results file whose binary recorded these arguments besides its own."""
    recorded = json.loads(data["context"]["bvhlab_args"])
    recorded.update({k: [str(v) for v in vs] for k, vs in args.items()})
    data["context"]["bvhlab_args"] = json.dumps(recorded)
    return data


def _grids_with(tmp_path: Path, experiment: str, **args: list) -> Path:
    """A copy of the fixtures' experiment file with some quick-profile args changed."""
    folder = tmp_path / "experiments"
    folder.mkdir(exist_ok=True)
    spec = json.loads((EXPERIMENTS / f"{experiment}.json").read_text())
    spec["profiles"]["quick"]["args"].update(args)
    (folder / f"{experiment}.json").write_text(json.dumps(spec))
    return folder


def test_every_fixture_matches_its_experiment_file():
    for path in sorted(QUICK.glob("*.json")):
        load_file(path, grids=EXPERIMENTS, with_registries=path.stem != "process_times")


def test_a_missing_n_is_named(tmp_path):
    gone = "BM_Build/builder:nth_element/cutoff:8/mode:warm/n:10000/manual_time"
    path, load = _load(tmp_path, "partition_vs_sort", _without("partition_vs_sort", lambda n: n == gone))
    with pytest.raises(LoadError) as e:
        load()
    message = str(e.value)
    assert message.startswith(f"{path}: ") and "\n" not in message
    assert "benchmark BM_Build/builder:nth_element/cutoff:8/mode:warm/n:10000 missing" in message


def test_a_missing_largest_n_is_named(tmp_path):
    gone = "BM_Trace/builder:homework/traversal:recursive/slab:williams/image:512/n:100000"
    _, load = _load(tmp_path, "homework_table", _without("homework_table", lambda n: n == gone))
    with pytest.raises(LoadError, match=f"benchmark {gone} missing"):
        load()


def test_an_n_the_file_does_not_list_is_named(tmp_path):
    grids = _grids_with(tmp_path, "split_axis", spheres=[10000])
    data = _with_args(_without("split_axis", lambda n: False), spheres=[10000])
    _, load = _load(tmp_path, "split_axis", data, grids)
    with pytest.raises(LoadError, match="measures N = 100000, which the experiment file's spheres"):
        load()


def test_a_value_the_file_asks_for_is_named(tmp_path):
    _, load = _load(tmp_path, "insertion_cutoff", _without("insertion_cutoff", lambda n: "/cutoff:16/" in n))
    with pytest.raises(LoadError, match=r"benchmark BM_\w+/(builder:homework/)?cutoff:16/.* missing"):
        load()


@pytest.mark.parametrize("experiment, limit, shorter, other", [
    ("partition_vs_sort", {"presort_max_spheres": [10000]}, "builder:presort/", "builder:nth_element/"),
    ("homework_table", {"modes": ["cold", "cold4k", "warm"], "cold4k_max_spheres": [10000]},
     None, "mode:warm/"),
])
def test_configurations_measured_only_up_to_their_limit(tmp_path, experiment, limit, shorter, other):
    """`<value>_max_spheres` measures that value's configurations only up to its limit, and
    exactly so; any other configuration is measured at every N."""
    grids = _grids_with(tmp_path, experiment, **limit)
    bound = next(v[0] for k, v in limit.items() if k.endswith("_max_spheres"))
    above = lambda name: int(name.split("/n:")[1].split("/")[0]) > bound  # noqa: E731
    data = _with_args(json.loads((QUICK / f"{experiment}.json").read_text()), **limit)
    if shorter is None:  # a cold4k configuration, made from the cold one up to the limit
        extra = [dict(b, name=b["name"].replace("mode:cold/", "mode:cold4k/"),
                      run_name=b["run_name"].replace("mode:cold/", "mode:cold4k/"))
                 for b in data["benchmarks"] if "mode:cold/" in b["run_name"] and not above(b["run_name"])]
        data["benchmarks"] += extra
        shorter = "mode:cold4k/"
    else:
        data["benchmarks"] = [b for b in data["benchmarks"]
                              if not (shorter in b["run_name"] and above(b["run_name"]))]
    _load(tmp_path, experiment, data, grids)[1]()
    whole = json.loads(json.dumps(data))
    whole["benchmarks"] = [b for b in data["benchmarks"] if not (other in b["run_name"] and above(b["run_name"]))]
    with pytest.raises(LoadError, match="missing"):
        _load(tmp_path, experiment, whole, grids)[1]()


def _renamed(benchmarks: list[dict], old: str, new: str) -> list[dict]:
    return [dict(b, name=b["name"].replace(old, new), run_name=b["run_name"].replace(old, new))
            for b in benchmarks if old in b["run_name"]]


def test_a_list_limit_bounds_every_value_of_the_list_but_the_first(tmp_path):
    """`images_max_spheres: [10000]` with images 512, 256, 1024: the 256 and 1024 traces only up
    to N = 10,000, exactly; the 512 ones (the first size) at every N."""
    sizes = ["512", "256", "1024"]
    grids = _grids_with(tmp_path, "homework_table", images=[int(s) for s in sizes])
    data = _with_args(json.loads((QUICK / "homework_table.json").read_text()), images=sizes)
    assert json.loads(data["context"]["bvhlab_args"])["images_max_spheres"] == ["10000"]
    data["benchmarks"] += _renamed(data["benchmarks"], "/image:256/", "/image:1024/")
    _load(tmp_path, "homework_table", data, grids)[1]()

    beyond = json.loads(json.dumps(data))
    beyond["benchmarks"] += _renamed(
        [b for b in data["benchmarks"] if "/n:100000" in b["run_name"]], "/image:512/", "/image:1024/")
    with pytest.raises(LoadError, match=r"image:1024/n:100000 is measured beyond the N"):
        _load(tmp_path, "homework_table", beyond, grids)[1]()

    short = json.loads(json.dumps(data))
    short["benchmarks"] = [b for b in data["benchmarks"]
                           if not b["run_name"].endswith("/image:1024/n:10000")]
    with pytest.raises(LoadError, match=r"benchmark BM_Trace/.*/image:1024/n:10000 missing"):
        _load(tmp_path, "homework_table", short, grids)[1]()

    first = json.loads(json.dumps(data))
    first["benchmarks"] = [b for b in data["benchmarks"]
                           if not b["run_name"].endswith("/image:512/n:100000")]
    with pytest.raises(LoadError, match=r"benchmark BM_Trace/.*/image:512/n:100000 missing"):
        _load(tmp_path, "homework_table", first, grids)[1]()


def test_any_configuration_may_stop_at_an_up_to_limit(tmp_path):
    grids = _grids_with(tmp_path, "embree", builds_up_to=[10000])
    data = _with_args(_without("embree", lambda n: "BM_Build/builder:sah_sweep/" in n
                               and "/n:100000" in n), builds_up_to=[10000])
    _load(tmp_path, "embree", data, grids)[1]()
    below = _with_args(_without("embree", lambda n: "BM_Build/builder:sah_sweep/" in n
                                and "/n:10000/" in n), builds_up_to=[10000])
    with pytest.raises(LoadError, match="BM_Build/builder:sah_sweep/n:10000 missing"):
        _load(tmp_path, "embree", below, grids)[1]()


def test_a_default_list_is_checked_as_the_binary_recorded_it(tmp_path):
    """slab_test's experiment file leaves the box tests to the binary (every registered one);
    the binary records which it measured, and a run that lacks one is named."""
    data = _with_args(_without("slab_test", lambda n: "slab:simd/" in n),
                      slabs=["williams", "smits", "minmax", "minmax_robust", "simd"])
    with pytest.raises(LoadError, match=r"benchmark BM_\w+/slab:simd/.* missing"):
        _load(tmp_path, "slab_test", data)[1]()


def test_a_run_with_other_arguments_than_the_file_is_refused(tmp_path):
    data = _with_args(_without("split_axis", lambda n: False), spheres=[10000, 100000, 7])
    path, load = _load(tmp_path, "split_axis", data)
    with pytest.raises(LoadError) as e:
        load()
    assert str(e.value) == (f"{path}: measured with --spheres 10000,100000,7, but the experiment "
                            "file asks for 10000,100000: measure it again")


@pytest.mark.parametrize("recorded, message", [
    (None, "context lacks bvhlab_args"),
    ("{", "context bvhlab_args is not JSON"),
    ('{"spheres": [10000]}', "must map each flag to a list of strings"),
])
def test_recorded_arguments_must_be_there_and_well_formed(tmp_path, recorded, message):
    data = _without("split_axis", lambda n: False)
    if recorded is None:
        del data["context"]["bvhlab_args"]
    else:
        data["context"]["bvhlab_args"] = recorded
    with pytest.raises(LoadError, match=message):
        _load(tmp_path, "split_axis", data)[1]()


def test_a_family_at_the_first_value_only_is_a_fixed_configuration(tmp_path):
    """slab_test's ablation runs the homework's box test only; its in-situ traces, every one."""
    slabs = ["williams", "smits", "minmax", "minmax_robust", "simd"]
    data = _with_args(json.loads((QUICK / "slab_test.json").read_text()), slabs=slabs)
    twice = [b for b in data["benchmarks"] if b["run_name"].startswith("BM_BoxTestTwice/")]
    assert twice and all("/slab:williams/" in b["run_name"] for b in twice)
    _load(tmp_path, "slab_test", data)[1]()
    data["benchmarks"] = [b for b in data["benchmarks"] if not (
        b["run_name"].startswith("BM_Trace/") and "/slab:smits/" in b["run_name"])]
    with pytest.raises(LoadError, match="slab:smits.* missing"):
        _load(tmp_path, "slab_test", data)[1]()
