//! `quality`: path quality beyond length, as Bench-MR reports it: the median of each successful
//! path's mean clearance (its length-weighted distance to the obstacles and the border) and the
//! median total turning, against the number of obstacles.

use super::lines::Panel;
use super::{Pair, Stat, X_LABEL, series_of};
use crate::summary::SummaryRow;

/// The two panels: mean clearance and total turning, medians over successful runs (each point's
/// n is the group's successes).
pub(super) fn quality_chart(rows: &[SummaryRow], planners: &[String]) -> Pair {
    let stat = |what| Stat {
        label: "",
        what,
        unit: "",
        dashed: false,
    };
    let clearance = series_of(
        rows,
        planners,
        stat("median mean clearance"),
        |r| r.quality.clearance_mean,
        |r| r.successes,
        |_| None,
    );
    let turning = series_of(
        rows,
        planners,
        stat("median total turning (rad)"),
        |r| r.quality.turn_total_rad,
        |r| r.successes,
        |_| None,
    );
    let panel = |title: &str, y_label: &str, series| Panel {
        title: title.into(),
        x_label: X_LABEL.into(),
        y_label: y_label.into(),
        count_x: true,
        log_y: false,
        y_range: None,
        dodge: false,
        series,
    };
    Pair(
        panel(
            "Mean clearance of successful paths (median)",
            "mean distance to obstacles (world units)",
            clearance,
        ),
        panel(
            "Total turning of successful paths (median)",
            "total turning (radians)",
            turning,
        ),
    )
}
