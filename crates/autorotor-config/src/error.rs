//! Error types of the command-line layer and their exit codes.
//!
//! | exit code | meaning |
//! |---|---|
//! | 0 | success |
//! | 1 | numerical failure: the simulation stopped ([`SimulationError`]: a run-away rotor, or a run that left the model's domain, e.g. a blade folded to \|β\| ≥ 90°), a trim did not converge, or no equilibrium was found where one was required |
//! | 2 | bad input (configuration, command line) or an I/O error |
//!
//! Configuration errors are [`miette`] diagnostics that point at the offending
//! line of the file: [`ConfigError`] carries the source text, a labelled span
//! and a help line.

use std::fmt;
use std::ops::Range;
use std::process::ExitCode;

use autorotor_core::simulate::SimulationError;
use miette::{Diagnostic, LabeledSpan, NamedSource, SourceCode};

use crate::source::{within, ConfigSource, Spot};

/// A problem with the configuration (or an airfoil file it names), located
/// in a source text.
#[derive(Debug)]
pub struct ConfigError {
    /// The one-line message; names the key, and the line when there is one.
    pub message: String,
    /// Text under the label at the span.
    pub label: String,
    /// Byte span in `source` (zero length for "here").
    pub span: Option<Range<usize>>,
    /// The file the span refers to (the config, or an airfoil table).
    pub source: Option<Box<NamedSource<String>>>,
    /// What the key is and how to fix it.
    pub help: Option<String>,
}

impl ConfigError {
    /// An error about `key`, located at `spot` in `src`. The message reads
    /// "`key` (line N, column M): what" at a span of the file, and
    /// "`key` (override): what" at an override that sets `key` (the snippet
    /// then shows the overrides' `key = value` lines).
    pub fn at(
        src: &ConfigSource,
        spot: Option<Spot>,
        key: &str,
        what: impl Into<String>,
        label: impl Into<String>,
    ) -> ConfigError {
        let what = what.into();
        // Where the message says it is, the span and the text shown there.
        let (place, span, source) = match spot {
            Some(Spot::File(s)) => {
                let (line, col) = src.line_col(s.start);
                let source = NamedSource::new(&src.name, src.text().to_string());
                (
                    Some(format!("line {line}, column {col}")),
                    Some(s),
                    Some(source),
                )
            }
            Some(Spot::Override(i)) => match src.shown_override(i) {
                Some((by, text, path, value)) => (
                    within(key, path).then(|| "override".to_string()),
                    Some(value),
                    Some(NamedSource::new(by, text.to_string())),
                ),
                None => (None, None, None),
            },
            None => (None, None, None),
        };
        let message = match (key.is_empty(), place) {
            (true, Some(place)) => format!("{place}: {what}"),
            (true, None) => what,
            (false, Some(place)) => format!("{key} ({place}): {what}"),
            (false, None) => format!("{key}: {what}"),
        };
        ConfigError {
            message,
            label: label.into(),
            span,
            source: source.map(|s| Box::new(s.with_language("TOML"))),
            help: None,
        }
    }

    /// Cut the long lines of the source snippet (see
    /// [`crate::source::shorten`]) and the long words of the message, label
    /// and help ([`crate::source::cut_long_words`]), so that a huge value is
    /// never printed whole.
    pub fn shorten_snippet(&mut self) {
        use crate::source::cut_long_words;
        self.message = cut_long_words(&self.message);
        self.label = cut_long_words(&self.label);
        self.help = self.help.as_deref().map(cut_long_words);
        if let (Some(src), Some(span)) = (&self.source, &self.span) {
            let (text, span) = crate::source::shorten(src.inner(), span.clone());
            self.source = Some(Box::new(NamedSource::new(src.name(), text)));
            self.span = Some(span);
        }
    }

    /// Add or replace the help line.
    pub fn with_help(mut self, help: impl Into<String>) -> ConfigError {
        self.help = Some(help.into());
        self
    }

    /// Append a sentence to the help line.
    pub fn add_help(mut self, more: impl AsRef<str>) -> ConfigError {
        let more = more.as_ref();
        self.help = Some(match self.help.take() {
            Some(h) => format!("{h}\n{more}"),
            None => more.to_string(),
        });
        self
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ConfigError {}

impl Diagnostic for ConfigError {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new("autorotor::config"))
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.help
            .as_ref()
            .map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }

    fn source_code(&self) -> Option<&dyn SourceCode> {
        match (&self.source, &self.span) {
            (Some(s), Some(_)) => Some(s.as_ref() as &dyn SourceCode),
            _ => None,
        }
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        let span = self.span.as_ref()?;
        self.source.as_ref()?;
        let label = LabeledSpan::new_with_span(
            Some(self.label.clone()),
            (span.start, span.end.saturating_sub(span.start)),
        );
        Some(Box::new(std::iter::once(label)))
    }
}

/// Everything that can stop a command, with its exit code.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// Bad configuration (exit code 2).
    #[error(transparent)]
    Config(Box<ConfigError>),
    /// A file could not be read or written (exit code 2).
    #[error("{what}")]
    Io {
        what: String,
        #[source]
        source: std::io::Error,
    },
    /// Bad use of the command line beyond what clap checks (exit code 2).
    #[error("{0}")]
    Usage(String),
    /// The simulation failed numerically (exit code 1).
    #[error("the simulation failed: {0}")]
    Simulation(SimulationError),
    /// A steady analysis found no answer: a trim did not converge, or no
    /// equilibrium or input value exists where one was asked for (exit code 1).
    #[error("{message}")]
    Unsolved { message: String, help: String },
}

impl AppError {
    /// The process exit code for this error (see the module docs).
    pub fn exit_code(&self) -> ExitCode {
        ExitCode::from(match self {
            AppError::Config(_) | AppError::Io { .. } | AppError::Usage(_) => 2,
            AppError::Simulation(_) | AppError::Unsolved { .. } => 1,
        })
    }

    /// An I/O error with what was being done.
    pub fn io(what: impl Into<String>, source: std::io::Error) -> AppError {
        AppError::Io {
            what: what.into(),
            source,
        }
    }
}

impl From<ConfigError> for AppError {
    fn from(e: ConfigError) -> AppError {
        AppError::Config(Box::new(e))
    }
}

impl Diagnostic for AppError {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        match self {
            AppError::Config(e) => e.code(),
            AppError::Io { .. } => Some(Box::new("autorotor::io")),
            AppError::Usage(_) => Some(Box::new("autorotor::usage")),
            AppError::Simulation(_) => Some(Box::new("autorotor::simulation")),
            AppError::Unsolved { .. } => Some(Box::new("autorotor::unsolved")),
        }
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        match self {
            AppError::Config(e) => e.help(),
            AppError::Simulation(_) => Some(Box::new(
                "the outputs written so far are in the output directory (its summary.json \
                 says \"complete\": false and why); a smaller \
                 numerics.step_deg, a different [initial] state or milder [maneuver] inputs \
                 may help (exit code 1)",
            )),
            AppError::Unsolved { help, .. } => Some(Box::new(help)),
            _ => None,
        }
    }

    fn source_code(&self) -> Option<&dyn SourceCode> {
        match self {
            AppError::Config(e) => e.source_code(),
            _ => None,
        }
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        match self {
            AppError::Config(e) => e.labels(),
            _ => None,
        }
    }
}

/// An [`AppError::Unsolved`] (exit code 1).
pub fn unsolved(message: impl Into<String>, help: impl Into<String>) -> AppError {
    AppError::Unsolved {
        message: message.into(),
        help: help.into(),
    }
}
