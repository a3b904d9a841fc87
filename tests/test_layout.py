"""The pipeline layers hold: imports point down spec -> task -> ... -> CLI only."""

import subprocess
import sys
import tomllib
from pathlib import Path

import splt_bench

ROOT = Path(__file__).resolve().parent.parent


def layers() -> list[str]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    (contract,) = config["contracts"]
    return [name.strip() for layer in contract["layers"] for name in layer.split("|")]


def test_import_contracts_are_kept():
    lint = Path(sys.executable).parent / "lint-imports"
    done = subprocess.run([str(lint), "--no-cache"], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert "1 kept, 0 broken" in done.stdout


def test_every_module_sits_in_a_layer():
    package = Path(splt_bench.__file__).parent
    modules = {p.stem for p in package.glob("*.py")} | {
        p.parent.name for p in package.glob("*/__init__.py")}
    named = {name.removeprefix("splt_bench.") for name in layers()}
    assert modules - {"__init__", "__main__"} == named
