//! The configuration file: reading, TOML and type errors, resolution and
//! conversion to the core's types.
//!
//! Pipeline: text → [`ConfigSource`] (TOML syntax, spans) → [`raw::RawConfig`]
//! (serde, types, unknown keys) → [`Resolved`] (defaults, preset values,
//! ranges; user units) → [`build::RunSetup`] (SI core types). Every error on
//! the way is a [`ConfigError`] that names the key and points at its line.

pub mod build;
pub mod raw;
pub mod resolve;
pub mod resolved;
pub mod schema;

use std::path::{Path, PathBuf};

use crate::args::Arg;
use crate::error::{AppError, ConfigError};
use crate::overrides::{self, Override, Refusal};
use crate::source::{ConfigSource, Spot, SyntaxError};

pub use resolved::Resolved;

/// What the configuration is read for: it decides which keys are required.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Purpose {
    /// `simulate`: `maneuver.duration_s` is required.
    Simulate,
    /// The steady commands (`trim`, `torque-curve`, `hump`, `sweep`): the
    /// duration is optional and the `[equilibria]` defaults must exist.
    Steady,
}

/// A configuration file, parsed and resolved.
pub struct Loaded {
    pub src: ConfigSource,
    pub resolved: Resolved,
}

/// Read a configuration file's text.
pub fn read(path: &Path) -> Result<String, AppError> {
    crate::files::read_text(
        path,
        crate::files::MAX_CONFIG_BYTES,
        "the configuration file",
    )
}

/// The directory relative airfoil paths of the file at `path` are taken from.
pub fn base_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Read, parse and resolve the configuration at `path`.
pub fn load(path: &Path, purpose: Purpose) -> Result<Loaded, AppError> {
    let text = read(path)?;
    Ok(load_text(
        path.display().to_string(),
        text,
        base_dir(path),
        purpose,
    )?)
}

/// Parse and resolve a configuration text named `name` (for messages).
pub fn load_text(
    name: String,
    text: String,
    base_dir: &Path,
    purpose: Purpose,
) -> Result<Loaded, ConfigError> {
    Parsed::new(name, text, base_dir)?.load(purpose)
}

/// A configuration text parsed once: its source (for messages) and its raw
/// values. [`Parsed::load`] resolves it as it is; [`Parsed::load_with`]
/// applies overrides to a copy of the raw values first (each point of a
/// sweep), so the text is parsed once however often it is loaded.
pub struct Parsed {
    src: ConfigSource,
    raw: raw::RawConfig,
    base_dir: PathBuf,
}

/// Why a configuration with overrides cannot be loaded.
#[derive(Debug)]
pub enum OverrideError {
    /// An override's key cannot be set (unknown, or inside a value that is
    /// not a table); the message says why.
    Key { key: String, message: String },
    /// The configuration with the overrides is invalid (a value of the
    /// wrong type included), located in the file or at the override.
    Config(ConfigError),
}

impl From<ConfigError> for OverrideError {
    fn from(e: ConfigError) -> OverrideError {
        OverrideError::Config(e)
    }
}

impl From<OverrideError> for AppError {
    /// A key that cannot be set is a usage error, "`key` (override): why".
    fn from(e: OverrideError) -> AppError {
        match e {
            OverrideError::Key { key, message } => {
                AppError::Usage(format!("{key} (override): {message}"))
            }
            OverrideError::Config(e) => e.into(),
        }
    }
}

impl Parsed {
    /// Parse a configuration text named `name` (for messages): TOML syntax,
    /// types and unknown keys; relative airfoil paths are later taken from
    /// `base_dir`.
    pub fn new(
        name: impl Into<String>,
        text: String,
        base_dir: &Path,
    ) -> Result<Parsed, ConfigError> {
        let (src, syntax) = ConfigSource::new(name, text);
        if let Some(e) = syntax {
            return Err(syntax_error(&src, &e));
        }
        refuse_positional_tables(&src)?;
        let raw = toml::from_str(src.text()).map_err(|e| toml_error(&src, &e))?;
        Ok(Parsed {
            src,
            raw,
            base_dir: base_dir.to_path_buf(),
        })
    }

    /// The configuration's text.
    pub fn text(&self) -> &str {
        self.src.text()
    }

    /// Resolve the configuration for `purpose`.
    pub fn load(&self, purpose: Purpose) -> Result<Loaded, ConfigError> {
        let resolved = resolve::resolve(&self.src, &self.raw, &self.base_dir, purpose)?;
        Ok(Loaded {
            src: self.src.clone(),
            resolved,
        })
    }

