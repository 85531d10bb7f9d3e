//! Criterion benches of `heightmap` and `heightmap+`: prepare (rasterise + height map) and query,
//! at 10, 50, 100 and 200 random rectangles on 100 x 100 and 500 x 500 grids (cell 1).
//! `rasterise` and `height_map` split the prepare time of `heightmap` into its two main parts.
//! A query bench cycles through up to 16 queries the grid can solve (start and goal in one
//! free-space component, drawn from 256 generated queries on the same seeded world), one query
//! per iteration; dense maps where fewer are solvable use what there is, and maps with none use
//! the unsolvable ones (then every query is a prompt `NoPath`).

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use planners::heightmap::HeightMap;
use planners::{HeightMapPlanner, HeightMapPlusPlanner, Outcome, Planner};
use scenarios::Scenario;
use scenarios::generators::{Family, GenParams, generate};
use std::hint::black_box;
use std::time::Duration;

const COUNTS: [usize; 4] = [10, 50, 100, 200];
const SIZES: [f64; 2] = [100.0, 500.0];
const QUERIES: usize = 16;

fn scenario(size: f64, obstacles: usize) -> Scenario {
    let mut params = GenParams::new(Family::Rectangles, obstacles, 7);
    params.width = size;
    params.height = size;
    params.queries = 256;
    let mut sc = generate(&params).expect("rectangles scenario");
    let mut prepared = HeightMapPlusPlanner.prepare(&sc.world);
    let solvable: Vec<_> = (sc.queries.iter())
        .filter(|q| prepared.query(q.start, q.goal).outcome != Outcome::NoPath)
        .take(QUERIES)
        .cloned()
        .collect();
    eprintln!(
        "{size} x {size}, {obstacles} obstacles: {} solvable queries",
        solvable.len()
    );
    if solvable.is_empty() {
        sc.queries.truncate(QUERIES);
    } else {
        sc.queries = solvable;
    }
    sc
}

fn benches(c: &mut Criterion) {
    let planners: [&dyn Planner; 2] = [&HeightMapPlanner, &HeightMapPlusPlanner];
    for size in SIZES {
        for n in COUNTS {
            let sc = scenario(size, n);
            let id = format!("{size}x{size}/n{n}");
            let mut g = c.benchmark_group("heightmap");
            let grid = scenarios::rasterise(&sc.world);
            g.bench_with_input(BenchmarkId::new("rasterise", &id), &sc, |b, sc| {
                b.iter(|| scenarios::rasterise(black_box(&sc.world)))
            });
            g.bench_with_input(BenchmarkId::new("height_map", &id), &grid, |b, grid| {
                b.iter(|| HeightMap::build(black_box(grid)))
            });
            for planner in planners {
                let name = format!("prepare/{}", planner.name());
                g.bench_with_input(BenchmarkId::new(name, &id), &sc, |b, sc| {
                    b.iter(|| planner.prepare(black_box(&sc.world)))
                });
                let mut prepared = planner.prepare(&sc.world);
                let mut k = 0;
                let name = format!("query/{}", planner.name());
                g.bench_with_input(BenchmarkId::new(name, &id), &sc, |b, sc| {
                    b.iter(|| {
                        let q = &sc.queries[k % sc.queries.len()];
                        k += 1;
                        prepared.query(black_box(q.start), black_box(q.goal))
                    })
                });
            }
            g.finish();
        }
    }
}

criterion_group! {
    name = heightmap;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = benches
}
criterion_main!(heightmap);
