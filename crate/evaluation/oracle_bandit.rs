//! The oracle bandit: an object's oracle map as a Bernoulli bandit, and any algorithm run through the
//! Table 1 protocol on it, thousands of seeds per object without physics (docs/learner.md).
//!
//! Pulling arm a pays 1 with the map's rate at a. The search region is the map's: the maps cover the inner
//! cells 3..=17 (900 arms), which is where the paper's robot searched (docs/bandit.md), so every algorithm
//! runs on those arms only, with their entries of the prior, and no arm without a measured rate can be
//! pulled. (A map of all 1764 arms, `grasp-bandit oracle --all-cells`, gives the whole grid.)
//!
//! Each run follows [`run_protocol`] exactly as the robot's Table 1 does, with the object's real prior (the
//! scan of a learning session with seed `scan_seed`). Draws are common random numbers: the n-th pull of arm a
//! in run r gets the same uniform number under every algorithm, so algorithms are compared on paired seeds.
//! Everything is sequential and deterministic; the CLI spreads [`OracleBench::run`] calls over threads. One
//! run can also be stepped a pull at a time ([`OracleBench::session`], [`OracleSession`]), with the same draws.

use core::ops::ControlFlow;
use std::borrow::Cow;
use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::protocol::{run_protocol, Block, PickSource, ProtocolRun};
use crate::bandit::neighbour::Neighbourhood;
use crate::bandit::{Algorithm, ArmGrid, Bandit, BanditError, Kernel, NeighbourPcb, Outcome, Params};
use crate::grasp::ARM_COUNT;
use crate::objects;
use crate::seed::derive_seed;
use crate::session::{CheckRound, LearningSession, SessionConfig, SessionError};
use crate::trial::oracle::OracleReport;
use crate::trial::Count;

/// Random streams of one run, derived from its seed.
const STREAM_RUN: u64 = 1;
/// The Prior round's check picks (the Marginal round draws from its own stream, as on the robot).
const STREAM_CHECK: u64 = 2;
const STREAM_TRAINING: u64 = 3;
const STREAM_BANDIT: u64 = 4;
const STREAM_CHECK_MARGINAL: u64 = 5;

/// Most runs per object one request may ask for.
pub const MAX_RUNS: u32 = 1_000_000;

/// z of a two-sided 95 % normal interval.
const Z_95: f64 = 1.959_963_984_540_054;

/// Bad input to the oracle bandit.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OracleBanditError {
    #[error("oracle map of {object}: {reason}")]
    Map { object: String, reason: String },
    #[error("two oracle maps of {0}")]
    DuplicateObject(String),
    #[error("no oracle maps given")]
    NoMaps,
    #[error("runs = {0} must be from 2 to {MAX_RUNS} (an interval needs two runs)")]
    Runs(u32),
    #[error("no algorithms given")]
    NoAlgorithms,
    #[error("held-out kernels need the maps of at least two objects (each object's kernel is fitted on the others)")]
    HeldOut,
    #[error(transparent)]
    Session(#[from] SessionError),
    #[error(transparent)]
    Bandit(#[from] BanditError),
    /// The progress callback asked to stop ([`OracleBench::run_all`]).
    #[error("stopped by its progress callback after {done} of {total} (algorithm, object) pairs")]
    Stopped { done: usize, total: usize },
}

/// An oracle map as JSON: the `object` and `rates` fields of a `grasp-bandit oracle` file (its other fields
/// are ignored), `rates` mapping arm ids (as strings, the JSON object keys) to success rates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OracleMapJson {
    pub object: String,
    pub rates: BTreeMap<String, f64>,
}

/// The block of cells a map covers, each cell with all four orientations: the search region. Region arms
/// are numbered on their own grid as grasp arms are on the 21 x 21 one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Region {
    /// The region's lowest cell on the grasp grid.
    pub x0: usize,
    pub y0: usize,
    pub grid: ArmGrid,
}

impl Region {
    /// The grasp arm id of region arm `local` (below `grid.arm_count()`).
    pub fn global(&self, local: usize) -> usize {
        let (ix, iy, o) = self.grid.cell(local);
        ArmGrid::GRASP.arm(ix + self.x0, iy + self.y0, o)
    }

    /// The region arm of grasp arm `arm`, if the region holds it.
    pub fn local(&self, arm: usize) -> Option<usize> {
        let (ix, iy, o) = ArmGrid::GRASP.cell(arm);
        let x = ix.checked_sub(self.x0).filter(|&x| x < self.grid.columns())?;
        let y = iy.checked_sub(self.y0).filter(|&y| y < self.grid.rows())?;
        Some(self.grid.arm(x, y, o))
    }
}

