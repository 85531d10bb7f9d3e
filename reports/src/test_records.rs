//! Hand-made records for the unit tests.

use crate::record::{RunRecord, Status};

/// A record of `planner` on a `family` map of `obstacles` obstacles with `status`, length ratio
/// `ratio` (length = ratio x 10, optimum 10) and prepare = query = `total_ns / 2`.
pub fn record(
    family: &str,
    obstacles: usize,
    planner: &str,
    status: Status,
    ratio: Option<f64>,
    total_ns: u64,
) -> RunRecord {
    RunRecord {
        scenario: format!("{family}-n{obstacles}"),
        family: family.into(),
        obstacles,
        cell_size: 1.0,
        seed: 1,
        query: 0,
        planner: planner.into(),
        status,
        reason: match status {
            Status::Failed => "local_minimum".into(),
            Status::Invalid => "enters obstacle: 3 at (1, 2)".into(),
            _ => String::new(),
        },
        length: ratio.map(|r| r * 10.0),
        optimal: Some(10.0),
        ratio,
        waypoints: 2,
        turning: None,
        clearance: None,
        model_ns: total_ns / 2,
        query_ns: total_ns - total_ns / 2,
        model_mean_ns: total_ns / 2,
        query_mean_ns: total_ns - total_ns / 2,
        repeats: 3,
        expansions: 0,
        segment_checks: 0,
        obstacles_handled: 1,
        corner_points: 0,
        cells_walked: 0,
        peak_bytes: None,
        scen_optimal: None,
        calibration_ns: 100,
        own_model_ns: None,
        own_query_ns: None,
        optimal_status: None,
        max_penetration: None,
        planner_config: String::new(),
        clearance_min: None,
        clearance_mean: None,
        turn_total_rad: None,
        turn_max_rad: None,
        fallbacks: 0,
        robot_radius: 0.0,
        scen_bucket: None,
        seed_run: None,
        time_first_s: None,
    }
}
