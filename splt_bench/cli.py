"""The ``splt-bench`` command line. Each command parses its options and calls a library function."""

from __future__ import annotations

import functools
import json
import sys
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.table import Table

from splt_bench.core.errors import SpltBenchError
from splt_bench.core.executor import parse_executor
from splt_bench.core.memory import keep_freed_memory

app = typer.Typer(help="splt-bench: offline RL benchmarks for stochastic driving.",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)
bench_app = typer.Typer(help="Throughput benchmarks (figures and ratios).", no_args_is_help=True)
app.add_typer(bench_app, name="bench")
tune_app = typer.Typer(help="Hyperparameter choices on the tuning seeds.", no_args_is_help=True)
app.add_typer(tune_app, name="tune")
# Piped output gets wide lines rather than wrapped tables.
out = Console(width=None if sys.stdout.isatty() else 160, soft_wrap=True)
err = Console(stderr=True, soft_wrap=True)


def _errors(fn):
    """One-line message and exit code 2 for splt-bench errors; 130 on Ctrl-C. Commands say what
    an interruption keeps (``KEEPS``)."""
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        keep_freed_memory()          # this process and the workers it starts
        try:
            return fn(*args, **kwargs)
        except SpltBenchError as e:
            err.print(f"[red]error:[/red] {e}", highlight=False, soft_wrap=True)
            raise typer.Exit(2) from None
        except KeyboardInterrupt:
            err.print(f"interrupted: {KEEPS.get(fn.__name__, 'nothing was written')}",
                      highlight=False)
            raise typer.Exit(130) from None
    return wrapper


KEEPS = {
    "generate": "finished shards are kept; re-run the same command to resume",
    "train_oracle": "the last 10,000-step state is kept; re-run the same command to resume",
    "train": "the last checkpoint is kept; re-run the same command to resume",
    "score": "the finished episodes are in the --out file with complete: false; re-run the same "
             "command to resume from its finished chunks (no --out: nothing was written)",
}


def _positive(name: str, value: int | float | None, low: float = 1) -> None:
    if value is not None and not value >= low:
        raise SpltBenchError(f"{name} = {value} should be at least {low:g}")


@app.command()
@_errors
def tasks() -> None:
    """List the registered tasks."""
    from splt_bench.tasks import list_tasks

    table = Table("task id", "version", "gymnasium id", "obs", "action", "eval seeds",
                  "dial (default)", "tags")
    for spec in list_tasks():
        dial = f"{spec.dial.name} ({spec.dial.default:g})" if spec.dial else "-"
        table.add_row(spec.id, str(spec.version), spec.gym_id, str(spec.obs_dim),
                      str(spec.action_dim), str(spec.eval_seeds), dial, ", ".join(spec.tags))
    out.print(table)


TaskOptions = Annotated[list[str] | None, typer.Option(
    help="NAME=VALUE: the task's stochasticity dial in [0, 1] (see `splt-bench tasks`)")]


def parse_task_options(items: list[str] | None) -> dict[str, float]:
    """``--task-option NAME=VALUE`` items as a dict (range-checked by the task)."""
    options: dict[str, float] = {}
    for item in items or []:
        name, eq, value = item.partition("=")
        try:
            options[name] = float(value)
        except ValueError:
            raise SpltBenchError(f"--task-option {item!r} should be NAME=NUMBER") from None
        if not eq or not name:
            raise SpltBenchError(f"--task-option {item!r} should be NAME=NUMBER")
    return options


ExecutorOption = Annotated[str, typer.Option(
    "--executor", help="where the work runs: local (this machine's processes), ray (a local "
                       "Ray instance, or the cluster RAY_ADDRESS names) or ray:ADDRESS")]


@app.command()
@_errors
def generate(
    task: Annotated[str, typer.Argument(help="task id, e.g. brake-or-go-v1")],
    out_dir: Annotated[Path, typer.Option("--out", help="dataset folder")],
    steps: Annotated[int, typer.Option(help="at least this many transitions")] = 100_000,
    seed: Annotated[int, typer.Option(help="base seed of the episode seed streams")] = 0,
    workers: Annotated[int, typer.Option(help="shards at once: local processes, or Ray tasks "
                                              "in flight")] = 1,
    executor: ExecutorOption = "local",
    episodes_per_shard: Annotated[int | None, typer.Option(help="default: the task spec's")] = None,
    progress: Annotated[bool, typer.Option(help="show a progress bar")] = True,
    reference: Annotated[bool, typer.Option(help="then record the expert return on the task's "
                                                 "tuning seeds (reference.json)")] = True,
    task_option: TaskOptions = None,
    recipe: Annotated[str | None, typer.Option(help="a dataset recipe of the task's spec "
                                                    "([datasets.NAME]); default: its [dataset]")]
    = None,
) -> None:
    """Generate (or resume) a versioned dataset with the task's oracle recipe."""
    from splt_bench.data.generate import generate as run

    _positive("--steps", steps)
    _positive("--workers", workers)
    _positive("--episodes-per-shard", episodes_per_shard)
    if not 0 <= seed < 2**31:
        raise SpltBenchError(f"--seed = {seed} should be in [0, 2**31)")

    manifest = run(task, steps, seed, out_dir, workers, episodes_per_shard, progress,
                   parse_task_options(task_option), recipe, parse_executor(executor))
    _print_manifest(out_dir, manifest)
    if reference:
        _reference(out_dir)


