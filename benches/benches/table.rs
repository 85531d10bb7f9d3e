//! The planner table: every catalogue planner's prepare and query time at three sizes of the
//! fig14 sweep (`mixed` obstacles on 100 x 100, cell 1: 10, 50 and 100 obstacles, seed 1), from
//! one criterion run. A query bench cycles through the map's 16 generated queries, one per
//! iteration, whatever their outcome (a planner's failures are part of its time). Times are the
//! bench thread's CPU time ([`benches::cpu_time`]), so a shared machine's load does not count.
//! `cargo bench -p benches --bench table`.

use std::hint::black_box;
use std::time::Duration;

use benches::cpu_time::CpuTime;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use planners::catalogue;
use scenarios::generators::{Family, GenParams, generate};

const COUNTS: [usize; 3] = [10, 50, 100];

fn table(c: &mut Criterion<CpuTime>) {
    for n in COUNTS {
        let mut params = GenParams::new(Family::Mixed, n, 1);
        params.queries = 16;
        let sc = generate(&params).expect("mixed obstacles on 100 x 100");
        let mut g = c.benchmark_group(format!("table/n{n}"));
        for entry in catalogue::entries() {
            let planner = entry.planner();
            g.bench_function(BenchmarkId::new("prepare", entry.name), |b| {
                b.iter(|| black_box(planner.prepare(black_box(&sc.world))))
            });
            let mut prepared = planner.prepare(&sc.world);
            let mut k = 0;
            g.bench_function(BenchmarkId::new("query", entry.name), |b| {
                b.iter(|| {
                    let q = &sc.queries[k % sc.queries.len()];
                    k += 1;
                    black_box(prepared.query(q.start, q.goal))
                })
            });
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .with_measurement(CpuTime::default())
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
    targets = table
}
criterion_main!(benches);
