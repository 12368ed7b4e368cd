//! Bias handling of the drift-bounded estimator: a stationary detector, the learning of the
//! channel biases that rest makes observable, and the zero-rate update at rest.
//!
//! Not in the paper (its readings are bias-free). The approach is that of run-time gyroscope
//! offset correction (x-io Technologies' Fusion library, `FusionOffset`: below a rate
//! threshold for a timeout of 5 s, the offset follows the gyroscope output through a 0.02 Hz
//! first-order low-pass), transposed to the all-accelerometer array, which has no rate sensor.
//!
//! # What rest makes observable
//! A constant bias `b_i` per channel (eq. 18 order) enters the estimator in two ways:
//! - **Differential**: the pair differences of eqs. (2a-c) carry `b_d = b_j - b_i`, so eq. (2)
//!   gives the angular acceleration a bias `b_alpha = P_D^-1 b_d`. At rest the true angular
//!   acceleration is zero, so the estimator's `alpha` at rest *is* `b_alpha` plus noise: it is
//!   observable in every orientation and is learnt ([`BiasLearning::learning_time_constant_s`]).
//!   Unlearnt, the integral of eq. (3) ramps at `b_alpha`; the tilt loop holds the tilt axes at
//!   a tilt error `b_alpha / Ki` and the yaw-rate leak holds the vertical rate at
//!   `b_alpha tau_yaw` (module [`super::drift`]).
//! - **Common mode**: the fused specific force of eq. (14) carries the weighted mean
//!   `b_f = w_i b_i + w_j b_j` per axis. At rest `f = R^T g + b_f` with `R` unknown, and only
//!   `|f| = G0` is known: the component of `b_f` along gravity shows as `|f| - G0` and is
//!   learnt ([`BiasLearning::force_learning_time_constant_s`]: a gradient step of
//!   `(|f| - G0)^2 / 2` along `f / |f|`); the components perpendicular to gravity turn `f`
//!   exactly as a tilt of `|b_f,h| / G0` rad does and are **not observable** at one rest
//!   orientation (10 mg horizontal: 0.57 deg of tilt, which no rest period removes). Rest
//!   periods in different orientations make the other components observable one by one: the
//!   learnt vector is the one that fits every orientation seen.
//!
//! # Stationary detector
//! The detector reads the fused readings of eq. (14) as the sensors give them (without the
//! learnt specific-force bias, so that a learning step is no motion to it; without the
//! rotation terms of eq. 1b, which carry the estimated rate: a bias not yet learnt spins the
//! estimate about Z_B at several rad/s, whose centripetal term would hide the rest it needs),
//! through a first-order low-pass `f_f` at [`FAST_TIME_CONSTANT_S`]. Rest is declared when,
//! for [`BiasLearning::hold_s`] without a break:
//! - `|f_f|` is within [`BiasLearning::gravity_tolerance_mps2`] of the gravity-magnitude
//!   reference `m`: the magnitude as this unit reads gravity, a first-order low-pass of
//!   `|f_f|` at [`GRAVITY_REFERENCE_TIME_CONSTANT_S`] started on the first sample, held within
//!   [`GRAVITY_MAGNITUDE_BOUND_MPS2`] of G0 (the datasheet's bound on how far an uncalibrated
//!   unit reads 1 g from G0). Compared with G0 itself, a unit whose zero-g offset and
//!   sensitivity error along gravity exceed the tolerance would never be at rest and nothing
//!   would be learnt (ADXL355 unit 1 as delivered on the recommended design: `|f| - G0` = +0.39 m/s^2, 9.8 deg
//!   of tilt unlearnt). What the reference gives up is a steady acceleration without
//!   high-pass content held longer than a few `tau_m`, i.e. travelling tens of metres: not a
//!   hand-held instrument's motion; and
//! - its high-pass content, `|f_f - f_s|` with `f_s` a first-order low-pass at
//!   [`SLOW_TIME_CONSTANT_S`], mean-squared over [`DETECTOR_TIME_CONSTANT_S`], is below
//!   [`BiasLearning::highpass_threshold_mps2`] RMS. A rotation about a horizontal axis turns
//!   gravity in {B} (0.3 rad/s: 3 m/s^2 per s, `|f_f - f_s|` about 1.5 m/s^2), a translation
//!   accelerates it; the paper's ADXL-202E noise (0.044 m/s^2 per sample and axis after the
//!   fusion) leaves `0.044 sqrt(3 T / (2 tau_f))` = 0.017 m/s^2 at rest.
//!
//! A rotation about the vertical with no translation leaves the specific force unchanged and
//! is not detected (the angular acceleration is no criterion: with the paper's noise its
//! per-sample noise about Z_B is 16 rad/s^2, and before learning its bias is several rad/s^2):
//! its rate is the one nothing measures, which the yaw-rate leak (0.5 s) already takes to zero.
//!
//! # While stationary
//! - `b_alpha` follows the angular acceleration of eq. (2) at zero rate, `P_D^-1` times the
//!   bias-corrected differences (the centripetal compensation of the estimated rate left
//!   out: at rest the true rate is zero, and before learning the estimate spins), through
//!   Fusion's first-order update `b += k (alpha - b)`, with the gain of a running mean while
//!   little has been learnt: `k = max(T / (t_l + T), T / tau)`, `t_l` the rest time learnt so
//!   far (saturating at `tau`). So the first rest period gives the mean of its samples, and
//!   later ones a fading memory of `tau` that follows a temperature drift. Residual (paper
//!   noise): `sigma_alpha sqrt(T / t)` after `t` of rest, `sigma_alpha sqrt(T / (2 tau))`
//!   at the end (tau = 5 s: 0.019 rad/s^2 on X_B and Y_B, 0.16 rad/s^2 on Z_B).
//! - A **zero-rate update** of the vertical rate: the yaw-rate leak of module
//!   [`super::drift`] (0.5 s) is shortened to [`BiasLearning::zero_rate_time_constant_s`]
//!   (the true rate is zero). The yaw-rate error is a random walk of intensity `q_v`
//!   ([`super::drift::rate_random_walk_intensity`]); leaked with `tau` its RMS is
//!   `sqrt(q_v tau / 2)` (Z_B up, paper noise: 0.25 rad/s at 0.5 s, 0.036 rad/s at 10 ms),
//!   and a residual bias leaves `b tau`. The tilt axes are left to the loop: a zero-rate
//!   update there would change the loop's `H`, which the output filter `F` is designed
//!   against, and let the reference noise into the tremor band (measured with all three axes
//!   leaked at 10 ms, the design module's Monte Carlo at rest: 8-12 Hz output on Y_B 3.05 um
//!   against 2.95 um with the vertical rate alone and 2.85 um of the linear model; the tilt at
//!   rest would drop to 0.09 deg max).
//!
//! In motion every estimate is frozen and the loop runs as in module [`super::drift`].
//!
//! # Turn-on calibration
//! With [`BiasLearning::turn_on_s`] > 0 the first `turn_on_s` are taken as rest whatever the
//! detector says (the user holds the instrument still): the running means above over them.

