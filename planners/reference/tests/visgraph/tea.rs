//! The triangular-expansion build (`visgraph_tea`) against the pairwise build
//! (`visgraph_build`): the same nodes and the same graph rows, neighbour for neighbour and bit
//! for bit, on seeded rectangle worlds (float and integer-snapped, touching), the peers'
//! separated rectangles, every generator family, small degenerate integer worlds and
//! overlapping fields, whose crossing edges the mesh cuts where the crossing point is exact.

use planners::reference_support::Mesh;
use planners::reference_support::Visibility;
use planners::reference_support::convex_nodes;
use planners::reference_support::{build_rows, compress};
use planners::reference_support::{mesh_nodes, tea_pairs};
use proptest::prelude::*;
use scenarios::World;
use scenarios::generators::{Family, GenParams, generate};

use super::overlapping::warehouse;
use super::reference::{obstacle, rectangles};

/// `Ok(true)` when the triangular expansion ran (on the mesh with its exact crossings cut) and
/// gave the pairwise build's rows, `Ok(false)` when the world needs the pairwise build, `Err`
/// on any difference.
pub fn same_rows(world: &World) -> Result<bool, String> {
    let mut vis = Visibility::new(world);
    let nodes = convex_nodes(world, &mut vis);
    let Some(mesh) = Mesh::cutting_crossings(world) else {
        return Ok(false);
    };
    if !mesh.split {
        let fast = mesh_nodes(world, &mesh, &mut vis);
        if fast != nodes {
            let only = |a: &[planners::visgraph::Node], b: &[planners::visgraph::Node]| {
                a.iter()
                    .filter(|n| !b.contains(n))
                    .map(|n| n.pos)
                    .collect::<Vec<_>>()
            };
            return Err(format!(
                "the mesh's nodes differ from convex_nodes: only the mesh's {:?}, only \
                 convex_nodes' {:?}",
                only(&fast, &nodes),
                only(&nodes, &fast)
            ));
        }
    }
    let Some(pairs) = tea_pairs(&nodes, &mesh, &mut vis) else {
        return Ok(false);
    };
    let fast = compress(nodes.len(), &pairs);
    let plain = build_rows(&nodes, &mut vis);
    if fast.0 != plain.0 {
        let k = (0..nodes.len())
            .find(|&k| fast.0[k + 1] != plain.0[k + 1])
            .unwrap_or(0);
        return Err(format!(
            "row {k} at {:?}: expansion {:?}, pairwise {:?}",
            nodes[k].pos,
            &fast.1[fast.0[k] as usize..fast.0[k + 1] as usize],
            &plain.1[plain.0[k] as usize..plain.0[k + 1] as usize]
        ));
    }
    if fast.1 != plain.1 {
        return Err("same row sizes, different neighbours".into());
    }
    Ok(true)
}

#[test]
fn seeded_rectangle_worlds_give_the_pairwise_rows() {
    let mut expanded = 0;
    for k in 0..24u64 {
        let count = [10, 50, 100, 200][k as usize % 4];
        let (world, _) = rectangles(count, 0, 7000 + k, k % 2 == 1);
        expanded += same_rows(&world).unwrap_or_else(|e| panic!("seed {k}: {e}")) as usize;
    }
    assert!(expanded >= 12, "only {expanded} worlds used the expansion");
}

