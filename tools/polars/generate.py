#!/usr/bin/env python3
"""Generate autorotor's shipped 360-degree airfoil polars.

For each section and Reynolds number:

1. Attached flow, -25..25 deg in 0.5 deg steps: NeuralFoil (model size
   MODEL_SIZE, n_crit = 9, incompressible) on the section coordinates that
   AeroSandbox ships (its airfoil database / NACA generator), in two surface
   states (SURFACES): "smooth" (free transition) and "rough" (transition
   fixed at 5 % chord on both surfaces; see ROUGH_XTR for why).
2. Beyond stall, to +-180 deg: the post-stall / reverse-flow model below, which
   is the same model as `autorotor_core::airfoil::extend` (see extend.rs for
   the equations; keep the two in step).

Writes crates/autorotor-core/data/airfoils/<name>.csv (smooth) and
<name>_rough.csv (rough) in the project's CSV format (columns re, alpha_deg,
cl, cd, cm; '#' provenance header).

Usage:
    python3 tools/polars/generate.py            # (re)write all sections
    python3 tools/polars/generate.py naca0012   # one section
    python3 tools/polars/generate.py --check    # compare with the committed files
    python3 tools/polars/generate.py --date 2025-01-31   # date written in the header

Needs only the installed packages (tools/polars/requirements.txt); NeuralFoil's
network weights and AeroSandbox's coordinates ship inside the packages, so no
network access is needed. Output is deterministic (fixed formatting) apart from
the date line, which --check ignores.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import hashlib
import math
import os
import platform
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
OUT_DIR = REPO / "crates" / "autorotor-core" / "data" / "airfoils"

# --- settings (recorded in every file header) --------------------------------
MODEL_SIZE = "xxxlarge"  # NeuralFoil's largest network; speed is irrelevant here
N_CRIT = 9.0  # e^9 transition ("average wind tunnel"), NeuralFoil's default
XTR = 1.0  # free transition on both surfaces
# Rough surface: transition fixed at 5 % chord on both surfaces. NACA "standard
# roughness" (Abbott & von Doenhoff, Theory of Wing Sections, sec. 7.4, as we recall
# it: 0.011 in carborundum grains thinly covering a surface length of 0.08c from the
# leading edge on both surfaces of a 24 in chord model) trips the boundary layer
# between the leading edge and 8 % chord; eroded, painted, bug-fouled and
# fabric-and-wood blades likewise run turbulent from near the nose. 5 % chord is the
# fixed-transition location XFOIL-type analyses commonly use for such "rough"
# blades, and the most forward trip at which NeuralFoil stays confident: with the
# trip at 5 % its analysis_confidence is 0.8-1.0 in attached flow (to ~12 deg) at
# every Re, while at 1-3 % chord it drops to 0.05-0.4 beyond ~8 deg (measured with
# neuralfoil 0.3.3, xxxlarge). What it then predicts for NACA 0012 (c_d,min; c_l,max):
# Re 2e6 0.0097 (smooth 0.0052); 1.57 (1.57); Re 6e6 0.0080 (0.0051); 1.80 (1.79).
# Published standard-roughness values for NACA 0012 (our recollection of Abbott &
# von Doenhoff's Appendix IV, not checked against the book here): c_d,min about
# 0.0100-0.0110 at Re 3-6e6, c_l,max about 1.2-1.4 against 1.5-1.6 smooth. So the
# trip gives most of the roughness drag (c_d,min 10-25 % short of the measured values
# at Re 3-6e6: it does not add the grit's own drag) but not the loss of c_l,max,
# which comes from the grit thickening the boundary layer, an effect a transition
# model does not represent. Moving the trip to 2 % raises c_d,min by only 3 %.
# README.md says the same.
ROUGH_XTR = 0.05
SURFACES = {"smooth": XTR, "rough": ROUGH_XTR}
# 1e4-4e4: the retreating/inboard stations of the 3 ft model (Re 2-5e4) see
# laminar-separation drag; 3e4 and 4e4 because NeuralFoil's smooth polars change
# fastest there (lift slope 1.4/rad at 2e4, 5.8/rad at 4e4 for NACA 0012).
REYNOLDS = [1e4, 2e4, 3e4, 4e4, 5e4, 1e5, 2e5, 3.6e5, 7e5, 1e6, 2e6, 5e6, 1e7]
ATTACHED_MAX_DEG = 25.0  # NeuralFoil evaluated on [-25, 25]
ATTACHED_STEP_DEG = 0.5
OUTER_STEP_DEG = 1.0

# Post-stall / reverse-flow model parameters (defaults of ExtensionOptions).
CD_MAX = 2.0  # broadside (90 deg) drag: 2-D flat plate (Hoerner ~1.98; Viterna AR -> inf: 2.01)
BLEND_DEG = 5.0  # smoothstep blend from the stall angle into the model
FLAT_PLATE_DEG = 45.0  # Viterna's stall terms fade out by here (from 0 and from 180 deg)
REVERSE_LIFT_SLOPE_PER_RAD = 0.7 * 2.0 * math.pi  # trailing edge first: 0.7 x thin airfoil
REVERSE_STALL_DEG = 10.0  # sharp (trailing) edge leading: early stall
REVERSE_CD_INCREMENT = 0.018  # cd(180) = cd_min + this (base drag of the blunt rear edge)


@dataclass(frozen=True)
class Section:
    name: str  # file name and library name
    title: str
    asb_name: str  # aerosandbox.Airfoil name
    symmetric: bool
    note: str


SECTIONS = [
    Section("naca0012", "NACA 0012", "naca0012", True, "12% symmetric NACA 4-digit section"),
    Section("naca0015", "NACA 0015", "naca0015", True, "15% symmetric NACA 4-digit section"),
    Section(
        "goe429",
        "Goettingen 429",
        "goe429",
        False,
        "Goettingen 429 (UIUC coordinates goe429.dat; ~11.4% thick, nearly symmetric, "
        "camber ~0.2%); the section of the 6 ft model rotor and the PCA-2",
    ),
    Section(
        "naca8h12",
        "NACA 8-H-12",
        "n8h12",
        False,
        "NACA 8-H-12 (UIUC coordinates n8h12.dat, 37 points; ~12% thick, camber ~3.5% "
        "at 30% chord, nearly flat lower surface, slight trailing-edge reflex); the "
        "usual section of extruded two-blade gyroplane rotors (autogyro-8m4 preset)",
    ),
]


# --- post-stall model (mirrors crates/autorotor-core/src/airfoil/extend.rs) --
def smoothstep(t: float) -> float:
    t = min(max(t, 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


def fade(b: float, b_stall: float) -> float:
    """Weight of Viterna's stall terms: 1 at stall, 0 from FLAT_PLATE_DEG on."""
    b_flat = math.radians(FLAT_PLATE_DEG)
    if b_flat <= b_stall:
        return 1.0
    return 1.0 - smoothstep((b - b_stall) / (b_flat - b_stall))


