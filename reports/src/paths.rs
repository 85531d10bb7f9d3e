//! `paths.jsonl`: one [`PathLine`] a line, `{"scenario", "query", "planner", "status",
//! "length", "path": [[x, y], ...]}`, and `"seed_run"` for a randomised planner's run. The harness writes it ([`PathLine::to_line`]), reads it
//! back when it resumes, repairs or merges a folder ([`PathLine::parse`]), and the reports read
//! it for the gallery ([`read_paths`]): one struct for all of them.

use std::path::Path;

use scenarios::Point;
use serde::{Deserialize, Serialize};

use crate::error::ReportError;
use crate::record::Status;

/// One line of `paths.jsonl`: a run's key, outcome and returned waypoints.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathLine {
    /// Scenario id.
    pub scenario: String,
    /// Query index.
    pub query: usize,
    /// Planner name.
    pub planner: String,
    /// Outcome.
    pub status: Status,
    /// Euclidean length, if a path was returned.
    pub length: Option<f64>,
    /// The waypoints (empty without a path); a coordinate that is not finite is written as
    /// `null` (JSON has no NaN) and read back as NaN.
    #[serde(default, with = "waypoints")]
    pub path: Vec<Point>,
    /// The seed of a randomised planner's run (each is a row of its own); absent for a
    /// deterministic planner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed_run: Option<u64>,
}

pub use crate::record::RunKey;

impl PathLine {
    /// The line's run key, as [`crate::RunRecord::key`] gives it.
    pub fn key(&self) -> RunKey {
        (
            self.scenario.clone(),
            self.query,
            self.planner.clone(),
            self.seed_run,
        )
    }

    /// The JSON text of the line, newline included.
    pub fn to_line(&self) -> String {
        let mut text = serde_json::to_string(self).unwrap_or_default();
        text.push('\n');
        text
    }

    /// Parses one line's text (without its newline).
    pub fn parse(line: &str) -> Result<PathLine, serde_json::Error> {
        serde_json::from_str(line)
    }
}

/// Waypoints as `[[x, y], ...]`, a non-finite coordinate as `null`.
mod waypoints {
    use scenarios::Point;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(path: &[Point], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(path.iter().map(|p| [p.x, p.y]))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Point>, D::Error> {
        let raw: Vec<[Option<f64>; 2]> = Vec::deserialize(d)?;
        let coord = |c: Option<f64>| c.unwrap_or(f64::NAN);
        Ok(raw
            .into_iter()
            .map(|[x, y]| Point::new(coord(x), coord(y)))
            .collect())
    }
}

/// Parses `text` (the contents of `file`); blank lines are skipped. A bad line is an error
/// naming the file and its 1-based line.
pub fn parse_paths(text: &str, file: &str) -> Result<Vec<PathLine>, ReportError> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        out.push(PathLine::parse(line).map_err(|e| ReportError::Parse {
            file: file.to_string(),
            line: k + 1,
            message: e.to_string(),
        })?);
    }
    Ok(out)
}

/// Reads and parses `path`.
pub fn read_paths(path: &Path) -> Result<Vec<PathLine>, ReportError> {
    let mut out = Vec::new();
    for_each_path(path, |line| out.push(line))?;
    Ok(out)
}

/// Parses `path` a line at a time, handing each [`PathLine`] to `visit`, so a reader that keeps
/// a few lines holds only those; blank lines are skipped, and a bad line is an error naming the
/// file and its 1-based line.
pub fn for_each_path(path: &Path, mut visit: impl FnMut(PathLine)) -> Result<(), ReportError> {
    for_each_text(path, |text, at| {
        visit(PathLine::parse(text).map_err(at)?);
        Ok(())
    })
}

/// A [`PathLine`] without its waypoints, which are skipped unparsed (they are most of a line).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct PathHead {
    /// Scenario id.
    pub scenario: String,
    /// Query index.
    pub query: usize,
    /// Planner name.
    pub planner: String,
    /// Outcome.
    pub status: Status,
    /// Euclidean length, if a path was returned.
    pub length: Option<f64>,
}

/// Like [`for_each_path`], handing `visit` each line's [`PathHead`], and its whole
/// [`PathLine`] only when `wanted` accepts the head.
pub fn for_each_head(
    path: &Path,
    mut wanted: impl FnMut(&PathHead) -> bool,
    mut visit: impl FnMut(PathHead, Option<PathLine>),
) -> Result<(), ReportError> {
    for_each_text(path, |text, at| {
        let head: PathHead = serde_json::from_str(text).map_err(at)?;
        let line = if wanted(&head) {
            Some(PathLine::parse(text).map_err(at)?)
        } else {
            None
        };
        visit(head, line);
        Ok(())
    })
}