#[test]
fn separated_rectangles_and_families_give_the_pairwise_rows() {
    let mut expanded = 0;
    for fam in Family::ALL {
        for seed in 0..3 {
            let mut p = GenParams::new(fam, 60, seed);
            p.queries = 0;
            let Ok(sc) = generate(&p) else { continue };
            let used = same_rows(&sc.world).unwrap_or_else(|e| panic!("{}: {e}", sc.id));
            expanded += used as usize;
        }
    }
    assert!(expanded >= 3, "only {expanded} worlds used the expansion");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn small_degenerate_worlds_give_the_pairwise_rows(
        obs in proptest::collection::vec(obstacle(), 1..=10)
    ) {
        let world = World::new(12.0, 12.0, 1.0, obs.into_iter().flatten().collect()).unwrap();
        if let Err(e) = same_rows(&world) {
            prop_assert!(false, "{e}\nworld: {:?}", world.obstacles());
        }
    }

    #[test]
    fn random_rectangle_worlds_give_the_pairwise_rows(
        count in 1usize..=200, seed in any::<u64>(), snap in any::<bool>()
    ) {
        let (world, _) = rectangles(count, 0, seed, snap);
        if let Err(e) = same_rows(&world) {
            prop_assert!(false, "{count} rectangles, seed {seed}, snap {snap}: {e}");
        }
    }
}

