"""An independent NumPy implementation of autorotor's rotor model, for one kind
of manoeuvre: a prescribed shaft-angle schedule at constant airspeed.

Written from docs/theory.md (the section numbers below are its sections), not
from the Rust source. It covers exactly the options of
benches/compare/dip.toml and refuses any other:

- b rigid blades on offset flapping hinges (no stops), each with its own
  full flapping equation (F-full, §3.2), coupled to the full rotor-speed
  equation (R-full, §4.2), gravity on;
- the classic quasi-steady blade element, no yawed flow, exact kinematics
  (§5.1-§5.3), with the parametric 360° section (§5.6) and tip loss B;
- uniform induced velocity with the Pitt-Peters lag (§6.3, model 1), its
  initial value solved from Glauert with the blade-element thrust (§6.3);
- Gauss-Legendre stations on [x_c, B] and [B, 1] (§8.2);
- classic fixed-step RK4 in time with dt = dpsi / max(|Omega|, Omega_min),
  capped, the last step shortened to end at the duration; settling
  revolutions at fixed Omega and frozen inputs before t = 0 (§8.1).

The stations are vectorised with NumPy; the blades and the time steps are
plain Python loops. Usage:

    python numpy_rotor.py CONFIG.toml      prints the run's summary and its time
"""

from __future__ import annotations

import math
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Mapping, Optional

import numpy as np

G0 = 9.80665  # standard gravity, m/s² (§1)
DEG = math.pi / 180.0
RPM = 2.0 * math.pi / 60.0


# --------------------------------------------------------------------------
# Configuration
# --------------------------------------------------------------------------

def load_config(path, overrides: Optional[Mapping[str, Any]] = None) -> Dict[str, Any]:
    """Read a TOML configuration, with dotted-key overrides
    ({"maneuver.duration_s": 1.0}) applied on top."""
    with open(path, "rb") as f:
        cfg = tomllib.load(f)
    for key, value in (overrides or {}).items():
        table, name = key.split(".")
        cfg.setdefault(table, {})[name] = value
    return cfg


def _require(cond: bool, what: str) -> None:
    if not cond:
        raise ValueError(f"numpy_rotor does not implement this configuration: {what}")


class Schedule:
    """An input in time with its first two derivatives (§8.1 "Inputs"): a
    constant, or the cosine dip (ease down, hold, ease back up)."""

    def __init__(self, spec, scale: float):
        if isinstance(spec, (int, float)):
            self.dip = None
            self.base = float(spec) * scale
        else:
            _require(set(spec) == {"dip"}, "a schedule other than a number or a dip")
            d = spec["dip"]
            self.dip = True
            self.base = d["base"] * scale
            self.bottom = (d["base"] - d["depth"]) * scale
            self.t0 = d["start_s"]
            self.down = d["down_s"]
            self.hold = d["hold_s"]
            self.up = d["up_s"]

    @staticmethod
    def _ease(a: float, b: float, tau: float, length: float):
        # a + (b - a)(1 - cos(pi tau))/2 and its time derivatives.
        w = math.pi / length
        d = 0.5 * (b - a)
        return (a + d * (1.0 - math.cos(math.pi * tau)),
                d * w * math.sin(math.pi * tau),
                d * w * w * math.cos(math.pi * tau))

    def __call__(self, t: float):
        """(value, rate, acceleration) at time t."""
        if self.dip is None:
            return self.base, 0.0, 0.0
        s = t - self.t0
        if s <= 0.0:
            return self.base, 0.0, 0.0
        if s < self.down:
            return self._ease(self.base, self.bottom, s / self.down, self.down)
        s -= self.down + self.hold
        if s < 0.0:
            return self.bottom, 0.0, 0.0
        if s < self.up:
            return self._ease(self.bottom, self.base, s / self.up, self.up)
        return self.base, 0.0, 0.0


@dataclass
class Model:
    """Everything fixed during a run, in SI units."""

    b: int
    R: float
    c: float
    e: float
    l: float
    Ih: float
    S: float  # first mass moment S_beta = W d_CM / g0
    Mb: float
    Ip: float
    rho_air: float
    g: float
    # parametric section (§5.6)
    a: float
    stall: float
    cd0: float
    cd1: float
    cd2: float
    cd90: float
    # stations: distance from the hinge, weight in d(rho), lift factor (§8.2)
    rho: np.ndarray
    w: np.ndarray
    lift: np.ndarray
    # manoeuvre
    V: float
    shaft: Schedule
    theta0: float
    # numerics
    dpsi: float
    omega_min: float
    dt_max: float
    settle_revs: int
    duration: float
    omega0: float
    psi0: float

    @property
    def disk_area(self) -> float:
        return math.pi * self.R ** 2


