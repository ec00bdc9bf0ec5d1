//! The sine and cosine of a body's joint angles, on the hot path.

use std::f64::consts::FRAC_PI_4;

/// `(sin x, cos x)` of an angle in radians.
///
/// Every step of every operator needs the sines and cosines of its four
/// joint angles (MODEL.md §2.1), and in a profile libm's `sincos` was the
/// largest single cost of a standing operator's step (BENCHMARKS.md): it
/// reduces any argument, and saves and restores the floating-point
/// environment on every call. An upright or leaning body's angles stay well
/// inside ±π/4, where no reduction is needed, so there this evaluates the
/// kernel polynomials of fdlibm (FreeBSD msun `k_sin.c` and `k_cos.c`, Sun
/// Microsystems, 1993), whose error is below one unit in the last place.
/// Out to ±3π/4 (a body far into its fall, or lying on the floor) it
/// reduces the angle by π/2 as fdlibm does; beyond that, and for NaN, it is
/// libm's.
///
/// Plain multiplications and additions, no fused ones: the same bits on
/// every machine.
#[inline]
pub(crate) fn angle_sin_cos(x: f64) -> (f64, f64) {
    // Below 2⁻²⁷, sin x is x and cos x is 1 to the last bit (fdlibm's
    // kernels return them there too, which keeps −0.0's sign).
    const TINY: f64 = 7.450_580_596_923_828e-9;
    if x.abs() < TINY {
        (x, 1.0)
    } else if x.abs() <= FRAC_PI_4 {
        (kernel_sin(x), kernel_cos(x))
    } else if x.abs() <= THREE_PI_4 && (x.abs().to_bits() >> 32) != PIO2_HIGH_WORD {
        // A body lying on the floor, or far into its fall: fdlibm's
        // `__ieee754_rem_pio2` for |x| ≤ 3π/4 takes x − ±π/2 in two parts
        // (33 + 53 bits of π/2), exact enough unless x is within a few ulp
        // of ±π/2 itself (whose high word is left to libm), and the kernels
        // take the remainder with its tail.
        let (n_positive, y0, y1) = if x > 0.0 {
            let z = x - PIO2_1;
            let y0 = z - PIO2_1T;
            (true, y0, (z - y0) - PIO2_1T)
        } else {
            let z = x + PIO2_1;
            let y0 = z + PIO2_1T;
            (false, y0, (z - y0) + PIO2_1T)
        };
        let (sin_y, cos_y) = (kernel_sin_tail(y0, y1), kernel_cos_tail(y0, y1));
        // x = y ± π/2.
        if n_positive { (cos_y, -sin_y) } else { (-cos_y, sin_y) }
    } else {
        x.sin_cos()
    }
}

/// 3π/4, the end of the range reduced by one subtraction of π/2.
const THREE_PI_4: f64 = 3.0 * FRAC_PI_4;
/// The first 33 bits of π/2 (fdlibm `pio2_1`, 0x3FF921FB54400000).
const PIO2_1: f64 = f64::from_bits(0x3ff9_21fb_5440_0000);
/// π/2 − `PIO2_1` (fdlibm `pio2_1t`, 0x3DD0B4611A626331).
const PIO2_1T: f64 = f64::from_bits(0x3dd0_b461_1a62_6331);
/// The high 32 bits of π/2: an argument with them is too close to π/2 for
/// the 33-bit reduction.
const PIO2_HIGH_WORD: u64 = 0x3ff9_21fb;

/// fdlibm's sine kernel coefficients (k_sin.c), as bits, with the decimals it
/// prints after them.
const S1: f64 = f64::from_bits(0xbfc5_5555_5555_5549); // -1.66666666666666324348e-1
const S2: f64 = f64::from_bits(0x3f81_1111_1110_f8a6); // 8.33333333332248946124e-3
const S3: f64 = f64::from_bits(0xbf2a_01a0_19c1_61d5); // -1.98412698298579493134e-4
const S4: f64 = f64::from_bits(0x3ec7_1de3_57b1_fe7d); // 2.75573137070700676789e-6
const S5: f64 = f64::from_bits(0xbe5a_e5e6_8a2b_9ceb); // -2.50507602534068634195e-8
const S6: f64 = f64::from_bits(0x3de5_d93a_5acf_d57c); // 1.58969099521155010221e-10
/// fdlibm's cosine kernel coefficients (k_cos.c), likewise.
const C1: f64 = f64::from_bits(0x3fa5_5555_5555_554c); // 4.16666666666666019037e-2
const C2: f64 = f64::from_bits(0xbf56_c16c_16c1_5177); // -1.38888888888741095749e-3
const C3: f64 = f64::from_bits(0x3efa_01a0_19cb_1590); // 2.48015872894767294178e-5
const C4: f64 = f64::from_bits(0xbe92_7e4f_809c_52ad); // -2.75573143513906633035e-7
const C5: f64 = f64::from_bits(0x3e21_ee9e_bdb4_b1c4); // 2.08757232129817482790e-9
const C6: f64 = f64::from_bits(0xbda8_fae9_be88_38d4); // -1.13596475577881948265e-11