@app.command("train-oracle")
@_errors
def train_oracle(
    task: Annotated[str, typer.Argument(help="a control task id, e.g. halfcheetah-v1")],
    seed: Annotated[int, typer.Option(help="oracle run S (env seed: the spec's seeds.oracle "
                                           "start + S)")] = 0,
    steps: Annotated[int | None, typer.Option(help="environment steps; default: the spec's "
                                                   "expert_steps")] = None,
    out_dir: Annotated[Path | None, typer.Option("--out", help="run folder; default: "
                                                 "runs/oracles/TASK/sac-sS")] = None,
) -> None:
    """Train a MuJoCo task's SAC oracle (stable-baselines3); resumes a killed run.

    Writes the actor every 10,000 steps as safetensors (actor-STEPS.safetensors) and the
    evaluation curve on the tuning seeds; the spec's medium_steps and expert_steps snapshots
    are the oracles (commit them under splt_bench/reference_models/oracles/TASK/sac-sS/)."""
    from splt_bench.oracles.sac import train_sac
    from splt_bench.tasks.registry import get_spec

    spec = get_spec(task)
    if not spec.is_control or "oracle" not in spec.seeds:
        raise SpltBenchError(f"train-oracle trains the SAC oracles of control tasks; {task} is "
                             "not one")
    oracle_seeds = spec.seeds["oracle"]
    if not 0 <= seed < len(oracle_seeds):
        raise SpltBenchError(f"--seed = {seed} should be in [0, {len(oracle_seeds)})")
    steps = steps or int(spec.params["expert_steps"])
    _positive("--steps", steps)
    out_dir = out_dir or Path("runs") / "oracles" / task / f"sac-s{seed}"
    curve = train_sac(spec.params["gym_env"], oracle_seeds.start + seed, steps, out_dir,
                      eval_seed=spec.seeds["tune"].start, resume=True,
                      log=lambda m: err.print(m, highlight=False))
    out.print(f"{task} oracle run {seed}: {curve[-1]['steps']} steps, evaluation return "
              f"{curve[-1]['eval_return']:.1f} ({out_dir})", highlight=False)


def _reference(path: Path) -> None:
    from splt_bench.data import load
    from splt_bench.data.reference import write

    dataset = load(path)
    ref, where = dataset.manifest.get("reference"), path / "manifest.json"
    if ref is None:                 # v1 tasks: beside the manifest
        ref, where = write(path, dataset.dataset_id, dataset.sha256, dataset.task_id), \
            path / "reference.json"
    out.print(f"{where}: expert return {ref['expert_return']:.4g} "
              f"({ref['expert']} on {ref['task_id']} tuning seeds {ref['seeds']})",
              highlight=False)


@app.command()
@_errors
def reference(path: Annotated[Path, typer.Argument(help="dataset folder")]) -> None:
    """Measure a dataset's expert return (DT(e)'s target) on its task's tuning seeds and keep it
    beside the manifest, in reference.json (v2 tasks' manifests carry it already)."""
    _reference(path)


def _print_manifest(path: Path, manifest: dict) -> None:
    from splt_bench.core.io import sha256_file

    totals = manifest["totals"]
    out.print(f"{manifest['dataset_id']} in {path}: {totals['rows']} transitions, "
              f"{totals['episodes']} episodes, {totals['shards']} shards; manifest sha256 "
              f"{sha256_file(path / 'manifest.json')}", highlight=False)


@app.command()
@_errors
def verify(
    path: Annotated[Path, typer.Argument(help="dataset folder")],
    against: Annotated[Path | None, typer.Option(help="a published manifest.json, e.g. "
                                                      "datasets/<task>/<name>/manifest.json")]
    = None,
) -> None:
    """Check a dataset's files against its manifest (and against a published manifest)."""
    from splt_bench.core.io import read_json
    from splt_bench.data import load
    from splt_bench.data.reader import compare_manifests

    dataset = load(path)
    _print_manifest(path, dataset.manifest)
    out.print("ok: every file matches the dataset's manifest")
    if against is not None:
        out.print(compare_manifests(dataset.manifest, read_json(against, "published manifest"),
                                    str(against)), highlight=False)


@app.command()
@_errors
def export(
    path: Annotated[Path, typer.Argument(help="dataset folder")],
    format: Annotated[str, typer.Option("--format", help="minari")] = "minari",
    dataset_id: Annotated[str | None, typer.Option(
        "--id", help="NAMESPACE/NAME-vN (default splt-bench/<task>/<recipe>-v<version>)")]
    = None,
    data_format: Annotated[str, typer.Option(help="Minari storage: arrow or hdf5 (needs h5py)")]
    = "arrow",
    root: Annotated[Path | None, typer.Option(
        "--root", help="Minari's datasets folder (default $MINARI_DATASETS_PATH or "
                       "~/.minari/datasets)")] = None,
) -> None:
    """Export a dataset for another tool: a Minari dataset, loadable with
    minari.load_dataset(ID), whose recover_environment() is the task's env."""
    from splt_bench.data import load
    from splt_bench.interop.minari import export_minari

    if format != "minari":
        raise SpltBenchError(f"--format = {format!r} is not known (known: minari; for d3rlpy "
                             "use splt_bench.interop.d3rlpy.to_mdp_dataset)")
    folder = export_minari(load(path), dataset_id, root, data_format)
    out.print(f"Minari dataset written to {folder}")


