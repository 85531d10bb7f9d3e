//! The pathbench command line as a library call: a program that links the harness adds its own
//! planners and gets every command (`sweep`, `run`, `movingai`, `gen`, `merge`, `report`,
//! `compare`) with them beside the built-ins.
//!
//! ```no_run
//! # use planners::{Planner, Prepared};
//! # struct MyPlanner;
//! # impl Planner for MyPlanner {
//! #     fn name(&self) -> &'static str { "mine" }
//! #     fn prepare(&self, _: &scenarios::World) -> Box<dyn Prepared> { unimplemented!() }
//! # }
//! harness::count_allocations!();
//!
//! fn main() -> std::process::ExitCode {
//!     harness::Pathbench::default().planner(MyPlanner).main()
//! }
//! ```
//!
//! Exit codes: 0 success, 1 a regression or failure found, 2 a usage or input error, 130
//! interrupted by Ctrl-C (finished rows are kept), 141 standard output was a pipe its reader
//! closed (quietly, see [`crate::stdout`]).

use std::ffi::OsString;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::Parser;
use planners::Planner;

use crate::Error;
use crate::cli::{Cli, Command};
use crate::commands::{self, report_where};

/// The pathbench command line with the caller's planners added.
#[derive(Default)]
pub struct Pathbench {
    planners: Vec<Arc<dyn Planner>>,
}

impl Pathbench {
    /// Adds `planner`: it resolves by its [`Planner::name`] (1 to 64 letters, digits and
    /// `_.+-`, not a built-in's), joins every preset's planner list and `--planners all`, and its
    /// paths are validated, timed and reported like a built-in's.
    pub fn planner(mut self, planner: impl Planner + 'static) -> Self {
        self.planners.push(Arc::new(planner));
        self
    }

    /// Runs the command line of this process's arguments and returns its exit code.
    pub fn main(self) -> ExitCode {
        self.main_with(std::env::args_os())
    }

    /// Runs the command line `args` (the program name first) and returns its exit code. Call
    /// it once per process: the planners are added for the process's life.
    pub fn main_with(
        self,
        args: impl IntoIterator<Item = impl Into<OsString> + Clone>,
    ) -> ExitCode {
        if let Err(why) = crate::registry::add(self.planners) {
            eprintln!("pathbench: error: {why}");
            return ExitCode::from(2);
        }
        quiet_planner_panics();
        let args: Vec<OsString> = args.into_iter().map(Into::into).collect();
        let cli = Cli::parse_from(args.iter().cloned());
        if let Some(driver) = cli.ompl_driver {
            crate::ompl::set_driver(driver);
        }
        let stop = stop_on_ctrl_c();
        let command = args
            .iter()
            .map(|a| a.to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join(" ");
        let result = dispatch(cli.command, stop, command);
        crate::external::kill_all();
        match result {
            Ok(()) => ExitCode::SUCCESS,
            Err(f) => {
                eprintln!("pathbench: {f}");
                ExitCode::from(f.exit_code())
            }
        }
    }
}

/// Runs one subcommand (`sweep` with its defaults when none is given).
fn dispatch(command: Option<Command>, stop: Arc<AtomicBool>, line: String) -> Result<(), Error> {
    let Some(command) = command else {
        // A bare `pathbench` explains itself rather than starting the default sweep.
        use clap::CommandFactory;
        let help = Cli::command().render_help().to_string();
        crate::stdout::print(&help)?;
        return Err(Error::usage(
            "no command given: try `pathbench sweep` (the fig14 preset)",
        ));
    };
    match command {
        Command::Sweep(a) => commands::sweep(&a, stop, line).and_then(report_where),
        Command::Run(a) => commands::run(&a, stop, line).and_then(report_where),
        Command::Movingai(a) => commands::movingai(&a, stop, line).and_then(report_where),
        Command::Gen(a) => commands::gen_scenario(&a),
        Command::Import(a) => crate::import::import(&a),
        Command::Merge(a) => {
            crate::merge::merge(&a.dirs, &a.out, a.allow_partial).and_then(report_where)
        }
        Command::Compare(a) => commands::compare(&a),
        Command::Slurm(c) => crate::slurm::run(&c),
        Command::Report(a) => crate::report::draw_dir(&a.dir).and_then(|_| report_where(a.dir)),
        Command::Export(a) => crate::export::Format::parse(&a.format)
            .and_then(|f| crate::export::export(f, &a.dir, &a.out))
            .and_then(|files| {
                let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
                crate::stdout::print(&format!("{}\n", names.join("\n")))
            }),
    }
}

/// The flag the first Ctrl-C (or SIGTERM, or SIGHUP) sets (runs in progress finish, then the
/// command stops); a second kills every external planner and exits 130 at once.
fn stop_on_ctrl_c() -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    if let Err(e) = ctrlc::set_handler(move || {
        if flag.swap(true, Ordering::SeqCst) {
            crate::external::kill_all();
            std::process::exit(130);
        }
        eprintln!(
            "\npathbench: stopping after the runs in progress (interrupt again, Ctrl-C or \
             SIGTERM, to quit now)"
        );
    }) {
        eprintln!("pathbench: warning: cannot install the Ctrl-C handler: {e}");
    }
    stop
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
