//! The causal linear bound of a canceller (analysis code: it allocates).
//!
//! No causal linear canceller on a signal `u` can predict a target `x` `ahead` samples later
//! better than the least-squares (Wiener) FIR from `u` to `x(k + ahead)`: fitted on the first
//! half of a run and scored on the second, the FIR of `taps` taps gives the attenuation no such
//! canceller of that length beats on that run, up to the fit's own estimation error (N.
//! Wiener 1949; the FIR normal equations `R w = p` with `R` the Toeplitz autocorrelation of
//! `u` and `p` its cross-correlation with the target, solved by Cholesky). Where the error is
//! scored in a band, the fit belongs on the band-limited pair and the taps on the unfiltered
//! input ([`CausalBound::predict`]).
//!
//! Also here: the band power of a record by Welch's method (P. D. Welch, IEEE Trans. Audio
//! Electroacoust. 15(2), 1967; Hann window, 50 % overlap), from the DFT bins of the band only.

use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The fitted FIR and its prediction of the second half.
#[derive(Clone, Debug, PartialEq)]
pub struct CausalBound {
    /// `w_i`, `x(k + ahead) ~ sum_i w_i u(k - i)`.
    pub taps: Vec<f64>,
    /// First sample of the scored half.
    pub from: usize,
    /// The prediction of `target[from..]`.
    pub prediction: Vec<f64>,
}

/// Fit the FIR of `taps` taps from `input` to `target` `ahead` samples later on the first
/// half of the records, and predict the second half. `None` for records too short or a
/// normal matrix that is not positive definite.
///
/// The normal equations are those of the first half with zero outside it (the
/// autocorrelation method: J. Makhoul, "Linear prediction: a tutorial review", Proc. IEEE
/// 63(4), 1975): `R` and `p` from the same samples, so that a target the input explains
/// exactly is fitted exactly even where `R` is ill-conditioned, as it is for a band-limited
/// input; `R` is Toeplitz and positive definite.
pub fn causal_fir(input: &[f64], target: &[f64], taps: usize, ahead: usize) -> Option<CausalBound> {
    let n = input.len().min(target.len());
    let half = n / 2;
    if taps == 0 || half < taps + ahead + 1 {
        return None;
    }
    let fit = &input[..half];
    let r: Vec<f64> = (0..taps)
        .map(|l| fit[l..].iter().zip(fit).map(|(a, b)| a * b).sum())
        .collect();
    let p: Vec<f64> = (0..taps)
        .map(|i| fit.iter().zip(&target[i + ahead..half]).map(|(a, b)| a * b).sum())
        .collect();
    let rm = DMatrix::from_fn(taps, taps, |i, j| {
        r[i.abs_diff(j)] * if i == j { 1.0 + 1e-9 } else { 1.0 }
    });
    let w = rm.cholesky()?.solve(&DVector::from_vec(p));
    let mut b = CausalBound {
        taps: w.iter().copied().collect(),
        from: half,
        prediction: Vec::new(),
    };
    b.prediction = b.predict(&input[..n], ahead, half);
    Some(b)
}

impl CausalBound {
    /// The taps applied to `input`: the prediction `sum_i w_i u(t - ahead - i)` of the target
    /// at every `t` in `from..input.len()`, samples before the record taken as 0.
    ///
    /// This is what lets the FIR be fitted on one pair of records and applied to another: fitted
    /// on `B u` and `B x`, `B` a linear time-invariant filter (the band a metric scores), the
    /// least-squares taps minimise `|B (x - F u)|^2`, since `B` and the FIR `F` commute; applied
    /// here to the unfiltered `u`, they give the causal prediction `F u` whose error `x - F u` is
    /// least in that band (the Wiener filter for a band-weighted error: N. Wiener 1949; the
    /// commuting of linear time-invariant systems, A. V. Oppenheim and R. W. Schafer,
    /// Discrete-Time Signal Processing, 3rd ed. 2010, sec. 2.4). `F` stays causal in `u`
    /// whatever `B` is, zero-phase included.
    pub fn predict(&self, input: &[f64], ahead: usize, from: usize) -> Vec<f64> {
        (from..input.len())
            .map(|t| {
                let k = t as isize - ahead as isize;
                self.taps
                    .iter()
                    .enumerate()
                    .filter_map(|(i, w)| {
                        let j = k - i as isize;
                        (j >= 0).then(|| w * input[j as usize])
                    })
                    .sum()
            })
            .collect()
    }
}

