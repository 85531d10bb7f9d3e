//! `manifest.json`: what produced a run folder (version, git revision, compiler, CPU, threads,
//! seed, the whole config, start and end time) and whether the run completed. The struct is
//! [`reports::Manifest`], shared with every reader; here it is started and checked on resume.

use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

use crate::Error;
use crate::config::SweepConfig;
use crate::sweep::Shard;

/// The manifest of a run folder, its config the harness's [`SweepConfig`].
pub type Manifest = reports::Manifest<SweepConfig>;

/// A manifest for a run of `cfg` starting now: `threads` workers, `shard` of the sweep (none
/// for a whole one), the `command` line, and the `scenarios` ids in sweep order.
pub fn start(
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

/// Checks that `--resume` into `dir` asks for the run its `manifest.json` recorded: the same
/// resolved config, shard and scenario ids. A folder without a manifest passes (nothing was
/// recorded yet). The error names the first field that differs, with both values.
pub fn check_resume(
    dir: &Path,
    cfg: &SweepConfig,
    shard: Option<Shard>,
    ids: &[String],
) -> Result<(), Error> {
    let path = reports::run_folder::manifest_file(dir);
    if !path.exists() {
        return Ok(());
    }
    let old = Manifest::read(dir)?;
    let differ = |field: &str, here: &serde_json::Value, there: &serde_json::Value| {
        Error::config(
            "--resume",
            format!(
                "{field} is {} here but {} in {}",
                shown(here),
                shown(there),
                path.display()
            ),
        )
    };
    let shard = shard.map(|s| format!("{}/{}", s.index, s.count));
    if shard != old.shard {
        return Err(differ("shard", &shard.into(), &old.shard.into()));
    }
    let (here, there) = (to_fields(cfg), to_fields(&old.config));
    for (field, value) in &here {
        let recorded = there.get(field).unwrap_or(&serde_json::Value::Null);
        if value != recorded {
            return Err(differ(field, value, recorded));
        }
    }
    if ids != old.scenarios.as_slice() {
        return Err(Error::config(
            "--resume",
            format!(
                "the scenario ids differ from those recorded in {}",
                path.display()
            ),
        ));
    }
    Ok(())
}

/// The fields of a config as a JSON object (empty if it would not serialise as one, which a
/// struct of plain fields always does).
fn to_fields(cfg: &SweepConfig) -> serde_json::Map<String, serde_json::Value> {
    match serde_json::to_value(cfg) {
        Ok(serde_json::Value::Object(m)) => m,
        _ => serde_json::Map::new(),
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
    fn a_written_manifest_reads_back() {
        let dir = tempfile::tempdir().unwrap();
        let cfg = SweepConfig::preset("ci").unwrap();
        let mut m = start(&cfg, 1, None, "pathbench sweep", vec!["a".into()]);
        m.calibration_ns = 5;
        m.finish(utc_now(), false);
        m.write(dir.path()).unwrap();
        assert_eq!(Manifest::read(dir.path()).unwrap(), m);
        let loose: reports::Manifest = reports::Manifest::read(dir.path()).unwrap();
        assert_eq!(loose.config.name, "ci");
        assert_eq!((loose.complete, loose.calibration_ns), (true, 5));
    }

    #[test]
    fn the_committed_baseline_manifest_reads_with_its_config() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../baselines/ci");
        let m = Manifest::read(&dir).unwrap();
        assert_eq!(m.config.name, "ci");
        assert_eq!(
            m.config.movingai,
            SweepConfig::preset("ci").unwrap().movingai
        );
    }

    #[test]
    fn utc_formatting() {
        assert_eq!(format_utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(format_utc(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(format_utc(1_796_917_200), "2026-12-10T15:40:00Z");
    }
}
