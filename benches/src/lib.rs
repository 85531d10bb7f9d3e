//! Criterion benches of every pathbench planner (see `benches/`), and the seeded fixtures they
//! share, built outside the timed loops.