/// One-sided power of `x` in `[lo_hz, hi_hz]` by Welch's method (Hann, `segment` samples,
/// 50 % overlap, mean removed per segment), unit^2.
pub fn band_power(x: &[f64], t_s: f64, lo_hz: f64, hi_hz: f64, segment: usize) -> f64 {
    let df = 1.0 / (segment as f64 * t_s);
    let (k0, k1) = ((lo_hz / df).ceil() as usize, (hi_hz / df).floor() as usize);
    let win: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos())
        .collect();
    let u: f64 = win.iter().map(|w| w * w).sum();
    let (mut acc, mut count) = (0.0, 0usize);
    let mut start = 0;
    while start + segment <= x.len() {
        let s = &x[start..start + segment];
        let mean = s.iter().sum::<f64>() / segment as f64;
        for k in k0..=k1 {
            let w = 2.0 * PI * k as f64 / segment as f64;
            let (mut re, mut im) = (0.0, 0.0);
            let rot = (w.cos(), w.sin());
            let (mut c, mut sn) = (1.0, 0.0);
            for (v, h) in s.iter().zip(&win) {
                let a = (v - mean) * h;
                re += a * c;
                im -= a * sn;
                (c, sn) = (c * rot.0 - sn * rot.1, sn * rot.0 + c * rot.1);
            }
            // PSD bin (two-sided folded): 2 |X|^2 T / U; times df.
            acc += 2.0 * (re * re + im * im) * t_s / u * df;
        }
        count += 1;
        start += segment / 2;
    }
    if count == 0 { f64::NAN } else { acc / count as f64 }
}

/// `20 log10(without / with)` of two RMS values, dB.
pub fn attenuation_db(without: f64, with: f64) -> f64 {
    20.0 * (without / with).log10()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A target that is the input delayed by 5 samples, predicted 3 ahead: the FIR finds the
    /// exact taps (a delay of 2), and the prediction is the target.
    #[test]
    fn fir_finds_an_exact_delay() {
        let mut s = 12345u64;
        let u: Vec<f64> = (0..4000)
            .map(|_| {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect();
        let x: Vec<f64> = (0..4000).map(|k| if k >= 5 { u[k - 5] } else { 0.0 }).collect();
        let b = causal_fir(&u, &x, 8, 3).unwrap();
        for (i, w) in b.taps.iter().enumerate() {
            let want = if i == 2 { 1.0 } else { 0.0 };
            assert!((w - want).abs() < 0.05, "tap {i}: {w}");
        }
        let err: f64 = b
            .prediction
            .iter()
            .zip(&x[b.from..])
            .skip(10)
            .map(|(p, t)| (p - t).abs())
            .fold(0.0, f64::max);
        assert!(err < 0.05, "{err}");
    }

    /// `predict` applies the taps as the fit's own prediction does, and to any other record: a
    /// delay of 2 applied to a ramp from sample 10 on is the ramp 2 samples later, 0 before it.
    #[test]
    fn predict_applies_the_taps() {
        let b = CausalBound {
            taps: vec![0.0, 0.0, 1.0],
            from: 0,
            prediction: Vec::new(),
        };
        let u: Vec<f64> = (0..20).map(|k| k as f64).collect();
        let p = b.predict(&u, 3, 10);
        assert_eq!(p.len(), 10);
        for (k, v) in p.iter().enumerate() {
            assert_eq!(*v, (10 + k - 5) as f64);
        }
        assert_eq!(b.predict(&u, 3, 0)[..5], [0.0; 5]);
    }

    /// A 10 Hz tone of amplitude A has the band power A^2 / 2 in 6-16 Hz and none in 30-40 Hz.
    #[test]
    fn band_power_of_a_tone() {
        let t = 1e-3;
        let x: Vec<f64> = (0..20_000)
            .map(|k| 2.0 * (2.0 * PI * 10.0 * k as f64 * t).sin())
            .collect();
        let p = band_power(&x, t, 6.0, 16.0, 4096);
        assert!((p - 2.0).abs() < 0.01 * 2.0, "{p}");
        assert!(band_power(&x, t, 30.0, 40.0, 4096) < 1e-6);
    }
}
