//! Planner names to planners: the built-ins of [`planners::catalogue`] with their keys
//! (`potential:k_rep=2`), the planners a program linking the harness adds
//! ([`crate::Pathbench::planner`]), and the external planners of a config.
//!
//! A planner's record name is its spec as the config gives it: `potential` for the defaults,
//! `potential:k_rep=2` for a configuration, so rows of two configurations of one planner never
//! share a key. Every record also carries the resolved settings (`planner_config`).

use std::sync::{Arc, OnceLock};
use std::time::Duration;

use planners::catalogue::Entry;
use planners::params::split_spec;
use planners::{Planner, Precision, Prepared, Settings};
use scenarios::World;

use crate::Error;
use crate::config::ExternalEntry;
use crate::external::ExternalPlanner;

/// The planners added by the program linking the harness, set once before any command runs.
static ADDED: OnceLock<Vec<Arc<dyn Planner>>> = OnceLock::new();

/// Adds `planners` to every command of this process: they resolve by name, join every preset's
/// planner list and `--planners all`. Once per process; `Err` for a name that is not a valid
/// planner name, is a built-in's, or is given twice, or when planners were already added.
pub fn add(planners: Vec<Arc<dyn Planner>>) -> Result<(), String> {
    for (k, p) in planners.iter().enumerate() {
        let name = p.name();
        check_name(name)?;
        if planners::catalogue::find(name).is_some() {
            return Err(format!(
                "planner `{name}`: a built-in planner has this name; choose another"
            ));
        }
        if planners[..k].iter().any(|o| o.name() == name) {
            return Err(format!("planner `{name}` is added twice"));
        }
    }
    ADDED
        .set(planners)
        .map_err(|_| "planners can be added once per process".to_string())
}

/// The planners [`add`] added (none unless a program linking the harness added some).
pub fn added() -> &'static [Arc<dyn Planner>] {
    ADDED.get().map_or(&[], Vec::as_slice)
}

/// `Err` unless `name` is 1 to 64 letters, digits and `_.+-` (so it cannot hold the `:` `,`
/// `=` of a planner spec, nor a path separator).
pub fn check_name(name: &str) -> Result<(), String> {
    let ok = !name.is_empty()
        && name.len() <= 64
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_.+-".contains(c));
    if ok {
        Ok(())
    } else {
        Err(format!(
            "`{name}`: a planner name is 1 to 64 characters of letters, digits and _.+-"
        ))
    }
}

/// The names of the built-in planners `keep` accepts, then every added planner's.
pub fn names(keep: impl Fn(&Entry) -> bool) -> Vec<&'static str> {
    let mut names = planners::catalogue::names(keep);
    names.extend(added().iter().map(|p| p.name()));
    names
}

/// The added planner called `name`.
fn added_planner(name: &str) -> Option<&'static Arc<dyn Planner>> {
    added().iter().find(|p| p.name() == name)
}

/// Whether `name` is a built-in, an OMPL ([`crate::ompl`]) or an added planner.
pub fn is_known(name: &str) -> bool {
    planners::catalogue::find(name).is_some()
        || crate::ompl::is_ompl(name)
        || added_planner(name).is_some()
}

/// How long an OMPL driver may take to answer `hello` when a spec is resolved outside a run.
const OMPL_HELLO_LIMIT: Duration = Duration::from_secs(10);

/// The planner a spec names (`astar`, `potential:k_rep=2,influence=4`), built-in or added,
/// with its resolved settings; `None` for an unknown name, `Err` for keys it does not take or
/// values it refuses (the message starts with the spec).
pub fn resolve(spec: &str) -> Option<Result<Arc<dyn Planner>, String>> {
    let (name, given) = match split_spec(spec) {
        Ok(parts) => parts,
        Err(why) => return Some(Err(format!("planner `{spec}`: {why}"))),
    };
    if let Some(ompl) = crate::ompl::planner(spec, OMPL_HELLO_LIMIT) {
        return Some(ompl.map(|p| Arc::new(p) as Arc<dyn Planner>));
    }
    if let Some(p) = added_planner(name) {
        if given.is_empty() {
            return Some(Ok(p.clone()));
        }
        return Some(Err(format!("planner `{name}` takes no keys")));
    }
    let entry = planners::catalogue::find(name)?;
    Some(
        entry
            .configured(&given)
            .map(|(planner, settings)| configured(spec, planner, settings))
            .map_err(|why| format!("planner `{name}`: {why}")),
    )
}

