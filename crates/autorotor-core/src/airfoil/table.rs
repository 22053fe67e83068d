//! 360° airfoil section tables: `cl`, `cd`, `cm` against angle of attack at one or more
//! Reynolds numbers.
//!
//! Conventions (SI, angles in radians):
//! - Any finite α is first wrapped into (−π, π] (only when it lies outside):
//!   α ← α − 2π·⌈(α − π)/2π⌉.
//! - Within one polar, piecewise-linear in α: for αᵢ ≤ α < αᵢ₊₁,
//!   c(α) = cᵢ + (cᵢ₊₁ − cᵢ)/(αᵢ₊₁ − αᵢ)·(α − αᵢ), so grid points return the stored values
//!   exactly.
//! - Between the two polars that bracket Re, linear in ln Re:
//!   c = c_lo + w·(c_hi − c_lo), w = (ln Re − ln Re_lo)/(ln Re_hi − ln Re_lo).
//!   Outside the table's Re range the nearest polar is used as is (held constant, no
//!   extrapolation); Re ≤ 0 or NaN uses the lowest polar.
//! - Every polar must span exactly −180°..=+180° (within 1e-9 rad) with equal values at both
//!   ends (within 1e-6), so the coefficients are continuous across the ±180° seam. Nothing is
//!   clamped silently: a table that does not cover the circle is rejected.
//! - A symmetric section may be given on 0°..=180° only, with `mirror = true`; the negative
//!   side is cl(−α) = −cl(α), cd(−α) = cd(α), cm(−α) = −cm(α).
//!
//! Lookup (allocation- and division-free): all polars are sampled onto the union of their α
//! grids (their own points keep their exact values; added points lie on the same straight
//! segments, so each polar's piecewise-linear curve is unchanged), and a uniform bucket index
//! over [−π, π] maps α to the last grid point at or before the bucket start, followed by a
//! short forward scan. One search then serves every Re; per-point slopes, ln Re and
//! 1/Δ ln Re are precomputed. The Re interval is found the same way: a uniform bucket index
//! over the table's ln Re range, then a short forward scan.

use std::f64::consts::{PI, TAU};
use std::fmt;

use super::{AirfoilError, Coefficients};

/// Tolerance on the ends of the α range (rad).
const ALPHA_TOL_RAD: f64 = 1e-9;
/// Absolute tolerance on cl, cd, cm across the ±180° seam (and the mirror planes).
const SEAM_TOL: f64 = 1e-6;
/// Bucket count bounds for the α index.
const MIN_BUCKETS: usize = 1440;
const MAX_BUCKETS: usize = 1 << 13;
/// Bucket starts are taken this far below the exact bucket edge, so that rounding in the
/// bucket computation can never place the scan start after the right segment.
const BUCKET_EDGE_MARGIN_RAD: f64 = 1e-12;
/// Bucket count of the ln Re index (uniform over the table's ln Re range).
const RE_BUCKETS: usize = 64;
/// Re bucket starts are taken this far below the exact edge in ln Re (far more than the
/// few ulp of [`FastLn`]), so that the scan never starts after the right interval.
const RE_BUCKET_EDGE_MARGIN: f64 = 1e-9;

/// One polar: coefficients against angle of attack at one Reynolds number.
#[derive(Clone, Debug, PartialEq)]
pub struct PolarAtRe {
    /// Reynolds number (> 0).
    pub reynolds: f64,
    /// Angles of attack (rad), strictly increasing.
    pub alpha_rad: Vec<f64>,
    /// Lift coefficient at each angle.
    pub cl: Vec<f64>,
    /// Drag coefficient at each angle (≥ 0).
    pub cd: Vec<f64>,
    /// Pitching-moment coefficient at each angle (zeros when not given).
    pub cm: Vec<f64>,
}

/// One polar's values at one grid point, with the slopes (per radian) of the segment that
/// starts there; the last grid point has zero slopes, so α at or beyond it returns its values.
#[derive(Clone, Copy, Debug)]
struct Node {
    cl: f64,
    cd: f64,
    cm: f64,
    dcl_per_rad: f64,
    dcd_per_rad: f64,
    dcm_per_rad: f64,
}

impl Node {
    #[inline(always)]
    fn eval(&self, d_rad: f64) -> Coefficients {
        Coefficients {
            cl: self.cl + self.dcl_per_rad * d_rad,
            cd: self.cd + self.dcd_per_rad * d_rad,
            cm: self.cm + self.dcm_per_rad * d_rad,
        }
    }
}

/// A 360° airfoil table at one or more Reynolds numbers (see the module docs for the
/// interpolation rules).
#[derive(Clone)]
pub struct AirfoilTable {
    name: String,
    /// Sorted by Reynolds number, ascending.
    polars: Vec<PolarAtRe>,
    /// Union of the polars' α grids (rad), followed by a NaN sentinel that stops scans.
    grid_alpha_rad: Vec<f64>,
    /// `nodes[i * n_polars + j]`: polar j at `grid_alpha_rad[i]`.
    nodes: Vec<Node>,
    /// For bucket k (starting at −π + k·h), the last grid index at or before its start.
    bucket_start: Vec<u32>,
    inv_bucket_width_rad: f64,
    /// Reynolds numbers of the polars, ascending.
    reynolds: Vec<f64>,
    reynolds_min: f64,
    reynolds_max: f64,
    /// `re_intervals[j]`: between polars j and j + 1.
    re_intervals: Vec<ReInterval>,
    /// ln Re and the Re bucket index (boxed: the table stays small).
    re_index: Box<ReIndex>,
}

/// Precomputed data of the Re interval between polars j and j + 1.
#[derive(Clone, Copy, Debug)]
struct ReInterval {
    /// Re of polar j + 1.
    reynolds_hi: f64,
    /// ln Re of polar j (by [`FastLn`], so that w = 0 exactly at the polar's own Re).
    ln_reynolds_lo: f64,
    /// 1 / (ln Re_{j+1} − ln Re_j).
    inv_dln_reynolds: f64,
}

