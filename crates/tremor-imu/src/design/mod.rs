//! The design study: which sensor, geometry and tip distance meet < 1 um RMS in 8-12 Hz at the
//! tip. `cargo xtask design` runs it ([`study()`]) and writes `target/design/designs.json` and
//! `designs.html`; the verification's design column rebuilds the recommended design from here,
//! so a design means the same thing in both.
//!
//! - [`DesignPoint`] (this module): a catalogue part at a sample rate in a sensor geometry, and
//!   what makes it a running system: the per-sample noise of the part, the sensor model, the
//!   estimator configurations and the tilt bound of the drift-bounded estimator;
//!   [`DesignSpec`], a design as a file names it.
//! - [`candidate`]: one design of the sweep and its analytic figures ([`Design`], [`Meets`]).
//! - [`sweep`](mod@sweep): the grid of [`Constraints`] and its Pareto front.
//! - [`monte_carlo`](mod@monte_carlo): the Monte Carlo and the tilt runs that confirm a design.
//! - [`study`](mod@study): the whole study and its recommendation.
//!
//! 1. Sweep: every part of [`CATALOGUE`] x sample rate x handle diameter x radial offsets of
//!    the back pair and the front sensor x axial baseline x front-suite setback x tip overhang,
//!    under the constraints of [`Constraints`]. Each design gets the in-band tip noise of the
//!    linearised model ([`crate::inband`]) per world axis in 8-12 Hz and 6-16 Hz, its
//!    bandwidth and the tilt-error bound of the drift-bounded estimator from its loop's linear
//!    model ([`DesignPoint::tilt_bound`], [`crate::drift::tilt_variance_at_rest`]), screened
//!    with the part's bias figures after a turn-on calibration and a warm-up by
//!    [`DESIGN_TEMPERATURE_CHANGE_K`] ([`DesignPoint::tilt_screen`], module [`bias`](mod@bias)).
//! 2. Pareto set over (worst-axis 8-12 Hz noise, handle diameter, handle length, cost); its
//!    designs that meet every requirement analytically (up to 64, cheapest and thinnest
//!    first) are confirmed by a native Monte Carlo through the drift-bounded estimator, the
//!    product default ([`monte_carlo()`]), and by tilt runs at rest on calibrated units of the
//!    part's datasheet preset warming over the run ([`tilt_runs`]).
//! 3. Recommended ([`recommend`]): within the envelope of [`Constraints`], meeting every
//!    requirement on its Monte Carlo upper 95 % bound and its simulated tilt, the cheapest, then
//!    the thinnest, then the one with the most margin. Its definition is checked in as
//!    `verification/recommended_design.json` (the verification's design column reads it);
//!    `cargo xtask design` fails when the study's choice and the file disagree.
//!
//! # Physical constraints (stated choices; see [`Constraints`])
//! The anchor is Micron (R. A. MacLachlan, B. C. Becker, J. Cuevas Tabares, G. W. Podnar,
//! L. A. Lobes Jr., C. N. Riviere, "Micron: An Actively Stabilized Handheld Tool for
//! Microsurgery", IEEE T-RO 28(1), 195-212, 2012): a fully hand-held instrument whose tip is
//! moved by a 3-DOF piezoelectric manipulator (400 um range, bandwidth over 100 Hz) and whose
//! pose is tracked optically at 2000 samples/s; later Micron prototypes carry a miniature
//! Gough-Stewart manipulator with a cylindrical workspace 4 mm long and 4 mm wide (PubMed
//! Central PMC3801264, "first experimental results ... of a new 6-degree-of-freedom handheld
//! micromanipulator"). The texts read here do not give Micron's handle diameter or length, so the
//! envelope below is a choice, written down as such.

use crate::drift::{DriftCorrection, tilt_variance_at_rest};
use crate::estimator::{EstimatorConfig, OmegaVariant};
use crate::geometry::Geometry;
use crate::sensor::AccelParams;
use crate::sensor::catalogue::{CATALOGUE, DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE, Part};
use serde::{Deserialize, Serialize};

pub mod bias;
pub mod candidate;
pub mod constraints;
pub mod monte_carlo;
pub mod results;
pub mod study;
pub mod sweep;

