//! A counting global allocator: per-thread live and peak heap bytes, so the harness can record
//! the peak heap a query needs (`peak_bytes`). Counting is per thread because each planner run
//! executes on its own thread; bytes freed by another thread than the one that allocated them
//! simply lower that thread's count (saturating at zero).

#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator wrapped with per-thread byte counters.
pub struct CountingAllocator;

thread_local! {
    static LIVE: Cell<usize> = const { Cell::new(0) };
    static PEAK: Cell<usize> = const { Cell::new(0) };
}

fn on_alloc(size: usize) {
    // `try_with`: during thread teardown the counters may be gone; then nothing is counted.
    let _ = LIVE.try_with(|live| {
        let now = live.get().saturating_add(size);
        live.set(now);
        let _ = PEAK.try_with(|peak| peak.set(peak.get().max(now)));
    });
}

fn on_free(size: usize) {
    let _ = LIVE.try_with(|live| live.set(live.get().saturating_sub(size)));
}

// SAFETY: every call is forwarded unchanged to the system allocator; the counters only observe.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        on_alloc(layout.size());
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        on_free(layout.size());
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        on_alloc(layout.size());
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        on_free(layout.size());
        on_alloc(new_size);
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Whether this allocator is the program's global allocator ([`crate::count_allocations!`]):
/// only then do [`peak_since`] measurements mean anything.
pub fn counting() -> bool {
    static COUNTING: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *COUNTING.get_or_init(|| {
        let before = LIVE.with(Cell::get);
        let probe = std::hint::black_box(Box::new([0u8; 64]));
        let after = LIVE.with(Cell::get);
        drop(probe);
        after > before
    })
}

/// Starts a peak measurement on this thread: the peak is reset to what is live now.
pub fn start_peak() -> usize {
    let live = LIVE.with(Cell::get);
    PEAK.with(|p| p.set(live));
    live
}

/// Bytes of peak heap above `baseline` (from [`start_peak`]) since the measurement started;
/// `None` when allocations are not counted ([`counting`]).
pub fn peak_since(baseline: usize) -> Option<u64> {
    counting().then(|| PEAK.with(Cell::get).saturating_sub(baseline) as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_sees_a_temporary_allocation() {
        let base = start_peak();
        let v: Vec<u8> = Vec::with_capacity(1 << 20);
        drop(v);
        let peak = peak_since(base).expect("this crate's tests install the allocator");
        assert!(peak >= 1 << 20, "{peak}");
        assert!(counting());
    }
}