/// An object's true success rate at every arm the oracle measured. Invariants: `rates` has one entry per
/// grasp arm (0 where not measured), each in [0, 1]; the measured arms are exactly `region`'s.
#[derive(Clone, Debug, PartialEq)]
pub struct OracleMap {
    object: String,
    rates: Vec<f64>,
    covered: Vec<bool>,
    region: Region,
    best_arm: usize,
}

impl OracleMap {
    /// A checked map of `object` from `(arm, rate)` pairs: arms in range, rates in [0, 1], and together a
    /// block of cells in all four orientations.
    pub fn new(object: &str, rates: impl IntoIterator<Item = (usize, f64)>) -> Result<OracleMap, OracleBanditError> {
        let bad = |reason: String| OracleBanditError::Map { object: object.to_owned(), reason };
        let mut by_arm = vec![0.0; ARM_COUNT];
        let mut covered = vec![false; ARM_COUNT];
        for (arm, rate) in rates {
            if arm >= ARM_COUNT {
                return Err(bad(format!("arm {arm} is out of range (0 to {})", ARM_COUNT - 1)));
            }
            if !(rate.is_finite() && (0.0..=1.0).contains(&rate)) {
                return Err(bad(format!("rate {rate} of arm {arm} must be in [0, 1]")));
            }
            by_arm[arm] = rate;
            covered[arm] = true;
        }
        let arms: Vec<usize> = (0..ARM_COUNT).filter(|&a| covered[a]).collect();
        if arms.is_empty() {
            return Err(bad("it has no arms".into()));
        }
        let (x0, y0, x1, y1) = arms
            .iter()
            .map(|&a| ArmGrid::GRASP.cell(a))
            .fold((usize::MAX, usize::MAX, 0, 0), |(x0, y0, x1, y1), (x, y, _)| {
                (x0.min(x), y0.min(y), x1.max(x), y1.max(y))
            });
        let grid = ArmGrid::new(x1 - x0 + 1, y1 - y0 + 1)?;
        // The covered arms lie in the block by construction: as many as it has means all of them.
        if arms.len() != grid.arm_count() {
            return Err(bad(format!(
                "its {} arms do not fill the cells ix {x0} to {x1}, iy {y0} to {y1} in all 4 orientations",
                arms.len()
            )));
        }
        // The best arm, ties to the lower id (as `OracleGap`).
        let best_arm = arms.iter().fold(arms[0], |b, &a| if by_arm[a] > by_arm[b] { a } else { b });
        Ok(OracleMap { object: object.to_owned(), rates: by_arm, covered, region: Region { x0, y0, grid }, best_arm })
    }

    /// The map of a JSON document (arm ids as strings).
    pub fn from_json(json: &OracleMapJson) -> Result<OracleMap, OracleBanditError> {
        let rates = json
            .rates
            .iter()
            .map(|(key, &rate)| match key.parse::<usize>() {
                Ok(arm) => Ok((arm, rate)),
                Err(_) => Err(OracleBanditError::Map {
                    object: json.object.clone(),
                    reason: format!("key {key:?} is not an arm id"),
                }),
            })
            .collect::<Result<Vec<_>, _>>()?;
        OracleMap::new(&json.object, rates)
    }

    /// The map of a `grasp-bandit oracle` report.
    pub fn from_report(report: &OracleReport) -> Result<OracleMap, OracleBanditError> {
        OracleMap::new(&report.object, report.rates.iter().map(|(&a, &r)| (a, r)))
    }

    pub fn object(&self) -> &str {
        &self.object
    }

    /// The success rate of a grasp arm: the map's, 0 where it has none (outside the region).
    pub fn rate(&self, arm: usize) -> f64 {
        self.rates.get(arm).copied().unwrap_or(0.0)
    }

    /// Whether the oracle measured this arm.
    pub fn covers(&self, arm: usize) -> bool {
        self.covered.get(arm).copied().unwrap_or(false)
    }

    /// Arms measured.
    pub fn arm_count(&self) -> usize {
        self.region.grid.arm_count()
    }

    /// The search region: the arms measured.
    pub fn region(&self) -> Region {
        self.region
    }

    /// The best measured arm (ties to the lower id) and its rate.
    pub fn best(&self) -> (usize, f64) {
        (self.best_arm, self.rates[self.best_arm])
    }
}

/// One object of the benchmark: its map and the prior its scan gives.
#[derive(Clone, Debug, PartialEq)]
pub struct OracleObject {
    pub map: OracleMap,
    pub name: String,
    /// The prior over the 1764 grasp arms, as a learning session gives it to its bandit.
    pub prior: Vec<f64>,
    /// The prior of the region's arms, by region arm: what the algorithms search.
    pub region_prior: Vec<f64>,
    /// The region arm with the highest prior, ties to the lower id: the Prior column's grasp. It is the
    /// session's `prior_best_arm` whenever that lies in the region, as it does for the inner cells (the prior
    /// is 0 outside them).
    pub prior_arm: usize,
}

