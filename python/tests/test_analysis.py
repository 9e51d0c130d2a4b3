"""Linearization, python-control, eigen and generate, against the command line."""

import numpy as np
import pytest

import flexlink
from conftest import BEAM_PARAMS, ROOT, assignments

PATH = "model/beam_particle.flex"


def sorted_complex(values):
    return np.array(sorted(np.asarray(values, dtype=complex), key=lambda c: (round(c.imag, 6), c.real)))


def assert_same_roots(got, want, a):
    """Each root of `want` matched by one of `got`: simple roots to 1e-9 relative; a root at
    zero of multiplicity two (the hub's rigid-body mode, a Jordan block) moves by up to
    sqrt(eps |A|) between eigensolvers, its conditioning."""
    got, want = list(np.asarray(got, dtype=complex)), np.asarray(want, dtype=complex)
    assert len(got) == len(want)
    defective = np.sqrt(np.finfo(float).eps * np.linalg.norm(a, 2))
    for w in want:
        k = int(np.argmin([abs(g - w) for g in got]))
        tol = defective if abs(w) < defective else 1e-9 * abs(w)
        assert abs(got[k] - w) <= tol, (got[k], w, tol)
        got.pop(k)


def test_linearize_equals_the_cli(cli, beam):
    q, qd, u = dict(q1=0.01, u=0.5, theta=0.2), dict(theta=0.3), dict(tau=0.1)
    want = cli.json(
        "linearize", PATH, "--param", assignments(BEAM_PARAMS), "--q", assignments(q), "--qd", assignments(qd),
        "--input", assignments(u), "--freeze", "u", "--outputs", "tip_deflection,theta", "--exact", "--json",
    )
    lin = beam.linearize(BEAM_PARAMS, q=q, qd=qd, inputs=u, freeze=["u"], outputs=["tip_deflection", "theta"])
    for key in "abcd":
        np.testing.assert_allclose(getattr(lin, key), np.array(want[key]), rtol=1e-12, atol=1e-12, err_msg=key)
    assert lin.state == want["state"] and lin.inputs == want["inputs"] and lin.outputs == want["outputs"]
    assert lin.equilibrium_residual == pytest.approx(want["equilibrium_residual"], rel=1e-12, abs=1e-12)
    want_poles = np.array([complex(p["re"], p["im"]) for p in want["poles"]])
    np.testing.assert_allclose(lin.poles, want_poles, rtol=1e-12, atol=1e-12)


def test_to_control_poles_and_zeros_equal_linearize_and_bode(cli, beam):
    control = pytest.importorskip("control")
    q = dict(u=0.5)
    lin = beam.linearize(BEAM_PARAMS, q=q, freeze=["u"], outputs=["tip_deflection"])
    sys = lin.to_control()
    assert isinstance(sys, control.StateSpace)
    want = cli.json(
        "linearize", PATH, "--param", assignments(BEAM_PARAMS), "--q", assignments(q), "--freeze", "u",
        "--outputs", "tip_deflection", "--json",
    )
    want_poles = [complex(p["re"], p["im"]) for p in want["poles"]]
    assert_same_roots(sys.poles(), want_poles, lin.a)
    bode = cli.json(
        "bode", PATH, "--param", assignments(BEAM_PARAMS), "--q", assignments(q), "--freeze", "u",
        "--from-input", "tau", "--to-output", "tip_deflection", "--from", "0.1", "--to", "100", "--json",
    )
    channel = control.ss(sys.A, sys.B[:, [0]], sys.C, sys.D[:, [0]])
    zeros = [z for z in channel.zeros() if np.isfinite(z)]
    want_zeros = [complex(z["re"], z["im"]) for z in bode["zeros"]]
    assert len(want_zeros) > 0
    assert_same_roots(zeros, want_zeros, lin.a)
    # The magnitude of the response at one frequency.
    w = np.array(bode["omega"][::50])
    mag = np.abs(channel(1j * w)).ravel()
    np.testing.assert_allclose(20 * np.log10(mag), np.array(bode["magnitude_db"][::50]), rtol=1e-9, atol=1e-9)


def test_linearize_errors_name_the_offender(beam):
    with pytest.raises(ValueError, match="cannot freeze `phi`"):
        beam.linearize(BEAM_PARAMS, freeze=["phi"])
    with pytest.raises(ValueError, match="unknown coordinate `phi`"):
        beam.linearize(BEAM_PARAMS, q=dict(phi=1.0))


