"""Task specs: versioned TOML files in ``tasks/``, parsed into a frozen :class:`TaskSpec`.

Besides its dynamics, seeds and dataset recipe, a spec declares its observation's features
(``[observation] features = [{name, unit}, ...]``, one per dimension: consumers index features by
name) and per-task model defaults (``[models.<kind>]``). A published v1 spec cannot gain tables
without changing the sha256 that every manifest and results file records, so a v1 task declares
them in ``tasks/declared/<id>.toml`` beside it instead; a spec that has the tables itself must not
also have that file.

The v1 specs' ``scoring_version = "lb1"`` is a leftover label and is not read: how metrics are
derived is the harness's ``SCORING_VERSION``, recorded in every results file.
"""

from __future__ import annotations

import hashlib
import re
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from splt_bench.core.errors import OptionsError, SpecError

_ID = re.compile(r"^[a-z0-9]+(?:-[a-z0-9]+)*-v(\d+)$")
_SEED_KINDS = ("data", "eval", "tune", "oracle")   # oracle: seeds of oracle training runs
KINDS = ("driving", "control")   # control tasks (MuJoCo) have no route, goal or infractions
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
class Feature:
    """One observation dimension."""

    name: str
    unit: str
    meaning: str = ""


@dataclass(frozen=True)
class Dial:
    """The task's stochasticity dial in [0, 1]: at ``default`` the task is the published one,
    0 removes its random events, 1 is the most random setting it supports."""

    name: str
    default: float
    meaning: str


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
    params: dict[str, Any]
    seeds: dict[str, SeedRange]
    dataset: DatasetRecipe
    path: Path
    sha256: str
    features: tuple[Feature, ...] = ()
    model_defaults: dict[str, dict[str, Any]] = field(default_factory=dict)
    declared_inline: bool = False    # the spec itself carries [observation] and [models]
    dial: Dial | None = None
    # [episode_end]: what ``terminated`` and ``truncated`` mean on this task (data cards)
    episode_end: dict[str, str] = field(default_factory=dict)
    # [recipes.<recipe>.<kind>]: a training recipe's settings for this task (model size and
    # optimisation fields), chosen from learning curves on the tuning seeds
    recipe_overrides: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    options: dict[str, float] = field(default_factory=dict)   # task options (non-default only)
    kind: str = "driving"
    # [datasets.<name>]: recipes besides the default [dataset] (`generate --recipe NAME`)
    recipes: dict[str, DatasetRecipe] = field(default_factory=dict)

    @property
    def is_control(self) -> bool:
        """A control task (MuJoCo): no route, goal or infractions; judged by its return."""
        return self.kind == "control"

    def with_recipe(self, name: str | None) -> TaskSpec:
        """This task with dataset recipe ``name`` as its ``dataset`` (None or the default
        recipe's name: the spec itself)."""
        if name is None or name == self.dataset.name:
            return self
        if name not in self.recipes:
            known = ", ".join([self.dataset.name, *self.recipes])
            raise OptionsError(f"{self.id}: unknown dataset recipe '{name}' (known: {known})")
        return replace(self, dataset=self.recipes[name])

    @property
    def dial_value(self) -> float | None:
        """The dial's value in this run (its default unless a task option sets it)."""
        return None if self.dial is None else self.options.get(self.dial.name, self.dial.default)

    def with_options(self, options: dict[str, Any] | None) -> TaskSpec:
        """This task with ``--task-option`` values; a value equal to the default is dropped, so
        the default task is the published one, byte for byte."""
        known = [self.dial.name] if self.dial else []
        chosen: dict[str, float] = {}
        for name, value in (options or {}).items():
            if name not in known:
                raise OptionsError(f"{self.id}: unknown task option '{name}' (known: "
                                   f"{', '.join(known) or 'none'})")
            if isinstance(value, bool) or not isinstance(value, int | float) or not (
                    0.0 <= value <= 1.0):
                raise OptionsError(f"{self.id}: task option '{name}' = {value!r} should be a "
                                   "number in [0, 1]")
            if float(value) != self.dial.default:
                chosen[name] = float(value)
        return replace(self, options={**self.options, **chosen}) if chosen else self

    def features_table(self) -> list[list[str]]:
        """The features as [name, unit] or [name, unit, meaning] (manifests, shard metadata)."""
        return [[f.name, f.unit, *([f.meaning] if f.meaning else [])] for f in self.features]

    def feature(self, name: str) -> int:
        """The observation index of feature ``name``."""
        for index, f in enumerate(self.features):
            if f.name == name:
                return index
        raise SpecError(f"{self.path}: the observation has no feature '{name}'")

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
    recipe = _recipe(_get(raw, "dataset", dict, path), path, "dataset.")
    recipes = _get(raw, "datasets", dict, path) if "datasets" in raw else {}
    recipes = {name: _recipe(_get(recipes, name, dict, path, "datasets."), path,
                             f"datasets.{name}.") for name in recipes}
    for name, other in recipes.items():
        if other.name != name or name == recipe.name:
            raise SpecError(f"{path}: field 'datasets.{name}.name' = {other.name!r} should be "
                            f"{name!r}, and differ from the default recipe's")
    kind = raw.get("kind", "driving")
    if kind not in KINDS:
        raise SpecError(f"{path}: field 'kind' = {kind!r} should be one of {', '.join(KINDS)}")
    if kind == "control":
        route = float(raw.get("route_length_m", 0.0))
    else:
        route = _get(raw, "route_length_m", float, path)
    spec = TaskSpec(
        id=task_id,
        name=_get(raw, "name", str, path),
        version=version,
        backend=_get(raw, "backend", str, path),
        description=_get(raw, "description", str, path).strip(),
        tags=tuple(_get(raw, "tags", list, path)),
        dt=_get(raw, "dt", float, path),
        max_steps=_get(raw, "max_steps", int, path),
        route_length_m=route,
        obs_dim=_get(raw, "obs_dim", int, path),
        action_dim=_get(raw, "action_dim", int, path),
        params=dict(_get(raw, "params", dict, path)),
        seeds=_seed_ranges(_get(raw, "seeds", dict, path), path),
        dataset=recipe,
        path=path,
        sha256=hashlib.sha256(raw_bytes).hexdigest(),
        kind=kind,
        recipes=recipes,
        **_declarations(raw, path, task_id, _get(raw, "obs_dim", int, path)),
    )
    if spec.is_control and spec.dial is not None:
        raise SpecError(f"{path}: a control task is deterministic given its seed and declares "
                        "no [dial]")
    return spec


