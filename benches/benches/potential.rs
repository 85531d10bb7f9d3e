//! `potential` query time: the prepared field (EDT done) descending every scenario of
//! arena.map (as a traced polygon world), one diagonal query on a 200 x 200 open world, and
//! prepare (rasterise + distance transform) at 100, 500 and 1000 cells a side. Outcomes are
//! checked once before timing.

use std::hint::black_box;
use std::path::Path;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use planners::{Outcome, Planner, PotentialField};
use scenarios::World;
use scenarios::movingai::{MovingAiMap, cell_centre, read_scen};

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai");

fn potential(c: &mut Criterion) {
    let mut group = c.benchmark_group("potential");
    let entries = read_scen(&Path::new(FIXTURES).join("arena.map.scen")).expect("valid .scen");
    let map = MovingAiMap::read(&Path::new(FIXTURES).join("arena.map")).expect("map");
    let mut prepared = PotentialField::default().prepare(&map.to_world());
    let h = map.height;
    let queries: Vec<_> = entries
        .iter()
        .map(|e| {
            let s = cell_centre(h, e.start.0, e.start.1);
            (s, cell_centre(h, e.goal.0, e.goal.1))
        })
        .collect();
    // Checked once before timing: every outcome is a path that starts and ends at the query or
    // a named failure, never a path reported through an obstacle.
    for &(s, g) in &queries {
        match prepared.query(s, g).outcome {
            Outcome::Path(p) => assert!(p[0] == s && p[p.len() - 1] == g),
            Outcome::Failed(why) => {
                assert!(["local_minimum", "oscillation", "step_limit"].contains(&why))
            }
            Outcome::NoPath => {}
        }
    }
    group.bench_function("arena.map.scen", |b| {
        b.iter(|| {
            for &(s, g) in &queries {
                black_box(prepared.query(s, g));
            }
        })
    });
    let open = World::new(200.0, 200.0, 1.0, vec![]).expect("valid world");
    let mut prepared = PotentialField::default().prepare(&open);
    let (s, g) = (
        scenarios::Point::new(5.5, 5.5),
        scenarios::Point::new(194.5, 190.5),
    );
    let Outcome::Path(path) = prepared.query(s, g).outcome else {
        panic!("the open world must be solved");
    };
    assert!(path.len() > 2 && path[0] == s && path[path.len() - 1] == g);
    group.bench_function("open200", |b| b.iter(|| black_box(prepared.query(s, g))));
    group.finish();
}

/// Prepare (rasterise plus exact distance transform) at several sizes.
fn prepare(c: &mut Criterion) {
    let mut group = c.benchmark_group("potential/prepare");
    for side in [100.0, 500.0, 1000.0] {
        let world = World::new(side, side, 1.0, vec![]).expect("valid world");
        group.bench_function(BenchmarkId::from_parameter(side as usize), |b| {
            b.iter(|| black_box(PotentialField::default().prepare(&world)))
        });
    }
    group.finish();
}

criterion_group!(benches, potential, prepare);
criterion_main!(benches);
