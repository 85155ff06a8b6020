"""The HMMWV FMU through FMPy, a real FMI 2.0 importer.

Run by .ci/run as
    python test_fmu.py FMU NATIVE_CSV
where NATIVE_CSV is the native simulation of a handwheel step applied at t = 0 and
held, coasting from straight running (`hmmwv run steer-file --speed-control coast`
with a constant steer file: RK4 at 1 ms, a CSV row every 10 ms). The FMU gets the
same step through FMPy's input signal (constant, every input given), so both sides see
exactly the same input. Checks, each an assertion that exits non-zero on failure:

1. `fmpy.read_model_description(validate=True)` and FMPy's `validate_fmu` accept the
   FMU; every parameter is a tunable parameter with a start value and a unit, every
   state has its
   derivative, the derivatives list their dependencies.
2. The step steer through Model Exchange (FMPy's CVode) and through Co-Simulation (the
   FMU's internal RK4) matches the native run: yaw rate, roll angle and the velocities
   within TOLERANCE_ME / TOLERANCE_CS of the native signal's largest magnitude.
3. `fmi2GetDirectionalDerivative` equals central finite differences of
   `fmi2GetDerivatives` for every state column and the handwheel input.
4. Malformed calls (unknown value references, setting an output, calls in the wrong
   state or of the wrong interface) return fmi2Error and log a message, and the
   instance still works afterwards.
5. Hostile calls: an fmi2DoStep of 1e9 s (beyond the bounded internal RK4), a step
   whose state would become non-finite, derivatives that overflow, and parameters
   outside their declared ranges (`ms = -2000`, `kt = 0`; the description gives each
   range as min/max) return fmi2Error at once with a logged reason and leave the
   instance where it was.
"""

import math
import shutil
import sys
import time
from ctypes import c_double, c_int, c_void_p

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Error,
)
from fmpy.validation import validate_fmu

# Largest difference to the native run, as a fraction of the native signal's largest
# magnitude. Model Exchange differs by CVode's error (rtol 1e-8; measured 1.4e-7 for
# roll) and RK4's; Co-Simulation runs the same RK4 at the same 1 ms steps as the native
# run, so only rounding differs (measured 4e-14).
TOLERANCE_ME = 1e-5
TOLERANCE_CS = 1e-10
# Directional derivatives against central differences, relative to the column's size.
TOLERANCE_JACOBIAN = 1e-5

COMPARED = {
    # FMU output or state: (native CSV column, factor from the FMU's SI value)
    "yaw_rate": ("yaw_rate_deg_s", 180.0 / math.pi),
    "roll": ("roll_deg", 180.0 / math.pi),
    "vx": ("vx_mps", 1.0),
    "vy": ("vy_mps", 1.0),
}


def check_description(fmu):
    problems = validate_fmu(fmu)
    assert not problems, f"FMPy finds problems: {problems}"
    md = read_model_description(fmu, validate=True)
    params = [v for v in md.modelVariables if v.causality == "parameter"]
    assert len(params) > 40, f"only {len(params)} parameters"
    for v in params:
        assert v.variability == "tunable" and v.start is not None and v.unit, v.name
    states = [v for v in md.modelVariables if v.name.startswith("der(")]
    assert len(md.derivatives) == len(states) == 28
    for unknown in md.derivatives:
        assert unknown.variable.derivative is not None
        assert unknown.dependencies is not None
    # der(xg) depends on the states it is computed from, not on every state
    der_xg = next(u for u in md.derivatives if u.variable.name == "der(xg)")
    assert {d.name for d in der_xg.dependencies} >= {"vx", "vy", "psi"}
    assert len([d for d in der_xg.dependencies if d.causality != "input"]) < 28
    assert md.modelExchange.providesDirectionalDerivative
    assert md.coSimulation.providesDirectionalDerivative
    return md


def read_native(path):
    native = np.genfromtxt(path, delimiter=",", names=True)
    assert len(native) > 100, "native run too short"
    return native


def start_values(md, native):
    """Straight running at the native run's speed, wheels rolling freely."""
    re = next(float(v.start) for v in md.modelVariables if v.name == "re")
    vx = float(native["vx_mps"][0])
    values = {"vx": vx}
    for corner in ("fl", "fr", "rl", "rr"):
        values[f"omega_{corner}"] = vx / re
    return values


def step_angle(native):
    """The native run's handwheel angle, rad, checked to be one held step."""
    handwheel = native["handwheel_deg"]
    assert np.all(handwheel == handwheel[0]) and handwheel[0] != 0.0, "native run is not a held step"
    return math.radians(float(handwheel[0]))


def input_signal(md, native):
    """Every input of the FMU over the run: the handwheel step, zero torques and road."""
    names = [v.name for v in md.modelVariables if v.causality == "input"]
    signal = np.zeros(2, dtype=[("time", np.float64)] + [(name, np.float64) for name in names])
    signal["time"] = [native["time_s"][0], native["time_s"][-1]]
    signal["handwheel"] = step_angle(native)
    return signal


