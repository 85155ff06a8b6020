"""Every exported model's FMU through FMPy (a real FMI 2.0 importer) and its C library
through any_model.c, against the native reference runs of `embed-reference`.

Run by check-fmu.sh as
    python test_fmu.py REFERENCE_DIR FMU:C_PROGRAM[:CLI_CSV] ...
where REFERENCE_DIR holds `<Model>.csv` (time, states, outputs and inputs by name, a
row every interval; RK4 with the inputs held) and `<Model>.json` (the internal step).
For each model, each an assertion that exits non-zero on failure:

1. FMPy's `validate_fmu` and `read_model_description(validate=True)` accept the FMU;
   its states, outputs and inputs are the reference's columns; every parameter is
   tunable with a start value inside its declared min/max; choice parameters are
   enumerations; every derivative and output lists its dependencies; rad and m/s have
   display units; the generation tool names the declaration hash the GUID carries.
2. Model Exchange (FMPy's CVode) and Co-Simulation (the FMU's RK4 at the step it
   chooses from the stiffest mode, logged) match the reference in every state and
   output: within TOLERANCE_ME / TOLERANCE_CS of each signal's largest magnitude.
3. `fmi2GetDirectionalDerivative` equals central differences of the derivatives and
   outputs for every state and input, at the reference's final state.
4. Malformed and hostile calls (unknown value references, setting an output or a state
   at the wrong time, parameters beyond their range or NaN, a choice out of its items,
   a 1e9 s communication step, a wrong GUID) return fmi2Error with a logged reason and
   leave the instance usable.
5. The C program's error-code checks pass and its RK4 run from the reference's start
   ends at the reference's final state.
6. Where given, the CSV of the model's own command line (`vehicle::cli` `run`, RK4 at
   the reference's step) matches the reference in every state and output.
"""

import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time
from ctypes import byref, c_double, c_int, c_void_p

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Error
from fmpy.validation import validate_fmu

# Largest difference to the reference, as a fraction of the signal's largest magnitude
# (plus ABSOLUTE for signals that stay near zero). Model Exchange differs by CVode's
# error (rtol 1e-9) and the reference RK4's; Co-Simulation runs the same RK4 at the
# same steps, so only rounding differs.
TOLERANCE_ME = 1e-5
TOLERANCE_CS = 1e-10
ABSOLUTE = 1e-12
# Directional derivatives against central differences, relative to the column's size.
TOLERANCE_JACOBIAN = 1e-5
# The C library's RK4 run against the reference's final state (same arithmetic).
TOLERANCE_C = 1e-10


class Reference:
    def __init__(self, directory, name):
        self.rows = np.genfromtxt(os.path.join(directory, f"{name}.csv"), delimiter=",", names=True)
        with open(os.path.join(directory, f"{name}.json")) as f:
            self.info = json.load(f)
        self.columns = list(self.rows.dtype.names)
        assert len(self.rows) > 100, f"{name}: reference run too short"

    def column(self, name):
        return self.rows[name]


class Log:
    """The FMU's log messages, through FMPy's logger type."""

    def __init__(self):
        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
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


class Model:
    """What the checks need of one FMU's description."""

    def __init__(self, fmu, reference):
        problems = validate_fmu(fmu)
        assert not problems, f"FMPy finds problems: {problems}"
        self.fmu = fmu
        self.md = read_model_description(fmu, validate=True)
        self.reference = reference
        variables = self.md.modelVariables
        self.states = [u.variable.derivative.name for u in self.md.derivatives]
        self.outputs = [u.variable.name for u in self.md.outputs]
        self.inputs = [v.name for v in variables if v.causality == "input"]
        self.params = [v for v in variables if v.causality == "parameter"]
        self.by_name = {v.name: v for v in variables}
        self.name = self.md.modelName

    def ref(self, name):
        return self.by_name[name].valueReference


def check_description(model):
    md = model.md
    assert model.reference.columns == ["time"] + model.states + model.outputs + model.inputs, (
        f"{model.name}: FMU variables {model.states + model.outputs + model.inputs} "
        f"are not the reference's columns {model.reference.columns}"
    )
    ranged = 0
    for v in model.params:
        assert v.variability == "tunable" and v.start is not None, v.name
        if v.type == "Enumeration":
            items = [int(item.value) for item in v.declaredType.items]
            assert items == list(range(len(items))) and int(v.start) in items, v.name
        else:
            start = float(v.start)
            if v.min is not None:
                ranged += 1
                assert float(v.min) <= start, v.name
            if v.max is not None:
                assert start <= float(v.max), v.name
    for unknown in md.derivatives + md.outputs:
        assert unknown.dependencies is not None, unknown.variable.name
    units = {unit.name: unit for unit in md.unitDefinitions}
    for unit, display in [("rad", "deg"), ("m/s", "km/h")]:
        if unit in units:
            assert [d.name for d in units[unit].displayUnits] == [display], unit
    declaration_hash = md.guid[1:9] + md.guid[10:14] + md.guid[15:19]
    assert f"declaration hash {declaration_hash}" in md.generationTool, md.generationTool
    assert md.modelExchange.providesDirectionalDerivative
    assert md.coSimulation.providesDirectionalDerivative
    print(f"{model.name}: description valid ({len(model.states)} states, {len(model.params)} "
          f"parameters, {ranged} with declared ranges)")