pub use bias::{
    BIAS_UNITS, BiasTilt, DESIGN_TEMPERATURE_CHANGE_K, TiltScreen, UNIT_EXCEEDANCE, WARM_UP_TIME_CONSTANT_S,
    calibrated_unit, warm_up_k,
};
pub use candidate::{
    BANDWIDTH_HZ, Design, MIN_RANGE_G, Meets, PAPER_INDEX, RESOLUTION_M, TILT_MAX_DEG, TILT_RMS_DEG, bandwidth_hz,
    paper_design,
};
pub use constraints::Constraints;
pub use monte_carlo::{
    McSettings, SEED_DESIGN_MC, SEED_DESIGN_TILT, TILT_ORIENTATIONS, monte_carlo, monte_carlo_with, tilt_runs,
};
pub use results::{McResult, TiltSim};
pub use study::{Study, candidates, recommend, recommended_lazily, spec, study};
pub use sweep::{in_sweep, pareto, sweep};

/// Settling time before the tilt error counts (R-DRIFT-REST), s.
pub const TILT_SETTLE_S: f64 = 10.0;
/// Length of a tilt run at rest (R-DRIFT-REST's short run), s.
pub const TILT_RUN_S: f64 = 60.0;
/// Probability with which [`TiltBound::max_deg`] may be exceeded in one run.
pub const TILT_MAX_EXCEEDANCE: f64 = 0.05;

/// A part, a sample rate and a geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignPoint {
    pub part: &'static Part,
    pub sample_rate_hz: f64,
    pub geometry: Geometry,
}

/// Tilt-error bound at rest of the drift-bounded estimator, deg.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TiltBound {
    /// RMS tilt error of the worst orientation (gravity along a body axis).
    pub rms_deg: f64,
    /// Level the tilt error exceeds within the run after the settling with probability at most
    /// [`TILT_MAX_EXCEEDANCE`].
    pub max_deg: f64,
    /// Loop natural frequency per body axis, Hz.
    pub loop_hz: [f64; 3],
}

impl DesignPoint {
    /// Noise-equivalent bandwidth of the part's output, Hz: the catalogue's rule `B = f_s`.
    pub fn noise_bandwidth_hz(&self) -> f64 {
        DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE * self.sample_rate_hz
    }

    /// Per-sample channel variance `N^2 B`, (m/s^2)^2.
    pub fn channel_variance_mps2_sq(&self) -> f64 {
        self.part.per_sample_variance_mps2_sq(self.noise_bandwidth_hz())
    }

    /// The sensor model of the part at this rate.
    pub fn accel_params(&self) -> AccelParams {
        self.part.accel_params(self.sample_rate_hz, self.noise_bandwidth_hz())
    }

    /// The product default ([`EstimatorConfig::drift_bounded_default`]) with this design's
    /// sample period, geometry and fusion variances.
    pub fn estimator_config(&self) -> EstimatorConfig {
        EstimatorConfig {
            sample_period_s: 1.0 / self.sample_rate_hz,
            geometry: self.geometry,
            channel_noise_variance_mps2_sq: [self.channel_variance_mps2_sq(); 6],
            ..EstimatorConfig::drift_bounded_default()
        }
    }

    /// The paper's estimator (eqs. 2-16 as printed, no drift bounding) on this design.
    pub fn paper_estimator_config(&self) -> EstimatorConfig {
        EstimatorConfig {
            omega_variant: OmegaVariant::Paper,
            drift: None,
            ..self.estimator_config()
        }
    }

    /// Tilt bound at rest of [`Self::estimator_config`] from the drift loop's linear model
    /// ([`tilt_variance_at_rest`]): RMS of the worst of the three orientations with gravity
    /// along a body axis. Max: the tilt magnitude of two equal-variance Gaussian axes is
    /// Rayleigh, `P(tilt > a) = exp(-a^2 / sigma^2)` per sample (`sigma^2` the tilt variance),
    /// so by the union bound over the `N = (TILT_RUN_S - TILT_SETTLE_S) f_s` samples of the run
    /// `P(max > a) <= N exp(-a^2 / sigma^2)`: `a = sigma sqrt(ln(N / TILT_MAX_EXCEEDANCE))`.
    /// A part's in-run bias instability `b`, where its data sheet gives one, tilts the
    /// reference by `b / G0` (turn-on bias taken as calibrated); added in quadrature to the RMS
    /// and linearly to the max. (The sensor model of the catalogue parts is white noise only,
    /// so a simulation does not see `b`.)
    pub fn tilt_bound(&self) -> TiltBound {
        self.tilt_bound_from(&self.tilt_noise_variance())
    }

