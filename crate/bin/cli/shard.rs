//! `--shard K/N` and `grasp-bandit merge`: a heavy run (the oracle maps, Table 1 over many seeds) split
//! into N equal parts that run anywhere, and put back together into exactly what the whole run writes.
//!
//! A run's work is a list of independent items in a fixed order (an oracle run's (object, arm) pairs,
//! Table 1's (seed, object) pairs), each decided by its own seeds alone, so a part computes the same item
//! values the whole run does. Part K of N takes the items `(K-1)·M/N .. K·M/N` of the M and writes them to
//! `--part FILE` with the whole run's command line (its own `--shard` and `--part` taken out). `merge`
//! checks that the parts come from one command line and one build and cover every item once, parses that
//! command line again and hands the items to the command's own output code, which writes what the whole
//! run writes, `produced_by` included.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use clap::Parser;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use super::command::{Cli, Command};
use super::error::CliError;
use super::output::OutputFile;

/// Most parts one run splits into: a guard against `--shard 1/18446744073709551615`.
pub const MAX_SHARDS: usize = 100_000;

/// Which part of a run: the `k`-th (1-based) of `n` equal parts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Shard, String> {
        let (k, n) = s.split_once('/').ok_or_else(|| format!("{s:?} is not K/N (for example 3/10)"))?;
        let number =
            |t: &str| t.trim().parse::<usize>().map_err(|e| format!("{:?} in {s:?} is not a count: {e}", t.trim()));
        let (k, n) = (number(k)?, number(n)?);
        if n == 0 || n > MAX_SHARDS {
            return Err(format!("the number of parts must be 1 to {MAX_SHARDS}, got {n}"));
        }
        if k == 0 || k > n {
            return Err(format!("the part must be 1 to {n}, got {k}"));
        }
        Ok(Shard { k, n })
    }
}

impl Shard {
    /// This part's items of a run of `total` items: consecutive, sizes differing by at most one, and the
    /// `n` parts together cover `0..total` once.
    pub fn items(&self, total: usize) -> Range<usize> {
        // u128: total · k cannot overflow.
        let edge = |k: usize| (total as u128 * k as u128 / self.n as u128) as usize;
        edge(self.k - 1)..edge(self.k)
    }
}

/// `--shard K/N --part FILE`, on the commands whose work splits.
#[derive(clap::Args)]
pub struct ShardArgs {
    /// Run only the K-th of N equal parts of the work and write its results to `--part` (nothing else is
    /// written); `grasp-bandit merge` puts the parts back together into what the whole run writes.
    #[arg(long, value_name = "K/N", requires = "part")]
    pub shard: Option<Shard>,
    /// The file a `--shard` run writes its part to (JSON); checked before the work starts.
    #[arg(long, value_name = "FILE", requires = "shard")]
    pub part: Option<PathBuf>,
}

/// The `--shard` and `--part` flags in a command line, with or without `=`.
const SHARD_FLAGS: [&str; 2] = ["--shard", "--part"];

/// The command line of the whole run a part belongs to: `arguments` without its `--shard` and `--part`.
fn whole_run_arguments(arguments: impl IntoIterator<Item = String>) -> Vec<String> {
    let mut out = Vec::new();
    let mut skip_value = false;
    for a in arguments {
        if std::mem::take(&mut skip_value) {
            continue;
        }
        if SHARD_FLAGS.contains(&a.as_str()) {
            skip_value = true;
        } else if !SHARD_FLAGS.iter().any(|f| a.starts_with(&format!("{f}="))) {
            out.push(a);
        }
    }
    out
}

/// The command line this process was started with, after the program name.
pub fn this_run_arguments() -> Vec<String> {
    std::env::args().skip(1).collect()
}

/// One computed item of a run.
#[derive(Serialize, Deserialize)]
struct Item<T> {
    /// Its place in the whole run's list of items.
    index: usize,
    value: T,
}

