//! Printing to standard output that treats a closed pipe (`pathbench gen | head -1`) as a quiet
//! end: no message, exit code [`CLOSED_PIPE_EXIT`]. `print!` would panic instead ("failed
//! printing to stdout"), and `unsafe` (to restore the default SIGPIPE action) is denied.

use std::io::{ErrorKind, Write};

use crate::Error;

/// The exit code when the reader of standard output went away: 128 + SIGPIPE (13), what a shell
/// reports for a program the signal ended.
pub const CLOSED_PIPE_EXIT: i32 = 141;

/// Writes `text` to standard output and flushes it. A closed pipe ends the process at once with
/// [`CLOSED_PIPE_EXIT`] and no message (every output file is complete by the time a command
/// prints); any other write error is returned as an I/O failure.
pub fn print(text: &str) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => std::process::exit(CLOSED_PIPE_EXIT),
        Err(e) => Err(Error::io("standard output", "cannot write", e)),
    }
}

/// [`print`] with a newline after `text`.
pub fn println(text: &str) -> Result<(), Error> {
    print(&format!("{text}\n"))
}
