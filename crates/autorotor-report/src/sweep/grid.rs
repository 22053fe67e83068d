//! The grid of `sweep`: axes from `--param KEY=START:STOP:STEP` and
//! `--values KEY=V1,V2,…`, their cartesian product in row-major order (the
//! first axis varies slowest), and the shards of `--shard K/N`.
//!
//! A range gives START + k·STEP for k = 0, 1, … while it does not pass STOP
//! (STOP itself is included when it lies on the grid, to 1e-9 of a step),
//! each value rounded to the decimals written in START, STOP and STEP, so
//! `0:0.3:0.1` gives 0, 0.1, 0.2, 0.3 and not 0.30000000000000004.

use serde::{Deserialize, Serialize};

use crate::args::Arg;
use crate::config::schema::{self, ValueKind};
use crate::error::AppError;
use crate::format::csv_num;

/// Most values on one axis.
pub const MAX_AXIS_VALUES: usize = 100_000;
/// Most points in a grid.
pub const MAX_POINTS: usize = 1_000_000;

/// One axis of the grid: a configuration key and its values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// Dotted configuration key (`maneuver.shaft_angle_deg`).
    pub key: String,
    /// The axis as given: `2:6:2` (a range) or `1,2,5` (values).
    pub spec: String,
    pub values: Vec<f64>,
}

/// Split `KEY=REST` and check that KEY is a numeric configuration key.
fn key_and_rest(s: &str) -> Result<(&str, &str), String> {
    let (key, rest) = s
        .split_once('=')
        .ok_or_else(|| format!("`{s}` has no `=`: write KEY=…"))?;
    let key = key.trim();
    match schema::value_kind(key) {
        Some(ValueKind::Number | ValueKind::Integer) => Ok((key, rest.trim())),
        Some(ValueKind::Other) => Err(format!(
            "`{key}` does not take a number: only numeric keys can be swept"
        )),
        None => {
            let mut msg = format!("`{key}` is not a configuration key with a number");
            if let Some(c) = schema::closest(key, schema::numeric_keys()) {
                msg.push_str(&format!(" (did you mean `{c}`?)"));
            } else {
                msg.push_str(" (`autorotor simulate --help` lists the keys)");
            }
            Err(msg)
        }
    }
}

fn number(t: &str) -> Result<f64, String> {
    t.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("`{}` is not a finite number", t.trim()))
}

/// Decimal places a number is written with (`0.25` → 2, `1.5e-3` → 4, `2e3` → 0).
fn decimals(t: &str) -> i32 {
    let t = t.trim().to_ascii_lowercase();
    let (mantissa, exponent) = match t.split_once('e') {
        Some((m, e)) => (m.to_string(), e.parse::<i32>().unwrap_or(0)),
        None => (t.clone(), 0),
    };
    let fraction = mantissa.split_once('.').map_or(0, |(_, f)| f.len() as i32);
    (fraction - exponent).max(0)
}

/// `v` rounded to `places` decimals (through its decimal text, so the result
/// is the float nearest the rounded decimal).
fn round_to(v: f64, places: i32) -> f64 {
    if !(0..=17).contains(&places) {
        return v;
    }
    format!("{v:.*}", places as usize)
        .parse::<f64>()
        .unwrap_or(v)
}

/// `KEY=START:STOP:STEP` (the value parser of `--param`).
pub fn parse_range_axis(s: &str) -> Result<Axis, String> {
    let (key, rest) = key_and_rest(s)?;
    let parts: Vec<&str> = rest.split(':').collect();
    let [start_t, stop_t, step_t] = parts[..] else {
        return Err(format!(
            "`{rest}` is not START:STOP:STEP (e.g. {key}=2:6:1; for a list of values use \
             --values {key}=V1,V2,…)"
        ));
    };
    let (start, stop, step) = (number(start_t)?, number(stop_t)?, number(step_t)?);
    if step == 0.0 {
        return Err("STEP must not be 0".into());
    }
    let span = (stop - start) / step;
    if span < -1e-9 {
        return Err(format!(
            "STEP {} leads away from STOP: from {} to {} STEP must be {}",
            step_t.trim(),
            start_t.trim(),
            stop_t.trim(),
            if stop > start { "> 0" } else { "< 0" }
        ));
    }
    let count = (span + 1e-9).floor() + 1.0;
    if !count.is_finite() || count > MAX_AXIS_VALUES as f64 {
        return Err(format!(
            "{count:.0} values, more than the limit of {MAX_AXIS_VALUES} on one axis"
        ));
    }
    let places = decimals(start_t)
        .max(decimals(stop_t))
        .max(decimals(step_t));
    let values = (0..count as usize)
        .map(|k| round_to(start + k as f64 * step, places))
        .collect();
    Ok(Axis {
        key: key.to_string(),
        spec: rest.to_string(),
        values,
    })
}

