import json
import re
import shutil
from pathlib import Path

import pytest

from splt_bench.core.errors import ResultsError
from splt_bench.core.io import sha256_file
from splt_bench.core.resources import datasets_dir
from splt_bench.harness.leaderboard import build_rows, collect, csv_text, markdown, publish
from splt_bench.harness.rescore import rescore
from splt_bench.harness.results import load_results
from splt_bench.harness.score import score

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def results_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("results")
    score("brake-or-go-v1", "autopilot:z_p=0.4", 20, out=root / "idm.json", progress=False)
    # three "training seeds" of one third-party agent (score --label --training-seed)
    for seed in (0, 1, 2):
        score("brake-or-go-v1", f"autopilot:noise=0.{seed + 1}", 20, progress=False,
              out=root / f"trained-s{seed}.json",
              overrides={"label": "trained", "training_seed": seed})
    return root


def edited(results_dir, tmp_path, edit, name="bad.json"):
    results = json.loads((results_dir / "idm.json").read_text())
    edit(results)
    path = tmp_path / name
    path.write_text(json.dumps(results))
    return path


def test_results_file_validates(results_dir):
    results = load_results(results_dir / "idm.json")
    assert results["task"]["id"] == "brake-or-go-v1"
    assert results["eval_seeds"] == list(range(20)) and results["complete"] is True
    assert len(results["episodes"]) == 20
    assert set(results["episodes"][0]) >= {"reward_sum", "progress_m", "events", "failure"}
    assert results["libraries"]["pyarrow"]


@pytest.mark.parametrize("breakage, message", [
    (lambda r: r.pop("task"), "invalid results file: field '(top level)'"),
    (lambda r: r["episodes"][3].__setitem__("return", "high"),
     "invalid results file: field 'episodes.3.return'"),
    (lambda r: r["summary"]["return"].pop("std"), "invalid results file: field 'summary.return'"),
    (lambda r: r.__setitem__("schema_version", "9.9"), "run `splt-bench rescore"),
    (lambda r: r["summary"]["return"].__setitem__("mean", 999.0),
     "field 'summary.return' disagrees with the episodes"),
    (lambda r: r["episodes"][0].__setitem__("return", 999.0),
     "field 'episodes.0.return' = 999.0 disagrees with its raw facts"),
    (lambda r: r["episodes"][0].__setitem__("success", False),
     "field 'episodes.0.success' = False disagrees"),
    (lambda r: r["episodes"][0].__setitem__("return", float("nan")),
     "field 'episodes.0.return' is NaN or Infinity"),
    (lambda r: r["summary"]["return"].__setitem__("mean", float("inf")),
     "field 'summary.return.mean' is NaN or Infinity"),
    (lambda r: r["task"].__setitem__("id", "../../../x"), "field 'task.id'"),
    (lambda r: r["task"].__setitem__("id", "/abs/x"), "field 'task.id'"),
    (lambda r: r["task"].__setitem__("id", "other-task-v1"), "is not a registered task"),
    (lambda r: r["task"].__setitem__("sha256", "0" * 64), "does not match the registered spec"),
    (lambda r: r.__setitem__("eval_seeds", list(range(1, 21))), "do not match field"),
])
def test_hostile_results_are_refused(results_dir, tmp_path, breakage, message):
    bad = edited(results_dir, tmp_path, breakage)
    with pytest.raises(ResultsError, match=re.escape(message)):
        load_results(bad)
    out = tmp_path / "deep" / "lb"
    with pytest.raises(ResultsError, match="bad.json"):
        publish([results_dir, bad], out)
    assert not (tmp_path / "x.md").exists() and not out.exists()     # nothing was written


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
    assert [r.label for r in rows] == ["autopilot:z_p=0.4", "trained"]   # by return
    trained = rows[1]
    assert trained.seeds == [0, 1, 2]
    means = [load_results(results_dir / f"trained-s{s}.json")["summary"]["return"]["mean"]
             for s in (0, 1, 2)]
    mean, std = trained.value("return")
    assert mean == pytest.approx(sum(means) / 3) and std > 0
    stats = trained.stats("return")
    assert stats["ci95_low"] < mean < stats["ci95_high"]
    assert rows[0].value("return")[1] is None


def test_runs_of_other_configurations_are_other_rows(results_dir, tmp_path):
    """Same label, other evaluation seeds: never merged into one row."""
    shutil.copytree(results_dir, tmp_path / "r")
    score("brake-or-go-v1", "autopilot:noise=0.1", 10, progress=False,
          out=tmp_path / "r" / "short.json", overrides={"label": "trained", "training_seed": 3})
    rows = build_rows(collect([tmp_path / "r"]))["brake-or-go-v1"]
    trained = [r for r in rows if r.label.startswith("trained")]
    assert len(trained) == 2 and all(re.fullmatch(r"trained #[0-9a-f]{8}", r.label)
                                     for r in trained)
    assert sorted(len(r.runs) for r in trained) == [1, 3]


