"""Errors: model files that do not derive, runs that stop early."""

import re
import subprocess
import sys

import numpy as np
import pytest

import flexlink
from conftest import BEAM_PARAMS, ROOT

FAIL = sorted((ROOT / "model" / "fail").glob("*.flex"))


@pytest.mark.parametrize("path", FAIL, ids=[p.stem for p in FAIL])
def test_model_errors_carry_the_cli_rendering_and_their_location(cli, path):
    rel = str(path.relative_to(ROOT))
    done = cli("derive", rel, check=False)
    rendered = done.stderr.strip()
    if done.returncode == 0:
        # It derives with warnings (a coordinate without inertia), which no run can integrate:
        # loading refuses it with the warnings as errors, as `flexlink simulate` does.
        assert ": warning: " in rendered
        rendered = rendered.replace(": warning: ", ": error: ")
        rendered = re.sub(r"found (\d+) warning", r"found \1 error", rendered)
    with pytest.raises(flexlink.ModelError) as e:
        flexlink.load(rel)
    err = e.value
    assert isinstance(err, ValueError)
    assert str(err) == rendered
    assert err.path == rel
    first = rendered.splitlines()[0]
    assert first.startswith(f"{rel}:{err.line}:{err.column}: ")
    assert first.endswith(err.message)


def test_loads_names_the_string(cli):
    with pytest.raises(flexlink.ModelError) as e:
        flexlink.loads("model broken\nparam a;\n")
    # Reported at the last token of the item the `;` ends, `broken` on line 1.
    assert e.value.path == "<string>" and (e.value.line, e.value.column) == (1, 7)
    assert e.value.message == "expected `;` at the end of this item"
    assert str(e.value).startswith("<string>:1:7: error: expected `;`")


def test_a_failed_run_keeps_its_rows(beam):
    scenario = dict(
        t_end=5.0,
        output_interval=0.01,
        params=dict(rho_a=0.5, ei=20.0, l=1.0, m=0.1, g=9.81),
        initial=dict(u=0.5, q1=0.05),
        # 0.01 s is past RK4's stability limit for the beam's second mode (2.83 / 438 rad/s).
        integrator=dict(method="rk4", step=0.01),
    )
    with pytest.raises(flexlink.SimulationError) as e:
        beam.simulate(scenario)
    err = e.value
    assert isinstance(err, RuntimeError)
    assert "simulation stopped" in str(err)
    partial = err.partial
    assert len(partial.t) >= 3 and partial.t[-1] < 5.0
    assert partial.q.shape == (len(partial.t), 4)
    assert partial.summary["error"] is not None


def test_scenario_errors_name_the_key(beam):
    with pytest.raises(ValueError, match="unknown key `t_stop`"):
        beam.simulate(dict(t_stop=1.0, params=dict(rho_a=0.5, ei=20.0, l=1.0, m=0.1, g=9.81)))
    with pytest.raises(ValueError, match="`g`"):
        beam.simulate(dict(t_end=1.0, params=dict(rho_a=0.5, ei=20.0, l=1.0, m=0.1)))


# A panic inside the library: provoked through `Model._arm_panic`, which only a build with the
# `test-hooks` feature has (`.ci/run` builds the package with it).
TEST_HOOKS = hasattr(flexlink.Model, "_arm_panic")
needs_hooks = pytest.mark.skipif(
    not TEST_HOOKS,
    reason="built without the `test-hooks` feature: "
    "pip install ./python --config-settings=maturin.build-args='--features test-hooks'",
)

PANIC_SCRIPT = """
import sys
import numpy as np
import flexlink

p = dict(rho_a=0.5, ei=20.0, l=1.0, m=0.1, g=9.81)
state = np.array([0.01, 0.02, 0.5, 0.3])
qd, u = np.zeros(4), np.zeros(2)


def raised(call):
    try:
        call()
    except RuntimeError as e:
        return f"{type(e).__name__}: {e}"
    except BaseException as e:  # a PanicException (not an Exception) would land here
        return f"escaped {type(e).__name__}: {e}"
    return "no error"


def armed():
    arm = flexlink.load(sys.argv[1])
    arm._arm_panic(0.25)
    return arm


# One state, on the calling thread.
print(raised(lambda: armed().accelerations(p, np.r_[0.25, state[1:]], qd, u)))
# A batch split over threads: the trigger in states past the first shares, which the other
# thread takes as often as the calling one.
q = np.tile(state, (20_000, 1))
q[[9_000, 19_000], 0] = 0.25
print(raised(lambda: armed().accelerations(p, q, np.zeros_like(q), u)))
print(raised(lambda: armed().simulate()))
# The process goes on, and another model still runs.
other = flexlink.load(sys.argv[1])
print("after:", other.accelerations(p, state, qd, u)[0] == other.accelerations(p, state, qd, u)[0])
"""


@needs_hooks
def test_a_panic_inside_the_library_is_a_runtime_error(tmp_path):
    # In a child process, so that an abort would show as its exit status, not end pytest.
    script = tmp_path / "panic.py"
    script.write_text(PANIC_SCRIPT)
    done = subprocess.run(
        [sys.executable, str(script), str(ROOT / "model" / "beam_particle.flex")],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, f"the interpreter did not survive (status {done.returncode}):\n{done.stderr}"
    lines = done.stdout.splitlines()
    hook = "internal error in flexlink: test hook:"
    assert lines[0] == f"RuntimeError: {hook} a state with the first coordinate 0.25", lines
    assert lines[1] == f"RuntimeError: {hook} a state with the first coordinate 0.25", lines
    assert lines[2] == f"RuntimeError: {hook} simulate", lines
    assert lines[3] == "after: True", lines


@needs_hooks
def test_a_model_that_panicked_refuses_further_calls_clearly(beam):
    arm = flexlink.load(beam.path, evaluator=beam.requested_evaluator)
    arm._arm_panic(0.25)
    state, zeros = np.array([0.25, 0.02, 0.5, 0.3]), np.zeros(4)
    with pytest.raises(RuntimeError, match="internal error in flexlink: test hook"):
        arm.accelerations(BEAM_PARAMS, state, zeros, [0.0, 0.0])
    # The panic unwound through the model's lock: it is not trusted again.
    with pytest.raises(RuntimeError, match="poisoned"):
        arm.accelerations(BEAM_PARAMS, np.r_[0.0, state[1:]], zeros, [0.0, 0.0])