/// `KEY=V1,V2,…` (the value parser of `--values`).
pub fn parse_values_axis(s: &str) -> Result<Axis, String> {
    let (key, rest) = key_and_rest(s)?;
    if rest.is_empty() {
        return Err(format!("no values after `{key}=`"));
    }
    let values = rest.split(',').map(number).collect::<Result<Vec<_>, _>>()?;
    if values.len() > MAX_AXIS_VALUES {
        return Err(format!(
            "{} values, more than the limit of {MAX_AXIS_VALUES} on one axis",
            values.len()
        ));
    }
    Ok(Axis {
        key: key.to_string(),
        spec: rest.to_string(),
        values,
    })
}

/// The cartesian product of the axes, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    pub axes: Vec<Axis>,
    points: usize,
}

impl Grid {
    /// Check the axes together: at least one, no key twice (or inside
    /// another), not too many points. Messages name the axes as the caller
    /// does, `arg` (the CLI's `--param/--values`, the Python package's `grid`).
    pub fn new(axes: Vec<Axis>, arg: Arg) -> Result<Grid, AppError> {
        if axes.is_empty() {
            return Err(AppError::Usage(match arg {
                Arg::Flag(_) => {
                    "sweep needs at least one --param KEY=START:STOP:STEP or --values KEY=V1,V2,…"
                        .into()
                }
                Arg::Keyword(name) => format!("sweep needs at least one key with values in {name}"),
            }));
        }
        for (i, a) in axes.iter().enumerate() {
            for b in &axes[..i] {
                let nested = |x: &str, y: &str| x.starts_with(&format!("{y}."));
                if a.key == b.key || nested(&a.key, &b.key) || nested(&b.key, &a.key) {
                    return Err(AppError::Usage(format!(
                        "{}: `{}` and `{}` set the same key; give each key once",
                        arg.name(),
                        b.key,
                        a.key
                    )));
                }
            }
        }
        let points = axes
            .iter()
            .try_fold(1usize, |n, a| n.checked_mul(a.values.len()))
            .filter(|n| *n <= MAX_POINTS)
            .ok_or_else(|| {
                AppError::Usage(format!(
                    "{}: the grid has more than {MAX_POINTS} points",
                    arg.name()
                ))
            })?;
        Ok(Grid { axes, points })
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points
    }

    /// Whether the grid has no point (never, once built: every axis has a value).
    pub fn is_empty(&self) -> bool {
        self.points == 0
    }

    /// The axis values of point `index` (the last axis varies fastest).
    pub fn point(&self, index: usize) -> Vec<f64> {
        let mut rest = index;
        let mut values = vec![0.0; self.axes.len()];
        for (slot, axis) in values.iter_mut().zip(&self.axes).rev() {
            let n = axis.values.len().max(1);
            *slot = axis.values.get(rest % n).copied().unwrap_or(f64::NAN);
            rest /= n;
        }
        values
    }

    /// "grid point 3 (maneuver.shaft_angle_deg = 6, airfoil.cd0 = 0.01)".
    pub fn label(&self, index: usize) -> String {
        let assigned: Vec<String> = self
            .axes
            .iter()
            .zip(self.point(index))
            .map(|(a, v)| format!("{} = {}", a.key, csv_num(v)))
            .collect();
        format!("grid point {index} ({})", assigned.join(", "))
    }
}

/// Shard K of N (1-based): the grid points i with i mod N = K − 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