use crate::G0;
use crate::lanes::Lane;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Time constant of the low-pass `f_f` of the fused readings the detector reads, s.
pub const FAST_TIME_CONSTANT_S: f64 = 0.01;
/// Time constant of the slow low-pass `f_s` of the detector, s.
pub const SLOW_TIME_CONSTANT_S: f64 = 0.5;
/// Time constant of the mean square of the detector's high-pass content, s.
pub const DETECTOR_TIME_CONSTANT_S: f64 = 0.2;
/// Time constant of the detector's gravity-magnitude reference `m`, s: longer than the hold
/// (1.5 s) and the slow low-pass (0.5 s), so that the onset of an acceleration shows in
/// `|f_f| - m` for seconds after the high-pass test has forgotten it (an acceleration `a` stays
/// beyond the tolerance for `tau_m ln(a / tol)`); short against a warm-up (minutes), which it
/// follows.
pub const GRAVITY_REFERENCE_TIME_CONSTANT_S: f64 = 5.0;
/// Bound on the departure of the reference `m` from G0, m/s^2: 155 mg, the largest departure
/// of a pair mean of eq. (14) from 1 g that Analog Devices' ADXL354/ADXL355 data sheet
/// (Rev. D, 6/2025, Table 2, the recommended design's part) allows: 0 g offset +-75 mg max plus
/// sensitivity +-8 % (235,520..276,480 LSB/g about 256,000) at 1 g. A unit reading gravity
/// beyond it is out of its data sheet and is never taken to be at rest.
pub const GRAVITY_MAGNITUDE_BOUND_MPS2: f64 = 0.155 * G0;

