//! Estimators: the paper's all-accelerometer design (6A, eqs. 2-16) and the conventional
//! three-gyro three-accelerometer baseline (3G-3A), sample by sample.
//!
//! Both share the back half of section III, [`Navigator`]: attitude from the angular velocity
//! (eqs. 5-9), gravity removal (eq. 10), origin velocity (eq. 11), tip velocity and
//! displacement (eqs. 12-16) and the tremor band-pass (section II).
//!
//! Integration rule: every integral of section III (eqs. 3, 5, 7, 11, 16) is the trapezoidal
//! rule over one sample period T, the rule the paper itself states for eq. (20). The first
//! sample sets the initial conditions and integrates nothing.

use crate::drift::{CorrectionFilter, DriftCorrection, DriftState};
use crate::filter::{BandPass, BandPassState};
use crate::geometry::{AXIS_PAIRS, Channel, Geometry};
#[cfg(doc)]
use crate::lanes::F64x4;
use crate::lanes::{Lane, splat_quaternion, splat3};
use crate::{G0, gravity_w};
use nalgebra::{Matrix3, Quaternion, SVector, SimdBool, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::fmt;

pub use crate::filter::BandPassConfig;

/// How the angular velocity is recovered from the differential velocities (review note 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum OmegaVariant {
    /// Eqs. (3)-(4) as printed: `Omega = P_D^-1 U_D` with `U_D` the integral of the whole
    /// differential acceleration, which silently takes the centripetal term
    /// `Omega x Omega x P` of eq. (2) for part of the angular velocity.
    #[default]
    Paper,
    /// Subtract the centripetal term of eq. (2) before integrating, so that the integral is
    /// exactly `P_D Omega`; solved by three fixed-point iterations per sample.
    ///
    /// The subtraction feeds the rate back into its own derivative, and that feedback is
    /// unstable ([`crate::analysis::compensated_error_growth_rate`], growing with |Omega|):
    /// it runs away within a second on multi-axis rotations of several rad/s, and with
    /// sensor noise, whose integral random-walks the rate estimate, it runs away within
    /// seconds even at rest (about 2 s with the paper's ADXL-202E noise). Open loop, use it
    /// for noise-free analysis and short runs only. Closed by the drift bounding
    /// ([`EstimatorConfig::drift_bounded_default`]) it stays bounded: the tilt loop holds the
    /// tilt-axis rates and the yaw-rate leak (0.5 s) keeps the vertical rate at about
    /// 0.25 rad/s RMS, where the growth rate is below the leak rate (with a 2 s leak, 0.5 rad/s
    /// RMS, it still ran away within seconds, measured with a 1 Hz loop).
    CentripetalCompensated,
}

/// Initial state of the instrument at the first sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitialConditions {
    /// `q_WB` at t = 0. Section III: {B} coincides with {W} at t = 0 (identity).
    pub attitude_wb: UnitQuaternion<f64>,
    /// Angular velocity at t = 0 in {B}, rad/s: the integration constant of eq. (3).
    pub angular_velocity_b_radps: Vector3<f64>,
    /// Velocity of the origin of {B} in {W} at t = 0, m/s: the constant of eq. (11).
    pub velocity_w_mps: Vector3<f64>,
}

impl Default for InitialConditions {
    fn default() -> Self {
        InitialConditions {
            attitude_wb: UnitQuaternion::identity(),
            angular_velocity_b_radps: Vector3::zeros(),
            velocity_w_mps: Vector3::zeros(),
        }
    }
}

/// Configuration of the 6A estimator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EstimatorConfig {
    /// Sample period T, s.
    pub sample_period_s: f64,
    /// Sensor positions and l1.
    pub geometry: Geometry,
    /// Paper or centripetal-compensated angular velocity.
    pub omega_variant: OmegaVariant,
    /// Per-sample white-noise variance of each channel (eq. 18 order), (m/s^2)^2; the
    /// weights of the fusion of eq. (14). Equal values give the equal weights of eq. (17).
    pub channel_noise_variance_mps2_sq: [f64; 6],
    /// Corners of the tremor-band output.
    pub band_pass: BandPassConfig,
    /// State at the first sample.
    pub initial: InitialConditions,
    /// Drift bounding ([`crate::drift`]); `None` is the paper's open-loop design.
    #[serde(default)]
    pub drift: Option<DriftCorrection>,
}

impl EstimatorConfig {
    /// The paper's design: default geometry, T = 1 ms, equal weights with the paper's
    /// ADXL-202E variance (3850 mm^2/s^4, section IV), printed eqs. (3)-(4).
    pub fn paper_default() -> Self {
        EstimatorConfig {
            sample_period_s: crate::DEFAULT_SAMPLE_PERIOD_S,
            geometry: Geometry::paper_default(),
            omega_variant: OmegaVariant::Paper,
            channel_noise_variance_mps2_sq: [3.85e-3; 6],
            band_pass: BandPassConfig::default(),
            initial: InitialConditions::default(),
            drift: None,
        }
    }

    /// The product default: the paper's design with the drift bounding of [`crate::drift`]
    /// and the centripetal-compensated rate, which the closed loop keeps stable (the open-loop
    /// compensated variant runs away within seconds with sensor noise).
    pub fn drift_bounded_default() -> Self {
        EstimatorConfig {
            omega_variant: OmegaVariant::CentripetalCompensated,
            drift: Some(DriftCorrection::default()),
            ..Self::paper_default()
        }
    }

    /// Check every field; the message names the offending one.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        let t = self.sample_period_s;
        if !(t.is_finite() && t > 0.0) {
            return Err(EstimatorError(format!(
                "sample period must be positive and finite, got {t} s"
            )));
        }
        for (c, v) in Channel::ALL.iter().zip(self.channel_noise_variance_mps2_sq) {
            if !(v.is_finite() && v >= 0.0) {
                return Err(EstimatorError(format!(
                    "noise variance of channel {} must be finite and >= 0, got {v}",
                    c.name()
                )));
            }
        }
        self.band_pass.validate(t).map_err(EstimatorError)?;
        if let Some(d) = &self.drift {
            d.validate(t).map_err(EstimatorError)?;
        }
        let i = &self.initial;
        if !(i.attitude_wb.coords.iter().all(|x| x.is_finite())
            && i.angular_velocity_b_radps.iter().all(|x| x.is_finite())
            && i.velocity_w_mps.iter().all(|x| x.is_finite()))
        {
            return Err(EstimatorError("initial conditions must be finite".into()));
        }
        Ok(())
    }
}

impl Default for EstimatorConfig {
    fn default() -> Self {
        Self::paper_default()
    }
}

/// Why an estimator could not be built or stepped.
#[derive(Clone, Debug, PartialEq)]
pub struct EstimatorError(pub String);

impl fmt::Display for EstimatorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "estimator: {}", self.0)
    }
}

impl std::error::Error for EstimatorError {}

/// The estimates after one sample (of every lane, for a lane type other than `f64`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(serialize = "T: Serialize", deserialize = "T: Deserialize<'de>"))]
pub struct Estimate<T: Lane = f64> {
    /// `Omega` of eq. (4), in {B}, rad/s.
    pub angular_velocity_b_radps: Vector3<T>,
    /// `alpha` from eq. (2): `P_D^-1` times the differential accelerations, in {B}, rad/s^2.
    pub angular_acceleration_b_radps2: Vector3<T>,
    /// `Theta` of eq. (5), the integral of the body rate, rad.
    pub angular_displacement_b_rad: Vector3<T>,
    /// `q_WB` of eqs. (6)-(7).
    pub attitude_wb: UnitQuaternion<T>,
    /// Specific force at the origin of {B}, fused per axis (eq. 14), in {B}, m/s^2.
    pub origin_specific_force_b_mps2: Vector3<T>,
    /// `A_E` of eq. (10) at the origin of {B}: acceleration with gravity removed, in {W}, m/s^2.
    pub origin_acceleration_w_mps2: Vector3<T>,
    /// `U_E` of eq. (11), velocity of the origin of {B} in {W}, m/s.
    pub origin_velocity_w_mps: Vector3<T>,
    /// Displacement of the origin of {B} since t = 0, in {W}, m (integral of `U_E`).
    pub origin_displacement_w_m: Vector3<T>,
    /// `U_tip` of eq. (15), in {W}, m/s.
    pub tip_velocity_w_mps: Vector3<T>,
    /// `P_tip` of eq. (16) less its initial value: tip displacement since t = 0, in {W}, m.
    pub tip_displacement_w_m: Vector3<T>,
    /// Tip displacement in the tremor band (section II), in {W}, m.
    pub tremor_tip_displacement_w_m: Vector3<T>,
    /// The same in {B}: `q_WB^-1` applied to the {W} one, m. The instrument axes, which is
    /// what a tool-mounted manipulator cancels; independent of a constant yaw error.
    pub tremor_tip_displacement_b_m: Vector3<T>,
}

impl<T: Lane> Estimate<T> {
    /// Every vector output (all but the attitude), in field order.
    pub fn vectors(&self) -> [Vector3<T>; 11] {
        [
            self.angular_velocity_b_radps,
            self.angular_acceleration_b_radps2,
            self.angular_displacement_b_rad,
            self.origin_specific_force_b_mps2,
            self.origin_acceleration_w_mps2,
            self.origin_velocity_w_mps,
            self.origin_displacement_w_m,
            self.tip_velocity_w_mps,
            self.tip_displacement_w_m,
            self.tremor_tip_displacement_w_m,
            self.tremor_tip_displacement_b_m,
        ]
    }

    fn initial(init: &InitialConditions) -> Self {
        let z = Vector3::zeros();
        Estimate {
            angular_velocity_b_radps: splat3(&init.angular_velocity_b_radps),
            angular_acceleration_b_radps2: z,
            angular_displacement_b_rad: z,
            attitude_wb: splat_quaternion(&init.attitude_wb),
            origin_specific_force_b_mps2: splat3(
                &init.attitude_wb.inverse_transform_vector(&Vector3::new(0.0, 0.0, G0)),
            ),
            origin_acceleration_w_mps2: z,
            origin_velocity_w_mps: splat3(&init.velocity_w_mps),
            origin_displacement_w_m: z,
            tip_velocity_w_mps: z,
            tip_displacement_w_m: z,
            tremor_tip_displacement_w_m: z,
            tremor_tip_displacement_b_m: z,
        }
    }
}

/// What one sample contributes to the shared back half: body rate, specific force at the
/// origin of {B} and the angular acceleration behind it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Sample<T: Lane> {
    omega_b: Vector3<T>,
    alpha_b: Vector3<T>,
    specific_force_b: Vector3<T>,
}

/// The back half of section III, shared by both estimators: eqs. (5)-(16) and the tremor band.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Navigator<T: Lane = f64> {
    t_s: f64,
    tip_b: Vector3<T>,
    /// Tip lever in {W} at t = 0.
    lever0_w: Vector3<T>,
    band: BandPass,
    /// [`BandPass::double_integral_gains`] at `t_s`.
    double_integral: [f64; 2],
    state: NavigatorState<T>,
}

/// Plain-data state of a [`Navigator`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(serialize = "T: Serialize", deserialize = "T: Deserialize<'de>"))]
pub struct NavigatorState<T: Lane = f64> {
    /// Samples processed so far.
    pub samples: u64,
    /// The latest estimate.
    pub estimate: Estimate<T>,
    band: [BandPassState<T>; 3],
}

impl<T: Lane> NavigatorState<T> {
    fn initial(init: &InitialConditions) -> Self {
        NavigatorState {
            samples: 0,
            estimate: Estimate::initial(init),
            band: [[[T::splat(0.0); 2]; 3]; 3],
        }
    }
}