    /// Resolve the configuration for `purpose` with `overrides` set on top
    /// of it, in order (a later one wins), each applied to the typed raw
    /// values ([`crate::overrides`]); messages about an override's key point
    /// at the override, named after `by` (the flag or keyword that gave them).
    pub fn load_with(
        &self,
        overrides: &[Override],
        by: Arg,
        purpose: Purpose,
    ) -> Result<Loaded, OverrideError> {
        if overrides.is_empty() {
            return Ok(self.load(purpose)?);
        }
        let shown: Vec<String> = overrides.iter().map(Override::value_text).collect();
        let src = self.src.with_overrides(
            by.name(),
            overrides.iter().map(|o| o.key.as_str()).zip(shown),
        );
        let mut raw = self.raw.clone();
        for (i, o) in overrides.iter().enumerate() {
            overrides::apply(&mut raw, o).map_err(|refusal| match refusal {
                Refusal::Key(message) => OverrideError::Key {
                    key: o.key.clone(),
                    message,
                },
                Refusal::Type(message) => OverrideError::Config(serde_error(
                    &src,
                    Some(Spot::Override(i)),
                    &o.key,
                    &message,
                )),
            })?;
        }
        let resolved = resolve::resolve(&src, &raw, &self.base_dir, purpose)?;
        Ok(Loaded { src, resolved })
    }
}

/// A TOML syntax error of a configuration text, as a located [`ConfigError`]
/// (for texts parsed by other means, like `sweep`'s base document).
pub fn syntax_error_of(name: &str, text: &str) -> Option<ConfigError> {
    let (src, syntax) = ConfigSource::new(name, text.to_string());
    syntax.map(|e| syntax_error(&src, &e))
}

/// The key a syntax error is probably about: the text before `=` on the
/// error's line, under the last `[table]` header above it.
fn key_near(src: &ConfigSource, offset: usize) -> Option<String> {
    let text = src.text();
    let offset = offset.min(text.len());
    let line_start = text.get(..offset)?.rfind('\n').map_or(0, |i| i + 1);
    let line_end = text
        .get(offset..)?
        .find('\n')
        .map_or(text.len(), |i| offset + i);
    let line = text.get(line_start..line_end)?;
    let (key, _) = line.split_once('=')?;
    let key = key.trim().trim_matches('"');
    if key.is_empty() || key.contains(['[', ']', '#']) {
        return None;
    }
    let table = text
        .get(..line_start)?
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('[') && !l.starts_with("[["))
        .and_then(|l| l.strip_prefix('['))
        .and_then(|l| l.split(']').next())
        .map(str::trim);
    Some(match table {
        Some(t) if !t.is_empty() => format!("{t}.{key}"),
        _ => key.to_string(),
    })
}

fn syntax_error(src: &ConfigSource, e: &SyntaxError) -> ConfigError {
    let key = key_near(src, e.span.start).unwrap_or_default();
    let message = e.message.replace('\n', "; ");
    let mut err = ConfigError::at(
        src,
        Some(Spot::File(e.span.clone())),
        &key,
        format!("TOML syntax error: {message}"),
        "here",
    );
    err = err.with_help(if key.is_empty() {
        "the file is not valid TOML (https://toml.io): check brackets, quotes and `key = value` lines"
            .to_string()
    } else {
        format!(
            "the file is not valid TOML here (https://toml.io)\n{}",
            schema::describe(&key)
        )
    });
    err
}

/// Where a table is expected, an array is refused: serde would read it as
/// the table's fields by position (`numerics = [1.0, 95.0, …]`), which no
/// reader of the file could check. Arrays are values only of the keys that
/// take lists (per-blade values, schedule knots, airfoil files).
fn refuse_positional_tables(src: &ConfigSource) -> Result<(), ConfigError> {
    for (path, span) in src.arrays() {
        let Some(table) = schema::expected_table(&path) else {
            continue;
        };
        return Err(ConfigError::at(
            src,
            span.map(Spot::File),
            &path,
            format!("wrong type: expected {table}, found an array"),
            "an array",
        )
        .with_help(format!(
            "give the fields by name (`key = value`); an array's values by position are not accepted\n{}",
            schema::describe(&path)
        )));
    }
    Ok(())
}

/// "invalid type: string \"a\", expected f64" → "wrong type: expected a
/// number, found string \"a\"".
fn type_message(message: &str) -> String {
    let Some((found, expected)) = message
        .strip_prefix("invalid type: ")
        .and_then(|rest| rest.split_once(", expected "))
    else {
        return message.to_string();
    };
    let expected = match expected {
        "f64" => "a number",
        "i64" | "u64" | "usize" => "an integer",
        "a boolean" | "bool" => "true or false",
        other => other,
    };
    format!("wrong type: expected {expected}, found {found}")
}

