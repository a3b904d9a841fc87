"""Task specs: versioned TOML files in ``tasks/``, parsed into a frozen :class:`TaskSpec`."""

from __future__ import annotations

import hashlib
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from splt_bench.errors import SpecError

_ID = re.compile(r"^[a-z0-9]+(?:-[a-z0-9]+)*-v(\d+)$")
_SEED_KINDS = ("data", "eval", "tune")
MIN_EVAL_SEEDS = 1000


@dataclass(frozen=True)
class SeedRange:
    """Half-open range ``[start, stop)`` of environment reset seeds."""

    start: int
    stop: int

    def __len__(self) -> int:
        return self.stop - self.start

    def __contains__(self, seed: object) -> bool:
        return isinstance(seed, int) and self.start <= seed < self.stop

    def overlaps(self, other: SeedRange) -> bool:
        return self.start < other.stop and other.start < self.stop

    def __str__(self) -> str:
        return f"[{self.start}, {self.stop})"


@dataclass(frozen=True)
class DatasetRecipe:
    """How `splt-bench generate` builds the task's default dataset."""

    name: str
    version: int
    oracle: str
    episodes_per_shard: int
    params: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class TaskSpec:
    id: str
    name: str
    version: int
    backend: str
    description: str
    tags: tuple[str, ...]
    dt: float
    max_steps: int
    route_length_m: float
    obs_dim: int
    action_dim: int
    scoring_version: str
    params: dict[str, Any]
    seeds: dict[str, SeedRange]
    dataset: DatasetRecipe
    path: Path
    sha256: str

    @property
    def gym_id(self) -> str:
        return f"splt_bench/{self.name}-v{self.version}"

    @property
    def eval_seeds(self) -> SeedRange:
        return self.seeds["eval"]

    @property
    def data_seeds(self) -> SeedRange:
        return self.seeds["data"]


def _get(table: dict, key: str, kind: type | tuple[type, ...], path: Path, where: str = "") -> Any:
    name = f"{where}{key}"
    if key not in table:
        raise SpecError(f"{path}: missing field '{name}'")
    value = table[key]
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
        raise SpecError(f"{path}: field '{name}' = {value!r} should be {_kind_name(kind)}")
    return value


def _kind_name(kind: type | tuple[type, ...]) -> str:
    kinds = kind if isinstance(kind, tuple) else (kind,)
    return " or ".join(k.__name__ for k in kinds)


def _seed_ranges(table: dict, path: Path) -> dict[str, SeedRange]:
    ranges: dict[str, SeedRange] = {}
    for kind, value in table.items():
        if kind not in _SEED_KINDS:
            raise SpecError(f"{path}: unknown field 'seeds.{kind}' "
                            f"(known: {', '.join(_SEED_KINDS)})")
        ok = (isinstance(value, list) and len(value) == 2
              and all(isinstance(v, int) and not isinstance(v, bool) for v in value))
        if not ok or not 0 <= value[0] < value[1] <= 2**31:
            raise SpecError(f"{path}: field 'seeds.{kind}' = {value!r} should be [start, stop) "
                            "with 0 <= start < stop <= 2**31")
        ranges[kind] = SeedRange(*value)
    for kind in ("data", "eval"):
        if kind not in ranges:
            raise SpecError(f"{path}: missing field 'seeds.{kind}'")
    if len(ranges["eval"]) < MIN_EVAL_SEEDS:
        raise SpecError(f"{path}: field 'seeds.eval' = {ranges['eval']} holds "
                        f"{len(ranges['eval'])} seeds; at least {MIN_EVAL_SEEDS} are required")
    names = sorted(ranges)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if ranges[a].overlaps(ranges[b]):
                raise SpecError(f"{path}: seed ranges 'seeds.{a}' {ranges[a]} and 'seeds.{b}' "
                                f"{ranges[b]} overlap; evaluation seeds must be disjoint")
    return ranges


def load_spec(path: Path) -> TaskSpec:
    """Parse and validate one spec file; every error names the file and the field."""
    path = Path(path)
    try:
        raw_bytes = path.read_bytes()
    except OSError as e:
        raise SpecError(f"{path}: cannot read task spec ({e.strerror})") from None
    try:
        raw = tomllib.loads(raw_bytes.decode())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise SpecError(f"{path}: not valid TOML ({e})") from None
    task_id = _get(raw, "id", str, path)
    match = _ID.match(task_id)
    if not match:
        raise SpecError(f"{path}: field 'id' = {task_id!r} should look like 'name-vN'")
    version = _get(raw, "version", int, path)
    if int(match.group(1)) != version:
        raise SpecError(f"{path}: field 'version' = {version} does not match id {task_id!r}")
    if path.stem != task_id:
        raise SpecError(f"{path}: file name should be {task_id}.toml")
    ds = _get(raw, "dataset", dict, path)
    known = {"name", "version", "oracle", "episodes_per_shard"}
    recipe = DatasetRecipe(
        name=_get(ds, "name", str, path, "dataset."),
        version=_get(ds, "version", int, path, "dataset."),
        oracle=_get(ds, "oracle", str, path, "dataset."),
        episodes_per_shard=_get(ds, "episodes_per_shard", int, path, "dataset."),
        params={k: v for k, v in ds.items() if k not in known},
    )
    return TaskSpec(
        id=task_id,
        name=_get(raw, "name", str, path),
        version=version,
        backend=_get(raw, "backend", str, path),
        description=_get(raw, "description", str, path).strip(),
        tags=tuple(_get(raw, "tags", list, path)),
        dt=_get(raw, "dt", float, path),
        max_steps=_get(raw, "max_steps", int, path),
        route_length_m=_get(raw, "route_length_m", float, path),
        obs_dim=_get(raw, "obs_dim", int, path),
        action_dim=_get(raw, "action_dim", int, path),
        scoring_version=_get(raw, "scoring_version", str, path),
        params=dict(_get(raw, "params", dict, path)),
        seeds=_seed_ranges(_get(raw, "seeds", dict, path), path),
        dataset=recipe,
        path=path,
        sha256=hashlib.sha256(raw_bytes).hexdigest(),
    )
