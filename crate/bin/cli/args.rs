//! Arguments that several subcommands share, defined once so that a flag has one type, one default and one
//! help text everywhere: the seed(s), the bandit parameters, the object selection, and the library's enums
//! as value lists (listed in `--help`, suggested on a typo).

use std::path::{Path, PathBuf};
use std::str::FromStr;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use grasp_bandit::bandit::{Algorithm, Params};
use grasp_bandit::objects::{self, ObjectSpec};
use grasp_bandit::study::Family;
use grasp_bandit::trial::TrialSettings;

use super::error::CliError;

/// A value parser over one of the library's enums: `names` (the enum's own `name()`s, so the CLI spelling
/// is the JSON spelling) are the possible values, and `FromStr` maps the chosen one back.
fn enum_parser<T>(names: impl IntoIterator<Item = &'static str>) -> impl TypedValueParser<Value = T>
where
    T: FromStr + Clone + Send + Sync + 'static,
    T::Err: Into<Box<dyn std::error::Error + Send + Sync + 'static>>,
{
    PossibleValuesParser::new(names).try_map(|name| name.parse::<T>())
}

/// `--algorithm` / `--algorithms`: the names of [`Algorithm::ALL`].
pub fn algorithm_parser() -> impl TypedValueParser<Value = Algorithm> {
    enum_parser(Algorithm::ALL.map(Algorithm::name))
}

/// `--family`: the names of [`Family::ALL`].
pub fn family_parser() -> impl TypedValueParser<Value = Family> {
    enum_parser(Family::ALL.map(Family::name))
}

/// `--format`: how a command that has rows prints them.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// An aligned text table.
    Table,
    /// One JSON document (the same as `--json`).
    Json,
    /// CSV, one row per row of the JSON's lists, nested fields as columns named by their path.
    Csv,
}

/// `--seed`, the same on every subcommand that draws random numbers.
#[derive(clap::Args, Clone, Copy)]
pub struct SeedArg {
    /// Seed of every random draw of the run: the same seed gives the same output, natively and in wasm.
    // Negative numbers parse as values, so that `--seed -1` is reported as a bad seed, not an unknown flag.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    pub seed: u64,
}

/// Most seeds one run takes: a guard against `--seeds 0-18446744073709551615`.
pub const MAX_SEEDS: usize = 1000;

/// A list of distinct seeds, from `1-5`, `1,2,7` or a mix such as `1-3,10`.
#[derive(Clone, Debug, PartialEq)]
pub struct SeedList(pub Vec<u64>);

impl FromStr for SeedList {
    type Err = String;
    fn from_str(s: &str) -> Result<SeedList, String> {
        let number = |t: &str| t.trim().parse::<u64>().map_err(|e| format!("{:?} is not a seed: {e}", t.trim()));
        let mut seeds: Vec<u64> = Vec::new();
        for item in s.split(',') {
            let (first, last) = match item.split_once('-') {
                Some((a, b)) => (number(a)?, number(b)?),
                None => (number(item)?, number(item)?),
            };
            if last < first {
                return Err(format!("the range {first}-{last} is empty (write it low-high)"));
            }
            if last - first >= MAX_SEEDS as u64 || seeds.len() + (last - first) as usize >= MAX_SEEDS {
                return Err(format!("at most {MAX_SEEDS} seeds"));
            }
            for seed in first..=last {
                if seeds.contains(&seed) {
                    return Err(format!("seed {seed} is listed twice"));
                }
                seeds.push(seed);
            }
        }
        Ok(SeedList(seeds))
    }
}

/// `--seed N` or `--seeds LIST` (table1, compare): one run per seed and the mean over seeds.
#[derive(clap::Args)]
pub struct SeedsArg {
    #[command(flatten)]
    seed: SeedArg,
    /// Several seeds instead of one (`1-5`, `1,2,7`, `1-3,10`): one run per seed, and every rate also as
    /// the mean over seeds with its 95 % interval.
    #[arg(long, value_name = "LIST", conflicts_with = "seed", value_parser = SeedList::from_str)]
    seeds: Option<SeedList>,
}

impl SeedsArg {
    /// The seeds to run, in the order given.
    pub fn seeds(&self) -> Vec<u64> {
        self.seeds.as_ref().map_or_else(|| vec![self.seed.seed], |list| list.0.clone())
    }
}

