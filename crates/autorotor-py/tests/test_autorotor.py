"""The Python package against the real release binary on the same input.

Run by ``tools/test-python`` (part of the README's test command). The CLI
binary is ``$AUTOROTOR_BIN`` or ``target/release/autorotor`` of the repository.
"""

from __future__ import annotations

import json
import math
import os
import sys
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

import autorotor

ROOT = Path(__file__).resolve().parents[3]
BIN = Path(os.environ.get("AUTOROTOR_BIN", ROOT / "target" / "release" / "autorotor"))
SCENARIOS = ROOT / "tests" / "scenarios"
FIG13 = ROOT / "examples" / "fig13.toml"

# Fig. 13's pushover, shortened to the dip itself (2.5 s) and settled for 2
# revolutions, so that the CLI and the package each run it in a moment.
SHORT = {"maneuver.duration_s": 2.5, "numerics.settle_revs": 2}


def cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    assert BIN.is_file(), f"build the CLI first: {BIN}"
    return subprocess.run([str(BIN), *args], capture_output=True, text=True, check=check)


def cli_run(tmp_path: Path, scenario: autorotor.Scenario, purpose: str = "simulate") -> Path:
    """Write the scenario's resolved TOML (overrides included) for the CLI."""
    path = tmp_path / "scenario.toml"
    path.write_text(scenario.resolved_toml(purpose))
    return path


def read_csv(path: Path) -> dict:
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = [line.split(",") for line in lines[1:]]
    return {
        name: np.array([float(row[i]) if row[i] != "" else np.nan for row in cells])
        for i, name in enumerate(header)
    }


@pytest.fixture(scope="module")
def short_fig13():
    return autorotor.load(FIG13, overrides=SHORT)


@pytest.fixture(scope="module")
def short_run(short_fig13):
    return autorotor.simulate(short_fig13)


def test_simulate_matches_the_cli_exactly(tmp_path, short_fig13, short_run):
    config = cli_run(tmp_path, short_fig13)
    out = tmp_path / "out"
    cli("simulate", str(config), "--out", str(out), "--quiet")
    history = read_csv(out / "history.csv")
    assert list(history) == short_run.channels
    for name, column in history.items():
        np.testing.assert_array_equal(short_run.history[name], column, err_msg=name)
    azimuth = read_csv(out / "azimuth.csv")
    for name, column in azimuth.items():
        np.testing.assert_array_equal(short_run.azimuth[name], column, err_msg=name)
    assert short_run.summary == json.loads((out / "summary.json").read_text())
    assert short_run.summary_json == (out / "summary.json").read_text()


def test_the_dip_slows_the_rotor_and_a_deeper_dip_slows_it_more(short_fig13, short_run):
    rpm = short_run.history["rotor_speed_rpm"]
    assert short_run.complete and short_run.summary["complete"] is True
    assert rpm.min() < rpm[0] - 5.0
    # The summary tracks every step, the history every output_every_steps'th.
    true_min = short_run.summary["rotor_speed"]["min_rpm"]
    assert true_min <= rpm.min() < true_min + 0.01
    deeper = autorotor.simulate(
        short_fig13.with_overrides({"maneuver.shaft_angle_deg.dip.depth": 6.0})
    )
    assert deeper.history["rotor_speed_rpm"].min() < rpm.min() - 1.0


def test_the_same_run_twice_and_on_threads_gives_the_same_numbers(short_fig13, short_run):
    again = autorotor.simulate(short_fig13)
    assert again.summary_json == short_run.summary_json
    results = [None, None]

    def work(k):
        results[k] = autorotor.simulate(short_fig13)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r.history["beta_1_deg"], short_run.history["beta_1_deg"])