def test_eigen_equals_the_cli(cli, beam):
    params = dict(rho_a=1.0, ei=1.0, l=1.0, m=0.0, g=0.0)
    q = dict(q1=0.0, q2=0.0, u=0.5, theta=0.0)
    want = cli.json("eigen", PATH, "--param", assignments(params), "--q", assignments(q), "--freeze", "u,theta", "--exact", "--json")
    got = beam.eigen(params, q=q, freeze=["u", "theta"])
    assert got["free"] == want["free"] and got["frozen"] == want["frozen"]
    np.testing.assert_allclose(got["omega"], [m["omega"] for m in want["modes"]], rtol=1e-12)
    np.testing.assert_allclose(got["frequency_hz"], [m["frequency_hz"] for m in want["modes"]], rtol=1e-12)
    for mode, w in zip(got["modes"], want["modes"]):
        for name in got["free"]:
            assert mode["shape"][name] == pytest.approx(w["shape"][name], rel=1e-12, abs=1e-12)
    # The cantilever's first frequency, 1.8751^2 rad/s for unit parameters, within 0.5 %.
    assert got["omega"][0] == pytest.approx(1.87510407**2, rel=5e-3)


PENDULUM = """model pendulum;
param m: "kg";
param l: "m";
param g: "m/s^2";
coord theta: "rad";
input tau: "N m" -> theta;
kinetic = 1/2*m*l^2*theta_dot^2;
potential = m*g*l*cos(theta);
"""


def test_an_unstable_mode_is_a_growth_rate_not_a_negative_frequency():
    # Upright (theta = 0) the pendulum falls away as e^(sqrt(g/l) t); hanging (theta = pi) it
    # swings at sqrt(g/l).
    pendulum = flexlink.loads(PENDULUM)
    params, rate = dict(m=1.0, l=1.0, g=9.81), np.sqrt(9.81)
    up = pendulum.eigen(params)
    mode = up["modes"][0]
    assert mode["stable"] is False and mode["omega"] is None and mode["frequency_hz"] is None
    assert mode["growth_rate"] == pytest.approx(rate, rel=1e-12)
    assert np.isnan(up["omega"][0]) and np.isnan(up["frequency_hz"][0])
    assert up["growth_rate"][0] == pytest.approx(rate, rel=1e-12)
    down = pendulum.eigen(params, q=dict(theta=np.pi))
    mode = down["modes"][0]
    assert mode["stable"] is True and mode["growth_rate"] is None
    assert mode["omega"] == pytest.approx(rate, rel=1e-12)
    assert np.isnan(down["growth_rate"][0]) and down["omega"][0] == pytest.approx(rate, rel=1e-12)


@pytest.mark.parametrize("lang", ["rust", "c"])
def test_generate_writes_what_the_cli_writes(cli, tmp_path, lang):
    ours, theirs = tmp_path / "ours", tmp_path / "theirs"
    ours.mkdir()
    theirs.mkdir()
    if lang == "rust":
        written = flexlink.generate(ROOT / PATH, lang="rust", out=ours / "beam_particle.rs")
        cli("generate", "--model", str(ROOT / PATH), "--out", str(theirs / "beam_particle.rs"))
    else:
        written = flexlink.generate(ROOT / PATH, lang="c", out=ours)
        cli("generate", "--model", str(ROOT / PATH), "--lang", "c", "--out", str(theirs))
    assert written
    names = sorted(p.name for p in ours.iterdir())
    assert names == sorted(p.name for p in theirs.iterdir()) and names
    for name in names:
        assert (ours / name).read_text() == (theirs / name).read_text()
    if lang == "rust":
        # A directory gets `NAME.rs`.
        (into,) = flexlink.generate(ROOT / PATH, out=tmp_path)
        assert into == str(tmp_path / "beam_particle.rs")
        assert (tmp_path / "beam_particle.rs").read_text() == (theirs / "beam_particle.rs").read_text()


def test_generate_rejects_a_broken_model(tmp_path):
    with pytest.raises(flexlink.ModelError) as e:
        flexlink.generate(ROOT / "model" / "fail" / "syntax.flex", lang="rust", out=tmp_path / "x.rs")
    assert e.value.line >= 1
    assert not (tmp_path / "x.rs").exists()
