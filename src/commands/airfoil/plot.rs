//! `airfoil plot`: cl and cd against α at chosen Reynolds numbers, as a
//! two-panel figure ([`crate::plot`]) and the CSV of the plotted numbers.

use std::fmt::Write as _;

use autorotor_core::airfoil::PolarAtRe;

use super::input::{all_cover_360, input_error, load};
use super::{fmt_deg, fmt_re, pretty_re, refuse_overwrite, write_out, PlotArgs};
use crate::error::AppError;
use crate::format::csv_num;
use crate::plot::{self, Axis, Figure, ImageFormat, LineStyle, Panel, Series};

/// Reynolds numbers plotted when none is asked for.
const DEFAULT_COUNT: usize = 4;

/// Up to [`DEFAULT_COUNT`] polars evenly spread over the table (first and last
/// included).
fn default_pick(polars: &[PolarAtRe]) -> Vec<PolarAtRe> {
    let n = polars.len();
    if n <= DEFAULT_COUNT {
        return polars.to_vec();
    }
    let k = DEFAULT_COUNT;
    let mut idx: Vec<usize> = (0..k)
        .map(|i| ((i * (n - 1)) as f64 / (k - 1) as f64).round() as usize)
        .collect();
    idx.dedup();
    idx.into_iter().map(|i| polars[i].clone()).collect()
}

/// Degrees with rounding noise removed (12.000000000000002 → 12).
fn clean_deg(rad: f64) -> f64 {
    let d = rad.to_degrees();
    let r = (d * 1e6).round() / 1e6;
    if (r - d).abs() < 1e-9 {
        r
    } else {
        d
    }
}

/// One polar in degrees.
struct Curve {
    reynolds: f64,
    alpha_deg: Vec<f64>,
    cl: Vec<f64>,
    cd: Vec<f64>,
}

impl Curve {
    fn new(p: &PolarAtRe) -> Curve {
        Curve {
            reynolds: p.reynolds,
            alpha_deg: p.alpha_rad.iter().map(|&a| clean_deg(a)).collect(),
            cl: p.cl.clone(),
            cd: p.cd.clone(),
        }
    }

    /// (cl, cd) at α by linear interpolation; NaN outside the data.
    fn at(&self, alpha_deg: f64) -> (f64, f64) {
        let a = &self.alpha_deg;
        let (Some(&first), Some(&last)) = (a.first(), a.last()) else {
            return (f64::NAN, f64::NAN);
        };
        if alpha_deg < first - 1e-9 || alpha_deg > last + 1e-9 {
            return (f64::NAN, f64::NAN);
        }
        let i = a.partition_point(|&x| x <= alpha_deg);
        if i == 0 {
            return (self.cl[0], self.cd[0]);
        }
        if i >= a.len() || a[i - 1] == alpha_deg {
            return (self.cl[i - 1], self.cd[i - 1]);
        }
        let t = (alpha_deg - a[i - 1]) / (a[i] - a[i - 1]);
        let lerp = |v: &[f64]| v[i - 1] + t * (v[i] - v[i - 1]);
        (lerp(&self.cl), lerp(&self.cd))
    }
}

/// The plotted numbers: the α grid (the union of the polars' angles in the
/// range, and its ends) and per polar (cl, cd) on it.
struct Sampled {
    alpha_deg: Vec<f64>,
    values: Vec<Vec<(f64, f64)>>,
}

fn sample(curves: &[Curve], (lo, hi): (f64, f64)) -> Sampled {
    let mut grid: Vec<f64> = curves
        .iter()
        .flat_map(|c| c.alpha_deg.iter().copied())
        .filter(|&a| a > lo && a < hi)
        .chain([lo, hi])
        .collect();
    grid.sort_by(f64::total_cmp);
    grid.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let values = curves
        .iter()
        .map(|c| grid.iter().map(|&a| c.at(a)).collect())
        .collect();
    Sampled {
        alpha_deg: grid,
        values,
    }
}

/// The CSV behind the plot: `alpha_deg`, then `cl_re_<Re>`, `cd_re_<Re>` per polar.
fn csv_text(curves: &[Curve], s: &Sampled) -> String {
    let mut out = String::from("alpha_deg");
    for c in curves {
        let re = fmt_re(c.reynolds);
        let _ = write!(out, ",cl_re_{re},cd_re_{re}");
    }
    out.push('\n');
    for (i, a) in s.alpha_deg.iter().enumerate() {
        out.push_str(&csv_num(*a));
        for v in &s.values {
            let (cl, cd) = v[i];
            let _ = write!(out, ",{},{}", csv_num(cl), csv_num(cd));
        }
        out.push('\n');
    }
    out
}

