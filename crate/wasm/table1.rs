//! Table 1 from JS, beyond one object's row (`evaluateObject`): the paper's own rows (`paperTable1()`), and
//! the table of finished rows with the summaries `grasp-bandit table1` prints (`table1Report(rows, config)`),
//! so a page that runs the objects one by one (on several workers) adds up nothing itself.

use super::defaults::ConfigDefaults;
use super::input;
use crate::evaluation::{Block, ObjectResult, Table1, Table1OverSeeds, PAPER_TABLE1};
use crate::objects::{self, catalog};
use crate::session::SessionConfig;
use crate::trial::Count;
use serde::{Deserialize, Serialize};
use tsify::{Ts, Tsify};
use wasm_bindgen::prelude::*;

/// One row of the paper's Table 1 (the real Baxter's counts), with the catalog object it is and its block.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Tsify)]
pub struct PaperTable1Row {
    /// The catalog id of the object the row is about.
    pub id: String,
    /// The object's name as the paper prints it.
    pub name: String,
    /// The paper's block of the row, by the paper's rule.
    pub block: Block,
    /// The paper's Prior column.
    pub prior: Count,
    /// The paper's Training column.
    pub training: Count,
    /// The paper's Marginal column.
    pub marginal: Count,
}

/// The paper's Table 1 in its order (its three blocks in turn), each row with the catalog id of its object.
#[wasm_bindgen(js_name = paperTable1)]
pub fn paper_table1() -> Result<Vec<Ts<PaperTable1Row>>, JsError> {
    let objects = catalog();
    PAPER_TABLE1
        .iter()
        .map(|p| {
            // Every row names a catalog object (the catalog is the paper's table).
            let object = objects
                .iter()
                .find(|o| o.name == p.name)
                .ok_or_else(|| JsError::new(&format!("the paper's row {} names no catalog object", p.name)))?;
            let row = PaperTable1Row {
                id: object.id.clone(),
                name: p.name.to_owned(),
                block: p.block(),
                prior: p.prior,
                training: p.training,
                marginal: p.marginal,
            };
            Ok(row.into_ts()?)
        })
        .collect()
}

/// The body of `grasp-bandit table1 --json` (docs/cli.md) for one seed: the table's fields (rows in block
/// order, totals), `runs` (the one table) and `over_seeds` (each block's objects and pooled rates, the
/// totals' rates, the agreement counts with the paper; intervals `null` for one seed, as the CLI's).
#[derive(Clone, Debug, PartialEq, Serialize, Tsify)]
pub struct Table1Report {
    /// The table itself.
    #[serde(flatten)]
    pub table: Table1,
    /// Every seed's table (here the one).
    pub runs: Vec<Table1>,
    /// The summaries over seeds, as the CLI computes them.
    pub over_seeds: Table1OverSeeds,
}

/// Table 1 of `rows` (evaluateObject's rows of one config, in whatever order, put in catalog order as the CLI's;
/// each object once) for `config` (the partial session config the rows were run with: its algorithm and seed
/// name the table).
#[wasm_bindgen(js_name = table1Report)]
pub fn table1_report(
    #[wasm_bindgen(unchecked_param_type = "ObjectResult[]")] rows: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "PartialConfig<SessionConfig>")] config: JsValue,
) -> Result<Ts<Table1Report>, JsError> {
    if !js_sys::Array::is_array(&rows) {
        return Err(input::InputError::Invalid {
            name: "rows".into(),
            expected: "an array of evaluateObject() rows".into(),
            got: input::describe(&rows),
        }
        .into());
    }
    let mut rows: Vec<ObjectResult> = js_sys::Array::from(&rows)
        .iter()
        .enumerate()
        .map(|(i, r)| input::record(&format!("rows[{i}]"), &r))
        .collect::<Result<_, _>>()?;
    if let Some((i, r)) = rows.iter().enumerate().find(|(i, r)| rows[..*i].iter().any(|o| o.id == r.id)) {
        return Err(input::InputError::Invalid {
            name: format!("rows[{i}].id"),
            expected: "each object once".into(),
            got: format!("\"{}\" a second time", r.id),
        }
        .into());
    }
    let config: SessionConfig = input::config("config", &config, &ConfigDefaults::default().session, &[])?;
    // The CLI's rows come in catalog order before `from_rows` orders them by block (stably): rows that
    // finished in any order are put in catalog order first, so the table is the CLI's whatever the order.
    let order = objects::ids();
    rows.sort_by_key(|r| order.iter().position(|&id| id == r.id).unwrap_or(order.len()));
    let table = Table1::from_rows(&config, rows);
    let runs = vec![table.clone()];
    let over_seeds = Table1OverSeeds::new(&runs)
        .ok_or_else(|| JsError::new("rows: no table to summarize (the summaries need one table)"))?;
    let report = Table1Report { table, runs, over_seeds };
    // The flattened table serializes as a map: as a plain object, like every other record. A rate without an
    // interval is `null`, as the CLI's JSON writes it (the page downloads this body as the CLI's document). A
    // seed above 2^53 - 1 (given as a BigInt) is no exact Number: the report gives it back as a BigInt.
    let serializer = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true)
        .serialize_large_number_types_as_bigints(config.seed > input::MAX_SAFE_INTEGER as u64);
    Ok(Ts::new_unchecked(report.serialize(&serializer)?))
}