/// The four thresholds of the policy, defaults the paper's. Negative numbers parse as values, so that
/// `--epsilon -1` gets the library's one-line error, not clap's "unexpected argument". Under their own
/// heading in `--help`, which carries over to the arguments after them: flatten them last.
#[derive(clap::Args)]
#[command(next_help_heading = "Bandit parameters (defaults: the paper's)")]
pub struct ThresholdArgs {
    /// Success rate a grasp needs to count as good (k).
    #[arg(long, default_value_t = Params::PAPER.k, allow_negative_numbers = true)]
    pub k: f64,
    /// Confidence needed to accept a grasp.
    #[arg(long, default_value_t = Params::PAPER.accept, allow_negative_numbers = true)]
    pub accept: f64,
    /// Confidence needed to reject a grasp.
    #[arg(long, default_value_t = Params::PAPER.reject, allow_negative_numbers = true)]
    pub reject: f64,
    /// Half-width of the band around k in which a grasp is good enough (epsilon).
    #[arg(long, default_value_t = Params::PAPER.epsilon, allow_negative_numbers = true)]
    pub epsilon: f64,
}

/// The bandit parameters of a learning run: the thresholds and the budget.
#[derive(clap::Args)]
pub struct ParamsArgs {
    #[command(flatten)]
    thresholds: ThresholdArgs,
    /// Budget: most picks (pulls) a search may use.
    #[arg(long, default_value_t = Params::PAPER.max_tries, help_heading = "Bandit parameters (defaults: the paper's)")]
    max_tries: u32,
}

impl ParamsArgs {
    /// The parameters, checked by [`Params::validate`].
    pub fn params(&self) -> Result<Params, CliError> {
        let t = &self.thresholds;
        let params =
            Params { k: t.k, accept: t.accept, reject: t.reject, epsilon: t.epsilon, max_tries: self.max_tries };
        params.validate()?;
        Ok(params)
    }
}

/// `--object`, one object of the catalog.
#[derive(clap::Args)]
pub struct ObjectArg {
    /// Object id: the paper's name in kebab-case, e.g. `ruler` or `clear-pitcher` (see `grasp-bandit objects`).
    #[arg(long, value_name = "ID")]
    pub object: String,
}

impl ObjectArg {
    /// The object named, found as [`object_by_id`] finds it.
    pub fn spec(&self) -> Result<ObjectSpec, CliError> {
        object_by_id(&self.object)
    }
}

/// The catalog object `id` names, forgiving what a person types: spaces around it, capitals (`Ruler`),
/// and underscores or spaces for the hyphens (`clear pitcher`). An id that names none gets the nearest id
/// as a suggestion (`did you mean `ruler`?`) instead of the whole list.
pub fn object_by_id(id: &str) -> Result<ObjectSpec, CliError> {
    let typed = id.trim().to_lowercase().replace(['_', ' '], "-");
    if let Ok(object) = objects::by_id(&typed) {
        return Ok(object);
    }
    let ids = objects::ids();
    let nearest = ids.iter().min_by_key(|known| strsim::levenshtein(known, &typed));
    let hint = match nearest {
        // Further than half the id's length is no longer a typo of it.
        Some(known) if strsim::levenshtein(known, &typed) <= known.len().max(2) / 2 => {
            format!("did you mean `{known}`?")
        }
        _ => "`grasp-bandit objects` lists the ids".to_owned(),
    };
    Err(CliError::input(format!("unknown object id `{}`; {hint}", id.trim())))
}

/// `--objects`, a selection of the catalog.
#[derive(clap::Args)]
pub struct ObjectsArg {
    /// Only these objects (ids, comma separated, see `grasp-bandit objects`); all 30 by default.
    #[arg(long, value_name = "IDS", value_delimiter = ',')]
    objects: Vec<String>,
}

impl ObjectsArg {
    /// The chosen objects in the order given (the whole catalog, in the paper's order, if none); empty
    /// items (`ruler,,mug`, a trailing comma) are skipped.
    pub fn select(&self) -> Result<Vec<ObjectSpec>, CliError> {
        let given: Vec<&String> = self.objects.iter().filter(|id| !id.trim().is_empty()).collect();
        if given.is_empty() {
            return Ok(objects::catalog());
        }
        given.into_iter().map(|id| object_by_id(id)).collect()
    }
}

/// `--trial JSON` or `--trial-file PATH`: the trial settings of every pick (docs/cli.md, `settings`);
/// fields missing from the JSON keep their defaults, so `{"pad": "hard_round"}` changes only the fingertips.
#[derive(clap::Args)]
pub struct TrialArg {
    /// Trial settings as JSON, e.g. `{"pad": "hard_round", "grip_force_n": 30}`; missing fields keep the
    /// defaults (`grasp-bandit settings` lists every field).
    #[arg(long, value_name = "JSON", value_parser = parse_trial, conflicts_with = "trial_file")]
    trial: Option<TrialSettings>,
    /// The same JSON object as `--trial`, read from a file.
    #[arg(long, value_name = "PATH")]
    trial_file: Option<PathBuf>,
}

