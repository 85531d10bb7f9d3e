//! Named edge cases of the free-space rule, each checked against the brute force as well.

use planners::Outcome;
use scenarios::{Obstacle, Point, World};

use crate::check_against_brute;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
    Obstacle::rectangle(x0, y0, x1, y1).unwrap()
}

fn world(obstacles: Vec<Obstacle>) -> World {
    World::new(10.0, 10.0, 1.0, obstacles).unwrap()
}

fn length(o: &Outcome) -> f64 {
    match o {
        Outcome::Path(p) => p.windows(2).map(|w| (w[1] - w[0]).norm()).sum(),
        other => panic!("expected a path, got {other:?}"),
    }
}

#[test]
fn touching_rectangles_seal_the_gap() {
    // Two rectangles meet at the corner (5, 5); the straight line through it is closed.
    let w = world(vec![rect(2., 2., 5., 5.), rect(5., 5., 8., 8.)]);
    let o = check_against_brute(&w, p(3., 7.), p(7., 3.)).unwrap();
    assert!(length(&o) > (p(3., 7.) - p(7., 3.)).norm() + 1e-6);
}

#[test]
fn rectangle_touching_the_border_seals_the_corridor() {
    // A wall from the bottom border up to y = 6 and a block from there to the top border.
    let w = world(vec![rect(4., 0., 5., 6.), rect(3., 6., 6., 10.)]);
    let o = check_against_brute(&w, p(1., 1.), p(8., 1.)).unwrap();
    assert_eq!(o, Outcome::NoPath);
    // Touching the top border at one corner point only also seals.
    let w = world(vec![rect(4., 0., 5., 10.)]);
    assert_eq!(
        check_against_brute(&w, p(1., 5.), p(8., 5.)).unwrap(),
        Outcome::NoPath
    );
}

#[test]
fn start_on_an_edge() {
    let w = world(vec![rect(3., 3., 7., 7.)]);
    let o = check_against_brute(&w, p(3., 5.), p(7., 5.)).unwrap();
    assert!((length(&o) - 8.0).abs() < 1e-9);
}

#[test]
fn start_at_a_convex_vertex() {
    let w = world(vec![rect(3., 3., 7., 7.)]);
    let o = check_against_brute(&w, p(3., 3.), p(7., 7.)).unwrap();
    assert!((length(&o) - 8.0).abs() < 1e-9);
}

#[test]
fn collinear_vertices() {
    // Three blocks in a row with corners on one line, and a vertex in the middle of an edge.
    let w = world(vec![
        rect(1., 4., 3., 6.),
        rect(4., 4., 6., 6.),
        rect(7., 4., 9., 6.),
    ]);
    let o = check_against_brute(&w, p(0., 6.), p(10., 6.)).unwrap();
    assert!((length(&o) - 10.0).abs() < 1e-9);
    let w = world(vec![rect(2., 2., 8., 4.), rect(4., 4., 6., 6.)]);
    check_against_brute(&w, p(1., 4.), p(9., 4.)).unwrap();
}

#[test]
fn ring_of_overlapping_obstacles_encloses_the_goal() {
    let ring = vec![
        rect(2., 2., 8., 3.5),
        rect(6.5, 2.5, 8., 8.),
        rect(2., 6.5, 7., 8.),
        rect(2., 3., 3.5, 7.),
    ];
    let o = check_against_brute(&world(ring), p(1., 1.), p(5., 5.)).unwrap();
    assert_eq!(o, Outcome::NoPath);
}

#[test]
fn obstacle_with_a_hole() {
    let outer = vec![p(1., 1.), p(9., 1.), p(9., 9.), p(1., 9.)];
    let hole = vec![p(3., 3.), p(3., 7.), p(5., 5.), p(7., 7.), p(7., 3.)];
    let ob = Obstacle::with_holes(outer, vec![hole]).unwrap();
    let w = world(vec![ob]);
    let o = check_against_brute(&w, p(3.5, 6.5), p(6.5, 6.5)).unwrap();
    assert!(length(&o) > 3.0 + 1e-6, "bends around the notch at (5, 5)");
    assert_eq!(
        check_against_brute(&w, p(4., 4.), p(0.5, 0.5)).unwrap(),
        Outcome::NoPath
    );
}
