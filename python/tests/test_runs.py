"""Runs from Python equal the Rust command line's CSV to 1e-12: the generic run of a
model (`hmmwv generic run`) and the manoeuvres of `hmmwv run`; a batch equals its
single runs; bad input and diverging runs raise the documented exceptions."""

import re
import subprocess

import numpy as np
import pytest

import vehicle_dynamics as vd

from conftest import ROOT, assert_close, read_csv


def test_simulate_equals_the_generic_run_csv(tmp_path, hmmwv_cli):
    out = tmp_path / "run.csv"
    table = tmp_path / "steer.csv"
    table.write_text("time[s],handwheel\n0,0\n0.3,0.5\n0.8,-0.2\n")
    subprocess.run([hmmwv_cli, "generic", "run", "--initial", "given", "--state", "vx=20",
                    "--state", "omega_fl=41", "--inputs", str(table), "--input", "drive_rl=50",
                    "--duration", "1", "--sample", "0.01", "--integrator", "rk4", "--dt",
                    "0.002", "--out", str(out)], check=True, capture_output=True)
    expected = read_csv(out)
    model = vd.hmmwv()
    run = model.simulate(1.0, dt=0.002, sample=0.01, x0={"vx": 20.0, "omega_fl": 41.0},
                         inputs={"handwheel": [0.0, 0.5, -0.2], "drive_rl": 50.0},
                         time=[0.0, 0.3, 0.8], frame=False)
    assert list(run) == list(expected)
    for name, values in expected.items():
        assert_close(run[name], values, name=name)


@pytest.mark.parametrize("integrator,tolerances", [
    ("dp54", []),  # the generic run's default tolerances are dp54's
    ("implicit", ["--rtol", "1e-5", "--atol", "1e-7"]),
])
def test_simulate_with_an_adaptive_integrator_equals_the_generic_run_csv(
        tmp_path, hmmwv_cli, integrator, tolerances):
    out = tmp_path / "run.csv"
    table = tmp_path / "steer.csv"
    table.write_text("time[s],handwheel\n0,0\n0.3,0.5\n0.8,-0.2\n")
    subprocess.run([hmmwv_cli, "generic", "run", "--initial", "given", "--state", "vx=20",
                    "--state", "omega_fl=41", "--inputs", str(table), "--input", "drive_rl=50",
                    "--duration", "1", "--sample", "0.01", "--integrator", integrator,
                    *tolerances, "--out", str(out)], check=True, capture_output=True)
    expected = read_csv(out)
    model = vd.hmmwv()
    run = model.simulate(1.0, sample=0.01, x0={"vx": 20.0, "omega_fl": 41.0},
                         inputs={"handwheel": [0.0, 0.5, -0.2], "drive_rl": 50.0},
                         time=[0.0, 0.3, 0.8], frame=False, integrator=integrator)
    assert list(run) == list(expected)
    for name, values in expected.items():
        assert_close(run[name], values, name=name)
    rk4 = model.simulate(1.0, dt=0.001, sample=0.01, x0={"vx": 20.0, "omega_fl": 41.0},
                         inputs={"handwheel": [0.0, 0.5, -0.2], "drive_rl": 50.0},
                         time=[0.0, 0.3, 0.8], frame=False)
    # another method: close to RK4's, not the same numbers
    assert not np.array_equal(run["r"], rk4["r"])
    assert np.max(np.abs(run["r"] - rk4["r"])) < 1e-3


