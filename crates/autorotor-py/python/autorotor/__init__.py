"""autorotor: a simulator of autorotating (gyroplane) rotors, from Python.

The same engine, configuration and checks as the ``autorotor`` command line::

    import autorotor
    s = autorotor.load("examples/fig13.toml", overrides={"maneuver.duration_s": 3.0})
    run = autorotor.simulate(s)
    run.history["rotor_speed_rpm"]          # a NumPy array per history.csv column
    run.summary["rotor_speed"]["min_rpm"]   # summary.json as a dict
    autorotor.trim(s)["trim"]["rotor_speed_rpm"]   # the free autorotation trim
    autorotor.torque_curve(s)["curve"]["net_torque_nm"]   # torque_curve.csv's column
    autorotor.hump(s)["hump_speed_rpm"]                   # hump.json as a dict
    autorotor.min_shaft_angle(s, 0.0, 10.0)["minimum_shaft_angle_deg"]   # Table 3

A scenario is a configuration (a TOML file or text, ``autorotor simulate --help``
and docs/config.md list every key) with optional dotted-key overrides.
Numbers are in SI units with the unit in each name (``t_s``, ``thrust_n``), or in
the unit the name says (``rotor_speed_rpm``, ``beta_1_deg``).

Errors: a bad value raises :class:`ConfigError` (a ``ValueError``) whose message
names the key, its unit and range, as the CLI's does; a simulation that stops
raises :class:`SimulationError` (``simulate(..., check=False)`` returns the
history up to the stop instead); a steady analysis without an answer raises
:class:`UnsolvedError`. The GIL is released while the engine computes, so
threads run scenarios in parallel.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _autorotor
from ._autorotor import ConfigError, SimulationError, UnsolvedError

__all__ = [
    "ConfigError",
    "Run",
    "Scenario",
    "SimulationError",
    "UnsolvedError",
    "channels",
    "load",
    "hump",
    "merge",
    "min_shaft_angle",
    "presets",
    "safety",
    "simulate",
    "sweep",
    "torque_curve",
    "trim",
    "__version__",
]

__version__: str = _autorotor.version()

OverrideValue = Union[bool, int, float, str, List[Any]]


@dataclass(frozen=True)
class Scenario:
    """A configuration to run: its TOML text, the name used in messages, the
    directory its relative paths (airfoil files) start from, and the dotted-key
    overrides applied on top (``{"maneuver.airspeed_m_s": 30.0}``)."""

    text: str
    name: str = "<text>"
    base_dir: str = "."
    overrides: Mapping[str, OverrideValue] = field(default_factory=dict)

    @classmethod
    def from_file(cls, path: Union[str, os.PathLike]) -> "Scenario":
        """Read a configuration file (regular files of at most 4 MiB, as the CLI)."""
        p = Path(path)
        text = _autorotor.read_config(str(p))
        base = str(p.parent) if str(p.parent) else "."
        return cls(text=text, name=str(p), base_dir=base)

    @classmethod
    def from_toml(cls, text: str, base_dir: Union[str, os.PathLike] = ".") -> "Scenario":
        """A configuration given as TOML text."""
        return cls(text=text, name="<text>", base_dir=str(base_dir))

    def with_overrides(self, overrides: Mapping[str, OverrideValue]) -> "Scenario":
        """This scenario with more overrides (later ones win)."""
        merged = dict(self.overrides)
        merged.update(overrides)
        return Scenario(self.text, self.name, self.base_dir, merged)

    def _args(self):
        # Sorted, so the same overrides in any order give the same run.
        items = sorted(self.overrides.items())
        return (self.name, self.text, self.base_dir, list(items))

    def resolved_toml(self, purpose: str = "simulate") -> str:
        """The configuration with every default explicit (config.resolved.toml);
        checks it for ``purpose`` ("simulate" or "steady")."""
        return _autorotor.resolve(*self._args(), purpose)

    def check(self, purpose: str = "simulate") -> "Scenario":
        """Raise :class:`ConfigError` if the scenario is invalid; return it."""
        self.resolved_toml(purpose)
        return self


def load(
    source: Union[str, os.PathLike, Scenario],
    overrides: Optional[Mapping[str, OverrideValue]] = None,
) -> Scenario:
    """A scenario from a file path or a TOML text (a string holding a newline or
    an ``=`` that is not an existing file is read as TOML), with optional
    overrides. It is checked at once for a steady analysis."""
    if isinstance(source, Scenario):
        s = source
    elif isinstance(source, os.PathLike) or (
        isinstance(source, str) and "\n" not in source and "=" not in source
    ):
        s = Scenario.from_file(source)
    else:
        s = Scenario.from_toml(source)
    if overrides:
        s = s.with_overrides(overrides)
    return s.check("steady")


@dataclass(frozen=True)
class Run:
    """A time simulation's results: ``history`` holds one float64 array per
    history.csv column (NaN where the CSV cell is empty), ``azimuth`` the blades'
    passages through ψ = 0° and 180° (azimuth.csv), ``summary`` summary.json.
    ``complete`` is False when the run stopped early (``stopped`` says why)."""

    history: Dict[str, np.ndarray]
    azimuth: Dict[str, np.ndarray]
    summary: Dict[str, Any]
    summary_json: str
    stopped: Optional[str]

    @property
    def complete(self) -> bool:
        return self.stopped is None

    @property
    def channels(self) -> List[str]:
        """The history's column names, in history.csv's order."""
        return list(self.history)

    def to_pandas(self):
        """The history as a pandas DataFrame (pandas must be installed)."""
        import pandas as pd

        return pd.DataFrame(self.history)


def simulate(scenario: Union[Scenario, str, os.PathLike], check: bool = True) -> Run:
    """Run the scenario's time simulation (``autorotor simulate``) in memory.

    With ``check`` (default) a run stopped by a numerical failure or on leaving
    the model's domain raises :class:`SimulationError`; without it the history
    up to the stop is returned with ``stopped`` set."""
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    names, columns, az, text, stopped = _autorotor.simulate(*s._args())
    if stopped is not None and check:
        raise SimulationError(
            f"the simulation failed: {stopped}\n"
            "help: simulate(..., check=False) returns the history up to the stop"
        )
    history = dict(zip(names, columns))
    azimuth = {
        "t_s": az[0],
        "blade": az[1].astype(np.int64),
        "azimuth_deg": az[2],
        "beta_deg": az[3],
    }
    return Run(history, azimuth, json.loads(text), text, stopped)


def safety(scenario: Union[Scenario, str, os.PathLike], check: bool = True) -> Dict[str, Any]:
    """Run the time simulation and judge it (``autorotor safety --json``,
    docs/theory.md §18): the verdict ("safe", "marginal" or "unsafe"), the
    rule behind it and every finding, the per-revolution and instantaneous
    rotor speed and load factor, the margins to ``[limits]``, the flap over
    the tail and the nose, every stop contact, the recovery time and the hump
    speed at the run's final inputs. A run the engine stops raises
    :class:`SimulationError`; with ``check=False`` its (unsafe) verdict is
    returned with ``"stopped"`` saying why."""
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    text, stopped = _autorotor.safety(*s._args())
    if stopped is not None and check:
        raise SimulationError(stopped)
    result = json.loads(text)
    result["stopped"] = stopped
    return result


def trim(
    scenario: Union[Scenario, str, os.PathLike],
    rpm: Optional[float] = None,
    *,
    lift_n: Optional[float] = None,
    load_factor: Optional[float] = None,
    solve_for: Optional[str] = None,
    lo: Optional[float] = None,
    hi: Optional[float] = None,
) -> Dict[str, Any]:
    """A periodic trim at the fixed rotor speed ``rpm``, or (None) the free
    autorotation trim, the fastest stable equilibrium over the ``[equilibria]``
    range (``autorotor trim``); with ``lift_n`` (N), or ``load_factor`` times
    the weight of the configuration's ``aircraft.mass_kg``, the trim to a lift
    (``autorotor trim --lift-n/--load-factor``): the value of ``solve_for``
    (``"shaft-angle"``, the default, ``"airspeed"`` or ``"collective"``),
    searched from ``lo`` to ``hi`` (degrees or m/s; default −10° to 45° for
    the shaft angle), at which the free autorotation carries that lift.
    Returns trim.json as a dict, the same as ``autorotor trim --out``'s:
    ``"autorotor_version"``, ``"preset"``, the steady ``"inputs"`` (with the
    solved value), ``"mode"``, ``"solved"`` (None unless an input was solved
    for), ``"equilibrium"`` (how the free trim's equilibrium was found) and
    ``"trim"``. No lift in the range raises :class:`UnsolvedError`."""
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    return json.loads(
        _autorotor.trim(*s._args(), rpm, lift_n, load_factor, solve_for, lo, hi)
    )


def torque_curve(scenario: Union[Scenario, str, os.PathLike]) -> Dict[str, Any]:
    """The net torque trimmed at the ``[equilibria]`` scan speeds and its
    equilibria (``autorotor torque-curve``).

    Returns equilibria.json as a dict (``"equilibria"``: every equilibrium,
    sorted by rotor speed, with its stability, crossing and trim;
    ``"hump_speed_rpm"``, ``"autorotation_rpm"``, ``"release"``, and the
    ``"inputs"`` and ``"scan"`` of the file) with torque_curve.csv under
    ``"curve"``: one NumPy array per column, in the CSV's order (float64, NaN
    where a trim failed; ``"converged"`` bool; ``"error"`` str, "" where
    converged). An equilibrium that cannot be refined raises
    :class:`UnsolvedError`."""
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    names, columns, converged, errors, text = _autorotor.torque_curve(*s._args())
    curve: Dict[str, np.ndarray] = dict(zip(names, columns))
    curve["converged"] = converged
    curve["error"] = np.array(errors, dtype=str)
    result: Dict[str, Any] = {"curve": curve}
    result.update(json.loads(text))
    return result


def hump(scenario: Union[Scenario, str, os.PathLike]) -> Dict[str, Any]:
    """The hump speed (the lowest unstable equilibrium: released below it the
    rotor slows down), the stable equilibria and what a rotor released at
    ``equilibria.release_rotor_speed_rpm`` does, over the ``[equilibria]`` range
    (``autorotor hump``). Returns hump.json as a dict; no hump speed in the
    range is a normal answer (``"hump_speed_rpm"`` is None)."""
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    return json.loads(_autorotor.hump(*s._args()))


def min_shaft_angle(
    scenario: Union[Scenario, str, os.PathLike],
    lo_deg: float = 0.0,
    hi_deg: float = 45.0,
    criterion: str = "release",
) -> Dict[str, Any]:
    """The smallest shaft angle from ``lo_deg`` to ``hi_deg`` degrees at which
    the rotor autorotates, with the stable autorotation it reaches there (the
    paper's Table 3; ``autorotor hump --min-shaft-angle --range LO:HI
    --criterion C``, the same defaults). ``criterion`` "release": a rotor
    released at ``equilibria.release_rotor_speed_rpm`` reaches a stable
    autorotation; "exists": a stable autorotation (a root of the net torque,
    not a jump, at μ < 0.9) exists in the ``[equilibria]`` range. The other
    steady inputs are the manoeuvre's at t = 0.

    Returns hump.json as a dict (``"search"``, ``"minimum_shaft_angle_deg"``,
    ``"equilibrium"``). A range outside ±45° raises :class:`ConfigError`; no
    such angle in the range raises :class:`UnsolvedError`."""
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    return json.loads(
        _autorotor.min_shaft_angle(*s._args(), lo_deg, hi_deg, criterion)
    )


def sweep(
    scenario: Union[Scenario, str, os.PathLike],
    analysis: str,
    grid: Mapping[str, Sequence[float]],
    jobs: Optional[int] = None,
    shard: Optional[Tuple[int, int]] = None,
) -> Dict[str, str]:
    """An analysis ("autorotation", "trim", "equilibria", "level-flight", or
    "safety": a time simulation and its verdict, ``autorotor envelope``) at every point
    of ``grid`` (``{dotted key: values}``; the product of the axes in their
    order, the last varying fastest), as ``autorotor sweep --values KEY=V1,V2,…``
    on ``jobs`` threads. Returns the texts of the CLI's files:
    ``{"csv": sweep.csv, "json": sweep.json, "config": sweep.config.toml}``;
    with ``shard=(k, n)`` only shard k of n, as ``{"part": text, "file_name": …}``
    for :func:`merge` (the same part file as ``--shard K/N`` writes). The
    scenario's overrides are written into the swept configuration."""
    s = scenario if isinstance(scenario, Scenario) else load(scenario)
    name, text, base_dir, overrides = s._args()
    if overrides:
        text = s.resolved_toml("simulate" if analysis == "safety" else "steady")
    axes = [(key, [float(v) for v in values]) for key, values in grid.items()]
    return dict(_autorotor.sweep(name, text, base_dir, analysis, axes, jobs, shard))


