//! # autorotor-report
//!
//! What autorotor writes beyond one configuration's numbers: the files of a
//! simulation run ([`run`]), sweeps of steady analyses over grids of
//! configuration values with their shards and merge ([`sweep`]), the plot
//! model and renderer with its embedded font ([`plot`]), the figures of a
//! run, a torque curve and a sweep ([`figures`]), and the
//! reproduction of Niemi & Gowda's paper with its report ([`reproduce`]).
//! The physics is in `autorotor-core`, the configuration in
//! `autorotor-config`; the `autorotor` binary only parses its arguments.

// The configuration crate's modules, under the names this crate's modules
// use for them.
use autorotor_config::{args, config, error, files, format, output, steady};

pub mod envelope;
pub mod figures;
pub mod plot;
pub mod reproduce;
pub mod run;
pub mod sweep;