def test_overrides_in_any_order_and_the_resolved_toml_read_back(short_fig13):
    a = autorotor.load(FIG13, overrides={"numerics.settle_revs": 2, "maneuver.duration_s": 2.5})
    assert a.resolved_toml() == short_fig13.resolved_toml()
    back = autorotor.load(short_fig13.resolved_toml())
    assert back.resolved_toml() == short_fig13.resolved_toml()


def test_to_pandas_has_every_channel(short_run):
    df = short_run.to_pandas()
    assert list(df.columns) == short_run.channels
    assert len(df) == short_run.summary["history_rows"]


def test_fixed_rpm_trim_matches_the_cli(tmp_path):
    s = autorotor.load(SCENARIOS / "steady_30ft.toml")
    ours = autorotor.trim(s, rpm=380.0)
    out = tmp_path / "trim"
    cli("trim", str(SCENARIOS / "steady_30ft.toml"), "--rpm", "380", "--out", str(out), "--quiet")
    theirs = json.loads((out / "trim.json").read_text())
    assert ours["mode"] == theirs["mode"] == "fixed-rotor-speed"
    assert ours["trim"] == theirs["trim"]
    # The whole of trim.json: its header (version, preset, inputs) included.
    assert ours == theirs
    assert ours["autorotor_version"] == autorotor.__version__
    assert ours["preset"] == "prototype-30ft" and ours["solved"] is None
    assert set(ours["inputs"]) == {
        "shaft_angle_deg", "airspeed_m_s", "collective_deg", "external_torque_nm"
    }


def test_trim_to_a_lift_matches_the_cli(tmp_path):
    # The lift of the free autorotation at 4°, asked for: the CLI's trim.json
    # (mode "lift", the solved shaft angle in the inputs), and 4° back.
    s = autorotor.load(SCENARIOS / "steady_30ft.toml")
    lift = autorotor.trim(s)["trim"]["lift_n"]
    ours = autorotor.trim(s, lift_n=lift, lo=1.0, hi=8.0)
    out = tmp_path / "lift"
    cli("trim", str(SCENARIOS / "steady_30ft.toml"), "--lift-n", repr(lift), "--range", "1:8",
        "--out", str(out), "--quiet")
    theirs = json.loads((out / "trim.json").read_text())
    assert ours == theirs
    assert ours["mode"] == "lift" and ours["solved"]["key"] == "maneuver.shaft_angle_deg"
    assert abs(ours["solved"]["value"] - 4.0) < 1e-6
    # load_factor needs aircraft.mass_kg; its message names the keyword.
    with pytest.raises(autorotor.ConfigError, match="load_factor = 1: .*aircraft.mass_kg"):
        autorotor.trim(s, load_factor=1.0)
    with pytest.raises(autorotor.ConfigError, match="lo = 50, hi = 60"):
        autorotor.trim(s, lift_n=lift, lo=50.0, hi=60.0)
    heavy = autorotor.load(SCENARIOS / "steady_30ft.toml",
                           overrides={"aircraft.mass_kg": lift / 9.80665})
    by_weight = autorotor.trim(heavy, load_factor=1.0, lo=1.0, hi=8.0)
    assert abs(by_weight["solved"]["value"] - 4.0) < 1e-6
    assert by_weight["solved"]["load_factor"] == 1.0


def test_free_trim_matches_the_cli_and_balances_the_torque(tmp_path):
    s = autorotor.load(SCENARIOS / "steady_30ft.toml")
    ours = autorotor.trim(s)
    out = tmp_path / "free"
    cli("trim", str(SCENARIOS / "steady_30ft.toml"), "--out", str(out), "--quiet")
    theirs = json.loads((out / "trim.json").read_text())
    assert ours["mode"] == theirs["mode"] == "autorotation"
    assert ours["trim"] == theirs["trim"]
    assert ours["equilibrium"] == theirs["equilibrium"]
    assert ours == theirs
    # The equilibrium's net torque is small against a trim 10 rpm away.
    rpm = ours["trim"]["rotor_speed_rpm"]
    off = autorotor.trim(s, rpm=rpm + 10.0)["trim"]["net_torque_nm"]
    assert abs(ours["trim"]["net_torque_nm"]) < 1e-3 * abs(off)


