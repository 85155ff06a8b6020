"""Throughput of many runs of the published HMMWV, in one process and one run of this
script: ``simulate_batch`` (Rust, all cores, GIL released) against a Python loop over
``simulate`` and against FMPy driving the model's FMU (Co-Simulation, the route
studies took before this package).

Each run is a 1 s handwheel step (0.5 rad at 0.1 s, held) from straight running at
20 m/s with one value of the sprung mass, RK4 at 1 ms (the FMU's Co-Simulation steps
RK4 at its own internal step, chosen from the stiffest mode), sampled every 10 ms.

    python batch_throughput.py                  # builds the release FMU with cargo first
    python batch_throughput.py --fmu Hmmwv14Published.fmu --runs 400 --fmpy-runs 10
"""

from __future__ import annotations

import argparse
import os
import pathlib
import platform
import subprocess
import time

import numpy as np

import vehicle_dynamics as vd

ROOT = pathlib.Path(__file__).resolve().parents[2]
DURATION_S = 1.0
STEP_S = 0.001
SAMPLE_S = 0.01
SPEED_MPS = 20.0


def start_state(model) -> dict:
    """Straight running at SPEED_MPS: vx and the wheel spin rates."""
    x0 = {"vx": SPEED_MPS}
    for corner in ("fl", "fr", "rl", "rr"):
        x0[f"omega_{corner}"] = SPEED_MPS / model.param("re")
    return x0


def masses(runs: int) -> np.ndarray:
    return np.linspace(1800.0, 2400.0, runs)


TIME = [0.0, 0.1, 0.11, DURATION_S]
HANDWHEEL = [0.0, 0.0, 0.5, 0.5]


def with_batch(runs: int, threads=None) -> float:
    model = vd.hmmwv()
    start = time.perf_counter()
    model.simulate_batch(DURATION_S, dt=STEP_S, sample=SAMPLE_S, x0=start_state(model),
                         params=[{"ms": m} for m in masses(runs)],
                         inputs={"handwheel": HANDWHEEL}, time=TIME, threads=threads)
    return time.perf_counter() - start


def with_loop(runs: int) -> float:
    model = vd.hmmwv()
    start = time.perf_counter()
    for m in masses(runs):
        model.set_param("ms", m)
        model.simulate(DURATION_S, dt=STEP_S, sample=SAMPLE_S, x0=start_state(model),
                       inputs={"handwheel": HANDWHEEL}, time=TIME, frame=False)
    return time.perf_counter() - start


def release_fmu() -> pathlib.Path:
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "hmmwv-fmu", "-p", "model-fmu"],
                   cwd=ROOT, check=True)
    out = target / "fmu-bench"
    out.mkdir(parents=True, exist_ok=True)
    subprocess.run([target / "release/fmu-package", "--library",
                    target / "release/libhmmwv_fmu.so", "--out", out], check=True,
                   capture_output=True)
    return out / "Hmmwv14Published.fmu"


def with_fmpy(runs: int, fmu: pathlib.Path) -> float:
    from fmpy import simulate_fmu

    model = vd.hmmwv()
    # every input named (the others zero), as the other routes have them
    names = ["time", *model.input_names]
    rows = [(t, h, *[0.0] * (model.nu - 1)) for t, h in zip(TIME, HANDWHEEL)]
    signal = np.array(rows, dtype=[(name, float) for name in names])
    start = time.perf_counter()
    for m in masses(runs):
        simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=DURATION_S,
                     output_interval=SAMPLE_S, start_values={**start_state(model), "ms": m},
                     input=signal, output=["vy", "r"])
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=400, help="runs of the batch and the loop")
    parser.add_argument("--fmpy-runs", type=int, default=20, help="runs through FMPy")
    parser.add_argument("--fmu", type=pathlib.Path, help="the HMMWV's FMU (default: build it)")
    args = parser.parse_args()
    fmu = args.fmu or release_fmu()
    rows = [
        ("simulate_batch (Rust, all cores)", args.runs, with_batch(args.runs)),
        ("simulate_batch, 1 thread", args.runs, with_batch(args.runs, threads=1)),
        ("Python loop over simulate", args.runs, with_loop(args.runs)),
        ("FMPy, Co-Simulation FMU", args.fmpy_runs, with_fmpy(args.fmpy_runs, fmu)),
    ]
    load = os.getloadavg()[0]
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, load {load:.1f}; "
          f"each run {DURATION_S} s simulated, RK4 {STEP_S * 1e3:g} ms, samples every "
          f"{SAMPLE_S * 1e3:g} ms")
    print(f"{'route':36} {'runs':>6} {'wall [s]':>9} {'ms per run':>11} {'runs per s':>11}")
    base = rows[0][2] / rows[0][1]
    for name, runs, seconds in rows:
        per_run = seconds / runs
        print(f"{name:36} {runs:6d} {seconds:9.3f} {per_run * 1e3:11.3f} {1 / per_run:11.1f}"
              f"   ({per_run / base:.1f}x the batch's time per run)")


if __name__ == "__main__":
    main()
