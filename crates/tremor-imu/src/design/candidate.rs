//! One design of the sweep and its analytic figures ([`Design`]): the requirements it is
//! judged against ([`Meets`]), its tip noise from the linearised model, its bandwidth and its
//! tilt bound; the paper's design ([`paper_design`]).

use super::bias::{DESIGN_TEMPERATURE_CHANGE_K, TiltScreen};
use super::constraints::Constraints;
use super::results::{McResult, TiltSim};
use super::{DesignPoint, TiltBound};
use crate::PaperClosure;
use crate::estimator::{BandPassConfig, EstimatorConfig};
use crate::filter::BandPass;
use crate::geometry::Geometry;
use crate::inband::{BandIntegrals, InbandModel};
use crate::sensor::catalogue::{CATALOGUE, DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE, Part};
use std::f64::consts::PI;

/// The resolution requirement (R-RES-E2E): RMS of the tremor-band tip output in 8-12 Hz, m.
pub const RESOLUTION_M: f64 = 1e-6;
/// The bandwidth requirement (R-BW): upper -3 dB frequency above this, Hz.
pub const BANDWIDTH_HZ: f64 = 15.0;
/// The tilt requirement (R-DRIFT-REST): max and RMS tilt error, deg.
pub const TILT_MAX_DEG: f64 = 1.0;
pub const TILT_RMS_DEG: f64 = 0.25;
/// Smallest range a part must have, g: the paper's ADXL-202E (+/-2 g) carries the design.
pub const MIN_RANGE_G: f64 = 2.0;

/// One design and its analytic figures.
#[derive(Clone, Debug)]
pub struct Design {
    pub id: String,
    pub part: &'static Part,
    pub sample_rate_hz: f64,
    pub geometry: Geometry,
    pub handle_diameter_m: f64,
    pub handle_length_m: f64,
    /// Per-sample channel variance `N^2 B`, (m/s^2)^2.
    pub channel_variance_mps2_sq: f64,
    /// RMS per world axis, m: 8-12 Hz and 6-16 Hz.
    pub band_rms_8_12_m: [f64; 3],
    pub band_rms_6_16_m: [f64; 3],
    pub bandwidth_hz: f64,
    /// Analytic tilt bound of the drift-bounded estimator (sensor noise).
    pub tilt: TiltBound,
    /// The tilt screen with the part's bias figures after a turn-on calibration and a warm-up
    /// by [`DESIGN_TEMPERATURE_CHANGE_K`] ([`DesignPoint::tilt_screen`]).
    pub tilt_screen: TiltScreen,
    /// Tilt runs at rest ([`tilt_runs`]), for the Monte Carlo-confirmed designs.
    pub tilt_sim: Option<TiltSim>,
    /// Monte Carlo through the drift-bounded estimator (the product default).
    pub monte_carlo: Option<McResult>,
    /// The same runs through the paper's open-loop estimator (paper and recommended design).
    pub monte_carlo_paper_estimator: Option<McResult>,
}

impl Design {
    pub fn worst_8_12_m(&self) -> f64 {
        self.band_rms_8_12_m.iter().copied().fold(0.0, f64::max)
    }

    /// Worst-axis Monte Carlo upper 95 % bound in 8-12 Hz, m (infinite without a Monte Carlo).
    pub fn worst_upper95_m(&self) -> f64 {
        self.monte_carlo
            .as_ref()
            .map_or(f64::INFINITY, |m| m.upper95_8_12_m.iter().copied().fold(0.0, f64::max))
    }

    /// Cost rank: class, then packages (three dual/tri-axial or six single-axis).
    pub fn cost_rank(&self) -> u32 {
        10 * self.part.cost_class as u32 + self.part.packages_per_array()
    }

    /// The design as the core library names it.
    pub fn point(&self) -> DesignPoint {
        DesignPoint {
            part: self.part,
            sample_rate_hz: self.sample_rate_hz,
            geometry: self.geometry,
        }
    }

    /// The estimator the design is evaluated with: the product default
    /// ([`DesignPoint::estimator_config`], drift-bounded) on this design.
    pub fn config(&self) -> EstimatorConfig {
        self.point().estimator_config()
    }

    /// Noise-equivalent bandwidth of the part's output, Hz (the catalogue's rule `B = f_s`).
    pub fn noise_bandwidth_hz(&self) -> f64 {
        DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE * self.sample_rate_hz
    }

    /// Tilt max and RMS the verdict is taken on: simulated where there are tilt runs (on the
    /// part's calibrated units with the warm-up), else the analytic screen with the bias
    /// figures.
    pub fn tilt_deg(&self) -> (f64, f64) {
        match &self.tilt_sim {
            Some(t) => (t.max_deg, t.rms_deg),
            None => (self.tilt_screen.max_deg, self.tilt_screen.rms_deg),
        }
    }

    /// Whether every requirement holds: resolution on the Monte Carlo upper bound where there
    /// is one (else on the analytic figure), bandwidth, tilt with the bias figures (simulated
    /// where simulated, else the analytic screen), range.
    pub fn meets(&self) -> Meets {
        let res = match &self.monte_carlo {
            Some(mc) => mc.upper95_8_12_m.iter().all(|&x| x < RESOLUTION_M),
            None => self.band_rms_8_12_m.iter().all(|&x| x < RESOLUTION_M),
        };
        let (tmax, trms) = self.tilt_deg();
        Meets {
            resolution: res,
            bandwidth: self.bandwidth_hz > BANDWIDTH_HZ,
            tilt: tmax < TILT_MAX_DEG && trms < TILT_RMS_DEG,
            range: self.part.range_g >= MIN_RANGE_G,
        }
    }
}

