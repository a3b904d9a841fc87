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