def start_values(model):
    """The reference's start: its first row's non-zero states."""
    first = model.reference.rows[0]
    return {name: float(first[name]) for name in model.states if first[name] != 0.0}


def input_signal(model):
    rows = model.reference.rows
    signal = np.zeros(2, dtype=[("time", np.float64)] + [(name, np.float64) for name in model.inputs])
    signal["time"] = [rows["time"][0], rows["time"][-1]]
    for name in model.inputs:
        assert np.all(rows[name] == rows[name][0]), f"{model.name}: input {name} is not held"
        signal[name] = rows[name][0]
    return signal


def compare(model, result, tolerance, label):
    rows = model.reference.rows
    worst, worst_name = 0.0, None
    for name in model.states + model.outputs:
        fmu = np.interp(rows["time"], result["time"], result[name])
        reference = rows[name]
        scale = np.max(np.abs(reference))
        error = np.max(np.abs(fmu - reference))
        allowed = tolerance * scale + ABSOLUTE
        if error / max(scale, ABSOLUTE) > worst:
            worst, worst_name = error / max(scale, ABSOLUTE), name
        assert error <= allowed, (
            f"{model.name} {label}: {name} differs from the reference by {error:.3e} > {allowed:.3e}"
        )
    moving = [n for n in model.states if np.ptp(rows[n]) > 0.0]
    assert moving, f"{model.name}: nothing moves in the reference run"
    print(f"{model.name} {label}: every state and output within {worst:.1e} of its range (largest: {worst_name})")


def simulate(model, fmi_type):
    rows = model.reference.rows
    options = dict(
        fmi_type=fmi_type,
        start_time=0.0,
        stop_time=float(rows["time"][-1]),
        start_values=start_values(model),
        input=input_signal(model),
        output=model.states + model.outputs,
        output_interval=model.reference.info["interval"],
    )
    if fmi_type == "ModelExchange":
        options.update(solver="CVode", relative_tolerance=1e-9)
    return simulate_fmu(model.fmu, **options)


def instance(model, unzipped, log, cls, logging=False):
    fmu = cls(guid=model.md.guid, unzipDirectory=unzipped,
              modelIdentifier=model.md.modelExchange.modelIdentifier, instanceName="check")
    fmu.instantiate(callbacks=log.callbacks, loggingOn=logging)
    return fmu