impl OracleObject {
    /// Scans the catalog object of `map` as a learning session with seed `scan_seed` does.
    pub fn perceive(map: OracleMap, scan_seed: u64) -> Result<OracleObject, OracleBanditError> {
        let config = SessionConfig { object: map.object.clone(), seed: scan_seed, ..SessionConfig::default() };
        let session = LearningSession::new(config)?;
        let prior = session.prior().to_vec();
        let region = map.region;
        let region_prior: Vec<f64> = (0..region.grid.arm_count()).map(|a| prior[region.global(a)]).collect();
        let prior_arm = (0..region_prior.len()).fold(0, |b, a| if region_prior[a] > region_prior[b] { a } else { b });
        Ok(OracleObject { name: session.object().name.clone(), prior, region_prior, prior_arm, map })
    }
}

/// Which kernel Neighbour PCB runs with on each object.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum KernelChoice {
    /// Fitted ([`fit_kernel`]) on the maps of all the other objects: never on the object it runs on.
    #[default]
    HeldOut,
    /// [`Kernel::DEFAULT`], the kernel of the session and the wasm API.
    Default,
    /// These weights.
    Fixed(Kernel),
}

/// What to run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default, deny_unknown_fields)]
pub struct OracleBanditConfig {
    /// The algorithms, in the order of the report; the first is the baseline of the paired differences.
    pub algorithms: Vec<Algorithm>,
    /// Runs (seeds) per object, at least 2.
    pub runs: u32,
    /// Run r of every object and algorithm uses `derive_seed(seed, 1, r)`.
    pub seed: u64,
    /// The seed of the learning session whose scan gives each object's prior.
    pub scan_seed: u64,
    pub params: Params,
    pub kernel: KernelChoice,
}

impl Default for OracleBanditConfig {
    fn default() -> Self {
        OracleBanditConfig {
            algorithms: vec![
                Algorithm::Pcb,
                Algorithm::NeighbourPcb,
                Algorithm::Ocb,
                Algorithm::Thompson,
                Algorithm::Hdoc,
            ],
            runs: 200,
            seed: 0,
            scan_seed: 0,
            params: Params::PAPER,
            kernel: KernelChoice::HeldOut,
        }
    }
}

impl OracleBanditConfig {
    pub fn validate(&self) -> Result<(), OracleBanditError> {
        self.params.validate()?;
        if self.algorithms.is_empty() {
            return Err(OracleBanditError::NoAlgorithms);
        }
        if !(2..=MAX_RUNS).contains(&self.runs) {
            return Err(OracleBanditError::Runs(self.runs));
        }
        if let KernelChoice::Fixed(k) = self.kernel {
            k.validate()?;
        }
        Ok(())
    }
}

/// The joint outcomes of neighbouring arms on oracle maps, per [`Relation`] (in [`Relation::ALL`] order):
/// `tables[r][a][b]` is the expected number of pairs (arm, neighbour) in which the arm's pick has outcome `a`
/// and the neighbour's pick outcome `b` (1 success, 0 failure), i.e. the sum of `P(a) P(b)` from the two
/// rates; `pairs[r]` counts the pairs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct NeighbourTables {
    pub tables: [[[f64; 2]; 2]; 4],
    pub pairs: [usize; 4],
}

/// The neighbour tables of these objects' maps. The pairs are (i, j) with j among the `top` arms of highest
/// prior that the map covers (ties to the lower id), i a neighbour of j in the map: the search pulls those
/// arms first, and it is their outcomes that the kernel turns into evidence about their neighbours.
pub fn neighbour_tables(objects: &[&OracleObject], top: usize) -> NeighbourTables {
    let nb = Neighbourhood::new(ArmGrid::GRASP);
    let mut out = NeighbourTables { tables: [[[0.0; 2]; 2]; 4], pairs: [0; 4] };
    for object in objects {
        let mut order: Vec<usize> = (0..ARM_COUNT).filter(|&a| object.map.covers(a)).collect();
        order.sort_by(|&a, &b| object.prior[b].total_cmp(&object.prior[a]).then(a.cmp(&b)));
        for &j in order.iter().take(top) {
            let pj = object.map.rate(j);
            for (i, r) in nb.of(j).filter(|&(i, _)| object.map.covers(i)) {
                let pi = object.map.rate(i);
                let t = &mut out.tables[r.index()];
                for (a, p_a) in [(0, 1.0 - pi), (1, pi)] {
                    for (b, p_b) in [(0, 1.0 - pj), (1, pj)] {
                        t[a][b] += p_a * p_b;
                    }
                }
                out.pairs[r.index()] += 1;
            }
        }
    }
    out
}

