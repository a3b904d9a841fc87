"""`splt-bench sweep`: a grid trains and scores each cell once, resumes, and checks its file."""

from __future__ import annotations

import json

import pytest

from splt_bench.core.errors import SpltBenchError
from splt_bench.harness.grid import load_sweep, run_sweep


def _write(tmp_path, text: str):
    path = tmp_path / "sweep.toml"
    path.write_text(text)
    return path


def test_a_sweep_trains_scores_and_resumes(tmp_path, small_dataset):
    path = _write(tmp_path, f"""
episodes = 3
[[grid]]
datasets = ["{small_dataset}"]
kinds = ["bc"]
seeds = [0, 1]
updates = 10
""")
    out = tmp_path / "out"
    first = run_sweep(path, out, progress=False)
    assert [(c["kind"], c["seed"], c["trained_this_run"]) for c in first["cells"]] == [
        ("bc", 0, True), ("bc", 1, True)]
    files = sorted((out / "results").rglob("*.json"))
    assert [f.name for f in files] == ["bc-s0.json", "bc-s1.json"]
    results = json.loads(files[1].read_text())
    assert results["training_seed"] == 1 and len(results["episodes"]) == 3
    assert (out / "tables").is_dir() and (out / "sweep.json").is_file()
    machine = json.loads((out / "sweep.json").read_text())["machine"]
    assert machine["logical_cpus"] >= 1 and machine["cpu"] and machine["torch_cpu_capability"]
    assert 0 < first["busy_pct"] <= 100
    assert all(c["started_at"] <= c["finished_at"] and c["cell_wall_s"] > 0 for c in first["cells"])
    (t,) = first["throughput"]
    assert t["kind"] == "bc" and t["train_updates_per_s"] > 0 and t["score_episodes_per_min"] > 0

    before = {f: f.read_bytes() for f in files}
    again = run_sweep(path, out, progress=False)          # nothing left to do
    assert not any(c["trained_this_run"] for c in again["cells"])
    assert not any(s["scored_this_run"] for c in again["cells"] for s in c["scores"])
    assert {f: f.read_bytes() for f in files} == before


@pytest.mark.parametrize(("body", "message"), [
    ("episodes = 3\n", "give at least one [[grid]] table"),
    ("bogus = 1\n[[grid]]\nkinds = ['bc']\ndatasets = ['{d}']\n", "unknown key 'bogus'"),
    ("[[grid]]\nkinds = ['gpt']\ndatasets = ['{d}']\n", "unknown model kind 'gpt'"),
    ("[[grid]]\nkinds = ['bc']\nseeds = [0, 0]\ndatasets = ['{d}']\n", "lists a value twice"),
    ("[[grid]]\nkinds = ['bc']\nseeds = [-1]\ndatasets = ['{d}']\n", "grid[0].seeds"),
    ("[[grid]]\nkinds = ['bc']\ndatasets = ['missing']\n", "grid[0].datasets"),
    ("[[grid]]\nkinds = ['splt']\nagents = ['horizon=0']\ndatasets = ['{d}']\n",
     "grid[0].agents"),
    ("recipe = 'fast'\n[[grid]]\nkinds = ['bc']\ndatasets = ['{d}']\n", "recipe"),
    ("[[grid]]\nkinds = ['bc']\ndatasets = ['{d}']\n[[grid]]\nkinds = ['bc']\n"
     "datasets = ['{d}']\n", "in the sweep twice"),
    ("[[grid\n", "not a readable TOML sweep file"),
])
def test_a_bad_sweep_file_is_one_line(tmp_path, small_dataset, body, message):
    path = _write(tmp_path, body.replace("{d}", str(small_dataset)))
    with pytest.raises(SpltBenchError) as err:
        load_sweep(path)
    assert message in str(err.value) and str(path) in str(err.value)
    assert "\n" not in str(err.value)


def test_bench_sweep_projects_the_table_from_measured_rates(tmp_path, small_dataset):
    from splt_bench.bench import bench_sweep

    path = _write(tmp_path, f"""
episodes = 4
[[grid]]
datasets = ["{small_dataset}"]
kinds = ["bc"]
seeds = [0, 1, 2]
updates = 300
agents = ["", "history=3"]
""")
    figures = bench_sweep(path, probe_updates=3, probe_episodes=2, workers=3)
    (row,) = figures["kinds"]
    assert (row["kind"], row["cells"], row["recipe_updates"]) == ("bc", 3, 300)
    assert [s["agent_options"] for s in row["scores"]] == ["", "history=3"]
    per_cell = (row["setup_s"] + 300 / row["train_updates_per_s"]
                + sum(60 * 4 / s["episodes_per_min"] for s in row["scores"]))
    # three cells on three workers: the table takes one cell's time
    assert figures["projected_wall_s"] == pytest.approx(per_cell, rel=0.02, abs=2)
    assert row["share_pct"] == 100.0 and figures["dominated_by"].startswith("bc")
    assert not list(tmp_path.glob("**/checkpoints"))      # probes live in a temporary folder
