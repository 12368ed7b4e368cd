//! Numerics shared by the design study ([`crate::design`]) and the verification crate: the
//! SplitMix64 seed generator, Student-t quantiles, the band power of a record, and the dot
//! product of the filters that run every sample ([`dot`]). Pure Rust
//! (no system library), so that `cargo xtask` and the FMUs build with cargo alone.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;
use std::f64::consts::PI;

/// The SplitMix64 increment (the golden ratio of 2^64).
const SPLITMIX64_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64 (G. L. Steele, D. Lea, C. H. Flood, "Fast splittable pseudorandom number
/// generators", OOPSLA 2014) as a mixing function: the output of a generator whose state is
/// `x`, so that the per-trial seed `splitmix64(base + i)` does not depend on the thread count.
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(SPLITMIX64_GAMMA);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// SplitMix64 as a stream: the next output of the generator whose state is `state`, which
/// moves on by the increment ([`splitmix64`] of the old state).
pub fn splitmix64_next(state: &mut u64) -> u64 {
    let z = splitmix64(*state);
    *state = state.wrapping_add(SPLITMIX64_GAMMA);
    z
}

/// Student-t quantile `t_p(nu)`, exact (statrs, inverse of the regularised incomplete beta).
/// A probability outside (0, 1) or a non-positive `nu` gives NaN (statrs would panic): the
/// interval built on it is then not finite and the verdict on it "not evaluated".
pub fn t_quantile(p: f64, nu: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, StudentsT};
    if !(p > 0.0 && p < 1.0) {
        return f64::NAN;
    }
    StudentsT::new(0.0, 1.0, nu).map_or(f64::NAN, |t| t.inverse_cdf(p))
}

/// Two-sided 95 % Student t quantile for `nu` degrees of freedom by the Cornish-Fisher
/// expansion about z = 1.96 (M. Abramowitz, I. A. Stegun, Handbook of Mathematical Functions,
/// 26.7.5, three terms): 2.8e-3 below the exact quantile at nu = 5, within 4e-5 from nu = 15
/// (the design study's 15 and 31 degrees of freedom). The design study's Monte Carlo
/// intervals use it; [`t_quantile`] is the exact quantile, which differs from it in the fifth
/// digit (2.13142 against 2.13145 at nu = 15, the 16 runs of a design).
pub fn t95_cornish_fisher(nu: f64) -> f64 {
    let z: f64 = 1.959_964;
    z + (z.powi(3) + z) / (4.0 * nu)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * nu * nu)
        + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / (384.0 * nu.powi(3))
}