/// The kernel of docs/learner.md fitted on these objects: [`Kernel::from_tables`] of their
/// [`neighbour_tables`] over the first `params.max_tries` arms by prior.
pub fn fit_kernel(objects: &[&OracleObject], params: &Params) -> Kernel {
    Kernel::from_tables(&neighbour_tables(objects, params.max_tries as usize).tables)
}

/// A 95 % interval: `mean ± half_width`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Estimate {
    pub mean: f64,
    pub half_width: f64,
}

impl Estimate {
    /// The mean over objects of each object's mean over its runs, with the normal 95 % interval of that
    /// stratified mean: the objects are the benchmark (fixed), the runs are the sample. Every stratum has at
    /// least two values.
    fn stratified(strata: &[Vec<f64>]) -> Estimate {
        let k = strata.len() as f64;
        let (mut mean, mut var) = (0.0, 0.0);
        for s in strata {
            let n = s.len() as f64;
            let m = s.iter().sum::<f64>() / n;
            let ss = s.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
            mean += m / k;
            var += ss / n / (k * k);
        }
        Estimate { mean, half_width: Z_95 * var.sqrt() }
    }
}

/// One run of the protocol on the oracle bandit; its arms are region arms (see [`Region::global`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OracleRun {
    pub protocol: ProtocolRun,
    /// The map's rate at the learned arm: the true success rate of what was learned.
    pub learned_rate: f64,
}

/// One run of one algorithm on an object's oracle map, a training pull at a time: a run of
/// [`OracleBench::run`] made steppable (the demo's race steps two of them side by side). Every draw is keyed
/// by (run seed, stream, arm, pick number), so the pulls, the decision and the checks are those of
/// [`OracleBench::run`] for the same object, algorithm and run, however the session is stepped, and the
/// checks may come before, between or after the training pulls. Arms are region arms ([`Region::global`]
/// gives the grasp arm), as in [`OracleRun`].
pub struct OracleSession<'a> {
    map: Cow<'a, OracleMap>,
    bandit: Box<dyn Bandit>,
    run_seed: u64,
    /// The region arm of the Prior column (the object's [`OracleObject::prior_arm`]).
    prior_arm: usize,
    training: Count,
}

/// One training pull of an [`OracleSession`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OraclePull {
    /// Pulls before this one (0 for the first).
    pub index: u32,
    /// The region arm pulled.
    pub arm: usize,
    pub success: bool,
    /// The decision, if this pull ended the search.
    pub decision: Option<Outcome>,
}

impl<'a> OracleSession<'a> {
    /// `bandit` searches `map`'s region (a prior of one entry per region arm); draws come from `run_seed`.
    fn new(map: Cow<'a, OracleMap>, bandit: Box<dyn Bandit>, run_seed: u64, prior_arm: usize) -> OracleSession<'a> {
        OracleSession { map, bandit, run_seed, prior_arm, training: Count::default() }
    }

    /// The session with its own copy of the map, free of the bench it came from.
    pub fn into_owned(self) -> OracleSession<'static> {
        let OracleSession { map, bandit, run_seed, prior_arm, training } = self;
        OracleSession { map: Cow::Owned(map.into_owned()), bandit, run_seed, prior_arm, training }
    }

    /// Pick `n` of region arm `arm` in `stream`: a success with the map's rate, from its own uniform number
    /// (keyed by the grasp arm id, so that maps of any region draw alike).
    fn draw(&self, stream: u64, arm: usize, n: u32) -> bool {
        let arm = self.map.region.global(arm);
        let bits = derive_seed(self.run_seed, stream, ((arm as u64) << 32) | u64::from(n)) >> 11;
        let u = bits as f64 * (1.0 / (1u64 << 53) as f64);
        u < self.map.rate(arm)
    }

    /// One training pull: the arm the algorithm names, drawn from the map; `None` once it has decided.
    pub fn step(&mut self) -> Result<Option<OraclePull>, BanditError> {
        let Some(arm) = self.bandit.next_arm() else { return Ok(None) };
        let n = self.bandit.tally().posteriors()[arm].pulls();
        let success = self.draw(STREAM_TRAINING, arm, n);
        self.bandit.observe(arm, success)?;
        let index = self.training.picks;
        self.training.record(success);
        Ok(Some(OraclePull { index, arm, success, decision: self.bandit.decision() }))
    }

