//! `airfoil show`: a readable summary of a section, and the polar statistics
//! behind it ([`PolarStats`]).

use std::fmt::Write as _;

use autorotor_core::airfoil::extend::covers_360;
use autorotor_core::airfoil::PolarAtRe;

use super::input::{load, Loaded};
use super::{fmt_deg, fmt_re, ShowArgs};
use crate::error::AppError;
use crate::format::significant as sig;

/// How many provenance lines the summary prints.
const PROVENANCE_LINES: usize = 5;
/// Longest provenance line printed (characters).
const PROVENANCE_WIDTH: usize = 110;
/// Lift-slope fit range, degrees.
const FIT_DEG: f64 = 4.0;
/// Stall is looked for within this many degrees of 0.
const STALL_SEARCH_DEG: f64 = 60.0;

/// The characteristic numbers of one polar (angles in degrees); None where the
/// data do not reach.
#[derive(Clone, Debug, PartialEq)]
pub struct PolarStats {
    pub reynolds: f64,
    pub points: usize,
    pub alpha_min_deg: f64,
    pub alpha_max_deg: f64,
    /// Least-squares dcl/dα over −4°…4°, per radian.
    pub lift_slope_per_rad: Option<f64>,
    /// Where cl crosses 0 (nearest 0° within ±15°).
    pub zero_lift_deg: Option<f64>,
    /// cd at the zero-lift angle.
    pub zero_lift_cd: Option<f64>,
    /// (α, cl) at the first cl maximum above 0°.
    pub stall_pos: Option<(f64, f64)>,
    /// (α, cl) at the first cl minimum below 0°.
    pub stall_neg: Option<(f64, f64)>,
    pub cd_90: Option<f64>,
    /// cl at −135°, −45°, 45°, 135°.
    pub cl_deep: [Option<f64>; 4],
}

/// Linear interpolation of `values` at `alpha_rad`; None outside the data.
fn at(p: &PolarAtRe, values: &[f64], alpha_rad: f64) -> Option<f64> {
    let a = &p.alpha_rad;
    let (first, last) = (*a.first()?, *a.last()?);
    if alpha_rad < first - 1e-9 || alpha_rad > last + 1e-9 {
        return None;
    }
    let alpha_rad = alpha_rad.clamp(first, last);
    let i = a.partition_point(|&x| x <= alpha_rad);
    if i == 0 {
        return values.first().copied();
    }
    if i >= a.len() {
        return values.last().copied();
    }
    let t = (alpha_rad - a[i - 1]) / (a[i] - a[i - 1]);
    Some(values[i - 1] + t * (values[i] - values[i - 1]))
}

impl PolarStats {
    pub fn of(p: &PolarAtRe) -> PolarStats {
        let deg = f64::to_radians;
        let cl_at = |d: f64| at(p, &p.cl, deg(d));
        // Lift slope: least squares over 0.5° samples of the piecewise-linear polar.
        let samples: Option<Vec<(f64, f64)>> = (0..=16)
            .map(|k| {
                let d = -FIT_DEG + 0.5 * k as f64;
                cl_at(d).map(|c| (deg(d), c))
            })
            .collect();
        let lift_slope_per_rad = samples.and_then(|s| {
            let n = s.len() as f64;
            let (mx, my) = (
                s.iter().map(|v| v.0).sum::<f64>() / n,
                s.iter().map(|v| v.1).sum::<f64>() / n,
            );
            let sxx: f64 = s.iter().map(|v| (v.0 - mx).powi(2)).sum();
            let sxy: f64 = s.iter().map(|v| (v.0 - mx) * (v.1 - my)).sum();
            (sxx > 0.0).then(|| sxy / sxx)
        });
        // Zero lift: the upward crossing of cl = 0 nearest 0° within ±15°.
        let window = deg(15.0);
        let zero_lift_rad = p
            .alpha_rad
            .windows(2)
            .zip(p.cl.windows(2))
            .filter(|(a, c)| a[0] >= -window && a[1] <= window && c[0] <= 0.0 && c[1] >= 0.0)
            .filter_map(|(a, c)| {
                if c[1] == c[0] {
                    (c[0] == 0.0).then_some(a[0])
                } else {
                    Some(a[0] + (a[1] - a[0]) * (-c[0]) / (c[1] - c[0]))
                }
            })
            .min_by(|x, y| x.abs().total_cmp(&y.abs()));
        let zero_lift_cd = zero_lift_rad.and_then(|a| at(p, &p.cd, a));
        let (neg, pos) = stall_indices(p);
        PolarStats {
            reynolds: p.reynolds,
            points: p.alpha_rad.len(),
            alpha_min_deg: p.alpha_rad.first().map_or(f64::NAN, |a| a.to_degrees()),
            alpha_max_deg: p.alpha_rad.last().map_or(f64::NAN, |a| a.to_degrees()),
            lift_slope_per_rad,
            zero_lift_deg: zero_lift_rad.map(f64::to_degrees),
            zero_lift_cd,
            stall_pos: pos.map(|i| (p.alpha_rad[i].to_degrees(), p.cl[i])),
            stall_neg: neg.map(|i| (p.alpha_rad[i].to_degrees(), p.cl[i])),
            cd_90: at(p, &p.cd, deg(90.0)),
            cl_deep: [-135.0, -45.0, 45.0, 135.0].map(cl_at),
        }
    }
}

