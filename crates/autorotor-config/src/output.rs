//! Output files of `autorotor simulate`.
//!
//! - `history.csv`: one row per recorded step, every column's unit in its
//!   name (see [`history_header`]).
//! - `azimuth.csv`: each blade passing ψ = 0° and 180° (`t_s, blade,
//!   azimuth_deg, beta_deg`).
//! - `summary.json`: `"complete": true`, extremes, initial and final state
//!   ([`summary_json`]); after a numerical failure `"complete": false` and
//!   why ([`incomplete_summary_json`]).
//!
//! Derived quantities (docs/theory.md §5): wind-axis rotor lift
//! $L = T\cos\alpha_s - H\sin\alpha_s$ and drag $D = T\sin\alpha_s + H\cos\alpha_s$;
//! $C_T = T/(\rho\pi R^2(\Omega R)^2)$, $C_H$ likewise,
//! $C_Q = -\sum Q/(\rho\pi R^2(\Omega R)^2 R)$, $\mu = V\cos\alpha_s/(\Omega R)$,
//! $\lambda = (V\sin\alpha_s - v_i)/(\Omega R)$. Hub loads (docs/theory.md §5.7):
//! what the blades put on the hub through their hinges — the force in shaft
//! axes (`hub_thrust_n` up the shaft, `hub_h_force_n` downwind,
//! `hub_side_force_n` to starboard) and the moment about the hub centre
//! (`hub_roll_moment_nm` positive starboard side down, `hub_pitch_moment_nm`
//! positive nose up); air loads, blade weight and inertia, stop contact. The
//! coefficients are undefined
//! at Ω = 0: their cells are empty when $|\Omega|R < 10^{-9}$ m/s. Numbers are
//! formatted by [`crate::format::csv_num`] (exact, deterministic; never NaN).

use std::fs::File;
use std::io::{self, BufWriter, Write};

use autorotor_core::model::units::{rad_s_to_rpm, rad_to_deg, wrap_two_pi};
use autorotor_core::rotor_system::coefficients::{wind_axes, RotorCoefficients, RotorState};
use autorotor_core::rotor_system::{FlapStates, HubLoads, RotorModel, StateLayout, StateView};
use autorotor_core::schedule::Schedule;
use autorotor_core::simulate::{
    AzimuthCrossing, Extreme, Record, Recorder, Settle, SettleKind, Summary,
};
use autorotor_core::Named;
use serde::Serialize;

use crate::format::csv_num;
use crate::safety::SafetyJson;

/// Below this tip speed (m/s) the coefficients are left empty.
const MIN_TIP_SPEED_M_S: f64 = 1e-9;