def test_a_bad_value_names_the_key_its_unit_and_range():
    with pytest.raises(autorotor.ConfigError) as e:
        autorotor.load(FIG13, overrides={"initial.rotor_speed_rpm": -5.0})
    text = str(e.value)
    assert "initial.rotor_speed_rpm" in text and "rpm" in text
    assert isinstance(e.value, ValueError)
    with pytest.raises(autorotor.ConfigError, match="rotor.blades"):
        autorotor.load(FIG13, overrides={"rotor.blades": "three"})
    with pytest.raises(autorotor.ConfigError, match="no_such_key"):
        autorotor.load(FIG13, overrides={"maneuver.no_such_key": 1.0})


def test_a_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        autorotor.load(tmp_path / "missing.toml")


def test_a_run_away_stops_with_a_simulation_error_or_returns_its_history(tmp_path):
    path = SCENARIOS / "runaway_3ft.toml"
    with pytest.raises(autorotor.SimulationError, match="simulation failed"):
        autorotor.simulate(path)
    run = autorotor.simulate(path, check=False)
    assert not run.complete and run.summary["complete"] is False
    assert len(run.history["t_s"]) == run.summary["history_rows"] > 0
    out = tmp_path / "runaway"
    r = cli("simulate", str(path), "--out", str(out), "--quiet", check=False)
    assert r.returncode == 1
    assert run.summary_json == (out / "summary.json").read_text()


def test_presets_and_channels():
    assert {"model-3ft", "prototype-30ft", "pca2", "autogyro-8m4"} <= set(autorotor.presets())
    names = autorotor.channels(3)
    assert names[:3] == ["t_s", "azimuth_deg", "rotor_speed_rpm"]
    assert "beta_3_deg" in names and "beta_4_deg" not in names
    assert autorotor.__version__ == cli("--version").stdout.split()[-1]
    assert not any("teeter" in n for n in names)
    teetering = autorotor.channels(2, teetering=True)
    assert teetering == autorotor.channels(2)[:16] + ["teeter_deg", "teeter_rate_deg_s"] + autorotor.channels(2)[16:]


TEETER = ROOT / "examples" / "teetering_pushover.toml"


def test_teetering_run_matches_the_cli_and_its_channels(tmp_path):
    scenario = autorotor.load(TEETER, overrides={"maneuver.duration_s": 1.0})
    run = autorotor.simulate(scenario)
    assert run.channels == autorotor.channels(2, teetering=True)
    config = cli_run(tmp_path, scenario)
    out = tmp_path / "out"
    cli("simulate", str(config), "--out", str(out), "--quiet")
    history = read_csv(out / "history.csv")
    assert list(history) == run.channels
    for name, column in history.items():
        np.testing.assert_array_equal(run.history[name], column, err_msg=name)
    assert run.summary == json.loads((out / "summary.json").read_text())
    assert "teeter" in run.summary
    # The steady analyses trim the pair too (its half-revolution periodic trim).
    trim = autorotor.trim(scenario)
    assert trim["equilibrium"]["stability"] == "stable"


STEADY = SCENARIOS / "steady_30ft.toml"
GRID = {"maneuver.airspeed_m_s": [30.0, 36.48], "maneuver.shaft_angle_deg": [3.0, 4.0, 5.0]}


def cli_sweep(tmp_path: Path, *extra: str) -> Path:
    out = tmp_path / "cli-sweep"
    values = [f"--values={k}={','.join(format(v, 'g') for v in vs)}" for k, vs in GRID.items()]
    cli("sweep", str(STEADY), "--analysis", "autorotation", *values, "--out", str(out),
        "--quiet", *extra)
    return out


