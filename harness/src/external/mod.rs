//! Planners as processes. `--external NAME=COMMAND` runs COMMAND as a child that speaks
//! protocol version 1 of `docs/external-planners.md`: line-delimited JSON on stdin/stdout
//! (`hello`, `prepare`, `query`, `bye`). An [`ExternalPlanner`] wraps it as a [`Planner`]:
//! every `prepare` starts a fresh child for the world, and the prepared state asks it the
//! queries. A malformed reply is `failed` with reason `protocol_error`, a child that exits is
//! `crashed`, and a child silent past its reply limit is killed with its process group.

mod child;

use std::collections::HashSet;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use planners::{Anytime, Counters, Outcome, Planner, Precision, Prepared, QueryResult};
use scenarios::{Point, World};
use serde_json::{Value, json};

use crate::Error;
use child::ChildProcess;
pub use child::{Fault, MAX_LINE_BYTES, kill_all};

/// The protocol version this harness speaks.
pub const PROTOCOL: u64 = 1;

/// The longest a reason name from a planner may be.
const MAX_REASON_LEN: usize = 64;

/// `NAME=COMMAND` from the command line or a config, before the command is started.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExternalSpec {
    /// The name its records carry.
    pub name: String,
    /// The command, split like a POSIX shell splits it (quotes, backslashes).
    pub argv: Vec<String>,
}

impl ExternalSpec {
    /// Parses `NAME=COMMAND`: NAME is 1 to 64 characters of `[A-Za-z0-9_.+-]`, COMMAND a
    /// non-empty shell word list. The error names the field `external` (callers rename it to
    /// the flag or the config entry).
    pub fn parse(text: &str) -> Result<ExternalSpec, Error> {
        let bad = |message: String| Error::config("external", message);
        let (name, command) = text
            .split_once('=')
            .ok_or_else(|| bad(format!("expected NAME=COMMAND, got `{text}`")))?;
        let name = name.trim();
        crate::registry::check_name(name).map_err(bad)?;
        let argv = shlex::split(command)
            .filter(|a| !a.is_empty())
            .ok_or_else(|| {
                bad(format!(
                    "{name}: the command `{command}` is empty or badly quoted"
                ))
            })?;
        Ok(ExternalSpec {
            name: name.to_string(),
            argv,
        })
    }
}

/// What a planner says of itself in its `hello`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Hello {
    /// The name it gives itself (informational; records use the NAME of `--external`).
    pub name: String,
    /// `f64` or `f32`: the precision its coordinates are computed in.
    pub precision: String,
}

/// A planner run as a child process.
pub struct ExternalPlanner {
    name: &'static str,
    argv: Arc<[String]>,
    hello: Hello,
    reply_limit: Duration,
    config: String,
    base_seed: Option<u64>,
}

impl ExternalPlanner {
    /// Starts the command once to check that it answers `hello` with protocol 1 within
    /// `reply_limit`, then lets it go. `reply_limit` also bounds every later reply: a child
    /// silent for longer is killed (the harness's own time limit should be shorter).
    pub fn probe(spec: &ExternalSpec, reply_limit: Duration) -> Result<ExternalPlanner, Error> {
        let mut child = ChildProcess::spawn(&spec.argv).map_err(|e| {
            Error::usage(format!(
                "{}: cannot start `{}`: {e}",
                spec.name,
                spec.argv.join(" ")
            ))
        })?;
        let hello = handshake(&mut child, reply_limit).map_err(|f| {
            Error::usage(format!(
                "{}: `{}` did not answer hello: {}",
                spec.name,
                spec.argv.join(" "),
                describe(&f)
            ))
        })?;
        Ok(ExternalPlanner {
            name: intern(&spec.name),
            argv: spec.argv.clone().into(),
            hello,
            reply_limit,
            config: String::new(),
            base_seed: None,
        })
    }

    /// The planner with `config` as its recorded settings (`planner_config`).
    pub fn with_config(mut self, config: String) -> ExternalPlanner {
        self.config = config;
        self
    }

    /// The planner as a randomised one: run `k` of a sweep's repeats starts its command with
    /// the extra argument `seed=S`, S = `base_seed + k` ([`Planner::seeded`]).
    pub fn randomised(mut self, base_seed: u64) -> ExternalPlanner {
        self.base_seed = Some(base_seed);
        self
    }

    /// What the planner said of itself.
    pub fn hello(&self) -> &Hello {
        &self.hello
    }
}