@app.command()
@_errors
def score(
    agent: Annotated[str, typer.Option(help="autopilot[:k=v], random, constant:action=..., "
                                            "or package.module:factory")],
    task: Annotated[str, typer.Option(help="task id")] = "brake-or-go-v1",
    episodes: Annotated[int | None, typer.Option(help="first N evaluation seeds (default 100)")]
    = None,
    eval_seeds: Annotated[str | None, typer.Option(help="slice A:B of the evaluation seeds")]
    = None,
    out_file: Annotated[Path | None, typer.Option(
        "--out", help="results JSON; an unfinished one of the same command is resumed")] = None,
    batch_size: Annotated[int, typer.Option(help="episodes run at once (a chunk: what a "
                                                 "resumed run skips or runs again)")] = 256,
    step_timeout: Annotated[float, typer.Option(help="seconds per agent step (a batched "
                                                     "agent: per live episode)")] = 30.0,
    isolate: Annotated[bool, typer.Option(help="run checkpoint and module:factory agents in a "
                                               "worker process")] = True,
    agent_memory_gb: Annotated[float | None, typer.Option(
        help="address-space limit of the agent's worker (default: 75 % of RAM)")] = None,
    label: Annotated[str | None, typer.Option(help="leaderboard row name for this agent")]
    = None,
    dataset: Annotated[Path | None, typer.Option(help="the dataset folder the agent was "
                                                      "trained on (recorded as provenance)")]
    = None,
    training_seed: Annotated[int | None, typer.Option(help="the agent's training seed "
                                                           "(runs of one agent aggregate)")]
    = None,
    progress: Annotated[bool, typer.Option(help="show a progress bar")] = True,
    task_option: TaskOptions = None,
    trace: Annotated[bool, typer.Option(help="also write one row per decision (predicted and "
                                             "realised return, the planner's facts) to "
                                             "<out>.trace.parquet; see `splt-bench diagnose`")]
    = False,
    video: Annotated[int, typer.Option(help="also write the first N episodes as GIFs, "
                                            "<out>.video-<seed>.gif (the task's renderer)")]
    = 0,
    workers: Annotated[int, typer.Option(help="split the seeds into this many chunks, each "
                                              "scored by its own copy of the agent: local "
                                              "processes, or Ray tasks in flight")] = 1,
    executor: ExecutorOption = "local",
) -> None:
    """Score an agent on a task's evaluation seeds; an interrupted run resumes (same command)."""
    from splt_bench.harness.score import provenance
    from splt_bench.harness.score import score as run

    if agent_memory_gb is not None and not 0.5 <= agent_memory_gb <= 4096:
        raise SpltBenchError(f"--agent-memory-gb = {agent_memory_gb} should be in [0.5, 4096]")
    _positive("--workers", workers)
    overrides = provenance(label, dataset, training_seed)
    results = run(task, agent, episodes, eval_seeds, out_file, batch_size, step_timeout,
                  progress, isolate=isolate, overrides=overrides, memory_gb=agent_memory_gb,
                  task_options=parse_task_options(task_option), trace=trace, video=video,
                  executor=parse_executor(executor), workers=workers)
    print_summary(results)
    if out_file is not None:
        out.print(f"results written to {out_file}")
    if video:
        out.print(f"videos of the first {min(video, len(results['episodes']))} episodes beside "
                  "it (*.video-<seed>.gif)")


@app.command()
@_errors
def diagnose(
    results: Annotated[list[Path], typer.Argument(help="results files or folders")],
    out_dir: Annotated[Path | None, typer.Option(
        "--out", help="also write diagnose.md and diagnose.png here")] = None,
) -> None:
    """Predicted vs realised returns and planner traces of scored runs (see `score --trace`)."""
    from splt_bench.harness.diagnose import _terms
    from splt_bench.harness.diagnose import diagnose as run

    rows = run(results, out_dir)
    names = [k for k in ("world_spread", "min_max_disagree", "beam_spread")
             if any(k in r["trace"] for r in rows)]      # all of them: --out's diagnose.md
    table = Table("agent", "episodes", "terms", "decisions", "predicted", "realised",
                  "gap [95% CI]", "success %", *names)
    for r in rows:
        g = r["gap"]
        gap = "-" if g["mean"] is None else (f"{g['mean']:.2f} [{g['ci95_low']:.2f}, "
                                             f"{g['ci95_high']:.2f}]")
        table.add_row(r["label"], str(r["episodes"]), _terms(r["terms"]), str(r["decisions"]),
                      *["-" if r[k] is None else f"{r[k]:.2f}" for k in ("predicted",
                                                                         "realised")],
                      gap, f"{r['success']:.1f}",
                      *["-" if k not in r["trace"] else f"{r['trace'][k]:.3f}" for k in names])
    out.print(table)
    if out_dir is not None:
        out.print(f"written to {out_dir}/diagnose.md and {out_dir}/diagnose.png")