/// Column names of `history.csv` for `blades` blades; a teetering hub adds
/// `teeter_deg` and `teeter_rate_deg_s` after the blades' flap rates (an
/// articulated rotor has no such columns).
pub fn history_header(blades: usize, teetering: bool) -> Vec<String> {
    let mut h: Vec<String> = [
        "t_s",
        "azimuth_deg",
        "rotor_speed_rpm",
        "rotor_speed_rad_s",
        "shaft_angle_deg",
        "shaft_rate_deg_s",
        "airspeed_m_s",
        "collective_deg",
        "external_torque_nm",
        "induced_velocity_m_s",
        "induced_velocity_sin_m_s",
        "induced_velocity_cos_m_s",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    h.extend((1..=blades).map(|n| format!("beta_{n}_deg")));
    h.extend((1..=blades).map(|n| format!("beta_dot_{n}_deg_s")));
    if teetering {
        h.extend(["teeter_deg".to_string(), "teeter_rate_deg_s".to_string()]);
    }
    h.extend(
        [
            "thrust_n",
            "h_force_n",
            "side_force_n",
            "aero_torque_nm",
            "lift_n",
            "drag_n",
            "c_t",
            "c_h",
            "c_q",
            "mu",
            "inflow_ratio",
            "hub_thrust_n",
            "hub_h_force_n",
            "hub_side_force_n",
            "hub_roll_moment_nm",
            "hub_pitch_moment_nm",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    h
}

/// The columns of `history.csv` for `model`'s rotor ([`history_header`]).
pub fn history_header_of(model: &RotorModel) -> Vec<String> {
    history_header(model.blades(), model.rotor.teeter().is_some())
}

/// Rotor-level quantities derived from one record.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Derived {
    pub thrust_n: f64,
    pub h_force_n: f64,
    pub side_force_n: f64,
    pub aero_torque_nm: f64,
    pub lift_n: f64,
    pub drag_n: f64,
    pub c_t: Option<f64>,
    pub c_h: Option<f64>,
    pub c_q: Option<f64>,
    pub mu: Option<f64>,
    pub inflow_ratio: Option<f64>,
    /// What the blades put on the hub (docs/theory.md §5.7), body axes: the
    /// side force and the rolling moment with the rotation's lateral sign.
    pub hub: HubLoads,
}

/// Forces in wind axes and the nondimensional coefficients of a record.
pub fn derive(rec: &Record, model: &RotorModel) -> Derived {
    let total = &rec.evaluation.total;
    let u = &rec.inputs;
    let r = &model.rotor;
    let (sa, ca) = (u.sin_shaft_angle, u.cos_shaft_angle);
    let (t, h) = (total.thrust_n, total.h_force_n);
    let state = model.layout().view(rec.state);
    let omega = state.rotor_speed_rad_s();
    let v_i = state.induced_velocity_m_s();
    let tip_m_s = omega * r.radius_m;
    let (lift_n, drag_n) = wind_axes(t, h, sa, ca);
    let lateral = r.rotation.lateral_sign();
    let hub = rec.evaluation.hub;
    let mut d = Derived {
        thrust_n: t,
        h_force_n: h,
        side_force_n: total.side_force_n * lateral,
        aero_torque_nm: total.torque_nm,
        lift_n,
        drag_n,
        hub: HubLoads {
            side_force_n: hub.side_force_n * lateral,
            roll_moment_nm: hub.roll_moment_nm * lateral,
            ..hub
        },
        ..Derived::default()
    };
    if tip_m_s.abs() >= MIN_TIP_SPEED_M_S {
        let c = RotorCoefficients::of(
            model,
            &RotorState {
                omega_rad_s: omega,
                thrust_n: t,
                h_force_n: h,
                aero_torque_nm: total.torque_nm,
                airspeed_m_s: u.airspeed_m_s,
                sin_alpha: sa,
                cos_alpha: ca,
                induced_velocity_m_s: v_i,
            },
        );
        d.c_t = Some(c.c_t);
        d.c_h = Some(c.c_h);
        d.c_q = Some(c.c_q);
        d.mu = Some(c.mu);
        d.inflow_ratio = Some(c.inflow_ratio);
    }
    d
}

/// The angle inputs as the user gave them (degrees), sampled for the
/// history so that a 6° collective reads `6`, not `6.000000000000001`.
pub struct DegreeInputs {
    /// `None` when the shaft angle is not a schedule (a pilot flies it).
    pub shaft_angle_deg: Option<Schedule>,
    pub collective_deg: Schedule,
}

/// The values of one `history.csv` row, in the order of [`history_header`]
/// (NaN where a cell is empty: the coefficients at Ω = 0). This one list
/// feeds the CSV ([`history_row`]) and the in-memory history
/// ([`MemoryRecorder`], the Python arrays), so the two cannot disagree.
pub fn history_values(
    rec: &Record,
    model: &RotorModel,
    d: &Derived,
    degrees: Option<&DegreeInputs>,
) -> Vec<f64> {
    let b = model.blades();
    let x = rec.state;
    let state = model.layout().view(x);
    let u = &rec.inputs;
    let omega = state.rotor_speed_rad_s();
    let schedule = degrees.and_then(|g| g.shaft_angle_deg.as_ref());
    let (shaft_deg, shaft_rate_deg_s) = match schedule {
        Some(s) => {
            let a = s.sample(rec.t_s);
            (a.value, a.rate)
        }
        None => (
            rad_to_deg(u.shaft_angle_rad),
            rad_to_deg(u.shaft_rate_rad_s),
        ),
    };
    let collective_deg = match degrees {
        Some(g) => g.collective_deg.sample(rec.t_s).value,
        None => rad_to_deg(u.collective_rad),
    };
    let (v_s, v_c) = autorotor_core::rotor_system::induced_harmonics(model, u, x);
    let mut v = vec![
        rec.t_s,
        rad_to_deg(wrap_two_pi(state.azimuth_rad())),
        rad_s_to_rpm(omega),
        omega,
        shaft_deg,
        shaft_rate_deg_s,
        u.airspeed_m_s,
        collective_deg,
        u.external_torque_nm,
        state.induced_velocity_m_s(),
        v_s,
        v_c,
    ];
    v.extend((0..b).map(|n| rad_to_deg(state.flap_rad(n))));
    v.extend((0..b).map(|n| rad_to_deg(state.flap_rate_rad_s(n))));
    if let Some((teeter, rate)) = state.teeter_rad() {
        v.extend([rad_to_deg(teeter), rad_to_deg(rate)]);
    }
    let opt = |c: Option<f64>| c.unwrap_or(f64::NAN);
    v.extend([
        d.thrust_n,
        d.h_force_n,
        d.side_force_n,
        d.aero_torque_nm,
        d.lift_n,
        d.drag_n,
        opt(d.c_t),
        opt(d.c_h),
        opt(d.c_q),
        opt(d.mu),
        opt(d.inflow_ratio),
        d.hub.thrust_n,
        d.hub.h_force_n,
        d.hub.side_force_n,
        d.hub.roll_moment_nm,
        d.hub.pitch_moment_nm,
    ]);
    v
}

/// One `history.csv` row: [`history_values`] as CSV cells (empty where NaN).
pub fn history_row(
    rec: &Record,
    model: &RotorModel,
    d: &Derived,
    degrees: Option<&DegreeInputs>,
) -> String {
    history_values(rec, model, d, degrees)
        .into_iter()
        .map(csv_num)
        .collect::<Vec<_>>()
        .join(",")
}

/// One blade passing ψ = 0° or 180° (a row of `azimuth.csv`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AzimuthRow {
    pub t_s: f64,
    /// 1-based blade number.
    pub blade: usize,
    /// 0 or 180.
    pub azimuth_deg: f64,
    pub beta_deg: f64,
}

impl AzimuthRow {
    fn of(c: &AzimuthCrossing) -> AzimuthRow {
        AzimuthRow {
            t_s: c.t_s,
            blade: c.blade + 1,
            azimuth_deg: if c.azimuth_rad == 0.0 { 0.0 } else { 180.0 },
            beta_deg: rad_to_deg(c.flap_rad),
        }
    }
}

/// Keeps the history in memory (the Python package's arrays): the rows of
/// [`history_values`] and the azimuth crossings, exactly what
/// [`CsvRecorder`] writes.
pub struct MemoryRecorder {
    model: RotorModel,
    degrees: Option<DegreeInputs>,
    /// One row of [`history_values`] per record.
    pub rows: Vec<Vec<f64>>,
    pub crossings: Vec<AzimuthRow>,
    /// Quantities of the last record (the final state).
    pub last: Option<Derived>,
}

impl MemoryRecorder {
    /// An empty history of `model`'s runs.
    pub fn new(model: RotorModel, degrees: Option<DegreeInputs>) -> MemoryRecorder {
        MemoryRecorder {
            model,
            degrees,
            rows: Vec::new(),
            crossings: Vec::new(),
            last: None,
        }
    }
}

impl Recorder for MemoryRecorder {
    fn record(&mut self, rec: &Record) {
        let d = derive(rec, &self.model);
        self.rows
            .push(history_values(rec, &self.model, &d, self.degrees.as_ref()));
        self.last = Some(d);
    }

    fn crossing(&mut self, c: &AzimuthCrossing) {
        self.crossings.push(AzimuthRow::of(c));
    }
}

/// Columns of the history kept in memory while a [`CsvRecorder`] writes
/// `history.csv` (what a figure of the run is drawn from), with every
/// azimuth crossing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct KeptHistory {
    /// The kept columns, named as in `history.csv`.
    pub channels: Vec<String>,
    /// One row per `history.csv` row: the kept columns' values, in the order
    /// of `channels` (NaN where the cell is empty).
    pub rows: Vec<Vec<f64>>,
    /// The rows of `azimuth.csv`.
    pub crossings: Vec<AzimuthRow>,
    /// The position of each kept column in a whole history row.
    index: Vec<usize>,
}