/// Parameters of the bias handling.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BiasLearning {
    /// Learn the biases at rest and apply the zero-rate update; `false`: the drift bounding
    /// alone (no detector effect, biases stay zero).
    pub enabled: bool,
    /// Rest needs `| |f_f| - m |` below this (`m` the gravity-magnitude reference), m/s^2.
    pub gravity_tolerance_mps2: f64,
    /// Rest needs the RMS high-pass content of the tilt reference below this, m/s^2.
    pub highpass_threshold_mps2: f64,
    /// Both conditions held this long declare rest, s.
    pub hold_s: f64,
    /// Time constant of the zero-rate update at rest, s.
    pub zero_rate_time_constant_s: f64,
    /// Time constant of the learning of the angular-acceleration bias at rest, s.
    pub learning_time_constant_s: f64,
    /// Time constant of the learning of the specific-force bias along gravity at rest, s.
    pub force_learning_time_constant_s: f64,
    /// Turn-on calibration: the first this many seconds are rest, s (0: none).
    pub turn_on_s: f64,
}

impl Default for BiasLearning {
    /// On: 0.3 m/s^2 magnitude tolerance, 0.05 m/s^2 high-pass threshold, 1.5 s hold, 10 ms
    /// zero-rate update, 5 s and 10 s learning, no turn-on calibration.
    fn default() -> Self {
        BiasLearning {
            enabled: true,
            gravity_tolerance_mps2: 0.3,
            highpass_threshold_mps2: 0.05,
            hold_s: 1.5,
            zero_rate_time_constant_s: 0.01,
            learning_time_constant_s: 5.0,
            force_learning_time_constant_s: 10.0,
            turn_on_s: 0.0,
        }
    }
}

impl BiasLearning {
    /// No learning, no zero-rate update.
    pub fn off() -> Self {
        BiasLearning {
            enabled: false,
            ..Self::default()
        }
    }

    /// Check every field against the sampling period `t_s`.
    pub fn validate(&self, t_s: f64) -> Result<(), String> {
        let pos = |v: f64| v.is_finite() && v > 0.0;
        for (v, what) in [
            (self.gravity_tolerance_mps2, "bias gravity tolerance"),
            (self.highpass_threshold_mps2, "bias high-pass threshold"),
        ] {
            if !pos(v) {
                return Err(format!("{what} must be positive and finite, got {v} m/s^2"));
            }
        }
        if !(self.hold_s.is_finite() && self.hold_s >= 0.0 && self.hold_s <= 3600.0) {
            return Err(format!("bias hold time must be in [0, 3600] s, got {} s", self.hold_s));
        }
        for (v, what) in [
            (self.zero_rate_time_constant_s, "zero-rate update time constant"),
            (self.learning_time_constant_s, "bias learning time constant"),
            (self.force_learning_time_constant_s, "force bias learning time constant"),
        ] {
            if !(pos(v) && v >= 2.0 * t_s) {
                return Err(format!("{what} must be finite and >= 2 T, got {v} s"));
            }
        }
        if !(self.turn_on_s.is_finite() && self.turn_on_s >= 0.0 && self.turn_on_s <= 3600.0) {
            return Err(format!(
                "turn-on calibration time must be in [0, 3600] s, got {} s",
                self.turn_on_s
            ));
        }
        Ok(())
    }
}

