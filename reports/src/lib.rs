//! Reports of pathbench runs: summaries and statistics, plots, the HTML report and the baseline
//! comparison. (Filled in by the reports and CI issues.)
