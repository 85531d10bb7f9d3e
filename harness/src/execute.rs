//! Runs one planner on one world in a thread of its own: prepare and every query, each timed
//! over `repeats` runs after a warm-up, panics caught, and a time limit the caller enforces.
//!
//! The planner thread sends one [`Event`] after preparing and one per query. The caller waits
//! for each with a deadline; when a deadline passes the caller records the runs it owed as
//! `timeout` and cancels the job ([`Job::cancel`], also done when a job is dropped): the
//! thread's cancellation flag ([`planners::cancel`]) is set, the planner's loops see it and
//! return, and the caller waits up to [`CANCEL_GRACE`] for the thread to end, so a timed-out
//! planner does not run on beside the next one.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use planners::{Planner, QueryResult, cancel};
use scenarios::{Query, World};

use crate::alloc_counter;
use crate::metrics::median_and_mean;

/// Timings of a repeated call: median and mean of the timed repeats, and the warm-up's time.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Timing {
    /// Median over the repeats, ns.
    pub median_ns: u64,
    /// Mean over the repeats, ns.
    pub mean_ns: u64,
    /// The untimed-for-statistics warm-up call, ns (used for the time limit).
    pub warmup_ns: u64,
    /// Median of the planner's own measurements over the repeats, ns, for planners that
    /// report one ([`planners::Prepared::own_query_ns`]).
    pub own_median_ns: Option<u64>,
}

/// What the planner thread reports.
#[derive(Debug)]
pub enum Event {
    /// Prepare finished (or panicked, with the message).
    Prepared(Result<Timing, String>),
    /// Query `index` (into the list given) finished: its result (or panic message), timing and
    /// peak heap bytes of the warm-up call.
    Queried {
        /// Index into the query list.
        index: usize,
        /// The outcome, or the panic message.
        result: Result<QueryResult, String>,
        /// Its timing.
        timing: Timing,
        /// Peak heap above the start of the call, bytes.
        peak_bytes: Option<u64>,
        /// What an anytime planner reported of its last call ([`planners::Prepared::own_anytime`]).
        anytime: Option<planners::Anytime>,
    },
}

/// How long [`Job::cancel`] waits for a cancelled planner thread to end. The planners poll
/// their flag at least every few milliseconds of work; only a call into a peer crate that
/// cannot be interrupted (`polyanya`'s mesh build or search) may take longer.
pub const CANCEL_GRACE: Duration = Duration::from_secs(5);

/// A running planner job.
pub struct Job {
    rx: Receiver<Event>,
    limit: Duration,
    repeats: u32,
    /// The planner thread's cancellation flag.
    flag: Arc<AtomicBool>,
    /// The planner thread, until it is joined.
    thread: Option<JoinHandle<()>>,
    /// The planner's name, for the warning when it does not stop.
    name: &'static str,
}

/// Why waiting for an event ended without one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wait {
    /// The deadline passed.
    Timeout,
    /// The thread ended without sending (it cannot, short of an abort).
    Gone,
}

impl Job {
    /// Starts `planner` on `world` for `queries`; `repeats` timed runs follow one warm-up (0:
    /// only the warm-up, for an untimed reference run). `limit` bounds each single call.
    pub fn start(
        planner: Arc<dyn Planner>,
        world: Arc<World>,
        queries: Vec<Query>,
        repeats: u32,
        limit: Duration,
    ) -> Job {
        let (tx, rx) = mpsc::channel();
        let flag = Arc::new(AtomicBool::new(false));
        let thread_flag = flag.clone();
        let name = planner.name();
        let thread = std::thread::Builder::new()
            .name(format!("planner-{name}"))
            .spawn(move || {
                cancel::install(thread_flag);
                let prepared = catch_unwind(AssertUnwindSafe(|| {
                    timed(repeats, || planner.prepare(&world), |p| p.own_prepare_ns())
                }));
                let mut prepared = match prepared {
                    Ok((p, timing)) => {
                        if cancel::requested() || tx.send(Event::Prepared(Ok(timing))).is_err() {
                            return;
                        }
                        p
                    }
                    Err(payload) => {
                        let _ = tx.send(Event::Prepared(Err(panic_message(&payload))));
                        return;
                    }
                };
                for (index, q) in queries.iter().enumerate() {
                    let base = alloc_counter::start_peak();
                    let run = catch_unwind(AssertUnwindSafe(|| {
                        timed_with_peak(
                            repeats,
                            base,
                            || {
                                let r = prepared.query(q.start, q.goal);
                                (r, prepared.own_query_ns())
                            },
                            |(_, own)| *own,
                        )
                    }));
                    let event = match run {
                        Ok(((result, _), timing, peak_bytes)) => Event::Queried {
                            index,
                            result: Ok(result),
                            timing,
                            peak_bytes,
                            anytime: prepared.own_anytime(),
                        },
                        Err(payload) => Event::Queried {
                            index,
                            result: Err(panic_message(&payload)),
                            timing: Timing::default(),
                            peak_bytes: None,
                            anytime: None,
                        },
                    };
                    if cancel::requested() || tx.send(event).is_err() {
                        return;
                    }
                }
            })
            .map_err(|e| eprintln!("pathbench: cannot start a planner thread: {e}"))
            .ok();
        Job {
            rx,
            limit,
            repeats,
            flag,
            thread,
            name,
        }
    }

