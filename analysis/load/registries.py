"""The C++ registries a benchmark binary recorded in its results' context: the names of the
builders, traversals, box tests and scene families, in registry order. The analysis takes
names and their order from here, never from a copy of its own."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from analysis.load.errors import LoadError

KEYS = {
    "builders": "bvhlab_builders",           # builders of the homework's complete tree
    "bvh_builders": "bvhlab_bvh_builders",   # explicit BVH builders
    "pkd_builders": "bvhlab_pkd_builders",   # P-k-d tree builders (no boxes)
    "traversals": "bvhlab_traversals",       # every traversal of every tree kind
    "slabs": "bvhlab_slabs",                 # box tests
    "scene_families": "bvhlab_scene_families",
}


@dataclass(frozen=True)
class Registries:
    builders: tuple[str, ...]
    bvh_builders: tuple[str, ...]
    pkd_builders: tuple[str, ...]
    traversals: tuple[str, ...]
    slabs: tuple[str, ...]
    scene_families: tuple[str, ...]


def _names(path: Path, context: dict, key: str) -> tuple[str, ...]:
    if key not in context:
        raise LoadError(f"{path}: context lacks {key} (written before runs recorded their "
                        "registries: measure it again)")
    text = context[key]
    names = tuple(text.split(",")) if isinstance(text, str) and text else ()
    if not names or any(not n or n != n.strip() for n in names):
        raise LoadError(f"{path}: context {key} must be comma-separated names, not {text!r}")
    return names


def from_context(path: Path, context: dict) -> Registries:
    """Raises LoadError naming the file and the first key missing or malformed."""
    return Registries(**{field: _names(path, context, key) for field, key in KEYS.items()})


def ordered(present: object, registry: tuple[str, ...]) -> list[str]:
    """The names present, in registry order; names the registry lacks come last, sorted."""
    have = {str(p) for p in present}
    return [n for n in registry if n in have] + sorted(have - set(registry))
