//! An adaptive causal Wiener predictor: the FIR `w` of `N` taps on the band-passed
//! displacement `y` that minimises the mean-square error to the tremor `m` samples ahead,
//! from the normal equations `R w = p` (N. Wiener, "Extrapolation, interpolation and smoothing
//! of stationary time series", 1949; the FIR form and its Toeplitz solution: N. Levinson, "The
//! Wiener RMS error criterion in filter design and prediction", J. Math. Phys. 25, 1947),
//! solved periodically on running (exponentially weighted) correlations, as the block form of
//! RLS (S. Haykin, "Adaptive filter theory", 4th ed., ch. 9-10).
//!
//! The target is not observed: the command needs the tremor `x` before the band-pass `H`,
//! `m = round((T + lead) / T)` samples after the input sample. It is reconstructed late: the
//! FIR `G` ([`target_filter`]) of `2D + 1` taps approximates `exp(-j w D T) B(w) / H(w)`,
//! `B` a zero-phase window on the target band (cosine tapers outside it), so
//! `z(k) = (G y)(k)` is `x` in the band at `k - D` plus `G` applied to the noise `n` of `y`.
//! The cross-correlation is accumulated from `y(k - D - m - i) z(k)`; its noise part,
//! `E[n(k - D - m - i) (G n)(k)] = int S_n(f) Re(G(f) exp(j 2 pi f T (D + m + i))) df`, is
//! computed from the noise model and subtracted (without it the filter would learn to
//! reproduce the noise of its own target). Noise model: the estimator's in-band floor
//! ([`crate::inband`]): channel noise twice integrated, `S_n(f) ~ |H(f)|^2 |Tr(f)|^4`
//! (`Tr` the trapezoidal integrator), with the density at 10 Hz of each axis a parameter.
//!
//! Deviation: the lead is rounded to whole samples (at most half a sample, 1.8 deg at 10 Hz at
//! 1 kHz).

use super::memo::Memo;
use super::{Prediction, TremorError};
use crate::filter::BandPass;
use crate::numerics::dot;
use nalgebra::{Complex, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

/// Largest number of taps `N`.
pub const MAX_TAPS: usize = 256;
/// Largest half-length `D` of the target filter.
pub const MAX_TARGET_DELAY: usize = 511;
/// Largest prediction `m` in samples.
pub const MAX_LEAD_SAMPLES: usize = 60;
const RING: usize = 2048;
/// Re-solves of an indefinite correlation estimate with more loading ([`Wiener::redesign`]).
const LOADING_RETRIES: usize = 4;
const _: () = assert!(MAX_TAPS + 2 * MAX_TARGET_DELAY + 1 + MAX_LEAD_SAMPLES < RING);

/// Parameters of a [`Wiener`] predictor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WienerConfig {
    /// Taps `N` of the predictor (at most [`MAX_TAPS`]).
    pub taps: usize,
    /// Time constant of the exponentially weighted correlations, s.
    pub correlation_time_s: f64,
    /// Period of the re-solve of the normal equations, s (each axis in turn).
    pub redesign_period_s: f64,
    /// The correlations are updated every `stride` samples (the predictor runs every sample).
    pub stride: usize,
    /// Half-length `D` of the target filter, samples.
    pub target_delay: usize,
    /// The band of the target (where `B = 1`), Hz.
    pub band_hz: [f64; 2],
    /// Width of the cosine tapers of `B` below and above the band, Hz.
    pub taper_hz: [f64; 2],
    /// Diagonal loading of `R`, relative to `r(0)`.
    pub loading: f64,
}

impl WienerConfig {
    /// Tuned on the stochastic ensemble.
    pub fn tremor_default() -> Self {
        WienerConfig {
            taps: 200,
            correlation_time_s: 10.0,
            redesign_period_s: 0.5,
            stride: 4,
            target_delay: 500,
            band_hz: [6.0, 16.0],
            taper_hz: [3.0, 6.0],
            loading: 1e-2,
        }
    }

