"""Loading, names, evaluation and accelerations, against `flexlink eval --json`."""

import pickle

import numpy as np
import pytest

import flexlink
from conftest import BEAM_PARAMS, ROOT, assignments

Q = dict(q1=0.01, q2=0.02, u=0.5, theta=0.3)
QD = dict(q1=0.1, q2=-0.2, u=0.3, theta=1.0)
U = dict(tau=1.0, f=0.5)


def test_names_and_units(beam):
    assert beam.name == "beam_particle"
    assert beam.coordinates == ["q1", "q2", "u", "theta"]
    assert beam.inputs == ["tau", "f"]
    assert beam.parameters == ["rho_a", "ei", "l", "m", "g"]
    assert beam.outputs == ["tip_deflection", "particle_deflection"]
    assert beam.units["rho_a"] == "kg/m"
    assert beam.units["theta"] == "rad"
    assert beam.units["tau"] == "N m"


def test_evaluator_reports_what_runs():
    text = (ROOT / "model" / "beam_particle.flex").read_text()
    assert flexlink.loads(text).evaluator == "compiled"
    assert flexlink.loads(text, evaluator="interpreter").evaluator == "interpreter"
    # A model text not built into the package is compiled at run time.
    edited = flexlink.loads(text + "\n// edited\n")
    assert edited.evaluator == "jit" and edited.fallback is None
    # A mesh: its element programs compiled at run time, nothing to note.
    mesh = flexlink.loads((ROOT / "model" / "beam_particle_8.flex").read_text() + "\n// edited\n")
    assert mesh.evaluator == "jit" and mesh.fallback is None
    with pytest.raises(ValueError, match="unknown evaluator `fast`"):
        flexlink.loads(text, evaluator="fast")


@pytest.mark.parametrize("model", ["beam_particle", "two_link_flexible"])
def test_eval_equals_the_cli(cli, model):
    path = ROOT / "model" / f"{model}.flex"
    for evaluator in ["jit", "interpreter"]:
        m = flexlink.load(path, evaluator=evaluator)
        rng = np.random.default_rng(7)
        params = {p: float(v) for p, v in zip(m.parameters, rng.uniform(0.5, 2.0, len(m.parameters)))}
        q = {c: float(v) for c, v in zip(m.coordinates, rng.uniform(-0.3, 0.3, len(m.coordinates)))}
        if "u" in q:
            q["u"] = 0.5
        qd = {c: float(v) for c, v in zip(m.coordinates, rng.uniform(-1, 1, len(m.coordinates)))}
        u = {i: float(v) for i, v in zip(m.inputs, rng.uniform(-1, 1, len(m.inputs)))}
        want = cli.json(
            "eval", str(path.relative_to(ROOT)), "--param", assignments(params), "--q", assignments(q),
            "--qd", assignments(qd), "--input", assignments(u), "--json",
        )
        got = m.eval(params, q, qd, u)
        for key in ["mass_matrix", "stiffness", "rhs", "qdd"]:
            np.testing.assert_allclose(got[key], np.array(want[key]), rtol=1e-12, atol=1e-12, err_msg=key)
        assert got["kinetic"] == pytest.approx(want["kinetic_energy"], rel=1e-12, abs=1e-12)
        assert got["potential"] == pytest.approx(want["potential_energy"], rel=1e-12, abs=1e-12)
        assert set(got["outputs"]) == set(m.outputs)


def test_dicts_and_arrays_in_declaration_order(beam):
    by_name = beam.eval(BEAM_PARAMS, Q, QD, U)
    by_order = beam.eval(list(BEAM_PARAMS.values()), np.array(list(Q.values())), list(QD.values()), list(U.values()))
    for key in ["mass_matrix", "stiffness", "rhs", "qdd"]:
        assert np.array_equal(by_name[key], by_order[key])
    assert by_name["outputs"]["tip_deflection"] == by_order["outputs"]["tip_deflection"]
    # eval's qdd is accelerations' result.
    assert np.array_equal(by_name["qdd"], beam.accelerations(BEAM_PARAMS, list(Q.values()), list(QD.values()), U))
    assert by_name["qdd"].dtype == np.float64


