//! Planner names to planners: the built-ins of [`planners::catalogue`] and the external
//! planners of a config.

use std::sync::Arc;
use std::time::Duration;

use planners::Planner;

use crate::Error;
use crate::config::ExternalEntry;
use crate::external::ExternalPlanner;

/// The built-in planner called `name` ([`planners::catalogue`]), or `None` for an unknown name.
pub fn planner(name: &str) -> Option<Arc<dyn Planner>> {
    planners::catalogue::find(name).map(|e| e.planner())
}

/// The exact reference planner, whose lengths are every record's `optimal`.
pub fn reference() -> Arc<dyn Planner> {
    planners::catalogue::reference().planner()
}

/// Resolves a list of names, naming the first unknown one. A name of an `external` entry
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
            planner(n).ok_or_else(|| Error::config("planners", crate::config::unknown_planner(n)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_known_name_resolves_to_itself() {
        for name in crate::config::all_planners() {
            assert_eq!(planner(name).unwrap().name(), name);
        }
        let err = planners(&["nope".to_string()], &[], Duration::from_secs(1))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(err.contains("unknown planner `nope`"), "{err}");
    }
}
