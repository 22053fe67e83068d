//! The part file of a sharded sweep, `sweep-part-K-of-N.json`: shard K of N
//! (the grid points i with i mod N = K − 1) with everything needed to check
//! that parts belong together and to write the whole sweep from them: the
//! configuration text and its hash, the analysis, the grid, the autorotor
//! version, and the rows as computed (numbers round-trip exactly).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::grid::{Axis, Grid, Shard};
use super::rows::{analysis_name, Row};
use super::text_hash;
use crate::error::AppError;
use crate::files;
use crate::format::json_pretty;
use crate::sweep::Analysis;

/// The largest part file read (256 MiB): a part holds one row per grid point
/// (about 1 kB each), so this allows a quarter of a million points per shard.
const MAX_PART_BYTES: u64 = 256 * autorotor_core::textfile::MIB;

/// The `format` field of a part file.
pub const FORMAT: &str = "autorotor-sweep-part";
/// The `format_version` written (and the only one read).
pub const FORMAT_VERSION: u32 = 1;
/// The shard scheme, in words.
pub const SCHEME: &str = "strided: shard K of N holds the grid points i with i mod N = K - 1";

/// A part file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Part {
    pub format: String,
    pub format_version: u32,
    pub autorotor_version: String,
    pub analysis: String,
    pub config_hash: String,
    /// The configuration the grid values were set in (`sweep.config.toml`).
    pub config: String,
    pub points: usize,
    pub axes: Vec<Axis>,
    pub shard: Shard,
    pub scheme: String,
    pub rows: Vec<Row>,
}

impl Part {
    pub fn new(
        analysis: Analysis,
        grid: &Grid,
        config: &str,
        shard: Shard,
        rows: Vec<Row>,
    ) -> Part {
        Part {
            format: FORMAT.into(),
            format_version: FORMAT_VERSION,
            autorotor_version: env!("CARGO_PKG_VERSION").into(),
            analysis: analysis_name(analysis).into(),
            config_hash: text_hash(config),
            config: config.into(),
            points: grid.len(),
            axes: grid.axes.clone(),
            shard,
            scheme: SCHEME.into(),
            rows,
        }
    }

    /// `sweep-part-K-of-N.json`.
    pub fn file_name(shard: Shard) -> String {
        format!("sweep-part-{}-of-{}.json", shard.k, shard.n)
    }

    /// The text of the part file.
    pub fn text(&self) -> String {
        json_pretty(self)
    }

    /// Write the part into `dir`; returns the path.
    pub fn write(&self, dir: &Path) -> Result<PathBuf, AppError> {
        files::write(dir, &Part::file_name(self.shard), &self.text())
    }

    /// Read and check one part file (its own consistency; [`super::merge`]
    /// checks the parts against each other).
    pub fn read(path: &Path) -> Result<Part, AppError> {
        let text = crate::files::read_text(path, MAX_PART_BYTES, "the part file")?;
        Part::parse(&path.display().to_string(), &text)
    }

    /// Parse and check the text of a part file named `name` (for messages).
    pub fn parse(name: &str, text: &str) -> Result<Part, AppError> {
        let bad = |what: String| AppError::Usage(format!("{name}: {what}"));
        let part: Part = serde_json::from_str(text).map_err(|e| {
            bad(format!(
                "not a sweep part file (sweep-part-K-of-N.json of `autorotor sweep --shard`): {e}"
            ))
        })?;
        if part.format != FORMAT || part.format_version != FORMAT_VERSION {
            return Err(bad(format!(
                "not a sweep part file of format {FORMAT} version {FORMAT_VERSION}"
            )));
        }
        if part.config_hash != text_hash(&part.config) {
            return Err(bad(
                "the configuration text does not match its hash (the file was edited)".into(),
            ));
        }
        let s = part.shard;
        if s.n == 0 || s.k == 0 || s.k > s.n {
            return Err(bad(format!("invalid shard {}/{}", s.k, s.n)));
        }
        let expected: Vec<usize> = (0..part.points).filter(|&i| s.contains(i)).collect();
        let indices: Vec<usize> = part.rows.iter().map(|r| r.index).collect();
        if indices != expected {
            return Err(bad(format!(
                "shard {}/{} of {} points must hold the rows {} in order; it holds {} rows",
                s.k,
                s.n,
                part.points,
                describe_indices(&expected),
                part.rows.len()
            )));
        }
        Ok(part)
    }
}

/// "0, 2, 4, …" (the first few).
fn describe_indices(v: &[usize]) -> String {
    let mut items: Vec<String> = v.iter().take(4).map(|i| i.to_string()).collect();
    if v.len() > 4 {
        items.push("…".into());
    }
    if items.is_empty() {
        "none".into()
    } else {
        items.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steady::summary::TrimSummary;

    /// Part files must give back exactly the numbers written (serde_json's
    /// `float_roundtrip`), or a merged sweep would differ from an unsharded one.
    #[test]
    fn rows_round_trip_bit_for_bit() {
        let tricky = [
            0.1 + 0.2,
            -0.0,
            1e-300,
            f64::MAX,
            f64::MIN_POSITIVE,
            2.225_073_858_507_201e-308,
            375.36888437368356,
            -9.043243191323805e-10,
            1.0 / 3.0,
        ];
        for v in tricky {
            let t = TrimSummary {
                rotor_speed_rpm: v,
                rotor_speed_rad_s: v,
                thrust_n: v,
                h_force_n: v,
                side_force_n: v,
                aero_torque_nm: v,
                net_torque_nm: v,
                profile_power_w: v,
                lift_n: v,
                drag_n: v,
                lift_to_drag: Some(v),
                induced_velocity_m_s: v,
                c_t: v,
                c_h: v,
                c_q: v,
                mu: v,
                inflow_ratio: v,
                a0_deg: v,
                a1_deg: v,
                b1_deg: v,
                a2_deg: v,
                b2_deg: v,
                beta_psi0_deg: v,
                beta_psi180_deg: v,
                iterations: 3,
                periodicity_residual_rad: v,
                glauert_residual: v,
            };
            let row = Row {
                index: 7,
                converged: true,
                trim: Some(t),
                equilibria: None,
                shaft_angle_deg: Some(v),
                safety: None,
                error: Some("a, \"quoted\" error".into()),
            };
            let back: Row = serde_json::from_str(&json_pretty(&row)).unwrap();
            let bits = |r: &Row| r.trim.as_ref().map(|t| t.c_t.to_bits());
            assert_eq!(back, row);
            assert_eq!(bits(&back), bits(&row), "{v:e}");
        }
    }
}