/// `planner` under the record name `spec`, reporting `settings` as its configuration.
fn configured(spec: &str, planner: Arc<dyn Planner>, settings: Settings) -> Arc<dyn Planner> {
    if spec == planner.name() && settings.text().is_empty() {
        return planner;
    }
    let label: &'static str = if spec == planner.name() {
        planner.name()
    } else {
        // One leaked string per configured planner of a sweep: its name for the process's life.
        Box::leak(spec.to_string().into_boxed_str())
    };
    Arc::new(Configured {
        label,
        config: settings.text(),
        inner: planner,
    })
}

/// A built-in planner under its spec's name, with its resolved settings.
struct Configured {
    label: &'static str,
    config: String,
    inner: Arc<dyn Planner>,
}

impl Planner for Configured {
    fn name(&self) -> &'static str {
        self.label
    }

    fn precision(&self) -> Precision {
        self.inner.precision()
    }

    fn config(&self) -> String {
        self.config.clone()
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        self.inner.prepare(world)
    }
}

/// The exact reference planner, whose lengths are every record's `optimal`.
pub fn reference() -> Arc<dyn Planner> {
    planners::catalogue::reference().planner()
}

/// Resolves a list of specs, naming the first unknown one. A name of an `external` entry
/// starts its command once to check its `hello` ([`ExternalPlanner::probe`]); `reply_limit`
/// bounds each of its replies.
pub fn planners(
    names: &[String],
    external: &[ExternalEntry],
    reply_limit: Duration,
) -> Result<Vec<Arc<dyn Planner>>, Error> {
    names
        .iter()
        .map(|n| {
            if let Some(entry) = external.iter().find(|e| &e.name == n) {
                let planner = ExternalPlanner::probe(&entry.spec()?, reply_limit)?;
                return Ok(Arc::new(planner) as Arc<dyn Planner>);
            }
            if let Some(ompl) = crate::ompl::planner(n, reply_limit) {
                return ompl
                    .map(|p| Arc::new(p) as Arc<dyn Planner>)
                    .map_err(|why| Error::config("planners", why));
            }
            resolve(n)
                .unwrap_or_else(|| Err(crate::config::unknown_planner(n)))
                .map_err(|why| Error::config("planners", why))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_known_name_resolves_to_itself() {
        for name in crate::config::all_planners() {
            assert_eq!(resolve(name).unwrap().unwrap().name(), name);
        }
        let err = planners(&["nope".to_string()], &[], Duration::from_secs(1))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(err.contains("unknown planner `nope`"), "{err}");
    }

    #[test]
    fn a_configured_planner_carries_its_spec_and_settings() {
        let p = resolve("potential:k_rep=2").unwrap().unwrap();
        assert_eq!(p.name(), "potential:k_rep=2");
        assert!(p.config().contains("k_rep=2,"), "{}", p.config());
        let plain = resolve("potential").unwrap().unwrap();
        assert_eq!(plain.name(), "potential");
        assert!(plain.config().contains("k_rep=25,"), "{}", plain.config());
        assert_eq!(resolve("astar").unwrap().unwrap().config(), "");
        let err = resolve("potential:rho=1")
            .unwrap()
            .err()
            .unwrap_or_default();
        assert!(
            err.contains("unknown key `rho` (known keys: k_att,"),
            "{err}"
        );
        let err = resolve("astar:w=2").unwrap().err().unwrap_or_default();
        assert!(err.contains("it takes no keys"), "{err}");
        assert!(resolve("nope:k=1").is_none());
    }
}