/// The two-panel figure of the sampled polars.
fn figure(title: &str, curves: &[Curve], s: &Sampled, range: (f64, f64)) -> Figure {
    let series = |pick: fn(&(f64, f64)) -> f64| -> Vec<Series> {
        curves
            .iter()
            .zip(&s.values)
            .enumerate()
            .map(|(k, (c, v))| Series {
                label: pretty_re(c.reynolds),
                style: LineStyle::cycle(k),
                points: s
                    .alpha_deg
                    .iter()
                    .copied()
                    .zip(v.iter().map(pick))
                    .collect(),
            })
            .collect()
    };
    let all = |pick: fn(&(f64, f64)) -> f64| -> Vec<f64> {
        s.values.iter().flatten().map(pick).collect()
    };
    Figure {
        title: format!("{title}: lift and drag coefficients"),
        x: Axis::degrees("angle of attack α [deg]", range.0, range.1),
        panels: vec![
            Panel {
                y: Axis::fit("lift coefficient c_l", all(|v| v.0), false),
                series: series(|v| v.0),
                zero_line: true,
                guides: Vec::new(),
            },
            Panel {
                y: Axis::fit("drag coefficient c_d", all(|v| v.1), true),
                series: series(|v| v.1),
                zero_line: false,
                guides: Vec::new(),
            },
        ],
        legend_title: None,
        size_px: None,
    }
}

/// `autorotor airfoil plot`.
pub fn run(args: &PlotArgs) -> Result<(), AppError> {
    if ImageFormat::from_path(&args.out).is_none() {
        return Err(AppError::Usage(format!(
            "--out {}: the figure is written as PNG or SVG; name it *.png or *.svg (the CSV \
             goes beside it)",
            args.out.display()
        )));
    }
    let csv_path = args.out.with_extension("csv");
    refuse_overwrite(&args.input, &args.out, "--out")?;
    refuse_overwrite(&args.input, &csv_path, "the CSV beside the plot")?;
    let loaded = load(&args.input, &args.re)?;
    let polars = if loaded.re_labelled || !args.re.is_empty() {
        loaded.select(&args.re)?
    } else {
        default_pick(&loaded.polars)
    };
    let curves: Vec<Curve> = polars.iter().map(Curve::new).collect();
    let range = match args.range {
        Some(r) => r,
        None if all_cover_360(&polars) => (-180.0, 180.0),
        None => {
            let lo = curves
                .iter()
                .filter_map(|c| c.alpha_deg.first().copied())
                .fold(f64::INFINITY, f64::min);
            let hi = curves
                .iter()
                .filter_map(|c| c.alpha_deg.last().copied())
                .fold(f64::NEG_INFINITY, f64::max);
            (lo.floor(), hi.ceil())
        }
    };
    let sampled = sample(&curves, range);
    let covered = sampled
        .values
        .iter()
        .any(|v| v.iter().filter(|x| x.0.is_finite()).count() >= 2);
    if !covered {
        return Err(input_error(
            format!(
                "--range {}:{}: {} has no data there",
                fmt_deg(range.0),
                fmt_deg(range.1),
                loaded.name
            ),
            "give a range within the data's α range (see `autorotor airfoil show`)",
        ));
    }
    let fig = figure(&loaded.title, &curves, &sampled, range);
    plot::save(&fig, &args.out)?;
    write_out(&csv_path, &csv_text(&curves, &sampled))?;
    if !args.quiet {
        let res: Vec<String> = curves.iter().map(|c| fmt_re(c.reynolds)).collect();
        println!(
            "wrote {} and {} (Re {}; α {}°…{}°)",
            args.out.display(),
            csv_path.display(),
            res.join(", "),
            fmt_deg(range.0),
            fmt_deg(range.1)
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polar(re: f64) -> PolarAtRe {
        PolarAtRe {
            reynolds: re,
            alpha_rad: [-10.0f64, 0.0, 10.0]
                .iter()
                .map(|d| d.to_radians())
                .collect(),
            cl: vec![-1.0, 0.0, 1.0],
            cd: vec![0.02, 0.01, 0.02],
            cm: vec![0.0; 3],
        }
    }

    #[test]
    fn picks_spread_over_the_table() {
        let polars: Vec<PolarAtRe> = (0..9).map(|k| polar(1e5 * (k + 1) as f64)).collect();
        let re: Vec<f64> = default_pick(&polars).iter().map(|p| p.reynolds).collect();
        assert_eq!(re, vec![1e5, 4e5, 6e5, 9e5]);
        assert_eq!(default_pick(&polars[..2]).len(), 2);
    }

    #[test]
    fn samples_and_writes_columns() {
        let curves = vec![Curve::new(&polar(1e6)), Curve::new(&polar(3.6e5))];
        let s = sample(&curves, (-5.0, 20.0));
        assert_eq!(s.alpha_deg, vec![-5.0, 0.0, 10.0, 20.0]);
        assert_eq!(s.values[0][0], (-0.5, 0.015));
        assert!(s.values[0][3].0.is_nan());
        let text = csv_text(&curves, &s);
        assert!(text.starts_with("alpha_deg,cl_re_1e6,cd_re_1e6,cl_re_3.6e5,cd_re_3.6e5\n"));
        assert!(text.ends_with("20,,,,\n"), "{text}");
    }
}
