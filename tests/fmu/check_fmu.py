"""Checks of flexlink FMUs in FMPy, driven by the cargo test `fmu` (tests/it/fmu.rs).

    check_fmu.py validate FMU...
        fmpy.validation.validate_fmu reports no problem for each FMU.
    check_fmu.py simulate FMU CSV START INPUTS STOP INTERVAL [ME_INTERVAL]
        Model Exchange (CVode) and Co-Simulation runs with the start values START and the
        constant inputs INPUTS (`name=value,...`) equal the CSV of `flexlink simulate` at its rows,
        every column of the CSV the FMU has, within 1e-6 of the column's largest magnitude.
        Co-Simulation communicates every INTERVAL, Model Exchange every ME_INTERVAL (default
        INTERVAL; a stiff mesh needs more, since FMPy lets CVode take 500 steps per interval).
    check_fmu.py instances FMU PARAM VALUE_A VALUE_B
        Two instances with different values of PARAM step side by side in one process, and each
        gives what a run of its own gives.
    check_fmu.py bad FMU SINGULAR
        Bad input gets fmi2Error with a message through the logger, never a crash: an unknown
        value reference, a zero and a negative step, a NaN input, and the singular mass matrix
        of the parameters SINGULAR (`name=value,...`).

Exits 1 with a message on the first failure.
"""

import sys

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

TOLERANCE = 1e-6


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def assignments(text):
    out = {}
    for entry in filter(None, (e.strip() for e in text.split(","))):
        name, value = entry.split("=")
        out[name.strip()] = float(value)
    return out


def read_csv(path):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    header = lines[0].strip().split(",")
    rows = np.array([[float(x) for x in line.strip().split(",")] for line in lines[1:]])
    return {name: rows[:, i] for i, name in enumerate(header)}


def validate(paths):
    for path in paths:
        problems = validate_fmu(path)
        if problems:
            fail(f"{path}: " + "; ".join(problems))
        print(f"{path}: valid")


def compare(label, result, reference, names):
    t = reference["t"]
    worst = (0.0, None)
    for name in names:
        got = np.interp(t, result["time"], result[name])
        want = reference[name]
        scale = max(np.max(np.abs(want)), 1e-300)
        err = np.max(np.abs(got - want)) / scale
        worst = max(worst, (err, name), key=lambda w: w[0])
        if not err <= TOLERANCE:
            fail(f"{label}: `{name}` differs from simulate by {err:.3e} of its largest magnitude")
    print(f"{label}: {len(names)} columns within {worst[0]:.2e} (worst `{worst[1]}`)")


def simulate(path, csv, start, inputs, stop, interval, me_interval=None):
    reference = read_csv(csv)
    md = read_model_description(path)
    known = {v.name for v in md.modelVariables}
    names = [n for n in reference if n != "t" and n in known]
    if len(names) < 5:
        fail(f"only {names} of the CSV's columns are FMU variables")
    start_values = {**assignments(start), **assignments(inputs)}
    runs = [
        ("model exchange (CVode)", dict(fmi_type="ModelExchange", solver="CVode",
                                        relative_tolerance=1e-12,
                                        output_interval=float(me_interval or interval))),
        ("co-simulation (Dopri5)", dict(fmi_type="CoSimulation",
                                        start_values={"cs.tolerance": 1e-11})),
        ("co-simulation (RK4)", dict(fmi_type="CoSimulation",
                                     start_values={"cs.integrator": 1, "cs.max_step": 1e-6})),
    ]
    for label, options in runs:
        values = {**start_values, **options.pop("start_values", {})}
        step = options.pop("output_interval", float(interval))
        result = simulate_fmu(path, start_time=0.0, stop_time=float(stop), output_interval=step,
                              start_values=values, output=names, **options)
        compare(label, result, reference, names)


def instantiate(path, kind, name):
    md = read_model_description(path)
    unzipped = extract(path)
    classes = {
        ("2.0", "me"): FMU2Model, ("2.0", "cs"): FMU2Slave,
        ("3.0", "me"): FMU3Model, ("3.0", "cs"): FMU3Slave,
    }
    identifier = (md.modelExchange if kind == "me" else md.coSimulation).modelIdentifier
    fmu = classes[(md.fmiVersion, kind)](guid=md.guid, unzipDirectory=unzipped,
                                         modelIdentifier=identifier, instanceName=name)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    return md, fmu, vrs


