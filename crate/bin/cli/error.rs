//! How a subcommand fails, and the exit code of each kind (docs/cli.md, "Exit codes").
//!
//! Usage errors never get here: clap prints them in full (exit code 2) before a subcommand runs.

use std::fmt;
use std::path::Path;
use std::process::ExitCode;

/// A failed subcommand, printed as one line on stderr.
#[derive(Debug)]
pub enum CliError {
    /// A value the library rejects: unknown object id, arm out of range, bad bandit parameters, a malformed
    /// input file. Exit code 2, like a usage error: the command line has to change.
    Input(String),
    /// Reading or writing a file (or stdout) failed. Exit code 1.
    Io(String),
}

impl CliError {
    pub fn input(message: impl fmt::Display) -> CliError {
        CliError::Input(message.to_string())
    }

    /// `path` cannot be read.
    pub fn cannot_read(path: &Path, error: impl fmt::Display) -> CliError {
        CliError::Io(format!("cannot read {}: {error}", path.display()))
    }

    /// `path` cannot be written.
    pub fn cannot_write(path: &Path, error: impl fmt::Display) -> CliError {
        CliError::Io(format!("cannot write {}: {error}", path.display()))
    }

    pub fn exit_code(&self) -> ExitCode {
        match self {
            CliError::Input(_) => ExitCode::from(2),
            CliError::Io(_) => ExitCode::from(1),
        }
    }

    /// The message on one line: a multi-line message (none of the library's are) is joined, never cut.
    pub fn line(&self) -> String {
        let (CliError::Input(message) | CliError::Io(message)) = self;
        let parts: Vec<&str> = message.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
        if parts.is_empty() {
            "failed".to_owned()
        } else {
            parts.join(" ")
        }
    }
}

/// The library's errors are all bad input (unknown ids, values out of range, malformed requests).
impl<E: std::error::Error> From<E> for CliError {
    fn from(error: E) -> CliError {
        CliError::input(error)
    }
}