impl Planner for ExternalPlanner {
    fn name(&self) -> &'static str {
        self.name
    }

    fn precision(&self) -> Precision {
        match self.hello.precision.as_str() {
            "f32" => Precision::F32,
            _ => Precision::F64,
        }
    }

    fn config(&self) -> String {
        self.config.clone()
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        match Session::start(self.name, &self.argv, world, self.reply_limit) {
            Ok(session) => Box::new(session),
            Err(fault) => {
                warn_once(self.name, &fault);
                Box::new(Broken(fault_reason(&fault)))
            }
        }
    }

    fn seeded(&self, run: u32) -> Option<(u64, Arc<dyn Planner>)> {
        let seed = self.base_seed?.saturating_add(u64::from(run));
        let mut argv = self.argv.to_vec();
        argv.push(format!("seed={seed}"));
        let copy = ExternalPlanner {
            name: self.name,
            argv: argv.into(),
            hello: self.hello.clone(),
            reply_limit: self.reply_limit,
            config: self.config.clone(),
            base_seed: None,
        };
        Some((seed, Arc::new(copy)))
    }
}

/// A child prepared for one world. After a fault the child is gone (killed with its group),
/// and the next query starts and prepares a fresh one, so every query is judged on its own.
struct Session {
    /// The planner's name, for [`warn_once`].
    name: &'static str,
    argv: Arc<[String]>,
    world: Value,
    child: Option<ChildProcess>,
    reply_limit: Duration,
    prepare_ns: Option<u64>,
    query_ns: Option<u64>,
    anytime: Option<Anytime>,
}

impl Session {
    fn start(
        name: &'static str,
        argv: &Arc<[String]>,
        world: &World,
        reply_limit: Duration,
    ) -> Result<Session, Fault> {
        let mut session = Session {
            name,
            argv: argv.clone(),
            world: world_json(world),
            child: None,
            reply_limit,
            prepare_ns: None,
            query_ns: None,
            anytime: None,
        };
        session.restart()?;
        Ok(session)
    }

    /// Starts a child, says hello and prepares the world.
    fn restart(&mut self) -> Result<(), Fault> {
        self.child = None;
        let mut child = ChildProcess::spawn(&self.argv)
            .map_err(|e| Fault::Crashed(format!("cannot start: {e}")))?;
        handshake(&mut child, self.reply_limit)?;
        child.send(&json!({"type": "prepare", "world": self.world}))?;
        let reply = child.receive(self.reply_limit)?;
        expect_type(&reply, "prepared")?;
        self.prepare_ns = optional_ns(&reply, "prepare_ns")?;
        self.child = Some(child);
        Ok(())
    }

    fn ask(&mut self, start: Point, goal: Point) -> Result<QueryResult, Fault> {
        if self.child.is_none() {
            self.restart()?;
        }
        let child = self.child.as_mut().ok_or(Fault::Silent)?;
        child.send(&json!({
            "type": "query",
            "start": [start.x, start.y],
            "goal": [goal.x, goal.y],
        }))?;
        let reply = child.receive(self.reply_limit)?;
        self.query_ns = optional_ns(&reply, "query_ns")?;
        self.anytime = anytime(&reply)?;
        let outcome = match reply_type(&reply)? {
            "path" => Outcome::Path(waypoints(&reply)?),
            "no_path" => Outcome::NoPath,
            "failed" => Outcome::Failed(reason(&reply)?),
            other => {
                return Err(Fault::Protocol(format!(
                    "expected path, no_path or failed, got `{other}`"
                )));
            }
        };
        Ok(QueryResult {
            outcome,
            counters: counters(&reply)?,
        })
    }
}

impl Prepared for Session {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        match self.ask(start, goal) {
            Ok(result) => result,
            Err(fault) => {
                warn_once(self.name, &fault);
                self.child = None;
                self.query_ns = None;
                self.anytime = None;
                failed(fault_reason(&fault))
            }
        }
    }

    fn own_prepare_ns(&self) -> Option<u64> {
        self.prepare_ns
    }

    fn own_query_ns(&self) -> Option<u64> {
        self.query_ns
    }

    fn own_anytime(&self) -> Option<Anytime> {
        self.anytime.clone()
    }
}

/// A child that could not be prepared: every query fails with the reason.
struct Broken(&'static str);

impl Prepared for Broken {
    fn query(&mut self, _start: Point, _goal: Point) -> QueryResult {
        failed(self.0)
    }
}

fn failed(why: &'static str) -> QueryResult {
    QueryResult {
        outcome: Outcome::Failed(why),
        counters: Counters::default(),
    }
}

/// The reason a fault is recorded with.
fn fault_reason(fault: &Fault) -> &'static str {
    match fault {
        Fault::Crashed(_) => "crashed",
        Fault::Protocol(_) => "protocol_error",
        Fault::Silent => "no_reply",
    }
}