def _recipe(ds: dict, path: Path, where: str) -> DatasetRecipe:
    known = {"name", "version", "oracle", "episodes_per_shard"}
    return DatasetRecipe(
        name=_get(ds, "name", str, path, where),
        version=_get(ds, "version", int, path, where),
        oracle=_get(ds, "oracle", str, path, where),
        episodes_per_shard=_get(ds, "episodes_per_shard", int, path, where),
        params={k: v for k, v in ds.items() if k not in known},
    )


DECLARED = "declared"   # tasks/declared/<id>.toml: what a published spec does not carry


def _declarations(raw: dict, path: Path, task_id: str, obs_dim: int) -> dict[str, Any]:
    """The spec's ``[observation]`` and ``[models]`` tables, or its declarations file's."""
    side = path.parent / DECLARED / f"{task_id}.toml"
    inline = any(key in raw for key in ("observation", "models", "dial", "recipes",
                                        "episode_end"))
    if inline and side.exists():
        raise SpecError(f"{side}: {path} declares its observation and models itself; remove "
                        "one of the two")
    where, table = path, raw
    if not inline and side.exists():
        try:
            where, table = side, tomllib.loads(side.read_text())
        except (tomllib.TOMLDecodeError, UnicodeDecodeError, OSError) as e:
            raise SpecError(f"{side}: not valid TOML ({e})") from None
    features = _features(table.get("observation", {}), where, obs_dim)
    models = table.get("models", {})
    if not isinstance(models, dict) or not all(isinstance(v, dict) for v in models.values()):
        raise SpecError(f"{where}: field 'models' should be tables [models.<kind>]")
    recipes = table.get("recipes", {})
    if not isinstance(recipes, dict) or not all(
            isinstance(r, dict) and all(isinstance(k, dict) for k in r.values())
            for r in recipes.values()):
        raise SpecError(f"{where}: field 'recipes' should be tables [recipes.<recipe>.<kind>]")
    ends = table.get("episode_end", {})
    if not isinstance(ends, dict) or set(ends) - {"terminated", "truncated"} or not all(
            isinstance(v, str) for v in ends.values()):
        raise SpecError(f"{where}: field 'episode_end' should hold the texts 'terminated' and "
                        "'truncated'")
    return {"features": features, "model_defaults": {k: dict(v) for k, v in models.items()},
            "declared_inline": inline, "dial": _dial(table.get("dial"), where),
            "episode_end": dict(ends),
            "recipe_overrides": {r: {k: dict(v) for k, v in kinds.items()}
                                 for r, kinds in recipes.items()}}


def _dial(table: Any, path: Path) -> Dial | None:
    if table is None:
        return None
    if not isinstance(table, dict):
        raise SpecError(f"{path}: field 'dial' should be a table")
    dial = Dial(_get(table, "name", str, path, "dial."), _get(table, "default", float, path,
                                                              "dial."),
                _get(table, "meaning", str, path, "dial.").strip())
    if not 0.0 <= dial.default <= 1.0:
        raise SpecError(f"{path}: field 'dial.default' = {dial.default} should be in [0, 1]")
    return dial


def _features(table: Any, path: Path, obs_dim: int) -> tuple[Feature, ...]:
    if not isinstance(table, dict):
        raise SpecError(f"{path}: field 'observation' should be a table")
    if not table:
        return ()
    items = _get(table, "features", list, path, "observation.")
    out = []
    for k, item in enumerate(items):
        where = f"observation.features[{k}]."
        if not isinstance(item, dict):
            raise SpecError(f"{path}: field 'observation.features[{k}]' should be a table "
                            "{name, unit}")
        meaning = item.get("meaning", "")
        if not isinstance(meaning, str):
            raise SpecError(f"{path}: field '{where}meaning' should be a string")
        out.append(Feature(_get(item, "name", str, path, where),
                           _get(item, "unit", str, path, where), meaning))
    if len(out) != obs_dim:
        raise SpecError(f"{path}: field 'observation.features' has {len(out)} features for "
                        f"obs_dim = {obs_dim}")
    names = [f.name for f in out]
    if len(set(names)) != len(names):
        dup = next(n for n in names if names.count(n) > 1)
        raise SpecError(f"{path}: feature name '{dup}' appears twice in 'observation.features'")
    return tuple(out)
