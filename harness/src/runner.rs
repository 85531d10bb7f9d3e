//! The sweep runner: for each scenario, the exact reference first (its lengths are every
//! record's `optimal`; its own time limit, a timed-out query cancelled and the rest of the
//! queries given to a fresh reference job; each query's verdict is the record's
//! `optimal_status`), then every planner in its own thread ([`crate::execute`]), each returned
//! path checked by the exact [`Validator`] at the planner's declared precision, each finished run
//! handed to a sink as a record.
//! Scenarios run in parallel on the rayon pool; with one thread, nothing else of the sweep runs
//! beside the planner being timed.

use std::collections::HashSet;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use planners::{Counters, Outcome, Planner, Precision, QueryResult};
use reports::{OptimalStatus, RunRecord, Status};
use scenarios::{Point, Query, Scenario, World};

use crate::config::Endpoints;
use crate::execute::{Event, Job, Timing, Wait};
use crate::metrics::{path_length, ratio, turning, turning_max};
use crate::validate::{Checked, Validator, check_radius, clearance, mean_clearance};

/// One scenario of a sweep with what its records need besides the scenario itself.
#[derive(Debug, Clone)]
pub struct SweepItem {
    /// The scenario.
    pub scenario: Arc<Scenario>,
    /// The obstacle count it was generated with (the sweep's x axis).
    pub obstacles: usize,
    /// Per query, the `.scen` file's optimal length (MovingAI only).
    pub scen_optimal: Vec<Option<f64>>,
    /// Per query, the `.scen` row's difficulty bucket (MovingAI only).
    pub scen_bucket: Vec<Option<u32>>,
    /// Where a MovingAI row's endpoints sit, which decides the planner its `.scen` length is
    /// checked against (centres: the catalogue's octile grid planner; corners: the reference).
    pub endpoints: Endpoints,
    /// The world the planners plan in when it is not the scenario's: the obstacles grown by the
    /// robot radius ([`scenarios::World::grown`]); `None` for a point robot.
    pub planning_world: Option<Arc<World>>,
}

impl SweepItem {
    /// An item of `scenario` for a point robot, with no `.scen` lengths.
    pub fn new(scenario: Scenario, obstacles: usize) -> SweepItem {
        SweepItem {
            scen_optimal: vec![None; scenario.queries.len()],
            scen_bucket: vec![None; scenario.queries.len()],
            scenario: Arc::new(scenario),
            obstacles,
            endpoints: Endpoints::Centres,
            planning_world: None,
        }
    }

    /// The world the planners are given: [`SweepItem::planning_world`], or the scenario's.
    pub fn world_for_planners(&self) -> &World {
        self.planning_world
            .as_deref()
            .unwrap_or(&self.scenario.world)
    }
}

/// One finished run: its record and, when the planner returned one, its path.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The record.
    pub record: RunRecord,
    /// The path returned (valid or not).
    pub path: Option<Vec<Point>>,
    /// An anytime planner's best cost over time: `(seconds, best cost)` at each improvement
    /// (`progress.csv`); empty for the others.
    pub progress: Vec<(f64, f64)>,
}

/// What the exact reference says about a query.
#[derive(Debug, Clone, PartialEq)]
pub enum Reference {
    /// The optimal length.
    Optimal(f64),
    /// No path exists.
    Unsolvable,
    /// The reference could not decide: why ([`OptimalStatus`], never `Ok` or `Unsolvable`)
    /// and a one-line reason.
    Unknown(OptimalStatus, String),
}

impl Reference {
    /// The record's `optimal_status` for this verdict.
    pub fn status(&self) -> OptimalStatus {
        match self {
            Reference::Optimal(_) => OptimalStatus::Ok,
            Reference::Unsolvable => OptimalStatus::Unsolvable,
            Reference::Unknown(status, _) => *status,
        }
    }
}

/// The keys of the runs already recorded ([`RunRecord::key`]: a randomised planner's seeded
/// runs are distinct runs).
pub type DoneSet = HashSet<reports::record::RunKey>;

/// Runs planners on sweep items.
pub struct Runner {
    /// The planners to record.
    pub planners: Vec<Arc<dyn Planner>>,
    /// The exact planner whose lengths are the optimum.
    pub reference: Arc<dyn Planner>,
    /// Timed repeats per call.
    pub repeats: u32,
    /// Time limit per call.
    pub limit: Duration,
    /// Time limit per call of the reference; `None` skips the reference (no record then has an
    /// optimum, and each says `skipped`).
    pub reference_limit: Option<Duration>,
    /// One line per query the reference did not decide (`scenario query: status: reason`),
    /// for the end-of-run console summary.
    pub reference_notes: Mutex<Vec<String>>,
    /// Runs already recorded (by `--resume`), skipped.
    pub done: DoneSet,
    /// Set by Ctrl-C: finish nothing new.
    pub stop: Arc<AtomicBool>,
    /// The disc robot's radius (0: a point robot): every `ok` path keeps this clearance from
    /// the scenario's obstacles and the border.
    pub robot_radius: f64,
}