/// Prints what went wrong the first time planner `name` has a fault of a kind (its runs keep
/// only the reason, such as `protocol_error`): the detail a planner's author needs to fix it.
fn warn_once(name: &'static str, fault: &Fault) {
    static SEEN: Mutex<Option<HashSet<(&'static str, &'static str)>>> = Mutex::new(None);
    let reason = fault_reason(fault);
    let mut guard = SEEN.lock().unwrap_or_else(|p| p.into_inner());
    if guard
        .get_or_insert_with(HashSet::new)
        .insert((name, reason))
    {
        eprintln!(
            "pathbench: warning: external planner {name}: {reason}: {}; later {reason} runs of \
             {name} are recorded without this detail",
            describe(fault)
        );
    }
}

fn describe(fault: &Fault) -> String {
    match fault {
        Fault::Crashed(why) | Fault::Protocol(why) => why.clone(),
        Fault::Silent => "no reply in time".into(),
    }
}

fn handshake(child: &mut ChildProcess, limit: Duration) -> Result<Hello, Fault> {
    child.send(&json!({"type": "hello", "protocol": PROTOCOL}))?;
    let reply = child.receive(limit)?;
    expect_type(&reply, "hello")?;
    let protocol = reply["protocol"].as_u64();
    if protocol != Some(PROTOCOL) {
        return Err(Fault::Protocol(format!(
            "it speaks protocol {}, the harness speaks {PROTOCOL}",
            reply["protocol"]
        )));
    }
    let precision = match reply.get("precision").and_then(Value::as_str) {
        None => "f64",
        Some(p @ ("f64" | "f32")) => p,
        Some(other) => {
            return Err(Fault::Protocol(format!(
                "precision must be f64 or f32, got `{other}`"
            )));
        }
    };
    Ok(Hello {
        name: reply["name"].as_str().unwrap_or_default().to_string(),
        precision: precision.to_string(),
    })
}

fn reply_type(reply: &Value) -> Result<&str, Fault> {
    reply["type"]
        .as_str()
        .ok_or_else(|| Fault::Protocol("a reply without a string `type`".into()))
}

fn expect_type(reply: &Value, want: &str) -> Result<(), Fault> {
    match reply_type(reply)? {
        t if t == want => Ok(()),
        "failed" => Err(Fault::Protocol(format!(
            "it failed instead of `{want}`: {}",
            reply["reason"]
        ))),
        other => Err(Fault::Protocol(format!("expected `{want}`, got `{other}`"))),
    }
}

fn optional_ns(reply: &Value, key: &str) -> Result<Option<u64>, Fault> {
    match reply.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(v) => v
            .as_u64()
            .map(Some)
            .ok_or_else(|| Fault::Protocol(format!("`{key}` must be a non-negative integer"))),
    }
}

fn waypoints(reply: &Value) -> Result<Vec<Point>, Fault> {
    let bad = || Fault::Protocol("`waypoints` must be a non-empty array of [x, y] numbers".into());
    let list = reply["waypoints"].as_array().ok_or_else(bad)?;
    if list.is_empty() {
        return Err(bad());
    }
    list.iter()
        .map(|p| match p.as_array().map(Vec::as_slice) {
            Some([x, y]) => Ok(Point::new(
                x.as_f64().ok_or_else(bad)?,
                y.as_f64().ok_or_else(bad)?,
            )),
            _ => Err(bad()),
        })
        .collect()
}

fn reason(reply: &Value) -> Result<&'static str, Fault> {
    let text = reply["reason"].as_str().unwrap_or("");
    let ok = !text.is_empty()
        && text.len() <= MAX_REASON_LEN
        && text
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
    if !ok {
        return Err(Fault::Protocol(format!(
            "`reason` must be 1 to {MAX_REASON_LEN} characters of snake_case, got {}",
            reply["reason"]
        )));
    }
    Ok(intern(text))
}

/// The optional anytime keys of a reply: `time_first_ns` (a non-negative integer) and
/// `progress` (`[[seconds, best cost], ...]`, finite numbers, times not decreasing); `None`
/// when it has neither.
fn anytime(reply: &Value) -> Result<Option<Anytime>, Fault> {
    let first_ns = optional_ns(reply, "time_first_ns")?;
    let bad = || Fault::Protocol("`progress` must be an array of [seconds, cost] numbers".into());
    let progress = match reply.get("progress") {
        None | Some(Value::Null) => Vec::new(),
        Some(v) => {
            let list = v.as_array().ok_or_else(bad)?;
            let mut out: Vec<(f64, f64)> = Vec::with_capacity(list.len());
            for p in list {
                let (t, c) = match p.as_array().map(Vec::as_slice) {
                    Some([t, c]) => (t.as_f64().ok_or_else(bad)?, c.as_f64().ok_or_else(bad)?),
                    _ => return Err(bad()),
                };
                let earlier = out.last().is_some_and(|&(t0, _)| t < t0);
                if !t.is_finite() || !c.is_finite() || t < 0.0 || earlier {
                    return Err(bad());
                }
                out.push((t, c));
            }
            out
        }
    };
    if first_ns.is_none() && progress.is_empty() {
        return Ok(None);
    }
    Ok(Some(Anytime { first_ns, progress }))
}

