//! The error every file reader of this crate returns ([`crate::movingai`], [`crate::json`]).
//!
//! Its `Display` names the file, then where in it and what is wrong, in the form
//! `FILE:LINE: FIELD: message` (for example `arena.map.scen:7: optimal: "abc" is not a number`),
//! so a user can jump straight to the offending spot. Errors found only after parsing (a
//! polygon that is not simple, a query inside an obstacle) have no line; they name the element
//! by its JSON path instead: `FILE: obstacles[3]: message`.

use std::fmt;
use std::io;

/// Why a file could not be loaded. Never panics on any input; every variant names the file.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LoadError {
    /// The file could not be opened, read or written (missing, not UTF-8, permissions...).
    #[error("{file}: {message}")]
    Io {
        /// The path as given.
        file: String,
        /// The kind of I/O failure.
        kind: io::ErrorKind,
        /// The operating system's description.
        message: String,
    },
    /// The text does not follow the format at a given line.
    #[error("{file}:{line}: {field}: {message}")]
    Parse {
        /// The file name given to the parser.
        file: String,
        /// 1-based line number.
        line: usize,
        /// The field, header keyword or column at fault.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The text parsed but describes an invalid world or scenario.
    #[error("{file}: {path}: {message}")]
    Invalid {
        /// The file name given to the parser.
        file: String,
        /// Where in the document, as a JSON path such as `obstacles[3]` or `queries[0].goal`.
        path: String,
        /// What is wrong (the message of the underlying validation error).
        message: String,
    },
}

impl LoadError {
    /// An I/O failure on `file`.
    pub fn io(file: impl fmt::Display, err: &io::Error) -> Self {
        LoadError::Io {
            file: file.to_string(),
            kind: err.kind(),
            message: err.to_string(),
        }
    }

    /// A format error at `line` (1-based) of `file`, in `field`.
    pub fn parse(
        file: impl Into<String>,
        line: usize,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        LoadError::Parse {
            file: file.into(),
            line,
            field: field.into(),
            message: message.into(),
        }
    }

    /// The file the error is about.
    pub fn file(&self) -> &str {
        match self {
            LoadError::Io { file, .. }
            | LoadError::Parse { file, .. }
            | LoadError::Invalid { file, .. } => file,
        }
    }
}

/// Reads a whole file as UTF-8 text, at most [`crate::files::MAX_INPUT_BYTES`], naming it in
/// the error.
pub(crate) fn read_text(path: &std::path::Path) -> Result<String, LoadError> {
    let text =
        crate::files::read_text_bounded(path).map_err(|e| LoadError::io(path.display(), &e))?;
    check_no_bom(&text, &path.display().to_string())?;
    Ok(text)
}

/// Refuses a text that starts with a byte-order mark (U+FEFF): it is invisible in an editor,
/// so the parser's complaint about the first character would make no sense to the reader.
pub(crate) fn check_no_bom(text: &str, file_name: &str) -> Result<(), LoadError> {
    if text.starts_with('\u{feff}') {
        return Err(LoadError::parse(
            file_name,
            1,
            "file",
            "the file starts with a byte-order mark (U+FEFF); save it as UTF-8 without one",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_byte_order_mark_is_named() {
        let err = check_no_bom("\u{feff}{}", "s.json")
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("s.json:1: file: the file starts with a byte-order mark"));
        assert!(check_no_bom("{}", "s.json").is_ok());
    }

    #[test]
    fn display_forms() {
        let e = LoadError::parse("a.scen", 7, "optimal", "\"abc\" is not a number");
        assert_eq!(e.to_string(), "a.scen:7: optimal: \"abc\" is not a number");
        let e = LoadError::Invalid {
            file: "s.json".into(),
            path: "queries[0].goal".into(),
            message: "lies inside obstacle 2".into(),
        };
        assert_eq!(
            e.to_string(),
            "s.json: queries[0].goal: lies inside obstacle 2"
        );
        assert_eq!(e.file(), "s.json");
    }

    #[test]
    fn missing_file_is_io() {
        let err = read_text(std::path::Path::new("/nonexistent/x.map")).unwrap_err();
        assert!(
            matches!(
                err,
                LoadError::Io {
                    kind: io::ErrorKind::NotFound,
                    ..
                }
            ),
            "{err}"
        );
        assert!(err.to_string().starts_with("/nonexistent/x.map: "), "{err}");
    }
}
