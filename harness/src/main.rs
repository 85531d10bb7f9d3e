//! `pathbench`: the command-line entry point, the harness's [`harness::Pathbench`] with the
//! built-in planners, counting allocations for `peak_bytes`.

harness::count_allocations!();

fn main() -> std::process::ExitCode {
    harness::Pathbench::default().main()
}