impl<T: Lane> Navigator<T> {
    fn new(t_s: f64, tip_b: Vector3<f64>, band: &BandPassConfig, init: &InitialConditions) -> Self {
        Navigator {
            t_s,
            tip_b: splat3(&tip_b),
            lever0_w: splat3(&(init.attitude_wb * tip_b)),
            band: BandPass::new(band, t_s),
            double_integral: BandPass::new(band, t_s).double_integral_gains(t_s),
            state: NavigatorState::initial(init),
        }
    }

    /// Back to the state `new` builds with `init`. The band-pass design and the tip depend on
    /// the configuration only and are kept.
    fn restart(&mut self, init: &InitialConditions) {
        self.state = NavigatorState::initial(init);
    }

    /// Advance by one sample. On the first sample only the rate-derived outputs are set.
    #[inline(always)]
    fn advance(&mut self, s: &Sample<T>) {
        let c = |v: f64| T::splat(v);
        let t = c(self.t_s);
        let half_t = c(0.5) * t;
        let first = self.state.samples == 0;
        let e = &mut self.state.estimate;
        let omega_prev = e.angular_velocity_b_radps;
        if !first {
            // Eq. (5), trapezoidal.
            e.angular_displacement_b_rad += (omega_prev + s.omega_b) * half_t;
            let phi = rotation_vector(&omega_prev, &s.omega_b, half_t, t * t / c(12.0));
            e.attitude_wb *= rotation_quaternion(&phi);
        }
        e.angular_velocity_b_radps = s.omega_b;
        e.angular_acceleration_b_radps2 = s.alpha_b;
        e.origin_specific_force_b_mps2 = s.specific_force_b;
        // Eq. (10) with the physical sign (review note 4): a = R f + g_W, zero at rest.
        let a_w = e.attitude_wb * s.specific_force_b + splat3::<T>(&gravity_w());
        // Eqs. (12), (13): tip lever arm and angular velocity in {W}.
        let omega_w = e.attitude_wb * s.omega_b;
        let lever_w = e.attitude_wb * self.tip_b;
        if first {
            e.origin_acceleration_w_mps2 = a_w;
            e.tip_velocity_w_mps = e.origin_velocity_w_mps + omega_w.cross(&lever_w);
        } else {
            // Eq. (11), trapezoidal.
            let u_prev = e.origin_velocity_w_mps;
            e.origin_velocity_w_mps += (e.origin_acceleration_w_mps2 + a_w) * half_t;
            e.origin_acceleration_w_mps2 = a_w;
            e.origin_displacement_w_m += (u_prev + e.origin_velocity_w_mps) * half_t;
            // Eq. (15), then eq. (16), trapezoidal.
            let tip_prev = e.tip_velocity_w_mps;
            e.tip_velocity_w_mps = e.origin_velocity_w_mps + omega_w.cross(&lever_w);
            e.tip_displacement_w_m += (tip_prev + e.tip_velocity_w_mps) * half_t;
        }
        for k in 0..3 {
            e.tremor_tip_displacement_w_m[k] = self.band.run(&mut self.state.band[k], e.tip_displacement_w_m[k]);
        }
        e.tremor_tip_displacement_b_m = e.attitude_wb.inverse_transform_vector(&e.tremor_tip_displacement_w_m);
        self.state.samples += 1;
    }

    /// [`Self::advance`] with every state bounded ([`crate::drift`]): the attitude is given,
    /// `published` is the attitude output and `gravity` the one of eq. (10) and the tremor
    /// output; the angular displacement, origin velocity and displacement are leaky
    /// trapezoids (`x_k = lambda x_k-1 + ...`, corner `-ln(lambda) / (2 pi T)`), the tip
    /// displacement is the origin's plus the lever's change (eq. 16 without the integral),
    /// and the tremor output is the band-pass of the double integral in the cancelled form of
    /// [`BandPass::run_double_integral`]: the paper's transfer function, bounded states.
    #[inline(always)]
    fn advance_bounded(
        &mut self,
        s: &Sample<T>,
        published: &UnitQuaternion<T>,
        gravity: &UnitQuaternion<T>,
        lambda: T,
    ) {
        let half_t = T::splat(0.5 * self.t_s);
        let first = self.state.samples == 0;
        let e = &mut self.state.estimate;
        if !first {
            e.angular_displacement_b_rad =
                e.angular_displacement_b_rad * lambda + (e.angular_velocity_b_radps + s.omega_b) * half_t;
        }
        e.attitude_wb = *published;
        e.angular_velocity_b_radps = s.omega_b;
        e.angular_acceleration_b_radps2 = s.alpha_b;
        e.origin_specific_force_b_mps2 = s.specific_force_b;
        // One rotation matrix for the six products below (cheaper than six quaternion ones).
        let r = gravity.to_rotation_matrix().into_inner();
        // Eq. (10), physical sign (review note 4).
        let a_w = r * s.specific_force_b + splat3::<T>(&gravity_w());
        // Eqs. (12), (13).
        let omega_w = r * s.omega_b;
        let lever_w = r * self.tip_b;
        if !first {
            // Eq. (11), trapezoidal with a leak.
            let u_prev = e.origin_velocity_w_mps;
            e.origin_velocity_w_mps = e.origin_velocity_w_mps * lambda + (e.origin_acceleration_w_mps2 + a_w) * half_t;
            e.origin_displacement_w_m =
                e.origin_displacement_w_m * lambda + (u_prev + e.origin_velocity_w_mps) * half_t;
        }
        e.origin_acceleration_w_mps2 = a_w;
        // Eq. (15); eq. (16) as the origin's displacement plus the lever's change.
        e.tip_velocity_w_mps = e.origin_velocity_w_mps + omega_w.cross(&lever_w);
        e.tip_displacement_w_m = e.origin_displacement_w_m + lever_w - self.lever0_w;
        // The tremor output from the tip acceleration (eq. 1b carried to the tip): the
        // attitude enters through gravity removal only (g dtheta / w^2, 2.5 mm/rad at 10 Hz),
        // not through the lever (l1 dtheta, 150 mm/rad), so the correction of the attitude
        // stays out of the band. Kinematically the same as eqs. (15)-(16).
        let w = s.omega_b;
        let a_tip_w = a_w + r * (s.alpha_b.cross(&self.tip_b) + w.cross(&w.cross(&self.tip_b)));
        for k in 0..3 {
            e.tremor_tip_displacement_w_m[k] =
                self.band
                    .run_double_integral_with(&mut self.state.band[k], a_tip_w[k], self.double_integral);
        }
        e.tremor_tip_displacement_b_m = r.tr_mul(&e.tremor_tip_displacement_w_m);
        self.state.samples += 1;
    }
}

/// Rate above which the drift-bounded estimator drops the centripetal compensation of eq. (2)
/// for the printed integrand, rad/s. The compensated rate's error grows open loop at
/// `analysis::compensated_error_growth_rate`, 8.2 |Omega| /s about X_B and 2.2 |Omega| /s
/// about Z_B (paper geometry); the loop's proportional gain (13.3 /s at 1.5 Hz) outruns that
/// up to about 1.6 rad/s, so 1 rad/s (hand-held voluntary rates are a few tenths).
pub const COMPENSATION_LIMIT_RADPS: f64 = 1.0;

/// Eqs. (6)-(8) integrated exactly over the sample (review note 3): the rotation vector of a
/// rate varying linearly from `w0` to `w1`, to third order in T, including the two-sample
/// coning term `(T^2 / 12) w0 x w1` (`half_t` = T / 2, `t2_12` = T^2 / 12). The attitude step
/// of the navigation and of the drift bounding's loop attitude.
#[inline(always)]
fn rotation_vector<T: Lane>(w0: &Vector3<T>, w1: &Vector3<T>, half_t: T, t2_12: T) -> Vector3<T> {
    (w0 + w1) * half_t + w0.cross(w1) * t2_12
}

/// Largest |phi| that [`rotation_quaternion`] takes by series, rad.
const SERIES_MAX_ANGLE_RAD: f64 = 0.0625;

/// Eqs. (6)-(8) over one sample: the unit quaternion `[cos(|phi|/2), sin(|phi|/2) phi/|phi|]`
/// of the rotation vector `phi` (what `UnitQuaternion::from_scaled_axis` gives).
///
/// Below |phi| = 1/16 rad (every sample below 62 rad/s at T = 1 ms), `cos x` and
/// `sin x / x` of `x = |phi|/2` are their Taylor series to `x^8`, whose truncation error
/// (below 3e-22) is far under an ulp: no square root, sine, cosine or exponential per sample.
/// Above it, sine and cosine. Each lane makes the same choice an `f64` run makes.
#[inline(always)]
fn rotation_quaternion<T: Lane>(phi: &Vector3<T>) -> UnitQuaternion<T> {
    let c = |v: f64| T::splat(v);
    let th2 = phi.norm_squared();
    let x2 = th2 * c(0.25);
    // cos x = 1 - x^2/2! + x^4/4! - x^6/6! + x^8/8!, Horner in x^2.
    let cos_series =
        c(1.0) - x2 * (c(1.0 / 2.0) - x2 * (c(1.0 / 24.0) - x2 * (c(1.0 / 720.0) - x2 * c(1.0 / 40320.0))));
    // sin x / (2 x) = (1 - x^2/3! + x^4/5! - x^6/7! + x^8/9!) / 2.
    let half_sinc_series = c(0.5)
        * (c(1.0) - x2 * (c(1.0 / 6.0) - x2 * (c(1.0 / 120.0) - x2 * (c(1.0 / 5040.0) - x2 * c(1.0 / 362_880.0)))));
    let small = th2.simd_lt(c(SERIES_MAX_ANGLE_RAD * SERIES_MAX_ANGLE_RAD));
    let (w, k) = if small.all() {
        (cos_series, half_sinc_series)
    } else {
        let th = th2.simd_sqrt();
        let (s, co) = (th * c(0.5)).simd_sin_cos();
        // Where `small` holds the quotient is discarded (it is 0/0 at phi = 0).
        (cos_series.select(small, co), half_sinc_series.select(small, s / th))
    };
    UnitQuaternion::new_unchecked(Quaternion::from_parts(w, phi * k))
}

/// Differential accelerations of eqs. (2a-c): `[a3x - a1x, a3y - a2y, a2z - a1z]`, m/s^2.
#[inline]
pub fn differential_accelerations<T: Lane>(r: &SVector<T, 6>) -> Vector3<T> {
    let ch = |c: Channel| r[c.index()];
    Vector3::new(
        ch(Channel::A3x) - ch(Channel::A1x),
        ch(Channel::A3y) - ch(Channel::A2y),
        ch(Channel::A2z) - ch(Channel::A1z),
    )
}

/// Reading index of the two channels of each axis pair ([`AXIS_PAIRS`] order).
const PAIR_CHANNELS: [[usize; 2]; 3] = {
    let mut out = [[0; 2]; 3];
    let mut d = 0;
    while d < 3 {
        let (i, j) = AXIS_PAIRS[d];
        out[d] = [channel_index(i, d), channel_index(j, d)];
        d += 1;
    }
    out
};

const fn channel_index(sensor: usize, axis: usize) -> usize {
    let mut k = 0;
    while k < 6 {
        let c = Channel::ALL[k];
        if c.sensor() == sensor && c.axis() == axis {
            return k;
        }
        k += 1;
    }
    panic!("an axis pair names a sensor that does not see that axis")
}

/// Plain-data state of an [`AllAccelerometerEstimator`]: copy, compare, serialise, restore.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EstimatorState {
    /// Shared back half.
    pub navigator: NavigatorState,
    /// The integral of eq. (3) (`U_D`; with [`OmegaVariant::CentripetalCompensated`] the
    /// integral of the differential tangential acceleration), m/s.
    pub differential_velocity_mps: Vector3<f64>,
    /// The integrand of eq. (3) at the previous sample, m/s^2.
    pub previous_integrand_mps2: Vector3<f64>,
    /// State of the drift bounding (`None` for the open-loop design).
    #[serde(default)]
    pub drift: Option<DriftState>,
}

