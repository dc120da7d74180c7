//! The command line: its subcommands and their dispatch.

use clap::{Parser, Subcommand};

use super::error::CliError;

#[derive(Parser)]
#[command(
    name = "grasp-bandit",
    version,
    about = "Bandit-based grasp learning: PCB, OCB, baselines, simulation",
    long_about = "Bandit-based grasp learning, after the paper \"Bandit-Based System Adaptation for \
                  Grasping\": the Prior Confidence Bound algorithm and its baselines, the paper's simulation \
                  study, and its robotic evaluation on 30 objects simulated with rapier. Every subcommand \
                  prints a table, or one JSON document with --json (docs/cli.md)."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// The paper's 30 objects: ids (for --object), masses, parts, sizes.
    Objects(super::objects::Args),
    /// Every trial setting (--trial JSON): name, unit, default, allowed values, sourced or assumed.
    Settings(super::settings::Args),
    /// The per-arm policy table (accept / reject / continue for S, F = 0..max-count).
    Policy(super::policy::Args),
    /// Replay recorded outcomes through an algorithm.
    Replay(super::replay::Args),
    /// IR raster scan of an object: its 21 x 21 depth model and the 1764-arm prior.
    Scan(super::scan::Args),
    /// The paper's simulation study (Section 4.1, Figure 4).
    ///
    /// Every algorithm on the same random instances: PCB, OCB, OCB-tight and HDoC at prior quality e = 0,
    /// 1 and 5 (only e = 0, no prior knowledge, is the paper's setting; e = 1 and 5 are an extension from
    /// the authors' simulation script, marked `extension` in the JSON), Thompson sampling and Uniform at
    /// budgets 5 to 50. HDoC (Kano et al. 2019) is a later good-arm baseline, not in the paper.
    Study(super::study::Args),
    /// The paper's robotic evaluation (Table 1) on the 30 simulated objects, over one seed or several.
    Table1(super::table1::Args),
    /// Every algorithm through the Table 1 protocol: learned success rate against training picks.
    Compare(super::compare::Args),
    /// Simulated picks of one object at one grasp.
    Pick(super::pick::Args),
    /// Every arm's success rate from many simulated picks (parallel), written as JSON.
    Oracle(super::oracle::Args),
    /// Every algorithm through the Table 1 protocol on the oracle maps (no physics), many seeds per object.
    OracleBandit(super::oracle_bandit::Args),
    /// Put the parts of a run split with `--shard K/N` (oracle, table1) back together: writes what the
    /// whole run writes.
    Merge(super::shard::MergeArgs),
}

pub fn run(command: Command) -> Result<(), CliError> {
    match command {
        Command::Objects(args) => super::objects::run(args),
        Command::Settings(args) => super::settings::run(args),
        Command::Policy(args) => super::policy::run(args),
        Command::Replay(args) => super::replay::run(args),
        Command::Scan(args) => super::scan::run(args),
        Command::Study(args) => super::study::run(args),
        Command::Table1(args) => super::table1::run(args),
        Command::Compare(args) => super::compare::run(args),
        Command::Pick(args) => super::pick::run(args),
        Command::Oracle(args) => super::oracle::run(args),
        Command::OracleBandit(args) => super::oracle_bandit::run(args),
        Command::Merge(args) => super::shard::run(args),
    }
}
