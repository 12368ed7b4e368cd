//! The bias figures of the design study: the bias term of the tilt screen
//! ([`DesignPoint::bias_tilt`]) and the units the tilt runs confirm a design on
//! ([`calibrated_unit`], [`warm_up_k`]).
//!
//! # What is left of a part's bias after a turn-on calibration
//! A unit calibrated at rest at turn-on has its zero-g offset, its sensitivity error along
//! gravity, its misalignment and its cross-axis reading of gravity removed in that orientation.
//! What stays over a run, per channel `i` (datasheet figures of [`Part::error_figures`], the
//! typical figure read as one standard deviation, as the presets read it,
//! [`crate::sensor::preset`] module doc):
//! - the offset tempco times the temperature change since the calibration, `c_i dT`;
//! - the sensitivity tempco times the temperature change times the gravity the channel reads,
//!   `s dT G0 u_i` (`u_i` = 1 on the channels along gravity, 0 across it);
//! - the bias instability's change since the calibration, a Gauss-Markov bias of std
//!   `sigma = B_min / 0.6174` ([`crate::sensor::preset::GAUSS_MARKOV_ALLAN_PEAK`]) and
//!   correlation time `T_c`: variance `2 sigma^2 (1 - exp(-t / T_c))` after `t`;
//! - the random walk over the run, variance `K^2 t`.
//!
//! # How a bias tilts the drift-bounded estimator at rest
//! - **Common mode** across gravity: the fused force of eq. (14) (equal weights: the design's
//!   channels have equal variances) carries `(b_i + b_j) / 2` per axis pair; its horizontal
//!   part turns the measured gravity exactly as a tilt of `|b_h| / G0` does and no rest
//!   removes it ([`crate::estimator::bias`] module doc).
//! - **Differential**: the pair differences of eq. (2) carry `b_j - b_i`, so the angular
//!   acceleration a bias `b_alpha = P_D^-1 b_d`, which the loop holds with the standing tilt
//!   `b_alpha / Ki` per tilt axis ([`crate::drift`] module doc, "Biases"; `Ki` of
//!   [`DriftCorrection::gains`] at the axis's scale). Unlearnt this is what a bias that moved
//!   since the last rest does in motion. At rest the bias handling learns `b_alpha` with a
//!   fading memory of `tau_l` ([`BiasLearning::learning_time_constant_s`]), which follows the
//!   warm-up's ramp with the lag `tau_l dT / tau_w` at its steepest (its start, the slope of
//!   `dT (1 - exp(-t / tau_w))`): the tempco terms enter the screen times `tau_l / tau_w`;
//!   the bias instability and the random walk enter whole (conservative).
//!
//! Both are constant over a run for a unit: over the population of units they are Gaussian
//! with the variances above, per tilt axis; the screen takes their RMS over the units
//! ([`BiasTilt::rms_deg`]) and the level a unit exceeds with probability [`UNIT_EXCEEDANCE`]
//! (the tilt magnitude of two equal-variance Gaussian axes is Rayleigh:
//! `rms sqrt(ln(1 / p))`, [`BiasTilt::unit_level_deg`]).
//!
//! # The temperature change the product must tolerate
//! [`DESIGN_TEMPERATURE_CHANGE_K`] = 5 K between the turn-on calibration and the measurement,
//! reached with [`WARM_UP_TIME_CONSTANT_S`]. 5 K is the warm-up of the bias requirements
//! (R-BIAS-REST, R-BIAS-MOTION: `WARM_K` of `verification/src/requirements/bias/native.rs`):
//! an instrument held in the hand warms from room temperature towards skin temperature
//! (about 33 degC against 20-25 degC of an operating room), a handle with thermal mass over
//! minutes, and the tilt verdict of the ADXL355 designs without bias learning was found to
//! turn between 2 K and 10 K. A product that must tolerate more (a sterilised instrument
//! still warm) is a different requirement: the screen scales with `dT`.

use super::DesignPoint;
use crate::G0;
use crate::drift::{DriftCorrection, rate_random_walk_intensity};
use crate::estimator::bias::BiasLearning;
use crate::geometry::AXIS_PAIRS;
use crate::sensor::AccelParams;
use crate::sensor::catalogue::Part;
use crate::sensor::preset::GAUSS_MARKOV_ALLAN_PEAK;
use crate::{Channel, Geometry};
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

