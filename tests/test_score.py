"""``score --out``: an interrupted run resumes from its finished chunks, with the same results."""

import pytest

import splt_bench.harness.score as score_module
from splt_bench.core.errors import OptionsError, ResultsError
from splt_bench.harness.results import read_results
from splt_bench.harness.score import score

SAME = ("eval_seeds", "episodes", "summary", "complete", "agent", "task", "chunk_size",
        "prediction_terms")


def _interrupt_in_third_chunk(monkeypatch, seen_on_disk):
    """run_episodes that finishes two chunks, then one episode of the third, then Ctrl-C."""
    real, calls = score_module.run_episodes, []

    def run(spec, agent, seeds, options, *, on_record, **kw):
        calls.append(list(seeds))
        if len(calls) == 3:
            out = seen_on_disk["out"]
            seen_on_disk["episodes"] = [e["seed"] for e in read_results(out)["episodes"]]
            real(spec, agent, seeds[:1], options[:1], on_record=on_record, **kw)
            raise KeyboardInterrupt
        return real(spec, agent, seeds, options, on_record=on_record, **kw)

    monkeypatch.setattr(score_module, "run_episodes", run)


def _spy(monkeypatch):
    real, calls = score_module.run_episodes, []

    def run(spec, agent, seeds, *args, **kw):
        calls.append(list(seeds))
        return real(spec, agent, seeds, *args, **kw)

    monkeypatch.setattr(score_module, "run_episodes", run)
    return calls


def test_a_resumed_score_runs_only_unfinished_chunks_and_equals_an_uninterrupted_one(
        tmp_path, monkeypatch):
    agent = "autopilot:noise=0.3"                 # draws per episode: seeds matter
    whole = score("brake-or-go-v1", agent, 10, batch_size=3, progress=False,
                  out=tmp_path / "whole.json")
    out = tmp_path / "r.json"
    disk = {"out": out}
    with monkeypatch.context() as m:
        _interrupt_in_third_chunk(m, disk)
        with pytest.raises(KeyboardInterrupt):
            score("brake-or-go-v1", agent, 10, batch_size=3, progress=False, out=out)
    assert disk["episodes"] == [0, 1, 2, 3, 4, 5]     # written as each chunk finished
    partial = read_results(out)
    assert partial["complete"] is False and partial["eval_seeds"] == [0, 1, 2, 3, 4, 5, 6]
    assert partial["planned_eval_seeds"] == list(range(10))

    calls = _spy(monkeypatch)
    resumed = score("brake-or-go-v1", agent, 10, batch_size=3, progress=False, out=out)
    assert calls == [[6, 7, 8], [9]]               # seed 6's chunk again, whole
    assert {k: resumed[k] for k in SAME} == {k: whole[k] for k in SAME}
    assert read_results(out) == resumed and "planned_eval_seeds" not in resumed
    assert resumed["chunk_size"] == 3


def test_a_fanned_out_score_resumes_by_chunk(tmp_path, monkeypatch):
    # the chunks run in this process (the executor's own tests cover the processes)
    monkeypatch.setattr(score_module, "ordered_map",
                        lambda executor, fn, items, n: (fn(*item) for item in items))
    whole = score("brake-or-go-v1", "random", 8, workers=4, progress=False)
    real, chunks = score_module.score_chunk, []

    def chunk(*args):
        chunks.append(args[3])
        if len(chunks) == 3:
            raise KeyboardInterrupt
        return real(*args)

    out = tmp_path / "r.json"
    monkeypatch.setattr(score_module, "score_chunk", chunk)
    with pytest.raises(KeyboardInterrupt):
        score("brake-or-go-v1", "random", 8, workers=4, progress=False, out=out)
    assert read_results(out)["eval_seeds"] == [0, 1, 2, 3]
    chunks.clear()
    monkeypatch.setattr(score_module, "score_chunk", real)
    resumed = score("brake-or-go-v1", "random", 8, workers=4, progress=False, out=out)
    assert {k: resumed[k] for k in SAME} == {k: whole[k] for k in SAME}


@pytest.mark.parametrize("change, match", [
    ({"agent": "autopilot:noise=0.1"}, "another agent"),
    ({"batch_size": 4}, "another chunk_size"),
    ({"episodes": 12}, "another planned_eval_seeds"),
    ({"task_options": {"brake_probability": 0.2}}, "another task"),
    ({"trace": True}, "--trace and --video runs do not resume"),
])
def test_a_partial_run_of_another_command_is_refused_and_kept(tmp_path, monkeypatch, change,
                                                              match):
    out = tmp_path / "r.json"
    with monkeypatch.context() as m:
        _interrupt_in_third_chunk(m, {"out": out})
        with pytest.raises(KeyboardInterrupt):
            score("brake-or-go-v1", "autopilot:noise=0.3", 10, batch_size=3, progress=False,
                  out=out)
    before = out.read_bytes()
    kw = {"agent": "autopilot:noise=0.3", "episodes": 10, "batch_size": 3, **change}
    with pytest.raises((ResultsError, OptionsError), match=match):
        score("brake-or-go-v1", kw.pop("agent"), kw.pop("episodes"), progress=False, out=out,
              **kw)
    assert out.read_bytes() == before


def test_a_finished_results_file_is_scored_again_and_replaced(tmp_path):
    out = tmp_path / "r.json"
    first = score("brake-or-go-v1", "random", 3, progress=False, out=out)
    again = score("brake-or-go-v1", "random", 3, progress=False, out=out)
    assert again["episodes"] == first["episodes"] and read_results(out) == again
