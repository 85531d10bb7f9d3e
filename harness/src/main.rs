//! `pathbench`: the command-line entry point. Exit codes: 0 success, 1 a regression or failure
//! found, 2 a usage or input error, 130 interrupted by Ctrl-C (finished rows are kept), 141
//! standard output was a pipe its reader closed (quietly, see [`harness::stdout`]).

use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::Parser;
use harness::cli::{Cli, Command, SweepArgs};
use harness::{Error, commands};

fn main() -> ExitCode {
    quiet_planner_panics();
    let cli = Cli::parse();
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    if let Err(e) = ctrlc::set_handler(move || {
        if flag.swap(true, Ordering::SeqCst) {
            harness::external::kill_all();
            std::process::exit(130);
        }
        eprintln!("\npathbench: stopping after the runs in progress (Ctrl-C again to quit now)");
    }) {
        eprintln!("pathbench: warning: cannot install the Ctrl-C handler: {e}");
    }
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let result = match cli.command.unwrap_or(Command::Sweep(SweepArgs::default())) {
        Command::Sweep(a) => commands::sweep(&a, stop, command).and_then(report_where),
        Command::Run(a) => commands::run(&a, stop, command).and_then(report_where),
        Command::Movingai(a) => commands::movingai(&a, stop, command).and_then(report_where),
        Command::Gen(a) => commands::gen_scenario(&a),
        Command::Merge(a) => harness::merge::merge(&a.dirs, &a.out).and_then(report_where),
        Command::Compare(a) => commands::compare(&a),
        Command::Report(a) => harness::report::draw_dir(&a.dir).and_then(|_| report_where(a.dir)),
    };
    harness::external::kill_all();
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("pathbench: {f}");
            ExitCode::from(f.exit_code())
        }
    }
}

fn report_where(dir: std::path::PathBuf) -> Result<(), Error> {
    harness::stdout::println(&format!(
        "pathbench: records in {0}/runs.csv, report at {0}/index.html",
        dir.display()
    ))
}

/// Planner panics are recorded as `panic` runs; keep their default message off the terminal.
fn quiet_planner_panics() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let planner_thread = std::thread::current()
            .name()
            .is_some_and(|n| n.starts_with("planner-"));
        if !planner_thread {
            default(info);
        }
    }));
}