impl Runner {
    /// How many runs `item` still owes.
    pub fn pending(&self, item: &SweepItem) -> usize {
        self.pending_of(&item.scenario.id, item.scenario.queries.len())
    }

    /// How many runs the scenario `id` of `queries` queries still owes.
    pub fn pending_of(&self, id: &str, queries: usize) -> usize {
        self.planners
            .iter()
            .flat_map(|p| {
                self.runs_of(p)
                    .into_iter()
                    .map(|(seed, _)| self.pending_in(id, queries, p.name(), seed).len())
            })
            .sum()
    }

    /// The runs of `planner` per query, each a row: `repeats` seeded runs (at least one) for a
    /// randomised planner ([`Planner::seeded`]), with their seeds; one run of timed repeats,
    /// without a seed, for a deterministic one.
    fn runs_of(&self, planner: &Arc<dyn Planner>) -> Vec<(Option<u64>, Arc<dyn Planner>)> {
        if planner.seeded(0).is_none() {
            return vec![(None, planner.clone())];
        }
        (0..self.repeats.max(1))
            .map_while(|run| planner.seeded(run))
            .map(|(seed, seeded)| (Some(seed), seeded))
            .collect()
    }

    /// The queries of scenario `id` (of `queries`) whose run of `planner` with `seed` is not
    /// recorded.
    fn pending_in(&self, id: &str, queries: usize, planner: &str, seed: Option<u64>) -> Vec<usize> {
        if self.done.is_empty() {
            return (0..queries).collect();
        }
        (0..queries)
            .filter(|&q| {
                !self
                    .done
                    .contains(&(id.to_string(), q, planner.to_string(), seed))
            })
            .collect()
    }

    /// Runs every pending (query, planner) of `item`, handing each finished run to `sink`.
    pub fn run_item(&self, item: &SweepItem, sink: &(dyn Fn(RunOutput) + Sync)) {
        if self.pending(item) == 0 || self.stop.load(Ordering::SeqCst) {
            return;
        }
        let world = Arc::new(item.world_for_planners().clone());
        let validator = Validator::new(&item.scenario.world);
        let blocked = blocked_endpoints(item, &validator, self.robot_radius);
        let references = self.references(item, &world, &validator, &blocked);
        let f32_validator = std::cell::OnceCell::new();
        let calibration_ns = crate::calibrate::calibrate(3);
        for planner in &self.planners {
            if self.stop.load(Ordering::SeqCst) {
                return;
            }
            let runs = self.runs_of(planner);
            let validator = match planner.precision() {
                Precision::F64 => &validator,
                Precision::F32 => {
                    f32_validator.get_or_init(|| validator.at_precision(Precision::F32))
                }
            };
            let mut ctx = Context {
                item,
                planner: planner.name(),
                config: planner.config(),
                validator,
                references: &references,
                repeats: self.repeats,
                calibration_ns,
                robot_radius: self.robot_radius,
                // A `.scen` length is a point robot's: a disc robot's paths are not held to it.
                scen_checked: self.robot_radius == 0.0
                    && scen_checked(item, planner.name(), self.reference.name()),
                seed_run: None,
            };
            for (seed, run) in runs {
                if self.stop.load(Ordering::SeqCst) {
                    return;
                }
                // A randomised planner's repeat is an independent seeded run and a row of its
                // own, timed by its single call; an unsolvable query is a row of each run.
                if seed.is_some() {
                    ctx.repeats = 0;
                }
                ctx.seed_run = seed;
                let id = &item.scenario.id;
                let pending =
                    self.pending_in(id, item.scenario.queries.len(), planner.name(), seed);
                let (runnable, unreachable): (Vec<usize>, Vec<usize>) =
                    pending.iter().partition(|&&q| blocked[q].is_none());
                for q in unreachable {
                    let why = blocked[q].as_deref().unwrap_or_default();
                    sink(ctx.bare(q, Status::Unsolvable, why, Timing::default()));
                }
                if !runnable.is_empty() {
                    self.run_planner(&ctx, &run, &world, &runnable, sink);
                }
            }
        }
    }

