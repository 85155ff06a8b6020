"""Every exported model's source-code FMU (`fmu-package --source`), compiled by FMPy
(`fmpy compile`: CMake with the machine's C compiler and FMPy's FMI 2.0 headers),
against the binary FMU of the same model and the native reference runs.

Run by check-fmu.sh as
    python test_source_fmu.py REFERENCE_DIR SOURCE_FMU:BINARY_FMU ...
after test_fmu.py has checked the binary FMUs. For each model:

1. The source FMU lists its sources under SourceFiles of both interfaces, takes its
   memory from the importer, and compiled, FMPy validates it; its variables and model
   structure are the binary FMU's.
2. Model Exchange (CVode) and Co-Simulation (RK4 at the step chosen from the stiffest
   mode) match the reference as the binary's do, and the binary FMU's runs to
   AGREEMENT_ME / AGREEMENT_CS (the two differ only in the math library).
3. Co-Simulation's stiffest mode, estimated by power iteration, is within 0.2 % of the
   eigenvalues' and gives the reference's substeps; directional derivatives equal the
   binary FMU's at the reference's final state.
4. A parameter outside its range, an unknown value reference, setting an output and a
   wrong GUID return fmi2Error with a logged reason.
"""

import math
import os
import shutil
import subprocess
import sys
import zipfile
from xml.etree import ElementTree
from ctypes import c_double

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave, defaultCallbacks

from test_fmu import (ABSOLUTE, TOLERANCE_CS, TOLERANCE_ME, Log, Model, Reference, compare,
                      expect_error, simulate, start_values)

# Source against binary FMU, as a fraction of each signal's largest magnitude. The C calls
# the platform's <math.h>, the binary FMU's Rust the libm crate (the FMU crates build
# `vehicle` without std), whose sin, cos, atan2, tanh may differ in the last bit: CVode's
# step choices then differ within its tolerance (rtol 1e-9); RK4 takes the same steps.
AGREEMENT_ME = 1e-7
AGREEMENT_CS = 1e-12


def variables(md):
    return [(v.name, v.valueReference, v.causality, v.variability, v.unit, v.start) for v in md.modelVariables]


def structure(md):
    return [(u.variable.name, [d.name for d in (u.dependencies or [])]) for u in md.derivatives + md.outputs]


def check_sources(source_fmu, binary):
    md = read_model_description(source_fmu)
    with zipfile.ZipFile(source_fmu) as archive:
        root = ElementTree.fromstring(archive.read("modelDescription.xml"))
        names = archive.namelist()
    for interface in ("ModelExchange", "CoSimulation"):
        element = root.find(interface)
        files = [f.get("name") for f in element.findall("SourceFiles/File")]
        assert files, f"{md.modelName}: no SourceFiles in {interface}"
        assert all(f"sources/{f}" in names for f in files), (files, names)
        assert element.get("canNotUseMemoryManagementFunctions") == "false", md.modelName
    assert not any(n.startswith("binaries/") for n in names), f"{md.modelName}: the source FMU has a binary"
    assert md.guid == binary.md.guid, "the source and the binary FMU are different models"
    assert variables(md) == variables(binary.md), f"{md.modelName}: variables differ from the binary FMU's"
    assert structure(md) == structure(binary.md), f"{md.modelName}: model structure differs"
    print(f"{md.modelName}: source FMU lists {', '.join(files)}")


