//! `manifest.json`: what produced a run folder (version, git revision, compiler, CPU, threads,
//! seed, the whole config, start and end time) and whether the run completed.

use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

use serde::{Deserialize, Serialize};

use crate::config::SweepConfig;
use crate::output::write_atomic;
use crate::sweep::Shard;

/// The manifest of a run folder.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Manifest {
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
    /// The calibration workload's median time in this process, ns ([`crate::calibrate`]):
    /// `compare` divides planner times by it.
    pub calibration_ns: u64,
    /// Scenario ids of this run, in sweep order.
    pub scenarios: Vec<String>,
    /// The whole config.
    pub config: SweepConfig,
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

impl Manifest {
    /// A manifest for a run starting now.
    pub fn new(
        cfg: &SweepConfig,
        threads: usize,
        shard: Option<Shard>,
        command: &str,
        scenarios: Vec<String>,
    ) -> Manifest {
        Manifest {
            version: env!("CARGO_PKG_VERSION").to_string(),
            git_revision: env!("PATHBENCH_GIT_REV").to_string(),
            rustc: env!("PATHBENCH_RUSTC").to_string(),
            cpu: cpu_model(),
            cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
            threads,
            seed: cfg.seed,
            shard: shard.map(|s| format!("{}/{}", s.index, s.count)),
            command: command.to_string(),
            started: utc_now(),
            finished: None,
            complete: false,
            interrupted: false,
            calibration_ns: 0,
            scenarios,
            config: cfg.clone(),
            planner_configs: Default::default(),
            missing_shards: Vec::new(),
            incomplete_shards: Vec::new(),
        }
    }

    /// Marks the run finished (or interrupted).
    pub fn finish(&mut self, interrupted: bool) {
        self.finished = Some(utc_now());
        self.interrupted = interrupted;
        self.complete = !interrupted;
    }

    /// Writes `dir/manifest.json` atomically.
    pub fn write(&self, dir: &Path) -> std::io::Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(std::io::Error::other)?;
        write_atomic(&dir.join("manifest.json"), text.as_bytes())
    }

    /// Reads `dir/manifest.json`.
    pub fn read(dir: &Path) -> Result<Manifest, String> {
        let path = dir.join("manifest.json");
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        serde_json::from_str(&text).map_err(|e| format!("{}:{}: {e}", path.display(), e.line()))
    }
}

/// Checks that `--resume` into `dir` asks for the run its `manifest.json` recorded: the same
/// resolved config, shard and scenario ids. A folder without a manifest passes (nothing was
/// recorded yet). The error names the first field that differs, with both values.
pub fn check_resume(
    dir: &Path,
    cfg: &SweepConfig,
    shard: Option<Shard>,
    ids: &[String],
) -> Result<(), String> {
    let path = dir.join("manifest.json");
    if !path.exists() {
        return Ok(());
    }
    let old = Manifest::read(dir)?;
    let differ = |field: &str, here: &serde_json::Value, there: &serde_json::Value| {
        format!(
            "--resume: {field} is {} here but {} in {}",
            shown(here),
            shown(there),
            path.display()
        )
    };
    let shard = shard.map(|s| format!("{}/{}", s.index, s.count));
    if shard != old.shard {
        return Err(differ("shard", &shard.into(), &old.shard.into()));
    }
    let (here, there) = (to_fields(cfg)?, to_fields(&old.config)?);
    for (field, value) in &here {
        let recorded = there.get(field).unwrap_or(&serde_json::Value::Null);
        if value != recorded {
            return Err(differ(field, value, recorded));
        }
    }
    if ids != old.scenarios.as_slice() {
        return Err(format!(
            "--resume: the scenario ids differ from those recorded in {}",
            path.display()
        ));
    }
    Ok(())
}

/// The fields of a config as a JSON object.
fn to_fields(cfg: &SweepConfig) -> Result<serde_json::Map<String, serde_json::Value>, String> {
    match serde_json::to_value(cfg).map_err(|e| e.to_string())? {
        serde_json::Value::Object(m) => Ok(m),
        other => Err(format!("config serialised as {other}")),
    }
}

/// A value as a message shows it: strings bare, `none` for null, JSON otherwise.
fn shown(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Null => "none".into(),
        v => v.to_string(),
    }
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string())
}

/// The current UTC time as `YYYY-MM-DDTHH:MM:SSZ`.
pub fn utc_now() -> String {
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    format_utc(secs)
}

/// Formats seconds since the Unix epoch as RFC 3339 UTC (civil-from-days, H. Hinnant).
pub fn format_utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utc_formatting() {
        assert_eq!(format_utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(format_utc(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(format_utc(1_796_917_200), "2026-12-10T15:40:00Z");
    }
}