    pub fn validate(&self, t_s: f64) -> Result<(), TremorError> {
        let err = |m: String| Err(TremorError(format!("Wiener predictor: {m}")));
        if !(2..=MAX_TAPS).contains(&self.taps) {
            return err(format!("taps must be 2 to {MAX_TAPS}, got {}", self.taps));
        }
        if !(1..=MAX_TARGET_DELAY).contains(&self.target_delay) {
            return err(format!(
                "target_delay must be 1 to {MAX_TARGET_DELAY}, got {}",
                self.target_delay
            ));
        }
        if !(1..=64).contains(&self.stride) {
            return err(format!("stride must be 1 to 64, got {}", self.stride));
        }
        for (name, v) in [
            ("correlation_time_s", self.correlation_time_s),
            ("redesign_period_s", self.redesign_period_s),
        ] {
            if !(v.is_finite() && v >= t_s && v < 1e6) {
                return err(format!("{name} must be in [T, 1e6) s, got {v}"));
            }
        }
        let [lo, hi] = self.band_hz;
        let [tl, th] = self.taper_hz;
        if !(lo.is_finite() && hi.is_finite() && tl.is_finite() && th.is_finite())
            || !(tl >= 0.0 && th >= 0.0 && lo - tl > 0.0 && lo < hi && hi + th < 0.5 / t_s)
        {
            return err(format!(
                "band [{lo}, {hi}] Hz with tapers [{tl}, {th}] Hz must lie inside (0, Nyquist)"
            ));
        }
        if !(self.loading.is_finite() && self.loading > 0.0 && self.loading < 1.0) {
            return err(format!("loading must be in (0, 1), got {}", self.loading));
        }
        Ok(())
    }

    /// The lead in whole samples from the input sample: `round((T + lead) / T)`.
    pub fn lead_samples(t_s: f64, lead_s: f64) -> usize {
        ((t_s + lead_s) / t_s).round() as usize
    }
}

/// The zero-phase target window `B(f)`: 1 in the band, cosine tapers to 0 outside.
fn window(c: &WienerConfig, f: f64) -> f64 {
    let ([lo, hi], [tl, th]) = (c.band_hz, c.taper_hz);
    let taper = |x: f64| 0.5 - 0.5 * (PI * x).cos();
    if (lo..=hi).contains(&f) {
        1.0
    } else if f < lo && f > lo - tl {
        taper((f - (lo - tl)) / tl)
    } else if f > hi && f < hi + th {
        taper((hi + th - f) / th)
    } else {
        0.0
    }
}

/// Integration grid of the designs: `(f, df)` over `(0, f_max]`.
fn grid(f_max: f64, df: f64) -> impl Iterator<Item = f64> {
    let n = (f_max / df).ceil() as usize;
    (1..=n).map(move |k| k as f64 * df)
}

/// The taps of `G ~ exp(-j w D T) B(w) / H(w)`, `2D + 1` of them:
/// `g_j = 2 T int_0^(fs/2) Re(G(f) exp(j 2 pi f T j)) df`, over the window's support.
pub fn target_filter(c: &WienerConfig, t_s: f64, band: &BandPass) -> Vec<f64> {
    let d = c.target_delay;
    let df = 0.01;
    let mut g = vec![0.0; 2 * d + 1];
    for f in grid(c.band_hz[1] + c.taper_hz[1], df) {
        let b = window(c, f);
        if b == 0.0 {
            continue;
        }
        let w = TAU * f * t_s;
        let gf = Complex::from_polar(b, -w * d as f64) / band.response(f, t_s);
        let rot = Complex::from_polar(1.0, w);
        let mut e = Complex::new(1.0, 0.0);
        for gj in g.iter_mut() {
            *gj += 2.0 * t_s * df * (gf * e).re;
            e *= rot;
        }
    }
    g
}

