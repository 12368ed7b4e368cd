//! The supervisor: a canceller must never add motion. Per axis it checks the method's own
//! prediction against what the input later shows, and fades the command out when the
//! prediction error is not clearly below the signal.
//!
//! The prediction `x^(k)` of the displacement before the band-pass `H`, made `m` samples
//! earlier (`m = round((T + lead) / T)`, the command's own horizon), is passed through a copy
//! of `H` and compared with the input: `e = y - H x^`. Both go through the same in-band filter
//! (two cascaded band-passes of the band, [`SupervisorConfig::band_hz`]) into running powers
//! `P_e`, `P_y` (time constant [`SupervisorConfig::power_time_constant_s`]). With `y = H x + n`
//! and the noise of the next samples independent of the prediction,
//! `P_e - P_n ~ |H|^2 E|x - x^|^2` and `P_y - P_n ~ |H|^2 E|x|^2`: `P_e < P_y` is, in the
//! band, "the command removes more than it adds". An axis engages when `P_e / P_y` falls
//! below [`SupervisorConfig::engage_ratio`] and releases above
//! [`SupervisorConfig::release_ratio`] (hysteresis); the gain follows with a smoothstep ramp
//! of [`SupervisorConfig::fade_time_s`]. A fast guard compares the same two signals over the
//! short [`SupervisorConfig::guard_time_constant_s`]: when the error's power exceeds
//! [`SupervisorConfig::guard_ratio`] times the signal's (the command adds motion), the axis
//! releases at once and may engage again only when both ratios are back below their
//! thresholds; the slow ratio alone takes seconds to see a prediction that has just gone
//! wrong. Above [`GUARD_CUT`] times that threshold (a prediction an order of magnitude off)
//! the gain drops to zero at once instead of fading. A bad input sample (not finite, or beyond
//! [`SupervisorConfig::max_input_m`]) releases its axis for [`SupervisorConfig::hold_s`].
//!
//! Derived here (the power-ratio test is the classic "prediction gain" of linear prediction,
//! J. Makhoul, "Linear prediction: a tutorial review", Proc. IEEE 63(4), 1975).

use super::TremorError;
use super::memo::Memo;
use crate::filter::{BandPass, BandPassConfig, BandPassState};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Longest horizon `m` (samples) the supervisor can check.
pub const MAX_HORIZON: usize = 64;

/// How many times [`SupervisorConfig::guard_ratio`] the fast error ratio may reach before the
/// gain is cut at once rather than faded.
pub const GUARD_CUT: f64 = 10.0;

/// The memo of [`unit_noise_power`].
pub(super) static UNIT_NOISE: Memo<f64> = Memo::new();

/// `int S_n(f) |B(f)|^4 df` for a unit density at 10 Hz: the noise model's power through `B`,
/// one in-band band-pass (two in cascade); `S_n` the estimator's in-band floor
/// ([`super::noise_shape`]), `h` the estimator's band-pass. Memoised ([`super::memo`]): 22,500
/// points, milliseconds at every construction otherwise.
fn unit_noise_power(h: &BandPass, band: &BandPass, t_s: f64) -> f64 {
    UNIT_NOISE.get(format!("{h:?}|{band:?}|{t_s:?}"), || {
        let df = 0.02;
        (1..(0.45 / t_s / df) as usize)
            .map(|i| {
                let f = i as f64 * df;
                super::noise_shape(h, t_s, f) * band.response(f, t_s).norm_sqr().powi(2) * df
            })
            .sum()
    })
}

