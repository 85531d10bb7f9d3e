//! The largest values the harness accepts for its counts and time limits, and the checks that
//! turn a value beyond them into a usage error naming the flag or config field.
//!
//! The bounds keep every product the sweep computes (runs, time budgets, allocations sized by a
//! count) far from overflow and from exhausting memory before the first run starts.

use crate::Error;

/// The longest per-run time limit, seconds (one day).
pub const MAX_TIMEOUT_S: f64 = 86_400.0;

/// The most timed repeats of every prepare and query.
pub const MAX_REPEATS: u32 = 1_000;

/// The most maps per (family, obstacle count).
pub const MAX_MAPS: usize = 10_000;

/// The most queries per map (and per generated scenario).
pub const MAX_QUERIES: usize = 10_000;

/// The most worker threads (0 still means one per core).
pub const MAX_THREADS: usize = 256;

/// The most generated scenarios of one sweep (families x obstacle counts x maps); they are all
/// built before the first run.
pub const MAX_SCENARIOS: usize = 100_000;

/// The most runs of one sweep (scenarios x queries x planners).
pub const MAX_RUNS: usize = 10_000_000;

/// The most obstacles one generated map may have (the generators' own limit).
pub use scenarios::generators::MAX_OBSTACLES;

/// Checks a per-run time limit: positive, finite and at most [`MAX_TIMEOUT_S`]. `field` is the
/// flag or config field named in the error.
pub fn check_timeout(field: &str, seconds: f64) -> Result<(), Error> {
    if !(seconds.is_finite() && seconds > 0.0) {
        return Err(Error::config(
            field,
            format!(
                "must be a positive number of seconds, got {}",
                number(seconds)
            ),
        ));
    }
    if seconds > MAX_TIMEOUT_S {
        return Err(Error::config(
            field,
            format!(
                "{} s is more than the limit of {MAX_TIMEOUT_S} s (one day)",
                number(seconds)
            ),
        ));
    }
    Ok(())
}

/// Checks that `value` of `field` lies in `1..=max`.
pub fn check_count(field: &str, value: usize, max: usize) -> Result<(), Error> {
    if value == 0 {
        return Err(Error::config(field, "at least 1"));
    }
    check_at_most(field, value, max)
}

/// Checks that `value` of `field` is at most `max`.
pub fn check_at_most(field: &str, value: usize, max: usize) -> Result<(), Error> {
    if value > max {
        return Err(Error::config(
            field,
            format!("{value} is more than the limit of {max}"),
        ));
    }
    Ok(())
}

/// Checks a thread count: 0 (one per core) up to [`MAX_THREADS`].
pub fn check_threads(field: &str, threads: usize) -> Result<(), Error> {
    check_at_most(field, threads, MAX_THREADS)
}

/// A number for a message: plain between 1e-6 and 1e15 in magnitude, in `e` notation beyond
/// (so `1e300` does not print as 301 digits).
pub fn number(x: f64) -> String {
    scenarios::math::short(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_numbers_print_short() {
        assert_eq!(number(1e300), "1e300");
        assert_eq!(number(2.5), "2.5");
        assert_eq!(number(-3e20), "-3e20");
        assert_eq!(number(1e15), "1000000000000000");
    }

    #[test]
    fn timeouts_are_bounded() {
        assert!(check_timeout("--timeout", 10.0).is_ok());
        assert!(check_timeout("--timeout", MAX_TIMEOUT_S).is_ok());
        let err = check_timeout("--timeout", 1e300).unwrap_err().to_string();
        assert_eq!(
            err,
            "error: --timeout: 1e300 s is more than the limit of 86400 s (one day)"
        );
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(check_timeout("timeout_s", bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn counts_name_their_field() {
        assert_eq!(
            check_count("--maps", 0, MAX_MAPS).unwrap_err().to_string(),
            "error: --maps: at least 1"
        );
        assert_eq!(
            check_count("--maps", MAX_MAPS + 1, MAX_MAPS)
                .unwrap_err()
                .to_string(),
            "error: --maps: 10001 is more than the limit of 10000"
        );
        assert!(check_threads("--threads", 0).is_ok());
        assert!(check_threads("--threads", 100_000).is_err());
    }
}
