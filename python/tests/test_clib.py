"""A model loaded from the C library `model_capi::export!` builds (the template's
quarter car, templates/my-vehicle) is a Model like the built-in ones: its run equals
its own command line's CSV to 1e-12, its parameters are checked against its table,
its Jacobians are exact, and bad libraries raise OSError."""

import shutil
import subprocess

import numpy as np
import pytest

import vehicle_dynamics as vd

from conftest import assert_close, read_csv


def test_template_run_equals_its_cli_csv(tmp_path, template_library, template_cli):
    out = tmp_path / "step.csv"
    subprocess.run([template_cli, "run", "--initial", "zero", "--input", "zr=0.05",
                    "--set", "setting=firm", "--set", "ms=450", "--duration", "2",
                    "--sample", "0.01", "--integrator", "rk4", "--dt", "0.001",
                    "--out", str(out)], check=True, capture_output=True)
    expected = read_csv(out)
    model = vd.load(template_library)
    assert model.name == "MyQuarterCar"
    model.set_params({"setting": 1.0, "ms": 450.0})
    run = model.simulate(2.0, dt=0.001, sample=0.01, inputs={"zr": 0.05}, frame=False)
    assert list(run) == list(expected)
    for name, values in expected.items():
        assert_close(run[name], values, name=name)
    batch = model.simulate_batch(2.0, dt=0.001, sample=0.01, inputs={"zr": 0.05},
                                 params=[{}, {"ms": 400.0}])
    assert np.array_equal(batch["zs"][0], run["zs"])
    assert not np.array_equal(batch["zs"][1], run["zs"])


def test_template_names_parameters_and_jacobians(template_library):
    model = vd.load(template_library)
    assert (model.nx, model.nu, model.ny) == (4, 1, 2)
    assert model.state_names == ["zs", "zu", "zs_dot", "zu_dot"]
    assert model.input_units == ["m"] and model.output_names == ["body_accel", "travel"]
    table = {row["name"]: row for row in model.param_table()}
    assert (table["ms"]["min"], table["ms"]["max"], table["ms"]["default"]) == (100.0, 2000.0, 400.0)
    with pytest.raises(ValueError, match="ms"):
        model.set_param("ms", 50.0)
    with pytest.raises(ValueError, match="setting"):
        model.set_param("setting", 2.0)
    with pytest.raises(ValueError, match="no parameter"):
        model.set_param("mass", 1.0)
    x, u = np.array([0.01, 0.002, 0.3, -0.1]), np.array([0.02])
    ss = model.linearize(x, u)
    for k in range(model.nx):
        e = np.zeros(model.nx)
        e[k] = 1e-6
        assert np.allclose(ss["A"][:, k], (model.rhs(x + e, u) - model.rhs(x - e, u)) / 2e-6,
                           rtol=1e-6, atol=1e-3)
        assert np.allclose(ss["C"][:, k],
                           (model.outputs(x + e, u) - model.outputs(x - e, u)) / 2e-6,
                           rtol=1e-6, atol=1e-3)
    e = np.array([1e-6])
    assert np.allclose(ss["B"][:, 0], (model.rhs(x, u + e) - model.rhs(x, u - e)) / 2e-6,
                       rtol=1e-6, atol=1e-3)
    assert np.allclose(ss["D"][:, 0],
                       (model.outputs(x, u + e) - model.outputs(x, u - e)) / 2e-6,
                       rtol=1e-6, atol=1e-3)
    assert ss["B"][3, 0] > 0  # the tire pushes the wheel up
    copy = model.copy()
    copy.set_param("ks", 3.0e4)
    assert model.param("ks") == 2.0e4 and copy.param("ks") == 3.0e4
    static = model.equilibrium(u=[0.01])
    assert np.max(np.abs(model.rhs(static, [0.01]))) <= 1e-9


def test_bad_libraries_raise_os_error(tmp_path, template_library):
    with pytest.raises(OSError, match="missing"):
        vd.load(tmp_path / "libmissing.so")
    not_a_library = tmp_path / "libnothing.so"
    not_a_library.write_text("not ELF")
    with pytest.raises(OSError, match="cannot load"):
        vd.load(not_a_library)
    renamed = tmp_path / "libother.so"
    shutil.copy(template_library, renamed)
    with pytest.raises(OSError, match="other_new|prefix"):
        vd.load(renamed)
    model = vd.load(renamed, prefix="my_vehicle")
    assert model.name == "MyQuarterCar"


def test_a_loaded_library_equals_the_built_in_model(bicycle_library):
    """The bicycle from its C library (embed/models/bicycle) and built in: the same
    values everywhere, and the same run."""
    loaded, builtin = vd.load(bicycle_library, prefix="bicycle"), vd.bicycle()
    assert loaded.name == builtin.name == "Bicycle"
    assert loaded.state_names == builtin.state_names
    assert loaded.params() == builtin.params()
    for model in (loaded, builtin):
        model.set_params({"m": 1650.0, "cr": 90000.0})
    x = np.array([1.0, 2.0, 0.1, 18.0, 0.3, 0.05])
    u = np.array([0.02, 150.0])
    for function in ("rhs", "jacobian_x", "jacobian_u", "outputs", "jacobian_p",
                     "output_jacobian_p"):
        assert_close(getattr(loaded, function)(x, u), getattr(builtin, function)(x, u),
                     name=function)
    for key, matrix in builtin.linearize(x, u).items():
        assert_close(loaded.linearize(x, u)[key], matrix, name=key)
    runs = [m.simulate(2.0, dt=0.005, x0={"vx": 15.0}, inputs={"delta": [0.0, 0.03]},
                       time=[0.0, 1.0], frame=False) for m in (loaded, builtin)]
    for name, values in runs[1].items():
        assert_close(runs[0][name], values, name=name)
    assert_close(loaded.equilibrium(u=[0.0, 0.0], guess=[0, 0, 0, 5.0, 0, 0]),
                 builtin.equilibrium(u=[0.0, 0.0], guess=[0, 0, 0, 5.0, 0, 0]))
    # the adaptive methods need the model's own type: a C library runs with RK4
    with pytest.raises(ValueError, match='C library runs with integrator="rk4"'):
        loaded.simulate(1.0, x0={"vx": 15.0}, integrator="dp54")
    builtin.simulate(1.0, x0={"vx": 15.0}, integrator="dp54")