    /// The noise's tilt variance at rest per orientation (gravity along X_B, Y_B, Z_B), rad^2:
    /// [`tilt_variance_at_rest`] of [`Self::estimator_config`].
    pub fn tilt_noise_variance(&self) -> [f64; 3] {
        let cfg = self.estimator_config();
        let c = cfg.drift.expect("the product default bounds the drift");
        tilt_variance_at_rest(
            &c,
            &self.geometry,
            &cfg.channel_noise_variance_mps2_sq,
            cfg.sample_period_s,
        )
    }

    /// [`Self::tilt_bound`] from the noise variances of [`Self::tilt_noise_variance`].
    pub fn tilt_bound_from(&self, noise: &[f64; 3]) -> TiltBound {
        let cfg = self.estimator_config();
        let c = cfg.drift.expect("the product default bounds the drift");
        let t = cfg.sample_period_s;
        let var = noise.iter().copied().fold(0.0, f64::max);
        let q = crate::drift::rate_random_walk_intensity(&self.geometry, &cfg.channel_noise_variance_mps2_sq, t);
        let scales = DriftCorrection::axis_scales(&q);
        let n = (TILT_RUN_S - TILT_SETTLE_S) * self.sample_rate_hz;
        let bias = self.part.bias_instability_ug.unwrap_or(0.0) * 1e-6;
        TiltBound {
            rms_deg: (var + bias * bias).sqrt().to_degrees(),
            max_deg: ((var * (n / TILT_MAX_EXCEEDANCE).ln()).sqrt() + bias).to_degrees(),
            loop_hz: std::array::from_fn(|k| c.loop_frequency_hz * scales[k]),
        }
    }
}

/// A design as a file names it (`verification/recommended_design.json`, and each design of
/// `target/design/designs.json`): the catalogue part by id, the sample rate, the three sensor
/// positions in {B} and the tip position in {B} (on Z_B), SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignSpec {
    pub id: String,
    pub sensor_id: String,
    pub sample_rate_hz: f64,
    pub positions_m: [[f64; 3]; 3],
    pub tip_m: [f64; 3],
}

impl DesignSpec {
    /// The spec of a design point.
    pub fn of(id: &str, d: &DesignPoint) -> Self {
        DesignSpec {
            id: id.into(),
            sensor_id: d.part.id.into(),
            sample_rate_hz: d.sample_rate_hz,
            positions_m: std::array::from_fn(|i| {
                let p = d.geometry.position(i);
                [p.x, p.y, p.z]
            }),
            tip_m: [0.0, 0.0, d.geometry.tip_distance_m()],
        }
    }