def gauss_stations(R: float, e: float, xc: float, B: float, n_lift: int, n_tip: int):
    """Gauss-Legendre nodes on [x_c, B] (lift and drag) and [B, 1] (drag
    only), as distances from the hinge with weights in d(rho) (§8.2)."""
    rho, w, lift = [], [], []
    for n, lo, hi, f in ((n_lift, xc, B, 1.0), (n_tip, B, 1.0, 0.0)):
        if n == 0 or hi <= lo:
            continue
        z, wz = np.polynomial.legendre.leggauss(n)
        x = 0.5 * (hi - lo) * z + 0.5 * (hi + lo)
        rho.append(x * R - e)
        w.append(0.5 * (hi - lo) * wz * R)
        lift.append(np.full(n, f))
    return np.concatenate(rho), np.concatenate(w), np.concatenate(lift)


def build_model(cfg: Dict[str, Any]) -> Model:
    rotor, air, foil = cfg["rotor"], cfg.get("atmosphere", {}), cfg["airfoil"]
    model, num, init, man = cfg.get("model", {}), cfg.get("numerics", {}), cfg["initial"], cfg["maneuver"]
    _require(foil.get("kind") == "parametric", "airfoil.kind other than parametric")
    _require(model.get("flap_equation", "full") == "full", "flap_equation other than full")
    _require(model.get("rotor_speed_equation", "full") == "full", "rotor_speed_equation other than full")
    _require(model.get("inflow") == "pitt-peters", "inflow other than pitt-peters")
    _require(model.get("kinematics", "exact") == "exact", "small-angle kinematics")
    _require(model.get("yawed_flow") is False, "yawed flow")
    _require(not rotor.get("flap_stops", False), "flap stops")
    _require(rotor.get("hub", "articulated") == "articulated", "a teetering hub")
    _require(rotor.get("twist_deg", 0.0) == 0.0, "twist")
    _require(isinstance(man["airspeed_m_s"], (int, float)), "a varying airspeed")
    _require(isinstance(man["collective_deg"], (int, float)), "a varying collective")
    _require(man.get("external_torque_nm", 0.0) == 0.0, "an external torque")
    _require("density_kg_m3" in air, "an ISA atmosphere (give atmosphere.density_kg_m3)")
    for key in ("azimuth_deg", "flap_deg", "flap_rate_deg_s", "induced_velocity_m_s"):
        _require(key not in init or (key != "induced_velocity_m_s" and init[key] == 0.0),
                 f"initial.{key}")

    R, e = rotor["radius_m"], rotor["hinge_offset_m"]
    rho, w, lift = gauss_stations(
        R, e, rotor["root_cutout_m"] / R, rotor.get("tip_loss", 0.97),
        num.get("lift_points", 24), num.get("tip_points", 6))
    omega0 = init["rotor_speed_rpm"] * RPM
    dpsi = num.get("step_deg", 1.0) * DEG
    omega_min = num["min_rotor_speed_rpm"] * RPM if "min_rotor_speed_rpm" in num \
        else max(0.25 * abs(omega0), 1.0)
    return Model(
        b=rotor["blades"], R=R, c=rotor["chord_m"], e=e, l=rotor.get("pivot_distance_m", 0.0),
        Ih=rotor["flap_inertia_kg_m2"], S=rotor["blade_weight_moment_nm"] / G0,
        Mb=rotor["blade_mass_kg"], Ip=rotor["polar_inertia_kg_m2"],
        rho_air=air["density_kg_m3"], g=G0 if model.get("gravity", True) else 0.0,
        a=foil["lift_slope_per_rad"], stall=foil["stall_deg"] * DEG, cd0=foil["cd0"],
        cd1=foil["cd1_per_rad"], cd2=foil["cd2_per_rad2"], cd90=foil["cd90"],
        rho=rho, w=w, lift=lift,
        V=float(man["airspeed_m_s"]), shaft=Schedule(man["shaft_angle_deg"], DEG),
        theta0=man["collective_deg"] * DEG,
        dpsi=dpsi, omega_min=omega_min, dt_max=num.get("max_step_s", dpsi / omega_min),
        settle_revs=num.get("settle_revs", 20), duration=man["duration_s"],
        omega0=omega0, psi0=0.0,
    )


# --------------------------------------------------------------------------
# The model: blade loads (§5) and the equations of motion (§3, §4, §6)
# --------------------------------------------------------------------------

