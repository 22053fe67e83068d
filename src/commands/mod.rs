//! The steady commands: `trim` ([`trim`]), `torque-curve` and `hump`
//! ([`curve`]). Each reads the configuration for the steady purpose, prints a
//! readable report and, with `--out DIR`, writes its JSON/CSV files and
//! `config.resolved.toml` (running the same command on that file reproduces
//! the files byte for byte). `airfoil` ([`airfoil`]) looks at, converts,
//! extends and plots airfoil section data. `safety` ([`safety`]) runs a
//! simulation and judges it against the rotor's limits. `reproduce`, `sweep` and `merge`
//! are run by `autorotor-report` directly.

pub mod airfoil;
pub mod curve;
pub mod safety;
pub mod trim;

use std::path::{Path, PathBuf};

use crate::config::Resolved;
pub use crate::error::unsolved;
use crate::error::AppError;
use crate::files;
use crate::run::RESOLVED_TOML;
use crate::steady::SteadyInputs;

/// Open an output directory: create it, remove the stale `outputs` of an
/// earlier run, and write `config.resolved.toml` (first, so it is there even
/// when the analysis fails).
pub fn open_out(out: &Path, res: &Resolved, outputs: &[&str]) -> Result<PathBuf, AppError> {
    files::ensure_dir(out)?;
    for name in outputs {
        files::remove_stale(out, name)?;
    }
    files::write(out, RESOLVED_TOML, &res.to_toml())
}

/// "wrote a, b in DIR".
pub fn wrote(paths: &[PathBuf], out: &Path) -> String {
    format!("wrote {} in {}\n", files::names(paths), out.display())
}

/// "  steady inputs (the manoeuvre at t = 0): V = …".
pub fn inputs_line(inputs: &SteadyInputs) -> String {
    format!(
        "  steady inputs (the manoeuvre at t = 0): {}\n",
        inputs.describe()
    )
}