def compare(result, native, tolerance, label):
    worst = 0.0
    for name, (column, factor) in COMPARED.items():
        fmu = np.interp(native["time_s"], result["time"], result[name]) * factor
        reference = native[column]
        scale = np.max(np.abs(reference))
        assert scale > 0.0, f"native {column} is zero: nothing to compare"
        error = np.max(np.abs(fmu - reference)) / scale
        worst = max(worst, error)
        print(f"{label}: {name} vs {column}: largest difference {error:.2e} of max |{column}| = {scale:.4g}")
        assert error <= tolerance, f"{label}: {name} differs from the native run by {error:.2e} > {tolerance}"
    return worst


def simulate(fmu, md, native, fmi_type):
    stop = float(native["time_s"][-1])
    options = dict(
        fmi_type=fmi_type,
        start_time=0.0,
        stop_time=stop,
        start_values=start_values(md, native),
        input=input_signal(md, native),
        output=list(COMPARED),
        output_interval=1e-2,
    )
    if fmi_type == "ModelExchange":
        options.update(solver="CVode", relative_tolerance=1e-8)
    return simulate_fmu(fmu, **options)


class Log:
    """The FMU's log messages, through FMPy's logger type."""

    def __init__(self):
        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
        # the other callbacks stay null: the FMU does not use them
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self.log)

    def log(self, _env, _name, status, _category, message):
        self.messages.append((status, message.decode()))


def expect_error(log, call, *args, fragment):
    """`call(*args)` returns fmi2Error (FMPy raises) and logs a message with `fragment`."""
    before = len(log.messages)
    try:
        call(*args)
    except FMICallException as error:
        assert "error" in str(error), str(error)
    else:
        raise AssertionError(f"{call.__name__}{args} did not fail")
    new = log.messages[before:]
    assert any(status == fmi2Error and fragment in text for status, text in new), (
        f"{call.__name__}: no logged error containing {fragment!r}, got {new}"
    )


