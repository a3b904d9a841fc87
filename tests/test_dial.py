"""The stochasticity dial: declared per task, the published task at its default, a task option
on score and generate, recorded in results and manifests, and swept by `sweep-dial`."""

import json
from pathlib import Path

import pytest

from splt_bench.core.errors import OptionsError
from splt_bench.data.generate import generate
from splt_bench.harness.leaderboard import build_rows
from splt_bench.harness.score import score
from splt_bench.harness.sweep import parse_values, sweep_dial
from splt_bench.tasks import get_spec, list_tasks
from splt_bench.tasks.brake_or_go import brakes, eval_options

DIAL_SWEEPS = Path(__file__).resolve().parent.parent / "leaderboard" / "dial"


def test_every_driving_task_declares_a_dial_and_checks_its_options():
    for spec in list_tasks():
        if spec.is_control:       # deterministic given the seed: no dial, no task options
            assert spec.dial is None
            with pytest.raises(OptionsError, match="known: none"):
                spec.with_options({"noise": 0.5})
            continue
        assert spec.dial is not None and 0 <= spec.dial.default <= 1 and spec.dial.meaning
        assert spec.with_options({spec.dial.name: spec.dial.default}) is spec   # the default
        assert spec.with_options({spec.dial.name: 0.2}).dial_value == 0.2
    toy = get_spec("brake-or-go-v1")
    assert toy.dial.default == toy.params["stop_probability"]
    with pytest.raises(OptionsError, match="unknown task option 'speed' .known: brake_prob"):
        toy.with_options({"speed": 0.3})
    for bad in (1.5, -0.1, float("nan"), True):
        with pytest.raises(OptionsError, match="should be a number in"):
            toy.with_options({"brake_probability": bad})


def test_toy_braking_seeds_keep_the_share_in_every_slice():
    assert all(brakes(i, 0.5) == (i % 2 == 0) for i in range(100_000))   # the reference rule
    for p in (0.0, 0.1, 0.25, 0.8, 1.0):
        for start in (0, 17, 500):
            got = sum(brakes(i, p) for i in range(start, start + 100))
            assert abs(got - 100 * p) <= 1
    spec = get_spec("brake-or-go-v1").with_options({"brake_probability": 1.0})
    assert all(eval_options(spec, s)["lead_stops"] for s in range(50))


def test_default_dial_data_are_the_published_bytes_and_others_are_recorded(tmp_path):
    a = generate("brake-or-go-v1", 1000, 0, tmp_path / "a", progress=False)
    generate("brake-or-go-v1", 1000, 0, tmp_path / "b", progress=False,
                 task_options={"brake_probability": 0.5})
    assert (tmp_path / "a" / "manifest.json").read_bytes() == (
        tmp_path / "b" / "manifest.json").read_bytes()
    assert "task_options" not in a["generator"]
    c = generate("brake-or-go-v1", 1000, 0, tmp_path / "c", progress=False,
                 task_options={"brake_probability": 1.0})
    assert c["generator"]["task_options"] == {"brake_probability": 1.0}
    assert c["command"].endswith("--task-option brake_probability=1")
    assert c["shards"][0]["sha256"] != a["shards"][0]["sha256"]


def test_scored_dial_values_are_recorded_and_make_their_own_rows(tmp_path):
    paths = []
    for value in (0.5, 1.0):
        path = tmp_path / f"{value}.json"
        results = score("brake-or-go-v1", "constant:action=1.0", 20, out=path, progress=False,
                        task_options={"brake_probability": value})
        paths.append(path)
        share = 0.5 if value == 0.5 else 0.0
        assert results["summary"]["success_rate"]["mean"] == 100 * share
    assert json.loads(paths[0].read_text())["task_options"] == {}
    assert json.loads(paths[1].read_text())["task_options"] == {"brake_probability": 1.0}
    labels = sorted(row.label for row in build_rows(paths)["brake-or-go-v1"])
    assert labels == ["constant:action=1.0", "constant:action=1.0 @ brake_probability=1"]


@pytest.mark.parametrize("task, value", [("highway-leaderboard-v1", 0.0),
                                         ("nocrash-train-v1", 1.0)])