def instances(path, param, value_a, value_b):
    md, a, vrs = instantiate(path, "cs", "a")
    _, b, _ = instantiate(path, "cs", "b")
    two = md.fmiVersion == "2.0"
    outputs = [vrs[v.name] for v in md.modelVariables if v.causality == "output"]
    states = [vrs[v.name] for v in md.modelVariables
              if v.causality == "local" and v.initial == "exact"]

    def start(fmu, value):
        fmu.instantiate()
        if two:
            fmu.setupExperiment(startTime=0.0)
            fmu.setReal([vrs[param]], [value])
            fmu.setReal(states[:1], [0.1])
        else:
            fmu.setFloat64([vrs[param]], [value])
            fmu.setFloat64(states[:1], [0.1])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()

    def get(fmu):
        return np.array(fmu.getReal(outputs) if two else fmu.getFloat64(outputs))

    def step(fmu, t):
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)

    start(a, float(value_a))
    start(b, float(value_b))
    for k in range(200):
        step(a, k * 1e-3)
        step(b, k * 1e-3)
    side_by_side = (get(a), get(b))
    for fmu in (a, b):
        fmu.terminate()
        fmu.freeInstance()
    if np.allclose(side_by_side[0], side_by_side[1], rtol=1e-9, atol=0):
        fail(f"instances with `{param}` = {value_a} and {value_b} gave the same outputs")
    for value, together in zip((value_a, value_b), side_by_side):
        _, alone, _ = instantiate(path, "cs", "alone")
        start(alone, float(value))
        for k in range(200):
            step(alone, k * 1e-3)
        if not np.array_equal(get(alone), together):
            fail(f"the instance with `{param}` = {value} differs from a run of its own")
        alone.terminate()
        alone.freeInstance()
    print(f"two instances: `{param}` = {value_a} and {value_b} independent")


def bad(path, singular):
    md = read_model_description(path)
    two = md.fmiVersion == "2.0"
    messages = []

    def logger(env, name, status, category, message):
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    def expect_error(label, call, needle):
        count = len(messages)
        try:
            call()
        except Exception:  # fmpy raises on fmi2Error / fmi3Error
            new = messages[count:]
            if not any(needle in m for m in new):
                fail(f"{label}: the error logged {new}, nothing with `{needle}`")
            print(f"{label}: error, logged `{new[-1]}`")
            return
        fail(f"{label}: no error")

    _, fmu, vrs = instantiate(path, "cs", "bad")
    if two:
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.fmi2 import calloc, free
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        fmu.instantiate(callbacks=callbacks)
        fmu.setupExperiment(startTime=0.0)
        set_real, get_real = fmu.setReal, fmu.getReal
    else:
        fmu.instantiate(logMessage=lambda env, status, category, message: logger(
            env, None, status, category, message))
        set_real, get_real = fmu.setFloat64, fmu.getFloat64
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    expect_error("unknown value reference", lambda: get_real([99999]), "unknown value reference")
    expect_error("zero step", lambda: fmu.doStep(0.0, 0.0), "must be positive")
    expect_error("negative step", lambda: fmu.doStep(0.0, -1e-3), "must be positive")
    expect_error("NaN input", lambda: set_real([vrs[inputs[0]]], [float("nan")]), "finite")
    for name, value in assignments(singular).items():
        set_real([vrs[name]], [value])
    expect_error("singular mass matrix", lambda: fmu.doStep(0.0, 1e-3), "not positive definite")
    fmu.freeInstance()


def main(argv):
    command, args = argv[1], argv[2:]
    if command == "validate":
        validate(args)
    elif command == "simulate":
        simulate(*args)
    elif command == "instances":
        instances(*args)
    elif command == "bad":
        bad(*args)
    else:
        fail(f"unknown command `{command}`")


if __name__ == "__main__":
    main(sys.argv)
