"""What a dataset's columns mean: the data card ``generate`` writes beside every dataset.

The card is a Hugging Face-style ``README.md``: YAML front matter whose ``configs`` name the
splits (``datasets.load_dataset(DIR)`` reads the transitions as ``train``; the ``episodes``
config reads the per-episode table), then tables of every column, every observation feature
(name, unit, meaning, from the task's declarations), what ``terminated`` and ``truncated``
mean on the task, and the abbreviations spelled out. The card is not in the manifest, so the
published v1 manifests and shard bytes stay as they are.
"""

from __future__ import annotations

from typing import Any

from splt_bench.tasks.spec import TaskSpec

CARD = "README.md"

# transition table (data/train-*.parquet): column -> (unit, meaning)
TRANSITION_COLUMNS = {
    "episode_id": ("", "episode index in the dataset (rows are sorted by episode_id, step)"),
    "step": ("", "decision index within the episode, from 0"),
    "observation": ("", "the observation the action was chosen from (features below)"),
    "action": ("", "the action applied, after clipping to the action space"),
    "reward": ("", "the task's reward for this step"),
    "terminated": ("flag", "the episode ended at this step by a task event (see below)"),
    "truncated": ("flag", "the episode ended at this step without one (see below)"),
    "next_observation": ("", "the observation after the step"),
    "collision": ("flag", "the ego collided during this step"),
    "distance_m": ("m", "distance the ego drove during this step (not a gap to anyone)"),
    "speed": ("m/s", "the ego's speed after the step"),
}
INFRACTION_PREFIX = "infraction_"   # infraction_<kind>: that infraction began at this step

# episode table (episodes.parquet)
EPISODE_COLUMNS = {
    "episode_id": ("", "episode index (as in the transition table)"),
    "shard": ("", "the shard file holding the episode (data/train-<shard>.parquet)"),
    "row_offset": ("", "the episode's first row within its shard"),
    "length": ("steps", "decisions in the episode"),
    "seed": ("", "the episode's reset seed: reset(seed=...) replays its scenario"),
    "oracle": ("", "the data policy's family"),
    "aggressiveness": ("0-1", "the autopilot's aggressiveness g: every parameter moves "
                              "linearly from the cautious preset (0) to the aggressive one (1)"),
    "z_p": ("", "the toy IDM autopilot's headway scale: time headway = 1.5 s x z_p (small = "
                "aggressive; z_p = 0.4 is the paper's IDM(t))"),
    "return": ("", "sum of the episode's rewards"),
    "terminated": ("flag", "the last step terminated"),
    "truncated": ("flag", "the last step truncated"),
    "crashed": ("flag", "the episode had at least one collision"),
    "success": ("flag", "no collision, no failure, and the goal reached where the task has one"),
    "km_driven": ("km", "distance driven"),
    "collisions": ("count", "collisions in the episode"),
    "rc_pct": ("%", "route completion: progress along the route / route length, 100 at the "
                    "goal"),
}


def _table(rows: list[tuple[str, str, str]]) -> list[str]:
    out = ["| name | unit | meaning |", "|---|---|---|"]
    out += [f"| `{n}` | {u or '-'} | {m} |" for n, u, m in rows]
    return out


def field_metadata(spec: TaskSpec) -> dict[str, dict[str, str]]:
    """Parquet field metadata of a new task version's shards: feature names, units, meanings
    on ``observation`` and ``next_observation``; unit and meaning on the other columns."""
    import json

    features = json.dumps([{"name": f.name, "unit": f.unit, "meaning": f.meaning}
                           for f in spec.features])
    out = {name: {"unit": unit, "meaning": meaning}
           for name, (unit, meaning) in TRANSITION_COLUMNS.items()}
    for name in ("observation", "next_observation"):
        out[name]["features"] = features
    return out


def card(spec: TaskSpec, manifest: dict[str, Any], columns: list[str],
         episode_columns: list[str]) -> str:
    """The dataset's README.md card."""
    m = manifest
    lines = ["---", "configs:", "- config_name: default", "  data_files:",
             "  - split: train", "    path: data/train-*.parquet",
             "- config_name: episodes", "  data_files:", "  - split: train",
             "    path: episodes.parquet", "license: mit",
             "tags: [splt-bench, offline-rl, " + ", ".join(spec.tags) + "]", "---", "",
             f"# {m['dataset_id']}", "",
             f"{m['totals']['episodes']} episodes, {m['totals']['rows']} transitions of "
             f"`{spec.id}` (task sha256 `{spec.sha256[:12]}...`), made with `{m['command']}`. "
             "`manifest.json` lists every file with its sha256; check them with "
             "`splt-bench verify DIR`.", "", spec.description.strip(), "",
             "## Transitions (`data/train-*.parquet`)", ""]
    rows = []
    for name in columns:
        if name.startswith(INFRACTION_PREFIX):
            kind = name[len(INFRACTION_PREFIX):]
            rows.append((name, "flag", f"a '{kind}' infraction began at this step"))
        else:
            unit, meaning = TRANSITION_COLUMNS.get(name, ("", ""))
            rows.append((name, unit, meaning))
    lines += _table(rows)
    lines += ["", "## Observation features", "",
              f"`observation` and `next_observation` hold {spec.obs_dim} float32 values, in "
              "this order:", ""]
    lines += _table([(f"{k}: {f.name}", f.unit, f.meaning) for k, f in enumerate(spec.features)])
    lines += ["", "## Episode ends", "",
              f"- `terminated`: {spec.episode_end.get('terminated', '-')}",
              f"- `truncated`: {spec.episode_end.get('truncated', '-')}", "",
              "## Episodes (`episodes.parquet`)", ""]
    lines += _table([(n, *EPISODE_COLUMNS.get(n, ("", ""))) for n in episode_columns])
    lines += _reference_lines(spec, m.get("reference"))
    return "\n".join(lines) + "\n"


def _reference_lines(spec: TaskSpec, ref: dict[str, Any] | None) -> list[str]:
    """The card's reference returns: the expert's, and on control tasks the suite's random
    policy's and D4RL's, each with its normalised score."""
    if not ref:
        return []
    lines = ["", "## Reference returns", "",
             f"Measured on tuning seeds {ref['seeds'][0]}-{ref['seeds'][1] - 1} (never on "
             "evaluation seeds).", ""]
    low, high = spec.params.get("ref_min_score"), spec.params.get("ref_max_score")

    def norm(r: float) -> str:
        return "" if low is None or high is None else f"{100 * (r - low) / (high - low):.1f}"

    rows = [(f"expert ({ref['expert']})", f"{ref['expert_return']:.1f}",
             norm(ref["expert_return"]))]
    if "random_return" in ref:
        rows.append(("random (uniform actions)", f"{ref['random_return']:.1f}",
                     norm(ref["random_return"])))
    if low is not None and high is not None:
        rows += [("D4RL random (ref_min_score)", f"{low:g}", "0.0"),
                 ("D4RL expert (ref_max_score)", f"{high:g}", "100.0")]
    lines += ["| policy | return | normalised score |", "|---|---|---|"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return lines