@app.command()
@_errors
def inspect(
    folder: Annotated[Path, typer.Argument(help="an SPLT checkpoint folder")],
    dataset: Annotated[Path, typer.Option(help="dataset folder (usually the one it was "
                                               "trained on)")],
    windows: Annotated[int, typer.Option(help="windows sampled from the dataset")] = 2048,
    out_dir: Annotated[Path | None, typer.Option(
        "--out", help="also write inspect.json and inspect.png here")] = None,
) -> None:
    """Latent usage and KL, world-decoder error and return spread across world latents."""
    from splt_bench.core.io import atomic_write_bytes, atomic_write_json
    from splt_bench.harness.health import inspect_checkpoint, plot

    _positive("--windows", windows)
    report = inspect_checkpoint(folder, dataset, windows)
    table = Table("latent", "KL to prior (bits)", "information (bits)", "usage of each value",
                  title=f"{folder} on {report['dataset']['id']} ({report['windows']} windows)")
    for side in ("world", "policy"):
        for lat in report[f"{side}_latents"]:
            table.add_row(f"{side} {lat['latent']}", f"{lat['kl_bits']:.3f}",
                          f"{lat['information_bits']:.3f}",
                          " / ".join(f"{u:.2f}" for u in lat["usage"]))
    out.print(table)
    errors = Table("world decoder head", "MSE, own latent", "MSE, any latent")
    for head, e in report["world_decoder_error"].items():
        errors.add_row(head, f"{e['own_latent']:.4f}", f"{e['any_latent']:.4f}")
    out.print(errors)
    rs = report["return_spread"]
    share = ("-" if rs["share_of_value_range"] is None
             else f"{100 * rs['share_of_value_range']:.1f} %")
    out.print(f"predicted r + γV spread across world latents: {rs['mean']:.3f} (the data's "
              f"5-95 % value range is {rs['value_range_5_95']:.3f}; {share} of it)",
              highlight=False)
    fails = report["failures"]
    if fails is None:
        out.print("no failure steps (terminal steps with a negative reward) in the dataset")
    else:
        for head, at in (("reward", "r_t at"), ("value", "V_t-1 before")):
            if fails[f"predicted_{head}"] is None:
                continue
            pred = Table(f"predicted {at} the failure", "mean", "reaches half the realised",
                         title=f"{fails.get(f'{head}_steps', fails['steps'])} failure steps (a "
                         "failure once per window holding it, the value head's where a step "
                         f"precedes it); realised {head} {fails[f'realised_{head}']:.2f}")
            for name, p in fails[f"predicted_{head}"].items():
                pred.add_row(name.replace("_", " "), f"{p['mean']:.2f}",
                             f"{100 * p['caught']:.1f} %")
            out.print(pred)
    planner = report.get("planner")
    if planner is not None:
        ranges = planner["policy_range"]
        shares = " / ".join(f"{share:.2f}" for share in planner["worst_world_share"])
        out.print(f"planner on {planner['contexts']} dataset contexts (h = {planner['horizon']}):"
                  f" the max-min choice's worst world latent {shares}; R across world latents "
                  f"{planner['world_range']:.2f}; across policy latents under min / mean / max "
                  f"over worlds {ranges['min']:.2f} / {ranges['mean']:.2f} / {ranges['max']:.2f}"
                  f"; max-min picks the best-mean policy in "
                  f"{100 * planner['min_picks_best_mean']:.0f} %", highlight=False)
    pos = report["positions"]
    if pos["untrained_plan_steps"]:
        out.print(f"[yellow]note: the planner spans {pos['plan_steps']} steps (history + "
                  f"horizon) but the model trained on {pos['window']}-step windows: the positions"
                  f" of its last {pos['untrained_plan_steps']} steps were never trained[/yellow]")
    if not report["trained_on_this_dataset"]:
        out.print("[yellow]note: the checkpoint was trained on another dataset[/yellow]")
    if out_dir is not None:
        atomic_write_json(out_dir / "inspect.json", report)
        atomic_write_bytes(out_dir / "inspect.png", plot(report))
        out.print(f"written to {out_dir}/inspect.json and inspect.png")


@app.command()
@_errors
def rescore(
    files: Annotated[list[Path], typer.Argument(help="results files or folders")],
) -> None:
    """Recompute results files' derived fields under the current scoring version (in place)."""
    from splt_bench.harness.leaderboard import collect
    from splt_bench.harness.rescore import rescore as run

    for path in collect(files):
        results, changed = run(path)
        s = results["summary"]
        out.print(f"{path}: {'rescored' if changed else 'unchanged'} ({results['scoring_version']}"
                  f"); return {s['return']['mean']:.2f}, success {s['success_rate']['mean']:.1f}"
                  f" %, driving score {s['driving_score']['mean']:.1f}", highlight=False)


def print_summary(results: dict) -> None:
    from splt_bench.harness.leaderboard import COLUMNS, EXTRA_COLUMNS

    s = results["summary"]
    control = "normalized_score" in s          # control tasks: their own metrics only
    cols = [c for c in (*EXTRA_COLUMNS, *COLUMNS)
            if c[0] in ("normalized_score", "return", "optimism_gap")] if control else COLUMNS
    table = Table(title=f"{results['agent']['label']} on {results['task']['id']} "
                  f"({s['episodes']} episodes)")
    table.add_column("metric")
    table.add_column("mean", justify="right")
    table.add_column("95% CI", justify="right")
    for key, header, dec in cols:
        m = s[key]
        mean = "-" if m["mean"] is None else f"{m['mean']:.{dec}f}"
        ci = ("-" if m["ci95_low"] is None
              else f"[{m['ci95_low']:.{dec}f}, {m['ci95_high']:.{dec}f}]")
        table.add_row(header, mean, ci)
    if control:
        length = s["length"]
        table.add_row("Length", f"{length['mean']:.0f}", "-")
    out.print(table)
    failures = s["failures"]
    if failures["count"]:
        out.print(f"[yellow]{failures['count']} episode(s) failed:[/yellow]")
        for reason, n in failures["reasons"].items():
            out.print(f"  {n} x {reason}", highlight=False)
    if s["clipped_actions"]:
        out.print(f"{s['clipped_actions']} action(s) outside the action space were clipped")


