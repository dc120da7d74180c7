//! `grasp-bandit`: the native command line over the library's operations (docs/cli.md).
//!
//! Each subcommand lives in its own module under `cli/` with an `Args` struct and a `run` function; the
//! arguments several of them share, the JSON documents, output files and the progress bar have one module
//! each. Exit codes (docs/cli.md): clap prints usage errors in full and exits with 2, `--help` and
//! `--version` exit with 0; a value the library rejects is one line on stderr and exit code 2; an I/O
//! failure one line and exit code 1.

use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches};

mod cli;

use cli::command::{run, Cli};

#[expect(clippy::print_stderr, reason = "a failed subcommand is one line on stderr (docs/cli.md)")]
fn main() -> ExitCode {
    // On a usage error clap prints its whole message (what is wrong, the usage line, where to read more)
    // and exits with code 2; --help and --version print and exit with 0.
    let matches = with_plain_usage(Cli::command()).get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", e.line());
            e.exit_code()
        }
    }
}

/// `command` with each subcommand's usage line fixed to its own form (`grasp-bandit oracle-bandit
/// [OPTIONS]`): clap's usage line in an error otherwise lists the flags given, as if they were required
/// (`grasp-bandit oracle-bandit --runs <RUNS> --kernel <KERNEL>`).
fn with_plain_usage(mut command: clap::Command) -> clap::Command {
    // Building sets each subcommand's full name (`grasp-bandit pick`), which its usage line starts with.
    command.build();
    let names: Vec<String> = command.get_subcommands().map(|s| s.get_name().to_owned()).collect();
    for name in names {
        command = command.mut_subcommand(&name, |sub| {
            let usage = sub.clone().render_usage().to_string();
            let usage = usage.strip_prefix("Usage: ").unwrap_or(&usage).to_owned();
            sub.override_usage(usage)
        });
    }
    command
}