/// The geometry the 6A step reads, in the lane type: `P_D^-1` (eq. 4), the sensor positions
/// (eq. 1b) and the pair baselines `P_ij` (eq. 2).
#[derive(Clone, Copy, Debug, PartialEq)]
struct StepGeometry<T: Lane> {
    p_d: Matrix3<T>,
    p_d_inv: Matrix3<T>,
    /// Per body axis `d`, the fusion-weighted position `m_d = w_d0 p_i + w_d1 p_j` of its two
    /// sensors (eq. 14's weights), m.
    fused_positions: [Vector3<T>; 3],
    pairs: [Vector3<T>; 3],
}

/// `(a x (b x p))_d` for `a = b`: `(w x (w x p))_d = w_d (w . p) - p_d |w|^2` (the vector
/// triple product), given `|w|^2`.
#[inline(always)]
fn centripetal_component<T: Lane>(w: &Vector3<T>, w2: T, p: &Vector3<T>, d: usize) -> T {
    w[d] * w.dot(p) - p[d] * w2
}

/// `(a x p)_d`.
#[inline(always)]
fn cross_component<T: Lane>(a: &Vector3<T>, p: &Vector3<T>, d: usize) -> T {
    let (e, f) = ((d + 1) % 3, (d + 2) % 3);
    a[e] * p[f] - a[f] * p[e]
}

/// The paper's all-accelerometer (6A) estimator, eqs. (2)-(16).
///
/// `AllAccelerometerEstimator` (lane type `f64`) runs one estimate;
/// `AllAccelerometerEstimator<F64x4>` runs four independent ones in lock-step, lane by lane
/// bit-identical to `f64` ([`crate::lanes`]), which is how the Monte Carlo of the
/// verification runs its trials.
#[derive(Clone, Debug)]
pub struct AllAccelerometerEstimator<T: Lane = f64> {
    config: EstimatorConfig,
    /// Fusion weight of the first and second sensor of each axis pair (eq. 14).
    weights: [[f64; 2]; 3],
    geo: StepGeometry<T>,
    nav: Navigator<T>,
    u_d: Vector3<T>,
    prev_integrand: Vector3<T>,
    drift: Option<DriftRun<T>>,
}

/// The drift bounding of a running estimator: gains from the configuration and the state.
#[derive(Clone, Copy, Debug)]
struct DriftRun<T: Lane> {
    /// Loop gains per body axis: `Kp` and `Ki T` (the integral gain per sample).
    kp: Vector3<f64>,
    ki_t: Vector3<f64>,
    /// `T / 2` and `T^2 / 12` of the attitude step.
    half_t: f64,
    t2_12: f64,
    /// `1 / T`.
    inv_t: f64,
    /// `T / tau_yaw`.
    yaw_leak: f64,
    /// `exp(-T / tau_out)`.
    lambda: f64,
    filter: [CorrectionFilter; 3],
    state: DriftState<T>,
}

impl<T: Lane> DriftRun<T> {
    fn new(c: &DriftCorrection, config: &EstimatorConfig) -> Self {
        let t = config.sample_period_s;
        let q = crate::drift::rate_random_walk_intensity(&config.geometry, &config.channel_noise_variance_mps2_sq, t);
        let gains: [(f64, f64); 3] = std::array::from_fn(|k| c.gains(DriftCorrection::axis_scales(&q)[k]));
        DriftRun {
            kp: Vector3::from_fn(|k, _| gains[k].0),
            ki_t: Vector3::from_fn(|k, _| gains[k].1) * t,
            half_t: 0.5 * t,
            t2_12: t * t / 12.0,
            inv_t: 1.0 / t,
            yaw_leak: t / c.yaw_rate_time_constant_s,
            lambda: (-t / c.output_leak_time_constant_s).exp(),
            filter: std::array::from_fn(|k| CorrectionFilter::new(c, gains[k].0, gains[k].1, t)),
            state: DriftState::initial(&config.initial.attitude_wb),
        }
    }
}

