//! Sine and cosine from `+`, `-`, `*`, `/` and `round` only, so generated coordinates do not
//! depend on the platform's libm (whose `sin`/`cos` may differ in the last bit between systems).
//! Accuracy is about 1e-16 relative on the angles the generators use (`|theta| <= 4 pi`).

use std::f64::consts::FRAC_PI_2;

/// `(sin theta, cos theta)` for a finite `theta` of moderate size.
pub(crate) fn sin_cos(theta: f64) -> (f64, f64) {
    let k = (theta / FRAC_PI_2).round();
    let r = theta - k * FRAC_PI_2;
    let (s, c) = (sin_poly(r), cos_poly(r));
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// Taylor series of sin on `|r| <= pi/4` up to `r^15`, in nested (Horner) form.
fn sin_poly(r: f64) -> f64 {
    let r2 = r * r;
    let mut acc = 1.0;
    for n in [
        14.0 * 15.0,
        12.0 * 13.0,
        10.0 * 11.0,
        8.0 * 9.0,
        6.0 * 7.0,
        4.0 * 5.0,
        2.0 * 3.0,
    ] {
        acc = 1.0 - r2 / n * acc;
    }
    r * acc
}

/// Taylor series of cos on `|r| <= pi/4` up to `r^16`, in nested (Horner) form.
fn cos_poly(r: f64) -> f64 {
    let r2 = r * r;
    let mut acc = 1.0;
    for n in [
        15.0 * 16.0,
        13.0 * 14.0,
        11.0 * 12.0,
        9.0 * 10.0,
        7.0 * 8.0,
        5.0 * 6.0,
        3.0 * 4.0,
        1.0 * 2.0,
    ] {
        acc = 1.0 - r2 / n * acc;
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_std_closely() {
        for k in -4000..=4000 {
            let t = k as f64 * 0.00314159;
            let (s, c) = sin_cos(t);
            assert!((s - t.sin()).abs() < 1e-15, "sin {t}");
            assert!((c - t.cos()).abs() < 1e-15, "cos {t}");
        }
    }

    #[test]
    fn quadrant_points() {
        let (s, c) = sin_cos(FRAC_PI_2);
        assert_eq!((s, c.abs() < 1e-16), (1.0, true));
        let (s, c) = sin_cos(0.0);
        assert_eq!((s, c), (0.0, 1.0));
    }
}
