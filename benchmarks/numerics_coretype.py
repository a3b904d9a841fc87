"""Does the NoCrash data depend on which OpenBLAS kernel and which numpy SIMD loops run?

    python benchmarks/numerics_coretype.py --json benchmarks/numerics-openblas-coretype.json
    python benchmarks/numerics_coretype.py --cores default,Haswell \\
        --shard0 default,Haswell,no-avx512,Haswell+no-avx512 --json benchmarks/numerics-avx512.json

OpenBLAS picks its kernels per CPU (numpy's ``show_config`` names the core); an AVX-512 machine
gets ``SkylakeX``'s, an AVX2 one ``Haswell``'s. ``OPENBLAS_CORETYPE`` forces one, so one machine
can run several. For each core this measures, in a fresh process: the two towns' route geometry
(``x``, ``y``, ``heading`` of every route; the smoothing is a float64 ``np.convolve``, which runs
BLAS ``ddot``), how many of its values differ from the default core's and by how much; and,
with ``--shard0``, the first shard of ``nocrash-train-v2``'s published command (its file
sha256 against the published manifest's, and the recorded expert return). A configuration
``CORE+no-avx512`` (or ``no-avx512`` alone) also switches off numpy's AVX-512 dispatch targets
(``NPY_DISABLE_CPU_FEATURES``), whose float64 ``arctan``/``exp`` loops round differently from the
AVX2 ones; the AVX-512 loops cannot be switched on where the CPU lacks them, so on an AVX2
machine only the OpenBLAS half is measurable. The report also hashes those functions' outputs on a
fixed grid per configuration. Not shipped: a measurement behind the README's "Same bytes" paragraph.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from splt_bench.core.io import atomic_write_json
from splt_bench.core.versions import machine_facts

ROOT = Path(__file__).resolve().parent.parent
MANIFEST = ROOT / "datasets/nocrash-train-v2/autopilot-mix-v1/manifest.json"
GEOMETRY = """
import sys, numpy as np
from splt_bench.tasks.nocrash.town import load_town
out = {}
for name in ("town01", "town02"):
    for i, r in enumerate(load_town(name).routes):
        for k in ("x", "y", "heading"):
            out[f"{name}-{i}-{k}"] = np.asarray(getattr(r, k))
np.savez(sys.argv[1], **out)
"""


NO_AVX512 = "X86_V4 AVX512_ICL AVX512_SPR"   # numpy 2.4's AVX-512 dispatch targets on x86
UFUNCS = """
import hashlib, json, numpy as np
x = np.linspace(-10.0, 10.0, 1_000_001) + 0.1234
out = {f.__name__: hashlib.sha256(f(x).tobytes()).hexdigest()[:16]
       for f in (np.sin, np.cos, np.arctan, np.exp, np.tanh)}
out["arctan2"] = hashlib.sha256(np.arctan2(x, x[::-1]).tobytes()).hexdigest()[:16]
print(json.dumps(out))
"""


def env_for(config: str | None) -> dict[str, str]:
    """``CORE``, ``CORE+no-avx512`` or ``no-avx512``; None or ``default``: nothing forced."""
    env = dict(os.environ)
    env.pop("OPENBLAS_CORETYPE", None)
    env.pop("NPY_DISABLE_CPU_FEATURES", None)
    for part in filter(None, (config or "").split("+")):
        if part == "no-avx512":
            env["NPY_DISABLE_CPU_FEATURES"] = NO_AVX512
        elif part != "default":
            env["OPENBLAS_CORETYPE"] = part
    return env


def ufunc_hashes(config: str | None) -> dict[str, str]:
    done = subprocess.run([sys.executable, "-c", UFUNCS], env=env_for(config), check=True,
                          capture_output=True, text=True)
    return json.loads(done.stdout)


def geometry(core: str | None, folder: Path) -> dict[str, np.ndarray]:
    path = folder / f"geometry-{core or 'default'}.npz"
    subprocess.run([sys.executable, "-c", GEOMETRY, str(path)], env=env_for(core), check=True)
    with np.load(path) as z:
        return {k: z[k] for k in z.files}


def shard0(core: str | None, folder: Path) -> dict[str, object]:
    published = json.loads(MANIFEST.read_text())
    first = published["shards"][0]
    command = re.sub(r"--steps \d+", f"--steps {first['rows']}", published["command"]).split()
    out = folder / f"shard0-{core or 'default'}"
    exe = Path(sys.executable).parent / command[0]
    subprocess.run([str(exe), *command[1:], "--out", str(out)], env=env_for(core), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    made = json.loads((out / "manifest.json").read_text())
    return {"sha256": made["shards"][0]["sha256"],
            "published_bytes": made["shards"][0]["sha256"] == first["sha256"],
            "expert_return": made["reference"]["expert_return"],
            "published_expert_return": published["reference"]["expert_return"]}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cores", default="default,Haswell,SkylakeX,Prescott",
                    help="OpenBLAS cores, comma-separated; default = OpenBLAS's own pick")
    ap.add_argument("--shard0", default="default,SkylakeX",
                    help="cores to generate the first shard with (about 2 min each)")
    ap.add_argument("--json")
    args = ap.parse_args()
    machine = machine_facts()
    report: dict[str, object] = {"what": __doc__.strip().splitlines()[0], "cpu": machine["cpu"],
                                 "avx512f": "avx512f" in machine.get("cpu_flags", []),
                                 "numpy": np.__version__,
                                 "disable_avx512": NO_AVX512, "cores": {}}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        base = geometry(None, folder)
        for core in filter(None, args.cores.split(",")):
            geo = geometry(core, folder)
            diff = np.concatenate([np.abs(geo[k] - base[k]).ravel() for k in base])
            report["cores"][core] = {
                "route_values": int(diff.size), "differ_from_default": int((diff > 0).sum()),
                "max_abs_difference": float(diff.max())}
        for core in filter(None, args.shard0.split(",")):
            entry = report["cores"].setdefault(core, {})
            entry["shard0"] = shard0(core, folder)
        for core in report["cores"]:
            report["cores"][core]["ufunc_sha256"] = ufunc_hashes(core)
    print(json.dumps(report, indent=1))
    if args.json:
        atomic_write_json(Path(args.json), report)


if __name__ == "__main__":
    main()