impl KeptHistory {
    /// The values of column `name`, in row order; `None` when it is not kept.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.channels.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// Streams records to `history.csv` and crossings to `azimuth.csv`.
pub struct CsvRecorder {
    model: RotorModel,
    degrees: Option<DegreeInputs>,
    history: BufWriter<File>,
    azimuth: BufWriter<File>,
    pub rows: usize,
    pub crossings: usize,
    /// Quantities of the last record (the final state).
    pub last: Option<Derived>,
    /// The first write error; writing stops there and the run reports it.
    pub io_error: Option<io::Error>,
    /// Columns kept in memory besides the files ([`CsvRecorder::keep`]).
    pub kept: Option<KeptHistory>,
}

impl CsvRecorder {
    /// Open both files and write their headers.
    pub fn create(
        model: RotorModel,
        degrees: Option<DegreeInputs>,
        history: File,
        azimuth: File,
    ) -> io::Result<CsvRecorder> {
        let mut history = BufWriter::new(history);
        let mut azimuth = BufWriter::new(azimuth);
        writeln!(history, "{}", history_header_of(&model).join(","))?;
        writeln!(azimuth, "t_s,blade,azimuth_deg,beta_deg")?;
        Ok(CsvRecorder {
            model,
            degrees,
            history,
            azimuth,
            rows: 0,
            crossings: 0,
            last: None,
            io_error: None,
            kept: None,
        })
    }

