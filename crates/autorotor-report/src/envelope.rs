//! `autorotor envelope`: the safety analysis (a time simulation of the
//! manoeuvre and its verdict, docs/theory.md §18) at every point of a grid
//! of configuration values — the depth and duration of an unloading, the
//! entry airspeed and the load factor a pilot pushes to, the collective and
//! the airspeed. It is a [`sweep`](crate::sweep) with
//! [`Analysis::Safety`]: the same grid, the same parallel workers, the same
//! shards and `merge`, the same `sweep.csv`/`sweep.json`, with the
//! verdict and the metrics of each run as its columns.

use crate::error::AppError;
use crate::sweep::{run_grid, Analysis, GridArgs};

/// The long help of `autorotor envelope`.
pub const ABOUT: &str = "\
Run the time simulation of CONFIG at every point of a grid of configuration values
(--param KEY=START:STOP:STEP, --values KEY=V1,V2,…; any numeric key, the manoeuvre's
included: maneuver.shaft_angle_deg.dip.depth, maneuver.shaft_angle_deg.dip.hold_s,
maneuver.load_factor.dip.depth, maneuver.airspeed_m_s, maneuver.collective_deg, …)
and judge each run as `autorotor simulate` does (docs/theory.md §18; the hump speed at
the final inputs is not checked here: `autorotor safety` checks one run). The points run
in parallel (--jobs), with a progress bar on a terminal; --shard K/N and `merge` split
the grid over a cluster with identical files.

Writes sweep.csv and sweep.json (one row per point: the grid values, whether the run
reached its duration, the verdict and the rule behind it, the minimum rotor speed and its
margin to limits.min_rotor_speed_rpm, the final and lowest per-revolution rotor speed,
the per-revolution load factor range, the lowest flap angle over the tail, the margin to
the stops, the stop contacts, the recovery time, and why a run stopped) and
sweep.config.toml. With --plot also sweep.png and sweep.svg (the verdict and the
metrics against the keys) and, for a grid of two keys, envelope.png and envelope.svg:
a map of the minimum rotor speed's margin to limits.min_rotor_speed_rpm (the minimum
rotor speed without a limit), one cell per point, with the boundaries between the
verdicts, beside a map of the verdicts and their rules.";

#[derive(Clone, Debug)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
pub struct EnvelopeArgs {
    #[cfg_attr(feature = "cli", command(flatten))]
    pub grid: GridArgs,
}

/// Run `autorotor envelope`.
pub fn run(args: &EnvelopeArgs) -> Result<(), AppError> {
    run_grid(&args.grid, Analysis::Safety).map(|_| ())
}
