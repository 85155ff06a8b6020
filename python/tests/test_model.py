"""Model evaluation from Python equals the Rust model's (through its C library, the
same generated code behind another entry point) to 1e-12; names, units, the
parameter table; equilibrium and linearisation."""

import ctypes

import numpy as np
import pytest

import vehicle_dynamics as vd

from conftest import assert_close


def moving_state(model, vx=20.0):
    rng = np.random.default_rng(7)
    x = 1e-3 * rng.standard_normal(model.nx)
    names = model.state_names
    x[names.index("vx")] = vx
    for name in names:
        if name.startswith("omega_"):
            x[names.index(name)] = vx / 0.48
    return x


class CModel:
    """The published HMMWV through its C library (`hmmwv_*`), with ctypes."""

    def __init__(self, path):
        self.lib = ctypes.CDLL(str(path))
        self.handle = ctypes.c_void_p()
        assert self.lib.hmmwv_new(ctypes.byref(self.handle)) == 0

    def call(self, function, x, u, n):
        d = ctypes.POINTER(ctypes.c_double)
        out = np.zeros(n)
        f = getattr(self.lib, function)
        f.argtypes = [ctypes.c_void_p, ctypes.c_double, d, ctypes.c_size_t, d,
                      ctypes.c_size_t, d, ctypes.c_size_t]
        status = f(self.handle, 0.0, x.ctypes.data_as(d), len(x), u.ctypes.data_as(d),
                   len(u), out.ctypes.data_as(d), n)
        assert status == 0, function
        return out

    def set_param(self, name, value):
        f = self.lib.hmmwv_set_param
        f.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double]
        return f(self.handle, name.encode(), value)


def test_rhs_jacobian_outputs_equal_the_c_library(hmmwv_capi):
    model = vd.hmmwv()
    c = CModel(hmmwv_capi)
    model.set_param("ms", 2300.0)
    assert c.set_param("ms", 2300.0) == 0
    x = moving_state(model)
    u = np.linspace(-0.1, 0.2, model.nu)
    assert_close(model.rhs(x, u), c.call("hmmwv_rhs", x, u, model.nx), name="rhs")
    assert_close(model.jacobian_x(x, u).ravel(),
                 c.call("hmmwv_jacobian_x", x, u, model.nx**2), name="jacobian_x")
    assert_close(model.outputs(x, u), c.call("hmmwv_outputs", x, u, model.ny), name="outputs")
    assert_close(model.jacobian_u(x, u).ravel(),
                 c.call("hmmwv_jacobian_u", x, u, model.nx * model.nu), name="jacobian_u")
    ss = model.linearize(x, u)
    assert_close(ss["C"].ravel(), c.call("hmmwv_output_jacobian_x", x, u, model.ny * model.nx),
                 name="output_jacobian_x")
    assert_close(ss["D"].ravel(), c.call("hmmwv_output_jacobian_u", x, u, model.ny * model.nu),
                 name="output_jacobian_u")


@pytest.mark.parametrize("make", [vd.hmmwv, lambda: vd.hmmwv("coupled"), vd.bicycle])
def test_jacobians_match_central_differences(make):
    model = make()
    x = moving_state(model)
    u = np.full(model.nu, 0.01)
    jx, ju = model.jacobian_x(x, u), model.jacobian_u(x, u)
    assert jx.shape == (model.nx, model.nx) and ju.shape == (model.nx, model.nu)
    for k in range(model.nx):
        h = 1e-6 * max(1.0, abs(x[k]))
        e = np.zeros(model.nx)
        e[k] = h
        column = (model.rhs(x + e, u) - model.rhs(x - e, u)) / (2 * h)
        assert np.allclose(jx[:, k], column, rtol=1e-5, atol=1e-5 * np.abs(jx).max())
    for k in range(model.nu):
        e = np.zeros(model.nu)
        e[k] = 1e-6
        column = (model.rhs(x, u + e) - model.rhs(x, u - e)) / 2e-6
        assert np.allclose(ju[:, k], column, rtol=1e-5, atol=1e-5 * max(np.abs(ju).max(), 1))


def test_linearize_is_the_four_jacobians():
    model = vd.bicycle()
    x = moving_state(model)
    u = np.array([0.02, 100.0])
    ss = model.linearize(x, u)
    assert np.array_equal(ss["A"], model.jacobian_x(x, u))
    assert np.array_equal(ss["B"], model.jacobian_u(x, u))
    assert ss["C"].shape == (model.ny, model.nx) and ss["D"].shape == (model.ny, model.nu)
    h = 1e-6
    for k in range(model.nx):
        e = np.zeros(model.nx)
        e[k] = h
        column = (model.outputs(x + e, u) - model.outputs(x - e, u)) / (2 * h)
        assert np.allclose(ss["C"][:, k], column, rtol=1e-5, atol=1e-6)


def test_names_units_and_sizes():
    model = vd.hmmwv()
    assert model.name == "Hmmwv14Published"
    assert model.nx == 28 and model.input_names[0] == "handwheel"
    assert "slip_angle_fl" in model.output_names
    assert len(model.state_names) == len(model.state_units) == model.nx
    assert len(model.input_names) == len(model.input_units) == model.nu
    assert len(model.output_names) == len(model.output_units) == model.ny
    assert model.state_units[model.state_names.index("vx")] == "m/s"
    assert vd.hmmwv("coupled").name == "Hmmwv14"
    assert vd.bicycle().input_names == ["delta", "drive"]
    assert "Hmmwv14Published" in repr(model)