/// The Re side of the lookup: the logarithm, and a uniform bucket index over ln Re.
#[derive(Clone)]
struct ReIndex {
    fast_ln: FastLn,
    /// ln Re of the lowest polar (by [`FastLn`]).
    ln_reynolds_min: f64,
    /// 1/h of the Re buckets.
    inv_bucket_width: f64,
    /// For Re bucket k (starting at ln Re_min + k·h), the last interval at or before its
    /// start (unused with a single polar).
    bucket_start: [u32; RE_BUCKETS],
}

impl fmt::Debug for AirfoilTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("AirfoilTable")
            .field("name", &self.name)
            .field("reynolds", &self.reynolds)
            .field(
                "points",
                &self
                    .polars
                    .iter()
                    .map(|p| p.alpha_rad.len())
                    .collect::<Vec<_>>(),
            )
            .finish_non_exhaustive()
    }
}

impl AirfoilTable {
    /// Validates the polars and builds the table (polars may be given in any Re order).
    ///
    /// With `mirror = true` each polar must span exactly 0°..=180° and is mirrored onto the
    /// negative side; otherwise each must span −180°..=+180°. See the module docs.
    pub fn new(
        name: impl Into<String>,
        polars: Vec<PolarAtRe>,
        mirror: bool,
    ) -> Result<AirfoilTable, AirfoilError> {
        let name = name.into();
        match Self::build(&name, polars, mirror) {
            Ok(table) => Ok(table),
            Err(message) => Err(AirfoilError::Invalid {
                source_name: name,
                message,
            }),
        }
    }

    fn build(name: &str, polars: Vec<PolarAtRe>, mirror: bool) -> Result<AirfoilTable, String> {
        if polars.is_empty() {
            return Err("no polars given (need at least one Reynolds number)".to_string());
        }
        let mut full = Vec::with_capacity(polars.len());
        for polar in polars {
            check_basic(&polar)?;
            let polar = if mirror { mirror_polar(polar)? } else { polar };
            check_coverage(&polar)?;
            check_seam(&polar)?;
            full.push(polar);
        }
        full.sort_by(|a, b| a.reynolds.total_cmp(&b.reynolds));
        for pair in full.windows(2) {
            if pair[0].reynolds == pair[1].reynolds {
                return Err(format!(
                    "Reynolds number {} is given twice; each polar needs a distinct Re",
                    pair[0].reynolds
                ));
            }
        }

        // Union grid and every polar sampled on it.
        let mut grid_alpha_rad: Vec<f64> = full.iter().flat_map(|p| p.alpha_rad.clone()).collect();
        grid_alpha_rad.sort_by(f64::total_cmp);
        grid_alpha_rad.dedup();
        let n_grid = grid_alpha_rad.len();
        if n_grid >= u32::MAX as usize {
            return Err(format!("too many angles of attack ({n_grid})"));
        }
        let n_polars = full.len();
        let samples: Vec<[Vec<f64>; 3]> = full.iter().map(|p| sample(p, &grid_alpha_rad)).collect();
        let mut nodes = Vec::with_capacity(n_grid * n_polars);
        for i in 0..n_grid {
            for (j, [cl, cd, cm]) in samples.iter().enumerate() {
                let (dcl, dcd, dcm) = if i + 1 < n_grid {
                    let inv_dalpha = 1.0 / (grid_alpha_rad[i + 1] - grid_alpha_rad[i]);
                    (
                        (cl[i + 1] - cl[i]) * inv_dalpha,
                        (cd[i + 1] - cd[i]) * inv_dalpha,
                        (cm[i + 1] - cm[i]) * inv_dalpha,
                    )
                } else {
                    (0.0, 0.0, 0.0)
                };
                if !(dcl.is_finite() && dcd.is_finite() && dcm.is_finite()) {
                    return Err(format!(
                        "{}: slope after α = {} is not finite (angles too close together)",
                        re_label(full[j].reynolds),
                        fmt_deg(grid_alpha_rad[i])
                    ));
                }
                nodes.push(Node {
                    cl: cl[i],
                    cd: cd[i],
                    cm: cm[i],
                    dcl_per_rad: dcl,
                    dcd_per_rad: dcd,
                    dcm_per_rad: dcm,
                });
            }
        }

        // Buckets no wider than the finest grid spacing where possible (then one scan step
        // suffices), within [MIN_BUCKETS, MAX_BUCKETS].
        let min_spacing_rad = grid_alpha_rad
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(TAU, f64::min);
        let n_buckets = ((TAU / min_spacing_rad).ceil() as usize).clamp(MIN_BUCKETS, MAX_BUCKETS);
        let bucket_width_rad = TAU / n_buckets as f64;
        let mut bucket_start = Vec::with_capacity(n_buckets);
        let mut i = 0usize;
        for k in 0..n_buckets {
            let edge_rad = -PI + k as f64 * bucket_width_rad - BUCKET_EDGE_MARGIN_RAD;
            while i + 1 < n_grid && grid_alpha_rad[i + 1] <= edge_rad {
                i += 1;
            }
            bucket_start.push(i as u32); // n_grid < u32::MAX checked above
        }
        // NaN compares false, so scans never step onto the sentinel.
        grid_alpha_rad.push(f64::NAN);

        let reynolds: Vec<f64> = full.iter().map(|p| p.reynolds).collect();
        let fast_ln = FastLn::new();
        let re_intervals: Vec<ReInterval> = reynolds
            .windows(2)
            .map(|w| {
                let (ln_lo, ln_hi) = (fast_ln.ln(w[0]), fast_ln.ln(w[1]));
                ReInterval {
                    reynolds_hi: w[1],
                    ln_reynolds_lo: ln_lo,
                    inv_dln_reynolds: 1.0 / (ln_hi - ln_lo),
                }
            })
            .collect();
        // The ln Re bucket index: for each bucket, the intervals wholly below its start.
        let ln_reynolds_min = fast_ln.ln(reynolds[0]);
        let re_bucket_width =
            (fast_ln.ln(reynolds[n_polars - 1]) - ln_reynolds_min) / RE_BUCKETS as f64;
        let re_bucket_start = std::array::from_fn(|k| {
            let edge = ln_reynolds_min + k as f64 * re_bucket_width - RE_BUCKET_EDGE_MARGIN;
            re_intervals
                .iter()
                .filter(|r| fast_ln.ln(r.reynolds_hi) <= edge)
                .count() as u32
        });
        Ok(AirfoilTable {
            name: name.to_string(),
            polars: full,
            grid_alpha_rad,
            nodes,
            bucket_start,
            inv_bucket_width_rad: n_buckets as f64 / TAU,
            reynolds_min: reynolds[0],
            reynolds_max: reynolds[n_polars - 1],
            reynolds,
            re_intervals,
            re_index: Box::new(ReIndex {
                fast_ln,
                ln_reynolds_min,
                inv_bucket_width: 1.0 / re_bucket_width,
                bucket_start: re_bucket_start,
            }),
        })
    }

