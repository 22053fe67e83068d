//! The inputs of every analysis: the example configurations (embedded, so
//! the report can say exactly which file ran) and the Table 3 template, each
//! edited key by key (overrides of the typed configuration,
//! [`autorotor_config::overrides`]) and built by the same configuration
//! pipeline as `simulate` and the steady commands.

use std::path::Path;

use autorotor_config::overrides::Override;
use autorotor_core::steady::map::MapOptions;

use crate::args::Arg;
use crate::config::build::{build, RunSetup};
use crate::config::{Loaded, Parsed, Purpose};
use crate::error::AppError;
use crate::steady::{self, SteadySetup};

/// A configuration file of `examples/`, compiled in.
#[derive(Clone, Copy, Debug)]
pub struct Example {
    pub path: &'static str,
    pub text: &'static str,
}

pub const FIG11: Example = Example {
    path: "examples/fig11.toml",
    text: include_str!("../../../../examples/fig11.toml"),
};
pub const FIG12: Example = Example {
    path: "examples/fig12.toml",
    text: include_str!("../../../../examples/fig12.toml"),
};
pub const FIG13: Example = Example {
    path: "examples/fig13.toml",
    text: include_str!("../../../../examples/fig13.toml"),
};
pub const FIG14: Example = Example {
    path: "examples/fig14.toml",
    text: include_str!("../../../../examples/fig14.toml"),
};

/// A configuration: where it came from, and the keys changed since.
#[derive(Clone, Debug)]
pub struct Input {
    /// The file (or template) it started from.
    pub source: String,
    text: &'static str,
    overrides: Vec<Override>,
    /// `key = value` of each edit, in order.
    pub edits: Vec<String>,
}

impl Input {
    /// An example file as it is.
    pub fn example(e: &Example) -> Input {
        Input::parse(e.path, e.text)
    }

    /// A configuration text named `source` (compiled-in text: it is read
    /// when the input is loaded).
    pub fn parse(source: &str, text: &'static str) -> Input {
        Input {
            source: source.to_string(),
            text,
            overrides: Vec::new(),
            edits: Vec::new(),
        }
    }

    /// The same configuration with `key` (dotted) set to the TOML value
    /// `value` (a number, a string in quotes, an inline table …).
    pub fn with(mut self, key: &str, value: &str) -> Input {
        let o = Override::parse(key, value).unwrap_or_else(|e| panic!("{key}: {e}"));
        self.overrides.push(o);
        self.edits.push(format!("{key} = {value}"));
        self
    }

    /// "examples/fig13.toml" or "examples/fig13.toml with a = 1, b = 2".
    pub fn describe(&self) -> String {
        if self.edits.is_empty() {
            self.source.clone()
        } else {
            format!("{} with {}", self.source, self.edits.join(", "))
        }
    }

    /// The configuration, edits applied, resolved for `purpose`.
    pub fn load(&self, purpose: Purpose) -> Result<Loaded, AppError> {
        let parsed = Parsed::new(self.describe(), self.text.to_string(), Path::new("."))?;
        Ok(parsed.load_with(&self.overrides, Arg::Keyword("edits"), purpose)?)
    }

    /// The core types of a simulation, and the resolved configuration.
    pub fn run_setup(&self) -> Result<(RunSetup, Loaded), AppError> {
        let loaded = self.load(Purpose::Simulate)?;
        let setup = build(&loaded.resolved, &loaded.src)?;
        Ok((setup, loaded))
    }

    /// The steady setup: the manoeuvre's inputs at t = 0, the `[equilibria]` scan.
    pub fn steady_setup(&self) -> Result<SteadySetup, AppError> {
        steady::setup(&self.load(Purpose::Steady)?)
    }
}

/// Map options over the `[equilibria]` rotor-speed range of `setup`, with
/// its trim options and `scan_points` torque-curve points per shaft angle.
pub fn map_options(setup: &SteadySetup, scan_points: usize) -> Result<MapOptions, AppError> {
    let speeds = (setup.scan.speeds.with_points(scan_points))
        .map_err(|e| AppError::Usage(format!("the map's scan: {e}")))?;
    Ok(MapOptions {
        equilibrium: setup.options,
        ..MapOptions::new(speeds)
    })
}

/// A TOML float literal.
pub fn toml_num(v: f64) -> String {
    crate::format::toml_float(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::resolved::AirfoilCfg;

    #[test]
    fn examples_build_and_edits_apply() {
        for e in [FIG11, FIG12, FIG13, FIG14] {
            Input::example(&e).run_setup().unwrap();
        }
        let input = Input::example(&FIG12).with("initial.rotor_speed_rad_s", "33.5");
        assert_eq!(
            input.describe(),
            "examples/fig12.toml with initial.rotor_speed_rad_s = 33.5"
        );
        let (setup, _) = input.run_setup().unwrap();
        assert_eq!(setup.init.rotor_speed_rad_s, 33.5);
        let shipped = Input::example(&FIG13).with("airfoil.kind", "\"shipped\"");
        let loaded = shipped.load(Purpose::Steady).unwrap();
        assert!(matches!(
            loaded.resolved.airfoil,
            AirfoilCfg::Shipped { .. }
        ));
        shipped.steady_setup().unwrap();
    }
}