@dataclass
class Anchor:
    alpha_rad: float
    cl: float
    cd: float
    cm: float


class Extension:
    """The 360-degree model around one attached-flow polar (alpha in rad)."""

    def __init__(self, alpha_rad, cl, cd, cm):
        self.a = np.asarray(alpha_rad, dtype=float)
        self.cl = np.asarray(cl, dtype=float)
        self.cd = np.asarray(cd, dtype=float)
        self.cm = np.asarray(cm, dtype=float)
        n = len(self.a)
        # Stall: first local cl maximum at alpha > 0, first local minimum at alpha < 0.
        i_pos = n - 1
        for i in range(1, n - 1):
            if self.a[i] > 0.0 and self.cl[i] >= self.cl[i - 1] and self.cl[i] > self.cl[i + 1]:
                i_pos = i
                break
        i_neg = 0
        for i in range(n - 2, 0, -1):
            if self.a[i] < 0.0 and self.cl[i] <= self.cl[i + 1] and self.cl[i] < self.cl[i - 1]:
                i_neg = i
                break
        self.pos = Anchor(self.a[i_pos], self.cl[i_pos], self.cd[i_pos], self.cm[i_pos])
        self.neg = Anchor(self.a[i_neg], self.cl[i_neg], self.cd[i_neg], self.cm[i_neg])
        blend = math.radians(BLEND_DEG)
        self.end_pos = min(self.pos.alpha_rad + blend, self.a[-1])
        self.end_neg = max(self.neg.alpha_rad - blend, self.a[0])
        inside = (self.a >= self.neg.alpha_rad) & (self.a <= self.pos.alpha_rad)
        self.cd_180 = float(self.cd[inside].min()) + REVERSE_CD_INCREMENT

    def data(self, alpha):
        return (
            float(np.interp(alpha, self.a, self.cl)),
            float(np.interp(alpha, self.a, self.cd)),
            float(np.interp(alpha, self.a, self.cm)),
        )

    def forward(self, alpha, anchor: Anchor):
        """Viterna-Corrigan, |alpha| in [stall, 90 deg], on the anchor's side."""
        s = 1.0 if alpha >= 0.0 else -1.0
        b = abs(alpha)
        bs = abs(anchor.alpha_rad)
        lift_s = s * anchor.cl
        sin_s, cos_s = math.sin(bs), math.cos(bs)
        a2 = (lift_s - CD_MAX * sin_s * cos_s) * sin_s / (cos_s * cos_s)
        b2 = (anchor.cd - CD_MAX * sin_s * sin_s) / cos_s
        sb, cb = math.sin(b), math.cos(b)
        f = fade(b, bs)
        cl = s * (CD_MAX * sb * cb + f * a2 * cb * cb / sb)
        cd = CD_MAX * sb * sb + f * b2 * cb
        cn_s = anchor.cl * math.cos(anchor.alpha_rad) + anchor.cd * math.sin(anchor.alpha_rad)
        offset = anchor.cm + cn_s * bs / (2.0 * math.pi)
        cn = cl * math.cos(alpha) + cd * math.sin(alpha)
        cm = -cn * b / (2.0 * math.pi) + offset * (0.5 * math.pi - b) / (0.5 * math.pi - bs)
        return cl, cd, cm

    def reverse(self, alpha):
        """Trailing edge first, |alpha| in [90, 180] deg."""
        s = 1.0 if alpha >= 0.0 else -1.0
        b = abs(alpha)
        g = math.pi - b
        gs = math.radians(REVERSE_STALL_DEG)
        a_r = REVERSE_LIFT_SLOPE_PER_RAD
        if g <= gs:
            lift = a_r * g
        else:
            sin_s, cos_s = math.sin(gs), math.cos(gs)
            a2 = (a_r * gs - CD_MAX * sin_s * cos_s) * sin_s / (cos_s * cos_s)
            sg, cg = math.sin(g), math.cos(g)
            lift = CD_MAX * sg * cg + fade(g, gs) * a2 * cg * cg / sg
        cl = -s * lift
        cd = CD_MAX * math.sin(g) ** 2 + self.cd_180 * math.cos(g)
        cn = cl * math.cos(alpha) + cd * math.sin(alpha)
        cm = -cn * b / (2.0 * math.pi)
        return cl, cd, cm

    def model(self, alpha):
        if abs(alpha) <= 0.5 * math.pi:
            return self.forward(alpha, self.pos if alpha >= 0.0 else self.neg)
        return self.reverse(alpha)

    def __call__(self, alpha):
        if self.neg.alpha_rad <= alpha <= self.pos.alpha_rad:
            return self.data(alpha)
        if self.pos.alpha_rad < alpha < self.end_pos:
            w = smoothstep((alpha - self.pos.alpha_rad) / (self.end_pos - self.pos.alpha_rad))
        elif self.end_neg < alpha < self.neg.alpha_rad:
            w = smoothstep((self.neg.alpha_rad - alpha) / (self.neg.alpha_rad - self.end_neg))
        else:
            return self.model(alpha)
        d, m = self.data(alpha), self.model(alpha)
        return tuple((1.0 - w) * x + w * y for x, y in zip(d, m))