def test_simulator_dials_change_the_random_events(task, value):
    name = get_spec(task).dial.name
    default = score(task, "autopilot", 1, progress=False)["episodes"]
    same = score(task, "autopilot", 1, progress=False, task_options={name: 0.5})["episodes"]
    other = score(task, "autopilot", 1, progress=False, task_options={name: value})["episodes"]
    assert same == default and other != default


def test_sweep_dial_scores_every_point_and_plots(tmp_path):
    assert parse_values("1, 0,0.5") == [0.0, 0.5, 1.0]
    with pytest.raises(OptionsError):
        parse_values("0,2")
    report = sweep_dial("brake-or-go-v1", ["constant:action=1.0", "autopilot:z_p=0.4"],
                        [0.0, 1.0], tmp_path, episodes=10, progress=False)
    by = {(p["agent"], p["value"]): p for p in report["points"]}
    assert len(by) == 4
    assert by[("constant:action=1.0", 0.0)]["success_rate"]["mean"] == 100.0
    assert by[("constant:action=1.0", 1.0)]["success_rate"]["mean"] == 0.0
    assert by[("autopilot:z_p=0.4", 1.0)]["success_rate"]["mean"] == 100.0
    assert len(list((tmp_path / "results").rglob("*.json"))) == 4
    assert (tmp_path / "dial-sweep.png").read_bytes()[:4] == b"\x89PNG"
    assert "brake_probability" in (tmp_path / "dial-sweep.md").read_text()


def test_sweep_dial_fanned_out_gives_the_same_episodes(tmp_path):
    agents, values = ["autopilot:z_p=0.4"], [0.0, 1.0]
    one = sweep_dial("brake-or-go-v1", agents, values, tmp_path / "one", episodes=6,
                     progress=False)
    two = sweep_dial("brake-or-go-v1", agents, values, tmp_path / "two", episodes=6,
                     progress=False, workers=2)
    assert one["points"] == two["points"]
    for path in (tmp_path / "one" / "results").rglob("*.json"):
        fanned = tmp_path / "two" / path.relative_to(tmp_path / "one")
        assert (json.loads(path.read_text())["episodes"]
                == json.loads(fanned.read_text())["episodes"])


def test_sweep_dial_keeps_scored_points_and_adds_agents(tmp_path):
    first = sweep_dial("brake-or-go-v1", ["constant:action=1.0"], [0.0, 1.0], tmp_path,
                       episodes=6, progress=False)
    kept = {p: p.read_bytes() for p in (tmp_path / "results").rglob("*.json")}
    report = sweep_dial("brake-or-go-v1", ["constant:action=1.0", "autopilot:z_p=0.4"],
                        [0.0, 1.0], tmp_path, episodes=4, progress=False)
    assert all(p.read_bytes() == b for p, b in kept.items())          # read, not re-scored
    by = {(p["agent"], p["value"]): p["episodes"] for p in report["points"]}
    assert by == {("constant:action=1.0", 0.0): 6, ("constant:action=1.0", 1.0): 6,
                  ("autopilot:z_p=0.4", 0.0): 4, ("autopilot:z_p=0.4", 1.0): 4}
    assert [p for p in first["points"]] == [p for p in report["points"]
                                            if p["agent"] == "constant:action=1.0"]
    assert "| constant:action=1.0 | 1 | 1 | 6 | 0.00 |" in (tmp_path / "dial-sweep.md").read_text()
    broken = next(iter(kept))
    broken.write_text("{}")
    with pytest.raises(Exception, match="not a results file"):
        sweep_dial("brake-or-go-v1", ["constant:action=1.0"], [0.0, 1.0], tmp_path,
                   episodes=4, progress=False)


@pytest.mark.parametrize("task", sorted(p.name for p in DIAL_SWEEPS.iterdir() if p.is_dir()))
def test_committed_dial_sweep_is_regenerated_from_its_results(task):
    from splt_bench.core.io import dumps_json
    from splt_bench.harness.sweep import aggregate, markdown

    root = DIAL_SWEEPS / task
    committed = json.loads((root / "dial-sweep.json").read_text())
    files = sorted((root / "results").rglob("*.json"))
    assert len(files) == len(committed["agents"]) * len(committed["values"])
    report = aggregate(committed["task"], files, committed["agents"], committed["values"],
                       committed["episodes"])
    assert json.loads(dumps_json(report)) == committed
    assert markdown(report) == (root / "dial-sweep.md").read_text()