def blade_loads(m: Model, omega, psi, beta, beta_dot, v_i, sa, ca, q):
    """Flap moment M_A, shaft torque Q_n and thrust T_n of one blade (§5.1-§5.3)."""
    sb, cb = math.sin(beta), math.cos(beta)
    sp, cp = math.sin(psi), math.cos(psi)
    V, e, l, r = m.V, m.e, m.l, m.rho
    # §5.1: the velocities at each station, tangential and perpendicular.
    ut = omega * (e + r * cb) + V * ca * sp - q * sp * (l + r * sb)
    up = ((V * sa - v_i) * cb - V * ca * sb * cp - r * beta_dot
          + q * cp * (r + e * cb + l * sb))
    u = np.hypot(ut, up)
    # §5.2: alpha = theta0 + phi, wrapped into (-pi, pi].
    alpha = m.theta0 + np.arctan2(up, ut)
    alpha = np.where(alpha > math.pi, alpha - 2.0 * math.pi, alpha)
    # §5.6: the parametric section, attached below stall, a flat plate above.
    abs_a = np.abs(alpha)
    attached = abs_a <= m.stall
    s2 = np.sin(alpha)
    cl = np.where(attached, m.a * alpha, m.cd90 * s2 * np.cos(alpha)) * m.lift
    cd = np.where(attached, m.cd0 + m.cd1 * abs_a + m.cd2 * alpha * alpha, m.cd0 + m.cd90 * s2 * s2)
    # §5.2: F_P = ½ρcU(c_l U_T + c_d U_P), F_T = ½ρcU(c_l U_P − c_d U_T).
    k = (0.5 * m.rho_air * m.c) * u
    fp = k * (cl * ut + cd * up)
    ft = k * (cl * up - cd * ut)
    # §5.3: the blade integrals.
    wfp = m.w * fp
    flap_moment = float(np.dot(wfp, r))
    torque = float(np.dot(m.w * ft, e + r * cb))
    thrust = cb * float(wfp.sum())
    return flap_moment, torque, thrust


def rhs(m: Model, t: float, x: np.ndarray, hold: bool = False) -> np.ndarray:
    """dx/dt of x = (psi, Omega, v_i, beta_1..b, beta_dot_1..b) (§7).
    With `hold`, Omega is held and the inputs are frozen at t = 0 (settling)."""
    b = m.b
    psi, omega, v_i = x[0], x[1], x[2]
    alpha_s, q, qd = m.shaft(0.0 if hold else t)
    sa, ca = math.sin(alpha_s), math.cos(alpha_s)
    Ih, S, e, l, Mb, g = m.Ih, m.S, m.e, m.l, m.Mb, m.g
    eS = e * S
    J0 = Mb * e * e + 2.0 * eS + Ih
    dx = np.empty_like(x)
    thrust = 0.0
    net_torque = 0.0  # right-hand side of (R-full), §4.2, no Q_ext
    inertia = m.Ip
    for n in range(b):
        psi_n = psi + 2.0 * math.pi * n / b
        beta, beta_dot = x[3 + n], x[3 + b + n]
        M_A, Q_n, T_n = blade_loads(m, omega, psi_n, beta, beta_dot, v_i, sa, ca, q)
        thrust += T_n
        sb, cb = math.sin(beta), math.cos(beta)
        sp, cp = math.sin(psi_n), math.cos(psi_n)
        K = Ih * cb + eS
        J = Mb * e * e + 2.0 * eS * cb + Ih * cb * cb
        # (F-full), §3.2, constant airspeed (V̇ = 0).
        f_n = g * (ca * cb + sa * sb * cp)
        flap = (M_A - K * (omega * omega * sb + 2.0 * omega * q * sp * cb)
                + qd * cp * (Ih + eS * cb)
                - q * q * sb * (eS * cp * cp - Ih * cb * sp * sp)
                - S * f_n
                + S * l * (q * q * cb + qd * sb * cp))
        dx[3 + n] = beta_dot
        dx[3 + b + n] = flap / Ih
        # (R-full), §4.2: this blade's share.
        inertia -= J0 - J
        net_torque += (Q_n
                       + 2.0 * beta_dot * K * (omega * sb + q * sp * cb)
                       - q * q * J * sp * cp
                       + qd * sp * (Ih * sb * cb + eS * sb + l * (S * cb + Mb * e))
                       - g * sa * sp * (Mb * e + S * cb))
    dx[0] = omega
    dx[1] = 0.0 if hold else net_torque / inertia
    # §6.3 model 1: (4R/3π) v̇_i = T/(2ρA) − v_i V', V' = sqrt(u² + (w − v_i)²).
    u_d, w_d = m.V * ca - l * q, m.V * sa
    v_prime = math.hypot(u_d, w_d - v_i)
    dx[2] = (thrust / (2.0 * m.rho_air * m.disk_area) - v_i * v_prime) * (3.0 * math.pi / (4.0 * m.R))
    return dx