impl TrialArg {
    /// The settings given, or the defaults.
    pub fn settings(&self) -> Result<TrialSettings, CliError> {
        match (self.trial, &self.trial_file) {
            (Some(settings), _) => Ok(settings),
            (None, Some(path)) => {
                let text = std::fs::read_to_string(path).map_err(|e| CliError::cannot_read(path, e))?;
                parse_trial(&text).map_err(|e| CliError::input(format!("--trial-file {}: {e}", path.display())))
            }
            (None, None) => Ok(TrialSettings::default()),
        }
    }
}

/// The JSON of the settings that differ from the defaults (`{"grip_force_n": 30}`), for a text header; an
/// empty object at the defaults.
pub fn changed_settings(settings: &TrialSettings) -> serde_json::Map<String, serde_json::Value> {
    let (Ok(serde_json::Value::Object(given)), Ok(serde_json::Value::Object(defaults))) =
        (super::output::settings_json(settings), super::output::settings_json(&TrialSettings::default()))
    else {
        return serde_json::Map::new();
    };
    given.into_iter().filter(|(k, v)| defaults.get(k) != Some(v)).collect()
}

/// Parses `--trial`: a JSON object whose keys are all fields of [`TrialSettings`], values in range. A
/// wrong value names its field as the package does: `grip_force_n must be a number, got "4.5"`.
fn parse_trial(json: &str) -> Result<TrialSettings, String> {
    let given: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(json).map_err(|e| format!("not a JSON object: {e}"))?;
    let fields = serde_json::to_value(TrialSettings::default()).map_err(|e| e.to_string())?;
    let names: Vec<&str> = fields.as_object().into_iter().flat_map(|f| f.keys().map(String::as_str)).collect();
    if let Some(unknown) = given.keys().find(|k| fields.get(k.as_str()).is_none()) {
        let nearest = names.iter().min_by_key(|n| strsim::levenshtein(n, unknown));
        let hint = nearest
            .filter(|n| strsim::levenshtein(n, unknown) <= n.len() / 2)
            .map_or(String::new(), |n| format!(" (did you mean {n:?}?)"));
        return Err(format!("no trial setting {unknown:?}{hint}; the settings are {}", names.join(", ")));
    }
    let value = serde_json::Value::Object(given);
    let settings: TrialSettings = serde_path_to_error::deserialize(&value).map_err(|e| value_error(&e, &value))?;
    settings.validate().map_err(|e| e.to_string())?;
    Ok(settings)
}

/// A JSON value of the wrong type, at its field: `grip_force_n must be a number, got "4.5"`.
fn value_error(e: &serde_path_to_error::Error<serde_json::Error>, value: &serde_json::Value) -> String {
    let path = e.path().to_string();
    let mut at = value;
    for segment in e.path().iter() {
        at = match segment {
            serde_path_to_error::Segment::Map { key } => &at[key.as_str()],
            serde_path_to_error::Segment::Seq { index } => &at[*index],
            _ => at,
        };
    }
    let message = e.inner().to_string();
    let expected = message.rsplit_once("expected ").map_or(message.as_str(), |(_, x)| x.trim());
    let expected = match expected {
        "f32" | "f64" => "a number".to_owned(),
        "usize" | "u32" | "u64" => "a whole number at least 0".to_owned(),
        "a boolean" => "true or false".to_owned(),
        e if e.starts_with("an array of length ") || e.starts_with("a tuple of size ") => {
            format!("an array of {} numbers", e.rsplit(' ').next().unwrap_or("?"))
        }
        e if e.starts_with("one of ") || e.starts_with('`') => {
            let names: Vec<String> = e.split('`').skip(1).step_by(2).map(|n| format!("{n:?}")).collect();
            format!("one of {}", names.join(", "))
        }
        e => e.to_owned(),
    };
    let path = if path == "." { "the trial settings".to_owned() } else { path };
    format!("{path} must be {expected}, got {at}")
}

/// The oracle maps (`*.json`) of an `--oracle-dir`, sorted. A folder that does not exist or holds no map is
/// bad input (exit code 2): a typo in the path would otherwise give a run without its oracle figures.
pub fn oracle_map_files(dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    if !dir.is_dir() {
        let what = if dir.exists() { "is not a directory" } else { "no such directory" };
        return Err(CliError::input(format!("--oracle-dir {}: {what}", dir.display())));
    }
    let entries = std::fs::read_dir(dir).map_err(|e| CliError::cannot_read(dir, e))?;
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    if paths.is_empty() {
        return Err(CliError::input(format!(
            "--oracle-dir {}: holds no oracle maps (<object-id>.json, written by `grasp-bandit oracle`)",
            dir.display()
        )));
    }
    paths.sort();
    Ok(paths)
}