/// Plain-data state of the bias handling (per lane).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(serialize = "T: Serialize", deserialize = "T: Deserialize<'de>"))]
pub struct BiasState<T: Lane = f64> {
    /// Learnt angular-acceleration bias `b_alpha` in {B}, rad/s^2 (subtracted from eq. 2).
    pub angular_acceleration_bias_b_radps2: Vector3<T>,
    /// Learnt specific-force bias of the fused force of eq. (14) in {B}, m/s^2 (its
    /// component along each gravity direction seen at rest).
    pub specific_force_bias_b_mps2: Vector3<T>,
    /// Low-pass `f_f` of the fused readings, m/s^2.
    pub fast_force_b_mps2: Vector3<T>,
    /// Slow low-pass `f_s` of the fused readings, m/s^2.
    pub slow_force_b_mps2: Vector3<T>,
    /// Mean square of the high-pass content `f_f - f_s`, (m/s^2)^2.
    pub highpass_ms_mps2_sq: T,
    /// The gravity-magnitude reference `m` of the detector, m/s^2 (module doc).
    #[serde(default = "g0::<T>")]
    pub gravity_magnitude_mps2: T,
    /// Time both rest conditions have held, s (saturates at the hold time).
    pub still_s: T,
    /// Rest time learnt so far, s (saturates at the longer learning time constant).
    pub learnt_s: T,
    /// 1 at rest, 0 in motion (of the last sample).
    pub stationary: T,
}

/// G0 in every lane (the reference of a state written before it existed).
fn g0<T: Lane>() -> T {
    T::splat(G0)
}

impl<T: Lane> BiasState<T> {
    /// Before the first sample: nothing learnt, in motion.
    pub fn initial() -> Self {
        BiasState {
            angular_acceleration_bias_b_radps2: Vector3::zeros(),
            specific_force_bias_b_mps2: Vector3::zeros(),
            fast_force_b_mps2: Vector3::zeros(),
            slow_force_b_mps2: Vector3::zeros(),
            highpass_ms_mps2_sq: T::splat(0.0),
            gravity_magnitude_mps2: T::splat(G0),
            still_s: T::splat(0.0),
            learnt_s: T::splat(0.0),
            stationary: T::splat(0.0),
        }
    }
}

/// The bias handling of a running estimator: its gains and its state.
#[derive(Clone, Copy, Debug)]
pub(super) struct BiasRun<T: Lane> {
    p: BiasLearning,
    t: f64,
    /// `T / tau` of the fast and slow low-passes, the mean square, the zero-rate update and
    /// the two learnings.
    k_fast: f64,
    k_slow: f64,
    k_ms: f64,
    k_gravity: f64,
    pub(super) k_zero: f64,
    k_alpha: f64,
    k_force: f64,
    /// Samples of the turn-on calibration.
    turn_on_samples: u64,
    _lane: std::marker::PhantomData<T>,
}

impl<T: Lane> BiasRun<T> {
    pub(super) fn new(p: &BiasLearning, t: f64) -> Self {
        BiasRun {
            p: *p,
            t,
            k_fast: t / FAST_TIME_CONSTANT_S,
            k_slow: t / SLOW_TIME_CONSTANT_S,
            k_ms: t / DETECTOR_TIME_CONSTANT_S,
            k_gravity: t / GRAVITY_REFERENCE_TIME_CONSTANT_S,
            k_zero: t / p.zero_rate_time_constant_s,
            k_alpha: t / p.learning_time_constant_s,
            k_force: t / p.force_learning_time_constant_s,
            turn_on_samples: (p.turn_on_s / t).round() as u64,
            _lane: std::marker::PhantomData,
        }
    }

    /// Whether the handling learns and updates (the detector runs either way).
    pub(super) fn enabled(&self) -> bool {
        self.p.enabled
    }

