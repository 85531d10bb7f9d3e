//! A criterion measurement of the CPU time of the benchmarking thread, for machines shared
//! with other work, where wall time also counts the time the thread waited for a core.
//!
//! It reads the thread's time on a CPU (ns) from `/proc/thread-self/schedstat` (Linux), whose
//! resolution is the scheduler tick at worst, so it suits iterations of tens of milliseconds
//! and more. Values are nanoseconds and print as durations.

use criterion::measurement::{Measurement, ValueFormatter, WallTime};

/// CPU time of the current thread; see the module doc.
pub struct CpuTime(WallTime);

impl Default for CpuTime {
    fn default() -> Self {
        CpuTime(WallTime)
    }
}

/// The thread's CPU time so far, ns (0 where `/proc/thread-self/schedstat` cannot be read).
pub fn thread_cpu_ns() -> u64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse().ok())
        .unwrap_or(0)
}

impl Measurement for CpuTime {
    type Intermediate = u64;
    type Value = u64;

    fn start(&self) -> u64 {
        thread_cpu_ns()
    }

    fn end(&self, start: u64) -> u64 {
        thread_cpu_ns().saturating_sub(start)
    }

    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }

    fn zero(&self) -> u64 {
        0
    }

    fn to_f64(&self, value: &u64) -> f64 {
        *value as f64
    }

    fn formatter(&self) -> &dyn ValueFormatter {
        self.0.formatter()
    }
}