@app.command()
@_errors
def leaderboard(
    results: Annotated[list[Path], typer.Argument(help="results files or folders")],
    out_dir: Annotated[Path, typer.Option("--out", help="output folder")] = Path("leaderboard"),
    eval_seeds: Annotated[str | None, typer.Option(
        help="A:B: compare every row on evaluation seeds A to B-1 only (each file must hold "
             "them), e.g. when one row was scored on fewer episodes")] = None,
) -> None:
    """Regenerate tables (Markdown, CSV), plots and an HTML page from results files."""
    from splt_bench.harness.leaderboard import markdown, publish

    for task, rows in publish(results, out_dir, eval_seeds).items():
        out.print(markdown(task, rows, eval_seeds), highlight=False)
    out.print(f"written to {out_dir}/tables, {out_dir}/plots and {out_dir}/index.html")


@app.command()
@_errors
def demo(
    out_dir: Annotated[Path, typer.Option("--out", help="where the demo writes")]
    = Path("splt-bench-demo"),
    steps: Annotated[int, typer.Option(help="toy dataset size")] = 20_000,
    episodes: Annotated[int, typer.Option(help="evaluation episodes per agent")] = 100,
) -> None:
    """The default job: a toy dataset, scored built-in agents and reference SPLT, a table."""
    from splt_bench.demo import run

    run(out_dir, steps, episodes, out)


@app.command()
@_errors
def train(
    model: Annotated[str, typer.Argument(help="model kind: splt, bc, dt, tt or iql")],
    dataset: Annotated[Path, typer.Option(help="dataset folder")],
    out_dir: Annotated[Path, typer.Option("--out", help="checkpoint folder")],
    seed: Annotated[int, typer.Option(help="training seed")] = 0,
    recipe: Annotated[str, typer.Option(
        help="cpu (fast, default), nocrash (cpu with BC at 9,000 updates and the paper's "
             "NoCrash IQL) or paper")] = "cpu",
    updates: Annotated[int | None, typer.Option(help="override the recipe's updates")] = None,
    bf16: Annotated[bool | None, typer.Option(help="override the recipe's bf16 autocast")]
    = None,
    threads: Annotated[int | None, typer.Option(help="torch threads")] = None,
    checkpoint_every: Annotated[int | None, typer.Option(
        help="save the training state every N updates, for a resume (default 500; the result "
             "does not depend on it)")] = None,
    dropout_masks: Annotated[str | None, typer.Option(
        help="override the recipe's dropout masks: lane-blocks (the cpu recipes, fastest), "
             "lanes (the cpu recipes of 2026-12-20) or bernoulli (torch's: the paper recipe, "
             "and every run whose config has no dropout_masks)")] = None,
    progress: Annotated[bool, typer.Option(help="show a progress bar")] = True,
    eval_every: Annotated[int | None, typer.Option(
        help="score the model on the task's tuning seeds every N updates (and at the end) "
             "into <out>/curve.json and curve.png")] = None,
    keep_every: Annotated[int | None, typer.Option(
        help="keep the weights every N updates in <out>/snapshots/, to score a learning curve "
             "afterwards with `splt-bench curve` (for runs too slow to score while they "
             "train)")] = None,
    eval_episodes: Annotated[int, typer.Option(help="tuning episodes per curve point")] = 50,
    eval_task: Annotated[str | None, typer.Option(
        help="task of the curve (default: the dataset's)")] = None,
    eval_agent: Annotated[str | None, typer.Option(
        help="agent options for the curve, k=v[:k=v] (e.g. target=0.85 for DT)")] = None,
    model_options: Annotated[str | None, typer.Option(
        "--model", help="model config fields over the task's and the recipe's, k=v[:k=v] "
                        "(e.g. failure_weight=30 for SPLT)")] = None,
) -> None:
    """Train a model on a dataset; an interrupted run resumes from its last checkpoint."""
    from splt_bench.agents.loader import parse_options
    from splt_bench.models.recipes import fit

    _positive("--updates", updates)
    _positive("--threads", threads)
    _positive("--checkpoint-every", checkpoint_every)
    _positive("--eval-every", eval_every)
    _positive("--keep-every", keep_every)
    _positive("--eval-episodes", eval_episodes)
    curve = None
    if eval_every is not None:
        from splt_bench.harness.curves import LearningCurve

        curve = LearningCurve(out_dir, model, eval_episodes, eval_task, parse_options(eval_agent))
    fields = parse_options(model_options, agent=False)
    meta = fit(model, dataset, seed, out_dir, recipe, updates, bf16, threads, progress,
               curve, eval_every or 0, fields, dropout_masks, checkpoint_every, keep_every or 0)
    logs = meta["final_logs"]
    if meta.get("untrained_plan_steps"):
        out.print(f"[yellow]note: the planner's last {meta['untrained_plan_steps']} steps lie "
                  "past the training window (--model window=): their positions are untrained"
                  "[/yellow]")
    if meta.get("already_trained"):
        out.print(f"{out_dir} already holds this {model} run ({meta['updates']} updates, final "
                  f"loss {logs['loss']:.4f}); nothing to do")
        return
    out.print(f"{model} trained for {meta['updates']} updates ({meta['train_wall_s_this_run']} s"
              f" this run); final loss {logs['loss']:.4f}; checkpoint in {out_dir}")
    if curve is not None:
        out.print(f"learning curve ({len(curve.points)} points) in {out_dir}/curve.json and "
                  "curve.png")


