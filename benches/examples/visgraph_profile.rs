//! A plain driver for profiling `visgraph` under callgrind (criterion's loop hides the call
//! counts): `visgraph_profile build|query fast|reference N REPS` builds the bench fixture of
//! N rectangles and runs `prepare` REPS times, or prepares once and runs REPS queries cycling
//! through the fixture's 32 pairs. `visgraph_profile peers fast|reference|polyanya SEED REPS`
//! prepares the peers' reference map of that seed REPS times instead.
//! `visgraph_profile fig14 fast|reference SEED REPS` prepares fig14's densest map (100 `mixed`
//! obstacles on 100 x 100) of that seed REPS times.

use std::hint::black_box;

use benches::visgraph_fixture::{fig14, fixture};
use planners::{Planner, VisGraph};
use visgraph_reference::ReferenceVisGraph;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |k: usize, d: &str| args.get(k).cloned().unwrap_or_else(|| d.to_string());
    let planner: &dyn Planner = if arg(2, "fast") == "reference" {
        &ReferenceVisGraph
    } else {
        &VisGraph
    };
    let n: usize = arg(3, "200").parse().unwrap_or(200);
    let reps: usize = arg(4, "20").parse().unwrap_or(20);
    if arg(1, "build") == "peers" {
        let world = benches::reference_map(n as u64, 32).world;
        #[cfg(feature = "peers")]
        let planner: &dyn Planner = if arg(2, "fast") == "polyanya" {
            &planners::Polyanya
        } else {
            planner
        };
        for _ in 0..reps {
            black_box(planner.prepare(black_box(&world)));
        }
        return;
    }
    if arg(1, "build") == "fig14" {
        let (world, _) = fig14(n as u64);
        for _ in 0..reps {
            black_box(planner.prepare(black_box(&world)));
        }
        return;
    }
    let (world, queries) = fixture(n, 7 + n as u64);
    if arg(1, "build") == "stats" {
        let p = planners::visgraph::VisGraphPrepared::new(&world);
        println!("{} nodes, {} edges", p.nodes().len(), p.edge_count());
    } else if arg(1, "build") == "build" {
        for _ in 0..reps {
            black_box(planner.prepare(black_box(&world)));
        }
    } else {
        let mut prepared = planner.prepare(&world);
        let (mut expansions, mut checks) = (0, 0);
        for k in 0..reps {
            let (s, g) = queries[k % queries.len()];
            let r = prepared.query(s, g);
            expansions += r.counters.expansions;
            checks += r.counters.segment_checks;
        }
        println!("{reps} queries: {expansions} expansions, {checks} segment checks");
    }
}