/// Parameters of a [`Supervisor`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SupervisorConfig {
    /// False: the gain is 1 from the first sample (no supervision).
    pub enabled: bool,
    /// Band of the power comparison, Hz.
    pub band_hz: [f64; 2],
    /// Time constant of the running powers, s.
    pub power_time_constant_s: f64,
    /// `P_e / P_y` below which an axis engages.
    pub engage_ratio: f64,
    /// `P_e / P_y` above which an engaged axis releases.
    pub release_ratio: f64,
    /// Duration of a fade in or out, s.
    pub fade_time_s: f64,
    /// How long a bad sample keeps its axis released, s.
    pub hold_s: f64,
    /// Largest plausible input magnitude, m: beyond it a sample is bad.
    pub max_input_m: f64,
    /// Time constant of the fast guard's powers, s.
    pub guard_time_constant_s: f64,
    /// Fast `P_e / P_y` above which an axis releases at once (and below which it may engage).
    pub guard_ratio: f64,
    /// Samples before an axis may engage (the methods' convergence), s.
    pub warmup_s: f64,
    /// An axis engages only when its in-band input power exceeds this many times the in-band
    /// power of the noise model (and releases below two thirds of that): the noise the
    /// estimator shows at rest is band-limited and hence predictable, so the error test alone
    /// would cancel it.
    pub min_signal_to_noise: f64,
}

impl SupervisorConfig {
    /// Tuned on the stochastic ensemble and the safety scenarios.
    pub fn tremor_default() -> Self {
        SupervisorConfig {
            enabled: true,
            band_hz: [6.0, 16.0],
            power_time_constant_s: 2.0,
            engage_ratio: 0.5,
            release_ratio: 0.8,
            fade_time_s: 0.3,
            hold_s: 1.0,
            max_input_m: 5e-3,
            guard_time_constant_s: 0.25,
            // 1 (the error just above the signal) trips on the paper sensor's noise: 5.78
            // against 6.11 dB on its ensemble mean (8 seeds), 2 costs nothing there.
            guard_ratio: 2.0,
            warmup_s: 2.0,
            min_signal_to_noise: 2.5,
        }
    }

    pub fn validate(&self, t_s: f64) -> Result<(), TremorError> {
        let err = |m: String| Err(TremorError(format!("supervisor: {m}")));
        BandPassConfig {
            highpass_hz: self.band_hz[0],
            lowpass_hz: self.band_hz[1],
        }
        .validate(t_s)
        .map_err(|e| TremorError(format!("supervisor band: {e}")))?;
        for (name, v) in [
            ("power_time_constant_s", self.power_time_constant_s),
            ("fade_time_s", self.fade_time_s),
            ("hold_s", self.hold_s),
            ("warmup_s", self.warmup_s),
            ("guard_time_constant_s", self.guard_time_constant_s),
            ("max_input_m", self.max_input_m),
            ("min_signal_to_noise", self.min_signal_to_noise),
        ] {
            if !(0.0..1e6).contains(&v) {
                return err(format!("{name} must be in [0, 1e6), got {v}"));
            }
        }
        if !(self.power_time_constant_s >= t_s && self.guard_time_constant_s >= t_s && self.max_input_m > 0.0) {
            return err("power_time_constant_s and guard_time_constant_s must be >= T and max_input_m > 0".into());
        }
        if !(self.guard_ratio.is_finite() && self.guard_ratio > 0.0) {
            return err(format!("guard_ratio must be finite and > 0, got {}", self.guard_ratio));
        }
        let (a, b) = (self.engage_ratio, self.release_ratio);
        if !(a.is_finite() && b.is_finite() && 0.0 < a && a <= b && b <= 10.0) {
            return err(format!("ratios must satisfy 0 < engage <= release <= 10, got {a}, {b}"));
        }
        Ok(())
    }
}

/// Plain-data state of a [`Supervisor`], per axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SupervisorState {
    pub samples: u64,
    /// The ring of past predictions `x^`, newest first.
    pub predictions: [Vec<f64>; 3],
    /// States of `H` on the predictions, of the in-band filters of `e` and `y`.
    pub filters: [[BandPassState; 5]; 3],
    /// `[P_e, P_y]`.
    pub power: [[f64; 2]; 3],
    /// `[P_e, P_y]` of the fast guard.
    pub guard_power: [[f64; 2]; 3],
    pub engaged: [bool; 3],
    /// The fade ramp in [0, 1] (the gain is its smoothstep).
    pub ramp: [f64; 3],
    /// Samples left of a bad sample's hold.
    pub hold: [u64; 3],
    /// `H x^` of the current sample, the prediction of the input.
    pub predicted_input: [f64; 3],
}