/// Band power in `[f1, f2]` of `x` (one axis), unit^2: Hann-windowed periodogram of the whole
/// record (one-sided density `2 T |X_k|^2 / sum w^2` at `f_k = k / (n T)`), integrated over
/// `[f1, f2]` by the trapezoidal rule on the bins, linear between them (a plain sum of the
/// bins inside would add half a bin at each edge, 1.7 % of the 8-12 Hz power of a 15 s
/// record whose edges fall on bins). Any record length (mixed-radix FFT).
pub fn band_power(x: &[f64], t_s: f64, f1: f64, f2: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let w = |i: usize| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos();
    let mut buf: Vec<Complex<f64>> = (0..n).map(|i| Complex::new((x[i] - mean) * w(i), 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let u: f64 = (0..n).map(|i| w(i) * w(i)).sum();
    let df = 1.0 / (n as f64 * t_s);
    let psd = |k: usize| 2.0 * t_s * buf[k].norm_sqr() / u;
    let (k1, k2) = ((f1 / df).floor() as usize, (f2 / df).ceil() as usize);
    let mut p = 0.0;
    for k in k1..k2 {
        // The segment [f_k, f_k+1] clipped to [f1, f2], S linear on it.
        let (fa, fb) = (k as f64 * df, (k + 1) as f64 * df);
        let (lo, hi) = (fa.max(f1), fb.min(f2));
        if hi > lo {
            let s = |f: f64| psd(k) + (psd(k + 1) - psd(k)) * (f - fa) / df;
            p += 0.5 * (s(lo) + s(hi)) * (hi - lo);
        }
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensor::{AccelParams, AccelerometerArray};

    #[test]
    fn splitmix64_stream_is_the_mixing_function_of_its_states() {
        // SplitMix64 seeded with 0: first outputs 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4.
        let mut s = 0;
        assert_eq!(splitmix64_next(&mut s), 0xe220_a839_7b1d_cdaf);
        assert_eq!(splitmix64_next(&mut s), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(s, SPLITMIX64_GAMMA.wrapping_mul(2));
        assert_eq!(splitmix64(SPLITMIX64_GAMMA), 0x6e78_9e6a_a1b9_65f4);
    }

    #[test]
    fn cornish_fisher_t95_is_the_exact_quantile_to_4e_5_from_nu_15() {
        for nu in [15.0, 31.0, 63.0] {
            let (cf, exact) = (t95_cornish_fisher(nu), t_quantile(0.975, nu));
            assert!((cf - exact).abs() < 4e-5, "nu = {nu}: {cf} against {exact}");
        }
        // At nu = 5: 2.56777 against 2.57058.
        assert!((t95_cornish_fisher(5.0) - t_quantile(0.975, 5.0)).abs() < 3e-3);
        // The series is not the exact quantile: the design study keeps its own numbers.
        assert_ne!(t95_cornish_fisher(15.0), t_quantile(0.975, 15.0));
    }

    #[test]
    fn band_power_of_white_noise_is_its_density_times_the_band() {
        // White noise of unit variance per sample from the sensor model, channel a1x.
        let params = AccelParams {
            noise_density_mps2_per_rthz: 1e-3f64.sqrt(),
            ..AccelParams::ideal()
        };
        let mut arr = AccelerometerArray::new(params, 1e-3, 7).unwrap();
        let zero = [nalgebra::Vector3::zeros(); 3];
        let x: Vec<f64> = (0..200_000).map(|_| arr.sample(&zero)[0]).collect();
        // Unit variance at T = 1 ms: one-sided density 2e-3 /Hz, so 8e-3 over 4 Hz.
        let p = band_power(&x, 1e-3, 8.0, 12.0);
        assert!((p / 8e-3 - 1.0).abs() < 0.05, "{p}");
    }
}

/// `sum_i a_i b_i` over the shorter of the two, in four partial sums (lane `i mod 4`) added as
/// `(s0 + s1) + (s2 + s3)`, then the tail (`len mod 4` terms, in order). The four chains of
/// additions are independent, so a long sum is not bound by the latency of one floating-point
/// add (a 1001-tap filter: about four times faster than the sequential sum). The order is
/// fixed in the source and Rust neither reassociates nor fuses floating-point operations, so
/// the result is the same on every build, optimisation level and platform.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let body = n - n % 4;
    let mut s = [0.0f64; 4];
    let mut i = 0;
    while i < body {
        s[0] += a[i] * b[i];
        s[1] += a[i + 1] * b[i + 1];
        s[2] += a[i + 2] * b[i + 2];
        s[3] += a[i + 3] * b[i + 3];
        i += 4;
    }
    let mut tail = 0.0;
    for j in body..n {
        tail += a[j] * b[j];
    }
    ((s[0] + s[1]) + (s[2] + s[3])) + tail
}

#[cfg(test)]
mod dot_tests {
    use super::dot;

    /// The lanes and the tail are summed in the documented order, over the shorter length.
    #[test]
    fn dot_sums_four_lanes_then_the_tail() {
        let a: Vec<f64> = (0..11).map(|k| 1.0 + k as f64 * 0.37).collect();
        let b: Vec<f64> = (0..12).map(|k| (k as f64 * 0.9).sin()).collect();
        let p: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x * y).collect();
        let lane = |l: usize| p[l] + p[l + 4];
        let want = ((lane(0) + lane(1)) + (lane(2) + lane(3))) + (p[8] + p[9] + p[10]);
        assert_eq!(dot(&a, &b).to_bits(), want.to_bits());
        let seq: f64 = p.iter().sum();
        assert!((dot(&a, &b) - seq).abs() < 1e-12 * seq.abs().max(1.0));
        assert_eq!(dot(&[], &b), 0.0);
    }
}
