"""flexlink for Python: exact equations of motion of flexible manipulators, NumPy in and out.

A model file is derived when it is loaded (``load``, ``loads``) and then evaluated, simulated,
linearized and analysed by the same library calls as the ``flexlink`` command line::

    import flexlink
    arm = flexlink.load("model/beam_particle.flex")
    p = dict(rho_a=0.5, ei=20, l=1, m=0.1, g=9.81)
    qdd = arm.accelerations(p, [0.01, 0.02, 0.5, 0.3], [0.1, -0.2, 0.3, 1.0], [1.0, 0.5])

Parameters, coordinates and inputs are given as dicts by name or as arrays in declaration
order; a missing or unknown name is a ``ValueError`` naming it.
"""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, Iterable, Mapping, Sequence, Union

import numpy as np

from ._flexlink import ModelError, SimulationError, _Model, default_scenario, generate, scenario_toml

__all__ = [
    "Linearization",
    "Model",
    "ModelError",
    "Simulation",
    "SimulationError",
    "default_scenario",
    "generate",
    "load",
    "loads",
]


def load(path: Union[str, os.PathLike], evaluator: str = "jit") -> "Model":
    """Reads and derives the model file at ``path``.

    ``evaluator="jit"`` (the default) compiles the model; ``"interpreter"`` runs the interpreter
    of the same derived program. ``Model.evaluator`` says which one runs.
    """
    path = os.fspath(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return Model(text, path, evaluator)


def loads(text: str, evaluator: str = "jit") -> "Model":
    """Derives a model from its text (errors name the file ``<string>``)."""
    return Model(text, None, evaluator)


class Model(_Model):
    """A derived model: names, units, evaluation, simulation and analysis.

    Properties: ``name``, ``coordinates``, ``inputs``, ``parameters``, ``outputs`` (lists of
    names), ``units`` (dict name -> unit), ``evaluator`` (which implementation runs), ``source``
    and ``path``. Methods: ``eval``, ``accelerations``, ``rhs``, ``simulate``, ``linearize``,
    ``eigen``. Picklable: a copy is derived again from the source text.
    """

    def __reduce__(self):
        return (Model, (self.source, self.path, self.requested_evaluator))

    def __repr__(self) -> str:
        return (
            f"<flexlink.Model {self.name}: coordinates {self.coordinates}, inputs {self.inputs}, "
            f"evaluator {self.evaluator}>"
        )

    def rhs(
        self,
        params: Any,
        inputs: Union[None, Any, Callable[[float, np.ndarray, np.ndarray], Any]] = None,
    ) -> Callable[[float, np.ndarray], np.ndarray]:
        """The first-order right-hand side ``f(t, y)`` for ``scipy.integrate.solve_ivp``.

        ``y = [q, qd]`` and ``f = [qd, qdd]``. ``inputs`` are fixed values (a dict or an array)
        or a callable ``(t, q, qd) -> inputs`` evaluated at every call.
        """
        n = len(self.coordinates)
        p = _by_name(params, self.parameters, "parameter")
        accelerations = self.accelerations
        if callable(inputs):
            law = inputs

            def f(t, y):
                y = np.asarray(y, dtype=np.float64)
                q, qd = y[:n], y[n:]
                return np.concatenate((qd, accelerations(p, q, qd, law(t, q, qd))))

        else:
            fixed = inputs

            def f(t, y):
                y = np.asarray(y, dtype=np.float64)
                q, qd = y[:n], y[n:]
                return np.concatenate((qd, accelerations(p, q, qd, fixed)))

        return f

    def simulate(self, scenario: Union[None, str, os.PathLike, Mapping[str, Any]] = None) -> "Simulation":
        """Runs a scenario on this model: a dict with the TOML scenario's keys (``t_end``,
        ``params``, ``initial``, ``inputs``, ``integrator``, ...), or the path of a scenario
        file (its ``model`` key is not read: the model is this one), or ``None`` for the built-in
        default slew. A run that stops early raises ``SimulationError`` with the rows computed
        so far as ``.partial``.
        """
        if scenario is None:
            result = self._simulate(None, None)
        elif isinstance(scenario, Mapping):
            table = dict(scenario)
            table.setdefault("model", self.path or f"{self.name}.flex")
            result = self._simulate(scenario_toml(table), None)
        else:
            result = self._simulate(None, os.fspath(scenario))
        columns, rows, summary, error, coordinates = result
        sim = Simulation(columns, rows, json.loads(summary), coordinates)
        if error is not None:
            exc = SimulationError(error)
            exc.partial = sim
            raise exc
        return sim

    def linearize(
        self,
        params: Any,
        q: Any = None,
        qd: Any = None,
        inputs: Any = None,
        freeze: Iterable[str] = (),
        outputs: Iterable[str] = (),
    ) -> "Linearization":
        """``x' = A x + B u``, ``y = C x + D u`` about a state (``x = [q, qd]`` of the free
        coordinates), from exact derivatives, as ``flexlink linearize`` computes it.
        Coordinates, velocities and inputs not given are zero; ``freeze`` holds coordinates at
        their values; ``outputs`` names outputs or coordinates (default: every named output,
        then every free coordinate).
        """
        d = self._linearize(params, q, qd, inputs, list(freeze), list(outputs))
        return Linearization(d)


def _by_name(values: Any, names: Sequence[str], what: str) -> np.ndarray:
    """Values in declaration order from a dict by name or a sequence."""
    if isinstance(values, Mapping):
        unknown = [k for k in values if k not in names]
        if unknown:
            raise ValueError(f"unknown {what} `{unknown[0]}`; expected: " + ", ".join(f"`{n}`" for n in names))
        missing = [n for n in names if n not in values]
        if missing:
            raise ValueError(
                f"missing {what} " + ", ".join(f"`{n}`" for n in missing) + "; expected: " + ", ".join(f"`{n}`" for n in names)
            )
        return np.asarray([float(values[n]) for n in names], dtype=np.float64)
    a = np.asarray(values, dtype=np.float64)
    if a.shape != (len(names),):
        raise ValueError(f"expected {len(names)} {what} value(s) (" + ", ".join(f"`{n}`" for n in names) + f"), got shape {a.shape}")
    return a


class Simulation:
    """What a run produced: ``t``, ``q`` (rows x n), ``qd``, ``columns`` (dict of every CSV
    column), ``summary`` (the JSON summary of ``flexlink simulate --json`` as a dict)."""

    def __init__(self, names: Sequence[str], rows: np.ndarray, summary: Dict[str, Any], coordinates: Sequence[str]):
        self.names = list(names)
        self.rows = rows
        self.summary = summary
        self.coordinates = list(coordinates)
        self.columns = {name: rows[:, k] for k, name in enumerate(self.names)}
        self.t = self.columns["t"] if "t" in self.columns else np.zeros(0)
        index = {name: k for k, name in enumerate(self.names)}
        self.q = rows[:, [index[c] for c in self.coordinates]] if rows.size else np.zeros((0, len(self.coordinates)))
        self.qd = (
            rows[:, [index[f"{c}_dot"] for c in self.coordinates]] if rows.size else np.zeros((0, len(self.coordinates)))
        )

    def to_pandas(self):
        """The rows as a ``pandas.DataFrame`` (needs pandas), one column per CSV column."""
        import pandas as pd

        return pd.DataFrame(self.rows, columns=self.names)

    def __repr__(self) -> str:
        return f"<flexlink.Simulation {len(self.t)} rows, t_final {self.summary.get('t_final')}>"


class Linearization:
    """A linear model about one state: ``a``, ``b``, ``c``, ``d``, ``poles`` (complex),
    ``state``, ``inputs``, ``outputs``, ``frozen``, ``accelerations``, ``equilibrium_residual``."""

    def __init__(self, d: Dict[str, Any]):
        self.a = d["a"]
        self.b = d["b"]
        self.c = d["c"]
        self.d = d["d"]
        self.poles = np.array([complex(re, im) for re, im in d["poles"]], dtype=np.complex128)
        self.state = list(d["state"])
        self.inputs = list(d["inputs"])
        self.outputs = list(d["outputs"])
        self.frozen = list(d["frozen"])
        self.accelerations = d["accelerations"]
        self.equilibrium_residual = d["equilibrium_residual"]

    def to_control(self):
        """A ``control.StateSpace`` with named states, inputs and outputs (needs
        python-control)."""
        import control

        return control.ss(self.a, self.b, self.c, self.d, states=self.state, inputs=self.inputs, outputs=self.outputs)

    def __repr__(self) -> str:
        return f"<flexlink.Linearization {len(self.state)} states, {len(self.inputs)} inputs, {len(self.outputs)} outputs>"