def total_thrust(m: Model, t: float, x: np.ndarray) -> float:
    alpha_s, q, _ = m.shaft(t)
    sa, ca = math.sin(alpha_s), math.cos(alpha_s)
    b = m.b
    return sum(blade_loads(m, x[1], x[0] + 2.0 * math.pi * n / b, x[3 + n], x[3 + b + n],
                           x[2], sa, ca, q)[2] for n in range(b))


def glauert_initial_inflow(m: Model, x: np.ndarray) -> float:
    """The v_i that satisfies Glauert, v_i V' = T/(2ρA), with the thrust it
    produces itself at the initial state (§6.1, §6.3 "Initial value"):
    bracket and bisect."""
    alpha_s, q, _ = m.shaft(0.0)
    u_d, w_d = m.V * math.cos(alpha_s) - m.l * q, m.V * math.sin(alpha_s)

    def residual(v: float) -> float:
        y = x.copy()
        y[2] = v
        return v * math.hypot(u_d, w_d - v) - total_thrust(m, 0.0, y) / (2.0 * m.rho_air * m.disk_area)

    scale = abs(m.V) + abs(x[1] * m.R) + 1.0
    lo, hi = -0.05 * scale, 0.05 * scale
    while residual(lo) > 0.0 or residual(hi) < 0.0:
        lo, hi = 2.0 * lo, 2.0 * hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if residual(mid) > 0.0:
            hi = mid
        else:
            lo = mid
        if hi - lo <= 1e-13 * scale:
            break
    return 0.5 * (lo + hi)


# --------------------------------------------------------------------------
# Time integration (§8.1)
# --------------------------------------------------------------------------

def rk4_step(m: Model, t: float, h: float, x: np.ndarray, hold: bool) -> np.ndarray:
    """One classic RK4 step from (t, x): four evaluations of f."""
    k1 = rhs(m, t, x, hold)
    k2 = rhs(m, t + 0.5 * h, x + 0.5 * h * k1, hold)
    k3 = rhs(m, t + 0.5 * h, x + 0.5 * h * k2, hold)
    k4 = rhs(m, t + h, x + h * k3, hold)
    return x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)


def time_step(m: Model, omega: float) -> float:
    return min(m.dpsi / max(abs(omega), m.omega_min), m.dt_max)


def simulate(m: Model) -> Dict[str, np.ndarray]:
    """Run the manoeuvre; returns the history at every step (t = 0 first)."""
    b = m.b
    x = np.zeros(3 + 2 * b)
    x[0], x[1] = m.psi0, m.omega0
    x[2] = glauert_initial_inflow(m, x)

    # Settling: Omega held, inputs frozen at t = 0 (§8.1).
    h = time_step(m, x[1])
    n_settle = round(m.settle_revs * 2.0 * math.pi / (abs(x[1]) * h)) if m.settle_revs else 0
    for k in range(n_settle):
        x = rk4_step(m, k * h, h, x, True)
    x[0] %= 2.0 * math.pi

    t, end = 0.0, m.duration
    ts, xs = [t], [x]
    while t < end * (1.0 - 1e-14):
        h = time_step(m, x[1])
        last = t + h > end * (1.0 - 1e-12)
        if last:
            h = end - t
        x = rk4_step(m, t, h, x, False)
        t = end if last or t + h >= end * (1.0 - 1e-12) else t + h
        ts.append(t)
        xs.append(x)
    X = np.array(xs)
    return {
        "t_s": np.array(ts),
        "azimuth_rad": X[:, 0],
        "rotor_speed_rpm": X[:, 1] / RPM,
        "induced_velocity_m_s": X[:, 2],
        "beta_deg": X[:, 3:3 + b] / DEG,
        "beta_dot_deg_s": X[:, 3 + b:] / DEG,
        "settle_steps": n_settle,
    }


def run(path, overrides: Optional[Mapping[str, Any]] = None) -> Dict[str, Any]:
    """Load, build and simulate; the history with the wall time it took."""
    start = time.perf_counter()
    history = simulate(build_model(load_config(path, overrides)))
    history["wall_s"] = time.perf_counter() - start
    return history


def main(argv) -> int:
    if len(argv) != 2:
        print(__doc__)
        return 2
    h = run(Path(argv[1]))
    rpm = h["rotor_speed_rpm"]
    i = int(np.argmin(rpm))
    print(f"numpy_rotor: {len(rpm) - 1} steps after {h['settle_steps']} settling steps, "
          f"{h['wall_s']:.2f} s")
    print(f"  rotor speed: min {rpm[i]:.4f} rpm at t = {h['t_s'][i]:.4f} s, final {rpm[-1]:.4f} rpm")
    print(f"  flap of blade 1: {h['beta_deg'][:, 0].min():.4f}° to {h['beta_deg'][:, 0].max():.4f}°")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