/// The first local cl minimum below 0° and maximum above it, within ±60°
/// (the stall detection of the 360° extension).
fn stall_indices(p: &PolarAtRe) -> (Option<usize>, Option<usize>) {
    let (a, cl) = (&p.alpha_rad, &p.cl);
    let n = a.len();
    let limit = STALL_SEARCH_DEG.to_radians();
    let pos = (1..n.saturating_sub(1))
        .find(|&i| a[i] > 0.0 && a[i] < limit && cl[i] >= cl[i - 1] && cl[i] > cl[i + 1]);
    let neg = (1..n.saturating_sub(1))
        .rev()
        .find(|&i| a[i] < 0.0 && a[i] > -limit && cl[i] <= cl[i + 1] && cl[i] < cl[i - 1]);
    (neg, pos)
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "—".to_string(), |x| sig(x, digits))
}

fn opt_fixed(v: Option<f64>, decimals: usize) -> String {
    v.map_or_else(|| "—".to_string(), |x| format!("{x:.decimals$}"))
}

/// What the α range means for use as a table.
fn coverage_note(loaded: &Loaded) -> String {
    let polars = &loaded.polars;
    if loaded.table.is_ok() {
        return "a 360° table, ready for [airfoil] kind = \"table\"".to_string();
    }
    let half = polars.iter().all(|p| {
        matches!((p.alpha_rad.first(), p.alpha_rad.last()),
            (Some(a), Some(b)) if a.abs() < 1e-9 && (b - std::f64::consts::PI).abs() < 1e-9)
    });
    if half {
        "0°…180° only: a symmetric section's half table; read it with --mirror".to_string()
    } else if polars.iter().all(covers_360) {
        match &loaded.table {
            Err(e) => format!("not usable as a table: {e}"),
            Ok(_) => String::new(),
        }
    } else {
        "attached flow only: extend it to 360° (`autorotor airfoil extend`) before using it \
         as a table"
            .to_string()
    }
}