@app.command()
@_errors
def curve(
    run: Annotated[Path, typer.Argument(help="a finished training run (checkpoint folder) "
                                             "trained with --keep-every")],
    episodes: Annotated[int, typer.Option(help="tuning episodes per curve point")] = 50,
    out_dir: Annotated[Path | None, typer.Option(
        "--out", help="folder for curve.json and curve.png (default: the run)")] = None,
    task: Annotated[str | None, typer.Option(help="task of the curve (default: the run's)")]
    = None,
    agent: Annotated[str | None, typer.Option(
        help="agent options for the curve, k=v[:k=v] (e.g. target=0.85 for DT)")] = None,
    batch_size: Annotated[int, typer.Option(help="episodes run at once")] = 256,
    threads: Annotated[int | None, typer.Option(help="torch threads")] = None,
) -> None:
    """Score a trained run's weight snapshots (train --keep-every) and its final weights on
    the task's tuning seeds: a learning curve made after training; resumes."""
    from splt_bench.agents.loader import parse_options
    from splt_bench.harness.curves import curve_of_run

    _positive("--episodes", episodes)
    _positive("--batch-size", batch_size)
    _positive("--threads", threads)
    if threads:
        import torch

        torch.set_num_threads(threads)
    options = parse_options(agent)
    walls: list[float] = []
    for i, n, point in curve_of_run(run, episodes, out_dir, options, task, batch_size):
        if point is None:
            out.print(f"point {i}/{n}: already in the curve", highlight=False)
            continue
        walls.append(point["eval_wall_s"])
        rate = sum(walls) / len(walls)
        out.print(f"point {i}/{n}: {point['updates']} updates, success "
                  f"{point['success_rate']:.1f} %, driving score {point['driving_score']:.1f}, "
                  f"return {point['return']:.1f} ({point['eval_wall_s']:.0f} s; ETA "
                  f"{rate * (n - i):.0f} s)", highlight=False)
    out.print(f"learning curve in {out_dir or run}/curve.json and curve.png")


@app.command()
@_errors
def sweep(
    sweep_file: Annotated[Path, typer.Argument(help="a sweep file (TOML): datasets x model "
                                                   "kinds x training seeds x agent options")],
    out_dir: Annotated[Path, typer.Option("--out", help="checkpoints/, results/, sweep.json and "
                                                        "the tables go here")] = Path("sweep"),
    workers: Annotated[int, typer.Option(help="cells at once: local processes, or Ray tasks in "
                                              "flight")] = 1,
    executor: ExecutorOption = "local",
    progress: Annotated[bool, typer.Option(help="show a progress bar")] = True,
) -> None:
    """Train and score a grid of runs, resumably, in the leaderboard's layout (see
    splt_bench/harness/grid.py for the file format); prints training updates/s and scoring
    episodes/min per kind."""
    from splt_bench.harness.grid import run_sweep

    _positive("--workers", workers)
    report = run_sweep(sweep_file, out_dir, workers, parse_executor(executor), progress)
    table = Table("dataset", "kind", "train updates/s", "score episodes/min")
    for t in report["throughput"]:
        table.add_row(t["dataset_id"], t["kind"], *("-" if v is None else f"{v:.3g}" for v in (
            t["train_updates_per_s"], t["score_episodes_per_min"])))
    out.print(table)
    out.print(f"{len(report['cells'])} cells in {report['wall_s']:.0f} s ({report['busy_pct']} % "
              f"of the workers' time in cells); sweep.json, results/ and the tables in {out_dir}",
              highlight=False)


@app.command("sweep-dial")
@_errors
def sweep_dial(
    agents: Annotated[list[str], typer.Argument(help="agents, as for score (several training "
                                                     "seeds of one model aggregate)")],
    task: Annotated[str, typer.Option(help="task id")] = "brake-or-go-v1",
    values: Annotated[str, typer.Option(help="dial values in [0, 1]")] = "0,0.25,0.5,0.75,1",
    episodes: Annotated[int, typer.Option(help="evaluation episodes per point scored now (a "
                                                "point already in --out is kept)")] = 100,
    out_dir: Annotated[Path, typer.Option("--out", help="folder for results, table and plot")]
    = Path("dial-sweep"),
    progress: Annotated[bool, typer.Option(help="show a progress bar")] = True,
    workers: Annotated[int, typer.Option(help="score each point's seeds in this many local "
                                              "processes, as `score --workers`")] = 1,
) -> None:
    """Score agents at each value of the task's stochasticity dial; plot success and
    collisions/km against it. Points already scored in --out are read, not scored again."""
    from splt_bench.harness.sweep import parse_values
    from splt_bench.harness.sweep import sweep_dial as run

    _positive("--episodes", episodes)
    _positive("--workers", workers)
    report = run(task, agents, parse_values(values), out_dir, episodes, progress, workers)
    out.print((out_dir / "dial-sweep.md").read_text(), highlight=False)
    out.print(f"{len(report['points'])} points; results, dial-sweep.md/json/png in {out_dir}")


def _comma_floats(option: str, text: str) -> tuple[float, ...]:
    """A tuning grid given as a comma list of numbers."""
    try:
        return tuple(float(v) for v in text.split(","))
    except ValueError:
        raise SpltBenchError(f"{option} = {text!r} should be a comma list") from None


