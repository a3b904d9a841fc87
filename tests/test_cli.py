import json

from typer.testing import CliRunner

from splt_bench.cli import app

runner = CliRunner()


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args], catch_exceptions=False)


def test_tasks():
    result = invoke("tasks")
    assert result.exit_code == 0
    assert "brake-or-go-v1" in result.output and "splt_bench/BrakeOrGo-v1" in result.output


def test_generate_verify_score_leaderboard(tmp_path):
    data = tmp_path / "data"
    result = invoke("generate", "brake-or-go-v1", "--steps", 500, "--out", data, "--no-progress")
    assert result.exit_code == 0, result.output
    assert "brake-or-go-v1/idm-mix-v1" in result.output and "transitions" in result.output
    assert invoke("verify", data).exit_code == 0
    out = tmp_path / "results" / "idm.json"
    result = invoke("score", "--agent", "autopilot:z_p=0.4", "--task", "brake-or-go-v1",
                    "--eval-seeds", "200:220", "--out", out, "--no-progress")
    assert result.exit_code == 0, result.output
    assert json.loads(out.read_text())["eval_seeds"] == list(range(200, 220))
    result = invoke("leaderboard", tmp_path / "results", "--out", tmp_path / "lb")
    assert result.exit_code == 0 and "autopilot:z_p=0.4" in result.output
    assert (tmp_path / "lb" / "index.html").exists()


def test_errors_are_one_line_with_exit_code_2(tmp_path):
    cases = [
        (("generate", "nope-v1", "--out", tmp_path / "x"), "unknown task 'nope-v1'"),
        (("score", "--agent", "autopilot", "--eval-seeds", "990:1010"),
         "not inside the evaluation seeds [0, 1000)"),
        (("score", "--agent", "teleport"), "unknown agent 'teleport'"),
        (("verify", tmp_path), "no manifest.json"),
        (("leaderboard", tmp_path / "missing"), "no such results file"),
        (("train", "bc", "--dataset", tmp_path, "--out", tmp_path / "run", "--checkpoint-every",
          "0"), "--checkpoint-every = 0 should be at least 1"),
        (("train", "tt", "--dataset", tmp_path, "--out", tmp_path / "run", "--eval-every", 5,
          "--eval-agent", "beam_width=0"), "beam_width = 0 should be an integer in [1, 4096]"),
        (("train", "splt", "--dataset", tmp_path, "--out", tmp_path / "run", "--model",
          "window"), "parameter 'window' should be key=value"),
        (("curve", tmp_path, "--agent", "horizon=2.5"), "horizon = 2.5 should be an integer"),
    ]
    for args, message in cases:
        result = invoke(*args)
        assert result.exit_code == 2, args
        lines = result.output.strip().splitlines()
        assert len(lines) == 1 and message in lines[0], result.output


def test_demo(tmp_path):
    result = invoke("demo", "--out", tmp_path / "demo", "--steps", 1000, "--episodes", 10)
    assert result.exit_code == 0, result.output
    assert "autopilot:z_p=0.4" in result.output and "splt-toy-reference" in result.output
    assert "| splt |" in result.output and "| splt:planner=max |" in result.output
    assert (tmp_path / "demo" / "leaderboard" / "tables" / "brake-or-go-v1.md").exists()


def test_export_minari_from_the_command_line(small_dataset, tmp_path):
    import pytest

    pytest.importorskip("minari")
    result = invoke("export", small_dataset, "--format", "minari", "--id", "me/toy/small-v1",
                    "--root", tmp_path)
    assert result.exit_code == 0, result.output
    assert (tmp_path / "me" / "toy" / "small-v1" / "data" / "metadata.json").exists()
    again = invoke("export", small_dataset, "--id", "me/toy/small-v1", "--root", tmp_path)
    assert again.exit_code == 2 and "already there" in again.output
    bad = invoke("export", small_dataset, "--format", "rlds", "--root", tmp_path)
    assert bad.exit_code == 2 and "--format = 'rlds' is not known" in bad.output
