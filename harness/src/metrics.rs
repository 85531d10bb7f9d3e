//! Path metrics recorded per run: Euclidean length, total and sharpest turning angle, and timing
//! statistics.

use scenarios::Point;

/// The Euclidean length of a polyline.
pub fn path_length(path: &[Point]) -> f64 {
    path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// The absolute turning angle (radians) at each interior waypoint of a polyline, skipping
/// zero-length segments.
fn turns(path: &[Point]) -> Vec<f64> {
    let dirs: Vec<_> = path
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|d| d.norm() > 0.0)
        .collect();
    dirs.windows(2)
        .map(|d| {
            let cross = d[0].x * d[1].y - d[0].y * d[1].x;
            cross.atan2(d[0].dot(&d[1])).abs()
        })
        .collect()
}

/// The total absolute turning angle (radians) along a polyline, skipping zero-length segments.
pub fn turning(path: &[Point]) -> f64 {
    // An empty float sum is -0.0; a straight path turns by 0.
    turns(path).iter().sum::<f64>() + 0.0
}

/// The sharpest single turn (radians) along a polyline; 0 for a straight one.
pub fn turning_max(path: &[Point]) -> f64 {
    turns(path).into_iter().fold(0.0, f64::max)
}

/// `length / optimal`, 1 when both are zero, `None` without an optimum.
pub fn ratio(length: f64, optimal: Option<f64>) -> Option<f64> {
    let opt = optimal?;
    if opt > 0.0 {
        Some(length / opt)
    } else if length == 0.0 {
        Some(1.0)
    } else {
        None
    }
}

/// The median (mean of the middle two for an even count) and the mean of `samples`, in the
/// samples' unit; `(0, 0)` for none.
pub fn median_and_mean(samples: &mut [u64]) -> (u64, u64) {
    if samples.is_empty() {
        return (0, 0);
    }
    samples.sort_unstable();
    let n = samples.len();
    let median = if n % 2 == 1 {
        samples[n / 2]
    } else {
        (samples[n / 2 - 1] + samples[n / 2]) / 2
    };
    let mean = (samples.iter().map(|&s| s as u128).sum::<u128>() / n as u128) as u64;
    (median, mean)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn length_and_turning_of_an_l() {
        let path = [Point::new(0., 0.), Point::new(3., 0.), Point::new(3., 4.)];
        assert_eq!(path_length(&path), 7.0);
        assert!((turning(&path) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(turning(&path[..2]), 0.0);
    }

    #[test]
    fn ratios() {
        assert_eq!(ratio(3.0, Some(2.0)), Some(1.5));
        assert_eq!(ratio(0.0, Some(0.0)), Some(1.0));
        assert_eq!(ratio(1.0, None), None);
    }

    #[test]
    fn medians() {
        assert_eq!(median_and_mean(&mut [5, 1, 3]), (3, 3));
        assert_eq!(median_and_mean(&mut [4, 1, 3, 2]), (2, 2));
        assert_eq!(median_and_mean(&mut []), (0, 0));
    }
}