/// Every side of the middle square carries another square's vertex (collinear contacts), so
/// the triangulation splits all four: its inside must still come out as material, and the
/// graph as the pairwise one.
#[test]
fn a_square_whose_sides_are_all_split_stays_material() {
    use scenarios::{Obstacle, Point};
    let sq = |x0: f64, y0: f64, x1: f64, y1: f64| Obstacle::rectangle(x0, y0, x1, y1).unwrap();
    let world = World::new(
        12.0,
        12.0,
        1.0,
        vec![
            sq(4.0, 4.0, 8.0, 8.0),
            sq(5.0, 2.0, 6.0, 4.0),
            sq(8.0, 5.0, 10.0, 6.0),
            sq(6.0, 8.0, 7.0, 10.0),
            sq(2.0, 6.0, 4.0, 7.0),
        ],
    )
    .unwrap();
    let mesh = Mesh::new(&world).expect("touching obstacles are meshed");
    assert!(mesh.split);
    let inside = Point::new(6.0, 6.0);
    for t in 1..mesh.tris.len() {
        let [a, b, c] = mesh.tris[t].map(|v| mesh.points[v as usize]);
        let g = Point::new((a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0);
        if (g - inside).abs().max() < 2.0 {
            assert!(
                !mesh.free[t],
                "triangle {t} inside the middle square is free"
            );
        }
    }
    assert_eq!(same_rows(&world), Ok(true));
}

/// The prepared graph (the expansion's compressed rows, as `prepare` builds them) on the
/// peers' reference maps (200 separated rectangles on 1000 x 1000, `benches::reference_map`)
/// and on more separated-rectangle worlds: row for row the pairwise build's.
#[test]
fn prepared_rows_on_the_peers_maps_are_the_pairwise_rows() {
    let worlds = (1..=3)
        .map(|seed| (200, 1000.0, seed))
        .chain((0..6).map(|seed| (80, 300.0, seed)));
    for (count, side, seed) in worlds {
        let mut p = GenParams::new(Family::SeparatedRectangles, count, seed);
        (p.width, p.height, p.queries, p.min_separation) = (side, side, 0, 0.0);
        let world = generate(&p).expect("separated rectangles fit").world;
        assert!(
            same_rows(&world).expect("the expansion's rows"),
            "seed {seed}: no mesh"
        );
        let prepared = planners::visgraph::VisGraphPrepared::new(&world);
        let mut vis = Visibility::new(&world);
        let nodes = convex_nodes(&world, &mut vis);
        let rows = build_rows(&nodes, &mut vis);
        assert_eq!(prepared.nodes(), &nodes[..], "seed {seed}");
        assert_eq!(prepared.edge_count(), rows.1.len() / 2, "seed {seed}");
        for k in 0..nodes.len() {
            let want = &rows.1[rows.0[k] as usize..rows.0[k + 1] as usize];
            assert_eq!(prepared.neighbours(k), want, "seed {seed}: row {k}");
        }
    }
}

/// Overlapping fields whose crossings are all exact (axis-parallel rectangles: warehouse-like
/// shelf blocks, the `rectangles` family, integer rectangles): meshed with their crossings cut,
/// with the pairwise build's rows; and the planner's expansion build gives the pairwise graph.
#[test]
fn overlapping_rectangle_fields_are_meshed_at_exact_crossings_with_the_pairwise_rows() {
    use planners::visgraph::{Build, VisGraphPrepared};
    let mut worlds = vec![warehouse(4, 6), warehouse(10, 20)];
    for (count, seed) in [(40, 1), (100, 2), (100, 3)] {
        let mut p = GenParams::new(Family::Rectangles, count, seed);
        p.queries = 0;
        worlds.push(generate(&p).expect("rectangles").world);
    }
    for seed in 0..4u64 {
        // Integer rectangles on 60 x 60, overlapping freely.
        let mut st = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        let mut r = |n: u64| {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            (st % n) as f64
        };
        let obstacles = (0..50)
            .map(|_| {
                let (x, y) = (r(55), r(55));
                scenarios::Obstacle::rectangle(x, y, x + 1. + r(5), y + 1. + r(5)).unwrap()
            })
            .collect();
        worlds.push(World::new(60.0, 60.0, 1.0, obstacles).unwrap());
    }
    for (k, world) in worlds.iter().enumerate() {
        assert!(Mesh::new(world).is_none(), "world {k} has no crossing");
        assert_eq!(same_rows(world), Ok(true), "world {k}");
        let fast = VisGraphPrepared::with_build(world, Build::Expansion);
        let plain = VisGraphPrepared::with_build(world, Build::Pairwise);
        assert_eq!(fast.nodes(), plain.nodes(), "world {k}");
        for n in 0..plain.nodes().len() {
            assert_eq!(
                fast.neighbours(n),
                plain.neighbours(n),
                "world {k}: row {n}"
            );
        }
    }
}

/// Fields of overlapping `mixed` obstacles (fig14's family: rotated polygons and circles, whose
/// crossings mostly have no exact point): meshed with the crossings cut at their rounded
/// points, with the pairwise build's rows; a world with a vertex near a rounded crossing point
/// is left to the pairwise build.
#[test]
fn overlapping_mixed_fields_are_meshed_at_rounded_crossings_with_the_pairwise_rows() {
    let mut meshed = 0;
    for (count, seed) in [(100, 1), (100, 2), (100, 3), (100, 4), (60, 5), (30, 6)] {
        let mut p = GenParams::new(Family::Mixed, count, seed);
        p.queries = 0;
        let world = generate(&p).expect("mixed").world;
        assert!(
            Mesh::new(&world).is_none(),
            "mixed {count}, seed {seed} has a crossing"
        );
        meshed += same_rows(&world).unwrap_or_else(|e| panic!("mixed {count}, seed {seed}: {e}"))
            as usize;
    }
    assert!(meshed >= 4, "only {meshed} worlds meshed");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Random overlapping fields of every family, their crossings cut exactly or at rounded
    /// points: whenever the expansion runs, its rows are the pairwise build's.
    #[test]
    fn random_overlapping_families_give_the_pairwise_rows(
        fam in 0..Family::ALL.len(), count in 5usize..=80, seed in any::<u64>()
    ) {
        let mut p = GenParams::new(Family::ALL[fam], count, seed);
        p.queries = 0;
        if let Ok(sc) = generate(&p)
            && let Err(e) = same_rows(&sc.world)
        {
            prop_assert!(false, "{}: {e}", sc.id);
        }
    }
}

/// A `traps` world whose trap mouth runs within 1e-15 of collinear with an arm's tip edge:
/// the sight line from one tip corner to the other leaves the first along the face boundary
/// of its star triangle, within the margin of the edge sector's boundary, and grazes the
/// vertex between. The expansion must follow that degenerate cone (and check the pair
/// exactly), giving the pairwise build's edge.
#[test]
fn a_sight_line_along_a_star_face_within_the_margin_is_followed() {
    let mut p = GenParams::new(Family::Traps, 6, 5431053026973087387);
    p.queries = 0;
    let world = generate(&p).expect("traps").world;
    assert_eq!(same_rows(&world), Ok(true));
}
