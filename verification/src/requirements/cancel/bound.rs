//! The causal bound of a cancellation run, in the band the attenuation is scored in: the
//! least-squares FIR ([`tremor_imu::tremor::bound::causal_fir`], [`BOUND_TAPS`] taps) from
//! the estimator's {B} output `u` to the true tip tremor `x` in {B} `ahead` samples later,
//! fitted on the first half of the run on the pair `(B u, B x)`, `B` the scoring band
//! [`SCORING_BAND`] run forward and backward ([`zero_phase`]); its taps `F` applied to the
//! unfiltered `u` ([`tremor_imu::tremor::bound::CausalBound::predict`]) and `x - F u` scored
//! in 6-16 Hz over the second half as the attenuation is ([`cancel::band_rms3`]).
//!
//! Why the band-limited pair: least squares on the raw pair minimises the full-band error, so
//! it spends its taps on target content outside 6-16 Hz that the input cannot explain (the
//! part of a broad tremor below the estimator's high-pass, voluntary motion), and the in-band
//! residual it is scored on is not what it minimised: the bound comes out low. Since `B` and
//! `F` commute, the fit on `(B u, B x)` minimises `|B (x - F u)|^2`, the error in the band the
//! metric scores, and `F` stays causal in `u` (N. Wiener 1949, the Wiener filter for a
//! band-weighted error; A. V. Oppenheim and R. W. Schafer, Discrete-Time Signal Processing,
//! 3rd ed. 2010, sec. 2.4). The forward-backward `B` has no phase, so the target is not
//! shifted against the horizon `ahead`.
//!
//! Also here: the pairing of an FMU run's attenuation and bound figures ([`scored_runs`]), which
//! R-CANCEL and R-CANCEL-REPLAY judge as they judge a native run.

use crate::fmu::results::FmuFigure;
use crate::requirements::cancel::chain::{self as cancel, BAND_HZ, ChainOutput};
use crate::run::scenario::T_S;
use nalgebra::Vector3;
use tremor_imu::filter::{BandPass, BandPassConfig, BandPassState};
use tremor_imu::tremor::bound::causal_fir;

/// Taps of the bound's FIR.
pub const BOUND_TAPS: usize = 300;

/// The band the bound is fitted in: the scoring band [`BAND_HZ`], Hz.
pub const SCORING_BAND: BandPassConfig = BandPassConfig {
    highpass_hz: BAND_HZ[0],
    lowpass_hz: BAND_HZ[1],
};

/// `x` through the band-pass `band` forward and backward (zero phase), per axis, sample
/// period [`T_S`].
pub fn zero_phase(x: &[Vector3<f64>], band: &BandPassConfig) -> Vec<Vector3<f64>> {
    let bp = BandPass::new(band, T_S);
    let mut out = x.to_vec();
    for a in 0..3 {
        let mut s = BandPassState::default();
        for v in out.iter_mut() {
            v[a] = bp.run(&mut s, v[a]);
        }
        let mut s = BandPassState::default();
        for v in out.iter_mut().rev() {
            v[a] = bp.run(&mut s, v[a]);
        }
    }
    out
}

/// The bound of the run `o`, `ahead` samples ahead of the estimator's output, over the second
/// half: `20 log10` of the 6-16 Hz RMS of the truth over that of `x - F u`, dB (NaN where the
/// fit fails).
pub fn bound_db(o: &ChainOutput, ahead: usize) -> f64 {
    let n = o.truth_b.len().min(o.band_b.len());
    let from = n / 2;
    let (bu, bx) = (
        zero_phase(&o.band_b[..n], &SCORING_BAND),
        zero_phase(&o.truth_b[..n], &SCORING_BAND),
    );
    let axis = |x: &[Vector3<f64>], a: usize| -> Vec<f64> { x.iter().map(|v| v[a]).collect() };
    let mut res = vec![Vector3::zeros(); n];
    for a in 0..3 {
        let (u, x) = (axis(&o.band_b[..n], a), axis(&o.truth_b[..n], a));
        match causal_fir(&axis(&bu, a), &axis(&bx, a), BOUND_TAPS, ahead) {
            Some(b) => {
                for (k, p) in b.predict(&u, ahead, from).into_iter().enumerate() {
                    res[from + k][a] = x[from + k] - p;
                }
            }
            None => res[from..].iter_mut().for_each(|r| r[a] = f64::NAN),
        }
    }
    cancel::attenuation_db(cancel::band_rms3(&o.truth_b[..n], from), cancel::band_rms3(&res, from))
}