impl<T: Lane> AllAccelerometerEstimator<T> {
    /// [`AllAccelerometerEstimator::new`] for any lane type: every lane starts from
    /// `config.initial`.
    pub fn new_lanes(config: EstimatorConfig) -> Result<Self, EstimatorError> {
        config.validate()?;
        let v = config.channel_noise_variance_mps2_sq;
        let weights: [[f64; 2]; 3] = std::array::from_fn(|d| {
            let (i, j) = AXIS_PAIRS[d];
            let vi = v[Channel::of(i, d).expect("pair sensor sees its axis").index()];
            let vj = v[Channel::of(j, d).expect("pair sensor sees its axis").index()];
            // Eq. (14): Sigma_Ajid = s_i^2 / (s_i^2 + s_j^2) weights sensor j.
            if vi + vj > 0.0 {
                [vj / (vi + vj), vi / (vi + vj)]
            } else {
                [0.5, 0.5]
            }
        });
        let g = &config.geometry;
        Ok(AllAccelerometerEstimator {
            config,
            weights,
            geo: StepGeometry {
                p_d: g.p_d().map(T::splat),
                p_d_inv: g.p_d_inv().map(T::splat),
                fused_positions: std::array::from_fn(|d| {
                    let (i, j) = AXIS_PAIRS[d];
                    let [wi, wj] = weights[d];
                    splat3(&(g.position(i) * wi + g.position(j) * wj))
                }),
                pairs: std::array::from_fn(|d| {
                    let (i, j) = AXIS_PAIRS[d];
                    splat3(&g.p_ij(i, j))
                }),
            },
            nav: Navigator::new(config.sample_period_s, g.tip(), &config.band_pass, &config.initial),
            u_d: splat3(&(g.p_d() * config.initial.angular_velocity_b_radps)),
            prev_integrand: Vector3::zeros(),
            drift: config.drift.as_ref().map(|d| DriftRun::new(d, &config)),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &EstimatorConfig {
        &self.config
    }

    /// Fusion weights of eq. (14): for body axis d, the weights of its two sensors
    /// ([`AXIS_PAIRS`] order).
    pub fn fusion_weights(&self) -> &[[f64; 2]; 3] {
        &self.weights
    }

    /// Back to the state before the first sample (the state `new` builds).
    pub fn reset(&mut self) {
        let c = &self.config;
        self.nav.restart(&c.initial);
        self.u_d = splat3(&(c.geometry.p_d() * c.initial.angular_velocity_b_radps));
        self.prev_integrand = Vector3::zeros();
        if let Some(d) = self.drift.as_mut() {
            d.state = DriftState::initial(&c.initial.attitude_wb);
        }
    }

    /// Add `c` (m/s) to the integral `U_D` of eq. (3): the screening's repair of a replaced
    /// reading. With the drift bounding `U_D` is the loop rate state, so this is the same.
    pub fn correct_differential_velocity(&mut self, c: &Vector3<T>) {
        self.u_d += c;
    }

    /// The latest estimate.
    pub fn estimate(&self) -> &Estimate<T> {
        &self.nav.state.estimate
    }

    /// Samples processed since construction or reset.
    pub fn samples(&self) -> u64 {
        self.nav.state.samples
    }

    /// Differential centripetal acceleration `(Omega x Omega x P_pair(d))_d` of eq. (2).
    #[inline]
    fn centripetal(&self, w: &Vector3<T>) -> Vector3<T> {
        let w2 = w.norm_squared();
        Vector3::from_fn(|d, _| centripetal_component(w, w2, &self.geo.pairs[d], d))
    }

    /// Process one sample of the six readings (eq. 18 order, m/s^2; per lane). Allocates
    /// nothing.
    ///
    /// Readings must be finite; the caller (sensor model or FMU) checks that.
    #[inline]
    pub fn step(&mut self, r: &SVector<T, 6>) -> &Estimate<T> {
        self.step_inline(r)
    }

    #[inline(always)]
    fn step_inline(&mut self, r: &SVector<T, 6>) -> &Estimate<T> {
        let half_t = T::splat(0.5) * T::splat(self.config.sample_period_s);
        let first = self.nav.state.samples == 0;
        let a_d = differential_accelerations(r);
        let omega_prev = if self.drift.is_some() {
            // The loop rate (the published rate is the output rate of `crate::drift`).
            self.geo.p_d_inv * self.u_d
        } else {
            self.nav.state.estimate.angular_velocity_b_radps
        };
        let p_d_inv = self.geo.p_d_inv;
        let (omega, integrand) = match self.config.omega_variant {
            OmegaVariant::Paper => {
                // Eq. (3), trapezoidal, then eq. (4).
                if !first {
                    self.u_d += (self.prev_integrand + a_d) * half_t;
                }
                (p_d_inv * self.u_d, a_d)
            }
            OmegaVariant::CentripetalCompensated => {
                if first {
                    (omega_prev, a_d - self.centripetal(&omega_prev))
                } else {
                    // Implicit trapezoid in Omega: start from the previous rate and iterate;
                    // the map contracts by about |Omega| T per iteration.
                    let mut w = omega_prev;
                    let mut g = a_d;
                    for _ in 0..3 {
                        g = a_d - self.centripetal(&w);
                        w = p_d_inv * (self.u_d + (self.prev_integrand + g) * half_t);
                    }
                    if self.drift.is_some() {
                        // Closed loop, the compensation is used where the loop holds it:
                        // beyond COMPENSATION_LIMIT_RADPS its error feedback outgrows the loop
                        // (and at the extreme rates of the FMU robustness tests, 1e5 rad/s, the
                        // iteration overflows); there the printed integrand of eq. (3) is used.
                        let lim = T::splat(COMPENSATION_LIMIT_RADPS * COMPENSATION_LIMIT_RADPS);
                        let ok = omega_prev.norm_squared().simd_lt(lim);
                        if !ok.all() {
                            let w_paper = p_d_inv * (self.u_d + (self.prev_integrand + a_d) * half_t);
                            g = g.zip_map(&a_d, |x, y| x.select(ok, y));
                            w = w.zip_map(&w_paper, |x, y| x.select(ok, y));
                        }
                    }
                    self.u_d += (self.prev_integrand + g) * half_t;
                    (w, g)
                }
            }
        };
        self.prev_integrand = integrand;
        // Eq. (2): P_D alpha is the differential tangential acceleration.
        let alpha = p_d_inv * integrand;
        // Acceleration-level form of eq. (14): each sensor's reading less its rotation-induced
        // acceleration (eq. 1b) estimates the specific force at the origin, axis by axis, and
        // the two estimates of each axis are weighted by their variances. Eq. (1b) is linear in
        // the position, so the weighted mean of the two corrections is the correction at the
        // weighted position `m_d` ([`StepGeometry::fused_positions`]): one evaluation per axis
        // instead of one per sensor, the same value up to rounding.
        // `f_ref` leaves out the angular-acceleration term (the tilt reference of the drift
        // bounding, below).
        let w2 = omega.norm_squared();
        let mut f_o = Vector3::zeros();
        let mut f_ref = Vector3::zeros();
        for d in 0..3 {
            let m = &self.geo.fused_positions[d];
            let mut acc = T::splat(0.0);
            for k in 0..2 {
                acc += T::splat(self.weights[d][k]) * r[PAIR_CHANNELS[d][k]];
            }
            f_ref[d] = acc - centripetal_component(&omega, w2, m, d);
            f_o[d] = f_ref[d] - cross_component(&alpha, m, d);
        }
        match self.drift.as_mut() {
            None => self.nav.advance(&Sample {
                omega_b: omega,
                alpha_b: alpha,
                specific_force_b: f_o,
            }),
            Some(d) => {
                // Tilt reference: the fused specific force without the angular-acceleration
                // term of eq. (1b). That term carries alpha's noise, which is the drive of the
                // rate error too; left in, the two add or cancel depending on the orientation
                // (tilt RMS at rest 0.29 deg Z_B up, 0.16 deg upside down). Without it the
                // reference is wrong by the true `alpha x p` of voluntary rotation instead.
                let (omega_out, gravity) = Self::bound(d, &mut self.u_d, &self.geo, omega, &f_ref, first);
                let published = d.state.loop_attitude_wb;
                self.nav.advance_bounded(
                    &Sample {
                        omega_b: omega_out,
                        alpha_b: alpha,
                        specific_force_b: f_o,
                    },
                    &published,
                    &gravity,
                    T::splat(d.lambda),
                );
            }
        }
        &self.nav.state.estimate
    }

    /// One sample of the drift bounding ([`crate::drift`]) after the rate `omega` of eq. (4)
    /// (from the loop-corrected `U_D`) and the fused specific force `f_o`: corrects `U_D`,
    /// advances the loop attitude, and returns the output rate and the output attitude.
    #[inline(always)]
    fn bound(
        d: &mut DriftRun<T>,
        u_d: &mut Vector3<T>,
        geo: &StepGeometry<T>,
        omega: Vector3<T>,
        f_o: &Vector3<T>,
        first: bool,
    ) -> (Vector3<T>, UnitQuaternion<T>) {
        let c = |v: f64| T::splat(v);
        let st = &mut d.state;
        if first {
            st.previous_loop_rate_b_radps = omega;
            return (omega, st.loop_attitude_wb);
        }
        // Predicted and measured direction of the specific force (+Z_W at rest) in {B}.
        // Third row of the rotation matrix of q_c.
        let q = &st.loop_attitude_wb;
        let (w, x, y, z) = (q.w, q.i, q.j, q.k);
        let two = c(2.0);
        let up = Vector3::new(
            two * (x * z - w * y),
            two * (y * z + w * x),
            c(1.0) - two * (x * x + y * y),
        );
        // Predicted to this sample: q_c is the previous sample's attitude, f_o this one's.
        // Compared with q_c itself the loop would see the rotation of one sample, |Omega| T,
        // as tilt error (9e-4 rad at 0.9 rad/s), which the integral turns into rate error
        // (6e-3 rad/s after 20 samples of a noise-free 0.9 rad/s spin, measured) and the
        // attitude then leads the truth by a sample. The prediction rotates `up` by the
        // uncorrected step `phi = (Omega_prev + Omega) T / 2` to first order, `up - phi x up`.
        // The second-order term, `phi x (phi x up) / 2`, changes the length of `up` (which
        // `e` does not see) and its direction by `|phi|^2 / 4` at most, where `phi` has a
        // vertical part: 6e-8 rad at 0.5 rad/s, on which the loop settles; the tilt noise is
        // 2e-3 rad.
        let phi = (st.previous_loop_rate_b_radps + omega) * c(d.half_t);
        let up = up - phi.cross(&up);
        // Back to unit length (it is sqrt(1 + |phi x up|^2)), for the loop error and the yaw
        // leak: at any rate both stay bounded, also at the 1e5 rad/s of the FMU robustness
        // tests, where |phi| = 100 rad and the first-order prediction means nothing.
        let up = up * (c(1.0) / up.norm_squared().simd_sqrt());
        let f2 = f_o.norm_squared();
        // No reference in free fall (|f| below 1 % of g): no correction.
        let usable = f2.simd_gt(c(1e-4 * G0 * G0));
        let inv = (c(1.0) / f2.simd_sqrt()).select(usable, c(0.0));
        let e = (f_o * inv).cross(&up);
        // Integral correction and yaw-rate leak on the rate state U_D = P_D Omega_c.
        let ki_t: Vector3<T> = splat3(&d.ki_t);
        let delta = e.component_mul(&ki_t) - up * (omega.dot(&up) * c(d.yaw_leak));
        *u_d += geo.p_d * delta;
        let omega_c = omega + delta;
        let rate = omega_c + e.component_mul(&splat3(&d.kp));
        let prev = st.previous_loop_rate_b_radps;
        let phi = rotation_vector(&prev, &rate, c(d.half_t), c(d.t2_12));
        let q = (st.loop_attitude_wb * rotation_quaternion(&phi)).into_inner();
        // One Newton step back to unit norm (the drift per sample is a few ulps).
        let q = q * (c(1.5) - c(0.5) * q.norm_squared());
        st.loop_attitude_wb = UnitQuaternion::new_unchecked(q);
        st.previous_loop_rate_b_radps = rate;
        let eps = Vector3::from_fn(|k, _| d.filter[k].run(&mut st.filter[k], e[k]));
        let omega_out = rate + (eps - st.previous_correction_rad) * c(d.inv_t);
        st.previous_correction_rad = eps;
        (omega_out, st.loop_attitude_wb * rotation_quaternion(&eps))
    }
}

impl<T: Lane> AllAccelerometerEstimator<T> {
    /// [`Self::step`] compiled for AVX when the CPU has it, otherwise `step` itself: for
    /// [`F64x4`], four lanes per instruction instead of two. The same bits: AVX changes the
    /// width of the IEEE operations, not their results, and no fused multiply-add is enabled.
    #[inline]
    pub fn step_simd(&mut self, r: &SVector<T, 6>) -> &Estimate<T> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU has AVX, the only feature `step_avx` is compiled for.
            return unsafe { self.step_avx(r) };
        }
        self.step_inline(r)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    fn step_avx(&mut self, r: &SVector<T, 6>) -> &Estimate<T> {
        self.step_inline(r)
    }
}

impl AllAccelerometerEstimator<f64> {
    /// Build from a validated configuration.
    pub fn new(config: EstimatorConfig) -> Result<Self, EstimatorError> {
        Self::new_lanes(config)
    }

    /// Snapshot of the whole state.
    pub fn state(&self) -> EstimatorState {
        EstimatorState {
            navigator: self.nav.state,
            differential_velocity_mps: self.u_d,
            previous_integrand_mps2: self.prev_integrand,
            drift: self.drift.map(|d| d.state),
        }
    }

    /// Restore a snapshot taken with [`Self::state`] of an estimator with the same config.
    pub fn set_state(&mut self, s: &EstimatorState) {
        self.nav.state = s.navigator;
        self.u_d = s.differential_velocity_mps;
        self.prev_integrand = s.previous_integrand_mps2;
        if let (Some(d), Some(ds)) = (self.drift.as_mut(), s.drift) {
            d.state = ds;
        }
    }
}

/// Configuration of the conventional 3G-3A baseline.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConventionalConfig {
    /// Sample period T, s.
    pub sample_period_s: f64,
    /// Position of the tri-axial accelerometer in {B} (the back suite), m.
    pub accelerometer_position_b_m: Vector3<f64>,
    /// l1 of eq. (15), m.
    pub tip_distance_m: f64,
    /// Corners of the tremor-band output.
    pub band_pass: BandPassConfig,
    /// State at the first sample.
    pub initial: InitialConditions,
}

impl ConventionalConfig {
    /// The first prototype of section I: gyros and a tri-axial accelerometer at the origin of
    /// {B}, T = 1 ms, default l1.
    pub fn paper_default() -> Self {
        ConventionalConfig {
            sample_period_s: crate::DEFAULT_SAMPLE_PERIOD_S,
            accelerometer_position_b_m: Vector3::zeros(),
            tip_distance_m: crate::geometry::DEFAULT_TIP_DISTANCE_M,
            band_pass: BandPassConfig::default(),
            initial: InitialConditions::default(),
        }
    }
}

/// The conventional baseline: three rate gyros along {B} and a tri-axial accelerometer.
#[derive(Clone, Debug)]
pub struct ConventionalEstimator {
    config: ConventionalConfig,
    nav: Navigator,
}

impl ConventionalEstimator {
    /// Build from a configuration; rejects non-finite or non-positive values.
    pub fn new(config: ConventionalConfig) -> Result<Self, EstimatorError> {
        let t = config.sample_period_s;
        if !(t.is_finite() && t > 0.0) {
            return Err(EstimatorError(format!(
                "sample period must be positive and finite, got {t} s"
            )));
        }
        if !(config.accelerometer_position_b_m.iter().all(|x| x.is_finite()) && config.tip_distance_m.is_finite()) {
            return Err(EstimatorError("accelerometer position and l1 must be finite".into()));
        }
        config.band_pass.validate(t).map_err(EstimatorError)?;
        let tip = Vector3::new(0.0, 0.0, config.tip_distance_m);
        Ok(ConventionalEstimator {
            config,
            nav: Navigator::new(t, tip, &config.band_pass, &config.initial),
        })
    }

    /// Back to the state before the first sample.
    pub fn reset(&mut self) {
        self.nav.restart(&self.config.initial);
    }

    /// The latest estimate.
    pub fn estimate(&self) -> &Estimate {
        &self.nav.state.estimate
    }

