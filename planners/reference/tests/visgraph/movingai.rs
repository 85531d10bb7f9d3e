//! Every MovingAI development-set scenario: the any-angle optimum never exceeds the octile
//! optimum of the `.scen` file (an 8-connected path through free cells is a valid polygon
//! path) nor falls below the straight line, and unreachable pairs give `NoPath`.

use std::path::Path;

use planners::{Outcome, Planner, VisGraph};
use scenarios::movingai::{MovingAiMap, cell_centre, read_scen};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/movingai/");

fn check(map_file: &str, scen_file: &str) {
    let map = MovingAiMap::read(&Path::new(DIR).join(map_file)).expect("map");
    let entries = read_scen(&Path::new(DIR).join(scen_file)).expect("scen");
    let mut prepared = VisGraph.prepare(&map.to_world());
    assert!(!entries.is_empty());
    for e in &entries {
        let s = cell_centre(map.height, e.start.0, e.start.1);
        let g = cell_centre(map.height, e.goal.0, e.goal.1);
        let out = prepared.query(s, g).outcome;
        let unreachable = e.optimal == 0.0 && s != g;
        match out {
            Outcome::Path(p) if !unreachable => {
                let len: f64 = p.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
                assert!(len <= e.optimal + 1e-4, "{scen_file}:{}: {len}", e.line);
                assert!(
                    len >= (g - s).norm() - 1e-9,
                    "{scen_file}:{}: {len}",
                    e.line
                );
            }
            Outcome::NoPath if unreachable => {}
            other => panic!("{scen_file}:{}: {other:?}, optimal {}", e.line, e.optimal),
        }
    }
}

#[test]
fn any_angle_lengths_are_bounded_by_the_octile_optimum() {
    check("rmtst01.map", "rmtst01.map.scen");
    check("arena.map", "arena.map.scen");
    check("random-32-32-10.map", "random-32-32-10-random-1.scen");
    check("maze-32-32-2.map", "maze-32-32-2-random-1.scen");
    check("room-32-32-4.map", "room-32-32-4-random-1.scen");
    check("den312d.map", "den312d-random-1.scen");
    check("maze-128-128-10.map", "maze-128-128-10-random-1.scen");
}