def check_directional_derivatives(model, unzipped):
    log = Log()
    fmu = instance(model, unzipped, log, FMU2Model)
    fmu.setupExperiment(startTime=0.0)
    last = model.reference.rows[-1]
    fmu.setReal([model.ref(n) for n in model.inputs], [float(last[n]) for n in model.inputs])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    nx = len(model.states)
    x0 = np.array([float(last[n]) for n in model.states])
    fmu.setContinuousStates((c_double * nx)(*x0), nx)
    unknowns = [u.variable.valueReference for u in model.md.derivatives] + [model.ref(n) for n in model.outputs]
    output_refs = [model.ref(n) for n in model.outputs]

    def evaluate(x):
        fmu.setContinuousStates((c_double * nx)(*x), nx)
        dx = (c_double * nx)()
        fmu.getDerivatives(dx, nx)
        return np.concatenate([np.array(dx), np.array(fmu.getReal(output_refs))])

    worst = 0.0
    nonzero = 0
    knowns = [(n, model.ref(n), "state") for n in model.states] + [(n, model.ref(n), "input") for n in model.inputs]
    for j, (name, known, kind) in enumerate(knowns):
        if kind == "state":
            h = 1e-6 * max(1.0, abs(x0[j]))
            up, down = x0.copy(), x0.copy()
            up[j] += h
            down[j] -= h
            numeric = (evaluate(up) - evaluate(down)) / (2 * h)
            fmu.setContinuousStates((c_double * nx)(*x0), nx)
        else:
            value = float(last[name])
            h = 1e-6 * max(1.0, abs(value))
            fmu.setReal([known], [value + h])
            up = evaluate(x0)
            fmu.setReal([known], [value - h])
            down = evaluate(x0)
            fmu.setReal([known], [value])
            numeric = (up - down) / (2 * h)
            fmu.setContinuousStates((c_double * nx)(*x0), nx)
        exact = np.array(fmu.getDirectionalDerivative(unknowns, [known], [1.0]))
        error = np.max(np.abs(exact - numeric)) / max(1.0, np.max(np.abs(numeric)))
        worst = max(worst, error)
        nonzero += np.any(exact != 0.0)
        assert error <= TOLERANCE_JACOBIAN, f"{model.name}: column {name}: directional derivative off by {error:.2e}"
    assert nonzero > len(knowns) // 2, f"{model.name}: directional derivatives are mostly zero"
    print(f"{model.name}: directional derivatives of derivatives and outputs within {worst:.1e} "
          f"of central differences")

    # malformed calls on the Model Exchange instance
    first_param = model.params[0]
    expect_error(log, fmu.getReal, [10_000], fragment="no variable has value reference 10000")
    expect_error(log, fmu.setReal, [output_refs[0]], [1.0], fragment="calculated")
    expect_error(log, fmu.setReal, [model.ref(model.states[0])], [1.0], fragment="cannot be set in ContinuousTime")
    expect_error(log, fmu.getDirectionalDerivative, [unknowns[0]], [first_param.valueReference], [1.0],
                 fragment="is not a known")
    expect_error(log, fmu.getDirectionalDerivative, [model.ref(model.states[0])], [model.ref(model.states[0])],
                 [1.0], fragment="state derivatives and outputs")
    expect_error(log, fmu.enterInitializationMode, fragment="not allowed in ContinuousTime")
    expect_error(log, fmu.getFMUstate, fragment="not supported")
    real_params = [v for v in model.params if v.type == "Real"]
    expect_error(log, fmu.setReal, [real_params[0].valueReference], [float("nan")],
                 fragment=f"`{real_params[0].name}` = NaN is not a finite number")
    for v in real_params:
        if v.min is not None:
            below = float(v.min) - abs(float(v.min)) - 1.0
            expect_error(log, fmu.setReal, [v.valueReference], [below],
                         fragment=f"`{v.name}` = {below:g} is outside its range [")
            assert fmu.getReal([v.valueReference])[0] == float(v.start), "a refused value changed the parameter"
    for v in model.params:
        if v.type == "Enumeration":
            items = v.declaredType.items
            fmu.setInteger([v.valueReference], [int(items[-1].value)])
            assert fmu.getInteger([v.valueReference])[0] == int(items[-1].value)
            expect_error(log, fmu.setInteger, [v.valueReference], [len(items)], fragment=v.name)
            fmu.setInteger([v.valueReference], [int(v.start)])
    before = len(log.messages)
    status = fmu.dll.fmi2DoStep(c_void_p(fmu.component), c_double(0.0), c_double(0.01), c_int(0))
    assert status == fmi2Error, f"fmi2DoStep on a Model Exchange instance returned {status}"
    assert any("belongs to CoSimulation" in text for _, text in log.messages[before:]), log.messages[before:]
    assert np.array_equal(evaluate(x0), evaluate(x0))
    fmu.terminate()
    fmu.freeInstance()


def check_co_simulation(model, unzipped):
    log = Log()
    slave = instance(model, unzipped, log, FMU2Slave, logging=True)
    expect_error(log, slave.doStep, 0.0, 0.01, fragment="not allowed in Instantiated")
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    # the reference's start, from which the step is chosen
    starts = start_values(model)
    first = model.reference.rows[0]
    slave.setReal([model.ref(n) for n in starts], list(starts.values()))
    slave.setReal([model.ref(n) for n in model.inputs], [float(first[n]) for n in model.inputs])
    slave.exitInitializationMode()
    chosen = [text for _, text in log.messages if "Co-Simulation steps with RK4 at" in text]
    assert chosen, f"{model.name}: the internal step was not logged: {log.messages}"
    step = float(chosen[0].split("RK4 at ")[1].split(" s")[0])
    interval = model.reference.info["interval"]
    reference_step = model.reference.info["internal_step"]
    assert abs(interval / math.ceil(interval / step - 1e-9) - reference_step) < 1e-15, (step, reference_step)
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
    refused = check_overflowing_step(model, unzipped)
    # a wrong GUID is refused with a logged reason
    log = Log()
    wrong = FMU2Model(guid="{not-this-fmu}", unzipDirectory=unzipped,
                      modelIdentifier=model.md.modelExchange.modelIdentifier, instanceName="wrong")
    try:
        wrong.instantiate(callbacks=log.callbacks)
    except Exception as error:
        assert "instantiate" in str(error)
    else:
        raise AssertionError("instantiation with a wrong GUID succeeded")
    assert any("GUID" in text for _, text in log.messages), log.messages
    print(f"{model.name}: Co-Simulation internal step {step:.3e} s (stiffest mode "
          f"{model.reference.info['stiffest_mode']:.4g} 1/s); hostile calls refused")
    return refused


