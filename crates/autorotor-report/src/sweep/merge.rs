//! `autorotor merge`: join the part files of a sharded sweep into the files
//! of the whole sweep, after checking that the parts belong to one sweep
//! (same autorotor version, analysis, configuration hash, grid and shard
//! count), that no shard is given twice and that none is missing.

use std::collections::BTreeMap;
use std::path::PathBuf;

use super::grid::Grid;
use super::part::Part;
use super::Analysis;
use super::{write_outputs, Computed};
use crate::args::Arg;
use crate::error::AppError;
use crate::format::csv_num;

/// Whether a file name is that of a part file.
fn is_part_name(name: &str) -> bool {
    name.starts_with("sweep-part-") && name.ends_with(".json")
}

/// The part files named by the arguments (directories expanded, sorted by name).
fn part_paths(args: &[PathBuf]) -> Result<Vec<PathBuf>, AppError> {
    let mut out = Vec::new();
    for p in args {
        if !p.is_dir() {
            out.push(p.clone());
            continue;
        }
        let entries = std::fs::read_dir(p)
            .map_err(|e| AppError::io(format!("cannot read the directory {}", p.display()), e))?;
        let mut found: Vec<PathBuf> = entries
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|f| {
                f.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(is_part_name)
            })
            .collect();
        if found.is_empty() {
            return Err(AppError::Usage(format!(
                "{}: no part files (sweep-part-K-of-N.json) in this directory",
                p.display()
            )));
        }
        found.sort();
        out.extend(found);
    }
    Ok(out)
}

/// The first field in which two parts differ, if any.
fn difference(a: &Part, b: &Part) -> Option<String> {
    let pair = |what: &str, x: &dyn std::fmt::Display, y: &dyn std::fmt::Display| {
        Some(format!("{what} ({x} vs {y})"))
    };
    if a.autorotor_version != b.autorotor_version {
        return pair(
            "autorotor versions",
            &a.autorotor_version,
            &b.autorotor_version,
        );
    }
    if a.analysis != b.analysis {
        return pair("analyses", &a.analysis, &b.analysis);
    }
    if a.config_hash != b.config_hash {
        return pair("configurations", &a.config_hash, &b.config_hash);
    }
    if a.points != b.points || a.axes != b.axes {
        let axes = |p: &Part| {
            p.axes
                .iter()
                .map(|x| format!("{}={}", x.key, x.spec))
                .collect::<Vec<_>>()
                .join(" ")
        };
        if axes(a) != axes(b) {
            return pair("grids", &axes(a), &axes(b));
        }
        if a.points != b.points {
            return pair("grid sizes", &a.points, &b.points);
        }
        // The same axes as written, different values (an edited part file).
        let (x, y) = a.axes.iter().zip(&b.axes).find(|(x, y)| x != y)?;
        let values = |v: &[f64]| v.iter().map(|&n| csv_num(n)).collect::<Vec<_>>().join(",");
        return Some(format!(
            "values of the grid axis {} ({} vs {})",
            x.key,
            values(&x.values),
            values(&y.values)
        ));
    }
    if a.shard.n != b.shard.n {
        return pair("shard counts", &a.shard.n, &b.shard.n);
    }
    None
}

#[derive(Clone, Debug)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
pub struct MergeArgs {
    /// Part files (sweep-part-K-of-N.json), or directories holding them.
    #[cfg_attr(feature = "cli", arg(required = true, value_name = "PART"))]
    pub parts: Vec<PathBuf>,
    /// Output directory (created if missing; existing output files are replaced).
    #[cfg_attr(feature = "cli", arg(long, short, value_name = "DIR"))]
    pub out: PathBuf,
    /// Also draw the merged sweep: sweep.png and sweep.svg, and envelope.png and
    /// envelope.svg for an envelope of two keys (as `sweep --plot`, `envelope --plot`).
    #[cfg_attr(feature = "cli", arg(long))]
    pub plot: bool,
    /// Print nothing on success.
    #[cfg_attr(feature = "cli", arg(long, short))]
    pub quiet: bool,
}

/// Join the parts of one sharded sweep (each with its name for messages)
/// into the whole sweep, after checking that they belong together and that
/// every shard is there exactly once.
pub fn join(parts: &[(String, Part)]) -> Result<Computed, AppError> {
    let Some((first_path, first)) = parts.first() else {
        return Err(AppError::Usage("merge needs at least one part file".into()));
    };
    let mut by_shard: BTreeMap<usize, &str> = BTreeMap::new();
    for (path, part) in parts {
        if let Some(d) = difference(first, part) {
            return Err(AppError::Usage(format!(
                "{} and {} are parts of different sweeps: their {d} differ",
                first_path, path
            )));
        }
        if let Some(other) = by_shard.insert(part.shard.k, path) {
            return Err(AppError::Usage(format!(
                "{} and {} both hold shard {}/{}: the parts overlap",
                other, path, part.shard.k, part.shard.n
            )));
        }
    }
    let n = first.shard.n;
    let missing: Vec<String> = (1..=n)
        .filter(|k| !by_shard.contains_key(k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(AppError::Usage(format!(
            "the parts are incomplete: shard{} {} missing (run `autorotor sweep … --shard K/{n}` \
             for each)",
            if missing.len() == 1 { "" } else { "s" },
            missing.join(", ")
        )));
    }
    let grid = Grid::new(first.axes.clone(), Arg::Keyword("the parts' axes"))?;
    if grid.len() != first.points {
        return Err(AppError::Usage(format!(
            "{}: its grid has {} points, not the {} it states",
            first_path,
            grid.len(),
            first.points
        )));
    }
    let analysis = Analysis::from_name(&first.analysis).ok_or_else(|| {
        AppError::Usage(format!(
            "{}: unknown analysis \"{}\"",
            first_path, first.analysis
        ))
    })?;
    let mut rows: Vec<_> = parts.iter().flat_map(|(_, p)| p.rows.clone()).collect();
    rows.sort_by_key(|r| r.index);
    Ok(Computed {
        analysis,
        grid,
        config_text: first.config.clone(),
        shard: None,
        rows,
    })
}

/// Run `autorotor merge`.
pub fn run(args: &MergeArgs) -> Result<(), AppError> {
    let paths = part_paths(&args.parts)?;
    let parts = paths
        .iter()
        .map(|p| Part::read(p).map(|part| (p.display().to_string(), part)))
        .collect::<Result<Vec<_>, _>>()?;
    let c = join(&parts)?;
    if args.plot {
        super::check_plot(c.grid.axes.len(), None)?;
    }
    let written = write_outputs(
        &args.out,
        c.analysis,
        &c.grid,
        &c.config_text,
        &c.rows,
        args.plot,
    )?;
    if !args.quiet {
        println!(
            "merged {} parts of {} points ({} converged); wrote {} in {}",
            parts.len(),
            c.rows.len(),
            c.rows.iter().filter(|r| r.converged).count(),
            crate::files::names(&written),
            args.out.display()
        );
    }
    Ok(())
}