def merge(parts: Sequence[Union[str, Tuple[str, str]]]) -> Dict[str, str]:
    """Join the part texts of a sharded sweep (any order) into the whole sweep's
    files, as ``autorotor merge``; a part is its text or (name, text). A part
    missing, given twice or from another sweep raises :class:`ConfigError`."""
    named = [
        p if isinstance(p, tuple) else (f"part {i + 1}", p) for i, p in enumerate(parts)
    ]
    return dict(_autorotor.merge(named))


def presets() -> List[str]:
    """The built-in rotors (``preset = "…"`` in a configuration)."""
    return list(_autorotor.presets())


def airfoils() -> List[str]:
    """The shipped 360° sections (``[airfoil] name = "…"``)."""
    return list(_autorotor.airfoils())


def polar(
    name: str, alpha_deg: Sequence[float], reynolds: float, surface: str = "smooth"
) -> Tuple[np.ndarray, np.ndarray]:
    """``(cl, cd)`` of the shipped section ``name`` (:func:`airfoils`) in the
    surface state ``surface`` (``"smooth"`` or ``"rough"``) at each angle of
    attack in ``alpha_deg`` (degrees, any finite angle) and the Reynolds
    number ``reynolds``: the table the simulator interpolates, as
    ``autorotor airfoil plot`` draws it."""
    return _autorotor.polar(name, surface, [float(a) for a in alpha_deg], float(reynolds))


def channels(blades: int, teetering: bool = False) -> List[str]:
    """The history channels of a rotor with ``blades`` blades.

    ``teetering``: a two-blade teetering hub (``rotor.hub = "teetering"``),
    whose history adds ``teeter_deg`` and ``teeter_rate_deg_s``; an
    articulated rotor has no teeter columns.
    """
    return list(_autorotor.channels(blades, teetering))