/// A part file: which run, which part, its items.
#[derive(Serialize, Deserialize)]
struct Part<T> {
    /// The program and version that computed it: parts of different builds are not merged.
    program: String,
    version: String,
    /// The whole run's command line after the program name (its subcommand first).
    arguments: Vec<String>,
    shard: Shard,
    /// The number of items of the whole run.
    total: usize,
    items: Vec<Item<T>>,
}

/// A `--shard` run of `total` items: computes this part's (`compute` gets each item's index in the whole
/// run, in order) and writes the part file. `part` is checked before any work starts.
pub fn run_part<T: Serialize>(
    shard: Shard,
    part: &Path,
    total: usize,
    compute: impl FnOnce(Range<usize>) -> Result<Vec<T>, CliError>,
) -> Result<(), CliError> {
    let file = OutputFile::open(part)?;
    let range = shard.items(total);
    let values = compute(range.clone())?;
    debug_assert_eq!(values.len(), range.len());
    let part = Part {
        program: env!("CARGO_PKG_NAME").to_owned(),
        version: env!("CARGO_PKG_VERSION").to_owned(),
        arguments: whole_run_arguments(this_run_arguments()),
        shard,
        total,
        items: range.zip(values).map(|(index, value)| Item { index, value }).collect(),
    };
    file.write(&serde_json::to_string(&part)?)
}

/// `grasp-bandit merge`.
#[derive(clap::Args)]
pub struct MergeArgs {
    /// The part files of one run, all N of them (`--shard 1/N` to `--shard N/N`), in any order.
    #[arg(required = true, value_name = "PART")]
    parts: Vec<PathBuf>,
}

/// A run's parts put together: its command line and every item's value, in the whole run's order.
pub struct Merged<T> {
    /// The whole run's command line after the program name.
    pub arguments: Vec<String>,
    pub values: Vec<T>,
}

/// Reads, checks and joins the part files.
fn merge_parts<T: DeserializeOwned>(paths: &[PathBuf]) -> Result<Merged<T>, CliError> {
    let mut parts: Vec<(PathBuf, Part<T>)> = Vec::new();
    for path in paths {
        let text = std::fs::read_to_string(path).map_err(|e| CliError::cannot_read(path, e))?;
        let part: Part<T> = serde_json::from_str(&text)
            .map_err(|e| CliError::input(format!("{} is not a part file of this command: {e}", path.display())))?;
        parts.push((path.clone(), part));
    }
    let (first_path, first) = &parts[0];
    let n = first.shard.n;
    for (path, p) in &parts {
        let same = (p.program == first.program && p.version == first.version)
            .then_some(())
            .ok_or_else(|| format!("{} comes from {} {}", path.display(), p.program, p.version));
        same.and_then(|()| {
            (p.arguments == first.arguments && p.shard.n == n && p.total == first.total).then_some(()).ok_or_else(
                || {
                    format!(
                        "{} is part of another run: `{}` in {} parts, not `{}` in {n}",
                        path.display(),
                        p.arguments.join(" "),
                        p.shard.n,
                        first.arguments.join(" ")
                    )
                },
            )
        })
        .map_err(|e| CliError::input(format!("{e} ({} is the first part)", first_path.display())))?;
    }
    let mut seen = vec![false; n];
    for (path, p) in &parts {
        if std::mem::replace(&mut seen[p.shard.k - 1], true) {
            return Err(CliError::input(format!("part {}/{n} is given twice ({})", p.shard.k, path.display())));
        }
    }
    let missing: Vec<String> = (1..=n).filter(|k| !seen[k - 1]).map(|k| format!("{k}/{n}")).collect();
    if !missing.is_empty() {
        return Err(CliError::input(format!("missing parts: {}", missing.join(", "))));
    }
    let arguments = first.arguments.clone();
    let total = first.total;
    parts.sort_by_key(|(_, p)| p.shard.k);
    let mut values = Vec::with_capacity(total);
    for (path, p) in parts {
        let expected = p.shard.items(total);
        if p.items.len() != expected.len() || p.items.iter().zip(expected).any(|(item, i)| item.index != i) {
            return Err(CliError::input(format!("{} does not hold the items of its part", path.display())));
        }
        values.extend(p.items.into_iter().map(|item| item.value));
    }
    Ok(Merged { arguments, values })
}