def test_rows_scored_on_fewer_episodes_compare_on_the_same_seeds(results_dir, tmp_path):
    """leaderboard --eval-seeds A:B: every file cut to the same episodes, summaries recomputed."""
    shutil.copytree(results_dir, tmp_path / "r")
    score("brake-or-go-v1", "autopilot:z_p=0.4", 10, progress=False,
          out=tmp_path / "r" / "short.json", overrides={"label": "again"})
    whole = {r.label: r for r in build_rows(collect([tmp_path / "r"]))["brake-or-go-v1"]}
    same = {r.label: r for r in build_rows(collect([tmp_path / "r"]), "0:10")["brake-or-go-v1"]}
    assert whole["autopilot:z_p=0.4"].episodes == 20 and same["autopilot:z_p=0.4"].episodes == 10
    assert same["autopilot:z_p=0.4"].value("return") == same["again"].value("return")
    assert same["autopilot:z_p=0.4"].value("return") != whole["autopilot:z_p=0.4"].value("return")
    assert same["trained"].failures == 0 and same["trained"].seeds == [0, 1, 2]
    assert {r.key for r in same.values()} == {r.key for r in whole.values()}
    assert "restricted to evaluation seeds 0:10" in markdown("brake-or-go-v1", list(same.values()),
                                                             "0:10")
    with pytest.raises(ResultsError, match=r"short.json: no episodes for evaluation seeds 10-14"):
        build_rows(collect([tmp_path / "r"]), "0:15")


def test_a_config_field_added_later_at_its_default_is_the_same_row():
    """An older checkpoint's config lacks the fields its kind gained since; at their defaults
    it is the configuration a new run has (as a checkpoint loads), else another row."""
    from splt_bench.harness.leaderboard import group_key

    def run(**model):
        config = {"kind": "iql", "model": {"hidden": 256, "layers": 2, **model},
                  "train": {"seed": 0, "threads": 1}}
        return {"agent": {"config": config, "source": "checkpoint", "name": "iql",
                          "label": "iql", "label_source": "splt-bench", "params": {}},
                "task": "halfcheetah-v1", "task_options": {}, "dataset": None,
                "eval_seeds": [0, 1], "seed_split": "eval"}

    old = group_key(run())
    assert group_key(run(return_range=0.0, reward_scale=1.0)) == old
    assert group_key(run(return_range=1000.0, reward_scale=0.18)) != old


def test_runs_on_data_that_is_not_the_published_bytes_say_so(tmp_path):
    """Same agent and seeds, trained on the published dataset id: the regeneration whose
    manifest differs is its own row, labelled with its sha; the published one is not."""
    published = sha256_file(datasets_dir() / "brake-or-go-v1/idm-mix-v1/manifest.json")
    for sha, name in [(published, "pub"), ("ab12cd34" + "0" * 56, "regen")]:
        for seed in (0, 1):
            score("brake-or-go-v1", f"autopilot:noise=0.{seed + 1}", 10, progress=False,
                  out=tmp_path / "r" / f"{name}-s{seed}.json",
                  overrides={"label": "bc", "training_seed": seed,
                             "dataset": {"id": "brake-or-go-v1/idm-mix-v1",
                                         "manifest_sha256": sha}})
    rows = build_rows(collect([tmp_path / "r"]))["brake-or-go-v1"]
    assert sorted(r.label for r in rows) == ["bc", "bc (data ab12cd34)"]
    assert all(len(r.runs) == 2 for r in rows)
    md = markdown("brake-or-go-v1", rows)
    assert "| bc (data ab12cd34) |" in md and "is not the published one" in md
    assert "is not the published one" not in markdown("brake-or-go-v1", [
        r for r in rows if r.label == "bc"])


def test_duplicate_training_seed_is_refused(results_dir, tmp_path):
    shutil.copytree(results_dir, tmp_path / "r")
    shutil.copy(tmp_path / "r" / "trained-s0.json", tmp_path / "r" / "again.json")
    with pytest.raises(ResultsError, match="same run as .*again.json"):
        build_rows(collect([tmp_path / "r"]))


def test_labels_are_escaped_in_markdown_and_csv(results_dir, tmp_path):
    shutil.copytree(results_dir, tmp_path / "r")
    for name, label in [("pipe", "a|b <script>x</script>"), ("formula", "=HYPERLINK(\"x\")")]:
        score("brake-or-go-v1", "random", 20, progress=False, out=tmp_path / "r" / f"{name}.json",
              overrides={"label": label})
    rows = build_rows(collect([tmp_path / "r"]))["brake-or-go-v1"]
    md = markdown("brake-or-go-v1", rows)
    assert "a\\|b &lt;script&gt;x&lt;/script&gt;" in md and "<script>" not in md
    table = [line for line in md.splitlines() if line.startswith("|")]
    assert len({len(re.findall(r"(?<!\\)\|", line)) for line in table}) == 1   # same columns
    csv = csv_text("brake-or-go-v1", rows)
    assert "'=HYPERLINK" in csv and "\n=HYPERLINK" not in csv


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
    assert re.search(r"\| trained \| 3 \| 60 \| \d+\.\d ± \d+\.\d \|", md)
    assert "(paper 78.6)" in md                      # IDM(t) beside the paper's number


