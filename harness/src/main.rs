//! `pathbench`: the command-line entry point.

use std::process::ExitCode;

fn main() -> ExitCode {
    eprintln!("pathbench: the sweep command is not built yet; run `cargo test --workspace`");
    ExitCode::from(2)
}
