//! Pins the height-map planners' behaviour on a fixed set of seeded scenarios: every query's
//! outcome (status, exact waypoints) and counters, and the raster itself, are folded into one
//! FNV-1a hash per scenario. The expected values were recorded from the code before the
//! rasteriser and height map were optimised, so a speed-up that changes a path, a
//! status or a counter fails here.

use planners::heightmap::HeightMap;
use planners::{HeightMapPlanner, HeightMapPlusPlanner, Outcome, Planner, QueryResult};
use scenarios::generators::{Family, GenParams, generate};
use scenarios::{Scenario, rasterise};

/// FNV-1a over bytes.
struct Fnv(u64);

impl Fnv {
    fn eat(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x100_0000_01b3);
        }
    }

    fn num(&mut self, x: u64) {
        self.eat(&x.to_le_bytes());
    }
}

fn fold(h: &mut Fnv, r: &QueryResult) {
    match &r.outcome {
        Outcome::Path(path) => {
            h.eat(b"path");
            h.num(path.len() as u64);
            for p in path {
                h.num(p.x.to_bits());
                h.num(p.y.to_bits());
            }
        }
        Outcome::NoPath => h.eat(b"nopath"),
        Outcome::Failed(reason) => {
            h.eat(b"failed");
            h.eat(reason.as_bytes());
        }
    }
    let k = &r.counters;
    for x in [
        k.expansions,
        k.segment_checks,
        k.obstacles_handled,
        k.corner_points,
        k.cells_walked,
    ] {
        h.num(x);
    }
}

/// Folds every region's box, type, size, peak and corner points into `h`.
fn fold_height_map(h: &mut Fnv, hm: &HeightMap) {
    h.num(hm.regions().len() as u64);
    for (r, reg) in hm.regions().iter().enumerate() {
        for x in [
            reg.imin,
            reg.imax,
            reg.jmin,
            reg.jmax,
            reg.cells,
            reg.max_height,
        ] {
            h.num(u64::from(x));
        }
        h.eat(format!("{:?}", reg.kind).as_bytes());
        h.num(reg.highest.x.to_bits());
        h.num(reg.highest.y.to_bits());
        for p in hm.corner_points(r) {
            h.num(p.x.to_bits());
            h.num(p.y.to_bits());
        }
    }
    for &l in hm.labels() {
        h.num(u64::from(l));
    }
}

/// The seeded scenarios: every family, two obstacle counts, two sizes and cell sizes.
fn scenarios() -> Vec<Scenario> {
    let mut out = Vec::new();
    for family in Family::ALL {
        for (obstacles, size, cell, seed) in [(12, 100.0, 1.0, 3), (40, 120.0, 0.7, 11)] {
            let mut params = GenParams::new(family, obstacles, seed);
            params.width = size;
            params.height = size;
            params.cell_size = cell;
            params.queries = 12;
            if let Ok(sc) = generate(&params) {
                out.push(sc);
            }
        }
    }
    out
}

/// `(scenario id, raster and height-map hash, heightmap hash, heightmap+ hash, paths, no-paths, failures)`.
fn summarise(sc: &Scenario) -> (String, u64, u64, u64, [u32; 3]) {
    let grid = rasterise(&sc.world);
    let mut g = Fnv(0xcbf2_9ce4_8422_2325);
    g.num(grid.cols() as u64);
    g.num(grid.rows() as u64);
    for &b in grid.cells() {
        g.eat(&[u8::from(b)]);
    }
    fold_height_map(&mut g, &HeightMap::build(&grid));
    let mut tally = [0u32; 3];
    let mut hashes = [0u64; 2];
    let planners: [&dyn Planner; 2] = [&HeightMapPlanner, &HeightMapPlusPlanner];
    for (n, planner) in planners.into_iter().enumerate() {
        let mut h = Fnv(0xcbf2_9ce4_8422_2325);
        let mut prepared = planner.prepare(&sc.world);
        for q in &sc.queries {
            let r = prepared.query(q.start, q.goal);
            if n == 0 {
                tally[match r.outcome {
                    Outcome::Path(_) => 0,
                    Outcome::NoPath => 1,
                    Outcome::Failed(_) => 2,
                }] += 1;
            }
            fold(&mut h, &r);
        }
        hashes[n] = h.0;
    }
    (sc.id.clone(), g.0, hashes[0], hashes[1], tally)
}

