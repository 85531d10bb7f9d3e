//! The pathbench harness: sweep runner, exact path validation, metrics and streaming records.
//! (Filled in by the harness issue.)