/// The temperature change between the turn-on calibration and the measurement the product
/// must tolerate, K (module doc).
pub const DESIGN_TEMPERATURE_CHANGE_K: f64 = 5.0;
/// Time constant of the warm-up by [`DESIGN_TEMPERATURE_CHANGE_K`], s: that of the tilt study
/// of `docs/sensors.md` (a handle warming in the hand; the FMU's default is 300 s, slower and
/// easier to follow).
pub const WARM_UP_TIME_CONSTANT_S: f64 = 60.0;
/// The units of a part the tilt runs confirm a design on (one per lane of a run).
pub const BIAS_UNITS: [u64; 4] = [1, 2, 3, 4];
/// Probability with which [`BiasTilt::unit_level_deg`] may be exceeded by a unit.
pub const UNIT_EXCEEDANCE: f64 = 0.05;

/// The bias term of a design's tilt screen at rest, deg: per orientation (gravity along X_B,
/// Y_B, Z_B) the RMS over the part's units, and the screen's figures of the worst orientation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BiasTilt {
    /// The temperature change since the calibration, K.
    pub temperature_change_k: f64,
    /// Common mode across gravity (unobservable at rest), per orientation.
    pub common_mode_deg: [f64; 3],
    /// Differential, the standing tilt of the unlearnt `b_alpha` (motion since the last rest).
    pub differential_unlearnt_deg: [f64; 3],
    /// Differential as the design's estimator leaves it at rest (learnt but for its lag where
    /// it learns; [`Self::differential_unlearnt_deg`] where it does not).
    pub differential_deg: [f64; 3],
    /// Common mode and differential at rest in quadrature, per orientation.
    pub per_orientation_rms_deg: [f64; 3],
    /// Worst orientation: RMS over the units.
    pub rms_deg: f64,
    /// Worst orientation: the level a unit exceeds with probability [`UNIT_EXCEEDANCE`].
    pub unit_level_deg: f64,
}

/// Per-channel bias variance after a turn-on calibration, over a run of `run_s` with gravity
/// along body axis `up`, (m/s^2)^2 (module doc).
pub fn residual_bias_variance(part: &Part, temperature_change_k: f64, run_s: f64, up: usize) -> [f64; 6] {
    let f = part.error_figures();
    let mg = 1e-3 * G0;
    let ug = 1e-6 * G0;
    let gm = if f.bias_instability_ug > 0.0 && f.bias_correlation_time_s > 0.0 {
        let s = f.bias_instability_ug / GAUSS_MARKOV_ALLAN_PEAK * ug;
        2.0 * s * s * (1.0 - (-run_s / f.bias_correlation_time_s).exp())
    } else {
        0.0
    };
    let rw = (f.bias_random_walk_ug_per_rts * ug).powi(2) * run_s;
    std::array::from_fn(|c| {
        let axis = Channel::ALL[c].axis();
        let offset = f.offset_tempco_mg_per_k[usize::from(axis == 2)].typical * mg * temperature_change_k;
        let along = if axis == up { 1.0 } else { 0.0 };
        let scale = f.sensitivity_tempco_per_k.typical * temperature_change_k * G0 * along;
        offset * offset + scale * scale + gm + rw
    })
}

/// Variances per axis pair of eq. (2)/(14) order: `(var b_i + var b_j)` of its two channels.
fn pair_sums(var: &[f64; 6]) -> Vector3<f64> {
    Vector3::from_fn(|d, _| {
        let (i, j) = AXIS_PAIRS[d];
        let ch = |s: usize| Channel::of(s, d).expect("pair sensor sees its axis").index();
        var[ch(i)] + var[ch(j)]
    })
}

/// Tilt variances, rad^2, of per-channel bias variances `var` with gravity along `up`:
/// (common mode, differential through the loop's `Ki` per body axis).
fn tilt_variances(geometry: &Geometry, ki: &Vector3<f64>, var: &[f64; 6], up: usize) -> (f64, f64) {
    let sums = pair_sums(var);
    let across = [(up + 1) % 3, (up + 2) % 3];
    // Common mode: (b_i + b_j) / 2 per horizontal axis, over G0.
    let common = across.iter().map(|&m| 0.25 * sums[m]).sum::<f64>() / (G0 * G0);
    // Differential: cov(b_alpha) = P_D^-1 diag(var b_d) P_D^-T, standing tilt b_alpha / Ki.
    let p = geometry.p_d_inv();
    let c: Matrix3<f64> = p * Matrix3::from_diagonal(&sums) * p.transpose();
    let differential = across.iter().map(|&k| c[(k, k)] / (ki[k] * ki[k])).sum::<f64>();
    (common, differential)
}