    /// Stops the planner thread: sets its cancellation flag and waits up to [`CANCEL_GRACE`]
    /// for it to end. True when it ended (or had already); false when it still runs after the
    /// grace (a warning then says so on stderr and the thread is left to finish on its own).
    pub fn cancel(&mut self) -> bool {
        self.flag.store(true, Ordering::Relaxed);
        let Some(thread) = self.thread.take() else {
            return true;
        };
        let deadline = Instant::now() + CANCEL_GRACE;
        while !thread.is_finished() && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(2));
        }
        if thread.is_finished() {
            let _ = thread.join();
            return true;
        }
        eprintln!(
            "pathbench: warning: planner {} did not stop within {} s of its cancellation; it \
             runs on beside the next runs",
            self.name,
            CANCEL_GRACE.as_secs()
        );
        false
    }

    /// Waits for the next event, allowing the warm-up and every repeat the time limit each.
    pub fn next(&self) -> Result<Event, Wait> {
        self.rx
            .recv_timeout(budget(self.limit, self.repeats))
            .map_err(|e| match e {
                RecvTimeoutError::Timeout => Wait::Timeout,
                RecvTimeoutError::Disconnected => Wait::Gone,
            })
    }

    /// The per-call time limit.
    pub fn limit(&self) -> Duration {
        self.limit
    }
}

impl Drop for Job {
    /// A job dropped before its thread ended (its caller gave up on it) is cancelled.
    fn drop(&mut self) {
        self.cancel();
    }
}

/// How long to wait for one event: the warm-up and every repeat get `limit` each, plus 50 ms;
/// saturating, so a huge limit or repeat count waits "forever" rather than overflowing.
pub fn budget(limit: Duration, repeats: u32) -> Duration {
    limit
        .saturating_mul(repeats.saturating_add(1))
        .saturating_add(Duration::from_millis(50))
}

/// Runs `f` once as a warm-up, then `repeats` times timed (fewer once cancellation is
/// requested); returns the last result. `own` reads the planner's own measurement of a call,
/// if it makes one.
fn timed<T>(
    repeats: u32,
    mut f: impl FnMut() -> T,
    own: impl Fn(&T) -> Option<u64>,
) -> (T, Timing) {
    let t0 = Instant::now();
    let mut out = f();
    let warmup_ns = t0.elapsed().as_nanos() as u64;
    let mut own_samples = OwnSamples::first(own(&out));
    let mut samples = Vec::with_capacity(repeats as usize);
    for _ in 0..repeats {
        if cancel::requested() {
            break;
        }
        let t = Instant::now();
        out = f();
        samples.push(t.elapsed().as_nanos() as u64);
        own_samples.add(own(&out));
    }
    (out, timing(samples, warmup_ns, own_samples))
}

/// Like [`timed`], keeping the warm-up's result and measuring its peak heap above `base`.
fn timed_with_peak<T>(
    repeats: u32,
    base: usize,
    mut f: impl FnMut() -> T,
    own: impl Fn(&T) -> Option<u64>,
) -> (T, Timing, Option<u64>) {
    let t0 = Instant::now();
    let first = f();
    let warmup_ns = t0.elapsed().as_nanos() as u64;
    let peak = alloc_counter::peak_since(base);
    let mut own_samples = OwnSamples::first(own(&first));
    let mut samples = Vec::with_capacity(repeats as usize);
    for _ in 0..repeats {
        if cancel::requested() {
            break;
        }
        let t = Instant::now();
        let again = f();
        samples.push(t.elapsed().as_nanos() as u64);
        own_samples.add(own(&again));
        drop(again);
    }
    (first, timing(samples, warmup_ns, own_samples), peak)
}

/// A planner's own measurements: the warm-up's, then the timed repeats'. A missing one
/// anywhere makes the whole set missing, so a median never mixes measured and absent calls.
struct OwnSamples {
    warmup: Option<u64>,
    repeats: Option<Vec<u64>>,
}

impl OwnSamples {
    fn first(warmup: Option<u64>) -> OwnSamples {
        OwnSamples {
            warmup,
            repeats: warmup.map(|_| Vec::new()),
        }
    }