/// The counters a reply names; unknown names are ignored, a non-integer value is a fault.
fn counters(reply: &Value) -> Result<Counters, Fault> {
    let mut c = Counters::default();
    let Some(map) = reply.get("counters") else {
        return Ok(c);
    };
    let map = map
        .as_object()
        .ok_or_else(|| Fault::Protocol("`counters` must be an object".into()))?;
    for (key, value) in map {
        let slot = match key.as_str() {
            "expansions" => &mut c.expansions,
            "segment_checks" => &mut c.segment_checks,
            "obstacles_handled" => &mut c.obstacles_handled,
            "corner_points" => &mut c.corner_points,
            "cells_walked" => &mut c.cells_walked,
            "fallbacks" => &mut c.fallbacks,
            _ => continue,
        };
        *slot = value.as_u64().ok_or_else(|| {
            Fault::Protocol(format!("counter `{key}` must be a non-negative integer"))
        })?;
    }
    Ok(c)
}

/// The world as the scenario file's world object.
pub fn world_json(world: &World) -> Value {
    let ring = |r: &[Point]| r.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>();
    let obstacles: Vec<Value> = world
        .obstacles()
        .iter()
        .map(|ob| {
            json!({
                "vertices": ring(ob.outer()),
                "holes": ob.holes().iter().map(|h| ring(h)).collect::<Vec<_>>(),
            })
        })
        .collect();
    json!({
        "width": world.width(),
        "height": world.height(),
        "cell_size": world.cell_size(),
        "obstacles": obstacles,
    })
}

/// A `'static` copy of `text`, shared between calls: planner names and the reasons planners
/// send are few and live for the whole run.
fn intern(text: &str) -> &'static str {
    static NAMES: Mutex<Option<HashSet<&'static str>>> = Mutex::new(None);
    let mut guard = NAMES.lock().unwrap_or_else(|p| p.into_inner());
    let set = guard.get_or_insert_with(HashSet::new);
    if let Some(&known) = set.get(text) {
        return known;
    }
    let leaked: &'static str = Box::leak(text.to_string().into_boxed_str());
    set.insert(leaked);
    leaked
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_split_like_a_shell() {
        let s = ExternalSpec::parse("line=python3 'my dir/p.py' --fast").unwrap();
        assert_eq!(s.name, "line");
        assert_eq!(s.argv, ["python3", "my dir/p.py", "--fast"]);
        for bad in ["line", "=python3", "a b=x", "x=", "x='open"] {
            assert!(ExternalSpec::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn replies_are_checked() {
        let path = json!({"type": "path", "waypoints": [[0, 0], [1.5, 2]]});
        assert_eq!(waypoints(&path).unwrap()[1], Point::new(1.5, 2.0));
        for bad in [
            json!({}),
            json!({"waypoints": []}),
            json!({"waypoints": [[1]]}),
        ] {
            assert!(waypoints(&bad).is_err(), "{bad}");
        }
        assert_eq!(
            reason(&json!({"reason": "local_minimum"})).unwrap(),
            "local_minimum"
        );
        assert!(reason(&json!({"reason": "Bad Reason"})).is_err());
        let c = counters(&json!({"counters": {"expansions": 7, "other": 1}})).unwrap();
        assert_eq!(c.expansions, 7);
        assert!(counters(&json!({"counters": {"expansions": -1}})).is_err());
    }

    #[test]
    fn anytime_keys_are_read_and_checked() {
        let reply = json!({"time_first_ns": 5, "progress": [[0.1, 3.0], [0.2, 2.5]]});
        let a = anytime(&reply).unwrap().unwrap();
        assert_eq!(a.first_ns, Some(5));
        assert_eq!(a.progress, [(0.1, 3.0), (0.2, 2.5)]);
        assert_eq!(anytime(&json!({})).unwrap(), None);
        for bad in [
            json!({"progress": [[0.2, 1.0], [0.1, 1.0]]}),
            json!({"progress": [[0.1]]}),
            json!({"progress": 3}),
            json!({"time_first_ns": -1}),
        ] {
            assert!(anytime(&bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn interned_names_are_shared() {
        assert!(std::ptr::eq(intern("abc"), intern("abc")));
    }
}