/// The noise part of the cross-correlation for a unit density at 10 Hz, per lag `i < N`.
fn noise_correlation(g: &[f64], n: usize, shift: usize, t_s: f64, band: &BandPass) -> Vec<f64> {
    let df = 0.02;
    let mut out = vec![0.0; n];
    for f in grid(150.0f64.min(0.45 / t_s), df) {
        let s = super::noise_shape(band, t_s, f);
        let w = TAU * f * t_s;
        // G(f) = sum_j g_j exp(-i w j), the phasor advanced by multiplication (one sine and
        // cosine per frequency instead of one per tap: this design runs at every
        // initialisation).
        let rot = Complex::from_polar(1.0, w);
        let back = rot.conj();
        let mut p = Complex::new(1.0, 0.0);
        let mut gf = Complex::new(0.0, 0.0);
        for x in g {
            gf += p * *x;
            p *= back;
        }
        let mut e = gf * Complex::from_polar(s * df, w * shift as f64);
        for o in out.iter_mut() {
            *o += e.re;
            e *= rot;
        }
    }
    out
}

/// A predictor's designs: the target filter `G` and the unit noise correlation.
type Design = Arc<(Vec<f64>, Vec<f64>)>;

/// The memo of [`designs`].
pub(super) static DESIGNS: Memo<Design> = Memo::new();

/// The target filter `G` ([`target_filter`]) and, when `noisy`, the unit noise correlation
/// ([`noise_correlation`]) of a predictor, memoised per process by their inputs: together they
/// cost tens of milliseconds, and every instance built with the same parameters (an FMU
/// instantiated again and again, an ensemble) needs the same ones. The values are those the two
/// functions return ([`super::memo`]).
fn designs(c: &WienerConfig, t_s: f64, band: &BandPass, shift: usize, noisy: bool) -> Design {
    DESIGNS.get(format!("{c:?}|{t_s:?}|{band:?}|{shift}|{noisy}"), || {
        let g = target_filter(c, t_s, band);
        let unit = if noisy {
            noise_correlation(&g, c.taps, shift, t_s, band)
        } else {
            Vec::new()
        };
        Arc::new((g, unit))
    })
}

/// Solve the symmetric Toeplitz system with first row `t` for `b` (Levinson's recursion,
/// with Durbin's for the predictor `a`); `x`, `a`, `rev` are workspaces of at least
/// `t.len()` (`rev` holds `t` reversed, so that the recursion's sums over `t[k - i]` are dot
/// products of ascending slices, [`dot`]). Returns the final prediction-error power `e_n` of Durbin's recursion (the Schur
/// complement of the last row, at least the smallest eigenvalue of the matrix), `None` (x
/// unusable) when `t` is not positive definite.
fn levinson(t: &[f64], b: &[f64], x: &mut [f64], a: &mut [f64], rev: &mut [f64]) -> Option<f64> {
    let n = t.len();
    if !(t[0] > 0.0) {
        return None;
    }
    for (r, v) in rev[..n].iter_mut().zip(t.iter().rev()) {
        *r = *v;
    }
    // t[k - i] for i = 0 .. k - 1 is rev[n - 1 - k + i].
    let back = |k: usize| n - 1 - k..n - 1;
    let mut e = t[0];
    a[0] = 1.0;
    x[0] = b[0] / t[0];
    for k in 1..n {
        let gamma = dot(&a[..k], &rev[back(k)]);
        let kappa = -gamma / e;
        // a_i + kappa a_(k-i) for i = 0 ..= k (a_k = 0), in place by pairs (i, k - i).
        a[k] = 0.0;
        for i in 0..=k / 2 {
            let (lo, hi) = (a[i], a[k - i]);
            a[i] = lo + kappa * hi;
            a[k - i] = hi + kappa * lo;
        }
        e *= 1.0 - kappa * kappa;
        if !(e > 0.0) {
            return None;
        }
        let eps = dot(&x[..k], &rev[back(k)]);
        let mu = (b[k] - eps) / e;
        x[k] = 0.0;
        for (xi, ak) in x[..=k].iter_mut().zip(a[..=k].iter().rev()) {
            *xi += mu * ak;
        }
    }
    x[..n].iter().all(|v| v.is_finite()).then_some(e)
}