/// The words of a tonal or replay FMU run's attenuation and bound figures, after the run's.
pub(crate) const ATTENUATION: &str = "attenuation of the tip's 6-16 Hz motion over the second half";
pub(crate) const BOUND: &str = "causal bound of the same run";

/// The tonal or replay FMU runs among `figs` of requirement `req` whose ids start with
/// `prefix`: per attenuation figure (written by `cancel::fmu`), the run's description, its
/// attenuation and the bound of the same run (NaN where that figure is missing), dB.
pub(crate) fn scored_runs<'a>(
    figs: &'a [FmuFigure],
    req: &str,
    prefix: &str,
) -> Vec<(&'a FmuFigure, String, f64, f64)> {
    figs.iter()
        .filter(|f| f.requirement == req && f.id.starts_with(prefix))
        .filter_map(|f| {
            let id = f.id.strip_suffix(".attenuation")?;
            let bound = figs
                .iter()
                .find(|b| b.id == format!("{id}.bound"))
                .map_or(f64::NAN, |b| b.value);
            let run = f
                .quantity
                .strip_suffix(&format!(": {ATTENUATION}"))
                .unwrap_or(&f.quantity);
            Some((f, run.to_string(), f.value, bound))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The zero-phase band passes a 10 Hz tone without shifting it (a pure gain, `|H|^2` of
    /// the band-pass at 10 Hz) and takes out a 1 Hz one.
    #[test]
    fn zero_phase_keeps_the_band_in_phase() {
        let tone = |f: f64, k: usize| (2.0 * PI * f * k as f64 * T_S).sin();
        let x: Vec<Vector3<f64>> = (0..20_000)
            .map(|k| Vector3::new(tone(10.0, k), 1e3 * tone(1.0, k), 0.0))
            .collect();
        let y = zero_phase(&x, &SCORING_BAND);
        let mid = 5000..15_000;
        let g = mid.clone().map(|k| y[k].x * x[k].x).sum::<f64>() / mid.clone().map(|k| x[k].x * x[k].x).sum::<f64>();
        assert!(g > 0.8 && g < 1.0, "{g}");
        let err = mid.clone().map(|k| (y[k].x - g * x[k].x).abs()).fold(0.0, f64::max);
        assert!(err < 1e-3, "{err}");
        let low = mid.map(|k| y[k].y.abs()).fold(0.0, f64::max);
        assert!(low < 1e-2, "{low}");
    }

    /// Target = the input 3 samples earlier plus slow motion twenty times larger that the
    /// input (6-16 Hz only) cannot explain: fitted in-band, the bound predicts the band all but
    /// exactly.
    #[test]
    fn the_bound_is_fitted_in_band() {
        let n: usize = 20_000;
        let mut s = 7u64;
        let mut white = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let w: Vec<Vector3<f64>> = (0..n).map(|_| Vector3::new(white(), white(), white())).collect();
        let band = zero_phase(&w, &SCORING_BAND);
        let slow = |k: usize| (2.0 * PI * 0.7 * k as f64 * T_S).sin();
        let o = ChainOutput {
            band_b: band.clone(),
            truth_b: (0..n)
                .map(|k| band[k.saturating_sub(3)] + Vector3::repeat(slow(k)))
                .collect(),
            ..ChainOutput::default()
        };
        let b = bound_db(&o, 3);
        assert!(b > 40.0, "{b}");
    }
}