    /// Whether `other` names the same design: the same id, part and rate, positions and tip
    /// within 1e-12 m (a decimal round trip of a file may move the last bit).
    pub fn agrees(&self, other: &DesignSpec) -> bool {
        let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-12);
        self.id == other.id
            && self.sensor_id == other.sensor_id
            && self.sample_rate_hz == other.sample_rate_hz
            && (0..3).all(|i| close(&self.positions_m[i], &other.positions_m[i]))
            && close(&self.tip_m, &other.tip_m)
    }

    /// The design point: the part looked up in [`CATALOGUE`], the geometry built and checked.
    pub fn point(&self) -> Result<DesignPoint, String> {
        let part = CATALOGUE
            .iter()
            .find(|p| p.id == self.sensor_id)
            .ok_or_else(|| format!("design {}: no catalogue part {:?}", self.id, self.sensor_id))?;
        if !(self.sample_rate_hz.is_finite()
            && self.sample_rate_hz > 0.0
            && self.sample_rate_hz <= part.max_sample_rate_hz)
        {
            return Err(format!(
                "design {}: sample rate {} Hz outside (0, {}] Hz of {}",
                self.id, self.sample_rate_hz, part.max_sample_rate_hz, part.id
            ));
        }
        if self.tip_m[0] != 0.0 || self.tip_m[1] != 0.0 {
            return Err(format!(
                "design {}: the tip must lie on Z_B, got {:?}",
                self.id, self.tip_m
            ));
        }
        let p = |i: usize| nalgebra::Vector3::from(self.positions_m[i]);
        let geometry = Geometry::new(p(0), p(1), p(2), self.tip_m[2])
            .map_err(|e| format!("design {}: geometry: {e:?}", self.id))?;
        Ok(DesignPoint {
            part,
            sample_rate_hz: self.sample_rate_hz,
            geometry,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_part_in_the_paper_geometry_is_the_paper_estimator() {
        let d = DesignPoint {
            part: &CATALOGUE[0],
            sample_rate_hz: 1000.0,
            geometry: Geometry::paper_default(),
        };
        let p = d.paper_estimator_config();
        let want = EstimatorConfig::paper_default();
        assert_eq!(p.geometry, want.geometry);
        assert_eq!(p.drift, want.drift);
        assert_eq!(p.omega_variant, want.omega_variant);
        // 200 ug/rtHz over 1 kHz is the paper's 3850 mm^2/s^4 to 0.1 %.
        assert!((p.channel_noise_variance_mps2_sq[0] / 3.85e-3 - 1.0).abs() < 1e-3);
        let db = d.estimator_config();
        assert_eq!(db.drift, EstimatorConfig::drift_bounded_default().drift);
        // The spec round-trips.
        let s = DesignSpec::of("paper", &d);
        assert_eq!(s.point().unwrap(), d);
        let bad = DesignSpec {
            sensor_id: "nope".into(),
            ..s.clone()
        };
        assert!(bad.point().unwrap_err().contains("nope"));
    }

    /// The linear model against a simulation (60 s at rest, tilt from 10 s) of the paper's
    /// design with gravity along Z_B and along Y_B: the RMS within 15 % (the RMS of 50 s of a
    /// process with a correlation time near 0.1 s scatters by about 4 %).
    #[test]
    fn tilt_variance_agrees_with_a_simulation() {
        use crate::estimator::AllAccelerometerEstimator;
        use crate::kinematics::{BodyState, specific_forces};
        use crate::sensor::AccelerometerArray;
        let d = DesignPoint {
            part: &CATALOGUE[0],
            sample_rate_hz: 1000.0,
            geometry: Geometry::paper_default(),
        };
        let cfg0 = d.estimator_config();
        let var = tilt_variance_at_rest(
            &cfg0.drift.unwrap(),
            &d.geometry,
            &cfg0.channel_noise_variance_mps2_sq,
            cfg0.sample_period_s,
        );
        for (axis, roll) in [(2usize, 0.0), (1, std::f64::consts::FRAC_PI_2)] {
            let q = nalgebra::UnitQuaternion::from_euler_angles(roll, 0.0, 0.0);
            let up = q.inverse_transform_vector(&nalgebra::Vector3::z());
            assert!((up[axis].abs() - 1.0).abs() < 1e-12, "{up}");
            let state = BodyState::at_rest(q);
            let cfg = crate::analysis::known_state(&cfg0, &state);
            let mut arr = AccelerometerArray::new(d.accel_params(), cfg.sample_period_s, 0x7117 + axis as u64).unwrap();
            let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
            let f = specific_forces(&cfg.geometry, &state);
            let (mut sq, mut n) = (0.0, 0.0);
            for k in 0..60_000 {
                let e = est.step(&arr.sample(&f));
                if k >= 10_000 {
                    sq += e
                        .attitude_wb
                        .inverse_transform_vector(&nalgebra::Vector3::z())
                        .angle(&up)
                        .powi(2);
                    n += 1.0;
                }
            }
            let ratio = (sq / n).sqrt() / var[axis].sqrt();
            assert!(
                (ratio - 1.0).abs() < 0.15,
                "gravity along axis {axis}: simulated / analytic RMS {ratio}"
            );
        }
    }

    #[test]
    fn tilt_bound_of_the_paper_design() {
        let d = DesignPoint {
            part: &CATALOGUE[0],
            sample_rate_hz: 1000.0,
            geometry: Geometry::paper_default(),
        };
        let b = d.tilt_bound();
        // Worst orientation Z_B horizontal, 0.175 deg (0.117 without the drift loop's reference
        // low-pass, which sits on the Z_B loop's integral path); max sqrt(ln(5e4 / 0.05)) =
        // 3.72 times.
        assert!(b.rms_deg > 0.16 && b.rms_deg < 0.19, "{b:?}");
        assert!((b.max_deg / b.rms_deg - (1e6f64).ln().sqrt()).abs() < 1e-9, "{b:?}");
        assert!((b.loop_hz[0] - 1.5).abs() < 1e-9 && b.loop_hz[2] > 4.0, "{b:?}");
    }
}