def test_adaptive_batch_equals_single_runs_and_refusals():
    model = vd.bicycle()
    params = [{"m": 1300.0}, {"m": 1700.0}]
    batch = model.simulate_batch(2.0, sample=0.02, params=params, x0={"vx": 15.0},
                                 inputs={"delta": 0.02}, integrator="dp54")
    for k, p in enumerate(params):
        one = model.copy()
        one.set_params(p)
        run = one.simulate(2.0, sample=0.02, x0={"vx": 15.0}, inputs={"delta": 0.02},
                           integrator="dp54", frame=False)
        assert np.array_equal(batch["r"][k], run["r"])
    with pytest.raises(ValueError, match='`dt` applies to integrator="rk4" only'):
        model.simulate(1.0, dt=0.01, integrator="dp54")
    with pytest.raises(ValueError, match="integrator: no choice `euler`; the choices are rk4"):
        model.simulate(1.0, integrator="euler")
    with pytest.raises(vd.DivergedError, match="divergence test fired") as error:
        model.simulate(5.0, x0={"vx": 20.0}, max_abs_state=30.0, integrator="dp54")
    # checked after each step, which the adaptive method makes long on this easy run
    assert 0.0 < error.value.t <= 5.0 and error.value.state.shape == (model.nx,)
    assert error.value.state[model.state_names.index("xg")] > 30.0


def test_simulate_returns_a_dataframe_when_pandas_is_there():
    pandas = pytest.importorskip("pandas")
    run = vd.bicycle().simulate(0.5, dt=0.01, x0={"vx": 10.0}, inputs={"delta": 0.01})
    assert isinstance(run, pandas.DataFrame)
    assert list(run.columns[:4]) == ["time", "xg", "yg", "psi"]
    plain = vd.bicycle().simulate(0.5, dt=0.01, x0={"vx": 10.0}, inputs={"delta": 0.01},
                                  frame=False)
    assert isinstance(plain, dict)
    assert np.array_equal(run["r"].to_numpy(), plain["r"])


def test_batch_equals_single_runs():
    model = vd.bicycle()
    params = [{"m": 1300.0}, {"m": 1500.0, "cf": 70000.0}, {"iz": 3000.0}]
    time = [0.0, 1.0, 2.0]
    inputs = [{"delta": [0.0, 0.02, 0.02]}, {"delta": [0.0, -0.01, 0.03], "drive": 200.0}]
    batch = model.simulate_batch(3.0, dt=0.005, sample=0.05, params=params, inputs=inputs,
                                 time=time, x0={"vx": 15.0}, threads=2)
    assert batch["r"].shape == (6, 61)
    assert np.all(np.isnan(batch["diverged_at"]))
    k = 0
    for p in params:
        single = model.copy()
        single.set_params(p)
        for u in inputs:
            run = single.simulate(3.0, dt=0.005, sample=0.05, inputs=u, time=time,
                                  x0={"vx": 15.0}, frame=False)
            for name in model.state_names + model.output_names:
                assert np.array_equal(batch[name][k], run[name]), (k, name)
            k += 1
    assert np.array_equal(batch["time"], run["time"])


def test_diverging_run_raises_diverged_error_with_time_and_state():
    model = vd.bicycle()
    with pytest.raises(vd.DivergedError) as error:
        model.simulate(5.0, dt=0.01, x0={"vx": 20.0}, inputs={"delta": 0.0},
                       max_abs_state=30.0)
    assert 0.0 < error.value.t < 5.0
    assert error.value.state.shape == (model.nx,)
    assert error.value.state[model.state_names.index("xg")] > 30.0
    assert "t = " in str(error.value) and "vx=" in str(error.value)
    batch = model.simulate_batch(5.0, dt=0.01, x0={"vx": 20.0},
                                 inputs=[{"delta": 0.3}, {"delta": 0.0}],
                                 max_abs_state=30.0, on_diverged="nan")
    assert np.isnan(batch["diverged_at"][0]) and batch["diverged_at"][1] == error.value.t
    assert np.isnan(batch["xg"][1, -1]) and not np.isnan(batch["xg"][0, -1])
    with pytest.raises(vd.DivergedError, match="run 1"):
        model.simulate_batch(5.0, dt=0.01, x0={"vx": 20.0},
                             inputs=[{"delta": 0.3}, {"delta": 0.0}], max_abs_state=30.0)