/// Plain-data state of a [`Wiener`] predictor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WienerState {
    /// Samples taken.
    pub samples: u64,
    /// Per axis: the input ring, its autocorrelation, the cross-correlation with the target,
    /// the taps, the ring of past predictions, the running powers of the prediction and of
    /// its difference.
    pub ring: [Vec<f64>; 3],
    pub autocorrelation: [Vec<f64>; 3],
    pub cross_correlation: [Vec<f64>; 3],
    pub taps: [Vec<f64>; 3],
    pub predictions: [Vec<f64>; 3],
    pub power: [[f64; 2]; 3],
    /// The accumulated weights of the correlations `[r, c]`.
    pub weight: [[f64; 2]; 3],
}

/// Per axis. The input history runs backwards in memory and twice over: the sample `j` steps
/// before the current one is `ring[pos + j]` for every `j < RING` (`pos = (-t) mod RING`,
/// each sample written at `pos` and `pos + RING`), so that every filter over the history is a
/// dot product of ascending slices.
#[derive(Clone, Debug, PartialEq)]
struct Axis {
    ring: [f64; 2 * RING],
    r: [f64; MAX_TAPS],
    c: [f64; MAX_TAPS],
    w: [f64; MAX_TAPS],
    out: [f64; MAX_LEAD_SAMPLES + 1],
    power: [f64; 2],
    /// The weight the exponential averages of `r` and `c` have accumulated, `1 - lambda^n`:
    /// they are divided by it (the correlations start from zero, `c` half a second later).
    weight: [f64; 2],
}

/// The adaptive Wiener predictor on three axes.
#[derive(Clone, Debug, PartialEq)]
pub struct Wiener {
    n: usize,
    d: usize,
    m: usize,
    stride: u64,
    period: u64,
    lambda: f64,
    lambda_out: f64,
    loading: f64,
    t_s: f64,
    g: [f64; 2 * MAX_TARGET_DELAY + 1],
    noise: [[f64; MAX_TAPS]; 3],
    samples: u64,
    axes: [Axis; 3],
    work: [[f64; MAX_TAPS]; 4],
}

impl Wiener {
    /// Build (the designs of `G` and of the noise correlation allocate here, not in a step);
    /// `noise` the input's noise density at 10 Hz per axis ([`super::CancellerConfig`]).
    pub fn new(
        config: &WienerConfig,
        t_s: f64,
        band: &BandPass,
        lead_s: f64,
        noise: &[f64; 3],
    ) -> Result<Self, TremorError> {
        config.validate(t_s)?;
        let m = WienerConfig::lead_samples(t_s, lead_s);
        if m > MAX_LEAD_SAMPLES {
            return Err(TremorError(format!(
                "Wiener predictor: lead {lead_s} s is more than {MAX_LEAD_SAMPLES} samples"
            )));
        }
        let (n, d) = (config.taps, config.target_delay);
        let noisy = noise.iter().any(|v| *v > 0.0);
        let design = designs(config, t_s, band, d + m, noisy);
        let (gv, unit) = (&design.0, &design.1);
        let mut g = [0.0; 2 * MAX_TARGET_DELAY + 1];
        g[..gv.len()].copy_from_slice(gv);
        let mut correction = [[0.0; MAX_TAPS]; 3];
        if noisy {
            for (k, row) in correction.iter_mut().enumerate() {
                for (x, u) in row.iter_mut().zip(unit) {
                    *x = noise[k] * u;
                }
            }
        }
        let axis = Axis {
            ring: [0.0; 2 * RING],
            r: [0.0; MAX_TAPS],
            c: [0.0; MAX_TAPS],
            w: [0.0; MAX_TAPS],
            out: [0.0; MAX_LEAD_SAMPLES + 1],
            power: [0.0; 2],
            weight: [0.0; 2],
        };
        let steps = |s: f64| ((s / t_s).round() as u64).max(1);
        Ok(Wiener {
            n,
            d,
            m,
            stride: config.stride as u64,
            period: steps(config.redesign_period_s),
            lambda: (-(config.stride as f64) * t_s / config.correlation_time_s).exp(),
            lambda_out: (-t_s / 0.5).exp(),
            loading: config.loading,
            t_s,
            g,
            noise: correction,
            samples: 0,
            axes: [axis.clone(), axis.clone(), axis],
            work: [[0.0; MAX_TAPS]; 4],
        })
    }

