from pathlib import Path

from splt_bench.harness.diagnose import diagnose, markdown

ROOT = Path(__file__).resolve().parent.parent / "leaderboard" / "diagnostics"


def test_committed_toy_diagnostics_regenerate_from_their_results():
    folder = ROOT / "brake-or-go-v1"
    rows = diagnose([folder])
    assert markdown(rows) == (folder / "diagnose.md").read_text()
    assert all(r["traced"] for r in rows)
    gap = {r["label"]: r["gap"]["mean"] for r in rows}
    # the planner that trusts the best world latent expects more than it gets; max-min less
    assert gap["splt:planner=max s0"] > 0 > gap["splt s0"]


def test_every_committed_results_file_with_a_trace_reads_it():
    """A results file names its trace (``<stem>.trace.parquet``, with its sha256); a copy under
    another name would break ``diagnose`` on the committed leaderboard."""
    import json

    from splt_bench.harness.trace import read_trace

    files = sorted((ROOT.parent / "results").rglob("*.json"))
    loaded = {p: json.loads(p.read_text()) for p in files}
    traced = {p: r for p, r in loaded.items() if "trace_file" in r}
    assert traced
    for path, results in traced.items():
        columns = read_trace(path, results)
        assert columns is not None and len(columns["episode"]) > 0, path
