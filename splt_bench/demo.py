"""``splt-bench demo``: the default job, end to end on the toy task."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console

from splt_bench.data.generate import generate
from splt_bench.harness.leaderboard import markdown, publish
from splt_bench.harness.score import score

TASK = "brake-or-go-v1"
DEMO_AGENTS = {  # results file name -> agent spec
    "idm-t": "autopilot:z_p=0.4",
    "behaviour-mix": "autopilot",
    "always-accelerate": "constant:action=1.0",
    "random": "random",
    "splt": "splt-toy-reference",
    "splt-max-planner": "splt-toy-reference:planner=max",
}


def run(out: Path, steps: int, episodes: int, console: Console) -> None:
    data = out / "data" / TASK
    console.print(f"[bold]1. generate[/bold] {steps} toy transitions -> {data}")
    manifest = generate(TASK, steps, 0, data)
    console.print(f"   {manifest['totals']['episodes']} episodes, "
                  f"{manifest['totals']['shards']} shard(s)")
    console.print(f"[bold]2. score[/bold] built-in agents and the reference SPLT checkpoint on "
                  f"{episodes} evaluation episodes")
    for name, agent in DEMO_AGENTS.items():
        results = score(TASK, agent, episodes, out=out / "results" / TASK / f"{name}.json",
                        progress=False)
        s = results["summary"]
        console.print(f"   {agent:<32} return {s['return']['mean']:6.1f}   success "
                      f"{s['success_rate']['mean']:5.1f} %   ({results['wall_time_s']:.1f} s)")
    console.print("[bold]3. leaderboard[/bold]")
    tables = publish([out / "results"], out / "leaderboard")
    console.print(markdown(TASK, tables[TASK]), highlight=False)
    console.print(f"tables, plots and index.html in {out / 'leaderboard'}; train your own SPLT "
                  f"with `splt-bench train splt --dataset {data} --out runs/splt`")