def test_sweep_gives_the_cli_files_byte_for_byte_and_shards_merge_in_any_order(tmp_path):
    out = cli_sweep(tmp_path)
    whole = autorotor.sweep(STEADY, "autorotation", GRID, jobs=2)
    assert whole["csv"] == (out / "sweep.csv").read_text()
    assert whole["json"] == (out / "sweep.json").read_text()
    assert whole["config"] == (out / "sweep.config.toml").read_text()
    parts = [autorotor.sweep(STEADY, "autorotation", GRID, shard=(k, 3)) for k in (1, 2, 3)]
    assert parts[0]["file_name"] == "sweep-part-1-of-3.json"
    cli_part = tmp_path / "part"
    cli("sweep", str(STEADY), "--analysis", "autorotation",
        *[f"--values={k}={','.join(format(v, 'g') for v in vs)}" for k, vs in GRID.items()],
        "--shard", "2/3", "--out", str(cli_part), "--quiet")
    assert parts[1]["part"] == (cli_part / "sweep-part-2-of-3.json").read_text()
    merged = autorotor.merge([p["part"] for p in reversed(parts)])
    assert merged == whole
    with pytest.raises(autorotor.ConfigError, match="missing"):
        autorotor.merge([parts[0]["part"], parts[2]["part"]])
    with pytest.raises(autorotor.ConfigError, match="overlap"):
        autorotor.merge([parts[0]["part"], parts[0]["part"], parts[1]["part"], parts[2]["part"]])


def test_the_dask_example_writes_the_cli_sweep_on_a_two_worker_local_cluster(tmp_path):
    out = cli_sweep(tmp_path)
    dask_out = tmp_path / "dask"
    values = [f"--values={k}={','.join(format(v, 'g') for v in vs)}" for k, vs in GRID.items()]
    env = dict(os.environ)
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "dask_sweep.py"), str(STEADY),
         "--analysis", "autorotation", *values, "--shards", "3", "--workers", "2",
         "--out", str(dask_out)],
        capture_output=True, text=True, env=env, timeout=300,
    )
    assert r.returncode == 0, r.stderr
    for name in ["sweep.csv", "sweep.json", "sweep.config.toml"]:
        assert (dask_out / name).read_text() == (out / name).read_text(), name


# ---- torque curve, hump speed, minimum shaft angle -------------------------


def read_curve_csv(path: Path) -> dict:
    """torque_curve.csv as the package gives it: floats (NaN for an empty
    cell), ``converged`` as bool and ``error`` as text."""
    import csv

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, cells = rows[0], rows[1:]
    columns = {}
    for i, name in enumerate(header):
        values = [row[i] for row in cells]
        if name == "converged":
            columns[name] = np.array([v == "true" for v in values])
        elif name == "error":
            columns[name] = np.array(values, dtype=str)
        else:
            columns[name] = np.array([float(v) if v != "" else np.nan for v in values])
    return columns


def assert_curve_matches(ours: dict, out: Path) -> None:
    theirs = read_curve_csv(out / "torque_curve.csv")
    assert list(ours["curve"]) == list(theirs)
    for name, column in theirs.items():
        assert ours["curve"][name].dtype.kind == column.dtype.kind, name
        np.testing.assert_array_equal(ours["curve"][name], column, err_msg=name)
    rest = {k: v for k, v in ours.items() if k != "curve"}
    assert rest == json.loads((out / "equilibria.json").read_text())