def test_parameters_by_name_dict_and_table():
    model = vd.hmmwv()
    table = {row["name"]: row for row in model.param_table()}
    assert set(table) == set(model.param_names) == set(model.params())
    ms = table["ms"]
    assert ms["unit"] == "kg" and ms["min"] <= ms["default"] <= ms["max"]
    assert model.param("ms") == ms["default"]
    model.set_param("ms", 2500.0)
    assert model.param("ms") == 2500.0
    model.set_params({"ms": 2400.0, "hs": 0.7})
    assert (model.param("ms"), model.param("hs")) == (2400.0, 0.7)
    law = table["tire_law"]
    assert law["choices"][0] == "calspan"
    model.set_param("tire_law", law["choices"][1])
    assert model.param("tire_law") == 1.0
    copy = model.copy()
    copy.set_param("ms", 3000.0)
    assert model.param("ms") == 2400.0


def test_bad_parameters_raise_value_error_naming_them():
    model = vd.hmmwv()
    with pytest.raises(ValueError, match="ms"):
        model.set_param("ms", -2000.0)
    with pytest.raises(ValueError, match="no parameter `nope`"):
        model.set_param("nope", 1.0)
    with pytest.raises(ValueError, match="tire_law"):
        model.set_param("tire_law", "slicks")
    with pytest.raises(ValueError, match="ms"):
        model.set_params({"hs": 0.7, "ms": float("nan")})
    assert model.param("hs") != 0.7  # nothing set
    with pytest.raises(ValueError, match="no parameter `nope`"):
        model.param("nope")


def test_bad_arrays_raise_value_error_naming_the_argument():
    model = vd.bicycle()
    with pytest.raises(ValueError, match="`x` has 3 values where the model needs 6"):
        model.rhs([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="`u`"):
        model.jacobian_x(np.zeros(6), np.zeros(5))
    with pytest.raises(ValueError, match=r"`x\[1\]`"):
        model.outputs([0.0, np.nan, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="one-dimensional"):
        model.rhs(np.zeros((2, 3)))


def test_parameter_file_as_the_cli_writes_it(tmp_path, hmmwv_cli):
    import subprocess

    text = subprocess.run([hmmwv_cli, "params"], check=True, capture_output=True, text=True).stdout
    path = tmp_path / "p.toml"
    path.write_text(text.replace("\nms = 2086.5", "\nms = 2222.0"))
    model = vd.hmmwv()
    names = model.load_params(path)
    assert "ms" in names and model.param("ms") == 2222.0
    bad = tmp_path / "bad.toml"
    bad.write_text("ms = -5.0\nnope = 1.0\n")
    with pytest.raises(ValueError) as error:
        model.load_params(bad)
    assert "ms" in str(error.value) and "nope" in str(error.value)
    assert model.param("ms") == 2222.0
    with pytest.raises(OSError):
        model.load_params(tmp_path / "missing.toml")


def test_equilibrium_is_a_root_and_refusals():
    model = vd.hmmwv()
    guess = np.zeros(model.nx)
    for name in ("zs", "zu_fl", "zu_fr", "zu_rl", "zu_rr"):
        guess[model.state_names.index(name)] = 0.02
    x = model.equilibrium(guess=guess)
    assert np.max(np.abs(model.rhs(x))) <= 1e-9
    assert np.max(np.abs(model.rhs(guess))) > 1.0
    bicycle = vd.bicycle()
    with pytest.raises(ValueError, match="tolerance"):
        bicycle.equilibrium(tolerance=-1.0)
    with pytest.raises(ValueError, match="`guess`"):
        bicycle.equilibrium(guess=[0.0])


@pytest.mark.parametrize("make", [vd.hmmwv, vd.bicycle])
def test_parameter_sensitivities_match_central_differences(make):
    model = make()
    x = moving_state(model)
    u = np.full(model.nu, 0.01)
    jp, gp = model.jacobian_p(x, u), model.output_jacobian_p(x, u)
    names = model.param_names
    assert jp.shape == (model.nx, len(names)) and gp.shape == (model.ny, len(names))
    table = {row["name"]: row for row in model.param_table()}
    for k, name in enumerate(names):
        if table[name]["choices"]:
            continue
        p = model.param(name)
        h = 1e-5 * max(1.0, abs(p))
        if not (table[name]["min"] <= p - h and p + h <= table[name]["max"]):
            continue
        plus, minus = model.copy(), model.copy()
        plus.set_param(name, p + h)
        minus.set_param(name, p - h)
        # central differences: truncation O(h^2), rounding |f| eps / h
        for exact, function in ((jp, "rhs"), (gp, "outputs")):
            f_plus, f_minus = getattr(plus, function)(x, u), getattr(minus, function)(x, u)
            column = (f_plus - f_minus) / (2 * h)
            atol = 1e-7 * max(1.0, np.abs(f_plus).max())
            assert np.allclose(exact[:, k], column, rtol=1e-4, atol=atol), (name, function)