def test_missing_and_unknown_names_are_value_errors(beam):
    with pytest.raises(ValueError, match="missing parameter `g`"):
        beam.eval({k: v for k, v in BEAM_PARAMS.items() if k != "g"}, Q, QD, U)
    with pytest.raises(ValueError, match="unknown coordinate `phi`"):
        beam.eval(BEAM_PARAMS, dict(Q, phi=1.0), QD, U)
    with pytest.raises(ValueError, match="unknown input `torque`"):
        beam.accelerations(BEAM_PARAMS, Q, QD, dict(torque=1.0, f=0.0))
    with pytest.raises(ValueError, match="missing inputs"):
        beam.accelerations(BEAM_PARAMS, list(Q.values()), list(QD.values()))
    with pytest.raises(ValueError, match=r"shape \(4,\) or \(batch, 4\)"):
        beam.accelerations(BEAM_PARAMS, np.zeros(3), np.zeros(3), U)
    with pytest.raises(ValueError, match="expected 5 parameter value"):
        beam.accelerations([1.0, 2.0], np.zeros(4), np.zeros(4), U)
    with pytest.raises(ValueError, match="must be finite"):
        beam.accelerations(dict(BEAM_PARAMS, ei=float("nan")), np.zeros(4), np.zeros(4), U)


def random_states(count, seed=3):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-0.2, 0.2, (count, 4))
    q[:, 2] = rng.uniform(0.1, 0.9, count)
    qd = rng.uniform(-1.0, 1.0, (count, 4))
    u = rng.uniform(-1.0, 1.0, (count, 2))
    return q, qd, u


@pytest.mark.parametrize("count", [1, 100, 10_000])
def test_a_batch_is_bit_for_bit_a_loop_of_single_calls(beam, count):
    q, qd, u = random_states(count)
    batch = beam.accelerations(BEAM_PARAMS, q, qd, u)
    assert batch.shape == (count, 4)
    loop = np.array([beam.accelerations(BEAM_PARAMS, q[k], qd[k], u[k]) for k in range(count)])
    assert np.array_equal(batch, loop)
    # One set of inputs for every state.
    shared = beam.accelerations(BEAM_PARAMS, q, qd, U)
    loop = np.array([beam.accelerations(BEAM_PARAMS, q[k], qd[k], U) for k in range(count)])
    assert np.array_equal(shared, loop)


def test_a_failing_state_of_a_batch_is_named(beam):
    q, qd, u = random_states(5000)
    params = dict(BEAM_PARAMS, rho_a=-0.5, m=-0.1)
    with pytest.raises(ValueError, match="state 0: .*not positive definite"):
        beam.accelerations(params, q, qd, u)


def test_a_split_batch_names_its_first_failing_state(beam):
    # 10^4 states are split over threads in shares of 1024; the later bad state may well be
    # computed first, on the other thread.
    q, qd, u = random_states(10_000)
    q[7_500, 1] = np.nan
    qd[3_100, 2] = np.inf
    with pytest.raises(ValueError, match=r"state 3100: .*non-finite state.*u_dot = inf"):
        beam.accelerations(BEAM_PARAMS, q, qd, u)
    single = r"^non-finite state at t = 0: .*u_dot = inf"
    with pytest.raises(ValueError, match=single):
        beam.accelerations(BEAM_PARAMS, q[3_100], qd[3_100], u[3_100])


def test_models_pickle_by_their_source_text(beam):
    copy = pickle.loads(pickle.dumps(beam))
    assert copy.name == beam.name and copy.evaluator == beam.evaluator and copy.path == beam.path
    q, qd, u = random_states(10)
    assert np.array_equal(copy.accelerations(BEAM_PARAMS, q, qd, u), beam.accelerations(BEAM_PARAMS, q, qd, u))
