//! The `ompl-*` planners of [`planners::ompl`]: each runs as the OMPL driver
//! (`peers/ompl/build/pathbench-ompl`, built by `peers/ompl/build.sh`) speaking the
//! external-planner protocol. The driver's path comes from `--ompl-driver` or the environment
//! variable [`DRIVER_ENV`]; without either, naming an `ompl-*` planner is a usage error that says
//! how to build it, and everything else runs as before.

use std::path::PathBuf;
use std::sync::OnceLock;
use std::time::Duration;

use planners::ompl::{OMPL_KEYS, OmplEntry};
use planners::params::{Settings, split_spec};

use crate::external::{ExternalPlanner, ExternalSpec};

/// The environment variable naming the driver.
pub const DRIVER_ENV: &str = "PATHBENCH_OMPL";

/// The driver given by `--ompl-driver`, which wins over [`DRIVER_ENV`].
static FLAG: OnceLock<PathBuf> = OnceLock::new();

/// How much longer than its time budget an OMPL query may stay silent before its child is
/// killed (the harness's own `--timeout` comes first when it is shorter).
const REPLY_SLACK: Duration = Duration::from_secs(10);

/// Sets the driver from `--ompl-driver` for the rest of the process (the first call wins).
pub fn set_driver(path: PathBuf) {
    let _ = FLAG.set(path);
}

/// The driver's path: `--ompl-driver`, else [`DRIVER_ENV`], else `None`.
pub fn driver() -> Option<PathBuf> {
    FLAG.get().cloned().or_else(|| {
        std::env::var_os(DRIVER_ENV)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    })
}

/// The message for an `ompl-*` planner when no driver is set.
pub fn no_driver(name: &str) -> String {
    format!(
        "planner `{name}` runs through the OMPL driver, which is not set: install OMPL \
         (apt-get install -y libompl-dev ompl-demos), build the driver with \
         `bash peers/ompl/build.sh`, then set {DRIVER_ENV}=peers/ompl/build/pathbench-ompl or \
         pass --ompl-driver PATH"
    )
}

/// The OMPL planner a spec names (`ompl-rrtstar`, `ompl-bitstar:time=0.5,seed=3`), started once
/// to check its `hello`; `None` when the spec names no OMPL planner, `Err` for a bad key or
/// value, a missing driver, or a driver that does not answer. `limit` bounds the `hello`
/// reply; later replies may take the query's time budget plus [`REPLY_SLACK`].
pub fn planner(spec: &str, limit: Duration) -> Option<Result<ExternalPlanner, String>> {
    let entry = planners::ompl::find(spec)?;
    Some(build(entry, spec, limit))
}

fn build(entry: &OmplEntry, spec: &str, limit: Duration) -> Result<ExternalPlanner, String> {
    let (_, given) = split_spec(spec).map_err(|why| format!("planner `{spec}`: {why}"))?;
    let bad = |why: String| format!("planner `{}`: {why}", entry.name);
    let settings = Settings::resolve(OMPL_KEYS, &given).map_err(bad)?;
    let budget = check_settings(&settings).map_err(bad)?;
    let seed: u64 = settings.get("seed").map_err(|e| bad(e.to_string()))?;
    let driver = driver().ok_or_else(|| no_driver(entry.name))?;
    let mut argv = vec![
        driver.to_string_lossy().into_owned(),
        entry.driver_name.to_string(),
    ];
    argv.extend(
        settings
            .text()
            .split(',')
            .filter(|kv| !kv.is_empty() && !kv.starts_with("seed="))
            .map(String::from),
    );
    let spec = ExternalSpec {
        name: spec.to_string(),
        argv,
    };
    let reply_limit = limit.max(budget.saturating_add(REPLY_SLACK));
    let planner = ExternalPlanner::probe(&spec, reply_limit).map_err(|e| {
        format!(
            "{e} (the OMPL driver comes from --ompl-driver or {DRIVER_ENV}; build it with \
             `bash peers/ompl/build.sh`)"
        )
    })?;
    Ok(planner.with_config(settings.text()).randomised(seed))
}

/// The time budget of `settings`, after checking every key's value.
fn check_settings(settings: &Settings) -> Result<Duration, String> {
    let time: f64 = settings.get("time").map_err(|e| e.to_string())?;
    let range: f64 = settings.get("range").map_err(|e| e.to_string())?;
    settings
        .get::<bool>("simplify")
        .map_err(|e| e.to_string())?;
    settings.get::<u32>("seed").map_err(|e| e.to_string())?;
    if !(time > 0.0 && time <= 86_400.0) {
        return Err(format!("time: `{time}` is not in (0, 86400] seconds"));
    }
    if !(range >= 0.0 && range.is_finite()) {
        return Err(format!("range: `{range}` is not a non-negative number"));
    }
    Ok(Duration::from_secs_f64(time))
}

/// Whether `name` (without keys) is an OMPL planner's.
pub fn is_ompl(name: &str) -> bool {
    planners::ompl::find(name).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_checked_before_the_driver_is_looked_for() {
        let err = |spec: &str| {
            planner(spec, Duration::from_secs(1))
                .unwrap()
                .err()
                .unwrap_or_default()
        };
        assert!(err("ompl-rrtstar:time=0").contains("time:"));
        assert!(err("ompl-rrtstar:simplify=maybe").contains("simplify"));
        assert!(err("ompl-rrtstar:seed=-1").contains("seed"));
        assert!(err("ompl-rrtstar:depth=3").contains("unknown key `depth`"));
        assert!(planner("rrtstar", Duration::from_secs(1)).is_none());
    }

    #[test]
    fn without_a_driver_the_message_names_build_sh() {
        if driver().is_some() {
            return;
        }
        let err = planner("ompl-bitstar", Duration::from_secs(1))
            .unwrap()
            .err()
            .unwrap_or_default();
        assert!(err.contains("bash peers/ompl/build.sh"), "{err}");
        assert!(err.contains(DRIVER_ENV), "{err}");
    }
}
