//! Criterion benches of `visgraph`: graph build (`prepare`) and one query, on 10, 50, 100 and
//! 200 random non-overlapping rectangles in a 1000 x 1000 workspace (seeded, built outside the
//! timed loops). Queries cycle through 32 fixed free start/goal pairs. The same groups run for
//! the frozen plain implementation (`visgraph-reference/...`), so one run gives the speed-up.
//! `visgraph/overlapping` times `visgraph`'s prepare and one query on two worlds of overlapping
//! obstacles: a warehouse-like map of 801 rectangles on 321 x 123 and fig14's densest map (100
//! `mixed` obstacles on 100 x 100); `prepare-expansion/...` and `prepare-pairwise/...` time each
//! graph build on them (the mesh cuts their crossing edges: at exact points on the warehouse,
//! mostly at rounded ones on fig14).

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::time::Duration;

use benches::visgraph_fixture::{fig14, fixture, warehouse};
use planners::visgraph::{Build, VisGraphPrepared};
use planners::{Planner, VisGraph};
use visgraph_reference::ReferenceVisGraph;

fn bench_planner(c: &mut Criterion, planner: &dyn Planner) {
    let mut build = c.benchmark_group(format!("{}/build", planner.name()));
    build.warm_up_time(Duration::from_secs(1));
    build.measurement_time(Duration::from_secs(3));
    for n in [10, 50, 100, 200] {
        let (world, _) = fixture(n, 7 + n as u64);
        build.bench_with_input(BenchmarkId::from_parameter(n), &world, |b, w| {
            b.iter(|| black_box(planner.prepare(black_box(w))))
        });
    }
    build.finish();
    let mut query = c.benchmark_group(format!("{}/query", planner.name()));
    query.warm_up_time(Duration::from_secs(1));
    query.measurement_time(Duration::from_secs(3));
    for n in [10, 50, 100, 200] {
        let (world, queries) = fixture(n, 7 + n as u64);
        let mut prepared = planner.prepare(&world);
        let mut k = 0;
        query.bench_function(BenchmarkId::from_parameter(n), |b| {
            b.iter(|| {
                let (s, g) = queries[k % queries.len()];
                k += 1;
                black_box(prepared.query(s, g))
            })
        });
    }
    query.finish();
}

fn overlapping(c: &mut Criterion) {
    let mut g = c.benchmark_group("visgraph/overlapping");
    g.warm_up_time(Duration::from_secs(1));
    g.measurement_time(Duration::from_secs(3));
    for (name, (world, queries)) in [("warehouse801", warehouse(3)), ("fig14_100", fig14(1))] {
        g.bench_function(format!("prepare/{name}"), |b| {
            b.iter(|| black_box(VisGraph.prepare(black_box(&world))))
        });
        for (label, build) in [
            ("expansion", Build::Expansion),
            ("pairwise", Build::Pairwise),
        ] {
            g.bench_function(format!("prepare-{label}/{name}"), |b| {
                b.iter(|| black_box(VisGraphPrepared::with_build(black_box(&world), build)))
            });
        }
        let mut prepared = VisGraph.prepare(&world);
        let mut k = 0;
        g.bench_function(format!("query/{name}"), |b| {
            b.iter(|| {
                let (s, t) = queries[k % queries.len()];
                k += 1;
                black_box(prepared.query(s, t))
            })
        });
    }
    g.finish();
}

fn bench_visgraph(c: &mut Criterion) {
    bench_planner(c, &VisGraph);
    bench_planner(c, &ReferenceVisGraph);
}

criterion_group!(benches, overlapping, bench_visgraph);
criterion_main!(benches);