    /// The rest of the protocol from where training stands: the Prior check, training to the decision, and
    /// the Marginal check ([`run_protocol`]), with the learned arm's true rate.
    pub fn finish(&mut self) -> Result<OracleRun, BanditError> {
        let protocol = run_protocol(self, self.prior_arm)?;
        Ok(OracleRun { protocol, learned_rate: self.map.rate(self.map.region.global(protocol.learned_arm())) })
    }

    /// The algorithm, with its per-arm evidence and verdicts (by region arm).
    pub fn bandit(&self) -> &dyn Bandit {
        self.bandit.as_ref()
    }

    pub fn map(&self) -> &OracleMap {
        &self.map
    }

    /// The region arm of the Prior column.
    pub fn prior_arm(&self) -> usize {
        self.prior_arm
    }

    /// Training picks so far.
    pub fn training(&self) -> Count {
        self.training
    }

    /// How training ended, once it has.
    pub fn decision(&self) -> Option<Outcome> {
        self.bandit.decision()
    }
}

impl PickSource for OracleSession<'_> {
    type Error = BanditError;

    fn check(&mut self, arm: usize, picks: u32, round: CheckRound) -> Result<Count, BanditError> {
        let stream = match round {
            CheckRound::Prior => STREAM_CHECK,
            CheckRound::Marginal => STREAM_CHECK_MARGINAL,
        };
        let mut count = Count::default();
        for i in 0..picks {
            count.record(self.draw(stream, arm, i));
        }
        Ok(count)
    }

    fn train(&mut self) -> Result<(Outcome, Count), BanditError> {
        while self.step()?.is_some() {}
        // The Bandit protocol: next_arm is None exactly when a decision exists.
        let decision = self.bandit.decision().ok_or(BanditError::Stalled)?;
        Ok((decision, self.training))
    }
}

/// The objects and kernels of one benchmark, ready to run.
#[derive(Clone, Debug)]
pub struct OracleBench {
    config: OracleBanditConfig,
    objects: Vec<OracleObject>,
    /// The kernel Neighbour PCB uses on each object.
    kernels: Vec<Kernel>,
}

impl OracleBench {
    /// Scans every map's object and fits the kernels. Maps are sorted into catalog order.
    pub fn new(maps: Vec<OracleMap>, config: OracleBanditConfig) -> Result<OracleBench, OracleBanditError> {
        config.validate()?;
        if maps.is_empty() {
            return Err(OracleBanditError::NoMaps);
        }
        let ids = objects::ids();
        let mut maps = maps;
        maps.sort_by_key(|m| (ids.iter().position(|id| *id == m.object()).unwrap_or(usize::MAX), m.object.clone()));
        if let Some(w) = maps.windows(2).find(|w| w[0].object == w[1].object) {
            return Err(OracleBanditError::DuplicateObject(w[0].object.clone()));
        }
        let objects =
            maps.into_iter().map(|m| OracleObject::perceive(m, config.scan_seed)).collect::<Result<Vec<_>, _>>()?;
        let kernels = match config.kernel {
            KernelChoice::Default => vec![Kernel::DEFAULT; objects.len()],
            KernelChoice::Fixed(k) => vec![k; objects.len()],
            KernelChoice::HeldOut if objects.len() < 2 => return Err(OracleBanditError::HeldOut),
            KernelChoice::HeldOut => (0..objects.len())
                .map(|i| {
                    let others: Vec<&OracleObject> =
                        objects.iter().enumerate().filter(|&(j, _)| j != i).map(|(_, o)| o).collect();
                    fit_kernel(&others, &config.params)
                })
                .collect(),
        };
        Ok(OracleBench { config, objects, kernels })
    }

    pub fn config(&self) -> &OracleBanditConfig {
        &self.config
    }

    pub fn objects(&self) -> &[OracleObject] {
        &self.objects
    }

    /// The kernel Neighbour PCB uses on object `object`.
    pub fn kernel(&self, object: usize) -> Kernel {
        self.kernels[object]
    }

    /// Run `run` of algorithm number `algorithm` (of the config's list) on object number `object`.
    pub fn run(&self, object: usize, algorithm: usize, run: u32) -> Result<OracleRun, OracleBanditError> {
        Ok(self.session(object, self.config.algorithms[algorithm], run)?.finish()?)
    }