/// Verdicts per requirement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Meets {
    pub resolution: bool,
    pub bandwidth: bool,
    pub tilt: bool,
    pub range: bool,
}

impl Meets {
    pub fn all(&self) -> bool {
        self.resolution && self.bandwidth && self.tilt && self.range
    }
}

/// Upper -3 dB frequency of the tip output: band-pass x trapezoidal double integration
/// against the exact one (`(w T / 2) / tan(w T / 2)` squared) x the part's own single-pole
/// roll-off at its bandwidth, Hz (the R-BW evidence check uses the first two).
pub fn bandwidth_hz(sample_rate_hz: f64, part_bandwidth_hz: f64) -> f64 {
    let t = 1.0 / sample_rate_hz;
    let bp = BandPass::new(&BandPassConfig::default(), t);
    let gain = |f: f64| {
        let x = PI * f * t;
        bp.response(f, t).norm() * (x / x.tan()).powi(2) / (1.0 + (f / part_bandwidth_hz).powi(2)).sqrt()
    };
    let target = std::f64::consts::FRAC_1_SQRT_2;
    let mut f = 10.0;
    while f < 0.45 * sample_rate_hz && gain(f * 1.001) >= target {
        f *= 1.001;
    }
    // Interpolate in log f between f and f * 1.001.
    let (g0, g1) = (gain(f), gain(f * 1.001));
    f * 1.001f64.powf(((g0 - target) / (g0 - g1)).clamp(0.0, 1.0))
}

/// Figures shared by every design of one (sample rate, part): band integrals and bandwidth.
pub(super) struct RateTables {
    ints_8_12: BandIntegrals,
    ints_6_16: BandIntegrals,
    /// [`bandwidth_hz`] per catalogue part.
    bandwidth_hz: Vec<f64>,
}

pub(super) fn rate_tables(rate: f64) -> RateTables {
    let mut cfg = EstimatorConfig::paper_default();
    cfg.sample_period_s = 1.0 / rate;
    RateTables {
        ints_8_12: BandIntegrals::new(&cfg, 8.0, 12.0),
        ints_6_16: BandIntegrals::new(&cfg, 6.0, 16.0),
        bandwidth_hz: CATALOGUE
            .iter()
            .map(|p| bandwidth_hz(rate, p.bandwidth_at_hz(rate)))
            .collect(),
    }
}

/// Evaluate one design analytically.
pub(super) fn evaluate(
    id: String,
    part: &'static Part,
    rate: f64,
    geometry: Geometry,
    handle: (f64, f64),
    tables: &RateTables,
) -> Design {
    let variance = part.per_sample_variance_mps2_sq(DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE * rate);
    let point = DesignPoint {
        part,
        sample_rate_hz: rate,
        geometry,
    };
    let noise = point.tilt_noise_variance();
    let mut d = Design {
        id,
        part,
        sample_rate_hz: rate,
        geometry,
        handle_diameter_m: handle.0,
        handle_length_m: handle.1,
        channel_variance_mps2_sq: variance,
        band_rms_8_12_m: [0.0; 3],
        band_rms_6_16_m: [0.0; 3],
        bandwidth_hz: tables.bandwidth_hz[CATALOGUE
            .iter()
            .position(|p| p.id == part.id)
            .expect("a catalogue part")],
        tilt: point.tilt_bound_from(&noise),
        tilt_screen: point.tilt_screen_from(&noise, DESIGN_TEMPERATURE_CHANGE_K),
        tilt_sim: None,
        monte_carlo: None,
        monte_carlo_paper_estimator: None,
    };
    let model = InbandModel::new(&d.config(), [variance; 6]).expect("a valid design");
    d.band_rms_8_12_m = model.band_rms_m(&tables.ints_8_12);
    d.band_rms_6_16_m = model.band_rms_m(&tables.ints_6_16);
    d
}

/// Monte Carlo seed index of the paper's design (the sweep's designs are numbered from 0).
pub const PAPER_INDEX: usize = 1 << 30;

/// The paper's design: ADXL-202E, T = 1 ms, the default geometry (review note 1), l1 = 150 mm,
/// in a handle just wide enough for its sensors (17 mm off the axis).
pub fn paper_design() -> Design {
    let part = &CATALOGUE[0];
    let g = Geometry::paper(PaperClosure::default(), crate::geometry::DEFAULT_TIP_DISTANCE_M).expect("regular");
    let r = g.position(0).xy().norm();
    let diameter = 2.0 * (r + half_diagonal(part) + Constraints::default().wall_m);
    let length = g.position(2).z + part.package_mm[0].max(part.package_mm[1]) * 1e-3 + 2e-3;
    evaluate(
        "paper".into(),
        part,
        1000.0,
        g,
        (diameter, length),
        &rate_tables(1000.0),
    )
}

pub(super) fn half_diagonal(part: &Part) -> f64 {
    0.5 * (part.package_mm[0].hypot(part.package_mm[1])) * 1e-3
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bandwidth_of_the_paper_design_is_the_verified_one() {
        // R-BW: -3 dB at 39.4 Hz natively, interpolated in log f between the sweep's grid
        // points 31.6 and 42.2 Hz; the analytic figure is the exact crossing.
        let f = bandwidth_hz(1000.0, 1e9);
        assert!((f - 39.4).abs() < 0.5, "{f}");
        // A part's own roll-off lowers it.
        assert!(bandwidth_hz(1000.0, 100.0) < f - 1.0);
    }
}