def test_torque_curve_matches_the_cli_files_exactly(tmp_path):
    s = autorotor.load(STEADY, overrides={"equilibria.points": 6})
    ours = autorotor.torque_curve(s)
    out = tmp_path / "curve"
    cli("torque-curve", str(cli_run(tmp_path, s, "steady")), "--out", str(out), "--quiet")
    assert_curve_matches(ours, out)
    assert ours["curve"]["converged"].all() and (ours["curve"]["error"] == "").all()
    assert len(ours["curve"]["rotor_speed_rpm"]) == ours["scan"]["points"] == 6
    # The 30 ft rotor at 36.48 m/s: one stable root, the free autorotation trim.
    (eq,) = ours["equilibria"]
    assert eq["stability"] == "stable" and eq["crossing"] == "root"
    assert ours["autorotation_rpm"] == eq["rotor_speed_rpm"]
    assert ours["hump_speed_rpm"] is None
    assert ours["release"]["settles_at_rpm"] == eq["rotor_speed_rpm"]
    # The free trim reaches the same root from the top of the range down
    # (docs/theory.md §8.4), not through the whole curve: the same
    # equilibrium to the root tolerance (1e-11 relative in rotor speed), the
    # residuals (~1e-12) aside.
    free = autorotor.trim(s)["trim"]
    assert free.keys() == eq["trim"].keys()
    for key, value in eq["trim"].items():
        if key in ("net_torque_nm", "periodicity_residual_rad", "iterations"):
            continue
        if isinstance(value, float):
            assert math.isclose(free[key], value, rel_tol=1e-9, abs_tol=1e-9), key
        else:
            assert free[key] == value, key


def test_torque_curve_keeps_a_failed_trim_as_nan_with_its_error(tmp_path):
    # At 5 rpm the 30 ft rotor has no periodic trim; no equilibrium in the scan.
    s = autorotor.load(
        STEADY, overrides={"equilibria.min_rotor_speed_rpm": 5.0, "equilibria.points": 4}
    )
    ours = autorotor.torque_curve(s)
    out = tmp_path / "failed"
    cli("torque-curve", str(cli_run(tmp_path, s, "steady")), "--out", str(out), "--quiet")
    assert_curve_matches(ours, out)
    curve = ours["curve"]
    assert list(curve["converged"]) == [False, True, True, True]
    assert np.isnan(curve["net_torque_nm"][0]) and not np.isnan(curve["net_torque_nm"][1:]).any()
    assert "non-finite" in curve["error"][0] and list(curve["error"][1:]) == ["", "", ""]
    assert ours["scan"]["converged_points"] == 3 and ours["equilibria"] == []


def test_hump_matches_the_cli_file(tmp_path):
    s = autorotor.load(STEADY)
    ours = autorotor.hump(s)
    out = tmp_path / "hump"
    cli("hump", str(STEADY), "--out", str(out), "--quiet")
    assert ours == json.loads((out / "hump.json").read_text())
    # No hump speed in 330–430 rpm: a normal answer.
    assert ours["hump_speed_rpm"] is None and ours["hump_speed"] is None
    assert [e["stability"] for e in ours["stable_equilibria"]] == ["stable"]
    # On threads (the GIL released), the same numbers.
    results = [None, None]

    def work(k):
        results[k] = autorotor.hump(s)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [ours, ours]


@pytest.mark.parametrize("criterion", ["release", "exists"])
def test_min_shaft_angle_matches_the_cli_file(tmp_path, criterion):
    s = autorotor.load(STEADY)
    ours = autorotor.min_shaft_angle(s, 2.0, 6.0, criterion=criterion)
    out = tmp_path / criterion
    cli("hump", str(STEADY), "--min-shaft-angle", "--range", "2:6", "--criterion", criterion,
        "--out", str(out), "--quiet")
    assert ours == json.loads((out / "hump.json").read_text())
    assert ours["search"]["criterion"] == criterion
    assert ours["search"]["shaft_angle_range_deg"] == [2.0, 6.0]
    assert 2.0 < ours["minimum_shaft_angle_deg"] < 6.0
    assert ours["equilibrium"]["stability"] == "stable"


def test_min_shaft_angle_has_the_cli_defaults():
    import inspect

    params = inspect.signature(autorotor.min_shaft_angle).parameters
    help_text = " ".join(cli("hump", "--help").stdout.split())
    lo, hi = params["lo_deg"].default, params["hi_deg"].default
    assert f"[default: {lo:g}:{hi:g}]" in help_text
    assert f"[default: {params['criterion'].default}]" in help_text


