//! Adversarial worlds near the triangular expansion's 1e-9 relative angular margin: zippers
//! (corridors between teeth whose apexes are slightly off one line), grids of near-unit
//! squares with corners moved by up to 4 d in a pattern, and with random corner jitter.
//! Offsets of about 5e-10..5e-8 once gave the expansion edges the pairwise build rejects
//! (cone boundaries drifted outwards through vertices within the margin); these tests, with
//! two minimal reproducers checked by exact orientations, keep that fixed.

use scenarios::{Obstacle, Point, World};

use super::adversarial::check_all;
use super::adversarial_gen::{jittered_grid, perturbed_grid, zipper_worlds};
use super::tea::same_rows;

/// Visibility along corridors between teeth whose apexes are 0..1e-7 off one line, outside
/// the offsets near the expansion's angular margin (see the next test).
#[test]
fn zipper_corridors_agree() {
    let worlds = zipper_worlds(&[0.0, 1e-15, 1e-13, 1e-11, 1e-10, 1e-8, 1e-7]);
    let n = worlds.len();
    check_all(worlds, 24, n);
}

/// Regression (extra edges before the fix of drifting cone boundaries): with apex offsets of 5e-10..5e-9 (relative to distances of 1 to 9, so
/// near the expansion's 1e-9 angular margin) the expansion adds edges the pairwise build
/// rejects; every difference seen is an extra edge, none a missing one.
#[test]
fn zipper_corridors_near_the_margin_agree() {
    let worlds = zipper_worlds(&[5e-10, 1e-9, 2e-9, 5e-9]);
    let n = worlds.len();
    check_all(worlds, 24, n);
}

/// Exact sign of the turn `p -> q -> r`.
fn side(p: Point, q: Point, r: Point) -> f64 {
    let c = |p: Point| robust::Coord { x: p.x, y: p.y };
    robust::orient2d(c(p), c(q), c(r))
}

/// True when segments `pq` and `cd` cross properly (exact orientations).
fn cross(p: Point, q: Point, c: Point, d: Point) -> bool {
    side(p, q, c) * side(p, q, d) < 0.0 && side(c, d, p) * side(c, d, q) < 0.0
}

/// In a `size x size` world of `obs`, asserts in this order that segment `ae` properly crosses an edge of `obs[blocker]`, that
/// the path planned from `s` to `t` crosses no obstacle edge, that the graph has no edge
/// `a-e` and that the graph rows equal the pairwise build's.
fn assert_blocked(
    size: f64,
    obs: Vec<Obstacle>,
    blocker: usize,
    (a, e): (Point, Point),
    (s, t): (Point, Point),
) {
    assert!(
        obs[blocker].edges().any(|(c, d)| cross(a, e, c, d)),
        "ae is free"
    );
    let world = World::new(size, size, 1., obs.clone()).unwrap();
    let mut g = planners::visgraph::VisGraphPrepared::new(&world);
    let out = planners::Prepared::query(&mut g, s, t).outcome;
    let planners::Outcome::Path(path) = &out else {
        panic!("{out:?}")
    };
    let crossing = |p: Point, q: Point| {
        obs.iter()
            .flat_map(|o| o.edges())
            .any(|(c, d)| cross(p, q, c, d))
    };
    assert!(
        !path.windows(2).any(|w| crossing(w[0], w[1])),
        "the path {path:?} crosses an obstacle edge"
    );
    let idx = |p: Point| g.nodes().iter().position(|n| n.pos == p).unwrap() as u32;
    let (ia, ie) = (idx(a), idx(e));
    assert!(
        g.neighbours(ia as usize).iter().all(|&(k, _)| k != ie),
        "the graph has the blocked edge {a:?} - {e:?}"
    );
    same_rows(&world).unwrap();
}

/// Regression (an extra edge before the fix of drifting cone boundaries), the smallest zipper found: the apexes A = (5.9, 5) and
/// E = (8.78, 5 - 1e-9) get an edge from the expansion, but segment AE passes 6.25e-10 below
/// the apex (7.7, 5) of a tooth and properly crosses both its sides (exact orientations);
/// the query (5, 4.5) -> (9.5, 4.5) returns the path through A and E.
#[test]
fn minimal_zipper_has_no_edge_through_a_tooth() {
    let tooth = |x0: f64, x1: f64, apex: (f64, f64)| {
        let v = [(x0, 4.0), (x1, 4.0), apex];
        Obstacle::new(v.iter().map(|&(x, y)| Point::new(x, y)).collect()).unwrap()
    };
    let teeth = vec![
        tooth(5.81, 5.989999999999999, (5.8999999999999995, 5.0)),
        tooth(
            7.609999999999999,
            7.789999999999999,
            (7.699999999999999, 5.0),
        ),
        tooth(
            7.969999999999999,
            8.149999999999999,
            (8.059999999999999, 4.999999998),
        ),
        tooth(8.33, 8.51, (8.42, 4.999999996)),
        tooth(8.69, 8.87, (8.78, 4.999999999)),
    ];
    let ae = (teeth[0].outer()[2], teeth[4].outer()[2]);
    assert_blocked(
        10.0,
        teeth,
        1,
        ae,
        (Point::new(5.0, 4.5), Point::new(9.5, 4.5)),
    );
}

