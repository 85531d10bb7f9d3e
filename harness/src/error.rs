//! [`Error`]: why a pathbench command did not succeed, where, and with which exit code.
//!
//! Every variant that is about a file or a value names it: the file, the 1-based line and the
//! field (config key, column, flag) where they are known, printed as `FILE:LINE: FIELD: message`.
//! [`Error::exit_code`] is the one place mapping a failure to the process exit code.

use std::path::{Path, PathBuf};

/// Why a command did not succeed. `Display` gives the one line `pathbench` prints after
/// `pathbench: `.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A bad combination of flags, or a value with no file or field of its own (exit 2).
    #[error("error: {message}")]
    Usage {
        /// What is wrong.
        message: String,
    },
    /// A config field or command-line flag with a bad value (exit 2).
    #[error("error: {}", at(.file.as_deref(), *.line, Some(.field), .message))]
    Config {
        /// The TOML config the value came from; `None` for a flag or a preset's value.
        file: Option<PathBuf>,
        /// Its 1-based line in `file`, when known.
        line: Option<usize>,
        /// The config field (`maps`, `external[1]`), or the flag (`--maps`) without a file.
        field: String,
        /// What is wrong with the value.
        message: String,
    },
    /// An input file (scenario, map, `.scen`, run folder file, manifest) that does not parse
    /// or describes something invalid (exit 2).
    #[error("error: {}", at(Some(.file), *.line, .field.as_deref(), .message))]
    Input {
        /// The file.
        file: PathBuf,
        /// Its 1-based line, when known.
        line: Option<usize>,
        /// The field, column or element at fault, when known.
        field: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// Reading or writing a file failed (exit 2).
    #[error("error: {}: {action}: {source}", .path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// What was being done, as the message says it (`cannot read`).
        action: &'static str,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A regression or a failed check was found (exit 1); the text says what.
    #[error("{0}")]
    Found(String),
    /// Ctrl-C stopped the run (exit 130); finished rows are kept.
    #[error("interrupted: finished runs are kept; complete them with --resume")]
    Interrupted,
}

/// `FILE:LINE: FIELD: message`, each part present only when known.
fn at(file: Option<&Path>, line: Option<usize>, field: Option<&str>, message: &str) -> String {
    let mut out = String::new();
    if let Some(f) = file {
        out += &f.display().to_string();
        if let Some(l) = line {
            out += &format!(":{l}");
        }
        out += ": ";
    }
    if let Some(f) = field {
        out += &format!("{f}: ");
    }
    out + message
}

impl Error {
    /// The process exit code: 2 for usage, config, input and I/O errors, 1 for a regression or
    /// failed check, 130 for Ctrl-C.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Usage { .. } | Error::Config { .. } | Error::Input { .. } | Error::Io { .. } => {
                2
            }
            Error::Found(_) => 1,
            Error::Interrupted => 130,
        }
    }

    /// A usage error saying `message`.
    pub fn usage(message: impl Into<String>) -> Error {
        Error::Usage {
            message: message.into(),
        }
    }

    /// A bad value of `field` (a config field, or a flag such as `--maps`), not yet tied to a
    /// file; [`Error::in_file`] places it.
    pub fn config(field: impl Into<String>, message: impl Into<String>) -> Error {
        Error::Config {
            file: None,
            line: None,
            field: field.into(),
            message: message.into(),
        }
    }

    /// An input `file` that is wrong as a whole (no line or field known).
    pub fn input(file: impl Into<PathBuf>, message: impl Into<String>) -> Error {
        Error::Input {
            file: file.into(),
            line: None,
            field: None,
            message: message.into(),
        }
    }

    /// An I/O failure on `path` while doing `action` (`cannot read`, `cannot write`).
    pub fn io(path: impl Into<PathBuf>, action: &'static str, source: std::io::Error) -> Error {
        Error::Io {
            path: path.into(),
            action,
            source,
        }
    }

    /// A [`Error::Config`] error placed in the config `file`, at the line `line_of` gives for
    /// its field; any other error is returned as it is.
    pub fn in_file(self, file: &Path, line_of: impl FnOnce(&str) -> Option<usize>) -> Error {
        match self {
            Error::Config {
                file: None,
                field,
                message,
                ..
            } => Error::Config {
                file: Some(file.to_path_buf()),
                line: line_of(&field),
                field,
                message,
            },
            other => other,
        }
    }

    /// A [`Error::Config`] error with its field renamed to `field` (a flag for the config field
    /// it sets: `--planners` for `planners`); any other error is returned as it is.
    pub fn for_field(self, field: &str) -> Error {
        match self {
            Error::Config {
                file,
                line,
                message,
                ..
            } => Error::Config {
                file,
                line,
                field: field.to_string(),
                message,
            },
            other => other,
        }
    }
}

