"""The NumPy implementation of benches/compare/ is the same model as autorotor.

benches/compare/run.py times autorotor against benches/compare/numpy_rotor.py
(an independent NumPy implementation of docs/theory.md for the options of
benches/compare/dip.toml). Its ratio means something only if the two compute
the same thing; this test checks that on a short, sharper version of the
manoeuvre, step by step. Nothing here is timed.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import autorotor

ROOT = Path(__file__).resolve().parents[3]
COMPARE = ROOT / "benches" / "compare"
sys.path.insert(0, str(COMPARE))
import numpy_rotor  # noqa: E402

DIP = "{ dip = { base = 4.0, depth = 8.0, start_s = 0.5, down_s = 2.0, hold_s = 0.0, up_s = 2.0 } }"
# 1 s after 3 settling revolutions, through a dip of 8° and back in 0.8 s
# from t = 0.1 s: shaft rates up to 16°/s, twice the benchmark's.
SHORT_DIP = "{ dip = { base = 4.0, depth = 8.0, start_s = 0.1, down_s = 0.4, hold_s = 0.0, up_s = 0.4 } }"

# Rounding-level agreement, rpm and degrees: observed 1e-13.
TOL = 1e-6


def short_config(tmp_path: Path, **model) -> Path:
    text = (COMPARE / "dip.toml").read_text()
    for old, new in (
        (DIP, SHORT_DIP),
        ("duration_s = 5.0", "duration_s = 1.0"),
        ("settle_revs = 20", "settle_revs = 3"),
    ):
        assert old in text, old
        text = text.replace(old, new)
    for key, value in model.items():
        old = next(line for line in text.splitlines() if line.startswith(f"{key} = "))
        text = text.replace(old, f'{key} = "{value}"')
    path = tmp_path / "short.toml"
    path.write_text(text)
    return path


def autorotor_run(path: Path) -> dict:
    h = autorotor.simulate(path).history
    return {
        "t_s": h["t_s"],
        "rotor_speed_rpm": h["rotor_speed_rpm"],
        "beta_deg": np.column_stack([h[f"beta_{n}_deg"] for n in (1, 2, 3)]),
    }


@pytest.fixture(scope="module")
def numpy_short(tmp_path_factory):
    return numpy_rotor.run(short_config(tmp_path_factory.mktemp("numpy")))


def test_numpy_rotor_matches_autorotor_step_by_step(tmp_path, numpy_short):
    a, n = autorotor_run(short_config(tmp_path)), numpy_short
    assert a["t_s"].shape == n["t_s"].shape
    assert np.max(np.abs(a["t_s"] - n["t_s"])) < 1e-12
    # The manoeuvre does something: the rotor slows by about 20 rpm and the
    # blades flap through several degrees.
    assert a["rotor_speed_rpm"].min() < 370.0
    assert np.ptp(a["beta_deg"][:, 0]) > 5.0
    assert np.max(np.abs(a["rotor_speed_rpm"] - n["rotor_speed_rpm"])) < TOL
    assert np.max(np.abs(a["beta_deg"] - n["beta_deg"])) < TOL


def test_the_tolerance_tells_models_apart(tmp_path, numpy_short):
    # The paper's simplified flapping equation (F-simple, docs/theory.md §3.3)
    # in autorotor against the full one in NumPy: a modelling difference that
    # small lies far outside the tolerance, so the agreement above is not luck.
    # (The step counts differ then, so compare the extremes.)
    a, n = autorotor_run(short_config(tmp_path, flap_equation="simple")), numpy_short
    assert abs(a["rotor_speed_rpm"].min() - n["rotor_speed_rpm"].min()) > 1000 * TOL
    assert abs(a["beta_deg"][:, 0].max() - n["beta_deg"][:, 0].max()) > 1000 * TOL


def test_numpy_rotor_refuses_what_it_does_not_implement(tmp_path):
    with pytest.raises(ValueError, match="yawed flow"):
        numpy_rotor.build_model(
            numpy_rotor.load_config(short_config(tmp_path), {"model.yawed_flow": True}))
    with pytest.raises(ValueError, match="inflow"):
        numpy_rotor.build_model(
            numpy_rotor.load_config(short_config(tmp_path), {"model.inflow": "pitt-peters-harmonic"}))