def reference(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def model_instance(md, unzipped, log, cls):
    instance = cls(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.modelExchange.modelIdentifier,
        instanceName="check",
    )
    instance.instantiate(callbacks=log.callbacks)
    return instance


def check_directional_derivatives(md, unzipped, native):
    log = Log()
    fmu = model_instance(md, unzipped, log, FMU2Model)
    fmu.setupExperiment(startTime=0.0)
    starts = start_values(md, native)
    steer = step_angle(native)
    fmu.setReal([reference(md, n) for n in starts], list(starts.values()))
    fmu.setReal([reference(md, "handwheel")], [steer])
    # a state off straight running, so that the couplings are non-zero
    fmu.setReal([reference(md, "vy"), reference(md, "r"), reference(md, "phi")], [0.5, -0.2, 0.01])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    nx = len(md.derivatives)
    derivative_refs = [u.variable.valueReference for u in md.derivatives]
    state_refs = [u.variable.derivative.valueReference for u in md.derivatives]
    x0 = (c_double * nx)()
    fmu.getContinuousStates(x0, nx)
    x0 = np.array(x0)

    def rhs(x):
        fmu.setContinuousStates((c_double * nx)(*x), nx)
        dx = (c_double * nx)()
        fmu.getDerivatives(dx, nx)
        return np.array(dx)

    worst = 0.0
    nonzero_columns = 0
    for j in range(nx):
        h = 1e-6 * max(1.0, abs(x0[j]))
        up, down = x0.copy(), x0.copy()
        up[j] += h
        down[j] -= h
        numeric = (rhs(up) - rhs(down)) / (2 * h)
        fmu.setContinuousStates((c_double * nx)(*x0), nx)
        exact = np.array(fmu.getDirectionalDerivative(derivative_refs, [state_refs[j]], [1.0]))
        scale = max(1.0, np.max(np.abs(numeric)))
        error = np.max(np.abs(exact - numeric)) / scale
        worst = max(worst, error)
        nonzero_columns += np.any(exact != 0.0)
        assert error <= TOLERANCE_JACOBIAN, f"column {j}: directional derivative off by {error:.2e}"
    assert nonzero_columns > nx // 2, "directional derivatives are mostly zero"
    # an input direction: the handwheel
    u_ref = reference(md, "handwheel")
    h = 1e-6
    fmu.setReal([u_ref], [steer + h])
    up = rhs(x0)
    fmu.setReal([u_ref], [steer - h])
    down = rhs(x0)
    fmu.setReal([u_ref], [steer])
    numeric = (up - down) / (2 * h)
    exact = np.array(fmu.getDirectionalDerivative(derivative_refs, [u_ref], [1.0]))
    assert np.max(np.abs(numeric)) > 0.0
    error = np.max(np.abs(exact - numeric)) / max(1.0, np.max(np.abs(numeric)))
    assert error <= TOLERANCE_JACOBIAN, f"handwheel column off by {error:.2e}"
    print(f"directional derivatives: largest difference to central differences {max(worst, error):.2e}")

    # malformed calls on the Model Exchange instance
    expect_error(log, fmu.getReal, [10_000], fragment="no variable has value reference 10000")
    expect_error(log, fmu.setReal, [reference(md, "yaw_rate")], [1.0], fragment="calculated")
    expect_error(log, fmu.setReal, [reference(md, "vx")], [1.0], fragment="cannot be set in ContinuousTime")
    expect_error(log, fmu.getDirectionalDerivative, [derivative_refs[0]], [reference(md, "ms")], [1.0],
                 fragment="is not a known")
    expect_error(log, fmu.getDirectionalDerivative, [reference(md, "roll")], [state_refs[0]], [1.0],
                 fragment="state derivatives only")
    expect_error(log, fmu.enterInitializationMode, fragment="not allowed in ContinuousTime")
    expect_error(log, fmu.getFMUstate, fragment="not supported")
    expect_error(log, fmu.setReal, [reference(md, "ms")], [float("nan")], fragment="`ms` = NaN is not a finite number")
    ms = next(v for v in md.modelVariables if v.name == "ms")
    assert ms.min is not None and ms.max is not None and float(ms.min) > 0.0, "ms has no range"
    expect_error(log, fmu.setReal, [reference(md, "ms")], [-2000.0],
                 fragment=f"`ms` = -2000 is outside its range [{float(ms.min):g}, {float(ms.max):g}]")
    expect_error(log, fmu.setReal, [reference(md, "kt")], [0.0], fragment="`kt` = 0 is outside its range")
    # a Co-Simulation function on a Model Exchange instance, called through the library
    before = len(log.messages)
    status = fmu.dll.fmi2DoStep(c_void_p(fmu.component), c_double(0.0), c_double(0.01), c_int(0))
    assert status == fmi2Error, f"fmi2DoStep on a Model Exchange instance returned {status}"
    assert any("belongs to CoSimulation" in text for _, text in log.messages[before:]), log.messages[before:]
    # still usable, and unchanged by the refused calls
    assert np.array_equal(rhs(x0), rhs(x0))
    assert fmu.getReal([reference(md, "ms")])[0] == 2086.5
    fmu.terminate()
    fmu.freeInstance()


def check_co_simulation_errors(md, unzipped):
    log = Log()
    slave = model_instance(md, unzipped, log, FMU2Slave)
    expect_error(log, slave.doStep, 0.0, 0.01, fragment="not allowed in Instantiated")
    expect_error(log, slave.getReal, [0], fragment="not allowed in Instantiated")
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    expect_error(log, slave.doStep, 0.5, 0.01, fragment="is not the instance's time")
    expect_error(log, slave.doStep, 0.0, -0.01, fragment="not positive")
    started = time.monotonic()
    expect_error(log, slave.doStep, 0.0, 1e9, fragment="internal RK4 steps")
    assert time.monotonic() - started < 5.0, "the refused 1e9 s step computed first"
    assert slave.getRealStatus(2) == 0.0, "the refused step moved the time"
    slave.doStep(0.0, 0.01)
    assert abs(slave.getRealStatus(2) - 0.01) < 1e-15
    slave.terminate()
    slave.freeInstance()


def check_non_finite_step(md, unzipped):
    """A state that overflows within the step: refused, the instance kept at its time."""
    log = Log()
    slave = model_instance(md, unzipped, log, FMU2Slave)
    slave.setupExperiment(startTime=0.0)
    slave.setReal([reference(md, "vx")], [1e200])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    expect_error(log, slave.doStep, 0.0, 0.01, fragment="became non-finite")
    assert slave.getRealStatus(2) == 0.0
    assert slave.getReal([reference(md, "vx")])[0] == 1e200
    expect_error(log, slave.getReal, [reference(md, "der(vx)")], fragment="at this state and time")
    slave.terminate()
    slave.freeInstance()


def check_wrong_guid(md, unzipped):
    log = Log()
    fmu = FMU2Model(guid="{not-this-fmu}", unzipDirectory=unzipped,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="wrong")
    try:
        fmu.instantiate(callbacks=log.callbacks)
    except Exception as error:
        assert "instantiate" in str(error)
    else:
        raise AssertionError("instantiation with a wrong GUID succeeded")
    assert any("GUID" in text for _, text in log.messages), log.messages


def main(fmu, native_csv):
    md = check_description(fmu)
    native = read_native(native_csv)
    me = compare(simulate(fmu, md, native, "ModelExchange"), native, TOLERANCE_ME, "ME/CVode")
    cs = compare(simulate(fmu, md, native, "CoSimulation"), native, TOLERANCE_CS, "CS/RK4")
    unzipped = extract(fmu)
    try:
        check_directional_derivatives(md, unzipped, native)
        check_co_simulation_errors(md, unzipped)
        check_non_finite_step(md, unzipped)
        check_wrong_guid(md, unzipped)
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    print(f"FMU checks passed (ME {me:.1e}, CS {cs:.1e} of the signals' range)")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: test_fmu.py FMU NATIVE_CSV")
    main(sys.argv[1], sys.argv[2])