    /// Table name (as given to [`AirfoilTable::new`]).
    /// The same table with `delta_cd` added to the drag coefficient at every
    /// angle and Reynolds number (a drag-level setting: the paper's theory
    /// for the 3 ft model assumed c_d0,min = 0.016, above smooth-section data).
    /// Errors if a drag coefficient would become negative.
    pub fn with_drag_offset(&self, delta_cd: f64) -> Result<AirfoilTable, AirfoilError> {
        let polars = self
            .polars
            .iter()
            .map(|p| PolarAtRe {
                cd: p.cd.iter().map(|cd| cd + delta_cd).collect(),
                ..p.clone()
            })
            .collect();
        AirfoilTable::new(self.name.clone(), polars, false)
    }

    /// The smallest drag coefficient of the polar nearest (in ln Re) to `reynolds`.
    pub fn minimum_drag(&self, reynolds: f64) -> f64 {
        let nearest = self
            .polars
            .iter()
            .min_by(|a, b| {
                (a.reynolds / reynolds)
                    .ln()
                    .abs()
                    .total_cmp(&(b.reynolds / reynolds).ln().abs())
            })
            .expect("a table has at least one polar");
        nearest.cd.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// The name given to [`AirfoilTable::new`] (used in messages and descriptions).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The full-circle polars (after mirroring), sorted by Reynolds number ascending.
    pub fn polars(&self) -> &[PolarAtRe] {
        &self.polars
    }

    /// Lowest and highest Reynolds numbers in the table.
    pub fn reynolds_range(&self) -> (f64, f64) {
        (self.reynolds_min, self.reynolds_max)
    }

    /// Section coefficients at angle of attack `alpha_rad` (any finite angle; wrapped into
    /// (−π, π]) and Reynolds number `reynolds`.
    ///
    /// Linear in α within a polar and linear in ln Re between the bracketing polars. Beyond
    /// the table's Re range the nearest polar is held constant (no extrapolation); Re ≤ 0 or
    /// NaN uses the lowest polar. A non-finite α gives NaN coefficients.
    #[inline]
    pub fn coefficients(&self, alpha_rad: f64, reynolds: f64) -> Coefficients {
        self.lookup(alpha_rad, reynolds)
    }

    /// [`AirfoilTable::coefficients`], always inlined: the blade-element loop's form (which
    /// leaves out what it does not use, c_m).
    #[inline(always)]
    pub(crate) fn lookup(&self, alpha_rad: f64, reynolds: f64) -> Coefficients {
        let alpha_rad = wrap_alpha_rad(alpha_rad);

        // Segment search: bucket (saturating cast: NaN and α < −π give bucket 0), then one
        // branch-free step and a rarely taken scan; the NaN sentinel stops both.
        // (An i32 cast: the cheapest saturating one, and the bucket count fits.)
        let bucket = ((alpha_rad + PI) * self.inv_bucket_width_rad) as i32;
        let bucket = bucket.clamp(0, self.bucket_start.len() as i32 - 1) as usize;
        let mut i = self.bucket_start[bucket] as usize;
        i += usize::from(self.grid_alpha_rad[i + 1] <= alpha_rad);
        while self.grid_alpha_rad[i + 1] <= alpha_rad {
            i += 1;
        }
        let d_rad = alpha_rad - self.grid_alpha_rad[i];

        let n_polars = self.reynolds.len();
        let row = i * n_polars;
        let last = n_polars - 1;
        // Explicit branch: Re ≤ 0, NaN, or at/below the lowest polar → lowest polar (no ln).
        if reynolds.is_nan() || reynolds <= self.reynolds_min {
            return self.nodes[row].eval(d_rad);
        }
        if reynolds >= self.reynolds_max {
            return self.nodes[row + last].eval(d_rad);
        }
        // Re is finite and normal here (strictly between two valid Reynolds numbers).
        let index = &*self.re_index;
        let ln_reynolds = index.fast_ln.ln(reynolds);
        // Here Re_min < Re < Re_max, so the scan (from the Re bucket's start, at or before
        // the interval that holds Re) stops at an interval j ≤ last − 1.
        let bucket = ((ln_reynolds - index.ln_reynolds_min) * index.inv_bucket_width) as i32;
        let mut j = index.bucket_start[bucket.clamp(0, RE_BUCKETS as i32 - 1) as usize] as usize;
        while self.re_intervals[j].reynolds_hi <= reynolds {
            j += 1;
        }
        let interval = &self.re_intervals[j];
        let w = (ln_reynolds - interval.ln_reynolds_lo) * interval.inv_dln_reynolds;
        let pair = &self.nodes[row + j..row + j + 2]; // one bounds check for both
        let lo = pair[0].eval(d_rad);
        let hi = pair[1].eval(d_rad);
        Coefficients {
            cl: lo.cl + w * (hi.cl - lo.cl),
            cd: lo.cd + w * (hi.cd - lo.cd),
            cm: lo.cm + w * (hi.cm - lo.cm),
        }
    }
}

/// `[cl, cd, cm]` of polar `p` at each angle of `grid_rad` (sorted; a superset of the
/// polar's own angles, where the stored values are copied exactly). Between the polar's
/// points: linear interpolation; outside its range (only within the 1e-9 rad end
/// tolerance): the end value.
fn sample(p: &PolarAtRe, grid_rad: &[f64]) -> [Vec<f64>; 3] {
    let n = p.alpha_rad.len();
    let mut out = [
        Vec::with_capacity(grid_rad.len()),
        Vec::with_capacity(grid_rad.len()),
        Vec::with_capacity(grid_rad.len()),
    ];
    let mut k = 0usize;
    for &a in grid_rad {
        while k + 1 < n && p.alpha_rad[k + 1] <= a {
            k += 1;
        }
        let values = |v: &[f64]| {
            if a <= p.alpha_rad[k] || k + 1 == n {
                v[k] // exact at own points; end values outside the range
            } else {
                let t = (a - p.alpha_rad[k]) / (p.alpha_rad[k + 1] - p.alpha_rad[k]);
                v[k] + t * (v[k + 1] - v[k])
            }
        };
        out[0].push(values(&p.cl));
        out[1].push(values(&p.cd));
        out[2].push(values(&p.cm));
    }
    out
}

/// Wraps an angle into (−π, π]; angles already inside are returned unchanged.
#[inline(always)]
fn wrap_alpha_rad(alpha_rad: f64) -> f64 {
    if alpha_rad > PI || alpha_rad <= -PI {
        alpha_rad - TAU * ceil_fast((alpha_rad - PI) * (1.0 / TAU))
    } else {
        alpha_rad
    }
}

/// `x.ceil()` without the libm call that the baseline x86-64 target needs; NaN and ±∞ pass
/// through.
#[inline(always)]
fn ceil_fast(x: f64) -> f64 {
    // 2⁵²: every float of this magnitude or more is already an integer.
    if x.abs() < 4_503_599_627_370_496.0 {
        let t = x as i64 as f64; // truncates towards zero
        t + f64::from(u8::from(t < x))
    } else {
        x
    }
}

/// Table-driven natural logarithm for finite, positive, normal arguments (within a few ulp of
/// `f64::ln`), cheap enough to inline into the hot path.
///
/// x = 2ᵉ·m, m ∈ [1, 2); c = centre of the 1/128-wide cell holding m; then
/// ln x = e·ln 2 + ln c + ln(1 + r), r = (m − c)/c, |r| < 2⁻⁸, with a degree-6 series for
/// ln(1 + r) (truncation < 1e-17).
#[derive(Clone)]
struct FastLn {
    ln_c: [f64; 128],
    inv_c: [f64; 128],
}

impl FastLn {
    const MANTISSA_MASK: u64 = (1 << 52) - 1;
    const ONE_BITS: u64 = 0x3ff0_0000_0000_0000;