impl From<scenarios::LoadError> for Error {
    fn from(e: scenarios::LoadError) -> Error {
        use scenarios::LoadError as L;
        match e {
            L::Io {
                file,
                kind,
                message,
            } => Error::io(file, "cannot read", std::io::Error::new(kind, message)),
            L::Parse {
                file,
                line,
                field,
                message,
            } => Error::Input {
                file: file.into(),
                line: Some(line),
                field: Some(field),
                message,
            },
            L::Invalid {
                file,
                path,
                message,
            } => Error::Input {
                file: file.into(),
                line: None,
                field: Some(path),
                message,
            },
        }
    }
}

impl From<reports::RecordError> for Error {
    fn from(e: reports::RecordError) -> Error {
        use reports::RecordError as R;
        match e {
            R::Io { file, source } => Error::io(file, "cannot read", source),
            R::Header {
                file,
                expected,
                found,
            } => Error::Input {
                file: file.into(),
                line: Some(1),
                field: Some("header".into()),
                message: format!("expected the columns {expected}, found {found}"),
            },
            R::Row {
                file,
                line,
                field,
                message,
            } => Error::Input {
                file: file.into(),
                line: usize::try_from(line).ok(),
                field: Some(field),
                message,
            },
        }
    }
}

impl From<reports::ReportError> for Error {
    fn from(e: reports::ReportError) -> Error {
        use reports::ReportError as R;
        match e {
            R::Records(r) => r.into(),
            R::Scenario(s) => s.into(),
            R::Io {
                file,
                action,
                source,
            } => Error::io(file, action, source),
            R::Draw { file, message } => Error::Input {
                file: file.into(),
                line: None,
                field: None,
                message: format!("drawing failed: {message}"),
            },
            R::Parse {
                file,
                line,
                message,
            } => Error::Input {
                file: file.into(),
                line: (line > 0).then_some(line),
                field: None,
                message,
            },
            R::Incomparable(message) => Error::Usage { message },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variant_has_its_exit_code() {
        let io = || std::io::Error::other("disk full");
        let cases = [
            (Error::usage("x"), 2),
            (Error::config("--maps", "at least 1"), 2),
            (Error::input("s.json", "bad"), 2),
            (Error::io("o/runs.csv", "cannot write", io()), 2),
            (Error::Found("regressions".into()), 1),
            (Error::Interrupted, 130),
        ];
        for (e, code) in cases {
            assert_eq!(e.exit_code(), code, "{e}");
        }
    }

    #[test]
    fn display_names_file_line_and_field() {
        let e = Error::config("maps", "at least 1");
        assert_eq!(e.to_string(), "error: maps: at least 1");
        let e = e.in_file(Path::new("c.toml"), |f| (f == "maps").then_some(4));
        assert_eq!(e.to_string(), "error: c.toml:4: maps: at least 1");
        let e = Error::config("planners", "unknown planner `x`").for_field("--planners");
        assert_eq!(e.to_string(), "error: --planners: unknown planner `x`");
        let e = Error::Input {
            file: "a.scen".into(),
            line: Some(7),
            field: Some("optimal".into()),
            message: "\"abc\" is not a number".into(),
        };
        assert_eq!(
            e.to_string(),
            "error: a.scen:7: optimal: \"abc\" is not a number"
        );
        assert_eq!(
            Error::input("o/manifest.json", "not a manifest").to_string(),
            "error: o/manifest.json: not a manifest"
        );
        let e = Error::io(
            "o",
            "cannot create the output folder",
            std::io::Error::other("no"),
        );
        assert_eq!(
            e.to_string(),
            "error: o: cannot create the output folder: no"
        );
        assert_eq!(Error::Found("2 runs".into()).to_string(), "2 runs");
    }

    #[test]
    fn load_and_record_errors_keep_their_place() {
        let e: Error = scenarios::LoadError::parse("m.map", 3, "height", "not a number").into();
        assert_eq!(e.to_string(), "error: m.map:3: height: not a number");
        let e: Error = reports::RecordError::Row {
            file: "runs.csv".into(),
            line: 5,
            field: "length".into(),
            message: "not a number".into(),
        }
        .into();
        assert!(matches!(e, Error::Input { line: Some(5), .. }), "{e}");
        assert_eq!(e.to_string(), "error: runs.csv:5: length: not a number");
    }
}
