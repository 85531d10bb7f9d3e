//! Reports of pathbench runs.
//!
//! - [`record`]: the `runs.csv` record ([`RunRecord`]) and its [`Status`], written by the
//!   harness and read by every report; [`read_runs`] checks the header and names the line and
//!   field of a bad row.

pub mod record;

pub use record::{COLUMNS, RecordError, RunRecord, Status, read_runs};
