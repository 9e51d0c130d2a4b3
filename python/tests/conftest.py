"""Shared fixtures: the repository root, the `flexlink` command line to compare with, models."""

import json
import os
import pathlib
import subprocess

import pytest

import flexlink

ROOT = pathlib.Path(__file__).resolve().parents[2]

BEAM_PARAMS = dict(rho_a=0.5, ei=20.0, l=1.0, m=0.1, g=9.81)


def _cli_binary():
    given = os.environ.get("FLEXLINK_BIN")
    if given:
        return given
    built = ROOT / "target" / "release" / "flexlink"
    if not built.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "flexlink"], cwd=ROOT, check=True)
    return str(built)


@pytest.fixture(scope="session")
def cli():
    """Runs `flexlink ARGS` from the repository root; returns its JSON output."""
    binary = _cli_binary()

    def run(*args, check=True):
        done = subprocess.run([binary, *args], cwd=ROOT, capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"flexlink {' '.join(args)} failed:\n{done.stderr}")
        return done

    def run_json(*args):
        return json.loads(run(*args).stdout)

    run.json = run_json
    return run


@pytest.fixture(scope="session", params=["jit", "interpreter"])
def beam(request):
    """`model/beam_particle.flex` on each evaluator."""
    return flexlink.load(ROOT / "model" / "beam_particle.flex", evaluator=request.param)


def assignments(values):
    """`a=1,b=2` for the command line, every value in full precision."""
    return ",".join(f"{k}={float(v)!r}" for k, v in values.items())