def test_bad_run_input_raises_value_error_naming_it():
    model = vd.bicycle()
    with pytest.raises(ValueError, match="`dt` = -0.1"):
        model.simulate(1.0, dt=-0.1, sample=0.1)
    with pytest.raises(ValueError, match="`sample` = 0"):
        model.simulate(1.0, sample=0.0)
    with pytest.raises(ValueError, match="`duration` = inf"):
        model.simulate(float("inf"))
    with pytest.raises(ValueError, match="`steer` is not an input"):
        model.simulate(1.0, inputs={"steer": 0.1})
    with pytest.raises(ValueError, match="give its sample times"):
        model.simulate(1.0, inputs={"delta": [0.0, 1.0]})
    with pytest.raises(ValueError, match="2 samples but `time` has 3"):
        model.simulate(1.0, inputs={"delta": [0.0, 1.0]}, time=[0, 1, 2])
    with pytest.raises(ValueError, match="must increase"):
        model.simulate(1.0, inputs={"delta": [0.0, 1.0]}, time=[1, 1])
    with pytest.raises(ValueError, match="not a state"):
        model.simulate(1.0, x0={"speed": 1.0})
    with pytest.raises(ValueError, match="parameter set 1"):
        model.simulate_batch(1.0, params=[{"m": 1.0}, {"nope": 1.0}])
    with pytest.raises(ValueError, match="on_diverged"):
        model.simulate_batch(1.0, on_diverged="ignore")
    with pytest.raises(ValueError, match="2e6"):
        model.simulate(1e4, dt=1e-3)
    with pytest.raises(ValueError, match="steps"):
        model.simulate(1e4, dt=1e-9, sample=10.0)
    with pytest.raises(ValueError, match="thread"):
        model.simulate_batch(1.0, threads=0)


@pytest.mark.parametrize("args,kwargs", [
    (["double-lane-change"], {}),
    (["step-steer", "--speed", "50", "--handwheel-deg", "-60", "--duration", "3"],
     {"speed_kmh": 50.0, "handwheel_deg": -60.0, "duration": 3.0}),
    (["slalom", "--model", "coupled", "--sample", "0.02", "--dt", "0.002"],
     {"sample": 0.02, "dt": 0.002}),
    (["iso-lane-change", "--speed", "60", "--integrator", "dp54"],
     {"speed_kmh": 60.0, "integrator": "dp54"}),
    (["steer-file", "--steer-file", str(ROOT / "examples/data/steer.csv"), "--speed", "80",
      "--speed-control", "coast"],
     {"steer_file": ROOT / "examples/data/steer.csv", "speed_kmh": 80.0,
      "speed_control": "coast"}),
])
def test_manoeuvres_equal_hmmwv_run_csv(tmp_path, hmmwv_cli, args, kwargs):
    assert_equals_hmmwv_run(tmp_path, hmmwv_cli, args, kwargs)


def assert_equals_hmmwv_run(tmp_path, hmmwv_cli, args, kwargs):
    """`vd.manoeuvre(..., **kwargs)` equals the CSV of `hmmwv run ARGS` to 1e-12."""
    out = tmp_path / "m.csv"
    subprocess.run([hmmwv_cli, "run", *args, "--out", str(out)], check=True,
                   capture_output=True)
    expected = read_csv(out)
    model = vd.hmmwv("coupled" if "coupled" in args else "published")
    run = vd.manoeuvre(model, args[0], frame=False, **kwargs)
    assert [name.split("[")[0] for name in run] == list(expected)
    for name, values in expected.items():
        assert_close(run[name], values, name=name)
    return run


ICE_TABLE = "distance_m,mu_left,mu_right\n0,0.85,0.85\n20,0.85,0.85\n21,0.3,0.3\n"


