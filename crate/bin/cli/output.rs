//! What a subcommand writes: JSON documents that say what produced them, files opened before the work
//! starts, and stdout.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use comfy_table::{ContentArrangement, LineStyle, Table, TableStyle};
use grasp_bandit::bandit::Params;
use grasp_bandit::evaluation::MeanInterval;
use serde::Serialize;

use super::error::CliError;

/// The `produced_by` object of every JSON document (docs/cli.md, "Provenance"): enough to rerun the command
/// and to know which build gave the numbers.
#[derive(Serialize)]
pub struct Provenance {
    pub program: &'static str,
    /// The crate version of the binary.
    pub version: &'static str,
    /// The subcommand.
    pub command: &'static str,
    /// The command line as given, after the program name.
    pub arguments: Vec<String>,
    /// The seeds the numbers come from (empty where nothing is random).
    pub seeds: Vec<u64>,
    /// The bandit parameters, where a bandit runs.
    pub params: Option<Params>,
    /// The other settings that decide the output, defaults filled in.
    pub settings: serde_json::Value,
}

impl Provenance {
    pub fn new(command: &'static str, seeds: Vec<u64>, params: Option<Params>, settings: serde_json::Value) -> Self {
        Provenance::of_run(command, super::shard::this_run_arguments(), seeds, params, settings)
    }

    /// The provenance of the run with the command line `arguments` (after the program name): this
    /// process's, or the whole run a merge of its parts stands for (`cli/shard.rs`).
    pub fn of_run(
        command: &'static str,
        arguments: Vec<String>,
        seeds: Vec<u64>,
        params: Option<Params>,
        settings: serde_json::Value,
    ) -> Self {
        Provenance {
            program: env!("CARGO_PKG_NAME"),
            version: env!("CARGO_PKG_VERSION"),
            command,
            arguments,
            seeds,
            params,
            settings,
        }
    }
}

/// `value` as JSON the way a document prints it: through its text, so that an `f32` setting reads 0.04, not
/// 0.03999999910593033 (which `serde_json::to_value` would make of it).
pub fn settings_json<T: Serialize>(value: &T) -> Result<serde_json::Value, serde_json::Error> {
    serde_json::from_str(&serde_json::to_string(value)?)
}

/// A JSON document: `produced_by` first, then the fields of `body`.
#[derive(Serialize)]
pub struct Document<'a, T: Serialize> {
    pub produced_by: Provenance,
    #[serde(flatten)]
    pub body: &'a T,
}

impl<'a, T: Serialize> Document<'a, T> {
    pub fn new(produced_by: Provenance, body: &'a T) -> Self {
        Document { produced_by, body }
    }

    /// One line of JSON.
    pub fn compact(&self) -> Result<String, CliError> {
        Ok(serde_json::to_string(self)?)
    }

    /// Indented JSON, for the long documents (study, table1, compare).
    pub fn pretty(&self) -> Result<String, CliError> {
        Ok(serde_json::to_string_pretty(self)?)
    }
}