@tune_app.command("dt-target")
@_errors
def tune_dt_target(
    agent: Annotated[str, typer.Option(help="a DT checkpoint folder")],
    task: Annotated[str, typer.Option(help="task id")] = "brake-or-go-v1",
    fractions: Annotated[str, typer.Option(help="comma list of fractions of the max return")]
    = "0.8,0.81,0.82,0.83,0.84,0.85,0.86,0.87,0.88,0.89,0.9,1.0",
    episodes: Annotated[int, typer.Option(help="tuning episodes per fraction")] = 100,
    json_file: Annotated[Path | None, typer.Option("--json", help="write the table here")]
    = None,
) -> None:
    """Pick DT(t)'s return target (a fraction of the dataset max) on the tuning seeds."""
    from splt_bench.harness.tune import tune_dt_target as run

    report = run(task, agent, _comma_floats("--fractions", fractions), episodes)
    table = Table("fraction", "target return", "return", "success %",
                  title=f"DT target on {episodes} tuning seeds of {task}")
    for row in report["rows"]:
        table.add_row(f"{row['fraction']:g}", f"{row['target_return']:.1f}",
                      f"{row['return']:.1f}", f"{row['success_rate']:.0f}")
    out.print(table)
    out.print(f"best fraction: {report['best_fraction']:g} (use --agent {agent}:target="
              f"{report['best_fraction']:g})")
    if json_file is not None:
        from splt_bench.core.io import atomic_write_json

        atomic_write_json(json_file, report)


@tune_app.command("autopilot")
@_errors
def tune_autopilot(
    task: Annotated[str, typer.Option(help="task id")] = "highway-leaderboard-v2",
    grid: Annotated[str, typer.Option(help="comma list of aggressiveness values")]
    = "0,0.25,0.5,0.75,1",
    episodes: Annotated[int, typer.Option(help="tuning episodes per value")] = 40,
    json_file: Annotated[Path | None, typer.Option("--json", help="write the table here")]
    = None,
) -> None:
    """Pick the oracle's best preset, autopilot(t), on the tuning seeds."""
    from splt_bench.core.io import atomic_write_json
    from splt_bench.harness.tune import tune_autopilot as run

    report = run(task, _comma_floats("--grid", grid), episodes)
    table = Table("aggressiveness", "success %", "driving score", "return", "collisions/km",
                  "crashed %", title=f"autopilot presets on {episodes} tuning seeds of {task}")
    for row in report["rows"]:
        table.add_row(f"{row['aggressiveness']:g}", f"{row['success_rate']:.1f}",
                      f"{row['driving_score']:.1f}", f"{row['return']:.1f}",
                      f"{row['collisions_per_km']:.3f}", f"{row['crashed_pct']:.1f}")
    out.print(table)
    out.print(f"best: autopilot:aggressiveness={report['best_aggressiveness']:g}")
    if json_file is not None:
        atomic_write_json(json_file, report)


@tune_app.command("agents")
@_errors
def tune_agents(
    agents: Annotated[list[str], typer.Argument(help="agent specs, as `score --agent` takes "
                                                     "them; the first is the baseline")],
    task: Annotated[str, typer.Option(help="task id")] = "brake-or-go-v1",
    episodes: Annotated[int, typer.Option(help="tuning episodes per agent")] = 50,
    workers: Annotated[int, typer.Option(help="processes per agent's scoring")] = 1,
    progress: Annotated[bool, typer.Option(help="show a progress bar")] = True,
    json_file: Annotated[Path | None, typer.Option("--json", help="write the table here")]
    = None,
) -> None:
    """Compare agents (model variants, planners) on the tuning seeds: the best by success rate,
    then driving score (a control task: by return). Choose with this, then score the choice on
    the evaluation seeds."""
    from splt_bench.core.io import atomic_write_json
    from splt_bench.harness.tune import tune_agents as run

    _positive("--episodes", episodes)
    _positive("--workers", workers)
    report = run(task, agents, episodes, workers, progress)
    title = f"{len(agents)} agents on {episodes} tuning seeds of {task}"
    if report["ranked_by"] == "return":            # a control task: no success or infractions
        table = Table("agent", "return", "95 % CI", "normalised score", "length", title=title)
        for row in report["rows"]:
            low, high = row["return_ci95"]
            table.add_row(row["agent"], f"{row['return']:.1f}",
                          "-" if low is None else f"{low:.0f}-{high:.0f}",
                          f"{row['normalized_score']:.1f}", f"{row['length']:.0f}")
    else:
        table = Table("agent", "success %", "95 % CI", "driving score", "return",
                      "collisions/km", title=title)
        for row in report["rows"]:
            low, high = row["success_ci95"]
            table.add_row(row["agent"], f"{row['success_rate']:.1f}",
                          "-" if low is None else f"{low:.0f}-{high:.0f}",
                          f"{row['driving_score']:.1f}", f"{row['return']:.1f}",
                          f"{row['collisions_per_km']:.3f}")
    out.print(table)
    out.print(f"best: {report['best_agent']}")
    if json_file is not None:
        atomic_write_json(json_file, report)


JsonOut = Annotated[Path | None, typer.Option("--json", help="write figures here")]


def _bench(name: str, json_file: Path | None, *args: Any) -> None:
    """Run benchmark ``splt_bench.bench.<name>(*args)`` and report its figures."""
    from splt_bench import bench

    _report(getattr(bench, name)(*args), json_file)