@pytest.mark.parametrize("args,kwargs", [
    (["straight-braking"], {}),
    (["straight-braking", "--speed", "50", "--road-mu", "0.9:0.7", "--brake-at", "0.5",
      "--brake-torque-rear", "2500"],
     {"speed_kmh": 50.0, "road_mu": (0.9, 0.7), "brake_at": 0.5,
      "brake_torque_rear": 2500.0}),
    (["brake-in-turn", "--model", "coupled", "--brake-torque-front", "1500",
      "--handwheel-deg", "40", "--integrator", "rk4", "--dt", "0.002"],
     {"brake_torque_front": 1500.0, "handwheel_deg": 40.0, "integrator": "rk4",
      "dt": 0.002}),
    (["double-lane-change", "--road-mu", "0.4", "--tire", "dugoff", "--duration", "6"],
     {"road_mu": 0.4, "tire": "dugoff", "duration": 6.0}),
    (["straight-braking", "--speed", "70", "--road-mu", "ICE", "--integrator", "implicit"],
     {"speed_kmh": 70.0, "road_mu": "ICE", "integrator": "implicit"}),
])
def test_braking_and_road_friction_equal_hmmwv_run_csv(tmp_path, hmmwv_cli, args, kwargs):
    if "ICE" in args:
        table = tmp_path / "ice.csv"
        table.write_text(ICE_TABLE)
        args = [str(table) if a == "ICE" else a for a in args]
        kwargs = {**kwargs, "road_mu": table}
    run = assert_equals_hmmwv_run(tmp_path, hmmwv_cli, args, kwargs)
    if args[0] != "double-lane-change":
        # the brakes act
        assert run["vx_mps"][-1] < run["vx_mps"][0] - 1.0


# (CLI arguments, Python keyword and value): each outside the range `hmmwv run` states
OUT_OF_RANGE = [
    (["step-steer", "--speed", "250"], "speed_kmh", 250.0),
    (["step-steer", "--handwheel-deg", "-800"], "handwheel_deg", -800.0),
    (["step-steer", "--duration", "0"], "duration", 0.0),
    (["step-steer", "--dt", "0.05"], "dt", 0.05),
    (["step-steer", "--sample", "2"], "sample", 2.0),
    (["iso-lane-change", "--preview-s", "3"], "preview_s", 3.0),
    (["iso-lane-change", "--prediction-s", "-1"], "prediction_s", -1.0),
    (["iso-lane-change", "--course-scale", "8"], "course_scale", 8.0),
    (["straight-braking", "--brake-at", "-1"], "brake_at", -1.0),
    (["straight-braking", "--brake-torque-front", "5000"], "brake_torque_front", 5000.0),
    (["straight-braking", "--brake-torque-rear", "-5"], "brake_torque_rear", -5.0),
    (["step-steer", "--max-sideslip-deg", "95"], "max_sideslip_deg", 95.0),
    (["straight-braking", "--road-mu", "2.0"], "road_mu", 2.0),
    (["straight-braking", "--road-mu", "0.9:0.01"], "road_mu", (0.9, 0.01)),
    (["step-steer", "--speed", "nan"], "speed_kmh", float("nan")),
]


@pytest.mark.parametrize("args,keyword,value", OUT_OF_RANGE)
def test_out_of_range_options_raise_naming_the_option_and_the_cli_range(
        hmmwv_cli, args, keyword, value):
    cli = subprocess.run([hmmwv_cli, "run", *args], capture_output=True, text=True)
    assert cli.returncode == 2, cli.stderr
    ranges = re.findall(r"\[[^\]]+\](?: [^\s;:']+)?", cli.stderr)
    assert ranges, cli.stderr
    with pytest.raises(ValueError) as error:
        vd.manoeuvre(vd.hmmwv(), args[0], **{keyword: value})
    message = str(error.value)
    assert message.startswith(keyword), message
    assert ranges[-1] in message, (message, cli.stderr)