/// fdlibm `__kernel_sin(x, 0, 0)`, for |x| ≤ π/4.
#[inline]
fn kernel_sin(x: f64) -> f64 {
    let (z, v, r) = sin_terms(x);
    x + v * (S1 + z * r)
}

/// fdlibm `__kernel_sin(x, y, 1)`: the sine of `x + y`, |x + y| ≤ π/4, with
/// `y` the tail of a reduced argument.
#[inline]
fn kernel_sin_tail(x: f64, y: f64) -> f64 {
    let (z, v, r) = sin_terms(x);
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// `x²`, `x³` and the sine kernel's polynomial beyond its first term.
#[inline]
fn sin_terms(x: f64) -> (f64, f64, f64) {
    let z = x * x;
    let w = z * z;
    (z, z * x, S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6))
}

/// fdlibm `__kernel_cos(x)`, for |x| ≤ π/4: the tail form with no tail,
/// which gives the same bits (`z·r − x·0` is `z·r` but for the sign of a
/// zero that the sum with a number near 1 then loses).
#[inline]
fn kernel_cos(x: f64) -> f64 {
    kernel_cos_tail(x, 0.0)
}

/// fdlibm `__kernel_cos(x, y)`: the cosine of `x + y`, |x + y| ≤ π/4.
#[inline]
fn kernel_cos_tail(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::angle_sin_cos;

    /// Distance in units in the last place between two finite doubles of
    /// the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn within_one_ulp_of_libm_inside_a_quarter_turn() {
        let n = 200_000;
        let mut worst = (0, 0);
        for i in 0..=n {
            // Dense over ±π/4, and the tiny angles of a body at rest.
            let x = std::f64::consts::FRAC_PI_4 * (2.0 * f64::from(i) / f64::from(n) - 1.0);
            for x in [x, x * 1e-6] {
                let (s, c) = angle_sin_cos(x);
                let (s0, c0) = x.sin_cos();
                if s0 != 0.0 {
                    worst.0 = worst.0.max(ulps(s, s0));
                }
                worst.1 = worst.1.max(ulps(c, c0));
            }
        }
        assert!(worst.0 <= 1 && worst.1 <= 1, "worst ulps (sin, cos): {worst:?}");
    }

    #[test]
    fn within_one_ulp_of_libm_out_to_three_quarters_of_a_half_turn() {
        let n = 200_000;
        let (lo, hi) = (std::f64::consts::FRAC_PI_4, 3.0 * std::f64::consts::FRAC_PI_4);
        let mut worst = (0, 0);
        for i in 0..=n {
            let x = lo + (hi - lo) * f64::from(i) / f64::from(n);
            // Both signs, and the neighbours of ±π/2, where cos x is tiny.
            let half_pi = std::f64::consts::FRAC_PI_2;
            let near = f64::from_bits(half_pi.to_bits() + u64::try_from(i % 2000).unwrap_or(0) * 4_000_000);
            for x in [x, -x, near, -near] {
                let (s, c) = angle_sin_cos(x);
                let (s0, c0) = x.sin_cos();
                worst.0 = worst.0.max(ulps(s, s0));
                worst.1 = worst.1.max(ulps(c, c0));
            }
        }
        assert!(worst.0 <= 1 && worst.1 <= 1, "worst ulps (sin, cos): {worst:?}");
    }

    #[test]
    fn libm_beyond_three_quarters_of_a_half_turn_and_for_nan() {
        for x in [2.357, -3.0, 100.0, std::f64::consts::FRAC_PI_2] {
            assert_eq!(angle_sin_cos(x), x.sin_cos());
        }
        let (s, c) = angle_sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        assert_eq!(angle_sin_cos(0.0), (0.0, 1.0));
        assert_eq!(angle_sin_cos(-0.0).0.to_bits(), (-0.0_f64).to_bits());
    }
}
