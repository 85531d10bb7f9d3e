//! The any-angle optimum on a MovingAI map: `visgraph` over the traced contours of arena.map
//! must match all 160 lengths of arena-anyangle.tsv (vleue/polyanya's test set) within 1e-4.

use std::path::Path;

use planners::{Outcome, Planner, VisGraph};
use scenarios::movingai::{MovingAiMap, corner_point};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/movingai/");

#[test]
fn arena_any_angle_lengths_match() {
    let map = MovingAiMap::read(&Path::new(DIR).join("arena.map")).expect("arena.map");
    let world = map.to_world();
    let text = std::fs::read_to_string(Path::new(DIR).join("arena-anyangle.tsv")).expect("tsv");
    let mut prepared = VisGraph.prepare(&world);
    let mut rows = 0;
    let mut bad = Vec::new();
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let f: Vec<f64> = line
            .split('\t')
            .skip(2)
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(f.len(), 5, "{line}");
        let s = corner_point(map.height, f[0], f[1]);
        let g = corner_point(map.height, f[2], f[3]);
        let got = match prepared.query(s, g).outcome {
            Outcome::Path(p) => p.windows(2).map(|w| (w[1] - w[0]).norm()).sum::<f64>(),
            other => {
                bad.push(format!("{line}: {other:?}"));
                continue;
            }
        };
        if (got - f[4]).abs() > 1e-4 {
            bad.push(format!("{line}: got {got}"));
        }
        rows += 1;
    }
    assert!(
        bad.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
    assert_eq!(rows, 160);
}