const EXPECTED: &[(&str, u64, u64, u64, [u32; 3])] = &[
    (
        "rectangles-n12-s3",
        0x7dbae15285cd3171,
        0xaae0fc4e30de633c,
        0xb3713b414566756b,
        [12, 0, 0],
    ),
    (
        "rectangles-n40-s11",
        0x5d70b489e06b1b40,
        0x4996be91ab2f42e1,
        0x29d68c10d68ae26a,
        [12, 0, 0],
    ),
    (
        "convex-n12-s3",
        0xf44424a400a2a516,
        0x490009a94e5ab57a,
        0xe3d5fa61d23aafda,
        [12, 0, 0],
    ),
    (
        "convex-n40-s11",
        0xa5c1afb621ae68fe,
        0x2cdd0e1275be1734,
        0x501670e3e4e79975,
        [12, 0, 0],
    ),
    (
        "circles-n12-s3",
        0x6a36003b73e43729,
        0x83814471b61c42cb,
        0x2389a673f6643474,
        [12, 0, 0],
    ),
    (
        "circles-n40-s11",
        0x8f4cecc16002a41b,
        0x7a4a1a9f42202286,
        0xe0c347e44c4ec2f5,
        [9, 0, 3],
    ),
    (
        "mixed-n12-s3",
        0xf71b143f0c40a2e3,
        0x3287657ba0e43fcc,
        0xc75d773d6fa96926,
        [12, 0, 0],
    ),
    (
        "mixed-n40-s11",
        0x7bf710e232efad7c,
        0xb1a84cbbfe5ca1b3,
        0x8b3b0648d7e31767,
        [12, 0, 0],
    ),
    (
        "types-n12-s3",
        0xe5c3850e02f3640f,
        0xb2ccab98847c706e,
        0x5c75f7bbd658694f,
        [12, 0, 0],
    ),
    (
        "types-n40-s11",
        0xcb44403733a45a48,
        0xa5a762a93b5bff3e,
        0x49b95d7e364e4721,
        [5, 0, 7],
    ),
    (
        "traps-n12-s3",
        0xaf2e8c7110926b65,
        0xf7b3874e36e4986e,
        0xb8b4f2b1b0aeed79,
        [12, 0, 0],
    ),
    (
        "traps-n40-s11",
        0x9dd4872c7073d1db,
        0xd30fa3a1a01bcc4d,
        0x1a27cde5fe8dda35,
        [12, 0, 0],
    ),
    (
        "irregular-n12-s3",
        0xf322d4db78577918,
        0xd915a0b88fae6177,
        0xa88b0b08f16270aa,
        [12, 0, 0],
    ),
    (
        "irregular-n40-s11",
        0xfffc50ee26153109,
        0x7995f2c5698ae10e,
        0x85692c86f8b33552,
        [10, 0, 2],
    ),
    (
        "one_on_the_way-n12-s3",
        0xcb648acdcab1504c,
        0x2df68cc9bdb9e3ff,
        0x580d03268f4841ee,
        [12, 0, 0],
    ),
    (
        "one_on_the_way-n40-s11",
        0x19d9d0c6de09441a,
        0x9fd5ac855d841ad9,
        0x5845e495925c4e4e,
        [12, 0, 0],
    ),
    (
        "mazes-n12-s3",
        0x92c71cf8c272a9e6,
        0x91756a31800d4f1c,
        0x2c5eca766a1c155b,
        [3, 0, 9],
    ),
    (
        "mazes-n40-s11",
        0x5b8043d2244914bd,
        0xb27caf852cdc3ca7,
        0x6da3f47dc267aef2,
        [0, 0, 12],
    ),
    (
        "separated_rectangles-n12-s3",
        0xe1f6295637ea63ed,
        0x53b31cb09a8dbfbc,
        0xf264963e112f63bb,
        [12, 0, 0],
    ),
    (
        "separated_rectangles-n40-s11",
        0xf1b30aa5f26b3f8d,
        0xcbd36d1da00f2b34,
        0xdf878f7b7f9ad43e,
        [12, 0, 0],
    ),
];

#[test]
fn outcomes_paths_and_counters_are_pinned() {
    let got: Vec<_> = scenarios().iter().map(summarise).collect();
    for row in &got {
        println!(
            "({:?}, {:#x}, {:#x}, {:#x}, {:?}),",
            row.0, row.1, row.2, row.3, row.4
        );
    }
    let expected: Vec<_> = (EXPECTED.iter())
        .map(|&(id, a, b, c, t)| (id.to_string(), a, b, c, t))
        .collect();
    assert_eq!(got, expected);
}
