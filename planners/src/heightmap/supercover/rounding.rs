//! `floor`, `ceil`, `round` and the integer test of `f64` without libm calls: the default x86-64
//! target has no rounding instruction, so `f64::floor` and friends are function calls, and the
//! walk makes several per cell. Each helper equals its `std` counterpart bit for bit (integer
//! results: as `std`'s result cast with `as i64`), using the exact truncating cast for
//! `|v| < 2^52`, where `v - trunc(v)` is exact, and `std` beyond.

/// 2^52: from here on every `f64` is an integer.
const EXACT: f64 = 4_503_599_627_370_496.0;

/// `v.floor() as i64`.
pub(super) fn floor_i(v: f64) -> i64 {
    let i = v as i64;
    if (i as f64) > v {
        i.saturating_sub(1)
    } else {
        i
    }
}

/// `v.ceil() as i64`.
pub(super) fn ceil_i(v: f64) -> i64 {
    let i = v as i64;
    if (i as f64) < v {
        i.saturating_add(1)
    } else {
        i
    }
}

/// `v.round()` (half away from zero, sign of zero kept).
pub(super) fn round(v: f64) -> f64 {
    if v.is_nan() || v.abs() >= EXACT {
        return v.round();
    }
    let t = (v as i64) as f64;
    let d = v - t;
    let r = if d >= 0.5 {
        t + 1.0
    } else if d <= -0.5 {
        t - 1.0
    } else {
        t
    };
    r.copysign(v)
}

/// `v.fract() == 0.0`.
pub(super) fn is_integer(v: f64) -> bool {
    if v.abs() < EXACT {
        (v as i64) as f64 == v
    } else {
        v.fract() == 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agree_with_std() {
        let mut vals = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            -2.5,
            0.49999999999999994,
            -0.49999999999999994,
            1e-300,
            -1e-300,
            3.0,
            -3.0,
            7.999999999999999,
            -7.999999999999999,
            EXACT,
            -EXACT,
            EXACT - 0.5,
            1e17,
            -1e17,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MAX,
            f64::MIN,
            9.3e18,
            -9.3e18,
        ];
        let mut x = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let scale = [1.0, 1000.0, 1e-3, 1e15][(x % 4) as usize];
            vals.push(((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * scale);
            vals.push(((x % 4001) as f64 - 2000.0) * 0.25);
        }
        for v in vals {
            assert_eq!(floor_i(v), v.floor() as i64, "floor {v}");
            assert_eq!(ceil_i(v), v.ceil() as i64, "ceil {v}");
            assert_eq!(round(v).to_bits(), v.round().to_bits(), "round {v}");
            assert_eq!(is_integer(v), v.fract() == 0.0, "integer {v}");
        }
    }
}