/// The command a part's run was: its arguments parsed again as the whole run parsed them.
fn whole_run_command(arguments: &[String]) -> Result<Command, CliError> {
    let argv = std::iter::once(env!("CARGO_PKG_NAME").to_owned()).chain(arguments.iter().cloned());
    Cli::try_parse_from(argv).map(|cli| cli.command).map_err(|e| {
        CliError::input(format!("the parts' command line `{}` no longer parses: {e}", arguments.join(" ")))
    })
}

/// Which command the parts belong to, read from the first part without its items.
fn command_of(path: &Path) -> Result<Vec<String>, CliError> {
    #[derive(Deserialize)]
    struct Head {
        arguments: Vec<String>,
    }
    let text = std::fs::read_to_string(path).map_err(|e| CliError::cannot_read(path, e))?;
    let head: Head = serde_json::from_str(&text)
        .map_err(|e| CliError::input(format!("{} is not a part file: {e}", path.display())))?;
    Ok(head.arguments)
}

pub fn run(args: MergeArgs) -> Result<(), CliError> {
    let arguments = command_of(&args.parts[0])?;
    match whole_run_command(&arguments)? {
        Command::Oracle(whole) => super::oracle::finish_merged(whole, merge_parts(&args.parts)?),
        Command::Table1(whole) => super::table1::finish_merged(whole, merge_parts(&args.parts)?),
        _ => Err(CliError::input(format!(
            "`{}` does not split into parts (oracle and table1 do)",
            arguments.first().map_or("", String::as_str)
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_cover_every_item_once_in_near_equal_sizes() {
        for total in [0, 1, 7, 900, 27_000] {
            for n in [1, 2, 3, 7, 64] {
                let ranges: Vec<Range<usize>> = (1..=n).map(|k| Shard { k, n }.items(total)).collect();
                assert_eq!(ranges[0].start, 0);
                assert_eq!(ranges[n - 1].end, total);
                assert!(ranges.windows(2).all(|w| w[0].end == w[1].start));
                let sizes: Vec<usize> = ranges.iter().map(ExactSizeIterator::len).collect();
                assert!(sizes.iter().max().unwrap() - sizes.iter().min().unwrap() <= 1, "{total} in {n}: {sizes:?}");
            }
        }
    }

    #[test]
    fn shard_parses_k_of_n_and_names_what_is_wrong() {
        assert_eq!("3/10".parse::<Shard>(), Ok(Shard { k: 3, n: 10 }));
        assert_eq!(" 1 / 1 ".parse::<Shard>(), Ok(Shard { k: 1, n: 1 }));
        assert!("0/4".parse::<Shard>().unwrap_err().contains("1 to 4"));
        assert!("5/4".parse::<Shard>().unwrap_err().contains("1 to 4"));
        assert!("1/0".parse::<Shard>().unwrap_err().contains("number of parts"));
        assert!("3".parse::<Shard>().unwrap_err().contains("K/N"));
        assert!("a/4".parse::<Shard>().unwrap_err().contains("not a count"));
    }

    #[test]
    fn the_whole_run_is_the_command_line_without_shard_and_part() {
        let args = ["oracle", "--shard", "2/3", "--seed", "1", "--part=p.json", "--out-dir", "d", "--shard=1/2"];
        let whole = whole_run_arguments(args.map(str::to_owned));
        assert_eq!(whole, ["oracle", "--seed", "1", "--out-dir", "d"]);
    }
}
