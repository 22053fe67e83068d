//! Helpers shared by the CLI test files: run the real binary, read its
//! output, write test inputs. (Each test file uses part of them.)
#![allow(dead_code)]

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub const BIN: &str = env!("CARGO_BIN_EXE_autorotor");
pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Run `autorotor ARGS` (no colours in messages).
pub fn autorotor(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("the autorotor binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The error message with miette's line wrapping undone, for content checks.
pub fn stderr_joined(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr)
        .lines()
        .map(|l| l.trim_start_matches(['│', '×', ' ']).trim_end())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Write `text` to `dir/name`; returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    fs::write(&path, text).expect("write test file");
    path
}

pub fn path_str(p: &Path) -> &str {
    p.to_str().expect("test paths are UTF-8")
}

/// `simulate CONFIG --out DIR`.
pub fn simulate(config: &Path, out: &Path) -> Output {
    autorotor(&["simulate", path_str(config), "--out", path_str(out)])
}

/// The 3 ft model driven to run away by a huge external torque: a
/// numerical stop (exit code 1) within a fraction of a second.
pub const RUNAWAY_3FT: &str = include_str!("../scenarios/runaway_3ft.toml");

/// The 30 ft rotor flown by a pilot through a pushover to 0.2 g, without
/// the aircraft's mass (each test adds its own).
pub const PILOTED_30FT: &str = include_str!("../scenarios/piloted_30ft.toml");

/// The 30 ft rotor at the paper's operating point for the steady commands:
/// no duration; a narrow rotor-speed range around the autorotation (about
/// 375 rpm with the §12 parametric section, pinned here: the shipped NACA 0015
/// default autorotates near 411 rpm) with few scan points, and a coarse
/// azimuth step and quadrature (keep it fast).
pub const STEADY: &str = include_str!("../scenarios/steady_30ft.toml");