/// The fade-out of the module doc, three axes.
#[derive(Clone, Debug, PartialEq)]
pub struct Supervisor {
    config: SupervisorConfig,
    h: BandPass,
    band: BandPass,
    m: usize,
    lambda: f64,
    lambda_guard: f64,
    ramp_step: f64,
    /// In-band noise power of the noise model per axis, m^2.
    noise_power: [f64; 3],
    hold: u64,
    warmup: u64,
    s: SupervisorState,
    ring: [[f64; MAX_HORIZON + 1]; 3],
}

/// `3 r^2 - 2 r^3`: zero slope at both ends.
fn smoothstep(r: f64) -> f64 {
    r * r * (3.0 - 2.0 * r)
}

impl Supervisor {
    /// `noise`: the input's noise density at 10 Hz per axis (shape [`super::noise_shape`]).
    pub fn new(
        config: &SupervisorConfig,
        t_s: f64,
        h: BandPass,
        lead_s: f64,
        noise: &[f64; 3],
    ) -> Result<Self, TremorError> {
        config.validate(t_s)?;
        let m = ((t_s + lead_s) / t_s).round() as usize;
        if m > MAX_HORIZON {
            return Err(TremorError(format!(
                "supervisor: lead {lead_s} s is more than {MAX_HORIZON} samples"
            )));
        }
        let band = BandPass::new(
            &BandPassConfig {
                highpass_hz: config.band_hz[0],
                lowpass_hz: config.band_hz[1],
            },
            t_s,
        );
        let samples = |s: f64| (s / t_s).round() as u64;
        let unit = unit_noise_power(&h, &band, t_s);
        let ramp = if config.enabled { 0.0 } else { 1.0 };
        Ok(Supervisor {
            config: *config,
            h,
            band,
            m,
            lambda: (-t_s / config.power_time_constant_s).exp(),
            lambda_guard: (-t_s / config.guard_time_constant_s).exp(),
            ramp_step: if config.fade_time_s > 0.0 {
                t_s / config.fade_time_s
            } else {
                1.0
            },
            noise_power: noise.map(|n| n * unit),
            hold: samples(config.hold_s),
            warmup: samples(config.warmup_s),
            s: SupervisorState {
                samples: 0,
                predictions: std::array::from_fn(|_| vec![0.0; MAX_HORIZON + 1]),
                filters: Default::default(),
                power: [[0.0; 2]; 3],
                guard_power: [[0.0; 2]; 3],
                engaged: [!config.enabled; 3],
                ramp: [ramp; 3],
                hold: [0; 3],
                predicted_input: [0.0; 3],
            },
            ring: [[0.0; MAX_HORIZON + 1]; 3],
        })
    }

    pub fn state(&self) -> SupervisorState {
        let mut s = self.s.clone();
        s.predictions = std::array::from_fn(|k| self.ring[k].to_vec());
        s
    }

    /// Restore; `None` (nothing changed) when the sizes differ.
    pub fn set_state(&mut self, s: &SupervisorState) -> Option<()> {
        if s.predictions.iter().any(|p| p.len() != MAX_HORIZON + 1) {
            return None;
        }
        for k in 0..3 {
            self.ring[k].copy_from_slice(&s.predictions[k]);
        }
        self.s = s.clone();
        self.s.predictions = Default::default();
        Some(())
    }

    /// The input as the method takes it, and which components are good: a bad component
    /// (not finite or beyond `max_input_m`) is replaced by the prediction `H x^` of it.
    /// Advances the prediction filter `H` by one sample.
    pub(crate) fn screen(&mut self, y: &Vector3<f64>) -> (Vector3<f64>, [bool; 3]) {
        let mut valid = [true; 3];
        let mut used = *y;
        for k in 0..3 {
            let old = self.ring[k][self.m - 1];
            let p = self.h.run(&mut self.s.filters[k][0], old);
            self.s.predicted_input[k] = p;
            valid[k] = y[k].is_finite() && y[k].abs() <= self.config.max_input_m;
            if !valid[k] {
                used[k] = if p.is_finite() { p } else { 0.0 };
            }
        }
        (used, valid)
    }