@pytest.mark.parametrize("name", ["legacy-results-1.0.json", "legacy-nocrash-1.0.json"])
def test_rescore_brings_legacy_files_to_the_current_version(tmp_path, name):
    path = tmp_path / name
    shutil.copy(DATA / name, path)
    legacy = json.loads(path.read_text())
    with pytest.raises(ResultsError, match="run `splt-bench rescore"):
        load_results(path)
    _, changed = rescore(path)
    assert changed
    results = load_results(path)
    assert results["rescored_from"]["scoring_version"] == "lb1"
    for old, new in zip(legacy["episodes"], results["episodes"], strict=True):
        for key in ("return", "success", "route_completion", "driving_score", "collisions"):
            assert new[key] == pytest.approx(old[key]), key        # no failures: nothing moves
    assert rescore(path) == (results, False)          # idempotent, bytes untouched


@pytest.mark.parametrize("folder, results, seed_slice", [
    ("leaderboard", "leaderboard/results", None),
    ("leaderboard/diagnostics/failure-weight/highway-leaderboard-v2",
     "leaderboard/diagnostics/failure-weight/highway-leaderboard-v2/results", None),
    ("leaderboard/same-seeds/highway-leaderboard-v2", "leaderboard/results/highway-leaderboard-v2",
     "0:20")])
def test_committed_leaderboard_is_regenerated_byte_for_byte(tmp_path, folder, results, seed_slice):
    repo = Path(__file__).resolve().parent.parent
    root = repo / folder
    shutil.copytree(repo / results, tmp_path / results)     # the page links the results files
    publish([tmp_path / results], tmp_path / folder, seed_slice)
    command = f"splt-bench leaderboard {results} --out {folder}" + (
        f" --eval-seeds {seed_slice}" if seed_slice else "")
    for sub in ("tables", "plots"):
        for committed in sorted((root / sub).iterdir()):
            assert (tmp_path / folder / sub / committed.name).read_bytes() == (
                committed.read_bytes()), f"{committed} is stale: run `{command}`"
    assert (tmp_path / folder / "index.html").read_bytes() == (root / "index.html").read_bytes()


def test_splt1_results_are_read_by_upgrading_in_memory(tmp_path):
    """Committed schema-2.0 / splt-1 files keep their bytes and load with an empty gap; an
    edited one is still refused."""
    from splt_bench.core.errors import ResultsError
    from splt_bench.harness.results import load_results

    committed = Path(__file__).resolve().parent.parent / "leaderboard/results/brake-or-go-v1"
    path = committed / "bc-s0.json"
    old = json.loads(path.read_text())
    assert (old["schema_version"], old["scoring_version"]) == ("2.0", "splt-1")
    results = load_results(path)
    assert results["upgraded_from"] == {"schema_version": "2.0", "scoring_version": "splt-1"}
    assert results["summary"]["optimism_gap"]["mean"] is None
    assert results["summary"]["return"] == old["summary"]["return"]
    old["summary"]["return"]["mean"] += 1.0
    edited = tmp_path / "edited.json"
    edited.write_text(json.dumps(old))
    with pytest.raises(ResultsError, match="field 'summary.return' disagrees"):
        load_results(edited)


def test_every_version_of_a_control_task_shows_the_d4rl_numbers_of_its_environment():
    from splt_bench.harness.leaderboard import paper_value

    for task in ("hopper-v1", "hopper-v2"):
        for dataset in ("medium-v1", "medium-v2"):
            assert paper_value(f"{task}.{dataset}", "bc", "normalized_score")[0] == "63.9"
        assert paper_value(f"{task}.medium-expert-v1", "splt", "normalized_score")[0] == \
            "104.8 ± 2.6"
    assert paper_value("halfcheetah-v1.medium-v1", "bc", "normalized_score")[0] == "43.1"
    assert paper_value("hopper-v2.medium-v1", "bc (10,000 updates)", "normalized_score")[0] == \
        "63.9"                                     # the same method on a longer recipe
    assert paper_value("hopper-v2.medium-v1", "splt:planner=max", "normalized_score") is None
    assert paper_value("hopper-v2.medium-v1", "my-agent", "normalized_score") is None
    assert paper_value("brake-or-go-v1", "splt", "return")[0] == "78.5 ± 0.2"
