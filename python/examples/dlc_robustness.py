"""Monte-Carlo robustness of the HMMWV in the double lane change, on Dask.

10,000 runs of the open-loop double lane change of ``hmmwv run`` (120 km/h, speed
held) with the sprung mass ``ms``, the CG height ``hs`` and the roll stiffness (the
front and rear suspension springs ``ksf`` and ``ksr`` scaled by one factor, which keeps
their ratio) each drawn uniformly within ±20 % of the published values. Each Dask task
runs a chunk of parameter sets as one ``manoeuvre_batch`` (in Rust, GIL released);
the study reports the probability that the peak roll angle or the peak lateral
acceleration exceeds its limit, and plots the runs.

    python dlc_robustness.py                            # a LocalCluster on this machine
    python dlc_robustness.py --scheduler scheduler:8786 # a running Dask cluster
"""

from __future__ import annotations

import argparse

import numpy as np

import vehicle_dynamics as vd

#: Peak |roll| limit, degrees.
ROLL_LIMIT_DEG = 1.75
#: Peak |lateral acceleration| limit, g.
LATERAL_LIMIT_G = 0.5


def sample_parameters(runs: int, spread: float = 0.2, seed: int = 0) -> list[dict]:
    """``runs`` parameter sets: ms, hs and the roll-stiffness factor uniform in
    ±``spread`` of the published values (seeded)."""
    defaults = vd.hmmwv().params()
    rng = np.random.default_rng(seed)
    factors = rng.uniform(1 - spread, 1 + spread, size=(runs, 3))
    return [
        {
            "ms": defaults["ms"] * f[0],
            "hs": defaults["hs"] * f[1],
            "ksf": defaults["ksf"] * f[2],
            "ksr": defaults["ksr"] * f[2],
        }
        for f in factors
    ]


def run_chunk(params: list[dict], speed_kmh: float = 120.0) -> dict:
    """One Dask task: the double lane change for each parameter set, one thread (the
    cluster gives the parallelism). Peaks of |roll| and |a_y| per run; a run that
    spins out (sideslip beyond 30°) counts as exceeding both limits."""
    batch = vd.manoeuvre_batch(vd.hmmwv(), "double-lane-change", params,
                               speed_kmh=speed_kmh, threads=1)
    diverged = ~np.isnan(batch["diverged_at"])
    roll = np.nanmax(np.abs(batch["roll_deg"]), axis=1)
    lateral = np.nanmax(np.abs(batch["lateral_accel_g"]), axis=1)
    roll[diverged] = np.inf
    lateral[diverged] = np.inf
    return {"peak_roll_deg": roll, "peak_lateral_g": lateral, "diverged": diverged}


def study(client, runs: int = 10_000, chunk: int = 500, seed: int = 0,
          speed_kmh: float = 120.0) -> dict:
    """Runs the study on the Dask ``client``: chunks of ``chunk`` runs as tasks."""
    params = sample_parameters(runs, seed=seed)
    chunks = [params[k:k + chunk] for k in range(0, runs, chunk)]
    futures = client.map(run_chunk, chunks, speed_kmh=speed_kmh)
    parts = client.gather(futures)
    result = {key: np.concatenate([part[key] for part in parts]) for key in parts[0]}
    result["ms"] = np.array([p["ms"] for p in params])
    result["hs"] = np.array([p["hs"] for p in params])
    result["roll_stiffness_factor"] = np.array([p["ksf"] for p in params]) / vd.hmmwv().param("ksf")
    exceeded = (result["peak_roll_deg"] > ROLL_LIMIT_DEG) | (result["peak_lateral_g"] > LATERAL_LIMIT_G)
    result["exceeded"] = exceeded
    result["probability"] = float(np.mean(exceeded))
    result["probability_roll"] = float(np.mean(result["peak_roll_deg"] > ROLL_LIMIT_DEG))
    result["probability_lateral"] = float(np.mean(result["peak_lateral_g"] > LATERAL_LIMIT_G))
    return result


def plot(result: dict, path: str) -> None:
    """Peak roll against CG height, runs over a limit in red, and the histogram of
    peak roll with its limit."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    finite = np.isfinite(result["peak_roll_deg"])
    colour = np.where(result["exceeded"], "tab:red", "tab:blue")
    left.scatter(result["hs"][finite], result["peak_roll_deg"][finite], s=4, c=colour[finite])
    left.axhline(ROLL_LIMIT_DEG, color="k", lw=0.8, ls="--")
    left.set_xlabel("CG height hs [m]")
    left.set_ylabel("peak |roll| [deg]")
    left.set_title(f"P(roll > {ROLL_LIMIT_DEG}° or a_y > {LATERAL_LIMIT_G} g) = "
                   f"{result['probability']:.3f}")
    right.hist(result["peak_roll_deg"][finite], bins=60, color="tab:blue")
    right.axvline(ROLL_LIMIT_DEG, color="k", lw=0.8, ls="--")
    right.set_xlabel("peak |roll| [deg]")
    right.set_ylabel("runs")
    right.set_title(f"{len(result['ms'])} double lane changes, ±20 % ms, hs, roll stiffness")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scheduler", help="address of a Dask scheduler (default: a LocalCluster)")
    parser.add_argument("--runs", type=int, default=10_000)
    parser.add_argument("--chunk", type=int, default=500)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--plot", default="dlc_robustness.png")
    args = parser.parse_args()
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster())
    with client:
        result = study(client, runs=args.runs, chunk=args.chunk, seed=args.seed)
    print(f"{args.runs} runs: P(exceed) = {result['probability']:.4f} "
          f"(roll {result['probability_roll']:.4f}, lateral {result['probability_lateral']:.4f}), "
          f"{int(result['diverged'].sum())} spun out")
    plot(result, args.plot)
    print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()
