//! `paths.jsonl`: one JSON object a line, `{"scenario", "query", "planner", "status", "length",
//! "path": [[x, y], ...]}`, as the harness writes it; read here for the gallery.

use std::path::Path;

use scenarios::Point;
use serde::Deserialize;

use crate::error::ReportError;
use crate::record::Status;

/// One line of `paths.jsonl`.
#[derive(Debug, Clone, PartialEq)]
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
    /// The waypoints (empty without a path).
    pub path: Vec<Point>,
}

#[derive(Deserialize)]
struct Raw {
    scenario: String,
    query: usize,
    planner: String,
    status: Status,
    length: Option<f64>,
    #[serde(default)]
    path: Vec<[f64; 2]>,
}

/// Parses `text` (the contents of `file`); blank lines are skipped. A bad line is an error
/// naming the file and its 1-based line.
pub fn parse_paths(text: &str, file: &str) -> Result<Vec<PathLine>, ReportError> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let raw: Raw = serde_json::from_str(line).map_err(|e| ReportError::Parse {
            file: file.to_string(),
            line: k + 1,
            message: e.to_string(),
        })?;
        out.push(PathLine {
            scenario: raw.scenario,
            query: raw.query,
            planner: raw.planner,
            status: raw.status,
            length: raw.length,
            path: raw.path.iter().map(|p| Point::new(p[0], p[1])).collect(),
        });
    }
    Ok(out)
}

/// Reads and parses `path`.
pub fn read_paths(path: &Path) -> Result<Vec<PathLine>, ReportError> {
    let text = std::fs::read_to_string(path).map_err(|e| ReportError::io(path, e))?;
    parse_paths(&text, &path.display().to_string())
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
}