def test_manoeuvre_batch_equals_single_runs_and_refusals():
    model = vd.hmmwv()
    params = [{"ms": 2000.0}, {"ms": 2400.0, "hs": 0.75}]
    batch = vd.manoeuvre_batch(model, "double-lane-change", params, duration=4.0, threads=2)
    for k, p in enumerate(params):
        one = model.copy()
        one.set_params(p)
        run = vd.manoeuvre(one, "double-lane-change", duration=4.0, frame=False)
        for name, values in run.items():
            assert np.array_equal(batch[name][k], values), name
    with pytest.raises(ValueError, match="HMMWV"):
        vd.manoeuvre(vd.bicycle(), "slalom")
    with pytest.raises(ValueError, match="no manoeuvre `drift`"):
        vd.manoeuvre(model, "drift")
    with pytest.raises(ValueError, match="steer_file"):
        vd.manoeuvre(model, "slalom", steer_file="x.csv")
    with pytest.raises(ValueError, match="dt"):
        vd.manoeuvre(model, "slalom", dt=0.05)
    with pytest.raises(ValueError, match="parameter set 0"):
        vd.manoeuvre_batch(model, "slalom", [{"ms": -1.0}])
    with pytest.raises(TypeError, match="`speed`.*speed_kmh"):
        vd.manoeuvre(model, "slalom", speed=50.0)
    with pytest.raises(ValueError, match="integrator: no choice `euler`.*rk4, dp54"):
        vd.manoeuvre(model, "slalom", integrator="euler")
    with pytest.raises(ValueError, match="tire: no choice `slick`"):
        vd.manoeuvre(model, "slalom", tire="slick")
    with pytest.raises(ValueError, match="brake_at/brake_torque_front/brake_torque_rear"):
        vd.manoeuvre(model, "slalom", brake_at=2.0)
    with pytest.raises(ValueError, match="dt=0.005 s is longer than sample=0.002 s"):
        vd.manoeuvre(model, "slalom", dt=0.005, sample=0.002)
    with pytest.raises(ValueError, match='dt applies to integrator="rk4" only'):
        vd.manoeuvre(model, "straight-braking", dt=0.001)
    with pytest.raises(ValueError, match="brake_at=1 s: `brake-in-turn`.*brake_at >= 2"):
        vd.manoeuvre(model, "brake-in-turn", brake_at=1.0)
    with pytest.raises(ValueError, match="not before the end"):
        vd.manoeuvre(model, "straight-braking", brake_at=5.0, duration=4.0)


def test_braked_batch_equals_single_runs():
    """On a split-μ road the lighter HMMWV stops, the heavier one spins out (as `hmmwv
    run straight-braking --road-mu 0.9:0.7 --set ms=2600` does)."""
    model = vd.hmmwv()
    params = [{"ms": 2000.0}, {"ms": 2600.0}]
    batch = vd.manoeuvre_batch(model, "straight-braking", params, road_mu="0.9:0.7",
                               speed_kmh=50.0, threads=2)
    for k, p in enumerate(params):
        one = model.copy()
        one.set_params(p)
        try:
            run = vd.manoeuvre(one, "straight-braking", road_mu="0.9:0.7", speed_kmh=50.0,
                               frame=False)
            assert k == 0 and np.isnan(batch["diverged_at"][k])
        except vd.DivergedError as error:
            assert k == 1 and batch["diverged_at"][k] == error.t
            run = error.columns
        n = len(run["time_s"])
        for name, values in run.items():
            assert np.array_equal(batch[name][k, :n], values), name
        # a run that ended early (stopped, or spun out) is NaN after its last sample
        assert n < batch["time_s"].shape[1]
        assert np.all(np.isnan(batch["time_s"][k, n:]))



def test_diverging_manoeuvre_raises_with_the_columns_so_far():
    model = vd.hmmwv()
    model.set_param("tire_law", 0.0)
    with pytest.raises(vd.DivergedError) as error:
        vd.manoeuvre(model, "step-steer", speed_kmh=120.0, handwheel_deg=-400.0,
                     max_sideslip_deg=2.0, frame=False)
    assert error.value.t > 0 and error.value.state.shape == (28,)
    assert error.value.columns["time_s"][-1] <= error.value.t
