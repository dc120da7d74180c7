//! `grasp-bandit settings`: the table of every trial setting (name, unit, default, allowed values, sourced
//! or assumed, meaning), read from the library's one table ([`grasp_bandit::trial::TRIAL_SETTING_TABLE`]).
//! `--format markdown` prints the section docs/cli.md carries between its `settings-table` markers.

use std::path::PathBuf;

use grasp_bandit::trial::{trial_setting_rows, SettingRow};
use serde::Serialize;

use super::error::CliError;
use super::output::{print, render, text_table, Document, OutputFile, Provenance};

/// What `settings` prints.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SettingsFormat {
    /// An aligned text table.
    Table,
    /// One JSON document, `{"produced_by": ..., "settings": [...]}`.
    Json,
    /// One CSV row per setting.
    Csv,
    /// The Markdown table of docs/cli.md.
    Markdown,
}

#[derive(clap::Args)]
pub struct Args {
    /// How to print the table.
    #[arg(long, value_enum, default_value_t = SettingsFormat::Table)]
    format: SettingsFormat,
    /// The same as `--format json`.
    #[arg(long, conflicts_with = "format")]
    json: bool,
    /// Also write the output to this file.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// The JSON body: `{"settings": [...]}` in the order of `TrialSettings`' fields.
#[derive(Serialize)]
struct Listing {
    settings: Vec<SettingRow>,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let out = OutputFile::open_optional(args.out.as_deref())?;
    let listing = Listing { settings: trial_setting_rows() };
    let format = if args.json { SettingsFormat::Json } else { args.format };
    let text = match format {
        SettingsFormat::Json => {
            let produced_by = Provenance::new("settings", Vec::new(), None, serde_json::json!({}));
            Document::new(produced_by, &listing).pretty()?
        }
        SettingsFormat::Csv => csv(&listing.settings)?,
        SettingsFormat::Table => {
            let mut table = text_table(HEADER);
            for row in &listing.settings {
                table.add_row(cells(row));
            }
            render(&table)
        }
        SettingsFormat::Markdown => markdown(&listing.settings),
    };
    if let Some(out) = out {
        out.write(&format!("{text}\n"))?;
    }
    print(&text)
}

const HEADER: [&str; 6] = ["name", "unit", "default", "allowed", "basis", "meaning"];

/// A row's cells, as the text, CSV and Markdown tables print them.
fn cells(row: &SettingRow) -> [String; 6] {
    [
        row.name.to_owned(),
        row.unit.to_owned(),
        row.default.name(),
        row.allowed.clone(),
        serde_json::to_value(row.basis).ok().and_then(|v| v.as_str().map(str::to_owned)).unwrap_or_default(),
        row.meaning.to_owned(),
    ]
}

/// One CSV row per setting, with the numeric limits as columns of their own.
fn csv(rows: &[SettingRow]) -> Result<String, CliError> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let number = |v: Option<f32>| v.map(|v| v.to_string()).unwrap_or_default();
    let flag = |v: Option<bool>| v.map(|v| v.to_string()).unwrap_or_default();
    writer.write_record([
        "name",
        "unit",
        "default",
        "lo",
        "lo_inclusive",
        "hi",
        "hi_inclusive",
        "allowed",
        "basis",
        "meaning",
    ])?;
    for row in rows {
        let [name, unit, default, allowed, basis, meaning] = cells(row);
        writer.write_record([
            name,
            unit,
            default,
            number(row.lo),
            flag(row.lo_inclusive),
            number(row.hi),
            flag(row.hi_inclusive),
            allowed,
            basis,
            meaning,
        ])?;
    }
    csv_text(writer)
}

/// The text a CSV writer over a buffer holds.
pub fn csv_text(writer: csv::Writer<Vec<u8>>) -> Result<String, CliError> {
    let bytes = writer.into_inner().map_err(|e| CliError::Io(format!("cannot write CSV: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| CliError::Io(format!("cannot write CSV: {e}")))?;
    Ok(text.trim_end().to_owned())
}

/// The Markdown table docs/cli.md holds between its `settings-table` markers.
fn markdown(rows: &[SettingRow]) -> String {
    let cell = |s: &str| if s.is_empty() { "-".to_owned() } else { s.replace('|', "\\|") };
    let mut lines = vec![format!("| {} |", HEADER.join(" | ")), format!("|{}|", HEADER.map(|_| "---").join("|"))];
    for row in rows {
        let [name, unit, default, allowed, basis, meaning] = cells(row);
        lines.push(format!(
            "| `{name}` | {} | {} | {} | {} | {} |",
            cell(&unit),
            cell(&default),
            cell(&allowed),
            cell(&basis),
            cell(&meaning)
        ));
    }
    lines.join("\n")
}
