//! How long the exact validation of a planner's paths takes beside the planner's own queries, on
//! one MovingAI map: each query runs once untimed and once timed, then its path goes through
//! what the runner does with a returned path (check within the budget, clearance, mean
//! clearance, penetration), timed apart.
//!
//! `cargo run --release -p harness --example validation_share -- MAP SCEN [PLANNER=astar]`

use std::time::Instant;

use harness::validate::{Validator, clearance, mean_clearance};
use planners::Outcome;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [map, scen, rest @ ..] = args.as_slice() else {
        eprintln!("usage: validation_share MAP SCEN [PLANNER=astar]");
        std::process::exit(2);
    };
    let name = rest.first().map_or("astar", String::as_str);
    let item = harness::sweep::movingai_item(
        map.as_ref(),
        scen.as_ref(),
        None,
        harness::config::Endpoints::Centres,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let planner = match harness::registry::resolve(name) {
        Some(Ok(p)) => p,
        _ => panic!("unknown planner {name}"),
    };
    let world = &item.scenario.world;
    let t0 = Instant::now();
    let validator = Validator::with_precision(world, planner.precision());
    let build_ns = t0.elapsed().as_nanos();
    let mut prepared = planner.prepare(world);
    let (mut query_ns, mut check_ns, mut paths) = (0u128, 0u128, 0usize);
    let mut parts = [0u128; 4];
    let mut digest = Digest::default();
    let mut free = Vec::new();
    for q in &item.scenario.queries {
        prepared.query(q.start, q.goal);
        let t = Instant::now();
        let r = prepared.query(q.start, q.goal);
        query_ns += t.elapsed().as_nanos();
        let Outcome::Path(p) = r.outcome else {
            continue;
        };
        let t = Instant::now();
        let verdict = validator.check_within_budget_keeping(&p, q.start, q.goal, &mut free);
        parts[0] += t.elapsed().as_nanos();
        let c = clearance(world, &validator, &p);
        parts[1] += t.elapsed().as_nanos();
        let m = mean_clearance(world, &validator, &p);
        parts[2] += t.elapsed().as_nanos();
        let d = validator.penetration_given(&p, &free);
        parts[3] += t.elapsed().as_nanos();
        check_ns += t.elapsed().as_nanos();
        digest.add(&format!("{verdict:?}"), [c, m, Some(d)]);
        paths += 1;
    }
    let ms = |ns: u128| ns as f64 * 1e-6;
    println!(
        "{name} on {map}: {} queries, {paths} paths, {} obstacles; queries {:.1} ms, validation \
         {:.1} ms ({:.1}% of query time), validator build {:.2} ms",
        item.scenario.queries.len(),
        world.obstacles().len(),
        ms(query_ns),
        ms(check_ns),
        100.0 * check_ns as f64 / query_ns as f64,
        ms(build_ns),
    );
    let p = [
        parts[0],
        parts[1] - parts[0],
        parts[2] - parts[1],
        parts[3] - parts[2],
    ];
    println!(
        "  check {:.1} ms, clearance {:.1} ms, mean clearance {:.1} ms, penetration {:.1} ms",
        ms(p[0]),
        ms(p[1]),
        ms(p[2]),
        ms(p[3])
    );
    println!("  results digest {:016x}", digest.0);
}

/// An FNV-1a hash of every path's verdict and the bits of its clearance, mean clearance and
/// penetration, so two builds can be checked to give the same values.
#[derive(Default)]
struct Digest(u64);

impl Digest {
    fn add(&mut self, verdict: &str, values: [Option<f64>; 3]) {
        let bits = values
            .iter()
            .flat_map(|v| v.map_or(u64::MAX, f64::to_bits).to_le_bytes());
        for byte in verdict.bytes().chain(bits) {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
    }
}