    /// The reference's verdict on every query of `item`. A query that times out (or whose
    /// thread ends) is cancelled and the queries after it go to a fresh reference job, so one
    /// bad query costs only its own optimum. A query whose endpoint is `blocked` for the robot
    /// is not asked: it is unsolvable.
    fn references(
        &self,
        item: &SweepItem,
        world: &Arc<scenarios::World>,
        validator: &Validator<'_>,
        blocked: &[Option<String>],
    ) -> Vec<Reference> {
        let queries = &item.scenario.queries;
        let refs = match self.reference_limit {
            None => {
                let why = "the reference was not run (--reference-timeout 0)";
                vec![Reference::Unknown(OptimalStatus::Skipped, why.into()); queries.len()]
            }
            Some(limit) => {
                let mut refs = Vec::with_capacity(queries.len());
                while refs.len() < queries.len() {
                    if self.stop.load(Ordering::SeqCst) {
                        let why = "the run was interrupted before the reference";
                        refs.resize(
                            queries.len(),
                            Reference::Unknown(OptimalStatus::Skipped, why.into()),
                        );
                        break;
                    }
                    let from = refs.len();
                    if blocked[from].is_some() {
                        refs.push(Reference::Unsolvable);
                        continue;
                    }
                    let to = (from..queries.len())
                        .find(|&q| blocked[q].is_some())
                        .unwrap_or(queries.len());
                    self.reference_job(world, &queries[from..to], limit, validator, &mut refs);
                }
                refs
            }
        };
        let mut notes = self
            .reference_notes
            .lock()
            .unwrap_or_else(|p| p.into_inner());
        for (q, r) in refs.iter().enumerate() {
            if let Reference::Unknown(status, why) = r {
                notes.push(format!(
                    "{} query {q}: {}: {why}",
                    item.scenario.id,
                    status.name()
                ));
            }
        }
        refs
    }

    /// Runs one reference job on `queries` (the rest of a scenario's), appending a verdict to
    /// `refs` for each query it decided or lost; it stops after a query that timed out or
    /// whose thread ended (the job is then cancelled), or after a failed prepare (every query
    /// gets its verdict).
    fn reference_job(
        &self,
        world: &Arc<scenarios::World>,
        queries: &[Query],
        limit: Duration,
        validator: &Validator<'_>,
        refs: &mut Vec<Reference>,
    ) {
        let job = Job::start(
            self.reference.clone(),
            world.clone(),
            queries.to_vec(),
            0,
            limit,
        );
        let secs = limit.as_secs_f64();
        let lost = match job.next() {
            Ok(Event::Prepared(Ok(t))) if t.warmup_ns <= limit.as_nanos() as u64 => None,
            Ok(Event::Prepared(Ok(t))) => Some(Reference::Unknown(
                OptimalStatus::Timeout,
                format!(
                    "reference prepare took {:.3} s, over the {secs:.3} s limit",
                    t.warmup_ns as f64 * 1e-9
                ),
            )),
            Ok(Event::Prepared(Err(msg))) => Some(Reference::Unknown(
                OptimalStatus::Panic,
                format!("reference prepare panicked: {msg}"),
            )),
            Err(Wait::Timeout) => Some(Reference::Unknown(
                OptimalStatus::Timeout,
                format!("reference prepare exceeded the {secs:.3} s limit"),
            )),
            Ok(Event::Queried { .. }) | Err(Wait::Gone) => Some(Reference::Unknown(
                OptimalStatus::Panic,
                "reference thread ended".into(),
            )),
        };
        if let Some(verdict) = lost {
            refs.extend(std::iter::repeat_n(verdict, queries.len()));
            return;
        }
        for q in queries {
            let verdict = match job.next() {
                Ok(Event::Queried {
                    result: Ok(r),
                    timing,
                    ..
                }) if timing.warmup_ns <= limit.as_nanos() as u64 => {
                    reference_verdict(r.outcome, q, validator, self.robot_radius)
                }
                Ok(Event::Queried {
                    result: Ok(_),
                    timing,
                    ..
                }) => Reference::Unknown(
                    OptimalStatus::Timeout,
                    format!(
                        "reference query took {:.3} s, over the {secs:.3} s limit",
                        timing.warmup_ns as f64 * 1e-9
                    ),
                ),
                Ok(Event::Queried {
                    result: Err(msg), ..
                }) => {
                    Reference::Unknown(OptimalStatus::Panic, format!("reference panicked: {msg}"))
                }
                Err(Wait::Timeout) => {
                    let why = format!("reference query exceeded the {secs:.3} s limit");
                    refs.push(Reference::Unknown(OptimalStatus::Timeout, why));
                    return;
                }
                Ok(Event::Prepared(_)) | Err(Wait::Gone) => {
                    let why = "reference thread ended".to_string();
                    refs.push(Reference::Unknown(OptimalStatus::Panic, why));
                    return;
                }
            };
            refs.push(verdict);
        }
    }