/// Writes `text` and a newline to stdout. A reader that stops early (`| head`) ends the output quietly, as
/// in other Unix tools; any other write failure is an I/O failure, not a panic.
pub fn print(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(CliError::Io(format!("cannot write to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// Prints `text` and, with `--out FILE`, writes it to the file too (opened before the work started).
pub fn emit(out: Option<OutputFile>, text: &str) -> Result<(), CliError> {
    if let Some(out) = out {
        out.write(&format!("{text}\n"))?;
    }
    print(text)
}

/// A file the subcommand writes when its work is done, opened before the work starts so that a path that
/// cannot be written fails at once. An existing file is left as it was until [`OutputFile::write`]; a file
/// this opened created is removed again if the subcommand fails before writing it.
pub struct OutputFile {
    path: PathBuf,
    file: File,
    created: bool,
    written: bool,
}

impl OutputFile {
    pub fn open(path: &Path) -> Result<OutputFile, CliError> {
        let cannot = |e| CliError::cannot_write(path, e);
        let (file, created) = match OpenOptions::new().write(true).create_new(true).open(path) {
            Ok(file) => (file, true),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                (OpenOptions::new().write(true).open(path).map_err(cannot)?, false)
            }
            Err(e) => return Err(cannot(e)),
        };
        Ok(OutputFile { path: path.to_owned(), file, created, written: false })
    }

    /// Opens `path` if given.
    pub fn open_optional(path: Option<&Path>) -> Result<Option<OutputFile>, CliError> {
        path.map(OutputFile::open).transpose()
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Replaces the file's contents with `contents`.
    pub fn write(mut self, contents: &str) -> Result<(), CliError> {
        let path = self.path.clone();
        self.file
            .set_len(0)
            .and_then(|()| self.file.write_all(contents.as_bytes()))
            .and_then(|()| self.file.flush())
            .map_err(|e| CliError::cannot_write(&path, e))?;
        self.written = true;
        Ok(())
    }
}

impl Drop for OutputFile {
    fn drop(&mut self) {
        if self.created && !self.written {
            // Best effort: the subcommand is already failing with its own error.
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// `0.62 [0.55, 0.69]` (mean and 95 % interval over seeds) with `decimals` decimals; the mean alone for one
/// seed, `-` for none.
pub fn mean_interval(m: Option<&MeanInterval>, decimals: usize) -> String {
    match m {
        None => "-".to_owned(),
        Some(MeanInterval { mean, ci95: None, .. }) => format!("{mean:.decimals$}"),
        Some(MeanInterval { mean, ci95: Some([low, high]), .. }) => {
            format!("{mean:.decimals$} [{low:.decimals$}, {high:.decimals$}]")
        }
    }
}

/// An empty text table with `header`: columns aligned by `comfy-table`, no borders but a rule under the
/// header, as wide as its contents (no wrapping: a saved table reads the same at any terminal width).
pub fn text_table<const N: usize>(header: [&str; N]) -> Table {
    let mut table = Table::new();
    table.load_style(TEXT_STYLE).set_content_arrangement(ContentArrangement::Disabled).set_header(header);
    table
}

/// `table` as text, each line without the padding after its last column.
pub fn render(table: &Table) -> String {
    table.lines().map(|line| line.trim_end().to_owned()).collect::<Vec<_>>().join("\n")
}

/// Columns apart by spaces, a rule of dashes under the header.
const TEXT_STYLE: TableStyle = TableStyle::new().header_separator(LineStyle::none().fill('-').junction(' '));

/// CSV of `rows` (JSON objects, one per CSV row) through the `csv` crate: nested fields flattened into
/// columns named by their path (`decision.kind`, `prior.0` for the first element of `prior`), the columns
/// the union of every row's in the order first seen; `null` and a missing field are empty cells, a string is
/// written as it is, a number or boolean as JSON writes it. A reader gets back every JSON value's text.
pub fn csv_of_rows(rows: &[serde_json::Value]) -> Result<String, CliError> {
    let flat: Vec<Vec<(String, String)>> = rows
        .iter()
        .map(|row| {
            let mut cells = Vec::new();
            flatten_json("", row, &mut cells);
            cells
        })
        .collect();
    let mut columns: Vec<String> = Vec::new();
    for (name, _) in flat.iter().flatten() {
        if !columns.contains(name) {
            columns.push(name.clone());
        }
    }
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(&columns)?;
    for row in &flat {
        let cell = |c: &String| row.iter().find(|(name, _)| name == c).map_or("", |(_, v)| v.as_str());
        writer.write_record(columns.iter().map(cell))?;
    }
    super::settings::csv_text(writer)
}

/// `value`'s leaves as (path, text) cells, `prefix` the path of `value` itself.
fn flatten_json(prefix: &str, value: &serde_json::Value, cells: &mut Vec<(String, String)>) {
    let path = |key: &str| if prefix.is_empty() { key.to_owned() } else { format!("{prefix}.{key}") };
    match value {
        serde_json::Value::Object(fields) => {
            for (key, v) in fields {
                flatten_json(&path(key), v, cells);
            }
        }
        serde_json::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                flatten_json(&path(&i.to_string()), v, cells);
            }
        }
        serde_json::Value::Null => cells.push((prefix.to_owned(), String::new())),
        serde_json::Value::String(text) => cells.push((prefix.to_owned(), text.clone())),
        other => cells.push((prefix.to_owned(), other.to_string())),
    }
}

/// `row` (a JSON object) with `seed` as its first field.
pub fn with_seed(seed: u64, row: serde_json::Value) -> serde_json::Value {
    let mut fields = serde_json::Map::new();
    fields.insert("seed".to_owned(), seed.into());
    if let serde_json::Value::Object(rest) = row {
        fields.extend(rest);
    }
    serde_json::Value::Object(fields)
}