/// Regression (an extra edge before the fix of drifting cone boundaries), four near-unit squares in one column (from `perturbed_grid(3e-9, 3)`):
/// the expansion links P = (20.000000009, 1) and Q = (20.000000009, 11), but the vertical
/// segment PQ properly crosses the right side of the second square, which runs from x =
/// 20.000000012 to 20.000000006.
#[test]
fn minimal_column_has_no_edge_through_a_square() {
    let quad = |v: [(f64, f64); 4]| {
        Obstacle::new(v.iter().map(|&(x, y)| Point::new(x, y)).collect()).unwrap()
    };
    let column = vec![
        quad([
            (19.0, 1.000000006),
            (20.000000009, 1.0),
            (20.000000009, 2.000000012),
            (19.000000006, 2.000000012),
        ]),
        quad([
            (19.0, 7.000000012),
            (20.000000012, 7.000000006),
            (20.000000006, 8.000000009),
            (19.000000006, 8.000000009),
        ]),
        quad([
            (19.0, 9.000000009),
            (20.000000003, 9.000000003),
            (20.0, 10.000000003),
            (19.000000006, 10.000000003),
        ]),
        quad([
            (19.0, 11.000000006),
            (20.000000009, 11.0),
            (20.000000009, 12.000000012),
            (19.000000006, 12.000000012),
        ]),
    ];
    let pq = (
        Point::new(20.000000009, 1.0),
        Point::new(20.000000009, 11.0),
    );
    assert_blocked(
        22.0,
        column,
        1,
        pq,
        (Point::new(19.5, 0.5), Point::new(19.5, 12.5)),
    );
}

/// Grids of near-unit squares whose corners are moved by 0..4 `d` (a pattern of period 5),
/// outside the offsets near the margin.
#[test]
fn perturbed_grids_agree() {
    let worlds = [0.0, 1e-12, 1e-10, 3e-10, 1e-8, 1e-7]
        .iter()
        .flat_map(|&d| [3, 7].map(|m| (format!("grid d {d:e} m {m}"), perturbed_grid(d, m))))
        .collect::<Vec<_>>();
    let n = worlds.len();
    check_all(worlds, 12, n);
}

/// Regression (extra edges before the fix of drifting cone boundaries): the same grids with offsets 3e-9 get extra (blocked) edges.
#[test]
fn perturbed_grids_near_the_margin_agree() {
    let worlds = [3, 7].map(|m| (format!("grid d 3e-9 m {m}"), perturbed_grid(3e-9, m)));
    check_all(worlds.to_vec(), 12, 2);
}

/// Grids of unit squares with every corner moved by a uniform random offset in `[-d, d]`
/// per axis, outside the offsets near the margin.
#[test]
fn jittered_grids_agree() {
    let worlds = [1e-12, 1e-10, 3e-10, 1e-6, 1e-5]
        .iter()
        .flat_map(|&d| (0..4).map(move |s| (format!("jitter {d:e} seed {s}"), jittered_grid(d, s))))
        .collect::<Vec<_>>();
    let n = worlds.len();
    check_all(worlds, 8, n);
}

/// Regression (extra edges before the fix of drifting cone boundaries): jitter of 3e-9..3e-8 gives extra (blocked) edges in most worlds (7, 10
/// and 7 of 10 seeds at 3e-9, 1e-8, 3e-8 in a sweep; 1 of 10 at 1e-7; none missing).
#[test]
fn jittered_grids_near_the_margin_agree() {
    let worlds = [3e-9, 1e-8, 3e-8]
        .iter()
        .flat_map(|&d| (0..4).map(move |s| (format!("jitter {d:e} seed {s}"), jittered_grid(d, s))))
        .collect::<Vec<_>>();
    let n = worlds.len();
    check_all(worlds, 8, n);
}
