"""Errors: model files that do not derive, runs that stop early."""

import re

import pytest

import flexlink
from conftest import ROOT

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
