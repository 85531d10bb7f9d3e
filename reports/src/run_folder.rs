//! The run folder's layout and its `manifest.json`: [`Manifest`] is the one struct the harness
//! writes and every reader (`report`, `compare`, `merge`, `--resume`) reads, and
//! [`scenario_file`] the one place naming a scenario's file in a folder.

use std::path::{Component, Path, PathBuf};

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::error::ReportError;

/// The manifest of a run folder: what produced it and whether it completed. `C` is the config
/// type: the harness writes and reads its own sweep config; the reports read it as a
/// [`RecordedConfig`]. Fields added after the first format have serde defaults, so older
/// folders (and the committed baseline) still read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest<C = RecordedConfig> {
    /// pathbench version.
    pub version: String,
    /// Git revision the binary was built from.
    pub git_revision: String,
    /// `rustc --version` of the build.
    pub rustc: String,
    /// CPU model.
    pub cpu: String,
    /// Logical cores of the machine.
    pub cores: usize,
    /// Worker threads used.
    pub threads: usize,
    /// The base seed.
    pub seed: u64,
    /// `K/N` when sharded.
    pub shard: Option<String>,
    /// The command line.
    pub command: String,
    /// Start time, UTC (RFC 3339).
    pub started: String,
    /// End time, UTC, once finished.
    pub finished: Option<String>,
    /// True once every run finished and the reports were drawn.
    pub complete: bool,
    /// True when Ctrl-C stopped the run (resume it with `--resume`).
    pub interrupted: bool,
    /// The calibration workload's median time in the writing process, ns: `compare` divides
    /// planner times by it (0 when not recorded).
    #[serde(default)]
    pub calibration_ns: u64,
    /// Scenario ids of this run, in sweep order.
    pub scenarios: Vec<String>,
    /// The whole config.
    pub config: C,
    /// Each planner's record name and its resolved settings (`planner_config`); empty in
    /// manifests written before planners took keys.
    #[serde(default)]
    pub planner_configs: std::collections::BTreeMap<String, String>,
    /// Of a merge with `--allow-partial`: the shards (`K/N`) that were not given.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub missing_shards: Vec<String>,
    /// Of a merge with `--allow-partial`: the shards given whose own run had not completed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub incomplete_shards: Vec<String>,
}

/// A manifest's config as the reports read it: its `name` (the preset), and every field
/// (the name included) as JSON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecordedConfig {
    /// The preset or config name.
    pub name: String,
    /// The other fields, by name.
    #[serde(flatten)]
    pub fields: serde_json::Map<String, serde_json::Value>,
}

impl RecordedConfig {
    /// The value of `field`, `null` when the config does not record it.
    pub fn field(&self, field: &str) -> &serde_json::Value {
        self.fields.get(field).unwrap_or(&serde_json::Value::Null)
    }
}

/// The manifest's path in the run folder `dir`.
pub fn manifest_file(dir: &Path) -> PathBuf {
    dir.join("manifest.json")
}

impl<C: DeserializeOwned> Manifest<C> {
    /// Reads `dir/manifest.json`; the error names the file and, when it does not parse, the
    /// line.
    pub fn read(dir: &Path) -> Result<Self, ReportError> {
        let path = manifest_file(dir);
        let text =
            std::fs::read_to_string(&path).map_err(|e| ReportError::io(&path, "cannot read", e))?;
        Self::parse(&text, &path)
    }

    /// Parses the text of a manifest read from `file` (named in the error).
    pub fn parse(text: &str, file: &Path) -> Result<Self, ReportError> {
        serde_json::from_str(text).map_err(|e| ReportError::Parse {
            file: file.display().to_string(),
            line: e.line(),
            message: e.to_string(),
        })
    }
}

impl<C: Serialize> Manifest<C> {
    /// The manifest as `manifest.json` holds it: pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Writes `dir/manifest.json` atomically ([`scenarios::files::write_atomic`]).
    pub fn write(&self, dir: &Path) -> Result<(), ReportError> {
        let path = manifest_file(dir);
        scenarios::files::write_atomic(&path, self.to_json().as_bytes())
            .map_err(|e| ReportError::io(&path, "cannot write", e))
    }

    /// Marks the run finished at `now` (UTC, RFC 3339), or interrupted.
    pub fn finish(&mut self, now: String, interrupted: bool) {
        self.finished = Some(now);
        self.interrupted = interrupted;
        self.complete = !interrupted;
    }
}

/// `dir/scenarios/<id stem>.json`, the id mapped by [`scenarios::files::file_stem`]; `None`
/// when that name would not be a single plain file name inside `dir/scenarios`.
pub fn scenario_file(dir: &Path, id: &str) -> Option<PathBuf> {
    let name = format!("{}.json", scenarios::files::file_stem(id));
    let mut parts = Path::new(&name).components();
    match (parts.next(), parts.next()) {
        (Some(Component::Normal(_)), None) => Some(dir.join("scenarios").join(name)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn baseline_dir() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../baselines/ci")
    }

    #[test]
    fn the_committed_baseline_manifest_reads() {
        let m: Manifest = Manifest::read(&baseline_dir()).unwrap();
        assert_eq!(m.config.name, "ci");
        assert!(m.complete && !m.interrupted);
        assert!(m.calibration_ns > 0);
        assert_eq!(m.config.field("seed"), &serde_json::json!(1));
        assert_eq!(m.config.field("no_such_field"), &serde_json::Value::Null);
        assert_eq!(
            m.scenarios.last().map(String::as_str),
            Some("movingai-arena")
        );
    }

    #[test]
    fn a_manifest_without_later_fields_reads() {
        let text = r#"{"version": "0.1.0", "git_revision": "x", "rustc": "r", "cpu": "c",
            "cores": 2, "threads": 1, "seed": 1, "command": "pathbench", "started": "s",
            "complete": true, "interrupted": false, "scenarios": [], "config": {"name": "ci"}}"#;
        let m: Manifest = Manifest::parse(text, Path::new("m.json")).unwrap();
        assert_eq!((m.calibration_ns, m.shard, m.finished), (0, None, None));
    }

    #[test]
    fn a_manifest_round_trips() {
        let mut m: Manifest = Manifest::read(&baseline_dir()).unwrap();
        m.shard = Some("1/2".into());
        m.finish("2026-12-16T18:00:00Z".into(), true);
        let back: Manifest = Manifest::parse(&m.to_json(), Path::new("m.json")).unwrap();
        assert_eq!(back, m);
        assert!(back.interrupted && !back.complete);
    }

    #[test]
    fn a_bad_manifest_names_file_and_line() {
        let err =
            Manifest::<RecordedConfig>::parse("{\n  \"version\": 3,\n", Path::new("o/m.json"))
                .unwrap_err()
                .to_string();
        assert!(err.starts_with("o/m.json:2: "), "{err}");
    }

    #[test]
    fn scenario_files_stay_inside_the_folder() {
        let dir = Path::new("out");
        for id in ["/some/dir/package", "../../x", "..", ".", "mixed-n10-s1"] {
            let p = scenario_file(dir, id).unwrap();
            assert_eq!(p.parent(), Some(dir.join("scenarios").as_path()), "{id}");
        }
    }
}
