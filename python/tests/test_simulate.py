"""Simulation against `flexlink simulate --json` and the CSV, and SciPy's integrators over
`Model.rhs` against `Model.simulate`."""

import math

import numpy as np
import pytest

import flexlink
from conftest import BEAM_PARAMS, ROOT


def read_csv(path):
    lines = [l for l in path.read_text().splitlines() if not l.startswith("#")]
    names = lines[0].split(",")
    rows = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    return names, rows


@pytest.mark.parametrize("scenario", ["default", "two_link_slew"])
def test_simulate_equals_the_cli(cli, tmp_path, scenario):
    path = ROOT / "scenarios" / f"{scenario}.toml"
    summary = cli.json("simulate", str(path), "--out", str(tmp_path), "--json")
    names, rows = read_csv(tmp_path / f"{scenario}.csv")
    model_file = {"default": "beam_particle", "two_link_slew": "two_link_flexible"}[scenario]
    model = flexlink.load(ROOT / "model" / f"{model_file}.flex")
    sim = model.simulate(path)
    assert list(sim.columns) == names
    np.testing.assert_allclose(sim.rows, rows, rtol=1e-12, atol=1e-12)
    for key in ["t_final", "steps", "rejected", "evaluations", "rows", "energy_final", "input_work"]:
        assert sim.summary[key] == pytest.approx(summary[key], rel=1e-12, abs=1e-12), key
    for c in model.coordinates:
        assert sim.summary["q"][c] == pytest.approx(summary["q"][c], rel=1e-12, abs=1e-12)
    assert sim.q.shape == (len(sim.t), len(model.coordinates))
    np.testing.assert_array_equal(sim.q[:, 0], sim.columns[model.coordinates[0]])
    np.testing.assert_array_equal(sim.qd[:, -1], sim.columns[model.coordinates[-1] + "_dot"])


def test_simulate_runs_radau_as_the_cli_does(cli, tmp_path):
    # The default slew's first second on `method = "radau"`, from a dict and from the same
    # scenario as a file on the command line.
    model = flexlink.load(ROOT / "model" / "beam_particle.flex")
    scenario = dict(
        model=str(ROOT / "model" / "beam_particle.flex"),
        t_end=1.0,
        output_interval=0.01,
        params=BEAM_PARAMS,
        initial=dict(q1=-0.031, q2=-0.041, u=0.2),
        inputs=dict(
            tau="0.8*(0.8 - theta) - 0.6*theta_dot + (rho_a*l^2/2 + m*u)*g*cos(theta)",
            f="-3.0*(u - 0.6) - 0.5*u_dot + m*g*sin(theta)",
        ),
        integrator=dict(method="radau", rtol=1e-8, atol=1e-8),
    )
    path = tmp_path / "radau.toml"
    path.write_text(flexlink.scenario_toml(scenario))
    summary = cli.json("simulate", str(path), "--out", str(tmp_path), "--json")
    _, rows = read_csv(tmp_path / "radau.csv")
    sim = model.simulate(scenario)
    np.testing.assert_allclose(sim.rows, rows, rtol=1e-12, atol=1e-12)
    for key in ["steps", "rejected", "evaluations", "newton_iterations", "jacobians", "factorizations"]:
        assert sim.summary[key] == summary[key], key
    assert sim.summary["newton_iterations"] > 0 and sim.summary["factorizations"] > 0
    # And it integrates the same slew as a tight explicit run (radau's accuracy is tested in
    # tests/it/simulate/radau.rs; here 1.9e-8 relative with the quintic Hermite output, 1.05e-7
    # with the stage-order collocation polynomial it replaced, whose error inside a step is the
    # embedded estimate's, held to 0.1 rtol^(2/3) = 46 rtol).
    tight = model.simulate(dict(scenario, integrator=dict(method="dopri5", rtol=1e-12, atol=1e-14)))
    scale = np.abs(tight.q).max(axis=0)
    assert (np.abs(sim.q - tight.q) / scale).max() < 1e-6


def test_a_dict_scenario_equals_its_file(beam):
    tomllib = pytest.importorskip("tomllib")

    text = (ROOT / "scenarios" / "default.toml").read_text()
    table = tomllib.loads(text)
    table.pop("model")
    from_dict = beam.simulate(table)
    from_file = beam.simulate(ROOT / "scenarios" / "default.toml")
    assert np.array_equal(from_dict.rows, from_file.rows)
    assert beam.simulate().rows.shape == from_file.rows.shape


def test_to_pandas(beam):
    pd = pytest.importorskip("pandas")
    sim = beam.simulate(dict(t_end=0.1, params=BEAM_PARAMS, initial=dict(u=0.5)))
    frame = sim.to_pandas()
    assert isinstance(frame, pd.DataFrame)
    assert list(frame.columns) == list(sim.columns)
    assert np.array_equal(frame["theta"].to_numpy(), sim.columns["theta"])


def slew_law(t, q, qd):
    """The default scenario's input laws, in Python."""
    p = BEAM_PARAMS
    theta, u = q[3], q[2]
    tau = 0.8 * (0.8 - theta) - 0.6 * qd[3] + (p["rho_a"] * p["l"] ** 2 / 2 + p["m"] * u) * p["g"] * math.cos(theta)
    f = -3.0 * (u - 0.6) - 0.5 * qd[2] + p["m"] * p["g"] * math.sin(theta)
    return np.array([tau, f])


@pytest.mark.parametrize("method", ["RK45", "Radau"])
def test_solve_ivp_over_rhs_equals_simulate(method):
    integrate = pytest.importorskip("scipy.integrate")
    beam = flexlink.load(ROOT / "model" / "beam_particle.flex")
    scenario = dict(
        t_end=1.0,
        output_interval=0.05,
        params=BEAM_PARAMS,
        initial=dict(q1=-0.031, q2=-0.041, u=0.2),
        inputs=dict(
            tau="0.8*(0.8 - theta) - 0.6*theta_dot + (rho_a*l^2/2 + m*u)*g*cos(theta)",
            f="-3.0*(u - 0.6) - 0.5*u_dot + m*g*sin(theta)",
        ),
        integrator=dict(method="dopri5", rtol=1e-12, atol=1e-14),
    )
    sim = beam.simulate(scenario)
    y0 = np.concatenate((sim.q[0], sim.qd[0]))
    f = beam.rhs(BEAM_PARAMS, inputs=slew_law)
    tol = dict(rtol=1e-11, atol=1e-13) if method == "RK45" else dict(rtol=1e-10, atol=1e-12)
    sol = integrate.solve_ivp(f, (0.0, 1.0), y0, method=method, t_eval=sim.t, **tol)
    assert sol.success
    np.testing.assert_allclose(sol.y[:4].T, sim.q, rtol=0, atol=1e-7)
    np.testing.assert_allclose(sol.y[4:].T, sim.qd, rtol=0, atol=1e-7)


def test_rhs_with_fixed_inputs(beam):
    f = beam.rhs(BEAM_PARAMS, inputs=dict(tau=1.0, f=0.0))
    y = np.array([0.01, 0.02, 0.5, 0.3, 0.1, -0.2, 0.3, 1.0])
    dy = f(0.0, y)
    assert np.array_equal(dy[:4], y[4:])
    assert np.array_equal(dy[4:], beam.accelerations(BEAM_PARAMS, y[:4], y[4:], [1.0, 0.0]))