    /// Run `run` of `algorithm` (in the config's list or not) on object number `object`, before its first
    /// pull: [`OracleBench::run`] is this session finished.
    pub fn session(
        &self,
        object: usize,
        algorithm: Algorithm,
        run: u32,
    ) -> Result<OracleSession<'_>, OracleBanditError> {
        let o = &self.objects[object];
        let run_seed = derive_seed(self.config.seed, STREAM_RUN, u64::from(run));
        let (params, prior, grid) = (&self.config.params, &o.region_prior, o.map.region.grid);
        let bandit: Box<dyn Bandit> = match algorithm {
            Algorithm::NeighbourPcb => Box::new(NeighbourPcb::with_kernel(params, prior, grid, self.kernels[object])?),
            a => a.start(params, prior, derive_seed(run_seed, STREAM_BANDIT, 0))?,
        };
        Ok(OracleSession::new(Cow::Borrowed(&o.map), bandit, run_seed, o.prior_arm))
    }

    /// The object number of catalog id `id`, if the bench has its map.
    pub fn object_index(&self, id: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.map.object == id)
    }

    /// Every run of one algorithm on one object, in run order.
    pub fn runs(&self, object: usize, algorithm: usize) -> Result<Vec<OracleRun>, OracleBanditError> {
        (0..self.config.runs).map(|r| self.run(object, algorithm, r)).collect()
    }

    /// Runs everything in turn; `progress(done, total)` after each (algorithm, object), and
    /// [`OracleBanditError::Stopped`] when it answers `Break` (a JS callback that throws).
    pub fn run_all(
        &self,
        progress: &mut dyn FnMut(usize, usize) -> ControlFlow<()>,
    ) -> Result<OracleBanditReport, OracleBanditError> {
        let total = self.config.algorithms.len() * self.objects.len();
        let mut runs = Vec::with_capacity(total);
        for a in 0..self.config.algorithms.len() {
            let mut per_object = Vec::with_capacity(self.objects.len());
            for o in 0..self.objects.len() {
                per_object.push(self.runs(o, a)?);
                let done = runs.len() * self.objects.len() + o + 1;
                if progress(done, total).is_break() {
                    return Err(OracleBanditError::Stopped { done, total });
                }
            }
            runs.push(per_object);
        }
        Ok(self.report(&runs))
    }

    /// The report of `runs[algorithm][object][run]` (every run of [`OracleBench::runs`]).
    pub fn report(&self, runs: &[Vec<Vec<OracleRun>>]) -> OracleBanditReport {
        let objects = self
            .objects
            .iter()
            .zip(&self.kernels)
            .map(|(o, &kernel)| {
                let (best_arm, best_rate) = o.map.best();
                OracleObjectInfo {
                    id: o.map.object.clone(),
                    name: o.name.clone(),
                    arms: o.map.arm_count(),
                    good_arms: (0..ARM_COUNT)
                        .filter(|&a| o.map.covers(a) && o.map.rate(a) >= self.config.params.k)
                        .count(),
                    best_arm,
                    best_rate,
                    prior_arm: o.map.region.global(o.prior_arm),
                    prior_rate: o.map.rate(o.map.region.global(o.prior_arm)),
                    kernel,
                }
            })
            .collect::<Vec<_>>();
        let metric = |a: usize, f: &dyn Fn(usize, &OracleRun) -> f64| -> Vec<Vec<f64>> {
            runs[a].iter().enumerate().map(|(o, rs)| rs.iter().map(|r| f(o, r)).collect()).collect()
        };
        let learned = |_: usize, r: &OracleRun| r.learned_rate;
        let picks = |_: usize, r: &OracleRun| f64::from(r.protocol.training.picks);
        let regret = |o: usize, r: &OracleRun| objects[o].best_rate - r.learned_rate;
        let mean = |strata: Vec<Vec<f64>>| Estimate::stratified(&strata).mean;
        let paired = |a: usize, b: usize, f: &dyn Fn(usize, &OracleRun) -> f64| {
            let (x, y) = (metric(a, f), metric(b, f));
            let d: Vec<Vec<f64>> =
                x.iter().zip(&y).map(|(xs, ys)| xs.iter().zip(ys).map(|(p, q)| p - q).collect()).collect();
            Estimate::stratified(&d)
        };
        let algorithms = self
            .config
            .algorithms
            .iter()
            .enumerate()
            .map(|(a, &algorithm)| OracleAlgorithmSummary {
                algorithm,
                learned_rate: Estimate::stratified(&metric(a, &learned)),
                training_picks: Estimate::stratified(&metric(a, &picks)),
                regret: Estimate::stratified(&metric(a, &regret)),
                accepted: mean(metric(a, &|_, r| {
                    f64::from(u8::from(r.protocol.decision.kind == crate::bandit::OutcomeKind::Accepted))
                })),
                kept_first_grasp: mean(metric(a, &|_, r| f64::from(u8::from(r.protocol.block == Block::NoChange)))),
                marginal_rate: mean(metric(a, &|_, r| r.protocol.marginal.rate())),
                versus_baseline: (a > 0).then(|| Paired {
                    baseline: self.config.algorithms[0],
                    learned_rate: paired(a, 0, &learned),
                    training_picks: paired(a, 0, &picks),
                }),
                objects: runs[a]
                    .iter()
                    .enumerate()
                    .map(|(o, rs)| {
                        let one = |f: &dyn Fn(usize, &OracleRun) -> f64| {
                            Estimate::stratified(&[rs.iter().map(|r| f(o, r)).collect()])
                        };
                        OracleObjectSummary {
                            id: objects[o].id.clone(),
                            learned_rate: one(&learned),
                            training_picks: one(&picks),
                            regret: one(&regret).mean,
                        }
                    })
                    .collect(),
            })
            .collect();
        let prior_rate = objects.iter().map(|o| o.prior_rate).sum::<f64>() / objects.len() as f64;
        let best_rate = objects.iter().map(|o| o.best_rate).sum::<f64>() / objects.len() as f64;
        OracleBanditReport { config: self.config.clone(), prior_rate, best_rate, objects, algorithms }
    }
}