    /// Keep the columns `names` of every history row in memory, and every
    /// azimuth crossing ([`CsvRecorder::kept`]); a name the history does not
    /// have (`teeter_deg` of an articulated rotor) is left out.
    pub fn keep(&mut self, names: &[&str]) {
        let header = history_header_of(&self.model);
        let (channels, index) = names
            .iter()
            .filter_map(|n| {
                let i = header.iter().position(|h| h == n)?;
                Some((n.to_string(), i))
            })
            .unzip();
        self.kept = Some(KeptHistory {
            channels,
            index,
            ..KeptHistory::default()
        });
    }

    fn write(&mut self, line: &str, history: bool) {
        if self.io_error.is_some() {
            return;
        }
        let w = if history {
            &mut self.history
        } else {
            &mut self.azimuth
        };
        if let Err(e) = writeln!(w, "{line}") {
            self.io_error = Some(e);
        }
    }

    /// Flush both files; the first error of the whole run, if any.
    pub fn finish(&mut self) -> io::Result<()> {
        if let Some(e) = self.io_error.take() {
            return Err(e);
        }
        self.history.flush()?;
        self.azimuth.flush()
    }
}

impl Recorder for CsvRecorder {
    fn record(&mut self, rec: &Record) {
        let d = derive(rec, &self.model);
        let values = history_values(rec, &self.model, &d, self.degrees.as_ref());
        if let Some(k) = &mut self.kept {
            k.rows.push(k.index.iter().map(|&i| values[i]).collect());
        }
        let line = values
            .into_iter()
            .map(csv_num)
            .collect::<Vec<_>>()
            .join(",");
        self.write(&line, true);
        self.rows += 1;
        self.last = Some(d);
    }

    fn crossing(&mut self, c: &AzimuthCrossing) {
        let a = AzimuthRow::of(c);
        if let Some(k) = &mut self.kept {
            k.crossings.push(a);
        }
        let line = format!(
            "{},{},{},{}",
            csv_num(a.t_s),
            a.blade,
            a.azimuth_deg,
            csv_num(a.beta_deg)
        );
        self.write(&line, false);
        self.crossings += 1;
    }
}

/// State in user units, for `summary.json`.
#[derive(Serialize)]
struct StateJson {
    rotor_speed_rpm: f64,
    rotor_speed_rad_s: f64,
    azimuth_deg: f64,
    beta_deg: Vec<f64>,
    beta_dot_deg_s: Vec<f64>,
    induced_velocity_m_s: f64,
}

fn state_json(state: StateView) -> StateJson {
    let blades = state.blades();
    StateJson {
        rotor_speed_rpm: rad_s_to_rpm(state.rotor_speed_rad_s()),
        rotor_speed_rad_s: state.rotor_speed_rad_s(),
        azimuth_deg: rad_to_deg(wrap_two_pi(state.azimuth_rad())),
        beta_deg: (0..blades).map(|n| rad_to_deg(state.flap_rad(n))).collect(),
        beta_dot_deg_s: (0..blades)
            .map(|n| rad_to_deg(state.flap_rate_rad_s(n)))
            .collect(),
        induced_velocity_m_s: state.induced_velocity_m_s(),
    }
}

#[derive(Serialize)]
struct ExtremeRpm {
    min_rpm: f64,
    min_t_s: f64,
    max_rpm: f64,
    max_t_s: f64,
}

#[derive(Serialize)]
struct FlapExtremes {
    blade: usize,
    min_deg: f64,
    min_t_s: f64,
    max_deg: f64,
    max_t_s: f64,
}

/// A teetering hub's teeter angle: its extremes (blade 1's flap less the
/// precone, β_T = β_1 − β_p) and whether the beam reached a teeter stop.
#[derive(Serialize)]
struct TeeterJson {
    min_deg: f64,
    min_t_s: f64,
    max_deg: f64,
    max_t_s: f64,
    stop_contact: bool,
}

#[derive(Serialize)]
struct FinalCoefficients {
    c_t: Option<f64>,
    mu: Option<f64>,
    inflow_ratio: Option<f64>,
}

#[derive(Serialize)]
struct SummaryJson<'a> {
    autorotor_version: &'a str,
    preset: Option<&'a str>,
    blades: usize,
    /// The run reached `maneuver.duration_s` (always true here; a stopped
    /// run's summary is [`incomplete_summary_json`]).
    complete: bool,
    /// How the run was settled before t = 0: "none", "revolutions" or
    /// "periodic" (docs/theory.md §8.1), and the revolutions run (0 unless
    /// "revolutions", which a periodic settle falls back to where its trim
    /// does not converge).
    settle: &'static str,
    settle_revolutions: usize,
    steps: usize,
    final_time_s: f64,
    history_rows: usize,
    azimuth_crossings: usize,
    rotor_speed: ExtremeRpm,
    flap: Vec<FlapExtremes>,
    stop_contact: bool,
    /// Only for a teetering hub (an articulated rotor's summary is unchanged).
    #[serde(skip_serializing_if = "Option::is_none")]
    teeter: Option<TeeterJson>,
    initial_state: StateJson,
    final_state: StateJson,
    final_coefficients: FinalCoefficients,
    #[serde(skip_serializing_if = "Option::is_none")]
    safety: Option<&'a SafetyJson>,
}