    /// The taps of each axis's predictor.
    pub fn taps(&self, axis: usize) -> &[f64] {
        &self.axes[axis].w[..self.n]
    }

    pub fn state(&self) -> WienerState {
        let a = |f: &dyn Fn(&Axis) -> Vec<f64>| std::array::from_fn(|k| f(&self.axes[k]));
        let n = self.n;
        WienerState {
            samples: self.samples,
            // The ring by absolute index `t mod RING`: `ring[(RING - i) mod RING]` in memory.
            ring: a(&|x| (0..RING).map(|i| x.ring[(RING - i) % RING]).collect()),
            autocorrelation: a(&|x| x.r[..n].to_vec()),
            cross_correlation: a(&|x| x.c[..n].to_vec()),
            taps: a(&|x| x.w[..n].to_vec()),
            predictions: a(&|x| x.out.to_vec()),
            power: std::array::from_fn(|k| self.axes[k].power),
            weight: std::array::from_fn(|k| self.axes[k].weight),
        }
    }

    /// Restore; `None` (nothing changed) when the sizes differ.
    pub fn set_state(&mut self, s: &WienerState) -> Option<()> {
        let n = self.n;
        let mut axes = self.axes.clone();
        for (k, ax) in axes.iter_mut().enumerate() {
            let ok = s.ring[k].len() == RING
                && s.autocorrelation[k].len() == n
                && s.cross_correlation[k].len() == n
                && s.taps[k].len() == n
                && s.predictions[k].len() == MAX_LEAD_SAMPLES + 1;
            if !ok {
                return None;
            }
            for (i, v) in s.ring[k].iter().enumerate() {
                let p = (RING - i) % RING;
                (ax.ring[p], ax.ring[p + RING]) = (*v, *v);
            }
            ax.r[..n].copy_from_slice(&s.autocorrelation[k]);
            ax.c[..n].copy_from_slice(&s.cross_correlation[k]);
            ax.w[..n].copy_from_slice(&s.taps[k]);
            ax.out.copy_from_slice(&s.predictions[k]);
            ax.power = s.power[k];
            ax.weight = s.weight[k];
        }
        self.axes = axes;
        self.samples = s.samples;
        Some(())
    }

    /// Re-solve the normal equations of axis `k`.
    ///
    /// The running lag products, updated every `stride` samples, are not the autocorrelation
    /// of one finite-energy sequence, so their Toeplitz matrix need not be positive
    /// semi-definite: on a narrowband input its smallest eigenvalues sit near zero and the
    /// estimate's error can push them below it. The loaded matrix `R + delta r0 I` of a
    /// positive semi-definite `R` has every eigenvalue, hence Durbin's final error `e_n`, at
    /// least `delta r0`: `e_n < delta r0` proves `R` indefinite, and its solve can have taps
    /// a thousand times the usual (a command of 90 um on 12 um of tremor). Such a solve is
    /// repeated with four times the loading, up to [`LOADING_RETRIES`] times; the old taps
    /// stay when none passes.
    fn redesign(&mut self, k: usize) {
        let n = self.n;
        let [t, b, a, rev] = &mut self.work;
        let ax = &mut self.axes[k];
        let [wr, wc] = ax.weight;
        if !(wr > 0.0 && wc > 0.0) {
            return;
        }
        for i in 0..n {
            t[i] = ax.r[i] / wr;
            b[i] = ax.c[i] / wc - self.noise[k][i];
        }
        let r0 = t[0];
        let mut x = [0.0; MAX_TAPS];
        let mut loading = self.loading;
        for _ in 0..=LOADING_RETRIES {
            t[0] = r0 * (1.0 + loading);
            match levinson(&t[..n], &b[..n], &mut x, a, rev) {
                Some(e) if e >= loading * r0 => {
                    ax.w[..n].copy_from_slice(&x[..n]);
                    return;
                }
                _ => loading *= 4.0,
            }
        }
    }