    fn run_planner(
        &self,
        ctx: &Context<'_>,
        planner: &Arc<dyn Planner>,
        world: &Arc<scenarios::World>,
        pending: &[usize],
        sink: &(dyn Fn(RunOutput) + Sync),
    ) {
        let queries: Vec<Query> = pending
            .iter()
            .map(|&q| ctx.item.scenario.queries[q])
            .collect();
        let job = Job::start(
            planner.clone(),
            world.clone(),
            queries,
            ctx.repeats,
            self.limit,
        );
        let limit_ns = job.limit().as_nanos() as u64;
        let model = match job.next() {
            Ok(Event::Prepared(Ok(t))) if t.warmup_ns <= limit_ns => t,
            Ok(Event::Prepared(Ok(t))) => {
                let why = format!(
                    "prepare took {:.3} s, over the {:.3} s limit",
                    t.warmup_ns as f64 * 1e-9,
                    job.limit().as_secs_f64()
                );
                return self.fail_all(ctx, pending, Status::Timeout, &why, sink);
            }
            Ok(Event::Prepared(Err(msg))) => {
                return self.fail_all(
                    ctx,
                    pending,
                    Status::Panic,
                    &format!("prepare panicked: {msg}"),
                    sink,
                );
            }
            Ok(Event::Queried { .. }) | Err(Wait::Gone) => {
                return self.fail_all(ctx, pending, Status::Panic, "planner thread ended", sink);
            }
            Err(Wait::Timeout) => {
                return self.fail_all(
                    ctx,
                    pending,
                    Status::Timeout,
                    "prepare exceeded the time limit",
                    sink,
                );
            }
        };
        for (k, &q) in pending.iter().enumerate() {
            let out = match job.next() {
                Ok(Event::Queried {
                    result: Ok(r),
                    timing,
                    peak_bytes,
                    anytime,
                    ..
                }) if timing.warmup_ns <= limit_ns => {
                    let mut out = ctx.with_result(q, r, model, timing, peak_bytes);
                    ctx.set_anytime(&mut out, anytime);
                    out
                }
                Ok(Event::Queried {
                    result: Ok(_),
                    timing,
                    ..
                }) => {
                    let why = format!(
                        "query took {:.3} s, over the {:.3} s limit",
                        timing.warmup_ns as f64 * 1e-9,
                        job.limit().as_secs_f64()
                    );
                    ctx.bare(q, Status::Timeout, &why, model)
                }
                Ok(Event::Queried {
                    result: Err(msg), ..
                }) => ctx.bare(q, Status::Panic, &msg, model),
                Ok(Event::Prepared(_)) | Err(Wait::Gone) => {
                    ctx.bare(q, Status::Panic, "planner thread ended", model)
                }
                Err(Wait::Timeout) => {
                    sink(ctx.bare(q, Status::Timeout, "query exceeded the time limit", model));
                    return self.fail_all(
                        ctx,
                        &pending[k + 1..],
                        Status::Timeout,
                        "not run: an earlier query of this map timed out",
                        sink,
                    );
                }
            };
            sink(out);
        }
    }

    fn fail_all(
        &self,
        ctx: &Context<'_>,
        pending: &[usize],
        status: Status,
        why: &str,
        sink: &(dyn Fn(RunOutput) + Sync),
    ) {
        for &q in pending {
            sink(ctx.bare(q, status, why, Timing::default()));
        }
    }
}

/// What building the records of one (scenario, planner) needs.
struct Context<'a> {
    item: &'a SweepItem,
    planner: &'static str,
    config: String,
    validator: &'a Validator<'a>,
    references: &'a [Reference],
    repeats: u32,
    calibration_ns: u64,
    robot_radius: f64,
    /// True when this planner's lengths are checked against a `.scen` file's.
    scen_checked: bool,
    /// The seed of this run of a randomised planner; `None` for a deterministic one.
    seed_run: Option<u64>,
}

