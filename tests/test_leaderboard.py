import copy
import json
import re

import pytest

from splt_bench.errors import ResultsError
from splt_bench.harness.leaderboard import build_rows, collect, publish
from splt_bench.harness.results import load_results
from splt_bench.harness.score import score


@pytest.fixture(scope="module")
def results_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("results")
    score("brake-or-go-v1", "autopilot:z_p=0.4", 20, out=root / "idm.json", progress=False)
    base = score("brake-or-go-v1", "autopilot", 20, progress=False)
    # three "training seeds" of one agent label, with hand-set return means
    for seed, mean in [(0, 70.0), (1, 72.0), (2, 74.0)]:
        run = copy.deepcopy(base)
        run["agent"]["label"] = "trained"
        run["training_seed"] = seed
        run["summary"]["return"]["mean"] = mean
        (root / f"trained-s{seed}.json").write_text(json.dumps(run))
    return root


def test_results_file_validates(results_dir):
    results = load_results(results_dir / "idm.json")
    assert results["task"]["id"] == "brake-or-go-v1"
    assert results["eval_seeds"] == list(range(20))
    assert len(results["episodes"]) == 20
    assert set(results["summary"]) >= {"return", "success_rate", "speed", "route_completion",
                                       "driving_score", "collisions_per_km",
                                       "infractions_per_km", "optimism_gap"}
    assert results["libraries"]["pyarrow"]


@pytest.mark.parametrize("breakage, field", [
    (lambda r: r.pop("task"), "(top level)"),
    (lambda r: r["episodes"][3].__setitem__("return", "high"), "episodes.3.return"),
    (lambda r: r["summary"]["return"].pop("std"), "summary.return"),
    (lambda r: r.__setitem__("schema_version", "9.9"), "schema_version"),
])
def test_invalid_results_are_rejected(results_dir, tmp_path, breakage, field):
    results = json.loads((results_dir / "idm.json").read_text())
    breakage(results)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(results))
    expected = re.escape(f"bad.json: invalid results file: field '{field}'")
    with pytest.raises(ResultsError, match=expected):
        load_results(bad)
    with pytest.raises(ResultsError, match="bad.json"):
        publish([results_dir, bad], tmp_path / "lb")


def test_not_json_is_rejected(tmp_path):
    bad = tmp_path / "x.json"
    bad.write_text("{oops")
    with pytest.raises(ResultsError, match="x.json: not valid JSON"):
        load_results(bad)
    (tmp_path / "empty").mkdir()
    with pytest.raises(ResultsError, match="no results files"):
        collect([tmp_path / "empty"])


def test_training_seeds_are_grouped_as_mean_and_std(results_dir):
    rows = build_rows(collect([results_dir]))["brake-or-go-v1"]
    assert [r.label for r in rows] == ["autopilot:z_p=0.4", "trained"]
    trained = rows[1]
    assert trained.seeds == [0, 1, 2]
    assert trained.value("return") == (pytest.approx(72.0), pytest.approx(2.0))
    assert rows[0].value("return")[1] is None


def test_leaderboard_is_deterministic(results_dir, tmp_path):
    publish([results_dir], tmp_path / "a")
    publish([results_dir], tmp_path / "b")
    files = sorted(p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*")
                   if p.is_file())
    assert {str(f) for f in files} == {
        "index.html", "tables/brake-or-go-v1.md", "tables/brake-or-go-v1.csv",
        "plots/brake-or-go-v1-metrics.png", "plots/brake-or-go-v1-returns.png"}
    for f in files:
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f
    md = (tmp_path / "a" / "tables/brake-or-go-v1.md").read_text()
    assert "| trained | 3 | 60 | 72.0 ± 2.0 |" in md



def test_committed_leaderboard_is_regenerated_byte_for_byte(tmp_path):
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent / "leaderboard"
    publish([root / "results"], tmp_path)
    for sub in ("tables", "plots"):
        for committed in sorted((root / sub).iterdir()):
            assert (tmp_path / sub / committed.name).read_bytes() == committed.read_bytes(), (
                f"{committed} is stale: run `splt-bench leaderboard leaderboard/results "
                "--out leaderboard`")
    assert (tmp_path / "index.html").read_bytes() == (root / "index.html").read_bytes()
