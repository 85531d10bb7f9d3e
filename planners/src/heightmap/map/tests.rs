use super::*;

fn grid_with(cols: usize, rows: usize, cells: impl IntoIterator<Item = (usize, usize)>) -> Grid {
    let mut g = Grid::new(cols, rows, 2.0);
    for (i, j) in cells {
        g.set_blocked(i, j, true);
    }
    g
}

fn rect(i0: usize, i1: usize, j0: usize, j1: usize) -> Vec<(usize, usize)> {
    (j0..=j1)
        .flat_map(|j| (i0..=i1).map(move |i| (i, j)))
        .collect()
}

#[test]
fn paper_worked_example_free_standing_rectangle() {
    // Steps 1-3: a 5 x 4 rectangle; row values 1, 2, 3, 2, 1 from the edges inwards (Fig. 3),
    // column values 1, 2, 2, 1 added (Fig. 4).
    let hm = HeightMap::build(&grid_with(9, 8, rect(2, 6, 2, 5)));
    assert_eq!(hm.regions().len(), 1);
    let r = [1, 2, 3, 2, 1];
    let s = [1, 2, 2, 1];
    for j in 0..8 {
        for i in 0..9 {
            let inside = (2..=6).contains(&i) && (2..=5).contains(&j);
            let want = if inside { r[i - 2] + s[j - 2] } else { 0 };
            assert_eq!(hm.height(i, j), want, "cell ({i}, {j})");
        }
    }
    let reg = &hm.regions()[0];
    assert_eq!(reg.kind, RegionType::FreeStanding);
    assert_eq!((reg.cells, reg.max_height), (20, 5));
    assert_eq!(reg.highest, Point::new(9.0, 8.0));
    let p = |x: f64, y: f64| Point::new(x, y);
    assert_eq!(
        hm.corner_points(0),
        [p(4., 4.), p(14., 4.), p(14., 12.), p(4., 12.)]
    );
}

#[test]
fn border_regions_peak_on_the_border() {
    let mut cells = rect(0, 2, 3, 4);
    cells.extend(rect(8, 9, 0, 1));
    let hm = HeightMap::build(&grid_with(10, 10, cells));
    assert_eq!(hm.regions().len(), 2);
    let (left, corner) = (&hm.regions()[0], &hm.regions()[1]);
    // Region order follows the first cell met row by row: the corner block starts in row 0.
    let (left, corner) = if left.imin == 0 {
        (left, corner)
    } else {
        (corner, left)
    };
    assert_eq!(left.kind, RegionType::OneSide);
    assert_eq!(corner.kind, RegionType::TwoOrMoreSides);
    assert_eq!(
        [hm.height(0, 3), hm.height(1, 3), hm.height(2, 4)],
        [4, 3, 2]
    );
    assert_eq!(left.highest, Point::new(1.0, 8.0));
    assert_eq!(
        [
            hm.height(8, 0),
            hm.height(9, 0),
            hm.height(8, 1),
            hm.height(9, 1)
        ],
        [3, 4, 2, 3]
    );
    assert_eq!(corner.highest, Point::new(19.0, 1.0));
}

#[test]
fn eight_connected_regions_and_labels() {
    // Two diagonal cells form one region; a separate cell another.
    let hm = HeightMap::build(&grid_with(6, 6, [(1, 1), (2, 2), (4, 4)]));
    assert_eq!(hm.regions().len(), 2);
    assert_eq!(hm.region_at(1, 1), hm.region_at(2, 2));
    assert_ne!(hm.region_at(1, 1), hm.region_at(4, 4));
    assert_eq!(hm.region_at(0, 0), None);
    assert_eq!(hm.region_at(-1, 0), None);
    assert!(hm.blocked(-1, 0) && hm.blocked(2, 2) && !hm.blocked(0, 0));
    assert_eq!(hm.corner_points(hm.region_at(1, 1).unwrap()).len(), 6);
}

#[test]
fn empty_grid_has_no_regions() {
    let hm = HeightMap::build(&Grid::new(4, 3, 1.0));
    assert!(hm.regions().is_empty());
    assert_eq!(hm.labels().len(), 12);
}