impl Context<'_> {
    /// Records what an anytime planner reported: its time to first solution on a run that
    /// ended `ok`, and its best cost over time (`progress.csv`).
    fn set_anytime(&self, out: &mut RunOutput, anytime: Option<planners::Anytime>) {
        let Some(a) = anytime else {
            return;
        };
        if out.record.status == Status::Ok {
            out.record.time_first_s = a.first_ns.map(|ns| ns as f64 * 1e-9);
        }
        out.progress = a.progress;
    }

    fn optimal(&self, q: usize) -> Option<f64> {
        match self.references[q] {
            Reference::Optimal(l) => Some(l),
            _ => None,
        }
    }

    fn optimal_status(&self, q: usize) -> OptimalStatus {
        self.references[q].status()
    }

    /// A record without a path.
    fn bare(&self, q: usize, status: Status, reason: &str, model: Timing) -> RunOutput {
        let s = &self.item.scenario;
        let record = RunRecord {
            scenario: s.id.clone(),
            family: s.family.clone(),
            obstacles: self.item.obstacles,
            cell_size: s.world.cell_size(),
            seed: s.seed,
            query: q,
            planner: self.planner.to_string(),
            status,
            reason: reason.to_string(),
            length: None,
            optimal: self.optimal(q),
            ratio: None,
            waypoints: 0,
            turning: None,
            clearance: None,
            model_ns: model.median_ns,
            query_ns: 0,
            model_mean_ns: model.mean_ns,
            query_mean_ns: 0,
            repeats: self.repeats,
            expansions: 0,
            segment_checks: 0,
            obstacles_handled: 0,
            corner_points: 0,
            cells_walked: 0,
            peak_bytes: None,
            scen_optimal: self.item.scen_optimal.get(q).copied().flatten(),
            calibration_ns: self.calibration_ns,
            own_model_ns: model.own_median_ns,
            own_query_ns: None,
            optimal_status: Some(self.optimal_status(q)),
            max_penetration: None,
            planner_config: self.config.clone(),
            clearance_min: None,
            clearance_mean: None,
            turn_total_rad: None,
            turn_max_rad: None,
            fallbacks: 0,
            robot_radius: self.robot_radius,
            scen_bucket: self.item.scen_bucket.get(q).copied().flatten(),
            seed_run: self.seed_run,
            time_first_s: None,
        };
        RunOutput {
            record,
            path: None,
            progress: Vec::new(),
        }
    }

    fn with_result(
        &self,
        q: usize,
        r: QueryResult,
        model: Timing,
        timing: Timing,
        peak: Option<u64>,
    ) -> RunOutput {
        let query = self.item.scenario.queries[q];
        let unsolvable = self.references[q] == Reference::Unsolvable;
        // The check's free-cell flags of the path's segments, which its penetration reuses.
        let mut free = Vec::new();
        let (status, reason, path) = match r.outcome {
            Outcome::Path(p) => {
                match self
                    .validator
                    .check_within_budget_keeping(&p, query.start, query.goal, &mut free)
                    .and_then(|()| self.check_radius(&p))
                {
                    Ok(()) => self.judge_valid(q, &p, unsolvable),
                    Err(Checked::Invalid(why)) => (Status::Invalid, why, Some(p)),
                    Err(Checked::OverBudget(why)) => (Status::Timeout, why, Some(p)),
                }
            }
            Outcome::NoPath if unsolvable => (Status::Unsolvable, String::new(), None),
            Outcome::NoPath => {
                let why = if self.optimal(q).is_some() {
                    "the exact planner found a path"
                } else {
                    ""
                };
                (Status::NoPath, why.to_string(), None)
            }
            Outcome::Failed(why) if unsolvable => {
                (Status::Unsolvable, format!("failed: {why}"), None)
            }
            Outcome::Failed(why) => (Status::Failed, why.to_string(), None),
        };
        let mut out = self.bare(q, status, &reason, model);
        let rec = &mut out.record;
        rec.query_ns = timing.median_ns;
        rec.query_mean_ns = timing.mean_ns;
        rec.own_query_ns = timing.own_median_ns;
        rec.peak_bytes = peak;
        set_counters(rec, r.counters);
        if let Some(p) = &path {
            let length = path_length(p);
            rec.length = Some(length);
            rec.ratio = ratio(length, rec.optimal);
            rec.waypoints = p.len();
            rec.turning = Some(turning(p));
            rec.turn_total_rad = rec.turning;
            rec.turn_max_rad = Some(turning_max(p));
            match self.validator.within_budget(p) {
                Ok(()) => {
                    let world = &self.item.scenario.world;
                    rec.clearance = clearance(world, self.validator, p);
                    rec.clearance_min = rec.clearance;
                    rec.clearance_mean = mean_clearance(world, self.validator, p);
                    rec.max_penetration = Some(self.validator.penetration_given(p, &free));
                }
                Err(_) => rec.clearance = None,
            }
        }
        out.path = path;
        out
    }

    /// [`check_radius`] for this run's robot.
    fn check_radius(&self, p: &[Point]) -> Result<(), Checked> {
        check_radius(
            &self.item.scenario.world,
            self.validator,
            p,
            self.robot_radius,
        )
        .map_err(Checked::Invalid)
    }

    /// A valid path is `ok`, unless it is that of the planner checked against a `.scen` file
    /// ([`scen_checked`]) on a MovingAI query and its length differs from the `.scen` optimum
    /// (then `invalid`, reason `scen_mismatch`: the path is free, but it is not the length the
    /// file states), or the reference called the query unsolvable.
    fn judge_valid(
        &self,
        q: usize,
        p: &[Point],
        unsolvable: bool,
    ) -> (Status, String, Option<Vec<Point>>) {
        let length = path_length(p);
        // Finite waypoints in the workspace can still sum to an overflowing length.
        if !length.is_finite() {
            let why = format!("its length {length} is not finite");
            return (Status::Invalid, why, Some(p.to_vec()));
        }
        let scen = self.item.scen_optimal.get(q).copied().flatten();
        if let (Some(scen), true) = (scen, self.scen_checked)
            && (length - scen).abs() > scen_tolerance(scen)
        {
            let kind = match self.item.endpoints {
                Endpoints::Centres => "octile",
                Endpoints::Corners => "any-angle",
            };
            let why = format!(
                "scen_mismatch: {kind} length {length:.6} differs from the .scen optimum {scen:.6}"
            );
            return (Status::Invalid, why, Some(p.to_vec()));
        }
        let reason = if unsolvable {
            "valid path where the exact planner found none"
        } else {
            ""
        };
        (Status::Ok, reason.to_string(), Some(p.to_vec()))
    }
}

