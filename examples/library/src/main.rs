//! `pathbench-theta-star`: the pathbench command line with Basic Theta* added as `theta-star`.
//! `pathbench-theta-star sweep --preset smoke` runs it beside the built-in planners.

mod theta_star;

harness::count_allocations!();

fn main() -> std::process::ExitCode {
    harness::Pathbench::default()
        .planner(theta_star::ThetaStar)
        .main()
}