def check_overflowing_step(model, unzipped):
    """Every state at 1e300: initialisation is refused when the Jacobian is not finite
    there (no internal step can be chosen); otherwise a step either ends finite or is
    refused naming the state, the instance kept at its time and state; never non-finite
    values with fmi2OK. Returns whether it was refused."""
    log = Log()
    refs = [model.ref(n) for n in model.states]
    slave = instance(model, unzipped, log, FMU2Slave)
    slave.setupExperiment(startTime=0.0)
    slave.setReal(refs, [1e300] * len(refs))
    slave.enterInitializationMode()
    try:
        slave.exitInitializationMode()
    except FMICallException:
        # the Jacobian at that state is not finite: refused before any step
        assert any("not finite" in text for _, text in log.messages), log.messages
        slave.freeInstance()
        return True
    try:
        slave.doStep(0.0, 0.01)
    except FMICallException:
        assert any("became non-finite" in text for _, text in log.messages), log.messages
        assert slave.getRealStatus(2) == 0.0
        assert slave.getReal(refs) == [1e300] * len(refs)
        # derivatives that are not finite there are not handed out
        derivative_refs = [u.variable.valueReference for u in model.md.derivatives]
        try:
            values = slave.getReal(derivative_refs)
        except FMICallException:
            assert any("at this state and time" in text for _, text in log.messages), log.messages
        else:
            assert all(math.isfinite(v) for v in values), "fmi2OK with a non-finite derivative"
        refused = True
    else:
        assert all(math.isfinite(v) for v in slave.getReal(refs)), "fmi2OK with a non-finite state"
        refused = False
    slave.terminate()
    slave.freeInstance()
    return refused


def check_c_library(model, program):
    rows = model.reference.rows
    dt = model.reference.info["internal_step"]
    substeps = round(model.reference.info["interval"] / dt)
    steps = (len(rows) - 1) * substeps
    first, last = rows[0], rows[-1]
    stdin = " ".join(repr(float(first[n])) for n in model.states) + "\n"
    stdin += " ".join(repr(float(first[n])) for n in model.inputs) + "\n"
    stdin += f"{dt!r} {steps}\n"
    run = subprocess.run([program], input=stdin, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"{model.name}: the C program failed its checks:\n{run.stderr}"
    final = [float(line) for line in run.stdout.split()]
    assert len(final) == len(model.states)
    worst = 0.0
    for name, value in zip(model.states, final):
        scale = max(np.max(np.abs(rows[name])), 1.0)
        error = abs(value - float(last[name])) / scale
        worst = max(worst, error)
        assert error <= TOLERANCE_C, f"{model.name}: C run's {name} = {value} vs reference {last[name]}"
    print(f"{model.name}: C library checks passed, its RK4 run ends within {worst:.1e} of the reference")


def check_cli_run(model, path):
    """The `run` CSV of the model's command line (`name[unit]` headers) against the
    reference, row by row."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [column.split("[")[0] for column in rows[0]]
    values = np.array([[float(v) for v in row] for row in rows[1:]])
    reference = model.reference.rows
    assert len(values) == len(reference), f"{path}: {len(values)} rows, the reference has {len(reference)}"
    worst = 0.0
    for name in model.states + model.outputs:
        column = values[:, names.index(name)]
        scale = np.max(np.abs(reference[name]))
        error = np.max(np.abs(column - reference[name]))
        assert error <= TOLERANCE_CS * scale + ABSOLUTE, f"{model.name} command line: {name} off by {error:.3e}"
        worst = max(worst, error / max(scale, ABSOLUTE))
    print(f"{model.name}: its command line's run matches the reference within {worst:.1e}")


def main(reference_dir, cases):
    overflow_refused = 0
    for case in cases:
        fmu, program, *cli_run = case.split(":")
        name = os.path.basename(fmu)[: -len(".fmu")]
        model = Model(fmu, Reference(reference_dir, name))
        check_description(model)
        compare(model, simulate(model, "ModelExchange"), TOLERANCE_ME, "ME/CVode")
        compare(model, simulate(model, "CoSimulation"), TOLERANCE_CS, "CS/RK4")
        unzipped = extract(fmu)
        try:
            check_directional_derivatives(model, unzipped)
            overflow_refused += check_co_simulation(model, unzipped)
        finally:
            shutil.rmtree(unzipped, ignore_errors=True)
        check_c_library(model, program)
        for path in cli_run:
            check_cli_run(model, path)
    assert overflow_refused > 0, "no model's overflowing step was refused: the check checks nothing"
    print(f"FMU and C library checks passed for {len(cases)} models "
          f"(an overflowing step refused by {overflow_refused})")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: test_fmu.py REFERENCE_DIR FMU:C_PROGRAM [FMU:C_PROGRAM ...]")
    main(sys.argv[1], sys.argv[2:])