    /// After the method's step: `ahead` its new prediction (for `m` samples on); returns the
    /// gain and the engaged flags.
    pub(crate) fn update(
        &mut self,
        y: &Vector3<f64>,
        valid: [bool; 3],
        ahead: &Vector3<f64>,
    ) -> (Vector3<f64>, [bool; 3]) {
        let s = &mut self.s;
        let mut gain = Vector3::zeros();
        for k in 0..3 {
            let r = &mut self.ring[k];
            r.copy_within(0..MAX_HORIZON, 1);
            r[0] = if ahead[k].is_finite() { ahead[k] } else { 0.0 };
            if !self.config.enabled {
                gain[k] = 1.0;
                continue;
            }
            let f = &mut s.filters[k];
            if valid[k] {
                let e = y[k] - s.predicted_input[k];
                let [_, f1, f2, f3, f4] = f;
                let eb = self.band.run(f2, self.band.run(f1, e));
                let yb = self.band.run(f4, self.band.run(f3, y[k]));
                let l = self.lambda;
                s.power[k][0] = l * s.power[k][0] + (1.0 - l) * eb * eb;
                s.power[k][1] = l * s.power[k][1] + (1.0 - l) * yb * yb;
                let g = self.lambda_guard;
                s.guard_power[k][0] = g * s.guard_power[k][0] + (1.0 - g) * eb * eb;
                s.guard_power[k][1] = g * s.guard_power[k][1] + (1.0 - g) * yb * yb;
            } else {
                s.hold[k] = self.hold;
            }
            let [pe, py] = s.power[k];
            let ratio = if py > 0.0 { pe / py } else { f64::INFINITY };
            let snr = self.config.min_signal_to_noise * self.noise_power[k];
            let quiet = py < snr * (2.0 / 3.0);
            let [ge, gy] = s.guard_power[k];
            // Not `ge > ratio * gy`: NaN must release.
            let guard_ok = ge <= self.config.guard_ratio * gy;
            if s.hold[k] > 0 || !(ratio <= self.config.release_ratio) || !ratio.is_finite() || quiet || !guard_ok {
                s.engaged[k] = false;
            } else if s.samples >= self.warmup && ratio < self.config.engage_ratio && py > snr {
                s.engaged[k] = true;
            }
            s.hold[k] = s.hold[k].saturating_sub(1);
            if !(ge <= GUARD_CUT * self.config.guard_ratio * gy) {
                s.ramp[k] = 0.0;
            }
            let target = if s.engaged[k] { 1.0 } else { 0.0 };
            let step = (target - s.ramp[k]).clamp(-self.ramp_step, self.ramp_step);
            s.ramp[k] = (s.ramp[k] + step).clamp(0.0, 1.0);
            gain[k] = smoothstep(s.ramp[k]);
        }
        // A filter state that is not finite (it cannot be for a screened input, but an
        // overflowing prediction could make it so) is cleared rather than carried on.
        for f in s.filters.iter_mut().flatten() {
            if !f.iter().flatten().all(|x| x.is_finite()) {
                *f = BandPassState::default();
            }
        }
        for p in s.power.iter_mut().chain(s.guard_power.iter_mut()).flatten() {
            if !p.is_finite() {
                *p = 0.0;
            }
        }
        s.samples = s.samples.saturating_add(1);
        (gain, s.engaged)
    }

    /// The in-band input power of each axis over that of the noise model (infinite for a
    /// noise-free model).
    pub fn signal_to_noise(&self) -> Vector3<f64> {
        Vector3::from_fn(|k, _| self.s.power[k][1] / self.noise_power[k])
    }

    /// The ratio `P_e / P_y` of each axis (infinite before any signal).
    pub fn error_ratio(&self) -> Vector3<f64> {
        Vector3::from_fn(|k, _| {
            let [pe, py] = self.s.power[k];
            if py > 0.0 { pe / py } else { f64::INFINITY }
        })
    }
}