/// True when `planner`'s lengths on `item` are checked against its `.scen` file: with cell
/// centres, the planner the catalogue marks (the octile grid planner); with corners, the exact
/// reference `reference` (the any-angle optimum).
pub fn scen_checked(item: &SweepItem, planner: &str, reference: &str) -> bool {
    match item.endpoints {
        Endpoints::Centres => {
            planners::catalogue::entry_of(planner).is_some_and(|e| e.scen_checked)
        }
        Endpoints::Corners => planner == reference,
    }
}

/// Per query of `item`, why a disc robot of radius `r` cannot stand at its start or goal (the
/// point lies inside the grown obstacles [`SweepItem::planning_world`]), or `None`. Such a query
/// is unsolvable for that robot; its reason starts with `endpoint_blocked` and gives the
/// point's clearance from the scenario's obstacles and border.
fn blocked_endpoints(item: &SweepItem, validator: &Validator<'_>, r: f64) -> Vec<Option<String>> {
    let grown = item.world_for_planners();
    item.scenario
        .queries
        .iter()
        .map(|q| {
            let (what, p) = [("start", q.start), ("goal", q.goal)]
                .into_iter()
                .find(|(_, p)| grown.check_endpoint(*p).is_err())?;
            let c = clearance(&item.scenario.world, validator, &[p]).unwrap_or(0.0);
            Some(format!(
                "endpoint_blocked: {what} ({}, {}) lies in the obstacles grown by the robot \
                 radius {r} (clearance {c:.6})",
                p.x, p.y
            ))
        })
        .collect()
}

/// The reference's verdict on query `q` from its outcome; a path counts only when `validator`
/// accepts it within its work budget and it keeps the robot radius `r` clear.
fn reference_verdict(outcome: Outcome, q: &Query, validator: &Validator<'_>, r: f64) -> Reference {
    match outcome {
        Outcome::Path(p) => {
            match validator
                .check_within_budget(&p, q.start, q.goal)
                .and_then(|()| {
                    check_radius(validator.world(), validator, &p, r).map_err(Checked::Invalid)
                }) {
                Ok(()) => Reference::Optimal(path_length(&p)),
                Err(Checked::OverBudget(why)) => Reference::Unknown(OptimalStatus::Timeout, why),
                Err(Checked::Invalid(why)) => {
                    Reference::Unknown(OptimalStatus::Invalid, format!("reference path: {why}"))
                }
            }
        }
        Outcome::NoPath => Reference::Unsolvable,
        Outcome::Failed(why) => {
            Reference::Unknown(OptimalStatus::Failed, format!("reference failed: {why}"))
        }
    }
}

/// How far an octile length may differ from a `.scen` file's optimum: 1e-4, or the rounding of
/// files that print six significant digits (rmtst01 writes `102.456`).
pub fn scen_tolerance(scen: f64) -> f64 {
    1e-4_f64.max(5e-6 * scen.abs())
}

fn set_counters(rec: &mut RunRecord, c: Counters) {
    rec.expansions = c.expansions;
    rec.segment_checks = c.segment_checks;
    rec.obstacles_handled = c.obstacles_handled;
    rec.corner_points = c.corner_points;
    rec.cells_walked = c.cells_walked;
    rec.fallbacks = c.fallbacks;
}

#[cfg(test)]
mod tests {
    use super::*;
    use planners::{Prepared, VisGraph, cancel};
    use scenarios::World;
    use std::time::Instant;

    /// A reference that never finishes a query starting left of `x = 5` (until cancelled)
    /// and answers the others with the straight segment.
    struct Stubborn;

