//! `potential` query time: the prepared field (EDT done) descending every scenario of
//! arena.map (as a traced polygon world), and one diagonal query on a 200 x 200 open world.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use planners::{Planner, PotentialField};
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
    group.bench_function("open200", |b| b.iter(|| black_box(prepared.query(s, g))));
    group.finish();
}

criterion_group!(benches, potential);
criterion_main!(benches);
