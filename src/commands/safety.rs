//! `autorotor safety`: run the simulation of a configuration, judge it
//! against its `[limits]` and `[safety]` rules with the hump speed at the
//! run's final inputs (docs/theory.md §18), and print the verdict and the
//! numbers behind it. With `--out DIR` the run's files are written as by
//! `simulate` (its `summary.json` carries the same verdict); with `--json`
//! the safety record is printed as JSON instead of text.

use crate::cli::SafetyArgs;
use crate::config::build::build;
use crate::config::{self, Purpose};
use crate::error::AppError;
use crate::format::json_pretty;
use crate::run::{self, Judging};
use crate::steady;

pub fn run(args: &SafetyArgs) -> Result<(), AppError> {
    let loaded = config::load(&args.config, Purpose::Simulate)?;
    let res = &loaded.resolved;
    let setup = build(res, &loaded.src)?;
    // The hump check needs the [equilibria] range (absent only for a rotor
    // that starts at rest with no [equilibria] keys).
    let steady_setup = steady::setup(&loaded).ok();
    let source = crate::figures::source_name(&args.config);
    let judging = Judging {
        hump: steady_setup.as_ref(),
    };
    let (safety, stopped) = match &args.out {
        Some(out) => match run::run_judged(
            setup,
            res,
            out,
            judging,
            args.plot.then_some(source.as_str()),
        )? {
            Ok(o) => (o.safety, None),
            Err(s) => (s.safety, Some(AppError::Simulation(s.error))),
        },
        None => {
            let (safety, stopped) = run::safety_only(&setup, judging);
            (safety, stopped.map(AppError::Simulation))
        }
    };
    if args.json {
        print!("{}", json_pretty(&safety.to_json(judging.hump.is_some())));
    } else if !args.quiet {
        print!("{}", safety.report_text());
    }
    match stopped {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