impl DesignPoint {
    /// The bias term of this design's tilt screen after a turn-on calibration and a warm-up by
    /// `temperature_change_k` with [`WARM_UP_TIME_CONSTANT_S`], over a run of `run_s` (module
    /// doc), through the product default's loop and bias learning
    /// ([`DesignPoint::estimator_config`]).
    pub fn bias_tilt(&self, temperature_change_k: f64, run_s: f64) -> BiasTilt {
        let cfg = self.estimator_config();
        let drift = cfg.drift.expect("the product default bounds the drift");
        let q = rate_random_walk_intensity(&self.geometry, &cfg.channel_noise_variance_mps2_sq, cfg.sample_period_s);
        let scales = DriftCorrection::axis_scales(&q);
        let ki = Vector3::from_fn(|k, _| drift.gains(scales[k]).1);
        let learning: &BiasLearning = &drift.bias;
        // The tempco terms' share the learning leaves at rest: its lag on the warm-up's ramp.
        let lag = if learning.enabled {
            (learning.learning_time_constant_s / WARM_UP_TIME_CONSTANT_S).min(1.0)
        } else {
            1.0
        };
        let deg = |v: f64| v.sqrt().to_degrees();
        let mut out = BiasTilt {
            temperature_change_k,
            common_mode_deg: [0.0; 3],
            differential_unlearnt_deg: [0.0; 3],
            differential_deg: [0.0; 3],
            per_orientation_rms_deg: [0.0; 3],
            rms_deg: 0.0,
            unit_level_deg: 0.0,
        };
        for up in 0..3 {
            let all = residual_bias_variance(self.part, temperature_change_k, run_s, up);
            let random = residual_bias_variance(self.part, 0.0, run_s, up);
            let (common, unlearnt) = tilt_variances(&self.geometry, &ki, &all, up);
            let tempco: [f64; 6] = std::array::from_fn(|c| (all[c] - random[c]) * lag * lag + random[c]);
            let (_, differential) = tilt_variances(&self.geometry, &ki, &tempco, up);
            out.common_mode_deg[up] = deg(common);
            out.differential_unlearnt_deg[up] = deg(unlearnt);
            out.differential_deg[up] = deg(differential);
            out.per_orientation_rms_deg[up] = deg(common + differential);
        }
        out.rms_deg = out.per_orientation_rms_deg.iter().copied().fold(0.0, f64::max);
        out.unit_level_deg = out.rms_deg * (1.0 / UNIT_EXCEEDANCE).ln().sqrt();
        out
    }
}

/// The tilt screen of a design with the bias figures, deg: the noise of the drift loop's
/// linear model ([`crate::drift::tilt_variance_at_rest`], as [`DesignPoint::tilt_bound`] but
/// without the catalogue's bias-instability term, which [`BiasTilt`] carries from the error
/// figures) and the bias term, per orientation, worst orientation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TiltScreen {
    /// RMS: noise and bias (RMS over the units) in quadrature.
    pub rms_deg: f64,
    /// Max: the noise's 5 % exceedance level of a run ([`DesignPoint::tilt_bound`]'s union
    /// bound) plus the bias level of a unit at [`UNIT_EXCEEDANCE`] (constant over the run).
    pub max_deg: f64,
    /// The bias term.
    pub bias: BiasTilt,
}

impl DesignPoint {
    /// [`TiltScreen`] after a warm-up by `temperature_change_k`, over a run of
    /// [`super::TILT_RUN_S`] with the tilt counted after [`super::TILT_SETTLE_S`].
    pub fn tilt_screen(&self, temperature_change_k: f64) -> TiltScreen {
        self.tilt_screen_from(&self.tilt_noise_variance(), temperature_change_k)
    }

