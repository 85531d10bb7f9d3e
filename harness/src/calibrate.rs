//! The calibration workload: a fixed computation timed in the same process as a sweep, so that
//! `compare` can divide every planner's time by it and judge speed as ratios that survive a
//! slower or busier machine. It mixes what planners do: a breadth-first search over a seeded
//! 128 x 128 grid (memory-bound, branchy) and a sort of 20 000 seeded integers.

use std::collections::VecDeque;
use std::hint::black_box;
use std::time::Instant;

const SIDE: usize = 128;

/// Runs the workload `rounds` times and returns the median time, in nanoseconds.
pub fn calibrate(rounds: usize) -> u64 {
    let mut samples: Vec<u64> = (0..rounds.max(1))
        .map(|_| {
            let t = Instant::now();
            black_box(workload());
            t.elapsed().as_nanos() as u64
        })
        .collect();
    crate::metrics::median_and_mean(&mut samples).0
}

/// The workload; returns a checksum so nothing is optimised away.
pub fn workload() -> u64 {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let blocked: Vec<bool> = (0..SIDE * SIDE).map(|_| next() % 10 < 3).collect();
    let mut dist = vec![u32::MAX; SIDE * SIDE];
    let mut queue = VecDeque::new();
    dist[0] = 0;
    queue.push_back(0usize);
    while let Some(k) = queue.pop_front() {
        let (i, j) = (k % SIDE, k / SIDE);
        let neighbours = [
            (i.wrapping_sub(1), j),
            (i + 1, j),
            (i, j.wrapping_sub(1)),
            (i, j + 1),
        ];
        for (ni, nj) in neighbours {
            if ni < SIDE && nj < SIDE {
                let n = nj * SIDE + ni;
                if !blocked[n] && dist[n] == u32::MAX {
                    dist[n] = dist[k] + 1;
                    queue.push_back(n);
                }
            }
        }
    }
    let mut values: Vec<u64> = (0..20_000).map(|_| next()).collect();
    values.sort_unstable();
    let reached: u64 = dist
        .iter()
        .filter(|&&d| d != u32::MAX)
        .map(|&d| d as u64)
        .sum();
    reached ^ values[values.len() / 2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn workload_is_deterministic_and_timed() {
        assert_eq!(workload(), workload());
        assert!(calibrate(1) > 0);
    }
}