/// What `summary.json` needs beyond the core's [`Summary`].
pub struct SummaryInput<'a> {
    pub preset: Option<&'a str>,
    pub blades: usize,
    /// Where the states are in the summary's state vectors.
    pub layout: StateLayout,
    pub history_rows: usize,
    pub azimuth_crossings: usize,
    pub last: Option<Derived>,
    /// The run's safety metrics and verdict (docs/theory.md §18).
    pub safety: Option<SafetyJson>,
}

/// The run summary as pretty-printed JSON (no wall-clock times, so the same
/// run always gives the same text). Non-finite numbers become `null`.
pub fn summary_json(s: &Summary, input: &SummaryInput) -> String {
    let deg = |e: &Extreme| rad_to_deg(e.value);
    let flap = s
        .flap_min
        .iter()
        .zip(&s.flap_max)
        .enumerate()
        .map(|(n, (lo, hi))| FlapExtremes {
            blade: n + 1,
            min_deg: deg(lo),
            min_t_s: lo.t_s,
            max_deg: deg(hi),
            max_t_s: hi.t_s,
        })
        .collect();
    let last = input.last.unwrap_or_default();
    // A teetering hub has no flap stops: its stop contact is the teeter stops'.
    let teeter = match (input.layout.flap, s.flap_min.first(), s.flap_max.first()) {
        (FlapStates::Teeter { precone_rad }, Some(lo), Some(hi)) => Some(TeeterJson {
            min_deg: rad_to_deg(lo.value - precone_rad),
            min_t_s: lo.t_s,
            max_deg: rad_to_deg(hi.value - precone_rad),
            max_t_s: hi.t_s,
            stop_contact: s.stop_contact,
        }),
        _ => None,
    };
    let json = SummaryJson {
        autorotor_version: env!("CARGO_PKG_VERSION"),
        preset: input.preset,
        blades: input.blades,
        complete: true,
        settle: match s.settled {
            Settle::None => "none",
            Settle::Revolutions(_) => SettleKind::Revolutions.name(),
            Settle::Periodic { .. } => SettleKind::Periodic.name(),
        },
        settle_revolutions: match s.settled {
            Settle::Revolutions(n) => n,
            _ => 0,
        },
        steps: s.steps,
        final_time_s: s.final_time_s,
        history_rows: input.history_rows,
        azimuth_crossings: input.azimuth_crossings,
        rotor_speed: ExtremeRpm {
            min_rpm: rad_s_to_rpm(s.rotor_speed_min.value),
            min_t_s: s.rotor_speed_min.t_s,
            max_rpm: rad_s_to_rpm(s.rotor_speed_max.value),
            max_t_s: s.rotor_speed_max.t_s,
        },
        flap,
        stop_contact: s.stop_contact,
        teeter,
        initial_state: state_json(input.layout.view(&s.initial_state)),
        final_state: state_json(input.layout.view(&s.final_state)),
        final_coefficients: FinalCoefficients {
            c_t: last.c_t,
            mu: last.mu,
            inflow_ratio: last.inflow_ratio,
        },
        safety: input.safety.as_ref(),
    };
    let mut text = serde_json::to_string_pretty(&json).unwrap_or_else(|e| {
        // Serialising these plain structs cannot fail; keep a valid file anyway.
        format!("{{\"error\": \"{e}\"}}")
    });
    text.push('\n');
    text
}