/// The summary text of `polars` read as `loaded`.
pub fn summary(loaded: &Loaded, polars: &[PolarAtRe], selected: bool) -> String {
    let mut s = String::new();
    let title = if loaded.title == loaded.name {
        String::new()
    } else {
        format!(": {}", loaded.title)
    };
    let _ = writeln!(s, "{}{title}", loaded.name);
    let _ = writeln!(s, "source: {}", loaded.origin);
    if !loaded.provenance.is_empty() {
        s.push_str("provenance:\n");
        for line in loaded.provenance.iter().take(PROVENANCE_LINES) {
            let mut line = line.clone();
            if line.chars().count() > PROVENANCE_WIDTH {
                line = line.chars().take(PROVENANCE_WIDTH - 1).collect::<String>() + "…";
            }
            let _ = writeln!(s, "  {line}");
        }
        let more = loaded.provenance.len().saturating_sub(PROVENANCE_LINES);
        if more > 0 {
            let _ = writeln!(s, "  … ({more} more header lines)");
        }
    }
    for note in &loaded.notes {
        let _ = writeln!(s, "{note}");
    }
    let res: Vec<String> = polars.iter().map(|p| fmt_re(p.reynolds)).collect();
    let _ = writeln!(
        s,
        "Reynolds numbers: {} ({} polar{}{})",
        res.join(", "),
        polars.len(),
        if polars.len() == 1 { "" } else { "s" },
        if selected {
            format!(" of the {}: {}", loaded.polars.len(), loaded.re_list())
        } else {
            String::new()
        }
    );
    let stats: Vec<PolarStats> = polars.iter().map(PolarStats::of).collect();
    let lo = stats
        .iter()
        .map(|t| t.alpha_min_deg)
        .fold(f64::INFINITY, f64::min);
    let hi = stats
        .iter()
        .map(|t| t.alpha_max_deg)
        .fold(f64::NEG_INFINITY, f64::max);
    let (pmin, pmax) = stats.iter().fold((usize::MAX, 0), |(a, b), t| {
        (a.min(t.points), b.max(t.points))
    });
    let points = if pmin == pmax {
        format!("{pmin} points")
    } else {
        format!("{pmin}–{pmax} points")
    };
    let _ = writeln!(
        s,
        "α range: {}° … {}°, {points} per polar: {}",
        fmt_deg(lo),
        fmt_deg(hi),
        coverage_note(loaded)
    );

    s.push_str(
        "\nattached flow (lift slope: least squares over -4°…4°; stall: the first cl \
         extremum each side of 0°)\n",
    );
    let _ = writeln!(
        s,
        "{:>8}  {:>18}  {:>13}  {:>9}  {:>11}  {:>7}  {:>11}  {:>7}",
        "Re",
        "lift slope [1/rad]",
        "zero lift [°]",
        "cd₀",
        "stall+ [°]",
        "cl_max",
        "stall− [°]",
        "cl_min"
    );
    for t in &stats {
        let _ = writeln!(
            s,
            "{:>8}  {:>18}  {:>13}  {:>9}  {:>11}  {:>7}  {:>11}  {:>7}",
            fmt_re(t.reynolds),
            opt_fixed(t.lift_slope_per_rad, 3),
            opt_fixed(t.zero_lift_deg, 2),
            opt(t.zero_lift_cd, 3),
            opt_fixed(t.stall_pos.map(|v| v.0), 1),
            opt_fixed(t.stall_pos.map(|v| v.1), 3),
            opt_fixed(t.stall_neg.map(|v| v.0), 1),
            opt_fixed(t.stall_neg.map(|v| v.1), 3),
        );
    }
    let deep = stats
        .iter()
        .any(|t| t.cd_90.is_some() || t.cl_deep.iter().any(Option::is_some));
    if deep {
        s.push_str("\ndeep stall and reverse flow\n");
        let _ = writeln!(
            s,
            "{:>8}  {:>8}  {:>10}  {:>9}  {:>8}  {:>9}",
            "Re", "cd(90°)", "cl(−135°)", "cl(−45°)", "cl(45°)", "cl(135°)"
        );
        for t in &stats {
            let [a, b, c, d] = t.cl_deep;
            let _ = writeln!(
                s,
                "{:>8}  {:>8}  {:>10}  {:>9}  {:>8}  {:>9}",
                fmt_re(t.reynolds),
                opt_fixed(t.cd_90, 3),
                opt_fixed(a, 3),
                opt_fixed(b, 3),
                opt_fixed(c, 3),
                opt_fixed(d, 3)
            );
        }
    }
    s
}

/// `autorotor airfoil show`.
pub fn run(args: &ShowArgs) -> Result<(), AppError> {
    let re: Vec<f64> = args.re.into_iter().collect();
    let loaded = load(&args.input, &re)?;
    let polars = loaded.select(&re)?;
    let selected = !loaded.re_labelled && !re.is_empty();
    print!("{}", summary(&loaded, &polars, selected));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polar(points: &[(f64, f64, f64)]) -> PolarAtRe {
        PolarAtRe {
            reynolds: 1e6,
            alpha_rad: points.iter().map(|p| p.0.to_radians()).collect(),
            cl: points.iter().map(|p| p.1).collect(),
            cd: points.iter().map(|p| p.2).collect(),
            cm: vec![0.0; points.len()],
        }
    }

    #[test]
    fn statistics_of_a_simple_polar() {
        // cl = 0.1/deg from -2° (zero lift) to a maximum at 12°, then a drop.
        let mut pts = Vec::new();
        for d in -20..=20 {
            let d = d as f64;
            let cl = if (-16.0..=12.0).contains(&d) {
                0.1 * (d + 2.0)
            } else if d > 12.0 {
                1.4 - 0.05 * (d - 12.0)
            } else {
                -1.4 + 0.05 * (-16.0 - d)
            };
            pts.push((d, cl, 0.01 + 0.001 * d * d));
        }
        let t = PolarStats::of(&polar(&pts));
        let slope = t.lift_slope_per_rad.unwrap();
        assert!(
            (slope - 0.1 * 180.0 / std::f64::consts::PI).abs() < 1e-9,
            "{slope}"
        );
        assert!((t.zero_lift_deg.unwrap() + 2.0).abs() < 1e-12);
        assert!((t.zero_lift_cd.unwrap() - 0.014).abs() < 1e-12);
        let (a, cl) = t.stall_pos.unwrap();
        assert!(
            (a - 12.0).abs() < 1e-9 && (cl - 1.4).abs() < 1e-12,
            "{a} {cl}"
        );
        assert_eq!(t.stall_neg.map(|v| v.0), Some(-16.0));
        assert_eq!(t.cd_90, None);
        assert_eq!(t.cl_deep, [None; 4]);
        assert_eq!(
            (t.points, t.alpha_min_deg, t.alpha_max_deg),
            (41, -20.0, 20.0)
        );
    }
}