    /// One sample: gyro rates in {B} (rad/s) and the tri-axial specific force (m/s^2).
    ///
    /// The angular acceleration needed to carry the accelerometer reading to the origin is
    /// the backward difference of the gyro rates (zero on the first sample).
    pub fn step(&mut self, gyro_b_radps: &Vector3<f64>, accel_b_mps2: &Vector3<f64>) -> &Estimate {
        let first = self.nav.state.samples == 0;
        let omega_prev = self.nav.state.estimate.angular_velocity_b_radps;
        let alpha = if first {
            Vector3::zeros()
        } else {
            (gyro_b_radps - omega_prev) / self.config.sample_period_s
        };
        let p = self.config.accelerometer_position_b_m;
        let w = gyro_b_radps;
        let f_o = accel_b_mps2 - alpha.cross(&p) - w.cross(&w.cross(&p));
        self.nav.advance(&Sample {
            omega_b: *gyro_b_radps,
            alpha_b: alpha,
            specific_force_b: f_o,
        });
        &self.nav.state.estimate
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{BodyState, ideal_readings};
    use crate::lanes::F64x4;
    use nalgebra::SimdValue;
    use std::f64::consts::PI;

    /// Rotation about a fixed body axis by `phi(t) = amp sin(2 pi f t)` from `q0`, plus a
    /// translation `x(t) = trans sin(2 pi f_t t)` of the origin: every derivative analytic.
    struct Wobble {
        q0: UnitQuaternion<f64>,
        axis: Vector3<f64>,
        amp_rad: f64,
        f_hz: f64,
        trans_m: Vector3<f64>,
        ft_hz: f64,
    }

    impl Wobble {
        fn state(&self, t: f64) -> BodyState {
            let w = 2.0 * PI * self.f_hz;
            let (s, c) = (w * t).sin_cos();
            let phi = self.amp_rad * s;
            let wt = 2.0 * PI * self.ft_hz;
            let (st, ct) = (wt * t).sin_cos();
            BodyState {
                position_w_m: self.trans_m * st,
                velocity_w_mps: self.trans_m * (wt * ct),
                acceleration_w_mps2: -self.trans_m * (wt * wt * st),
                attitude_wb: self.q0 * UnitQuaternion::from_scaled_axis(self.axis * phi),
                angular_velocity_b_radps: self.axis * (self.amp_rad * w * c),
                angular_acceleration_b_radps2: -self.axis * (self.amp_rad * w * w * s),
            }
        }
    }

    struct Errors {
        omega: f64,
        attitude: f64,
        tip: f64,
        /// Of the tip relative to the origin, (tip - origin)_est - (tip - origin)_true: the
        /// lever arm and eq. (16), without what the origin shares with the tip (gravity
        /// leaking through the attitude error).
        tip_rel: f64,
        /// `tip_rel` with eq. (16) by the rectangle rule on the estimator's own tip velocity
        /// (previous sample, current sample): the mutant of issue 17.
        tip_rel_rect: [f64; 2],
    }

    fn run(w: &Wobble, variant: OmegaVariant, t_s: f64, duration_s: f64) -> Errors {
        let geo = Geometry::paper_default();
        let s0 = w.state(0.0);
        let mut cfg = EstimatorConfig::paper_default();
        cfg.sample_period_s = t_s;
        cfg.omega_variant = variant;
        cfg.initial = InitialConditions {
            attitude_wb: s0.attitude_wb,
            angular_velocity_b_radps: s0.angular_velocity_b_radps,
            velocity_w_mps: s0.velocity_w_mps,
        };
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        let tip0 = s0.point_position_w(&geo.tip());
        let n = (duration_s / t_s).round() as u64;
        let mut err = Errors {
            omega: 0.0,
            attitude: 0.0,
            tip: 0.0,
            tip_rel: 0.0,
            tip_rel_rect: [0.0; 2],
        };
        let mut rect = [Vector3::zeros(); 2];
        let mut prev_v: Option<Vector3<f64>> = None;
        for k in 0..=n {
            let st = w.state(k as f64 * t_s);
            let e = *est.step(&ideal_readings(&geo, &st));
            err.omega = err
                .omega
                .max((e.angular_velocity_b_radps - st.angular_velocity_b_radps).norm());
            err.attitude = err.attitude.max(e.attitude_wb.angle_to(&st.attitude_wb));
            let tip_true = st.point_position_w(&geo.tip()) - tip0;
            err.tip = err.tip.max((e.tip_displacement_w_m - tip_true).norm());
            let rel_true = tip_true - (st.position_w_m - s0.position_w_m);
            err.tip_rel = err
                .tip_rel
                .max((e.tip_displacement_w_m - e.origin_displacement_w_m - rel_true).norm());
            if let Some(pv) = prev_v {
                rect[0] += pv * t_s;
                rect[1] += e.tip_velocity_w_mps * t_s;
            }
            prev_v = Some(e.tip_velocity_w_mps);
            for (r, m) in rect.iter().zip(&mut err.tip_rel_rect) {
                *m = m.max((r - e.origin_displacement_w_m - rel_true).norm());
            }
        }
        err
    }

    fn tremor_like() -> Wobble {
        Wobble {
            q0: UnitQuaternion::from_euler_angles(0.3, -0.2, 0.5),
            axis: Vector3::new(1.0, 2.0, -0.5).normalize(),
            amp_rad: 1e-3,
            f_hz: 10.0,
            trans_m: Vector3::new(25e-6, -10e-6, 5e-6),
            ft_hz: 9.0,
        }
    }

    #[test]
    fn at_rest_in_any_orientation_estimates_zero_acceleration() {
        let geo = Geometry::paper_default();
        for (r, p, y) in [
            (0.0, 0.0, 0.0),
            (PI / 2.0, 0.0, 0.0),
            (0.4, -1.1, 2.0),
            (PI, 0.2, -0.7),
            (0.0, PI / 2.0, 0.0),
        ] {
            let q = UnitQuaternion::from_euler_angles(r, p, y);
            let mut cfg = EstimatorConfig::paper_default();
            cfg.initial.attitude_wb = q;
            let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
            let reading = ideal_readings(&geo, &BodyState::at_rest(q));
            for _ in 0..1000 {
                est.step(&reading);
            }
            let e = est.estimate();
            // Rounding only: G0 times a few ulps per operation.
            assert!(
                e.origin_acceleration_w_mps2.norm() < 1e-13,
                "{r} {p} {y}: {}",
                e.origin_acceleration_w_mps2
            );
            assert!(e.angular_velocity_b_radps.norm() < 1e-13);
            // The acceleration bound above, integrated twice over the 1 s run.
            assert!(e.tip_displacement_w_m.norm() < 0.5 * 1e-13 * 1.0_f64.powi(2));
            assert!(e.attitude_wb.angle_to(&q) < 1e-13);
        }
    }

    /// Leading-order errors (Euler-Maclaurin: the trapezoid over [0, t] errs by
    /// `-T^2 / 12 (f'(t) - f'(0))`) of [`tremor_like`] at step `t` over `d` seconds, in the order
    /// rate, attitude, tip, tip relative to the origin; `gyro_exact` for the conventional
    /// estimator (no rate stage).
    ///
    /// - rate: alpha = -A w^2 sin(w t) integrated: `T^2/12 |alpha'(t) - alpha'(0)| <= T^2/12 2 A w^3`;
    /// - attitude: that rate error, `T^2/12 A w^3 (1 - cos w t)`, integrated (mean part: it
    ///   drifts, `<= T^2/12 A w^3 (d + 1/w)`), plus the attitude trapezoid's own
    ///   `T^2/12 |alpha(t) - alpha(0)| <= T^2/12 A w^2`;
    /// - tip: gravity leaking through that attitude error, integrated twice
    ///   (`G0 T^2/12 A w^2 (w d^3/6 + d^2)`), the lever arm turned by it (`l1 x attitude`), the
    ///   origin's double trapezoid on the translation x sin(w_t t) (`T^2/12 (|x| w_t^3 d +
    ///   4 |x| w_t^2)`, the first term from the velocity's drift) and eq. (16) on the lever's
    ///   velocity (`T^2/12 2 l1 A w^2 (1 + A)`);
    ///   With exact gyros the attitude error is the trapezoid's alone, zero-mean, and its leak
    ///   integrated twice is `G0 T^2/12 A (w d + 1)`;
    /// - tip relative to the origin: the last two of the tip's terms (gravity and the
    ///   translation are shared with the origin and cancel).
    fn leading_errors(w: &Wobble, t: f64, d: f64, gyro_exact: bool) -> [f64; 4] {
        let (a, om, ot) = (w.amp_rad, 2.0 * PI * w.f_hz, 2.0 * PI * w.ft_hz);
        let (x, l1) = (w.trans_m.norm(), Geometry::paper_default().tip_distance_m());
        let c = t * t / 12.0;
        let rate = if gyro_exact { 0.0 } else { c * 2.0 * a * om.powi(3) };
        let drift = if gyro_exact {
            0.0
        } else {
            c * a * om.powi(3) * (d + 1.0 / om)
        };
        let attitude = drift + c * a * om * om;
        let leak = if gyro_exact {
            // Attitude error T^2/12 A w^2 sin(w t), zero mean: integrated twice, <= (d/w + 1/w^2).
            G0 * c * a * (om * d + 1.0)
        } else {
            G0 * c * a * om * om * (om * d.powi(3) / 6.0 + d * d)
        };
        let lever = l1 * attitude + c * 2.0 * l1 * a * om * om * (1.0 + a);
        let translation = c * (x * ot.powi(3) * d + 4.0 * x * ot * ot);
        [rate, attitude, leak + lever + translation, lever]
    }

    #[test]
    fn noise_free_tremor_is_inverted_within_trapezoid_error() {
        // Bounds: twice the leading-order errors of [`leading_errors`] (the factor 2 for the
        // higher-order terms and the cross terms they leave out; rounding is ~1e-15 m here).
        let w = tremor_like();
        let (t, d) = (1e-3, 1.0);
        let [tol_omega, tol_att, tol_tip, tol_rel] = leading_errors(&w, t, d, false).map(|e| 2.0 * e);
        // Only the compensated variant is a consistent integrator of the motion: the paper
        // variant takes the centripetal term for rate (review note 5), which even at this
        // 0.06 rad/s wobble gives 2.1e-3 rad/s of rate and 2.9e-4 m of tip error over 1 s, 26 x
        // and 3.5 x these bounds (a modelling error, not truncation; the old growth-factor
        // bound of 13 mm hid it).
        let e = run(&w, OmegaVariant::CentripetalCompensated, t, d);
        eprintln!(
            "omega {:.3e} (tol {tol_omega:.3e}) attitude {:.3e} (tol {tol_att:.3e}) tip {:.3e} (tol {tol_tip:.3e}) tip - origin {:.3e} (tol {tol_rel:.3e}; rectangle rule {:.3e} / {:.3e})",
            e.omega, e.attitude, e.tip, e.tip_rel, e.tip_rel_rect[0], e.tip_rel_rect[1]
        );
        assert!(e.omega < tol_omega, "omega error {} > {tol_omega}", e.omega);
        assert!(e.attitude < tol_att, "attitude error {} > {tol_att}", e.attitude);
        assert!(e.tip < tol_tip, "tip error {} > {tol_tip}", e.tip);
        assert!(e.tip_rel < tol_rel, "tip - origin error {} > {tol_rel}", e.tip_rel);
    }

    /// The mutant of issue 17, eq. (16) by the rectangle rule: its first-order error
    /// `T/2 |v_tip(t) - v_tip(0)|` (lever velocity l1 A w = 9.4 mm/s) exceeds the tip-relative
    /// bound of the trapezoid.
    #[test]
    fn rectangle_rule_tip_exceeds_the_trapezoid_bound() {
        let w = tremor_like();
        let tol_rel = 2.0 * leading_errors(&w, 1e-3, 1.0, false)[3];
        let e = run(&w, OmegaVariant::CentripetalCompensated, 1e-3, 1.0);
        assert!(e.tip_rel < tol_rel);
        for r in e.tip_rel_rect {
            assert!(r > tol_rel, "rectangle rule {r} within {tol_rel}");
        }
    }

    #[test]
    fn errors_converge_at_second_order_in_t() {
        let w = tremor_like();
        let coarse = run(&w, OmegaVariant::CentripetalCompensated, 2e-3, 0.5);
        let fine = run(&w, OmegaVariant::CentripetalCompensated, 1e-3, 0.5);
        for (name, c, f) in [
            ("omega", coarse.omega, fine.omega),
            ("attitude", coarse.attitude, fine.attitude),
            ("tip", coarse.tip, fine.tip),
        ] {
            let ratio = c / f;
            assert!(
                (3.0..5.0).contains(&ratio),
                "{name}: halving T divided the error by {ratio}, not ~4"
            );
        }
    }

    #[test]
    fn centripetal_compensation_is_closer_on_fast_rotation() {
        let w = Wobble {
            q0: UnitQuaternion::identity(),
            axis: Vector3::new(0.6, 0.3, 0.74).normalize(),
            amp_rad: 0.5,
            f_hz: 2.0,
            trans_m: Vector3::zeros(),
            ft_hz: 1.0,
        };
        let paper = run(&w, OmegaVariant::Paper, 1e-3, 1.0);
        let comp = run(&w, OmegaVariant::CentripetalCompensated, 1e-3, 1.0);
        assert!(
            comp.omega * 100.0 < paper.omega,
            "compensated {} vs paper {}",
            comp.omega,
            paper.omega
        );
        assert!(
            comp.tip * 100.0 < paper.tip,
            "compensated {} vs paper {}",
            comp.tip,
            paper.tip
        );
    }

    #[test]
    fn drift_bounded_at_rest_in_any_orientation_estimates_zero_acceleration() {
        let geo = Geometry::paper_default();
        for (r, p, y) in [(0.0, 0.0, 0.0), (PI / 2.0, 0.0, 0.0), (0.4, -1.1, 2.0), (PI, 0.2, -0.7)] {
            let q = UnitQuaternion::from_euler_angles(r, p, y);
            let mut cfg = EstimatorConfig::drift_bounded_default();
            cfg.initial.attitude_wb = q;
            let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
            let reading = ideal_readings(&geo, &BodyState::at_rest(q));
            for _ in 0..2000 {
                est.step(&reading);
            }
            let e = est.estimate();
            assert!(
                e.origin_acceleration_w_mps2.norm() < 1e-12,
                "{}",
                e.origin_acceleration_w_mps2
            );
            assert!(e.angular_velocity_b_radps.norm() < 1e-12);
            assert!(e.attitude_wb.angle_to(&q) < 1e-12);
            assert!(e.tremor_tip_displacement_w_m.norm() < 1e-15);
        }
    }

    /// A start 3 deg off in tilt is pulled in by the loop: the published attitude within
    /// 0.01 deg of the truth after 5 s (the loop's time constant is 1 / (zeta w_n) = 0.15 s).
    #[test]
    fn drift_bounded_loop_corrects_an_initial_tilt_error() {
        let geo = Geometry::paper_default();
        let truth = UnitQuaternion::from_euler_angles(0.2, -0.1, 0.3);
        let mut cfg = EstimatorConfig::drift_bounded_default();
        cfg.initial.attitude_wb = truth * UnitQuaternion::from_euler_angles(3f64.to_radians(), 0.0, 0.0);
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        let reading = ideal_readings(&geo, &BodyState::at_rest(truth));
        for _ in 0..5000 {
            est.step(&reading);
        }
        let up = |q: &UnitQuaternion<f64>| q.inverse_transform_vector(&Vector3::z());
        let err = up(&est.estimate().attitude_wb).angle(&up(&truth)).to_degrees();
        assert!(err < 0.01, "tilt error after 5 s: {err} deg");
    }

    /// Noise-free tremor without voluntary motion: the drift-bounded tremor output (both
    /// frames) against the true tip displacement through the same band-pass, below 0.1 um.
    #[test]
    fn drift_bounded_tremor_output_matches_band_passed_truth() {
        use crate::kinematics::{Trajectory, Tremor};
        let tremor = Tremor::paper_default().without_voluntary();
        let geo = Geometry::paper_default();
        let s0 = tremor.state(0.0);
        let mut cfg = EstimatorConfig::drift_bounded_default();
        cfg.initial.attitude_wb = s0.attitude_wb;
        cfg.initial.angular_velocity_b_radps = s0.angular_velocity_b_radps;
        cfg.initial.velocity_w_mps = s0.velocity_w_mps;
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        let bp = BandPass::new(&cfg.band_pass, cfg.sample_period_s);
        let mut bs = [BandPassState::default(); 3];
        let tip0 = s0.point_position_w(&geo.tip());
        let (mut sq_w, mut sq_b, mut n) = (Vector3::<f64>::zeros(), Vector3::<f64>::zeros(), 0.0);
        for k in 0..10_000 {
            let t = k as f64 * 1e-3;
            let st = tremor.state(t);
            let e = *est.step(&ideal_readings(&geo, &st));
            let d = st.point_position_w(&geo.tip()) - tip0;
            let truth = Vector3::from_fn(|i, _| bp.run(&mut bs[i], d[i]));
            if t > 5.0 {
                sq_w += (e.tremor_tip_displacement_w_m - truth).map(|x| x * x);
                let truth_b = st.attitude_wb.inverse_transform_vector(&truth);
                sq_b += (e.tremor_tip_displacement_b_m - truth_b).map(|x| x * x);
                n += 1.0;
            }
        }
        let (rms_w, rms_b) = ((sq_w / n).map(f64::sqrt), (sq_b / n).map(f64::sqrt));
        assert!(
            rms_w.max() < 0.1e-6 && rms_b.max() < 0.1e-6,
            "RMS error W {rms_w:e} m, B {rms_b:e} m"
        );
    }

    /// The drift-bounded back half (`Navigator::advance_bounded`) on the tremor trajectory:
    /// the angular displacement, origin velocity and origin displacement are the leaky
    /// trapezoids of the published rate, origin acceleration and origin velocity,
    /// `x_k = lambda x_(k-1) + (y_(k-1) + y_k) T / 2` from the second sample on (zero, or the
    /// initial velocity, at the first). The tip (eqs. 15-16 in {W}, with the output attitude
    /// `R`, which differs from the published one by the small correction eps): `v_tip - v_o =
    /// R (Omega x l)` and `p_tip - p_o + R_0 l = R l` have the norms `|Omega x l|` and `|l|`
    /// and point along the published attitude's `Omega x l` and `l`.
    #[test]
    fn drift_bounded_outputs_follow_their_leaky_integrals() {
        let w = tremor_like();
        let geo = Geometry::paper_default();
        let cfg = crate::analysis::known_state(&EstimatorConfig::drift_bounded_default(), &w.state(0.0));
        let (t, tau) = (cfg.sample_period_s, cfg.drift.unwrap().output_leak_time_constant_s);
        let lambda = (-t / tau).exp();
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        let close = |a: &Vector3<f64>, b: &Vector3<f64>, what: &str, k: usize| {
            let scale = a.norm().max(b.norm()).max(1e-300);
            assert!(
                (a - b).norm() <= 1e-12 * scale,
                "sample {k}, {what}: {a:?} against {b:?}"
            );
        };
        let mut prev: Option<Estimate> = None;
        for k in 0..2000 {
            let e = *est.step(&ideal_readings(&geo, &w.state(k as f64 * t)));
            let leak = |x: Vector3<f64>, y0: Vector3<f64>, y1: Vector3<f64>| x * lambda + (y0 + y1) * (0.5 * t);
            let (tip, lever0) = (geo.tip(), cfg.initial.attitude_wb * geo.tip());
            let lever = e.tip_displacement_w_m - e.origin_displacement_w_m + lever0;
            assert!(
                (lever.norm() - tip.norm()).abs() <= 1e-12 * tip.norm(),
                "sample {k}: |R l| {}",
                lever.norm()
            );
            assert!(
                lever.dot(&(e.attitude_wb * tip)) > 0.99 * tip.norm_squared(),
                "sample {k}: lever {lever:?}"
            );
            let turn = e.angular_velocity_b_radps.cross(&tip);
            let dv = e.tip_velocity_w_mps - e.origin_velocity_w_mps;
            assert!(
                (dv.norm() - turn.norm()).abs() <= 1e-12 * turn.norm().max(1e-300),
                "sample {k}: |v_tip - v_o| {}",
                dv.norm()
            );
            if turn.norm() > 1e-6 {
                assert!(
                    dv.dot(&(e.attitude_wb * turn)) > 0.99 * turn.norm_squared(),
                    "sample {k}: v_tip - v_o {dv:?}"
                );
            }
            match &prev {
                None => {
                    assert_eq!(e.angular_displacement_b_rad, Vector3::zeros());
                    assert_eq!(e.origin_velocity_w_mps, cfg.initial.velocity_w_mps);
                    assert_eq!(e.origin_displacement_w_m, Vector3::zeros());
                }
                Some(p) => {
                    let theta = leak(
                        p.angular_displacement_b_rad,
                        p.angular_velocity_b_radps,
                        e.angular_velocity_b_radps,
                    );
                    close(&e.angular_displacement_b_rad, &theta, "angular displacement", k);
                    let v = leak(
                        p.origin_velocity_w_mps,
                        p.origin_acceleration_w_mps2,
                        e.origin_acceleration_w_mps2,
                    );
                    close(&e.origin_velocity_w_mps, &v, "origin velocity", k);
                    let x = leak(
                        p.origin_displacement_w_m,
                        p.origin_velocity_w_mps,
                        e.origin_velocity_w_mps,
                    );
                    close(&e.origin_displacement_w_m, &x, "origin displacement", k);
                }
            }
            prev = Some(e);
        }
    }

    #[test]
    fn drift_bounded_state_round_trip_is_bit_exact() {
        let w = tremor_like();
        let geo = Geometry::paper_default();
        let cfg = EstimatorConfig::drift_bounded_default();
        let mut a = AllAccelerometerEstimator::new(cfg).unwrap();
        for k in 0..500 {
            a.step(&ideal_readings(&geo, &w.state(k as f64 * 1e-3)));
        }
        let snap: EstimatorState = serde_json::from_value(serde_json::to_value(a.state()).unwrap()).unwrap();
        let mut b = AllAccelerometerEstimator::new(cfg).unwrap();
        b.set_state(&snap);
        for k in 500..1000 {
            let r = ideal_readings(&geo, &w.state(k as f64 * 1e-3));
            assert_eq!(a.step(&r), b.step(&r));
        }
    }

    #[test]
    fn rotation_quaternion_is_the_exponential_map() {
        // Both sides of the series limit, down to zero.
        for k in 0..=120 {
            let th = if k == 0 {
                0.0
            } else {
                10f64.powf(-9.0 + 9.0 * k as f64 / 120.0)
            };
            let axis = Vector3::new(0.3, -0.5, 0.81).normalize();
            let phi = axis * th;
            let got = rotation_quaternion(&phi);
            let want = UnitQuaternion::from_scaled_axis(phi);
            let d = (got.coords - want.coords).amax();
            assert!(d <= 4.0 * f64::EPSILON, "|phi| = {th}: differs by {d:e}");
            assert!(
                (got.coords.norm() - 1.0).abs() <= 4.0 * f64::EPSILON,
                "|phi| = {th}: not unit"
            );
        }
        // Lanes on either side of the limit in one call: each lane is the f64 result.
        let th = [0.0, 1e-3, SERIES_MAX_ANGLE_RAD * 1.01, 2.5];
        let phi: Vector3<F64x4> = Vector3::new(0.6, 0.0, -0.8).map(|a| simba::simd::AutoSimd(th.map(|t| a * t)));
        let q = rotation_quaternion(&phi);
        for (l, t) in th.iter().enumerate() {
            let one = rotation_quaternion(&(Vector3::new(0.6, 0.0, -0.8) * *t));
            assert_eq!(
                q.coords.map(|x| x.extract(l).to_bits()),
                one.coords.map(f64::to_bits),
                "lane {l}"
            );
        }
    }

    #[test]
    fn state_round_trip_is_bit_exact() {
        let w = tremor_like();
        let geo = Geometry::paper_default();
        let mut a = AllAccelerometerEstimator::new(EstimatorConfig::paper_default()).unwrap();
        for k in 0..500 {
            a.step(&ideal_readings(&geo, &w.state(k as f64 * 1e-3)));
        }
        let snap = a.state();
        let mut b = AllAccelerometerEstimator::new(EstimatorConfig::paper_default()).unwrap();
        b.set_state(&snap);
        for k in 500..1000 {
            let r = ideal_readings(&geo, &w.state(k as f64 * 1e-3));
            assert_eq!(a.step(&r), b.step(&r));
        }
        a.reset();
        assert_eq!(a.samples(), 0);
    }

    #[test]
    fn equal_variances_give_equal_weights_and_unequal_favour_the_quiet_sensor() {
        let a = AllAccelerometerEstimator::new(EstimatorConfig::paper_default()).unwrap();
        assert_eq!(a.fusion_weights(), &[[0.5, 0.5]; 3]);
        let mut cfg = EstimatorConfig::paper_default();
        cfg.channel_noise_variance_mps2_sq = [1.0, 1.0, 1.0, 1.0, 3.0, 3.0];
        let a = AllAccelerometerEstimator::new(cfg).unwrap();
        // Axis x: sensors 1 (var 1) and 3 (var 3) -> weights 3/4 and 1/4.
        assert_eq!(a.fusion_weights()[0], [0.75, 0.25]);
        // A noise-free channel takes the whole weight; two of them share it.
        // Channels a1x a1z a2y a2z a3x a3y: x pairs a1x with a3x, y a2y with a3y, z a1z with a2z.
        cfg.channel_noise_variance_mps2_sq = [2.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        let a = AllAccelerometerEstimator::new(cfg).unwrap();
        assert_eq!(a.fusion_weights(), &[[0.0, 1.0], [0.5, 0.5], [0.0, 1.0]]);
    }

    /// Eq. (14) with unequal weights on ideal readings of a rotating body: each axis's two
    /// sensors read different accelerations, and the fused specific force at the origin is the
    /// true one for any weights (a reading paired with the wrong sensor's rotation term would
    /// not be). The compensated variant's first sample takes the known rate, so alpha is exact.
    #[test]
    fn unequal_fusion_weights_invert_ideal_readings_of_a_rotating_body() {
        let geo = Geometry::paper_default();
        let state = BodyState {
            position_w_m: Vector3::zeros(),
            velocity_w_mps: Vector3::zeros(),
            acceleration_w_mps2: Vector3::new(0.3, -0.2, 0.1),
            attitude_wb: UnitQuaternion::from_euler_angles(0.2, -0.4, 0.7),
            angular_velocity_b_radps: Vector3::new(0.5, -0.3, 0.8),
            angular_acceleration_b_radps2: Vector3::new(4.0, -6.0, 2.0),
        };
        let mut cfg = EstimatorConfig::paper_default();
        cfg.omega_variant = OmegaVariant::CentripetalCompensated;
        cfg.channel_noise_variance_mps2_sq = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mut est = AllAccelerometerEstimator::new(crate::analysis::known_state(&cfg, &state)).unwrap();
        assert_eq!(
            est.config().channel_noise_variance_mps2_sq,
            cfg.channel_noise_variance_mps2_sq
        );
        let f = est.step(&ideal_readings(&geo, &state)).origin_specific_force_b_mps2;
        let truth = state.specific_force_b(&Vector3::zeros());
        assert!((f - truth).norm() <= 1e-12 * truth.norm(), "{f:?} against {truth:?}");
        assert_eq!(est.samples(), 1);
        // The screening's repair adds to U_D of eq. (3), which the state carries.
        let before = est.state().differential_velocity_mps;
        let c = Vector3::new(1e-3, -2e-3, 3e-3);
        est.correct_differential_velocity(&c);
        assert_eq!(est.state().differential_velocity_mps, before + c);
    }

    #[test]
    fn invalid_config_is_rejected() {
        let mut cfg = EstimatorConfig::paper_default();
        cfg.sample_period_s = 0.0;
        assert!(
            AllAccelerometerEstimator::new(cfg)
                .unwrap_err()
                .0
                .contains("sample period")
        );
        // Each bound of each field on its own (NaN, infinite, negative).
        for bad in [f64::NAN, f64::INFINITY, -1e-12] {
            let mut cfg = EstimatorConfig::paper_default();
            cfg.channel_noise_variance_mps2_sq[3] = bad;
            let e = AllAccelerometerEstimator::new(cfg).unwrap_err();
            assert!(e.0.contains("a2z"), "{bad}: {e}");
        }
        let initial: [fn(&mut InitialConditions); 3] = [
            |i| i.attitude_wb = UnitQuaternion::new_unchecked(Quaternion::new(f64::NAN, 0.0, 0.0, 0.0)),
            |i| i.angular_velocity_b_radps.y = f64::INFINITY,
            |i| i.velocity_w_mps.z = f64::NAN,
        ];
        for (k, spoil) in initial.iter().enumerate() {
            let mut cfg = EstimatorConfig::drift_bounded_default();
            spoil(&mut cfg.initial);
            let e = AllAccelerometerEstimator::new(cfg).unwrap_err();
            assert!(e.0.contains("initial conditions"), "{k}: {e}");
        }
        // The message a caller (the FMU) shows.
        assert_eq!(
            EstimatorError("sample period must be positive".into()).to_string(),
            "estimator: sample period must be positive"
        );
    }

    /// The product default is the drift-bounded estimator on the centripetal-compensated rate
    /// (the README and the FMUs' default parameters say so).
    #[test]
    fn drift_bounded_default_uses_the_compensated_rate() {
        let c = EstimatorConfig::drift_bounded_default();
        assert_eq!(c.omega_variant, OmegaVariant::CentripetalCompensated);
        assert_eq!(c.drift, Some(DriftCorrection::default()));
        assert_eq!(
            EstimatorConfig {
                omega_variant: OmegaVariant::Paper,
                drift: None,
                ..c
            },
            EstimatorConfig::paper_default()
        );
    }

    /// One step of eqs. (5)-(8) from exact rates varying linearly from `w0` to `w1` over T:
    /// the attitude against the rotation integrated finely (RK4 of `q' = q (0, Omega) / 2`,
    /// 2000 substeps), the angular displacement against the exact integral `(w0 + w1) T / 2`.
    /// For a linear rate the second Magnus term is exactly the two-sample coning term
    /// `(T^2 / 12) w0 x w1` (3.3e-8 rad here); what the step leaves out is the third, of order
    /// `T^4 |w|^2 |alpha|` (8e-10 rad here, with its small numerical factor dropped; measured:
    /// 3.3e-13 rad). Without the coning term, with its sign flipped or its coefficient wrong,
    /// the step errs by the size of that term or more: 40 times the bound at least.
    #[test]
    fn one_attitude_step_is_third_order_with_the_coning_term() {
        let t = 1e-3;
        let (w0, w1) = (Vector3::new(2.0, 0.0, 0.0), Vector3::new(2.0, 0.2, 0.0));
        let q0 = UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0);
        let init = InitialConditions {
            attitude_wb: q0,
            angular_velocity_b_radps: w0,
            velocity_w_mps: Vector3::zeros(),
        };
        let mut nav = Navigator::<f64>::new(t, Geometry::paper_default().tip(), &BandPassConfig::default(), &init);
        let alpha = (w1 - w0) / t;
        for w in [w0, w1] {
            nav.advance(&Sample {
                omega_b: w,
                alpha_b: alpha,
                specific_force_b: Vector3::new(0.0, 0.0, crate::G0),
            });
        }
        let rate = |tau: f64| w0 + alpha * tau;
        let f = |tau: f64, q: &Quaternion<f64>| q * Quaternion::from_imag(rate(tau)) * 0.5;
        let (m, mut q) = (2000, *q0.quaternion());
        let h = t / m as f64;
        for k in 0..m {
            let tau = k as f64 * h;
            let k1 = f(tau, &q);
            let k2 = f(tau + h / 2.0, &(q + k1 * (h / 2.0)));
            let k3 = f(tau + h / 2.0, &(q + k2 * (h / 2.0)));
            let k4 = f(tau + h, &(q + k3 * h));
            q += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
        let exact = UnitQuaternion::from_quaternion(q);
        let e = &nav.state.estimate;
        let err = e.attitude_wb.angle_to(&exact);
        let coning = (w0.cross(&w1) * (t * t / 12.0)).norm();
        eprintln!("attitude step error {err:.3e} rad, coning term {coning:.3e} rad");
        let third = t.powi(4) * w0.norm_squared() * alpha.norm();
        assert!(
            err < third,
            "attitude step error {err:.3e} > {third:.3e} (coning term {coning:.3e})"
        );
        let theta = (w0 + w1) * (t / 2.0);
        assert!((e.angular_displacement_b_rad - theta).norm() <= 1e-15 * theta.norm());
    }

    #[test]
    fn conventional_estimator_inverts_ideal_gyros_and_accelerometer() {
        let w = tremor_like();
        let s0 = w.state(0.0);
        let mut cfg = ConventionalConfig::paper_default();
        cfg.initial = InitialConditions {
            attitude_wb: s0.attitude_wb,
            angular_velocity_b_radps: s0.angular_velocity_b_radps,
            velocity_w_mps: s0.velocity_w_mps,
        };
        let mut est = ConventionalEstimator::new(cfg).unwrap();
        let tip = Vector3::new(0.0, 0.0, cfg.tip_distance_m);
        let tip0 = s0.point_position_w(&tip);
        let mut err: f64 = 0.0;
        for k in 0..=1000 {
            let st = w.state(k as f64 * 1e-3);
            let e = est.step(&st.angular_velocity_b_radps, &st.specific_force_b(&Vector3::zeros()));
            err = err.max((e.tip_displacement_w_m - (st.point_position_w(&tip) - tip0)).norm());
        }
        // The gyros are exact, so only the attitude and tip integrations err: twice the
        // leading-order errors of the 6A test without the rate stage.
        let tol_tip = 2.0 * leading_errors(&w, 1e-3, 1.0, true)[2];
        eprintln!("conventional tip error {err:.3e} (tol {tol_tip:.3e})");
        assert!(err < tol_tip, "tip error {err} > {tol_tip}");
    }

    /// A constant body rate `omega_b` from `q0` at the origin, at rest otherwise: exact
    /// readings of a body spinning about a fixed axis.
    fn spin(q0: UnitQuaternion<f64>, omega_b: Vector3<f64>, t: f64) -> BodyState {
        BodyState {
            attitude_wb: q0 * UnitQuaternion::from_scaled_axis(omega_b * t),
            angular_velocity_b_radps: omega_b,
            ..BodyState::at_rest(q0)
        }
    }

    /// The drift-bounded configuration started on the true state of `s0`.
    fn drift_bounded_on(s0: &BodyState) -> EstimatorConfig {
        crate::analysis::known_state(&EstimatorConfig::drift_bounded_default(), s0)
    }

    /// Below [`COMPENSATION_LIMIT_RADPS`] the drift-bounded rate is the compensated one, exact
    /// on a noise-free spin; above it the printed integrand of eq. (3). A spin about X_B
    /// (horizontal at the start, and so throughout) at 0.9 and 1.2 rad/s: after two samples
    /// the estimator is cloned and the clone switched to the paper variant (same loop, same
    /// state), and both run on. Above the limit the two are the same computation, bit for
    /// bit; below it the clone takes the centripetal term for angular acceleration and
    /// departs, while the compensated rate stays on the truth within the loop's response to
    /// the prediction's residual across the vertical, `(|Omega| T)^3 / 3` (for a step `phi`
    /// across `up`, the first-order prediction leaves `phi^2 up / 2` along `up`, which the
    /// loop does not see, and `phi^3 / 3` across it), twice `Kp` times it.
    #[test]
    fn drift_bounded_rate_falls_back_to_the_printed_integrand_above_the_limit() {
        let geo = Geometry::paper_default();
        let q0 = UnitQuaternion::identity();
        for rate in [0.9, 1.2] {
            let w = Vector3::new(rate, 0.0, 0.0);
            let cfg = drift_bounded_on(&spin(q0, w, 0.0));
            let t = cfg.sample_period_s;
            let reading = |k: usize| ideal_readings(&geo, &spin(q0, w, k as f64 * t));
            let mut bounded = AllAccelerometerEstimator::new(cfg).unwrap();
            bounded.step(&reading(0));
            bounded.step(&reading(1));
            let mut printed = bounded.clone();
            printed.config.omega_variant = OmegaVariant::Paper;
            let (mut err, mut gap): (f64, f64) = (0.0, 0.0);
            let mut same = true;
            for k in 2..=22 {
                let (b, p) = (*bounded.step(&reading(k)), *printed.step(&reading(k)));
                same &= b == p;
                err = err.max((b.angular_velocity_b_radps - w).norm());
                gap = gap.max((b.angular_velocity_b_radps - p.angular_velocity_b_radps).norm());
            }
            let kp = bounded.drift.as_ref().unwrap().kp.max();
            let tol = 2.0 * kp * (rate * t).powi(3) / 3.0;
            eprintln!("{rate} rad/s: rate error {err:.3e} (tol {tol:.3e}), off the printed variant by {gap:.3e}");
            if rate < COMPENSATION_LIMIT_RADPS {
                assert!(err < tol, "{rate} rad/s: compensated rate error {err} > {tol}");
                assert!(gap > 1e-3, "{rate} rad/s: the printed variant within {gap} rad/s");
            } else {
                assert!(same, "{rate} rad/s: not the printed variant (off by {gap} rad/s)");
            }
        }
    }

    /// No correction from a specific force below 1 % of g (free fall: its direction is noise),
    /// the full correction from one above (the loop error is the direction's, whatever the
    /// magnitude): a start 3 deg off in tilt, the body at rest in attitude and accelerating
    /// down, so that the specific force is `s` along +Z_W.
    #[test]
    fn drift_bounded_loop_ignores_a_reference_below_one_percent_of_g() {
        let geo = Geometry::paper_default();
        let truth = UnitQuaternion::from_euler_angles(0.2, -0.1, 0.3);
        let start = truth * UnitQuaternion::from_euler_angles(3f64.to_radians(), 0.0, 0.0);
        let up = |q: &UnitQuaternion<f64>| q.inverse_transform_vector(&Vector3::z());
        for s in [0.05, 0.5] {
            let mut cfg = EstimatorConfig::drift_bounded_default();
            cfg.initial.attitude_wb = start;
            let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
            let st = BodyState {
                acceleration_w_mps2: Vector3::new(0.0, 0.0, s - G0),
                ..BodyState::at_rest(truth)
            };
            let reading = ideal_readings(&geo, &st);
            for _ in 0..2000 {
                est.step(&reading);
            }
            let q = est.estimate().attitude_wb;
            let (moved, err) = (q.angle_to(&start), up(&q).angle(&up(&truth)).to_degrees());
            eprintln!("|f| = {s} m/s^2: moved {moved:.3e} rad, tilt error {err:.4} deg");
            if s < 0.01 * G0 {
                assert!(moved < 1e-12, "|f| = {s}: attitude moved {moved} rad");
            } else {
                assert!(err < 0.1, "|f| = {s}: tilt error after 2 s {err} deg");
            }
        }
    }

    /// The loop attitude integrates the loop rate (trapezoid and coning term of eqs. 5-8): on
    /// a noise-free spin at 0.5 rad/s about X_B for 2 s (1 rad) the attitude stays on the
    /// truth; the loop error is zero there (exact rate, no angular acceleration, so the tilt
    /// reference is exact) but for the residual of the loop's prediction of the vertical
    /// across it, `(|Omega| T)^3 / 3` = 4.2e-11 rad, on which the loop settles: bound twice
    /// that. Without the prediction, 6.1e-4 rad (the loop takes `|Omega| T` for tilt error).
    #[test]
    fn drift_bounded_attitude_follows_a_noise_free_spin() {
        let geo = Geometry::paper_default();
        let q0 = UnitQuaternion::from_euler_angles(0.0, 0.0, 0.4);
        let w = Vector3::new(0.5, 0.0, 0.0);
        let cfg = drift_bounded_on(&spin(q0, w, 0.0));
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        let mut err: f64 = 0.0;
        for k in 0..=2000 {
            let st = spin(q0, w, k as f64 * cfg.sample_period_s);
            err = err.max(
                est.step(&ideal_readings(&geo, &st))
                    .attitude_wb
                    .angle_to(&st.attitude_wb),
            );
        }
        let tol = 2.0 * (w.norm() * cfg.sample_period_s).powi(3) / 3.0;
        eprintln!("attitude error on the spin {err:.3e} rad (tol {tol:.3e})");
        assert!(err < tol, "attitude error {err} rad > {tol}");
    }

    /// The yaw-rate leak: an error of the rate about the vertical decays by `T / tau_yaw` per
    /// sample, in the rate state and in the published rate of the same sample. At rest with
    /// Z_B up and an initial yaw-rate error of 0.01 rad/s, the published yaw rate of sample
    /// `n >= 1` is `0.01 (1 - T / tau_yaw)^n`. What else moves it is of second order: the
    /// centripetal terms of the estimated rate, `|Omega|^2 |p|` = 5e-6 m/s^2.
    #[test]
    fn drift_bounded_yaw_rate_leaks_in_the_published_rate() {
        let geo = Geometry::paper_default();
        let mut cfg = EstimatorConfig::drift_bounded_default();
        let w0 = 0.01;
        cfg.initial.angular_velocity_b_radps = Vector3::new(0.0, 0.0, w0);
        let leak = cfg.sample_period_s / cfg.drift.unwrap().yaw_rate_time_constant_s;
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        let reading = ideal_readings(&geo, &BodyState::at_rest(UnitQuaternion::identity()));
        let mut worst: f64 = 0.0;
        for n in 0..200 {
            let wz = est.step(&reading).angular_velocity_b_radps.z;
            let expected = w0 * (1.0 - leak).powi(n);
            worst = worst.max((wz / expected - 1.0).abs());
        }
        eprintln!("yaw leak {leak:.1e} per sample; published yaw rate off the model by {worst:.2e} (relative)");
        assert!(worst < 0.1 * leak, "yaw rate off its leak by {worst} (leak {leak})");
    }

    /// The drift-bounded back half on exact samples of a rotational tremor (0.01 rad at
    /// 10 Hz about X_B, tip 150 mm along Z_B): the tremor output is the band-passed double
    /// integral of the tip acceleration `a_o + R (alpha x l + Omega x (Omega x l))`, so it
    /// matches the band-passed true tip displacement; the centripetal part (20 Hz and DC,
    /// `|Omega|^2 l` up to 0.06 m/s^2) is about 1 um of it. T = 0.25 ms, so that the
    /// discretisation's share (4.4e-8 m RMS, measured; 7.0e-7 m at 1 ms) is well below it.
    #[test]
    fn drift_bounded_back_half_carries_the_tip_centripetal_term() {
        let w = Wobble {
            q0: UnitQuaternion::from_euler_angles(0.3, -0.2, 0.5),
            axis: Vector3::x(),
            amp_rad: 1e-2,
            f_hz: 10.0,
            trans_m: Vector3::zeros(),
            ft_hz: 9.0,
        };
        let geo = Geometry::paper_default();
        let s0 = w.state(0.0);
        let mut cfg = drift_bounded_on(&s0);
        cfg.sample_period_s = 2.5e-4;
        let t = cfg.sample_period_s;
        let mut nav = Navigator::<f64>::new(t, geo.tip(), &cfg.band_pass, &cfg.initial);
        let lambda = (-t / cfg.drift.unwrap().output_leak_time_constant_s).exp();
        let bp = BandPass::new(&cfg.band_pass, t);
        let mut bs = [BandPassState::default(); 3];
        let tip0 = s0.point_position_w(&geo.tip());
        let (mut sq, mut sq_truth, mut n) = (0.0, 0.0, 0.0);
        for k in 0..20_000 {
            let st = w.state(k as f64 * t);
            nav.advance_bounded(
                &Sample {
                    omega_b: st.angular_velocity_b_radps,
                    alpha_b: st.angular_acceleration_b_radps2,
                    specific_force_b: st.specific_force_b(&Vector3::zeros()),
                },
                &st.attitude_wb,
                &st.attitude_wb,
                lambda,
            );
            let d = st.point_position_w(&geo.tip()) - tip0;
            let truth = Vector3::from_fn(|i, _| bp.run(&mut bs[i], d[i]));
            if k >= 8000 {
                sq += (nav.state.estimate.tremor_tip_displacement_w_m - truth).norm_squared();
                sq_truth += truth.norm_squared();
                n += 1.0;
            }
        }
        let (rms, rms_truth) = ((sq / n).sqrt(), (sq_truth / n).sqrt());
        eprintln!("back half tremor output RMS error {rms:.3e} m of {rms_truth:.3e} m");
        // The two sides differ by the trapezoid double integral's relative error, (w T)^2 / 6
        // at w (two integrations of (w T)^2 / 12 each; the band-passes are the same filter).
        let om = 2.0 * PI * w.f_hz;
        let tol = 2.0 * (om * t).powi(2) / 6.0 * rms_truth;
        assert!(
            rms < tol,
            "tremor output RMS error {rms} m > {tol} m (truth {rms_truth} m)"
        );
    }

    /// The 3G-3A estimator with its accelerometer off the origin, at (10, -20, 30) mm: the
    /// reading carries `alpha x p + Omega x (Omega x p)` (the gyro rates exact, alpha their
    /// backward difference). Its bound adds to the 6A-derived one the backward difference's
    /// error `(T/2) |d alpha/dt| |p|`, `(T/2) A w^3 |p|` = 4.6e-3 m/s^2, a cosine at w, twice
    /// integrated: at most `2 (T/2) A w |p|` (2.3 um), doubled like the rest. The lever term
    /// alone is `A w^2 |p|` = 0.15 m/s^2 (about 75 um twice integrated), its centripetal part
    /// `(A w)^2 |p|` = 1.5e-4 m/s^2 (35 um over 1 s). Reset gives the first run back, bit for
    /// bit.
    #[test]
    fn conventional_estimator_carries_the_accelerometer_lever_arm() {
        let w = tremor_like();
        let s0 = w.state(0.0);
        let mut cfg = ConventionalConfig::paper_default();
        cfg.accelerometer_position_b_m = Vector3::new(10e-3, -20e-3, 30e-3);
        cfg.initial = InitialConditions {
            attitude_wb: s0.attitude_wb,
            angular_velocity_b_radps: s0.angular_velocity_b_radps,
            velocity_w_mps: s0.velocity_w_mps,
        };
        let p = cfg.accelerometer_position_b_m;
        let mut est = ConventionalEstimator::new(cfg).unwrap();
        let tip = Vector3::new(0.0, 0.0, cfg.tip_distance_m);
        let tip0 = s0.point_position_w(&tip);
        let run = |est: &mut ConventionalEstimator| {
            let mut err: f64 = 0.0;
            let mut out = Vec::new();
            for k in 0..=1000 {
                let st = w.state(k as f64 * 1e-3);
                let e = *est.step(&st.angular_velocity_b_radps, &st.specific_force_b(&p));
                err = err.max((e.tip_displacement_w_m - (st.point_position_w(&tip) - tip0)).norm());
                out.push(e);
            }
            (err, out)
        };
        let (err, first) = run(&mut est);
        let om = 2.0 * PI * w.f_hz;
        let backward = 2.0 * (1e-3 / 2.0) * w.amp_rad * om * p.norm();
        let tol_tip = 2.0 * (leading_errors(&w, 1e-3, 1.0, true)[2] + backward);
        eprintln!("conventional tip error, accelerometer off the origin {err:.3e} (tol {tol_tip:.3e})");
        assert!(err < tol_tip, "tip error {err} > {tol_tip}");
        est.reset();
        assert_eq!(est.estimate().tip_displacement_w_m, Vector3::zeros());
        let (_, again) = run(&mut est);
        assert!(again == first, "a run after reset differs from the first");
    }

    /// Far outside any hand motion, the FMU robustness tests' 1e5 rad/s about three axes: the
    /// drift-bounded estimate stays finite (the loop's predicted vertical is renormalised; at
    /// |phi| = 100 rad its first-order length is 100, and the yaw leak then overflowed).
    #[test]
    fn drift_bounded_estimate_stays_finite_at_extreme_rates() {
        let geo = Geometry::paper_default();
        let w = Vector3::new(1e5, -1e5, 1e5);
        let mut est = AllAccelerometerEstimator::new(EstimatorConfig::drift_bounded_default()).unwrap();
        for k in 0..50 {
            let e = est.step(&ideal_readings(
                &geo,
                &spin(UnitQuaternion::identity(), w, k as f64 * 1e-3),
            ));
            for v in e.vectors() {
                assert!(v.iter().all(|x| x.is_finite()), "sample {k}: {v:?}");
            }
            assert!(e.attitude_wb.coords.iter().all(|x| x.is_finite()), "sample {k}");
        }
    }
}
