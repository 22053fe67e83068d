"""Run the same manoeuvre in autorotor and in the independent NumPy
implementation (numpy_rotor.py), print both times, their ratio, and how
closely the two histories agree.

    .venv/bin/python benches/compare/run.py [CONFIG] [--repeat N]

CONFIG defaults to benches/compare/dip.toml. autorotor runs as the release
CLI (``$AUTOROTOR_BIN`` or target/release/autorotor; the whole process is
timed, writing its output files included) and, when the Python extension is
built (``bash tools/test-python`` builds it), in-process through
``autorotor.simulate``. autorotor's times are the median of N runs (default
5); NumPy runs once. Wall and CPU seconds are both printed: the CPU time
is the steadier number on a shared machine.

Exit status 1 if the two disagree beyond the tolerances below (the
comparison would then be meaningless); nothing here asserts on time.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
import numpy_rotor  # noqa: E402

BIN = Path(os.environ.get("AUTOROTOR_BIN", ROOT / "target" / "release" / "autorotor"))

# Agreement the comparison requires (rpm, degrees).
TOLERANCE = {
    "min rpm": 0.01,
    "final rpm": 0.01,
    "peak flap of blade 1": 0.01,
    "max |Δ rpm| over the history": 0.01,
    "max |Δ β| over the history, all blades": 0.01,
}


def read_history(path: Path) -> Dict[str, np.ndarray]:
    """history.csv as one array per column."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def autorotor_history(h: Dict[str, np.ndarray], blades: int) -> Dict[str, np.ndarray]:
    """autorotor's columns in numpy_rotor's layout."""
    return {
        "t_s": np.asarray(h["t_s"]),
        "rotor_speed_rpm": np.asarray(h["rotor_speed_rpm"]),
        "beta_deg": np.column_stack([h[f"beta_{n + 1}_deg"] for n in range(blades)]),
    }


def agreement(a: Dict[str, np.ndarray], n: Dict[str, np.ndarray]) -> List[Tuple[str, float, float, float]]:
    """(what, autorotor, NumPy, |difference|) for the compared quantities;
    the histories must have the same steps."""
    if a["t_s"].shape != n["t_s"].shape:
        raise AssertionError(f"different steps: autorotor {a['t_s'].size} rows, NumPy {n['t_s'].size}")
    dt = float(np.max(np.abs(a["t_s"] - n["t_s"])))
    if dt > 1e-9:
        raise AssertionError(f"the step times differ by up to {dt:.3g} s")
    rows = []

    def row(what, x, y, diff=None):
        rows.append((what, x, y, abs(x - y) if diff is None else diff))

    row("min rpm", a["rotor_speed_rpm"].min(), n["rotor_speed_rpm"].min())
    row("final rpm", a["rotor_speed_rpm"][-1], n["rotor_speed_rpm"][-1])
    row("peak flap of blade 1", a["beta_deg"][:, 0].max(), n["beta_deg"][:, 0].max())
    row("max |Δ rpm| over the history", np.nan, np.nan,
        float(np.max(np.abs(a["rotor_speed_rpm"] - n["rotor_speed_rpm"]))))
    row("max |Δ β| over the history, all blades", np.nan, np.nan,
        float(np.max(np.abs(a["beta_deg"] - n["beta_deg"]))))
    return rows


def children_cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def time_cli(config: Path, out: Path) -> Tuple[float, float]:
    """(wall, CPU) seconds of one `autorotor simulate` process."""
    cpu0, t0 = children_cpu_s(), time.perf_counter()
    subprocess.run([str(BIN), "simulate", str(config), "--out", str(out), "--quiet"], check=True)
    return time.perf_counter() - t0, children_cpu_s() - cpu0


def time_in_process(fn):
    """(result, wall, CPU) seconds of fn() in this process."""
    cpu0, t0 = time.process_time(), time.perf_counter()
    result = fn()
    return result, time.perf_counter() - t0, time.process_time() - cpu0


def import_package():
    sys.path.insert(0, str(ROOT / "crates" / "autorotor-py" / "python"))
    try:
        import autorotor  # noqa: F401
        return autorotor
    except ImportError as err:
        print(f"(the Python package is not built: {err}; `bash tools/test-python` builds it)")
        return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config", nargs="?", default=str(HERE / "dip.toml"))
    ap.add_argument("--repeat", type=int, default=5, help="autorotor runs (median reported)")
    args = ap.parse_args()
    config = Path(args.config).resolve()
    blades = numpy_rotor.load_config(config)["rotor"]["blades"]
    if not BIN.is_file():
        print(f"build the release CLI first (cargo build --release): {BIN} is missing")
        return 2

    times = {}
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        times["autorotor CLI"] = [time_cli(config, out) for _ in range(args.repeat)]
        hist_a = autorotor_history(read_history(out / "history.csv"), blades)
        # The same run recording only its first and last step: what the
        # integration itself costs (the NumPy loop records no loads).
        quiet = Path(tmp) / "no_history.toml"
        quiet.write_text(config.read_text().replace(
            "output_every_steps = 1\n", "output_every_steps = 1000000\n"))
        if quiet.read_text() != config.read_text():
            times["autorotor CLI, no history"] = [time_cli(quiet, out) for _ in range(args.repeat)]
    pkg = import_package()
    if pkg is not None:
        scenario = pkg.load(config)
        runs = [time_in_process(lambda: pkg.simulate(scenario)) for _ in range(args.repeat)]
        times["autorotor.simulate"] = [(w, c) for _, w, c in runs]
        hist_p = autorotor_history(runs[-1][0].history, blades)
        if not np.array_equal(hist_p["rotor_speed_rpm"], hist_a["rotor_speed_rpm"]):
            print("note: the package's history differs from the CLI's")
    hist_n, wall_n, cpu_n = time_in_process(lambda: numpy_rotor.run(config))
    times["NumPy (numpy_rotor.py)"] = [(wall_n, cpu_n)]

    steps = hist_n["t_s"].size - 1
    print(f"{config.relative_to(ROOT) if config.is_relative_to(ROOT) else config}: "
          f"{hist_n['settle_steps']} settling steps + {steps} steps of {hist_n['t_s'][-1]:g} s, "
          f"RK4, {blades} blades")
    print()
    print(f"{'':30} {'runs':>4} {'wall s':>8} {'CPU s':>8} {'NumPy ÷ this: wall':>19} {'CPU':>6}")
    for name, ts in times.items():
        wall = statistics.median(w for w, _ in ts)
        cpu = statistics.median(c for _, c in ts)
        ratio = "" if name.startswith("NumPy") else f"{wall_n / wall:18.0f}× {cpu_n / cpu:5.0f}×"
        print(f"{name:30} {len(ts):4} {wall:8.3f} {cpu:8.3f} {ratio:>26}")
    print("(autorotor: the median of its runs; the CLI's times are the whole process,")
    print(" writing history.csv with every step included)")
    print()
    rows = agreement(hist_a, hist_n)
    print(f"{'agreement':42} {'autorotor':>12} {'NumPy':>12} {'|diff|':>10} {'tol':>6}")
    ok = True
    for what, x, y, d in rows:
        good = d <= TOLERANCE[what]
        ok &= good
        xs = f"{x:12.5f}" if np.isfinite(x) else f"{'':12}"
        ys = f"{y:12.5f}" if np.isfinite(y) else f"{'':12}"
        print(f"{what:42} {xs} {ys} {d:10.2e} {TOLERANCE[what]:6g}{'' if good else '  DISAGREE'}")
    print("(rpm, degrees; the step times agree to 1e-9 s)")
    if not ok:
        print("the two implementations disagree: the times above compare different computations")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