@bench_app.command("generate")
@_errors
def bench_generate(
    steps: Annotated[int, typer.Option(help="transitions to generate")] = 100_000,
    repeats: Annotated[int, typer.Option(help="runs of each; the best one counts")] = 3,
    json_file: JsonOut = None,
) -> None:
    """Dataset generation wall time against a plain per-step loop over the single env."""
    _positive("--repeats", repeats)
    _bench("bench_generate", json_file, steps, repeats)


@bench_app.command("generate-nocrash")
@_errors
def bench_generate_nocrash(
    task: Annotated[str, typer.Option(help="a NoCrash task id")] = "nocrash-train-v2",
    shards: Annotated[int, typer.Option(help="dataset shards to generate")] = 2,
    json_file: JsonOut = None,
) -> None:
    """NoCrash generation by phase (shards, expert reference) against the env's steps/s."""
    _positive("--shards", shards)
    _bench("bench_generate_nocrash", json_file, task, shards)


@bench_app.command("sweep")
@_errors
def bench_sweep(
    sweep_file: Annotated[Path, typer.Argument(help="a sweep file (see `splt-bench sweep`)")],
    probe_updates: Annotated[int, typer.Option(help="training updates measured per kind")] = 50,
    probe_episodes: Annotated[int | None, typer.Option(
        help="tuning episodes scored per agent (default: the sweep's episodes)")] = None,
    workers: Annotated[int, typer.Option(help="cells at once in the projection")] = 1,
    json_file: JsonOut = None,
) -> None:
    """A sweep's full-table wall time, projected from measured updates/s and episodes/min."""
    _positive("--probe-updates", probe_updates)
    _positive("--workers", workers)
    if probe_episodes is not None:
        _positive("--probe-episodes", probe_episodes)
    _bench("bench_sweep", json_file, sweep_file, probe_updates, probe_episodes, workers)


@bench_app.command("planner")
@_errors
def bench_planner(
    json_file: JsonOut = None,
) -> None:
    """SPLT decision latency, cached against naive decoding, and training samples/s."""
    _bench("bench_planner", json_file)


@bench_app.command("nocrash")
@_errors
def bench_nocrash(
    task: Annotated[str, typer.Option(help="a NoCrash task id")] = "nocrash-train-v1",
    episodes: Annotated[int, typer.Option(help="scenarios (seed i, route i)")] = 6,
    repeats: Annotated[int, typer.Option(help="runs of each loop; the best is kept")] = 3,
    json_file: JsonOut = None,
) -> None:
    """NoCrash env steps/s against raw libsumo steps/s on the same scenarios."""
    _bench("bench_nocrash", json_file, task, episodes, repeats)


@bench_app.command("highway")
@_errors
def bench_highway(
    episodes: Annotated[int, typer.Option(help="scenarios (seed i)")] = 3,
    task: Annotated[str, typer.Option(help="a highway task")] = "highway-leaderboard-v1",
    json_file: JsonOut = None,
) -> None:
    """A highway task's steps/s against stock highway-env on the same scenarios."""
    _bench("bench_highway", json_file, episodes, 150, task)


@bench_app.command("score")
@_errors
def bench_score(
    agent: Annotated[str, typer.Option(help="an agent as `score --agent` takes it")],
    task: Annotated[str, typer.Option(help="task id")] = "nocrash-test-v1",
    episodes: Annotated[int, typer.Option(help="first N evaluation seeds")] = 25,
    batch_size: Annotated[int, typer.Option(help="episodes run at once (the task may cap it)")
                          ] = 256,
    isolate: Annotated[bool, typer.Option(help="run the agent in a worker process, as "
                                               "`score` does")] = True,
    workers: Annotated[int, typer.Option(help="fan the seeds out to this many local "
                                              "processes, as `score --workers` does")] = 1,
    compare: Annotated[Path | None, typer.Option(
        help="a results file of the same agent on the task: count the episodes this run "
             "reproduces exactly")] = None,
    json_file: JsonOut = None,
) -> None:
    """Scoring throughput: episodes per minute for an agent on a task, agent time vs the rest
    (one worker), and optionally whether a faster set-up gives the same episodes."""
    _positive("--episodes", episodes)
    _positive("--batch-size", batch_size)
    _positive("--workers", workers)
    _bench("bench_score", json_file, task, agent, episodes, batch_size, isolate, workers,
           compare)


@bench_app.command("isolation")
@_errors
def bench_isolation(
    episodes: Annotated[int, typer.Option(help="toy episodes per run")] = 200,
    repeats: Annotated[int, typer.Option(help="runs of each mode; the best is kept")] = 3,
    json_file: JsonOut = None,
) -> None:
    """Per-step cost of running a user agent in a worker process (toy task)."""
    from splt_bench.bench import bench_isolation as run

    _positive("--episodes", episodes)
    _positive("--repeats", repeats)
    _report(run(episodes, repeats), json_file)


def _report(figures: dict, json_file: Path | None) -> None:
    """Print a benchmark's figures; ``--json`` also writes them (atomically), with the machine
    they were measured on."""
    from splt_bench.core.io import atomic_write_bytes
    from splt_bench.core.versions import machine_facts

    for key, value in figures.items():
        out.print(f"{key:>28}: {value}", highlight=False)
    if json_file is not None:
        figures = {**figures, "machine": machine_facts()}
        atomic_write_bytes(json_file, (json.dumps(figures, indent=2) + "\n").encode())