    /// One sample; an axis with `valid` false takes `y` (the supervisor's prediction of it)
    /// into its history but not into its correlations.
    pub(crate) fn step(&mut self, y: &Vector3<f64>, valid: [bool; 3]) -> Prediction {
        let (n, d, m) = (self.n, self.d, self.m);
        let pos = (RING - self.samples as usize % RING) % RING;
        let update = self.samples.is_multiple_of(self.stride);
        let (lambda, lo) = (self.lambda, self.lambda_out);
        let mut out = Prediction::default();
        for k in 0..3 {
            let ax = &mut self.axes[k];
            (ax.ring[pos], ax.ring[pos + RING]) = (y[k], y[k]);
            let hist = &ax.ring[pos..pos + RING];
            if valid[k] && update {
                let z = dot(&self.g[..=2 * d], hist);
                let y0 = hist[0];
                ax.weight[0] = lambda * ax.weight[0] + (1.0 - lambda);
                // The target reaches back 2D + 1 samples: no cross-correlation before that.
                let full = self.samples as usize >= 2 * d + m + n;
                if full {
                    ax.weight[1] = lambda * ax.weight[1] + (1.0 - lambda);
                }
                for (r, h) in ax.r[..n].iter_mut().zip(hist) {
                    *r = lambda * *r + (1.0 - lambda) * y0 * h;
                }
                if full {
                    for (c, h) in ax.c[..n].iter_mut().zip(&hist[d + m..]) {
                        *c = lambda * *c + (1.0 - lambda) * h * z;
                    }
                }
            }
            let xhat = dot(&ax.w[..n], hist);
            let prev = ax.out[0];
            ax.out.copy_within(0..MAX_LEAD_SAMPLES, 1);
            ax.out[0] = xhat;
            let dx = xhat - prev;
            ax.power[0] = lo * ax.power[0] + (1.0 - lo) * xhat * xhat;
            ax.power[1] = lo * ax.power[1] + (1.0 - lo) * dx * dx;
            out.ahead[k] = xhat;
            out.now[k] = ax.out[m];
            out.next[k] = ax.out[m - 1];
            let [px, pd] = ax.power;
            out.amplitude_m[k] = (2.0 * px).sqrt();
            out.frequency_hz[k] = if px > 0.0 {
                (pd / px).sqrt().min(2.0) / (TAU * self.t_s)
            } else {
                0.0
            };
        }
        // The first design after two correlation times' worth of data would be cleaner; one
        // redesign period of data is enough for the taps to be better than none, and the
        // supervisor keeps them out of the command until their predictions hold.
        for k in 0..3 {
            let phase = self.period * k as u64 / 3;
            if self.samples >= self.period && (self.samples + phase).is_multiple_of(self.period) {
                self.redesign(k);
            }
        }
        self.samples = self.samples.saturating_add(1);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Levinson's recursion solves a symmetric positive definite Toeplitz system as a direct
    /// solve does, and refuses one that is not positive definite.
    #[test]
    fn levinson_solves_toeplitz_systems() {
        let n = 40;
        let t: Vec<f64> = (0..n)
            .map(|k| (-(k as f64) / 7.0).exp() * (0.3 * k as f64).cos())
            .collect();
        let b: Vec<f64> = (0..n).map(|k| (k as f64 * 0.7).sin()).collect();
        let m = nalgebra::DMatrix::from_fn(n, n, |i, j| t[i.abs_diff(j)]);
        let want = m.clone().lu().solve(&nalgebra::DVector::from_vec(b.clone())).unwrap();
        let (mut x, mut a, mut rev) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        assert!(levinson(&t, &b, &mut x, &mut a, &mut rev).is_some());
        for i in 0..n {
            assert!(
                (x[i] - want[i]).abs() < 1e-9 * want.amax(),
                "{i}: {} vs {}",
                x[i],
                want[i]
            );
        }
        let bad = [1.0, 2.0, 0.0];
        assert!(levinson(&bad, &[1.0; 3], &mut x, &mut a, &mut rev).is_none());
    }
}