    impl Planner for Stubborn {
        fn name(&self) -> &'static str {
            "stubborn"
        }
        fn prepare(&self, _world: &scenarios::World) -> Box<dyn Prepared> {
            Box::new(Stubborn)
        }
    }

    impl Prepared for Stubborn {
        fn query(&mut self, start: Point, goal: Point) -> QueryResult {
            let t0 = Instant::now();
            while start.x < 5.0 && !cancel::requested() && t0.elapsed().as_secs() < 600 {
                std::hint::spin_loop();
            }
            QueryResult {
                outcome: Outcome::Path(vec![start, goal]),
                counters: Counters::default(),
            }
        }
    }

    fn runner(reference_limit: Option<Duration>) -> Runner {
        Runner {
            planners: vec![Arc::new(VisGraph)],
            reference: Arc::new(Stubborn),
            repeats: 0,
            limit: Duration::from_secs(5),
            reference_limit,
            reference_notes: Mutex::new(Vec::new()),
            done: DoneSet::new(),
            stop: Arc::new(AtomicBool::new(false)),
            robot_radius: 0.0,
        }
    }

    fn item() -> SweepItem {
        let q = |x0: f64, x1: f64| Query {
            start: Point::new(x0, 5.0),
            goal: Point::new(x1, 5.0),
        };
        let world = World::new(10.0, 10.0, 1.0, vec![]).unwrap();
        let queries = vec![q(6.0, 9.0), q(1.0, 9.0), q(7.0, 9.0), q(8.0, 9.0)];
        SweepItem::new(Scenario::new("open", "file", 0, world, queries).unwrap(), 0)
    }

    fn records(runner: &Runner) -> Vec<RunRecord> {
        let out = Mutex::new(Vec::new());
        runner.run_item(&item(), &|o| out.lock().unwrap().push(o.record));
        let mut out = out.into_inner().unwrap();
        out.sort_by_key(|r| r.query);
        out
    }

    #[test]
    fn a_timed_out_reference_query_costs_only_its_own_optimum() {
        let runner = runner(Some(Duration::from_millis(200)));
        let recs = records(&runner);
        let status: Vec<_> = recs.iter().map(|r| r.optimal_status).collect();
        use OptimalStatus as O;
        assert_eq!(
            status,
            [Some(O::Ok), Some(O::Timeout), Some(O::Ok), Some(O::Ok)]
        );
        assert_eq!(recs[1].optimal, None);
        assert_eq!(recs[3].optimal, Some(1.0));
        assert_eq!(recs[3].ratio, Some(1.0));
        let notes = runner.reference_notes.lock().unwrap();
        assert_eq!(notes.len(), 1);
        assert!(notes[0].starts_with("open query 1: timeout:"), "{notes:?}");
    }

    /// A randomised planner: run k has seed 10 + k; every query gets the straight segment and
    /// reports the seed as its first-solution time and a two-step best cost.
    struct Dice(Option<u64>);

    impl Planner for Dice {
        fn name(&self) -> &'static str {
            "dice"
        }
        fn prepare(&self, _world: &scenarios::World) -> Box<dyn Prepared> {
            Box::new(Dice(self.0))
        }
        fn seeded(&self, run: u32) -> Option<(u64, Arc<dyn Planner>)> {
            let seed = 10 + u64::from(run);
            Some((seed, Arc::new(Dice(Some(seed)))))
        }
    }

    impl Prepared for Dice {
        fn query(&mut self, start: Point, goal: Point) -> QueryResult {
            QueryResult {
                outcome: Outcome::Path(vec![start, goal]),
                counters: Counters::default(),
            }
        }
        fn own_anytime(&self) -> Option<planners::Anytime> {
            Some(planners::Anytime {
                first_ns: self.0,
                progress: vec![(0.5, 2.0), (1.0, 1.0)],
            })
        }
    }

    #[test]
    fn a_randomised_planner_records_one_row_per_seeded_run() {
        let mut runner = runner(Some(Duration::from_secs(5)));
        runner.reference = Arc::new(VisGraph);
        runner.planners = vec![Arc::new(Dice(None))];
        runner.repeats = 3;
        assert_eq!(runner.pending(&item()), 12);
        let out = Mutex::new(Vec::new());
        runner.run_item(&item(), &|o| out.lock().unwrap().push(o));
        let out = out.into_inner().unwrap();
        assert_eq!(out.len(), 12);
        let mut seeds: Vec<_> = out
            .iter()
            .map(|o| (o.record.query, o.record.seed_run))
            .collect();
        seeds.sort();
        assert_eq!(&seeds[..3], [(0, Some(10)), (0, Some(11)), (0, Some(12))]);
        for o in &out {
            assert_eq!(o.record.repeats, 0, "one call per seeded run");
            let seed = o.record.seed_run.unwrap();
            assert_eq!(o.record.time_first_s, Some(seed as f64 * 1e-9));
            assert_eq!(o.progress, [(0.5, 2.0), (1.0, 1.0)]);
        }
    }

    #[test]
    fn a_resumed_randomised_planner_runs_only_its_missing_seeds() {
        let mut runner = runner(Some(Duration::from_secs(5)));
        runner.reference = Arc::new(VisGraph);
        runner.planners = vec![Arc::new(Dice(None))];
        runner.repeats = 3;
        let done = |q: usize, seed: u64| ("open".to_string(), q, "dice".to_string(), Some(seed));
        runner.done = [done(0, 10), done(0, 11), done(2, 12)].into();
        assert_eq!(runner.pending(&item()), 9);
        let out = Mutex::new(Vec::new());
        runner.run_item(&item(), &|o| out.lock().unwrap().push(o));
        let mut ran: Vec<_> = out
            .into_inner()
            .unwrap()
            .iter()
            .map(|o| (o.record.query, o.record.seed_run.unwrap()))
            .collect();
        ran.sort();
        let owed = [(0, 12), (1, 10), (1, 11), (1, 12), (2, 10), (2, 11)];
        assert_eq!(ran[..6], owed);
        assert_eq!(ran[6..], [(3, 10), (3, 11), (3, 12)]);
    }

    #[test]
    fn a_zero_reference_limit_skips_the_reference() {
        let recs = records(&runner(None));
        assert_eq!(recs.len(), 4);
        assert!(
            recs.iter()
                .all(|r| r.optimal.is_none() && r.status == Status::Ok)
        );
        assert!(
            recs.iter()
                .all(|r| r.optimal_status == Some(OptimalStatus::Skipped))
        );
    }

    /// A planner that answers every query with the straight segment.
    struct Straight;

    impl Planner for Straight {
        fn name(&self) -> &'static str {
            "straight"
        }
        fn prepare(&self, _world: &scenarios::World) -> Box<dyn Prepared> {
            Box::new(Straight)
        }
    }

    impl Prepared for Straight {
        fn query(&mut self, start: Point, goal: Point) -> QueryResult {
            QueryResult {
                outcome: Outcome::Path(vec![start, goal]),
                counters: Counters::default(),
            }
        }
    }

    #[test]
    fn a_disc_robot_needs_its_radius_clear_and_room_at_both_ends() {
        let r = 0.5;
        let ob = scenarios::Obstacle::rectangle(4.0, 2.0, 6.0, 4.0).unwrap();
        let world = World::new(10.0, 10.0, 1.0, vec![ob]).unwrap();
        let q = |x0: f64, y0: f64, x1: f64, y1: f64| Query {
            start: Point::new(x0, y0),
            goal: Point::new(x1, y1),
        };
        // Query 0 passes 0.1 above the box; query 1 starts 0.2 from it.
        let queries = vec![q(1.0, 4.1, 9.0, 4.1), q(5.0, 4.2, 9.0, 8.0)];
        let scenario = Scenario::new("box", "file", 0, world, queries).unwrap();
        let mut item = SweepItem::new(scenario, 1);
        crate::sweep::grow_for_robot(&mut item, r).unwrap();
        let mut runner = runner(Some(Duration::from_secs(5)));
        runner.reference = Arc::new(VisGraph);
        runner.planners = vec![Arc::new(VisGraph), Arc::new(Straight)];
        runner.robot_radius = r;
        let out = Mutex::new(Vec::new());
        runner.run_item(&item, &|o| out.lock().unwrap().push(o.record));
        let recs = out.into_inner().unwrap();
        let find = |planner: &str, query: usize| {
            recs.iter()
                .find(|x| x.planner == planner && x.query == query)
                .unwrap()
        };
        let exact = find("visgraph", 0);
        assert_eq!(exact.status, Status::Ok, "{}", exact.reason);
        assert!(
            exact.clearance_min.unwrap() >= r,
            "{:?}",
            exact.clearance_min
        );
        assert_eq!(exact.robot_radius, r);
        assert!(exact.optimal.unwrap() > 8.0);
        let grazing = find("straight", 0);
        assert_eq!(grazing.status, Status::Invalid);
        assert!(
            grazing
                .reason
                .starts_with("clearance_below_radius: clearance 1.0"),
            "{}",
            grazing.reason
        );
        for planner in ["visgraph", "straight"] {
            let blocked = find(planner, 1);
            assert_eq!(blocked.status, Status::Unsolvable);
            assert_eq!(blocked.optimal_status, Some(OptimalStatus::Unsolvable));
            assert!(
                blocked
                    .reason
                    .starts_with("endpoint_blocked: start (5, 4.2)"),
                "{}",
                blocked.reason
            );
        }
    }

    #[test]
    fn a_path_over_the_validation_budget_is_not_checked() {
        let world = World::new(10.0, 10.0, 1.0, vec![]).unwrap();
        let validator = Validator::new(&world);
        let path: Vec<Point> = (0..10).map(|k| Point::new(k as f64, 1.0)).collect();
        assert!(validator.within_budget(&path).is_ok());
        let obstacles = (0..100)
            .map(|k| {
                let x = 0.1 * k as f64;
                scenarios::Obstacle::rectangle(x, 8.0, x + 0.05, 9.0).unwrap()
            })
            .collect();
        let world = World::new(10.0, 10.0, 1.0, obstacles).unwrap();
        let validator = Validator::new(&world);
        assert_eq!(validator.work(&path), 9 * 400);
        let long: Vec<Point> = (0..=3_000_000)
            .map(|k| Point::new(1.0 + 8.0 * k as f64 / 3e6, 1.0))
            .collect();
        let q = (long[0], long[long.len() - 1]);
        let err = validator.check_within_budget(&long, q.0, q.1).unwrap_err();
        assert!(matches!(err, Checked::OverBudget(_)), "{err:?}");
    }
}