/// Hands `visit` each non-blank line of `path` without its newline, with a function that turns
/// a parse error into one naming the file and the line.
fn for_each_text(
    path: &Path,
    mut visit: impl FnMut(&str, &dyn Fn(serde_json::Error) -> ReportError) -> Result<(), ReportError>,
) -> Result<(), ReportError> {
    use std::io::BufRead;
    let file = std::fs::File::open(path).map_err(|e| ReportError::io(path, "cannot read", e))?;
    let mut reader = std::io::BufReader::new(file);
    let mut text = String::new();
    for k in 1.. {
        text.clear();
        let read = reader
            .read_line(&mut text)
            .map_err(|e| ReportError::io(path, "cannot read", e))?;
        if read == 0 {
            return Ok(());
        }
        if text.trim().is_empty() {
            continue;
        }
        let at = |e: serde_json::Error| ReportError::Parse {
            file: path.display().to_string(),
            line: k,
            message: e.to_string(),
        };
        visit(text.trim_end(), &at)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_path_and_a_failure() {
        let text = concat!(
            r#"{"scenario":"m-1","query":0,"planner":"astar","status":"ok","length":2.5,"path":[[0,0],[1.5,2]]}"#,
            "\n\n",
            r#"{"scenario":"m-1","query":0,"planner":"potential","status":"failed","length":null,"path":[]}"#,
            "\n"
        );
        let lines = parse_paths(text, "paths.jsonl").unwrap();
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].path[1], Point::new(1.5, 2.0));
        assert_eq!(lines[1].status, Status::Failed);
        assert_eq!(lines[1].length, None);
    }

    #[test]
    fn bad_line_names_file_and_line() {
        let text = "{\"scenario\":\"a\",\"query\":0,\"planner\":\"p\",\"status\":\"ok\",\"length\":1}\n{oops\n";
        let err = parse_paths(text, "paths.jsonl").unwrap_err().to_string();
        assert!(err.starts_with("paths.jsonl:2:"), "{err}");
    }

    #[test]
    fn a_line_round_trips() {
        let line = PathLine {
            scenario: "mixed-n10-s1".into(),
            query: 3,
            planner: "astar".into(),
            status: Status::Ok,
            length: Some(0.1 + 0.2),
            path: vec![Point::new(0.5, 1.0 / 3.0), Point::new(9.0, 1e-300)],
            seed_run: None,
        };
        let text = line.to_line();
        assert!(text.ends_with("}\n") && text.lines().count() == 1, "{text}");
        assert!(text.starts_with(r#"{"scenario":"mixed-n10-s1","query":3,"planner":"astar","#));
        assert_eq!(PathLine::parse(text.trim_end()).unwrap(), line);
        assert!(!text.contains("seed_run"), "{text}");
        assert_eq!(
            line.key(),
            ("mixed-n10-s1".to_string(), 3, "astar".to_string(), None)
        );
        let seeded = PathLine {
            seed_run: Some(42),
            ..line
        };
        let text = seeded.to_line();
        assert!(text.contains(r#""seed_run":42"#), "{text}");
        assert_eq!(PathLine::parse(text.trim_end()).unwrap(), seeded);
        assert_eq!(seeded.key().3, Some(42));
    }

    #[test]
    fn a_non_finite_waypoint_reads_back_as_nan() {
        let line = PathLine {
            scenario: "s".into(),
            query: 0,
            planner: "p".into(),
            status: Status::Invalid,
            length: None,
            path: vec![Point::new(f64::NAN, 1.0)],
            seed_run: None,
        };
        let text = line.to_line();
        assert!(text.contains("[[null,1.0]]"), "{text}");
        let back = PathLine::parse(text.trim_end()).unwrap();
        assert!(back.path[0].x.is_nan() && back.path[0].y == 1.0);
    }

    #[test]
    fn heads_skip_the_waypoints_and_wanted_lines_come_whole() {
        let dir = std::env::temp_dir().join(format!("pathbench-heads-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("paths.jsonl");
        let text = concat!(
            r#"{"scenario":"m-1","query":0,"planner":"astar","status":"ok","length":2.5,"path":[[0,0],[1.5,2]]}"#,
            "\n",
            r#"{"scenario":"m-1","query":1,"planner":"astar","status":"ok","length":1.0,"path":[[0,0],[1,0]]}"#,
            "\n\n{oops\n"
        );
        std::fs::write(&file, text).unwrap();
        let mut seen = Vec::new();
        let err = for_each_head(
            &file,
            |h| h.query == 1,
            |h, line| seen.push((h.query, h.length, line.map(|l| l.path))),
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            seen,
            vec![
                (0, Some(2.5), None),
                (
                    1,
                    Some(1.0),
                    Some(vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)])
                ),
            ]
        );
        assert!(err.contains("paths.jsonl:4:"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
