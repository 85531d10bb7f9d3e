//! Every planner stops when its thread's cancellation flag is set: the query fails as
//! `cancelled` (whether the flag was set before prepare or between prepare and query).

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use planners::Outcome;
use planners::cancel::{self, CANCELLED};
use scenarios::{Obstacle, Point, World};

/// Every built-in planner, from the catalogue.
fn planners() -> Vec<Arc<dyn planners::Planner>> {
    planners::catalogue::entries()
        .map(|e| e.planner())
        .collect()
}

#[test]
fn a_set_flag_cancels_every_planner() {
    let world = World::new(
        20.0,
        20.0,
        1.0,
        vec![Obstacle::rectangle(8.0, 2.0, 12.0, 18.0).unwrap()],
    )
    .unwrap();
    let (s, g) = (Point::new(2.5, 10.5), Point::new(17.5, 10.5));
    for planner in planners() {
        let flag = Arc::new(AtomicBool::new(false));
        cancel::install(flag.clone());
        let mut prepared = planner.prepare(&world);
        let before = prepared.query(s, g).outcome;
        assert_ne!(before, Outcome::Failed(CANCELLED), "{}", planner.name());
        flag.store(true, Ordering::Relaxed);
        let after = prepared.query(s, g).outcome;
        assert_eq!(after, Outcome::Failed(CANCELLED), "{}", planner.name());
        let mut cancelled = planner.prepare(&world);
        let r = cancelled.query(s, g).outcome;
        assert_eq!(r, Outcome::Failed(CANCELLED), "{} prepared", planner.name());
        cancel::uninstall();
    }
}