/// `summary.json` of a run stopped by a numerical failure: `"complete":
/// false`, why it stopped, and how much was written.
pub fn incomplete_summary_json(stopped: &str, input: &SummaryInput) -> String {
    #[derive(Serialize)]
    struct Stopped<'a> {
        autorotor_version: &'a str,
        preset: Option<&'a str>,
        blades: usize,
        complete: bool,
        stopped: &'a str,
        history_rows: usize,
        azimuth_crossings: usize,
        #[serde(skip_serializing_if = "Option::is_none")]
        safety: Option<&'a SafetyJson>,
    }
    let json = Stopped {
        autorotor_version: env!("CARGO_PKG_VERSION"),
        preset: input.preset,
        blades: input.blades,
        complete: false,
        stopped,
        history_rows: input.history_rows,
        azimuth_crossings: input.azimuth_crossings,
        safety: input.safety.as_ref(),
    };
    let mut text =
        serde_json::to_string_pretty(&json).unwrap_or_else(|_| "{\"complete\": false}".to_string());
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_has_units() {
        let h = history_header(3, false);
        assert_eq!(h.len(), 12 + 6 + 11 + 5);
        assert!(h.ends_with(&[
            "hub_thrust_n".to_string(),
            "hub_h_force_n".to_string(),
            "hub_side_force_n".to_string(),
            "hub_roll_moment_nm".to_string(),
            "hub_pitch_moment_nm".to_string(),
        ]));
        assert!(h.contains(&"beta_3_deg".to_string()));
        assert!(h.contains(&"beta_dot_1_deg_s".to_string()));
    }

    /// A clockwise rotor's history is the counter-clockwise one with the
    /// lateral body-axis channels' signs changed: the side forces and the
    /// hub's rolling moment; the hub's thrust, H-force and pitch stay.
    #[test]
    fn clockwise_rotor_mirrors_the_lateral_hub_loads() {
        use autorotor_core::aero::AeroModel;
        use autorotor_core::airfoil::Section;
        use autorotor_core::model::atmosphere::Atmosphere;
        use autorotor_core::model::presets;
        use autorotor_core::model::rotor::Rotation;
        use autorotor_core::rotor_system::{Maneuver, ModelOptions};
        use autorotor_core::simulate::{simulate, InitialConditions, SimulationSpec};

        let run = |rotation: Rotation| {
            let p = presets::find("prototype-30ft").unwrap();
            let mut rotor = p.rotor;
            rotor.rotation = rotation;
            let model = RotorModel::new(
                rotor,
                AeroModel::Section(Section::Parametric(p.section)),
                Atmosphere::sea_level(),
                ModelOptions::default(),
            );
            let man = Maneuver::steady(0.07, 36.48, 0.1);
            let spec = SimulationSpec::for_rotor_speed(0.2, 40.0);
            let init = InitialConditions::uniform(3, 40.0, 0.06);
            let mut rec = MemoryRecorder::new(model.clone(), None);
            simulate(&model, &man, &init, &spec, &mut rec).unwrap();
            rec.rows
        };
        let (ccw, cw) = (run(Rotation::CounterClockwise), run(Rotation::Clockwise));
        let h = history_header(3, false);
        let col = |name: &str| h.iter().position(|c| c == name).unwrap();
        let mirrored = ["side_force_n", "hub_side_force_n", "hub_roll_moment_nm"];
        let kept = [
            "thrust_n",
            "hub_thrust_n",
            "hub_h_force_n",
            "hub_pitch_moment_nm",
        ];
        assert_eq!(ccw.len(), cw.len());
        for (a, b) in ccw.iter().zip(&cw) {
            for name in mirrored {
                assert_eq!(a[col(name)], -b[col(name)], "{name}");
            }
            for name in kept {
                assert_eq!(a[col(name)], b[col(name)], "{name}");
            }
        }
        assert!(ccw.iter().any(|r| r[col("hub_roll_moment_nm")].abs() > 1.0));
    }
}