# --- generation ---------------------------------------------------------------
def grid_deg():
    n_att = int(round(ATTACHED_MAX_DEG / ATTACHED_STEP_DEG))
    inner = [i * ATTACHED_STEP_DEG for i in range(-n_att, n_att + 1)]
    n_out = int(round(180.0 / OUTER_STEP_DEG))
    k0 = int(round(ATTACHED_MAX_DEG / OUTER_STEP_DEG)) + 1
    outer = [k * OUTER_STEP_DEG for k in range(k0, n_out + 1)]
    return [-x for x in reversed(outer)] + inner + outer


def fmt(x: float, digits: int) -> str:
    s = f"{x:.{digits}f}"
    if s.startswith("-") and float(s) == 0.0:
        s = s[1:]
    return s


def sha256_short(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()[:16]


def generate(section: Section, surface: str, date: str) -> str:
    import aerosandbox as asb
    import neuralfoil as nf

    af = asb.Airfoil(section.asb_name)
    coords = np.asarray(af.coordinates, dtype=float)
    weights = Path(nf.__file__).parent / "nn_weights_and_biases" / f"nn-{MODEL_SIZE}.npz"
    n_att = int(round(ATTACHED_MAX_DEG / ATTACHED_STEP_DEG))
    att_deg = np.array([i * ATTACHED_STEP_DEG for i in range(-n_att, n_att + 1)])
    grid = grid_deg()

    xtr = SURFACES[surface]
    rows = []
    stall_notes = []
    conf_notes = []
    for re in REYNOLDS:
        out = nf.get_aero_from_airfoil(
            af,
            alpha=att_deg,
            Re=re,
            n_crit=N_CRIT,
            xtr_upper=xtr,
            xtr_lower=xtr,
            model_size=MODEL_SIZE,
        )
        cl = np.asarray(out["CL"], dtype=float)
        cd = np.asarray(out["CD"], dtype=float)
        cm = np.asarray(out["CM"], dtype=float)
        conf = np.asarray(out["analysis_confidence"], dtype=float)
        if section.symmetric:
            # Exact symmetry: odd part of cl and cm, even part of cd.
            cl = 0.5 * (cl - cl[::-1])
            cm = 0.5 * (cm - cm[::-1])
            cd = 0.5 * (cd + cd[::-1])
        ext = Extension(np.radians(att_deg), cl, cd, cm)
        stall_notes.append(
            f"{int(re)}: {fmt(math.degrees(ext.neg.alpha_rad), 1)}/"
            f"{fmt(math.degrees(ext.pos.alpha_rad), 1)}"
        )
        inside = (att_deg >= math.degrees(ext.neg.alpha_rad)) & (
            att_deg <= math.degrees(ext.pos.alpha_rad)
        )
        conf_notes.append(f"{int(re)}: {conf[inside].min():.2f}")
        values = {}
        for a_deg in grid:
            if not (section.symmetric and a_deg < 0.0):
                values[a_deg] = ext(math.radians(a_deg))
        if section.symmetric:
            for a_deg in grid:
                if a_deg < 0.0:
                    c = values[-a_deg]
                    values[a_deg] = (-c[0], c[1], -c[2])
        if section.symmetric:
            values[0.0] = (0.0, values[0.0][1], 0.0)
            values[-180.0] = (0.0, values[180.0][1], 0.0)
            values[180.0] = (0.0, values[180.0][1], 0.0)
        for a_deg in grid:
            c = values[a_deg]
            rows.append(
                f"{int(re)},{fmt(a_deg, 1)},{fmt(c[0], 6)},{fmt(c[1], 6)},{fmt(c[2], 6)}"
            )

    import aerosandbox
    import neuralfoil

    header = [
        f"autorotor shipped airfoil polars: {section.title} ({section.note}), "
        f"{surface} surface",
        "generator: tools/polars/generate.py (regenerate: python3 tools/polars/generate.py; "
        "see tools/polars/README.md)",
        f"date: {date}",
        f"software: python {platform.python_version()}, neuralfoil {neuralfoil.__version__}, "
        f"aerosandbox {aerosandbox.__version__}, numpy {np.__version__}",
        f"coordinates: aerosandbox.Airfoil(\"{section.asb_name}\"), {len(coords)} points, "
        f"sha256(float64 bytes)[:16] = {sha256_short(coords.tobytes())}",
        f"attached flow: NeuralFoil model_size={MODEL_SIZE} "
        f"(weights nn-{MODEL_SIZE}.npz sha256[:16] = {sha256_short(weights.read_bytes())}), "
        f"n_crit={N_CRIT:g}, xtr_upper=xtr_lower={xtr:g} "
        + (
            "(free transition)"
            if surface == "smooth"
            else f"(transition fixed at {100 * xtr:g} % chord on both surfaces)"
        )
        + ", incompressible "
        f"(Mach 0), alpha -{ATTACHED_MAX_DEG:g}..{ATTACHED_MAX_DEG:g} deg step "
        f"{ATTACHED_STEP_DEG:g} deg"
        + ("; symmetrised (cl, cm odd; cd even)" if section.symmetric else ""),
        "post-stall: Viterna-Corrigan from the stall angle (first cl maximum above 0 deg, "
        "first minimum below), anchored at the polar's stall values, its stall terms "
        f"(A2, B2) fading smoothly to a flat plate by {FLAT_PLATE_DEG:g} deg; "
        f"cd_max={CD_MAX:g}, smoothstep blend over {BLEND_DEG:g} deg after stall; "
        "cm from a centre of pressure moving linearly from c/4 (0 deg) to c/2 (90 deg), "
        "offset to the stall cm and fading to 0 at 90 deg",
        "reverse flow (|alpha| > 90 deg, trailing edge first): "
        f"cl = -sign(alpha) {REVERSE_LIFT_SLOPE_PER_RAD:.6f}/rad (180 deg - |alpha|) up to "
        f"{REVERSE_STALL_DEG:g} deg from 180, then Viterna-Corrigan (fading likewise); "
        f"cd = cd_max sin^2 + cd_180 cos, cd_180 = cd_min + {REVERSE_CD_INCREMENT:g}; "
        "centre of pressure to 3c/4 at 180 deg; cl(+-180) = 0",
        f"surface: {surface}: "
        + (
            "smooth surface, free transition (e^n, n_crit above)"
            if surface == "smooth"
            else f"rough: transition fixed at x/c = {xtr:g} on both surfaces, standing for "
            "NACA standard roughness (grit from the leading edge to 0.08c) and eroded, "
            "painted or fabric-and-wood blades; a trip only: the drag rises toward the "
            "standard-roughness values, c_l,max is not reduced (see tools/polars/README.md)"
        ),
        "stall angles (deg, negative/positive) by Re: " + "; ".join(stall_notes),
        "NeuralFoil analysis_confidence (minimum between the stall angles) by Re: "
        + "; ".join(conf_notes),
        "same model as autorotor_core::airfoil::extend::extend_to_360 (ExtensionOptions "
        "defaults); grid 0.5 deg within +-25 deg, 1 deg outside",
        "columns: re (Reynolds number), alpha_deg, cl, cd, cm (about the quarter chord)",
        "license: generated by the autorotor project; same license as the project",
    ]
    lines = [f"# {h}" for h in header]
    lines.append("re,alpha_deg,cl,cd,cm")
    lines.extend(rows)
    return "\n".join(lines) + "\n"


def strip_date(text: str) -> str:
    return "\n".join(line for line in text.splitlines() if not line.startswith("# date: "))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sections", nargs="*", help="section names (default: all)")
    parser.add_argument("--check", action="store_true", help="compare with committed files")
    parser.add_argument("--date", help="date for the header (default: SOURCE_DATE_EPOCH or today)")
    parser.add_argument("--out", type=Path, default=OUT_DIR, help="output directory")
    args = parser.parse_args(argv)

    if args.date:
        date = args.date
    elif "SOURCE_DATE_EPOCH" in os.environ:
        date = _dt.datetime.fromtimestamp(
            int(os.environ["SOURCE_DATE_EPOCH"]), tz=_dt.timezone.utc
        ).date().isoformat()
    else:
        date = _dt.date.today().isoformat()

    by_name = {s.name: s for s in SECTIONS}
    wanted = args.sections or [s.name for s in SECTIONS]
    unknown = [n for n in wanted if n not in by_name]
    if unknown:
        print(f"unknown section(s): {', '.join(unknown)}; known: {', '.join(by_name)}",
              file=sys.stderr)
        return 2

    status = 0
    for name, surface in [(n, s) for n in wanted for s in SURFACES]:
        text = generate(by_name[name], surface, date)
        suffix = "" if surface == "smooth" else f"_{surface}"
        path = args.out / f"{name}{suffix}.csv"
        if args.check:
            old = path.read_text() if path.exists() else ""
            if strip_date(old) == strip_date(text):
                print(f"{path}: up to date")
            else:
                print(f"{path}: differs from a fresh generation", file=sys.stderr)
                status = 1
        else:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            print(f"wrote {path} ({len(text)} bytes)")
    return status


if __name__ == "__main__":
    sys.exit(main())