def compile_fmu(source_fmu, out_dir):
    compiled = os.path.join(out_dir, os.path.basename(source_fmu).replace(".source.fmu", ".compiled.fmu"))
    shutil.copyfile(source_fmu, compiled)
    fmpy = os.path.join(os.path.dirname(sys.executable), "fmpy")
    env = dict(os.environ, PATH=os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"])
    run = subprocess.run([fmpy, "compile", compiled], capture_output=True, text=True, env=env)
    assert run.returncode == 0, f"fmpy compile {compiled} failed:\n{run.stdout}\n{run.stderr}"
    return compiled


def importer_log():
    """A log whose callbacks also hand out memory (the source FMU allocates through
    them; the binary FMU uses Rust's allocator)."""
    log = Log()
    log.callbacks.allocateMemory = defaultCallbacks.allocateMemory
    log.callbacks.freeMemory = defaultCallbacks.freeMemory
    return log


def directional_derivatives(model, unzipped, state):
    log = importer_log()
    fmu = FMU2Model(guid=model.md.guid, unzipDirectory=unzipped,
                    modelIdentifier=model.md.modelExchange.modelIdentifier, instanceName="dd")
    fmu.instantiate(callbacks=log.callbacks)
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([model.ref(n) for n in model.inputs], [state[n] for n in model.inputs])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    nx = len(model.states)
    fmu.setContinuousStates((c_double * nx)(*[state[n] for n in model.states]), nx)
    unknowns = [u.variable.valueReference for u in model.md.derivatives] + [model.ref(n) for n in model.outputs]
    columns = [np.array(fmu.getDirectionalDerivative(unknowns, [model.ref(n)], [1.0]))
               for n in model.states + model.inputs]
    return fmu, log, np.array(columns)


def check_internal_step(model, unzipped):
    """The stiffest mode the C estimates at the reference's start, against the binary's
    eigenvalues (the reference records them), and the substeps that follow."""
    log = importer_log()
    slave = FMU2Slave(guid=model.md.guid, unzipDirectory=unzipped,
                      modelIdentifier=model.md.coSimulation.modelIdentifier, instanceName="step")
    slave.instantiate(callbacks=log.callbacks, loggingOn=True)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    starts = start_values(model)
    first = model.reference.rows[0]
    slave.setReal([model.ref(n) for n in starts], list(starts.values()))
    slave.setReal([model.ref(n) for n in model.inputs], [float(first[n]) for n in model.inputs])
    slave.exitInitializationMode()
    chosen = [text for _, text in log.messages if "Co-Simulation steps with RK4 at" in text]
    assert chosen, log.messages
    step = float(chosen[0].split("RK4 at ")[1].split(" s")[0])
    mode = float(chosen[0].split("stiffest mode ")[1].split(" ")[0])
    exact = model.reference.info["stiffest_mode"]
    assert abs(mode - exact) <= 2e-3 * exact, f"{model.name}: stiffest mode {mode} estimated, {exact} exact"
    interval = model.reference.info["interval"]
    assert abs(interval / math.ceil(interval / step - 1e-9) - model.reference.info["internal_step"]) < 1e-15
    slave.terminate()
    slave.freeInstance()
    print(f"{model.name}: source FMU's stiffest mode {mode:.6g} 1/s (eigenvalues: {exact:.6g}), "
          f"the same substeps")


def check_hostile(model, fmu, log):
    real_params = [v for v in model.params if v.type == "Real" and v.min is not None]
    if real_params:
        v = real_params[0]
        below = float(v.min) - abs(float(v.min)) - 1.0
        expect_error(log, fmu.setReal, [v.valueReference], [below], fragment=f"`{v.name}`")
        assert fmu.getReal([v.valueReference])[0] == float(v.start), "a refused value changed the parameter"
    expect_error(log, fmu.getReal, [10_000], fragment="unknown value reference 10000")
    expect_error(log, fmu.setReal, [model.ref(model.outputs[0])], [1.0], fragment="calculated")
    for v in model.params:
        if v.type == "Enumeration":
            expect_error(log, fmu.setInteger, [v.valueReference], [len(v.declaredType.items)], fragment=v.name)
    log = importer_log()
    wrong = FMU2Model(guid="{not-this-fmu}", unzipDirectory=fmu.unzipDirectory,
                      modelIdentifier=model.md.modelExchange.modelIdentifier, instanceName="wrong")
    try:
        wrong.instantiate(callbacks=log.callbacks)
    except Exception:
        pass
    else:
        raise AssertionError("instantiation with a wrong GUID succeeded")
    assert any("GUID" in text for _, text in log.messages), log.messages


def main(reference_dir, cases):
    for case in cases:
        source_fmu, binary_fmu = case.split(":")
        name = os.path.basename(binary_fmu)[: -len(".fmu")]
        reference = Reference(reference_dir, name)
        binary = Model(binary_fmu, reference)
        check_sources(source_fmu, binary)
        compiled = Model(compile_fmu(source_fmu, os.path.dirname(source_fmu)), reference)
        for fmi_type, tolerance, agreement in [("ModelExchange", TOLERANCE_ME, AGREEMENT_ME),
                                               ("CoSimulation", TOLERANCE_CS, AGREEMENT_CS)]:
            result = simulate(compiled, fmi_type)
            compare(compiled, result, tolerance, f"source FMU {fmi_type}")
            theirs = simulate(binary, fmi_type)
            worst = 0.0
            for signal in compiled.states + compiled.outputs:
                scale = max(np.max(np.abs(theirs[signal])), ABSOLUTE)
                error = np.max(np.abs(result[signal] - theirs[signal])) / scale
                worst = max(worst, error)
                assert error <= agreement, (
                    f"{name} {fmi_type}: {signal} of the source FMU differs from the binary FMU's by "
                    f"{error:.3e} of its range")
            print(f"{name}: source FMU's {fmi_type} run within {worst:.1e} of the binary FMU's")
        last = reference.rows[-1]
        state = {n: float(last[n]) for n in compiled.states + compiled.inputs}
        unzipped = [extract(compiled.fmu), extract(binary_fmu)]
        try:
            check_internal_step(compiled, unzipped[0])
            fmu, log, ours = directional_derivatives(compiled, unzipped[0], state)
            check_hostile(compiled, fmu, log)
            fmu.terminate()
            fmu.freeInstance()
            other, _, theirs = directional_derivatives(binary, unzipped[1], state)
            other.terminate()
            other.freeInstance()
            scale = max(1.0, np.max(np.abs(theirs)))
            assert np.max(np.abs(ours - theirs)) <= AGREEMENT_CS * scale, f"{name}: directional derivatives differ"
            print(f"{name}: source FMU's directional derivatives equal the binary's; hostile calls refused")
        finally:
            for directory in unzipped:
                shutil.rmtree(directory, ignore_errors=True)
    print(f"source-code FMU checks passed for {len(cases)} models")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: test_source_fmu.py REFERENCE_DIR SOURCE_FMU:BINARY_FMU ...")
    main(sys.argv[1], sys.argv[2:])