    fn add(&mut self, sample: Option<u64>) {
        match (self.repeats.as_mut(), sample) {
            (Some(v), Some(s)) => v.push(s),
            _ => self.repeats = None,
        }
    }

    /// The median over the repeats, or the warm-up's value when there were none.
    fn median(self) -> Option<u64> {
        let mut v = self.repeats?;
        if v.is_empty() {
            return self.warmup;
        }
        Some(median_and_mean(&mut v).0)
    }
}

fn timing(mut samples: Vec<u64>, warmup_ns: u64, own: OwnSamples) -> Timing {
    let (median_ns, mean_ns) = if samples.is_empty() {
        (warmup_ns, warmup_ns)
    } else {
        median_and_mean(&mut samples)
    };
    Timing {
        median_ns,
        mean_ns,
        warmup_ns,
        own_median_ns: own.median(),
    }
}

fn panic_message(payload: &Box<dyn std::any::Any + Send>) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panicked".to_string());
    text.replace(['\n', '\r'], " ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use planners::{Counters, Outcome, Prepared, VisGraph};
    use scenarios::{Obstacle, Point};

    /// A planner whose query would run for ten minutes unless cancelled.
    struct Spinner;

    impl Planner for Spinner {
        fn name(&self) -> &'static str {
            "spinner"
        }
        fn prepare(&self, _world: &World) -> Box<dyn Prepared> {
            Box::new(Spinner)
        }
    }

    impl Prepared for Spinner {
        fn query(&mut self, _start: Point, _goal: Point) -> QueryResult {
            let t0 = Instant::now();
            while !cancel::requested() && t0.elapsed() < Duration::from_secs(600) {
                std::hint::spin_loop();
            }
            QueryResult {
                outcome: Outcome::Failed(cancel::CANCELLED),
                counters: Counters::default(),
            }
        }
    }

    fn query() -> Query {
        Query {
            start: Point::new(1.0, 1.0),
            goal: Point::new(9.0, 9.0),
        }
    }

    /// Times out the job's first wait after `limit`, then cancels it: the thread must have
    /// ended within `limit + 1 s` of the start.
    fn stopped_soon(planner: Arc<dyn Planner>, world: World, prepared: bool) {
        let limit = Duration::from_millis(300);
        let t0 = Instant::now();
        let mut job = Job::start(planner, Arc::new(world), vec![query(); 3], 0, limit);
        if prepared {
            assert!(matches!(job.next(), Ok(Event::Prepared(Ok(_)))));
        }
        assert!(matches!(job.next(), Err(Wait::Timeout)), "still running");
        assert!(job.cancel(), "the planner thread ended");
        let took = t0.elapsed();
        assert!(
            took < limit * 2 + Duration::from_secs(1),
            "ended after {took:?}"
        );
    }

    #[test]
    fn a_timed_out_query_is_stopped() {
        let world = World::new(10.0, 10.0, 1.0, vec![]).unwrap();
        stopped_soon(Arc::new(Spinner), world, true);
    }

    /// 40 000 jittered squares: the visibility graph takes many seconds to build.
    fn big_world() -> World {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut obstacles = Vec::new();
        for j in 0..200 {
            for i in 0..200 {
                let side = 3.0 + 4.0 * next();
                let (x, y) = (10.0 * i as f64 + 1.0, 10.0 * j as f64 + 1.0);
                let (x, y) = (x + (8.0 - side) * next(), y + (8.0 - side) * next());
                obstacles.push(Obstacle::rectangle(x, y, x + side, y + side).unwrap());
            }
        }
        World::new(2000.0, 2000.0, 1.0, obstacles).unwrap()
    }

    #[test]
    fn a_timed_out_visgraph_prepare_is_stopped() {
        stopped_soon(Arc::new(VisGraph), big_world(), false);
    }

    #[test]
    fn a_finished_job_drops_at_once() {
        let world = World::new(10.0, 10.0, 1.0, vec![]).unwrap();
        let job = Job::start(
            Arc::new(VisGraph),
            Arc::new(world),
            vec![query()],
            0,
            Duration::from_secs(5),
        );
        assert!(matches!(job.next(), Ok(Event::Prepared(Ok(_)))));
        assert!(matches!(job.next(), Ok(Event::Queried { .. })));
        let t0 = Instant::now();
        drop(job);
        assert!(t0.elapsed() < Duration::from_secs(1));
    }

    #[test]
    fn budgets_saturate() {
        assert_eq!(
            budget(Duration::from_secs(2), 3),
            Duration::from_millis(8050)
        );
        let huge = Duration::from_secs(10_000_000_000_000_000_000);
        assert_eq!(budget(huge, 3), Duration::MAX);
        assert!(budget(Duration::from_secs(1), u32::MAX) > Duration::from_secs(u32::MAX as u64));
    }
}