/// `K/N` with 1 ≤ K ≤ N (the value parser of `--shard`).
pub fn parse_shard(s: &str) -> Result<Shard, String> {
    let (k, n) = s
        .split_once('/')
        .ok_or_else(|| format!("`{s}` is not K/N (e.g. 1/4)"))?;
    let int = |t: &str| {
        t.trim()
            .parse::<usize>()
            .map_err(|_| format!("`{}` is not a whole number", t.trim()))
    };
    let (k, n) = (int(k)?, int(n)?);
    if n == 0 {
        return Err("N must be at least 1".into());
    }
    if k == 0 || k > n {
        return Err(format!("K must be from 1 to N = {n} (got {k})"));
    }
    Ok(Shard { k, n })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_round_to_the_written_decimals() {
        let a = parse_range_axis("maneuver.shaft_angle_deg=0:0.3:0.1").unwrap();
        assert_eq!(a.values, vec![0.0, 0.1, 0.2, 0.3]);
        let a = parse_range_axis("maneuver.shaft_angle_deg=6:2:-2").unwrap();
        assert_eq!(a.values, vec![6.0, 4.0, 2.0]);
        let a = parse_range_axis("airfoil.cd0=1e-3:3e-3:1e-3").unwrap();
        assert_eq!(a.values, vec![0.001, 0.002, 0.003]);
        let a = parse_range_axis("rotor.blades=2:5:2").unwrap();
        assert_eq!(a.values, vec![2.0, 4.0]);
        assert_eq!(schema::value_kind(&a.key), Some(ValueKind::Integer));
        assert_eq!(decimals("2e3"), 0);
        assert_eq!(decimals("1.25"), 2);
    }

    #[test]
    fn bad_axes_are_refused() {
        for bad in [
            "maneuver.shaft_angle_deg=1:2:0",
            "maneuver.shaft_angle_deg=1:2:-1",
            "maneuver.shaft_angle_deg=1:2",
            "maneuver.shaft_angle_deg=a:2:1",
            "maneuver.shaft_angle_deg=0:1e9:1",
            "maneuver.shaft_angle_deg",
            "maneuver.shaft_angel_deg=1:2:1",
            "model.inflow=1:2:1",
        ] {
            assert!(parse_range_axis(bad).is_err(), "{bad}");
        }
        let e = parse_range_axis("maneuver.shaft_angel_deg=1:2:1").unwrap_err();
        assert!(e.contains("maneuver.shaft_angle_deg"), "{e}");
        assert!(parse_values_axis("airfoil.cd0=").is_err());
        assert!(parse_values_axis("airfoil.cd0=0.01,x").is_err());
        assert!(parse_values_axis("airfoil.cd0=0.01,nan").is_err());
    }

    #[test]
    fn row_major_points_and_shards() {
        let axes = vec![
            parse_values_axis("maneuver.shaft_angle_deg=1,2,3").unwrap(),
            parse_values_axis("maneuver.airspeed_m_s=10,20").unwrap(),
        ];
        let cli = Arg::Flag("--param/--values");
        let g = Grid::new(axes.clone(), cli).unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g.point(0), vec![1.0, 10.0]);
        assert_eq!(g.point(1), vec![1.0, 20.0]);
        assert_eq!(g.point(5), vec![3.0, 20.0]);
        assert!(g.label(1).contains("maneuver.airspeed_m_s = 20"));
        let twice = Grid::new(vec![axes[0].clone(), axes[0].clone()], cli);
        assert!(twice
            .unwrap_err()
            .to_string()
            .starts_with("--param/--values: "));
        let e = Grid::new(vec![], cli).unwrap_err().to_string();
        assert!(e.contains("--param KEY=START:STOP:STEP"), "{e}");
        let python = Arg::Keyword("grid");
        let twice = Grid::new(vec![axes[0].clone(), axes[0].clone()], python);
        assert!(twice.unwrap_err().to_string().starts_with("grid: "));
        let e = Grid::new(vec![], python).unwrap_err().to_string();
        assert_eq!(e, "sweep needs at least one key with values in grid");
        let s = parse_shard("2/3").unwrap();
        assert!(s.contains(1) && s.contains(4) && !s.contains(0));
        for bad in ["0/2", "3/2", "1/0", "1", "a/b", "-1/2"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }
}