    /// One sample of the detector and the learning, after the estimator's step: `f` the
    /// bias-corrected fused readings (eq. 14 without the terms of eq. 1b), `alpha` the
    /// bias-corrected angular
    /// acceleration of eq. (2) at zero rate, `n` the samples before this one. Returns the
    /// zero-rate gain
    /// `T / tau_z` per lane (zero in motion) for the loop.
    #[inline(always)]
    pub(super) fn update(&self, st: &mut BiasState<T>, f: &Vector3<T>, alpha: &Vector3<T>, n: u64, first: bool) -> T {
        let c = |v: f64| T::splat(v);
        // The fused readings as the sensors give them (the learnt force bias added back).
        let raw = f + st.specific_force_bias_b_mps2;
        let bound = c(GRAVITY_MAGNITUDE_BOUND_MPS2);
        if first {
            st.fast_force_b_mps2 = raw;
            st.slow_force_b_mps2 = raw;
            let m = raw.norm_squared().simd_sqrt();
            st.gravity_magnitude_mps2 = m.simd_clamp(c(G0) - bound, c(G0) + bound);
        }
        // Detector: magnitude and high-pass content of the low-passed fused readings.
        st.fast_force_b_mps2 += (raw - st.fast_force_b_mps2) * c(self.k_fast);
        let f_f = st.fast_force_b_mps2;
        st.slow_force_b_mps2 += (f_f - st.slow_force_b_mps2) * c(self.k_slow);
        let hp = (f_f - st.slow_force_b_mps2).norm_squared();
        st.highpass_ms_mps2_sq += (hp - st.highpass_ms_mps2_sq) * c(self.k_ms);
        let norm_raw = f_f.norm_squared().simd_sqrt();
        let m = st.gravity_magnitude_mps2 + (norm_raw - st.gravity_magnitude_mps2) * c(self.k_gravity);
        st.gravity_magnitude_mps2 = m.simd_clamp(c(G0) - bound, c(G0) + bound);
        let dev_m = norm_raw - st.gravity_magnitude_mps2;
        let tol = c(self.p.gravity_tolerance_mps2);
        let quiet = dev_m.simd_lt(tol) & dev_m.simd_gt(-tol);
        let th = self.p.highpass_threshold_mps2;
        let quiet = quiet & st.highpass_ms_mps2_sq.simd_lt(c(th * th));
        let held = (st.still_s + c(self.t)).simd_min(c(self.p.hold_s));
        st.still_s = held.select(quiet, c(0.0));
        let calibrating = n < self.turn_on_samples;
        let forced = c(if calibrating { 1.0 } else { 0.0 }).simd_gt(c(0.5));
        let rest = (st.still_s.simd_ge(c(self.p.hold_s)) & quiet) | forced;
        st.stationary = c(1.0).select(rest, c(0.0));
        if !self.p.enabled || first {
            return c(0.0);
        }
        // Learning gains: the running mean while little is learnt, then T / tau.
        let on = c(1.0).select(rest, c(0.0));
        let tau_max = self
            .p
            .learning_time_constant_s
            .max(self.p.force_learning_time_constant_s);
        st.learnt_s = (st.learnt_s + on * c(self.t)).simd_min(c(tau_max));
        let mean = c(self.t) / st.learnt_s.simd_max(c(self.t));
        let gain = |k: f64| mean.simd_max(c(k));
        // b_alpha += (T / tau) (alpha_raw - b_alpha), alpha = alpha_raw - b_alpha (Fusion).
        st.angular_acceleration_bias_b_radps2 += alpha * (on * gain(self.k_alpha));
        // Gradient step of (|f| - G0)^2 / 2 along f / |f|, on the bias-corrected force.
        let f_l = f_f - st.specific_force_bias_b_mps2;
        let norm = f_l.norm_squared().simd_sqrt();
        let dev = norm - c(G0);
        let inv = c(1.0) / norm.simd_max(c(1e-3 * G0));
        let step = f_l * (inv * dev * on * gain(self.k_force));
        st.specific_force_bias_b_mps2 += step;
        on * c(self.k_zero)
    }
}

#[cfg(test)]
mod tests;