def test_steady_analyses_raise_the_cli_errors():
    s = autorotor.load(STEADY)
    # Nowhere in 0°–1° does a released rotor autorotate (the CLI's exit code 1).
    with pytest.raises(autorotor.UnsolvedError, match="autorotates at no shaft angle") as e:
        autorotor.min_shaft_angle(s, 0.0, 1.0)
    assert "help: widen the range lo_deg to hi_deg" in str(e.value)
    with pytest.raises(autorotor.ConfigError, match="within −45° to 45°") as e:
        autorotor.min_shaft_angle(s, 0.0, 50.0)
    assert str(e.value).startswith("lo_deg = 0, hi_deg = 50: ")
    with pytest.raises(autorotor.ConfigError, match="lo_deg below hi_deg"):
        autorotor.min_shaft_angle(s, 6.0, 2.0)
    with pytest.raises(autorotor.ConfigError, match="criterion"):
        autorotor.min_shaft_angle(s, 2.0, 6.0, criterion="sometimes")
    crossed = {"equilibria.max_rotor_speed_rpm": 300.0}
    for analysis in (autorotor.torque_curve, autorotor.hump):
        with pytest.raises(autorotor.ConfigError, match="equilibria.max_rotor_speed_rpm"):
            analysis(autorotor.Scenario.from_file(STEADY).with_overrides(crossed))


def test_the_dask_pushovers_example_gives_the_serial_numbers(tmp_path):
    depths = [2.0, 4.0, 6.0]
    key = "maneuver.shaft_angle_deg.dip.depth"
    out = tmp_path / "pushovers.csv"
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "dask_pushovers.py"), str(FIG13),
         "--depths", ",".join(format(d, "g") for d in depths),
         *[f"--set={k}={v}" for k, v in SHORT.items()], "--workers", "2", "--out", str(out)],
        capture_output=True, text=True, env=dict(os.environ), timeout=300,
    )
    assert r.returncode == 0, r.stderr
    lines = out.read_text().splitlines()
    assert lines[0] == "depth_deg,min_rotor_speed_rpm,min_t_s"
    rows = [[float(v) for v in line.split(",")] for line in lines[1:]]
    serial = []
    for d in depths:
        speed = autorotor.simulate(autorotor.load(FIG13, overrides={**SHORT, key: d})).summary[
            "rotor_speed"]
        serial.append([d, speed["min_rpm"], speed["min_t_s"]])
    assert rows == serial
    assert r.stdout.startswith(out.read_text())
    # A deeper pushover slows the rotor more.
    mins = [row[1] for row in rows]
    assert mins[0] > mins[1] > mins[2]


def test_messages_name_the_keyword_arguments_not_the_cli_flags():
    s = autorotor.load(STEADY)
    # A rotor speed beyond the tip-speed limit: the CLI's `--rpm 1e5 rpm: …`.
    with pytest.raises(autorotor.ConfigError, match="out of range") as e:
        autorotor.trim(s, rpm=1e5)
    assert str(e.value).startswith("rpm = 100000 rpm: out of range: must be > 0 rpm")
    flag = cli("trim", str(STEADY), "--rpm", "100000", check=False)
    assert flag.returncode == 2 and "--rpm 100000 rpm: out of range" in flag.stderr
    for call in (
        lambda: autorotor.min_shaft_angle(s, 0.0, 50.0),
        lambda: autorotor.min_shaft_angle(s, 6.0, 2.0),
        lambda: autorotor.trim(s, rpm=1e5),
        lambda: autorotor.sweep(STEADY, "trim", {}),
    ):
        with pytest.raises(autorotor.ConfigError) as e:
            call()
        assert "--" not in str(e.value), str(e.value)
    with pytest.raises(autorotor.ConfigError, match="at least one key with values in grid"):
        autorotor.sweep(STEADY, "trim", {})
    nested = {"maneuver.collective_deg": [5.0, 6.0], "maneuver.collective_deg.dip.base": [1.0]}
    with pytest.raises(autorotor.ConfigError, match="^grid: .* set the same key"):
        autorotor.sweep(STEADY, "trim", nested)


