//! [`ReportError`]: why a report could not be made, naming the file at fault.

use std::path::Path;

use crate::record::RecordError;

/// Why a report (summary, plot, gallery, page) could not be made. Every variant names the file
/// it was reading or writing.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// `runs.csv` could not be read.
    #[error(transparent)]
    Records(#[from] RecordError),
    /// A file could not be read or written.
    #[error("{file}: {action}: {source}")]
    Io {
        /// The file.
        file: String,
        /// What was being done (`cannot read`, `cannot write`).
        action: &'static str,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A chart could not be drawn or saved.
    #[error("{file}: drawing failed: {message}")]
    Draw {
        /// The chart file.
        file: String,
        /// The plotters error.
        message: String,
    },
    /// A scenario file does not load (the error names file, line and field).
    #[error(transparent)]
    Scenario(#[from] scenarios::LoadError),
    /// An input file (`paths.jsonl`, `manifest.json`) does not parse.
    #[error("{file}{}: {message}", line_part(*.line))]
    Parse {
        /// The file.
        file: String,
        /// The 1-based line (0 when not known).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// Two run folders that cannot be compared run by run (different presets or settings).
    #[error("{0}")]
    Incomparable(String),
}

/// `:LINE`, or nothing for line 0 (not known).
fn line_part(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(":{line}")
    }
}

impl ReportError {
    /// An I/O error on `file` while doing `action` (`cannot read`, `cannot write`).
    pub fn io(file: &Path, action: &'static str, source: std::io::Error) -> Self {
        ReportError::Io {
            file: file.display().to_string(),
            action,
            source,
        }
    }

    /// A drawing error on `file`.
    pub fn draw(file: &Path, message: impl std::fmt::Display) -> Self {
        ReportError::Draw {
            file: file.display().to_string(),
            message: message.to_string(),
        }
    }
}