/// What the benchmark knows about one object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OracleObjectInfo {
    pub id: String,
    pub name: String,
    /// Arms the map covers.
    pub arms: usize,
    /// Covered arms with a rate of at least `k`.
    pub good_arms: usize,
    /// The best arm (grasp arm id, ties to the lower) and its rate.
    pub best_arm: usize,
    pub best_rate: f64,
    /// The prior's best arm in the region (grasp arm id) and its true rate (what the robot gets without
    /// learning).
    pub prior_arm: usize,
    pub prior_rate: f64,
    /// The kernel Neighbour PCB used on this object.
    pub kernel: Kernel,
}

/// An algorithm against the baseline on the same runs: means of the per-run differences.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Paired {
    pub baseline: Algorithm,
    pub learned_rate: Estimate,
    pub training_picks: Estimate,
}

/// One algorithm on one object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OracleObjectSummary {
    pub id: String,
    pub learned_rate: Estimate,
    pub training_picks: Estimate,
    pub regret: f64,
}

/// One algorithm over every object and run. Means are over objects of each object's mean over its runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OracleAlgorithmSummary {
    pub algorithm: Algorithm,
    /// The true success rate (the map's) of the learned arm.
    pub learned_rate: Estimate,
    pub training_picks: Estimate,
    /// Best rate of the object minus the learned arm's.
    pub regret: Estimate,
    /// Fraction of runs that ended with an accepted arm.
    pub accepted: f64,
    /// Fraction of runs in the paper's top block (the first grasp kept after 3 straight successes).
    pub kept_first_grasp: f64,
    /// The Marginal column's success rate (10 draws at the learned arm; the Prior count in the top block).
    pub marginal_rate: f64,
    /// Paired differences against the first algorithm (`None` for the first itself).
    pub versus_baseline: Option<Paired>,
    pub objects: Vec<OracleObjectSummary>,
}

/// The oracle bandit's answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OracleBanditReport {
    pub config: OracleBanditConfig,
    /// Mean over objects of the true rate of the prior's best arm (no learning).
    pub prior_rate: f64,
    /// Mean over objects of the best rate in the map (a perfect learner).
    pub best_rate: f64,
    pub objects: Vec<OracleObjectInfo>,
    pub algorithms: Vec<OracleAlgorithmSummary>,
}

/// A request of the whole benchmark: the maps as JSON (the parsed `grasp-bandit oracle` files) and what to run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct OracleBanditRequest {
    pub maps: Vec<OracleMapJson>,
    #[serde(default)]
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub config: OracleBanditConfig,
}