def test_polar_is_the_table_the_cli_plots(tmp_path):
    # `autorotor airfoil plot` writes the points it draws (6 significant
    # digits); the package's polar gives the same table.
    assert "naca0012" in autorotor.airfoils()
    png = tmp_path / "p.png"
    cli("airfoil", "plot", "naca0012", "--re", "1000000", "--range", "-4:12", "--out", str(png))
    rows = read_csv(tmp_path / "p.csv")
    cl, cd = autorotor.polar("naca0012", rows["alpha_deg"], 1e6)
    assert np.allclose(cl, rows["cl_re_1e6"], rtol=0, atol=1e-6)
    assert np.allclose(cd, rows["cd_re_1e6"], rtol=0, atol=1e-6)
    rough_cl, rough_cd = autorotor.polar("naca0012", [0.0], 1e6, surface="rough")
    assert rough_cd[0] > cd[list(rows["alpha_deg"]).index(0.0)]
    with pytest.raises(autorotor.ConfigError, match="not a shipped section"):
        autorotor.polar("naca9999", [0.0], 1e6)
    with pytest.raises(autorotor.ConfigError, match="reynolds"):
        autorotor.polar("naca0012", [0.0], -1.0)


def test_the_teetering_pushover_example_draws_the_cli_run(tmp_path):
    # examples/python/teetering_pushover.py (the README's figure): it runs and
    # reports the lowest rotor speed of the CLI's run of the same file.
    png = tmp_path / "teeter.png"
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "teetering_pushover.py"), str(png)],
        capture_output=True, text=True, timeout=300,
    )
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 10_000
    out = tmp_path / "cli"
    cli("simulate", str(ROOT / "examples" / "teetering_pushover.toml"), "--out", str(out),
        "--quiet")
    summary = json.loads((out / "summary.json").read_text())
    assert f"{summary['rotor_speed']['min_rpm']:.1f} rpm" in r.stdout, r.stdout


def test_safety_is_the_cli_verdict_and_an_envelope_is_the_cli_sweep(tmp_path):
    example = ROOT / "examples" / "autogyro_pushover.toml"
    verdict = autorotor.safety(example)
    assert json.loads(cli("safety", str(example), "--json").stdout) == {
        k: v for k, v in verdict.items() if k != "stopped"
    }
    assert verdict["verdict"] == "marginal" and verdict["stopped"] is None
    assert verdict["findings"][0]["rule"] == "near_stop"
    # The envelope through the sweep of the "safety" analysis.
    s = autorotor.load(example, overrides={"maneuver.duration_s": 3.0})
    grid = {"maneuver.load_factor.dip.depth": [0.5, 1.2]}
    whole = autorotor.sweep(s, "safety", grid, jobs=2)
    out = tmp_path / "env"
    config = tmp_path / "short.toml"
    config.write_text(s.resolved_toml())
    cli("envelope", str(config), "--values=maneuver.load_factor.dip.depth=0.5,1.2",
        "--out", str(out), "--quiet")
    assert whole["csv"] == (out / "sweep.csv").read_text()
    rows = json.loads(whole["json"])["rows"]
    # Cut to 3 s, the gentle push has not recovered its rotor speed yet; the
    # push to −0.2 g puts blade 1 on the teeter stop.
    assert [r["verdict"] for r in rows] == ["marginal", "unsafe"]
    assert rows[0]["rule"] == "not_recovered" and rows[0]["stop_contacts"] == 0
    assert rows[1]["rule"] == "stop_contact" and rows[1]["first_contact_blade"] == 1