    /// [`Self::tilt_screen`] from the noise variances of [`DesignPoint::tilt_noise_variance`]
    /// (the sweep computes them once for both figures).
    pub fn tilt_screen_from(&self, noise: &[f64; 3], temperature_change_k: f64) -> TiltScreen {
        let bias = self.bias_tilt(temperature_change_k, super::TILT_RUN_S);
        let n = (super::TILT_RUN_S - super::TILT_SETTLE_S) * self.sample_rate_hz;
        let k_run = (n / super::TILT_MAX_EXCEEDANCE).ln().sqrt();
        let k_unit = (1.0 / UNIT_EXCEEDANCE).ln().sqrt();
        let (mut rms, mut max) = (0.0f64, 0.0f64);
        for (o, var) in noise.iter().enumerate() {
            let b = bias.per_orientation_rms_deg[o].to_radians();
            rms = rms.max((var + b * b).sqrt());
            max = max.max((var * k_run * k_run).sqrt() + b * k_unit);
        }
        TiltScreen {
            rms_deg: rms.to_degrees(),
            max_deg: max.to_degrees(),
            bias,
        }
    }
}

/// Unit `unit` of `part` calibrated at turn-on at rest (its constant reading errors in the
/// calibration orientation removed: zero-g offset, sensitivity error, misalignment and
/// cross-axis switched off), with its tempcos, bias instability, random walk and noise, at
/// the reference temperature ([`crate::sensor::AccelerometerArray::set_temperature_offset`]
/// moves it).
pub fn calibrated_unit(part: &Part, unit: u64) -> AccelParams {
    let mut p = part.datasheet_params(unit);
    p.effects.constant_bias = false;
    p.effects.scale_factor = false;
    p.effects.misalignment = false;
    p.effects.cross_axis = false;
    p
}

/// The warm-up since the calibration at `t_s`: `dT (1 - exp(-t / tau_w))`, K (the FMU's
/// `sensor.warm_up`, [`crate::sensor::WarmUp`]).
pub fn warm_up_k(temperature_change_k: f64, t_s: f64) -> f64 {
    temperature_change_k * (1.0 - (-t_s / WARM_UP_TIME_CONSTANT_S).exp())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensor::catalogue::CATALOGUE;

    fn part(id: &str) -> &'static Part {
        CATALOGUE.iter().find(|p| p.id == id).unwrap()
    }

    /// The screen against its closed form on the ADXL355 in the paper's geometry, Z_B up: only
    /// the sensitivity tempco along gravity and the offset tempco enter; the common mode is the
    /// X/Y offset tempco's (0.01 mg/K x 5 K per channel: 0.05 mg / sqrt(2) per fused axis,
    /// two axes: 0.05 mg, 2.9e-3 deg); unlearnt the Z pair's sensitivity tempco (1e-4 x 5 K x
    /// 1 g per channel) dominates; learnt it is 5 s / 60 s of it.
    #[test]
    fn the_bias_term_has_its_closed_form() {
        let d = DesignPoint {
            part: part("adxl355"),
            sample_rate_hz: 1000.0,
            geometry: Geometry::paper_default(),
        };
        let b = d.bias_tilt(5.0, 60.0);
        let rw = (0.169e-6 * G0).powi(2) * 60.0;
        let cm = (2.0 * 0.25 * 2.0 * ((0.05e-3 * G0).powi(2) + rw)).sqrt() / G0;
        assert!((b.common_mode_deg[2] / cm.to_degrees() - 1.0).abs() < 0.01, "{b:?}");
        assert!(b.differential_unlearnt_deg[2] > 10.0 * b.common_mode_deg[2], "{b:?}");
        let ratio = b.differential_deg[2] / b.differential_unlearnt_deg[2];
        assert!((ratio - 5.0 / 60.0).abs() < 0.01, "{ratio}");
        // Linear in the temperature change (the random terms are microg).
        let b2 = d.bias_tilt(10.0, 60.0);
        assert!((b2.differential_unlearnt_deg[2] / b.differential_unlearnt_deg[2] - 2.0).abs() < 1e-3);
        assert!((b.unit_level_deg / b.rms_deg - 20f64.ln().sqrt()).abs() < 1e-12);
        // No temperature change: the random terms alone.
        assert!(d.bias_tilt(0.0, 60.0).rms_deg < 1e-3, "{:?}", d.bias_tilt(0.0, 60.0));
    }
}