/// The whole benchmark, sequentially (the wasm API; the CLI runs the same [`OracleBench::run`] units in
/// parallel and gets the same report); `progress(done, total)` after each (algorithm, object), which
/// stops it by answering `Break`.
pub fn oracle_bandit(
    request: &OracleBanditRequest,
    progress: &mut dyn FnMut(usize, usize) -> ControlFlow<()>,
) -> Result<OracleBanditReport, OracleBanditError> {
    let maps = request.maps.iter().map(OracleMap::from_json).collect::<Result<Vec<_>, _>>()?;
    OracleBench::new(maps, request.config.clone())?.run_all(progress)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(rates: &[(usize, f64)]) -> OracleMap {
        OracleMap::new("ruler", rates.iter().copied()).unwrap()
    }

    #[test]
    fn maps_are_checked() {
        assert!(OracleMap::new("ruler", [(ARM_COUNT, 0.5)]).is_err());
        assert!(OracleMap::new("ruler", [(3, 1.5)]).is_err());
        assert!(OracleMap::new("ruler", [(3, f64::NAN)]).is_err());
        assert!(OracleMap::new("ruler", []).is_err());
        let json = OracleMapJson { object: "ruler".into(), rates: [("x".to_string(), 0.5)].into() };
        assert!(OracleMap::from_json(&json).is_err());
        assert!(OracleMap::new("ruler", [(0, 0.5), (1, 0.5)]).is_err(), "cell (0, 0) without orientations 2 and 3");
        // Cells (1, 0) and (2, 0): arms 4..12.
        let m = map(&[(5, 0.5), (4, 0.0), (6, 0.75), (7, 0.0), (8, 0.0), (9, 0.75), (10, 0.0), (11, 0.0)]);
        assert_eq!(m.best(), (6, 0.75), "ties to the lower id");
        assert_eq!((m.rate(3), m.covers(3), m.covers(4), m.arm_count()), (0.0, false, true, 8));
        let r = m.region();
        assert_eq!((r.x0, r.y0, r.grid.columns(), r.grid.rows()), (1, 0, 2, 1));
        assert_eq!((r.global(0), r.global(7), r.local(9), r.local(3)), (4, 11, Some(5), None));
    }

    #[test]
    fn draws_follow_the_rate_and_are_common_to_all_algorithms() {
        let m = map(&[(0, 0.0), (1, 1.0), (2, 0.3), (3, 0.0)]);
        let picks = |seed| {
            let bandit = Algorithm::Pcb.start(&Params::PAPER, &[0.5; 4], 0).unwrap();
            OracleSession::new(Cow::Borrowed(&m), bandit, seed, 0)
        };
        let mut p = picks(7);
        assert_eq!(p.check(0, 10, CheckRound::Prior).unwrap().successes, 0);
        assert_eq!(p.check(1, 10, CheckRound::Marginal).unwrap().successes, 10);
        let hits: u32 = (0..20_000).map(|n| u32::from(p.draw(STREAM_TRAINING, 2, n))).sum();
        assert!((hits as f64 / 20_000.0 - 0.3).abs() < 0.02, "{hits}");
        let prior = p.check(2, 10, CheckRound::Prior).unwrap();
        assert_eq!(prior, picks(7).check(2, 10, CheckRound::Prior).unwrap(), "same run, same draws");
        // The Marginal round draws its own picks: at a 0.3 arm, over 20 runs, some counts differ.
        let differ = (0..20)
            .filter(|&s| {
                let mut q = picks(s);
                q.check(2, 10, CheckRound::Prior).unwrap() != q.check(2, 10, CheckRound::Marginal).unwrap()
            })
            .count();
        assert!(differ > 5, "{differ} of 20 runs had different Prior and Marginal rounds");
    }

    #[test]
    fn stratified_interval_of_two_strata() {
        let e = Estimate::stratified(&[vec![0.0, 1.0], vec![1.0, 1.0]]);
        assert_eq!(e.mean, 0.75);
        // Stratum variances 0.5 and 0: var = (0.5 / 2) / 4.
        assert!((e.half_width - Z_95 * (0.0625f64).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn tables_of_a_map_that_repeats_across_a_relation() {
        // Orientation 0 pays 1 in even columns and 0 in odd ones, the others never: across neighbours (same
        // column) always agree, along neighbours (next column) never do.
        let rates: Vec<(usize, f64)> =
            (0..ARM_COUNT).map(|a| (a, f64::from(u8::from(a % 4 == 0 && (a / 4) % 21 % 2 == 0)))).collect();
        let prior: Vec<f64> = (0..ARM_COUNT).map(|a| f64::from(u8::from(a % 4 == 0))).collect();
        let object = OracleObject {
            map: OracleMap::new("ruler", rates).unwrap(),
            name: "Ruler".into(),
            region_prior: prior.clone(),
            prior,
            prior_arm: 0,
        };
        let t = neighbour_tables(&[&object], 200);
        let [along, across, _, turned] = t.tables;
        assert_eq!((across[0][1], across[1][0]), (0.0, 0.0), "across neighbours agree");
        assert_eq!((along[0][0], along[1][1]), (0.0, 0.0), "along neighbours differ");
        assert_eq!(t.pairs[3], 400, "two turned neighbours of each of the top 200");
        assert_eq!(turned[1][0] + turned[1][1], 0.0, "turned neighbours never pay");
        let k = fit_kernel(&[&object], &Params { max_tries: 200, ..Params::PAPER });
        assert!(k.across.success > 3.0 && k.across.failure < -3.0 && k.along.success < -3.0, "{k:?}");
    }
}