    fn new() -> FastLn {
        let mut ln_c = [0.0; 128];
        let mut inv_c = [0.0; 128];
        for j in 0..128 {
            let c = 1.0 + (j as f64 + 0.5) / 128.0;
            ln_c[j] = c.ln();
            inv_c[j] = 1.0 / c;
        }
        FastLn { ln_c, inv_c }
    }

    #[inline(always)]
    fn ln(&self, x: f64) -> f64 {
        let bits = x.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as i64 - 1023;
        let j = ((bits >> 45) & 0x7f) as usize;
        let m = f64::from_bits((bits & Self::MANTISSA_MASK) | Self::ONE_BITS);
        // Cell centre: keep the top 7 mantissa bits, set the 8th (exact).
        let c = f64::from_bits(
            (bits & (Self::MANTISSA_MASK & !((1 << 45) - 1))) | Self::ONE_BITS | (1 << 44),
        );
        let r = (m - c) * self.inv_c[j]; // m − c is exact
        let series = r
            * (1.0
                - r * (1.0 / 2.0
                    - r * (1.0 / 3.0 - r * (1.0 / 4.0 - r * (1.0 / 5.0 - r * (1.0 / 6.0))))));
        exponent as f64 * std::f64::consts::LN_2 + (self.ln_c[j] + series)
    }
}

fn re_label(reynolds: f64) -> String {
    format!("Re = {reynolds} table")
}

/// Degrees with at most 4 decimals, trailing zeros removed (e.g. "180°", "12.5°").
fn fmt_deg(angle_rad: f64) -> String {
    let deg = angle_rad.to_degrees();
    if !deg.is_finite() {
        return format!("{deg}°");
    }
    let deg = if deg.abs() < 5e-5 { 0.0 } else { deg };
    let s = format!("{deg:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    format!("{s}°")
}

fn fmt_range(alpha_rad: &[f64]) -> String {
    match (alpha_rad.first(), alpha_rad.last()) {
        (Some(&a0), Some(&a1)) => format!("{}..={}", fmt_deg(a0), fmt_deg(a1)),
        _ => "nothing".to_string(),
    }
}

/// Re, lengths, finiteness, ordering and cd ≥ 0.
pub(super) fn check_basic(p: &PolarAtRe) -> Result<(), String> {
    // `is_normal` also excludes subnormals, which [`FastLn`] does not handle.
    if !(p.reynolds.is_normal() && p.reynolds > 0.0) {
        return Err(format!(
            "Reynolds number must be finite and > 0, found {}",
            p.reynolds
        ));
    }
    let label = re_label(p.reynolds);
    let n = p.alpha_rad.len();
    if p.cl.len() != n || p.cd.len() != n || p.cm.len() != n {
        return Err(format!(
            "{label}: inconsistent lengths: {n} angles, {} cl, {} cd, {} cm \
             (give cm as zeros when not known)",
            p.cl.len(),
            p.cd.len(),
            p.cm.len()
        ));
    }
    if n < 2 {
        return Err(format!("{label}: needs at least 2 points, found {n}"));
    }
    for (i, &a) in p.alpha_rad.iter().enumerate() {
        if !a.is_finite() {
            return Err(format!(
                "{label}: angle of attack at point {i} is not finite ({a})"
            ));
        }
        for (what, values) in [("cl", &p.cl), ("cd", &p.cd), ("cm", &p.cm)] {
            if !values[i].is_finite() {
                return Err(format!(
                    "{label}: {what} at α = {} is not finite ({})",
                    fmt_deg(a),
                    values[i]
                ));
            }
        }
        if p.cd[i] < 0.0 {
            return Err(format!(
                "{label}: cd at α = {} is negative ({}); drag coefficients must be ≥ 0",
                fmt_deg(a),
                p.cd[i]
            ));
        }
        if i > 0 && a <= p.alpha_rad[i - 1] {
            return Err(format!(
                "{label}: angles of attack must be strictly increasing, but α = {} \
                 (point {i}) follows α = {}",
                fmt_deg(a),
                fmt_deg(p.alpha_rad[i - 1])
            ));
        }
    }
    Ok(())
}

/// Builds the full circle from 0..=180° data of a symmetric section.
fn mirror_polar(p: PolarAtRe) -> Result<PolarAtRe, String> {
    let label = re_label(p.reynolds);
    let n = p.alpha_rad.len();
    let (a0, a1) = (p.alpha_rad[0], p.alpha_rad[n - 1]);
    if a0 < 0.0 {
        return Err(format!(
            "{label}: mirroring expects 0°..=180° only, but the data contain negative angles \
             (range {}); give only 0°..=180° or disable mirroring for a full 360° table",
            fmt_range(&p.alpha_rad)
        ));
    }
    if a0 > ALPHA_TOL_RAD || (a1 - PI).abs() > ALPHA_TOL_RAD {
        return Err(format!(
            "{label}: mirroring expects α to span exactly 0°..=180° (within 1e-9 rad), \
             but the data cover {}",
            fmt_range(&p.alpha_rad)
        ));
    }
    for (i, at) in [(0, "0°"), (n - 1, "180°")] {
        for (what, values) in [("cl", &p.cl), ("cm", &p.cm)] {
            if (2.0 * values[i]).abs() > SEAM_TOL {
                return Err(format!(
                    "{label}: a symmetric section needs {what} = 0 at {at} (mirrored values \
                     must agree within {SEAM_TOL:e}), found {}",
                    values[i]
                ));
            }
        }
    }
    let m = 2 * n - 1;
    let mut out = PolarAtRe {
        reynolds: p.reynolds,
        alpha_rad: Vec::with_capacity(m),
        cl: Vec::with_capacity(m),
        cd: Vec::with_capacity(m),
        cm: Vec::with_capacity(m),
    };
    for i in (1..n).rev() {
        out.alpha_rad.push(-p.alpha_rad[i]);
        out.cl.push(-p.cl[i]);
        out.cd.push(p.cd[i]);
        out.cm.push(-p.cm[i]);
    }
    out.alpha_rad.extend_from_slice(&p.alpha_rad);
    out.cl.extend_from_slice(&p.cl);
    out.cd.extend_from_slice(&p.cd);
    out.cm.extend_from_slice(&p.cm);
    Ok(out)
}

fn check_coverage(p: &PolarAtRe) -> Result<(), String> {
    let n = p.alpha_rad.len();
    let (a0, a1) = (p.alpha_rad[0], p.alpha_rad[n - 1]);
    if (a0 + PI).abs() > ALPHA_TOL_RAD || (a1 - PI).abs() > ALPHA_TOL_RAD {
        return Err(format!(
            "{}: the data cover α = {}, but a 360° table must span exactly -180°..=180° \
             (within 1e-9 rad); for a symmetric section give 0°..=180° and enable mirroring, \
             otherwise extend the data to the full 360° (e.g. attached-flow data with \
             airfoil::extend::extend_to_360, Viterna–Corrigan)",
            re_label(p.reynolds),
            fmt_range(&p.alpha_rad)
        ));
    }
    Ok(())
}

fn check_seam(p: &PolarAtRe) -> Result<(), String> {
    let n = p.alpha_rad.len();
    for (what, values) in [("cl", &p.cl), ("cd", &p.cd), ("cm", &p.cm)] {
        let (v0, v1) = (values[0], values[n - 1]);
        if (v1 - v0).abs() > SEAM_TOL {
            return Err(format!(
                "{}: {what} differs across the ±180° seam ({v0} at -180°, {v1} at 180°); \
                 the values at both ends must agree within {SEAM_TOL:e}",
                re_label(p.reynolds)
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Full-circle polar on a uniform grid of `n_intervals` with smooth periodic data.
    fn full_polar(reynolds: f64, n_intervals: usize, offset: f64) -> PolarAtRe {
        let alpha_rad: Vec<f64> = (0..=n_intervals)
            .map(|i| -PI + TAU * i as f64 / n_intervals as f64)
            .collect();
        let mut alpha_rad = alpha_rad;
        let last = alpha_rad.len() - 1;
        alpha_rad[0] = -PI;
        alpha_rad[last] = PI;
        PolarAtRe {
            reynolds,
            cl: alpha_rad
                .iter()
                .map(|a| offset + 1.2 * (2.0 * a).sin())
                .collect(),
            cd: alpha_rad
                .iter()
                .map(|a| offset.abs() + 0.01 + 1.8 * a.sin().powi(2))
                .collect(),
            cm: alpha_rad.iter().map(|a| -0.1 * a.sin() + offset).collect(),
            alpha_rad,
        }
    }

    /// Half-circle (0..=180°) symmetric-section polar.
    fn half_polar(reynolds: f64, n_intervals: usize) -> PolarAtRe {
        let mut alpha_rad: Vec<f64> = (0..=n_intervals)
            .map(|i| PI * i as f64 / n_intervals as f64)
            .collect();
        alpha_rad[n_intervals] = PI;
        PolarAtRe {
            reynolds,
            cl: alpha_rad
                .iter()
                .map(|a| 1.1 * (2.0 * a).sin() + 0.05 * (4.0 * a).sin())
                .collect(),
            cd: alpha_rad
                .iter()
                .map(|a| 0.008 + 1.9 * a.sin().powi(2))
                .collect(),
            cm: alpha_rad.iter().map(|a| -0.12 * a.sin()).collect(),
            alpha_rad,
        }
    }

    fn invalid_message(err: AirfoilError) -> String {
        match err {
            AirfoilError::Invalid { message, .. } => message,
            other => panic!("expected Invalid, got {other:?}"),
        }
    }

    #[test]
    fn grid_values_exact_at_grid_points() {
        let table = AirfoilTable::new("t", vec![full_polar(2e5, 72, 0.0)], false).unwrap();
        let p = &table.polars()[0];
        for i in 0..p.alpha_rad.len() {
            let c = table.coefficients(p.alpha_rad[i], 2e5);
            // α = −π wraps to +π, whose values agree within the seam tolerance.
            if i == 0 {
                assert!((c.cl - p.cl[0]).abs() < 1e-12);
                continue;
            }
            assert_eq!(c.cl, p.cl[i], "cl at point {i}");
            assert_eq!(c.cd, p.cd[i], "cd at point {i}");
            assert_eq!(c.cm, p.cm[i], "cm at point {i}");
        }
        // Non-uniform grid and several Re: exact at an interior polar's own Re.
        let mut irregular = full_polar(1e6, 50, 0.3);
        irregular.alpha_rad[10] += 0.01;
        irregular.alpha_rad[11] -= 0.004;
        let table = AirfoilTable::new(
            "t3",
            vec![
                full_polar(1e7, 90, -0.1),
                irregular.clone(),
                full_polar(1e5, 36, 0.1),
            ],
            false,
        )
        .unwrap();
        // Every polar (lowest, interior, highest) is exact at its own grid points, although
        // the lookup grid is the union of all three.
        for p in table.polars() {
            for i in 1..p.alpha_rad.len() {
                let c = table.coefficients(p.alpha_rad[i], p.reynolds);
                assert_eq!(
                    (c.cl, c.cd, c.cm),
                    (p.cl[i], p.cd[i], p.cm[i]),
                    "Re {}",
                    p.reynolds
                );
            }
        }
        assert_eq!(table.polars()[1], irregular);
    }

    #[test]
    fn mirrored_grid_values_exact() {
        let half = half_polar(3.6e5, 90);
        let table = AirfoilTable::new("m", vec![half.clone()], true).unwrap();
        assert_eq!(table.polars()[0].alpha_rad.len(), 2 * 91 - 1);
        for i in 0..half.alpha_rad.len() {
            let a = half.alpha_rad[i];
            let c = table.coefficients(a, 3.6e5);
            assert_eq!((c.cl, c.cd, c.cm), (half.cl[i], half.cd[i], half.cm[i]));
            if i + 1 < half.alpha_rad.len() {
                let c = table.coefficients(-a, 3.6e5);
                assert_eq!((c.cl, c.cd, c.cm), (-half.cl[i], half.cd[i], -half.cm[i]));
            }
        }
    }

    #[test]
    fn continuous_across_seam_and_wraps() {
        let table = AirfoilTable::new(
            "s",
            vec![full_polar(1e5, 37, 0.2), full_polar(1e6, 80, -0.2)],
            false,
        )
        .unwrap();
        for re in [5e4, 1e5, 3e5, 1e6, 2e6] {
            let a = table.coefficients(PI - 1e-9, re);
            let b = table.coefficients(-PI + 1e-9, re);
            assert!((a.cl - b.cl).abs() < 1e-6, "{a:?} vs {b:?}");
            assert!((a.cd - b.cd).abs() < 1e-6);
            assert!((a.cm - b.cm).abs() < 1e-6);
            assert_eq!(table.coefficients(-PI, re), table.coefficients(PI, re));
        }
        for alpha in [-3.0, -1.0, 0.0, 0.4, 2.9, PI] {
            let base = table.coefficients(alpha, 4e5);
            for k in [-3.0, -1.0, 1.0, 5.0] {
                let c = table.coefficients(alpha + k * TAU, 4e5);
                assert!((c.cl - base.cl).abs() < 1e-9, "α {alpha} k {k}");
                assert!((c.cd - base.cd).abs() < 1e-9);
            }
        }
        assert!(table.coefficients(f64::NAN, 1e5).cl.is_nan());
        assert!(table.coefficients(f64::INFINITY, 1e5).cl.is_nan());
    }

    #[test]
    fn wrap_into_half_open_interval() {
        assert_eq!(wrap_alpha_rad(PI), PI);
        assert_eq!(wrap_alpha_rad(-PI), PI);
        assert_eq!(wrap_alpha_rad(0.5), 0.5);
        for a in [3.5, -3.5, 7.0, -20.0, 100.0, 3.0 * PI, -3.0 * PI] {
            let w = wrap_alpha_rad(a);
            assert!(w > -PI - 1e-12 && w <= PI + 1e-12, "{a} -> {w}");
            let turns = (a - w) / TAU;
            assert!((turns - turns.round()).abs() < 1e-12);
        }
    }

    #[test]
    fn fast_ceil_matches_ceil() {
        for x in [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            1.5,
            -1.5,
            2.0,
            1e15 + 0.5,
            -1e15 - 0.5,
            1e300,
        ] {
            assert_eq!(ceil_fast(x), x.ceil(), "{x}");
        }
        assert!(ceil_fast(f64::NAN).is_nan());
        assert_eq!(ceil_fast(f64::INFINITY), f64::INFINITY);
    }

    #[test]
    fn fast_ln_matches_std() {
        let f = FastLn::new();
        let mut x = f64::MIN_POSITIVE;
        while x < 1e300 {
            for k in 0..200 {
                let y = x * (1.0 + k as f64 * 0.00731);
                let (fast, std) = (f.ln(y), y.ln());
                assert!(
                    (fast - std).abs() <= 4.0 * f64::EPSILON * std.abs().max(1.0),
                    "ln {y}: {fast} vs {std}"
                );
            }
            x *= 1.7;
        }
        assert!(f.ln(1.0).abs() < 1e-16);
    }

    #[test]
    fn mirror_symmetry() {
        let table =
            AirfoilTable::new("m", vec![half_polar(1e5, 60), half_polar(1e6, 97)], true).unwrap();
        for k in 0..=400 {
            let a = PI * k as f64 / 400.0 + 0.0013;
            for re in [1e5, 3e5, 1e6] {
                let p = table.coefficients(a, re);
                let m = table.coefficients(-a, re);
                assert!((p.cl + m.cl).abs() < 1e-12, "cl odd at {a}");
                assert!((p.cd - m.cd).abs() < 1e-12, "cd even at {a}");
                assert!((p.cm + m.cm).abs() < 1e-12, "cm odd at {a}");
            }
        }
    }

    #[test]
    fn log_re_interpolation_midway() {
        let table = AirfoilTable::new(
            "re",
            vec![full_polar(1e6, 72, 0.5), full_polar(1e5, 72, 0.1)],
            false,
        )
        .unwrap();
        let re_mid = 1e11_f64.sqrt();
        for alpha in [-2.0, -0.3, 0.0, 0.17, 1.0, 3.1] {
            let lo = table.coefficients(alpha, 1e5);
            let hi = table.coefficients(alpha, 1e6);
            let mid = table.coefficients(alpha, re_mid);
            assert!((mid.cl - 0.5 * (lo.cl + hi.cl)).abs() < 1e-12);
            assert!((mid.cd - 0.5 * (lo.cd + hi.cd)).abs() < 1e-12);
            assert!((mid.cm - 0.5 * (lo.cm + hi.cm)).abs() < 1e-12);
        }
        // Different grids (no shared α search) give the same rule.
        let table = AirfoilTable::new(
            "re2",
            vec![full_polar(1e5, 72, 0.1), full_polar(1e6, 100, 0.5)],
            false,
        )
        .unwrap();
        let lo = table.coefficients(0.3, 1e5);
        let hi = table.coefficients(0.3, 1e6);
        let mid = table.coefficients(0.3, re_mid);
        assert!((mid.cl - 0.5 * (lo.cl + hi.cl)).abs() < 1e-12);
    }

    #[test]
    fn reynolds_bucket_index_finds_the_bracketing_polars() {
        // Unevenly spaced Reynolds numbers, some closer than a bucket: the bucket index and
        // its scan must find the same bracket as a search from the lowest polar.
        let res = [2e4, 2.1e4, 2.15e4, 9e4, 3e5, 3.01e5, 5e6, 1e7];
        let polars: Vec<_> = res
            .iter()
            .enumerate()
            .map(|(k, &re)| full_polar(re, 72, 0.05 * k as f64))
            .collect();
        let table = AirfoilTable::new("buckets", polars, false).unwrap();
        let alpha = 0.37;
        let at = |k: usize| table.coefficients(alpha, res[k]);
        for i in 0..2000 {
            let re = 2e4 * (500.0_f64).powf(i as f64 / 1999.0);
            let j = res
                .iter()
                .rposition(|&r| r <= re)
                .unwrap()
                .min(res.len() - 2);
            let w = (re.ln() - res[j].ln()) / (res[j + 1].ln() - res[j].ln());
            let (lo, hi) = (at(j), at(j + 1));
            let c = table.coefficients(alpha, re);
            assert!(
                (c.cl - (lo.cl + w * (hi.cl - lo.cl))).abs() < 1e-12,
                "Re {re}"
            );
            assert!(
                (c.cd - (lo.cd + w * (hi.cd - lo.cd))).abs() < 1e-12,
                "Re {re}"
            );
        }
    }

    #[test]
    fn reynolds_held_constant_outside_range() {
        let table = AirfoilTable::new(
            "c",
            vec![
                full_polar(1e5, 36, 0.1),
                full_polar(1e6, 36, 0.5),
                full_polar(1e7, 36, 0.9),
            ],
            false,
        )
        .unwrap();
        assert_eq!(table.reynolds_range(), (1e5, 1e7));
        assert_eq!(table.name(), "c");
        let alpha = 0.2;
        let lowest = table.coefficients(alpha, 1e5);
        let highest = table.coefficients(alpha, 1e7);
        for re in [5e4, 1.0, 0.0, -3e5, f64::NAN, f64::NEG_INFINITY] {
            assert_eq!(table.coefficients(alpha, re), lowest, "Re {re}");
        }
        for re in [2e7, 1e12, f64::INFINITY] {
            assert_eq!(table.coefficients(alpha, re), highest, "Re {re}");
        }
        let single = AirfoilTable::new("one", vec![full_polar(1e5, 36, 0.1)], false).unwrap();
        for re in [f64::NAN, -1.0, 1e5, 1e9] {
            assert_eq!(single.coefficients(alpha, re), lowest);
        }
    }

    #[test]
    fn polars_sorted_by_reynolds() {
        let table = AirfoilTable::new(
            "s",
            vec![full_polar(3e6, 36, 0.0), full_polar(2e4, 36, 0.0)],
            false,
        )
        .unwrap();
        let re: Vec<f64> = table.polars().iter().map(|p| p.reynolds).collect();
        assert_eq!(re, vec![2e4, 3e6]);
    }

    #[test]
    fn rejects_table_not_covering_circle() {
        let mut p = full_polar(1e5, 36, 0.0);
        p.alpha_rad.truncate(28); // ends at 90°
        p.cl.truncate(28);
        p.cd.truncate(28);
        p.cm.truncate(28);
        let msg = invalid_message(AirfoilTable::new("short", vec![p], false).unwrap_err());
        assert!(msg.contains("Re = 100000"), "{msg}");
        assert!(msg.contains("-180°..=90°"), "{msg}");
        assert!(msg.contains("mirror"), "{msg}");
        assert!(msg.contains("360"), "{msg}");

        // Half-circle data without mirroring.
        let msg = invalid_message(
            AirfoilTable::new("half", vec![half_polar(1e5, 18)], false).unwrap_err(),
        );
        assert!(msg.contains("0°..=180°"), "{msg}");
    }

    #[test]
    fn rejects_bad_mirror_input() {
        let full = full_polar(2e5, 36, 0.0);
        let msg = invalid_message(AirfoilTable::new("m", vec![full], true).unwrap_err());
        assert!(msg.contains("negative"), "{msg}");
        assert!(msg.contains("Re = 200000"), "{msg}");

        let mut short = half_polar(2e5, 18);
        for v in [
            &mut short.alpha_rad,
            &mut short.cl,
            &mut short.cd,
            &mut short.cm,
        ] {
            v.truncate(10);
        }
        let msg = invalid_message(AirfoilTable::new("m", vec![short], true).unwrap_err());
        assert!(msg.contains("0°..=90°"), "{msg}");

        let mut lifting = half_polar(2e5, 18);
        lifting.cl[18] = 0.1;
        let msg = invalid_message(AirfoilTable::new("m", vec![lifting], true).unwrap_err());
        assert!(msg.contains("cl = 0 at 180°"), "{msg}");
    }

    #[test]
    fn rejects_unsorted_alpha() {
        let mut p = full_polar(1e5, 36, 0.0);
        p.alpha_rad.swap(10, 11);
        let msg = invalid_message(AirfoilTable::new("u", vec![p], false).unwrap_err());
        assert!(msg.contains("strictly increasing"), "{msg}");
        assert!(msg.contains("α = -80°"), "{msg}");
        assert!(msg.contains("Re = 100000"), "{msg}");
    }

    #[test]
    fn rejects_negative_cd() {
        let mut p = full_polar(1e5, 36, 0.0);
        p.cd[5] = -0.01;
        let msg = invalid_message(AirfoilTable::new("n", vec![p], false).unwrap_err());
        assert!(msg.contains("cd at α = -130°"), "{msg}");
        assert!(msg.contains("negative"), "{msg}");
    }

    #[test]
    fn rejects_mismatched_seam() {
        let mut p = full_polar(1e5, 36, 0.0);
        p.cl[36] += 1e-3;
        let msg = invalid_message(AirfoilTable::new("seam", vec![p], false).unwrap_err());
        assert!(msg.contains("seam"), "{msg}");
        assert!(msg.contains("cl"), "{msg}");
    }

    #[test]
    fn rejects_other_bad_input() {
        let err = |polars: Vec<PolarAtRe>| {
            invalid_message(AirfoilTable::new("x", polars, false).unwrap_err())
        };
        assert!(err(vec![]).contains("no polars"));
        let msg = err(vec![full_polar(1e5, 36, 0.0), full_polar(1e5, 36, 0.1)]);
        assert!(msg.contains("twice"), "{msg}");
        assert!(err(vec![full_polar(0.0, 36, 0.0)]).contains("> 0"));
        assert!(err(vec![full_polar(f64::NAN, 36, 0.0)]).contains("> 0"));
        let mut p = full_polar(1e5, 36, 0.0);
        p.cm.clear();
        assert!(err(vec![p]).contains("inconsistent lengths"));
        let mut p = full_polar(1e5, 36, 0.0);
        p.cl[3] = f64::NAN;
        assert!(err(vec![p]).contains("not finite"));
        let p = PolarAtRe {
            reynolds: 1e5,
            alpha_rad: vec![PI],
            cl: vec![0.0],
            cd: vec![0.0],
            cm: vec![0.0],
        };
        assert!(err(vec![p]).contains("at least 2"));
        // Error display names the table.
        let e = AirfoilTable::new("naca", vec![], false).unwrap_err();
        assert!(e.to_string().starts_with("naca: "));
    }

    #[test]
    fn dense_and_sparse_grids() {
        // Two-point table (seam only) and a grid denser than the buckets.
        let two = PolarAtRe {
            reynolds: 1e5,
            alpha_rad: vec![-PI, PI],
            cl: vec![0.0, 0.0],
            cd: vec![1.0, 1.0],
            cm: vec![0.0, 0.0],
        };
        let dense = full_polar(1e6, 20_000, 0.0);
        let table = AirfoilTable::new("d", vec![two, dense.clone()], false).unwrap();
        assert_eq!(table.coefficients(1.0, 1e5).cd, 1.0);
        for i in (1..dense.alpha_rad.len()).step_by(7) {
            assert_eq!(table.coefficients(dense.alpha_rad[i], 1e6).cl, dense.cl[i]);
        }
    }

    /// Neighbouring grid values of `p` around `alpha` (α inside (−π, π)).
    fn bracket(p: &PolarAtRe, alpha: f64) -> (f64, f64) {
        let i = p
            .alpha_rad
            .windows(2)
            .position(|w| w[0] <= alpha && alpha < w[1])
            .unwrap_or(p.alpha_rad.len() - 2);
        let (a, b) = (p.cl[i], p.cl[i + 1]);
        (a.min(b), a.max(b))
    }

    proptest! {
        #[test]
        fn interpolated_cl_between_neighbours(
            cl_lo in proptest::collection::vec(-2.0f64..2.0, 24),
            cl_hi in proptest::collection::vec(-2.0f64..2.0, 24),
            alpha in -PI..PI,
            ln_re in (1e5f64).ln()..(1e6f64).ln(),
        ) {
            let make = |reynolds: f64, cl: &[f64]| {
                let n = cl.len();
                let mut p = full_polar(reynolds, n, 0.0);
                p.cl[..n].copy_from_slice(cl);
                p.cl[n] = cl[0];
                p
            };
            let lo = make(1e5, &cl_lo);
            let hi = make(1e6, &cl_hi);
            let table = AirfoilTable::new("p", vec![lo.clone(), hi.clone()], false).unwrap();
            let tol = 1e-12;

            let (a, b) = bracket(&lo, alpha);
            let c = table.coefficients(alpha, 1e5).cl;
            prop_assert!(c >= a - tol && c <= b + tol, "{} not in [{}, {}]", c, a, b);

            let (a2, b2) = bracket(&hi, alpha);
            let c = table.coefficients(alpha, ln_re.exp()).cl;
            prop_assert!(c >= a.min(a2) - tol && c <= b.max(b2) + tol);
        }
    }
}