/// Names quoted in backticks in a serde message, in order.
fn backticked(message: &str) -> Vec<&str> {
    message.split('`').skip(1).step_by(2).collect()
}

/// A type error, unknown key or unknown enum value from serde, located by
/// its span and named by the key path found there.
fn toml_error(src: &ConfigSource, e: &toml::de::Error) -> ConfigError {
    let message = e.message().trim().replace('\n', "; ");
    let span = e.span();
    let path = span
        .as_ref()
        .and_then(|s| src.path_at(s.start))
        .unwrap_or_default();
    serde_error(src, span.map(Spot::File), &path, &message)
}

/// serde's `message` about the value of `path` (at `spot`): a wrong type,
/// an unknown key or an unknown choice, in words.
fn serde_error(src: &ConfigSource, spot: Option<Spot>, path: &str, message: &str) -> ConfigError {
    let names = backticked(message);
    if message.starts_with("unknown field") {
        let unknown = names.first().copied().unwrap_or("");
        let candidates: Vec<&str> = names.iter().skip(1).copied().collect();
        let table = path
            .rsplit_once('.')
            .map_or(String::new(), |(t, _)| t.to_string());
        let mut err = ConfigError::at(
            src,
            spot,
            path,
            "unknown key".to_string(),
            "not a key of this table",
        );
        let suggestion = schema::closest(unknown, candidates.iter().copied());
        let elsewhere = schema::paths_ending_with(unknown);
        let where_ = if table.is_empty() {
            "at the top level".to_string()
        } else {
            format!("in [{table}]")
        };
        if let Some(s) = suggestion {
            err = err.with_help(format!("did you mean `{s}`?"));
        } else if let Some(p) = elsewhere.first() {
            err = err.with_help(format!(
                "`{unknown}` belongs elsewhere: did you mean `{p}` (in [{}])?",
                p.rsplit_once('.').map_or("", |(t, _)| t)
            ));
        }
        return err.add_help(format!("the keys {where_} are: {}", candidates.join(", ")));
    }
    if message.starts_with("unknown variant") {
        let given = names.first().copied().unwrap_or("");
        let valid: Vec<&str> = names.iter().skip(1).copied().collect();
        let quoted: Vec<String> = valid.iter().map(|v| format!("\"{v}\"")).collect();
        let mut err = ConfigError::at(
            src,
            spot,
            path,
            format!(
                "unknown value \"{given}\": must be one of {}",
                quoted.join(", ")
            ),
            "unknown value",
        )
        .with_help(schema::describe(path));
        if let Some(s) = schema::closest(given, valid.iter().copied()) {
            err = err.add_help(format!("did you mean \"{s}\"?"));
        }
        return err;
    }
    let what = type_message(message);
    ConfigError::at(src, spot, path, what, "wrong type").with_help(schema::describe(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_err(text: &str) -> ConfigError {
        let (src, syn) = ConfigSource::new("t.toml", text.to_string());
        if let Some(e) = syn {
            return syntax_error(&src, &e);
        }
        match toml::from_str::<raw::RawConfig>(text) {
            Err(e) => toml_error(&src, &e),
            Ok(raw) => match resolve::resolve(&src, &raw, Path::new("."), Purpose::Simulate) {
                Err(e) => e,
                Ok(_) => panic!("no error for {text:?}"),
            },
        }
    }

    #[test]
    fn serde_errors_name_the_key() {
        let e = parse_err("[rotor]\nradus_m = 3\n");
        assert!(
            e.message.starts_with("rotor.radus_m (line 2"),
            "{}",
            e.message
        );
        assert!(e.help.as_deref().unwrap_or("").contains("radius_m"));
        let e = parse_err("[rotor]\nradius_m = \"big\"\n");
        assert!(
            e.message.contains("rotor.radius_m (line 2"),
            "{}",
            e.message
        );
        assert!(e.help.as_deref().unwrap_or("").contains("in m"));
        let e = parse_err("[model]\ninflow = \"pit-peters\"\n");
        assert!(e.message.contains("model.inflow"), "{}", e.message);
        assert!(e.help.as_deref().unwrap_or("").contains("pitt-peters"));
        let e = parse_err("radius_m = 3\n");
        assert!(e.help.as_deref().unwrap_or("").contains("rotor.radius_m"));
    }

    #[test]
    fn syntax_errors_name_the_key() {
        let e = parse_err("[rotor]\nradius_m = 4.5.2\n");
        assert!(e.message.contains("rotor.radius_m"), "{}", e.message);
        assert!(e.message.contains("line 2"), "{}", e.message);
    }
}
