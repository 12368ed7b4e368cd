//! `cargo xtask design`: which sensor, geometry and tip distance meet < 1 um RMS in 8-12 Hz
//! at the tip (issue 14). Writes `target/design/designs.json` and `designs.html`.
//!
//! 1. Sweep: every part of [`CATALOGUE`] x sample rate x handle diameter x radial offsets of
//!    the back pair and the front sensor x axial baseline x front-suite setback x tip overhang,
//!    under the constraints of [`Constraints`]. Each design gets the in-band tip noise of the
//!    linearised model ([`tremor_imu::inband`]) per world axis in 8-12 Hz and 6-16 Hz, its
//!    bandwidth and the tilt-error bound of the drift-bounded estimator from its loop's linear
//!    model ([`DesignPoint::tilt_bound`], [`tremor_imu::drift::tilt_variance_at_rest`]).
//! 2. Pareto set over (worst-axis 8-12 Hz noise, handle diameter, handle length, cost); its
//!    designs that meet every requirement analytically (up to 64, cheapest and thinnest
//!    first) are confirmed by a native Monte Carlo through the drift-bounded estimator, the
//!    product default ([`monte_carlo`]), and by tilt runs at rest ([`tilt_runs`]).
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

use crate::{Result, root};
use nalgebra::UnitQuaternion;
use rayon::prelude::*;
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;
use serde_json::{Value, json};
use std::f64::consts::PI;
use std::time::Instant;
use tremor_imu::PaperClosure;
use tremor_imu::design::{DesignPoint, DesignSpec, TILT_RUN_S, TILT_SETTLE_S, TiltBound};
use tremor_imu::estimator::{AllAccelerometerEstimator, BandPassConfig, EstimatorConfig};
use tremor_imu::filter::BandPass;
use tremor_imu::geometry::Geometry;
use tremor_imu::inband::{BandIntegrals, InbandModel};
use tremor_imu::kinematics::{BodyState, specific_forces};
use tremor_imu::lanes::{F64x4, LANES, lane3, pack_readings};
use tremor_imu::sensor::AccelerometerArray;
use tremor_imu::sensor::catalogue::{CATALOGUE, CostClass, DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE, Part};

/// The resolution requirement (R-RES-E2E): RMS of the tremor-band tip output in 8-12 Hz, m.
pub const RESOLUTION_M: f64 = 1e-6;
/// The bandwidth requirement (R-BW): upper -3 dB frequency above this, Hz.
pub const BANDWIDTH_HZ: f64 = 15.0;
/// The tilt requirement of issue 11 (R-DRIFT-REST): max and RMS tilt error, deg.
pub const TILT_MAX_DEG: f64 = 1.0;
pub const TILT_RMS_DEG: f64 = 0.25;
/// Smallest range a part must have, g: the paper's ADXL-202E (+/-2 g) carries the design.
pub const MIN_RANGE_G: f64 = 2.0;
/// Seed base of the design Monte Carlo; run `r` of design number `i` is seeded
/// `SEED_DESIGN_MC + (i << 20) + r`.
pub const SEED_DESIGN_MC: u64 = 0xD351_0000_0000;
/// Seed base of the tilt runs; orientation `o` of design number `i` is seeded
/// `SEED_DESIGN_TILT + (i << 4) + o`.
pub const SEED_DESIGN_TILT: u64 = 0xD352_0000_0000;
/// The checked-in definition of the recommended design, relative to the repository root.
pub const RECOMMENDED_FILE: &str = "verification/recommended_design.json";

/// The sweep's grid and envelope (lengths in m).
#[derive(Clone, Debug)]
pub struct Constraints {
    /// Handle outer diameters swept.
    pub handle_diameters_m: Vec<f64>,
    /// Wall between a package's outer corner and the handle's outer surface.
    pub wall_m: f64,
    /// Radial offsets of sensors 1 and 2 (on one diameter, as in the paper), as fractions of
    /// the largest radius a package fits at.
    pub back_radius_fractions: Vec<f64>,
    /// Radial offset of sensor 3, as a fraction of the same radius.
    pub front_radius_fractions: Vec<f64>,
    /// Direction of sensor 3's offset in the X_B-Y_B plane, rad (the paper's diameter is -45 deg).
    pub front_angles_rad: Vec<f64>,
    /// Axial baselines d2 between the back pair and sensor 3.
    pub axial_baselines_m: Vec<f64>,
    /// Setback of the front suite from the handle's front end (placement along the handle).
    pub front_setbacks_m: Vec<f64>,
    /// Tip overhang beyond the handle's front end (manipulator and shaft).
    pub tip_overhangs_m: Vec<f64>,
    /// Sample rates swept, Hz (each up to the part's own limit). With the noise rule of the
    /// catalogue (`B = f_s`) the in-band density `2 N^2 B / f_s` does not depend on the rate;
    /// the in-band noise does only through the trapezoid and the band-pass prewarping (about
    /// 0.1 %, in favour of the lowest rate), and the bandwidth through the parts whose filter
    /// follows their data rate.
    pub sample_rates_hz: Vec<f64>,
    /// Envelope of a recommended design: handle diameter and length at most these.
    pub max_recommended_diameter_m: f64,
    pub max_recommended_length_m: f64,
}

impl Default for Constraints {
    /// Choices (module doc): handles of 10-45 mm diameter (45 mm takes the paper's layout,
    /// whose sensors sit 17 mm off the axis); baselines 20-140 mm; the tip 30 or 50 mm beyond
    /// the handle (the paper's default l1 = 150 mm is 50 mm beyond its front suite, review
    /// note 10); a recommended design fits a 25 mm x 160 mm handle.
    fn default() -> Self {
        let mm = |v: &[f64]| v.iter().map(|x| x * 1e-3).collect();
        Constraints {
            handle_diameters_m: mm(&[10.0, 12.0, 15.0, 18.0, 20.0, 25.0, 30.0, 40.0, 45.0]),
            wall_m: 1e-3,
            back_radius_fractions: vec![0.25, 0.5, 0.75, 1.0],
            front_radius_fractions: vec![0.0, 0.5, 1.0],
            front_angles_rad: vec![-PI / 4.0, PI / 4.0],
            axial_baselines_m: mm(&[20.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0]),
            front_setbacks_m: mm(&[0.0, 10.0, 20.0]),
            tip_overhangs_m: mm(&[30.0, 50.0]),
            sample_rates_hz: vec![1000.0, 2000.0, 4000.0, 500.0],
            max_recommended_diameter_m: 25e-3,
            max_recommended_length_m: 160e-3,
        }
    }
}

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
    /// Analytic tilt bound of the drift-bounded estimator.
    pub tilt: TiltBound,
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

    fn noise_bandwidth_hz(&self) -> f64 {
        DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE * self.sample_rate_hz
    }

    /// Tilt max and RMS the verdict is taken on: simulated where there are tilt runs, else the
    /// analytic bound.
    pub fn tilt_deg(&self) -> (f64, f64) {
        match &self.tilt_sim {
            Some(t) => (t.max_deg, t.rms_deg),
            None => (self.tilt.max_deg, self.tilt.rms_deg),
        }
    }

    /// Whether every requirement holds: resolution on the Monte Carlo upper bound where there
    /// is one (else on the analytic figure), bandwidth, tilt (simulated where simulated, else
    /// analytic), range.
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

/// Tilt runs at rest through the drift-bounded estimator: one run of [`TILT_RUN_S`] per
/// orientation of [`TILT_ORIENTATIONS`], started from the true state, tilt error (angle between
/// estimated and true Z_W in {B}, as R-DRIFT-REST) after [`TILT_SETTLE_S`].
#[derive(Clone, Debug, PartialEq)]
pub struct TiltSim {
    /// Per orientation: (max, RMS), deg.
    pub per_orientation_deg: Vec<(f64, f64)>,
    /// Worst over the orientations, deg.
    pub max_deg: f64,
    pub rms_deg: f64,
}

/// The orientations of R-DRIFT-REST (verification/src/evaluate_drift.rs): (name, roll, pitch,
/// yaw), rad.
pub const TILT_ORIENTATIONS: [(&str, f64, f64, f64); 4] = [
    ("Z_B up", 0.0, 0.0, 0.0),
    ("Z_B horizontal", std::f64::consts::FRAC_PI_2, 0.0, 0.0),
    ("Z_B at 45 deg", 0.0, std::f64::consts::FRAC_PI_4, 0.3),
    ("Z_B down", PI, 0.0, 0.0),
];

/// The tilt runs of design number `index` ([`TiltSim`]); `duration_s` normally [`TILT_RUN_S`].
pub fn tilt_runs(d: &Design, index: usize, duration_s: f64) -> TiltSim {
    let per: Vec<(f64, f64)> = (0..TILT_ORIENTATIONS.len())
        .into_par_iter()
        .map(|o| {
            let (_, r, p, y) = TILT_ORIENTATIONS[o];
            let q = UnitQuaternion::from_euler_angles(r, p, y);
            let state = BodyState::at_rest(q);
            let cfg = tremor_imu::analysis::known_state(&d.config(), &state);
            let t = cfg.sample_period_s;
            let f = specific_forces(&cfg.geometry, &state);
            let seed = SEED_DESIGN_TILT + ((index as u64) << 4) + o as u64;
            let mut arr = AccelerometerArray::new(d.point().accel_params(), t, seed).expect("a valid part");
            let mut est = AllAccelerometerEstimator::new(cfg).expect("a valid design");
            let up = q.inverse_transform_vector(&nalgebra::Vector3::z());
            let (n, settle) = ((duration_s / t).round() as usize, (TILT_SETTLE_S / t).round() as usize);
            let (mut max, mut sq) = (0.0f64, 0.0);
            for k in 0..n {
                let e = est.step(&arr.sample(&f));
                if k >= settle {
                    let a = e
                        .attitude_wb
                        .inverse_transform_vector(&nalgebra::Vector3::z())
                        .angle(&up)
                        .to_degrees();
                    // NaN propagates into the max (f64::max would drop it).
                    max = if a.is_nan() || a > max { a } else { max };
                    sq += a * a;
                }
            }
            (max, (sq / (n - settle) as f64).sqrt())
        })
        .collect();
    let worst = |f: fn(&(f64, f64)) -> f64| {
        per.iter()
            .map(f)
            .fold(0.0, |a: f64, b| if b.is_nan() || b > a { b } else { a })
    };
    TiltSim {
        max_deg: worst(|p| p.0),
        rms_deg: worst(|p| p.1),
        per_orientation_deg: per,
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
struct RateTables {
    ints_8_12: BandIntegrals,
    ints_6_16: BandIntegrals,
    /// [`bandwidth_hz`] per catalogue part.
    bandwidth_hz: Vec<f64>,
}

fn rate_tables(rate: f64) -> RateTables {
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
fn evaluate(
    id: String,
    part: &'static Part,
    rate: f64,
    geometry: Geometry,
    handle: (f64, f64),
    tables: &RateTables,
) -> Design {
    let variance = part.per_sample_variance_mps2_sq(DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE * rate);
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
        tilt: DesignPoint {
            part,
            sample_rate_hz: rate,
            geometry,
        }
        .tilt_bound(),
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
    let g = Geometry::paper(PaperClosure::default(), tremor_imu::geometry::DEFAULT_TIP_DISTANCE_M).expect("regular");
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

fn half_diagonal(part: &Part) -> f64 {
    0.5 * (part.package_mm[0].hypot(part.package_mm[1])) * 1e-3
}

/// Whether a part enters the sweep: not when its figures are recalled rather than read
/// ([`Part::unconfirmed`] starting "UNCONFIRMED part"; the ADXL354).
pub fn in_sweep(part: &Part) -> bool {
    !part.unconfirmed.starts_with("UNCONFIRMED part")
}

/// One grid point, before evaluation.
#[derive(Clone, Copy, Debug)]
struct Point {
    part: usize,
    rate: usize,
    diameter: usize,
    back: usize,
    front: usize,
    angle: usize,
    baseline: usize,
    setback: usize,
    overhang: usize,
}

/// The sweep: every grid point that fits, evaluated in parallel, in grid order.
pub fn sweep(c: &Constraints) -> Vec<Design> {
    let tables: Vec<RateTables> = c.sample_rates_hz.iter().map(|&r| rate_tables(r)).collect();
    let mut points = Vec::new();
    for (part, p) in CATALOGUE.iter().enumerate() {
        if !in_sweep(p) {
            continue;
        }
        for rate in 0..c.sample_rates_hz.len() {
            if c.sample_rates_hz[rate] > p.max_sample_rate_hz {
                continue;
            }
            for diameter in 0..c.handle_diameters_m.len() {
                for back in 0..c.back_radius_fractions.len() {
                    for front in 0..c.front_radius_fractions.len() {
                        // An on-axis sensor 3 has no direction.
                        let angles = if c.front_radius_fractions[front] == 0.0 {
                            1
                        } else {
                            c.front_angles_rad.len()
                        };
                        for angle in 0..angles {
                            for baseline in 0..c.axial_baselines_m.len() {
                                for setback in 0..c.front_setbacks_m.len() {
                                    for overhang in 0..c.tip_overhangs_m.len() {
                                        points.push(Point {
                                            part,
                                            rate,
                                            diameter,
                                            back,
                                            front,
                                            angle,
                                            baseline,
                                            setback,
                                            overhang,
                                        });
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    points
        .par_iter()
        .filter_map(|p| {
            let part = &CATALOGUE[p.part];
            let rate = c.sample_rates_hz[p.rate];
            let d = c.handle_diameters_m[p.diameter];
            let r_max = 0.5 * d - c.wall_m - half_diagonal(part);
            if r_max <= 0.0 {
                return None;
            }
            let r12 = c.back_radius_fractions[p.back] * r_max;
            let r3 = c.front_radius_fractions[p.front] * r_max;
            let phi = c.front_angles_rad[p.angle];
            let d2 = c.axial_baselines_m[p.baseline];
            let setback = c.front_setbacks_m[p.setback];
            let l1 = d2 + setback + c.tip_overhangs_m[p.overhang];
            let s = std::f64::consts::FRAC_1_SQRT_2 * r12;
            let g = Geometry::new(
                [s, -s, 0.0].into(),
                [-s, s, 0.0].into(),
                [r3 * phi.cos(), r3 * phi.sin(), d2].into(),
                l1,
            )
            .ok()?;
            let length = d2 + setback + part.package_mm[0].max(part.package_mm[1]) * 1e-3 + 2.0 * c.wall_m;
            let id = format!(
                "{}-{}Hz-D{:.0}-r{:.1}-f{:.1}@{:.0}-d{:.0}-s{:.0}-l{:.0}",
                part.id,
                rate,
                d * 1e3,
                r12 * 1e3,
                r3 * 1e3,
                phi.to_degrees(),
                d2 * 1e3,
                setback * 1e3,
                l1 * 1e3
            );
            Some(evaluate(id, part, rate, g, (d, length), &tables[p.rate]))
        })
        .collect()
}

/// Indices of the designs on the Pareto front of (worst-axis 8-12 Hz noise, handle
/// diameter, handle length, cost rank), all minimised; among exact ties the first is kept.
pub fn pareto(designs: &[Design]) -> Vec<usize> {
    let key = |d: &Design| {
        (
            d.worst_8_12_m(),
            d.handle_diameter_m,
            d.handle_length_m,
            d.cost_rank() as f64,
        )
    };
    let keys: Vec<_> = designs.iter().map(key).collect();
    let dominates = |a: &(f64, f64, f64, f64), b: &(f64, f64, f64, f64)| {
        a.0 <= b.0 && a.1 <= b.1 && a.2 <= b.2 && a.3 <= b.3 && a != b
    };
    // Sort by noise so that a design can only be dominated by one before it (or an equal).
    let mut order: Vec<usize> = (0..designs.len()).collect();
    order.sort_by(|&a, &b| keys[a].partial_cmp(&keys[b]).expect("finite figures"));
    let mut front: Vec<usize> = Vec::new();
    for &i in &order {
        if !front
            .iter()
            .any(|&j| dominates(&keys[j], &keys[i]) || keys[j] == keys[i])
        {
            front.push(i);
        }
    }
    front
}

/// Monte Carlo figures of one design: 8-12 Hz RMS per axis over independent runs.
#[derive(Clone, Debug, PartialEq)]
pub struct McResult {
    pub runs: usize,
    pub duration_s: f64,
    pub discard_s: f64,
    /// sqrt of the mean band power of the world-frame tremor output, m.
    pub rms_8_12_m: [f64; 3],
    /// sqrt of the upper 95 % bound (t interval) of the mean band power, m.
    pub upper95_8_12_m: [f64; 3],
    /// The same of the output turned into the estimated instrument frame, `q_WB^-1 p` (for
    /// the paper's open-loop estimator, whose attitude drift mixes the world axes, the per-axis
    /// figure of the linearised model), m.
    pub instrument_rms_8_12_m: [f64; 3],
    pub instrument_upper95_8_12_m: [f64; 3],
}

/// Monte Carlo settings.
#[derive(Clone, Copy, Debug)]
pub struct McSettings {
    pub runs: usize,
    pub duration_s: f64,
    pub discard_s: f64,
}

impl Default for McSettings {
    /// 16 runs of 20 s, the first 5 s (filter transient) discarded, as the verification's
    /// R-RES-E2E runs do.
    fn default() -> Self {
        McSettings {
            runs: 16,
            duration_s: 20.0,
            discard_s: 5.0,
        }
    }
}

/// Two-sided 95 % Student t quantile for `nu` degrees of freedom (Cornish-Fisher expansion
/// about z = 1.96, accurate to 1e-3 for nu >= 5).
fn t95(nu: f64) -> f64 {
    let z: f64 = 1.959_964;
    z + (z.powi(3) + z) / (4.0 * nu)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * nu * nu)
        + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / (384.0 * nu.powi(3))
}

/// Band power in `[f1, f2]` of `x` (one axis), m^2: Hann-windowed periodogram of the whole
/// record (one-sided density `2 T |X_k|^2 / sum w^2` at `f_k = k / (n T)`), integrated over
/// `[f1, f2]` by the trapezoidal rule on the bins, linear between them (a plain sum of the
/// bins inside would add half a bin at each edge, 1.7 % of the 8-12 Hz power of a 15 s
/// record whose edges fall on bins).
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

/// Runs `first_run..first_run + LANES` of design number `index` at rest, four lanes on one
/// estimator: the 8-12 Hz band power per run and axis, of the world-frame tremor output
/// (`[0]`) and of the same output turned into the estimated instrument frame, `q_WB^-1 p`
/// (`[1]`).
fn rest_runs(
    d: &Design,
    cfg: &EstimatorConfig,
    index: usize,
    first_run: usize,
    s: &McSettings,
) -> [[[f64; 3]; 2]; LANES] {
    let cfg = *cfg;
    let t = cfg.sample_period_s;
    let n = (s.duration_s / t).round() as usize;
    let discard = (s.discard_s / t).round() as usize;
    let f = specific_forces(&cfg.geometry, &BodyState::at_rest(Default::default()));
    let params = d.part.accel_params(d.sample_rate_hz, d.noise_bandwidth_hz());
    let mut arrays: [AccelerometerArray; LANES] = std::array::from_fn(|l| {
        let seed = SEED_DESIGN_MC + ((index as u64) << 20) + (first_run + l) as u64;
        AccelerometerArray::new(params, t, seed).expect("a valid part")
    });
    let mut est = AllAccelerometerEstimator::<F64x4>::new_lanes(cfg).expect("a valid design");
    let mut out: [[[Vec<f64>; 3]; 2]; LANES] =
        std::array::from_fn(|_| std::array::from_fn(|_| std::array::from_fn(|_| Vec::with_capacity(n))));
    for k in 0..n {
        let r = pack_readings(&std::array::from_fn(|l| arrays[l].sample(&f)));
        let e = est.step_simd(&r);
        if k >= discard {
            let tip_w = e.tremor_tip_displacement_w_m;
            let tip_b = e.attitude_wb.inverse_transform_vector(&tip_w);
            for (l, o) in out.iter_mut().enumerate() {
                for (frame, v) in [lane3(&tip_w, l), lane3(&tip_b, l)].into_iter().enumerate() {
                    for a in 0..3 {
                        o[frame][a].push(v[a]);
                    }
                }
            }
        }
    }
    out.map(|o| o.map(|frame| frame.map(|x| band_power(&x, t, 8.0, 12.0))))
}

/// Mean and upper 95 % bound (t interval) of the band power over runs, as RMS, m.
fn rms_interval(powers: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let n = powers.len() as f64;
    let mut rms = [0.0; 3];
    let mut hi = [0.0; 3];
    for a in 0..3 {
        let m = powers.iter().map(|p| p[a]).sum::<f64>() / n;
        let var = powers.iter().map(|p| (p[a] - m).powi(2)).sum::<f64>() / (n - 1.0);
        rms[a] = m.sqrt();
        hi[a] = (m + t95(n - 1.0) * (var / n).sqrt()).sqrt();
    }
    (rms, hi)
}

/// Monte Carlo of design number `index` through the drift-bounded estimator (the product
/// default, [`Design::config`]) and the sensor model of its part, at rest, Z_B up: `s.runs`
/// runs (a multiple of four). The design figures are those of the world frame.
pub fn monte_carlo(d: &Design, index: usize, s: &McSettings) -> McResult {
    monte_carlo_with(d, &d.config(), index, s)
}

/// [`monte_carlo`] through the estimator `cfg` (the same seeds: common random numbers).
pub fn monte_carlo_with(d: &Design, cfg: &EstimatorConfig, index: usize, s: &McSettings) -> McResult {
    assert!(
        s.runs.is_multiple_of(LANES) && s.runs >= 2 * LANES,
        "runs: a multiple of four, at least 8"
    );
    let powers: Vec<[[f64; 3]; 2]> = (0..s.runs / LANES)
        .into_par_iter()
        .flat_map_iter(|g| rest_runs(d, cfg, index, g * LANES, s))
        .collect();
    let (rms_w, hi_w) = rms_interval(&powers.iter().map(|p| p[0]).collect::<Vec<_>>());
    let (rms_b, hi_b) = rms_interval(&powers.iter().map(|p| p[1]).collect::<Vec<_>>());
    McResult {
        runs: s.runs,
        duration_s: s.duration_s,
        discard_s: s.discard_s,
        rms_8_12_m: rms_w,
        upper95_8_12_m: hi_w,
        instrument_rms_8_12_m: rms_b,
        instrument_upper95_8_12_m: hi_b,
    }
}

/// The TremorImu FMU's start values that make it this design (names of its variable table):
/// sample period, geometry, fusion variances, and the part's sensor model
/// ([`tremor_imu_fmu::models::tremor_imu::sensor_parameters`]). The seed is left to the run.
pub fn fmu_start_values(d: &Design) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    m.insert("sample_period".into(), json!(1.0 / d.sample_rate_hz));
    // The drift-bounded estimator (the FMU's default, named so that a changed default cannot
    // change the runs).
    m.insert("estimator.variant".into(), json!(3));
    for (i, p) in d.geometry.positions().iter().enumerate() {
        for (a, v) in ["x", "y", "z"].iter().zip(p.iter()) {
            m.insert(format!("geometry.p{}.{a}", i + 1), json!(v));
        }
    }
    m.insert("geometry.tip_distance".into(), json!(d.geometry.tip_distance_m()));
    for c in tremor_imu::Channel::ALL {
        m.insert(
            format!("estimator.channel_noise_variance.{}", c.name()),
            json!(d.channel_variance_mps2_sq),
        );
    }
    let params = d.part.accel_params(d.sample_rate_hz, d.noise_bandwidth_hz());
    for (name, v) in tremor_imu_fmu::models::tremor_imu::sensor_parameters(&params) {
        m.insert(name, json!(v));
    }
    m
}

fn xyz_um(v: [f64; 3]) -> Value {
    json!({"x": v[0] * 1e6, "y": v[1] * 1e6, "z": v[2] * 1e6})
}

fn mc_json(mc: &McResult, estimator: &str) -> Value {
    json!({
        "estimator": estimator,
        "runs": mc.runs,
        "duration_s": mc.duration_s,
        "discard_s": mc.discard_s,
        "world_frame": xyz_um(mc.rms_8_12_m),
        "world_frame_upper95": xyz_um(mc.upper95_8_12_m),
        "instrument_frame": xyz_um(mc.instrument_rms_8_12_m),
        "instrument_frame_upper95": xyz_um(mc.instrument_upper95_8_12_m),
    })
}

/// The JSON of one design (issue 14's schema, plus descriptive fields).
pub fn design_json(d: &Design) -> Value {
    let m = d.meets();
    let p = d.geometry.positions();
    json!({
        "id": d.id,
        "sensor": d.part.name,
        "sensor_id": d.part.id,
        "noise_density_ug_per_rthz": d.part.noise_density_ug_per_rthz,
        "sample_rate_hz": d.sample_rate_hz,
        "noise_bandwidth_hz": d.noise_bandwidth_hz(),
        "positions_m": p.iter().map(|v| [v.x, v.y, v.z]).collect::<Vec<_>>(),
        "tip_m": [0.0, 0.0, d.geometry.tip_distance_m()],
        "handle_diameter_m": d.handle_diameter_m,
        "handle_length_m": d.handle_length_m,
        "packages": d.part.packages_per_array(),
        "cost_class": format!("{:?}", d.part.cost_class),
        "band_rms_um": {
            "analytic": xyz_um(d.band_rms_8_12_m),
            "monte_carlo": d.monte_carlo.as_ref().map(|mc| xyz_um(mc.rms_8_12_m)),
            "monte_carlo_upper95": d.monte_carlo.as_ref().map(|mc| xyz_um(mc.upper95_8_12_m)),
            "monte_carlo_frame": "world frame of the drift-bounded estimator (EstimatorConfig::drift_bounded_default on the design; McSettings, monte_carlo)",
            "monte_carlo_runs": d.monte_carlo.as_ref().map(|mc| mc_json(mc, "drift-bounded (product default)")),
            "monte_carlo_paper_estimator": d.monte_carlo_paper_estimator.as_ref().map(|mc| mc_json(mc, "paper (eqs. 2-16 as printed, open loop); its attitude drift mixes the world axes, the instrument frame is the per-axis figure")),
            "analytic_6_16_hz": xyz_um(d.band_rms_6_16_m),
        },
        "bandwidth_hz": d.bandwidth_hz,
        "fmu_start_values": fmu_start_values(d),
        "tilt_deg": {
            "analytic_rms": d.tilt.rms_deg,
            "analytic_max": d.tilt.max_deg,
            "loop_hz": d.tilt.loop_hz,
            "analytic_source": "linear model of the drift-bounded loop (tremor_imu::drift::tilt_variance_at_rest via tremor_imu::design::DesignPoint::tilt_bound): RMS of the worst orientation with gravity along a body axis; max = the level exceeded with probability <= 5 % in a 60 s run after 10 s (Rayleigh union bound)",
            "simulated_max": d.tilt_sim.as_ref().map(|t| t.max_deg),
            "simulated_rms": d.tilt_sim.as_ref().map(|t| t.rms_deg),
            "simulated_per_orientation": d.tilt_sim.as_ref().map(|t| TILT_ORIENTATIONS.iter().zip(&t.per_orientation_deg).map(|(o, (mx, rms))| json!({"orientation": o.0, "max": mx, "rms": rms})).collect::<Vec<_>>()),
            "simulated_source": format!("drift-bounded estimator at rest, one {TILT_RUN_S} s run per orientation from the true state, tilt from {TILT_SETTLE_S} s (design::tilt_runs)"),
        },
        "meets": {
            "R-RES-E2E": m.resolution,
            "R-BW": m.bandwidth,
            "R-DRIFT-REST": m.tilt,
            "range >= 2 g": m.range,
            "all": m.all(),
        },
    })
}

/// Everything `cargo xtask design` computes.
pub struct Study {
    pub designs: Vec<Design>,
    pub paper: Design,
    pub pareto: Vec<usize>,
    /// The Pareto designs confirmed by Monte Carlo.
    pub candidates: Vec<usize>,
    pub recommended: Option<usize>,
    pub sweep_seconds: f64,
    pub mc_seconds: f64,
}

/// Monte Carlo candidates: the Pareto designs whose analytic figures meet every requirement,
/// cheapest, thinnest, shortest first; up to `max_mc` of them.
pub fn candidates(designs: &[Design], front: &[usize], max_mc: usize) -> Vec<usize> {
    let mut c: Vec<usize> = front.iter().copied().filter(|&i| designs[i].meets().all()).collect();
    c.sort_by(|&a, &b| {
        let k = |d: &Design| (d.cost_rank(), d.handle_diameter_m, d.handle_length_m, d.worst_8_12_m());
        k(&designs[a]).partial_cmp(&k(&designs[b])).expect("finite")
    });
    c.truncate(max_mc);
    c
}

/// Whether design `d` is inside the envelope of a recommendation.
fn in_envelope(d: &Design, c: &Constraints) -> bool {
    d.handle_diameter_m <= c.max_recommended_diameter_m + 1e-12
        && d.handle_length_m <= c.max_recommended_length_m + 1e-12
}

/// Ordering key of a recommendation: the cheapest, then the thinnest, then the one with the
/// most margin (lowest worst-axis upper 95 % bound).
fn recommendation_key(d: &Design) -> (u32, f64, f64) {
    (d.cost_rank(), d.handle_diameter_m, d.worst_upper95_m())
}

/// The recommended design among the confirmed `candidates`: within the envelope and meeting
/// everything on the Monte Carlo and the tilt runs, the least [`recommendation_key`].
pub fn recommend(designs: &[Design], candidates: &[usize], c: &Constraints) -> Option<usize> {
    candidates
        .iter()
        .copied()
        .filter(|&i| designs[i].monte_carlo.is_some() && designs[i].tilt_sim.is_some())
        .filter(|&i| designs[i].meets().all() && in_envelope(&designs[i], c))
        .min_by(|&a, &b| {
            recommendation_key(&designs[a])
                .partial_cmp(&recommendation_key(&designs[b]))
                .expect("finite")
        })
}

/// Monte Carlo and tilt runs of design number `index` (in place).
fn confirm(d: &mut Design, index: usize, mc: &McSettings) {
    d.monte_carlo = Some(monte_carlo(d, index, mc));
    d.tilt_sim = Some(tilt_runs(d, index, TILT_RUN_S));
}

/// Sweep, Pareto set, Monte Carlo and tilt runs of the candidates and of the paper's design,
/// recommendation, and the paper estimator's Monte Carlo of the paper's and the recommended
/// design.
pub fn study(c: &Constraints, mc: &McSettings, max_mc: usize) -> Study {
    let t0 = Instant::now();
    let mut designs = sweep(c);
    let sweep_seconds = t0.elapsed().as_secs_f64();
    let front = pareto(&designs);
    let candidates = candidates(&designs, &front, max_mc);
    let t1 = Instant::now();
    let mut paper = paper_design();
    // The paper's design gets twice the runs: it is the reference of every comparison.
    let paper_mc = McSettings {
        runs: 2 * mc.runs,
        ..*mc
    };
    paper.monte_carlo = Some(monte_carlo(&paper, PAPER_INDEX, &paper_mc));
    paper.monte_carlo_paper_estimator = Some(monte_carlo_with(
        &paper,
        &paper.point().paper_estimator_config(),
        PAPER_INDEX,
        &paper_mc,
    ));
    paper.tilt_sim = Some(tilt_runs(&paper, PAPER_INDEX, TILT_RUN_S));
    for &i in &candidates {
        confirm(&mut designs[i], i, mc);
    }
    let recommended = recommend(&designs, &candidates, c);
    if let Some(i) = recommended {
        let d = &designs[i];
        let m = monte_carlo_with(d, &d.point().paper_estimator_config(), i, mc);
        designs[i].monte_carlo_paper_estimator = Some(m);
    }
    let mc_seconds = t1.elapsed().as_secs_f64();
    Study {
        designs,
        paper,
        pareto: front,
        candidates,
        recommended,
        sweep_seconds,
        mc_seconds,
    }
}

/// The recommendation of [`study`] with the fewest Monte Carlo runs: candidates are confirmed
/// in order of (cost rank, handle diameter) groups, and the first group with a design that
/// meets everything within the envelope holds the recommendation (no later candidate can
/// have a smaller key; within the group the key's margin decides, as in [`recommend`]). Same
/// seeds as [`study`], so the same figures.
#[cfg_attr(not(test), allow(dead_code))]
pub fn recommended_lazily(c: &Constraints, mc: &McSettings, max_mc: usize) -> Option<Design> {
    let mut designs = sweep(c);
    let front = pareto(&designs);
    let cands = candidates(&designs, &front, max_mc);
    let mut group: Vec<usize> = Vec::new();
    let mut k = 0;
    while k < cands.len() {
        let key = |i: usize| (designs[i].cost_rank(), designs[i].handle_diameter_m);
        let g0 = key(cands[k]);
        group.clear();
        while k < cands.len() && key(cands[k]) == g0 {
            group.push(cands[k]);
            k += 1;
        }
        // Only designs inside the envelope can be recommended: confirm just those.
        group.retain(|&i| in_envelope(&designs[i], c));
        for &i in &group {
            confirm(&mut designs[i], i, mc);
        }
        if let Some(i) = recommend(&designs, &group, c) {
            return Some(designs.swap_remove(i));
        }
    }
    None
}

/// The checked-in recommended design (`verification/recommended_design.json`).
pub fn recommended_file() -> Result<DesignSpec> {
    let path = root().join(RECOMMENDED_FILE);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The design's spec, as the checked-in file holds it.
pub fn spec(d: &Design) -> DesignSpec {
    DesignSpec::of(&d.id, &d.point())
}

/// The JSON document.
pub fn study_json(s: &Study) -> Value {
    json!({
        "requirements": {
            "resolution_um_8_12_hz": RESOLUTION_M * 1e6,
            "bandwidth_hz": BANDWIDTH_HZ,
            "tilt_max_deg": TILT_MAX_DEG,
            "tilt_rms_deg": TILT_RMS_DEG,
        },
        "noise_rule": "per-sample variance N^2 B with B = sample rate (the paper's 3850 mm^2/s^4 = (200 ug)^2 x 1 kHz); tremor_imu::sensor::catalogue",
        "estimator": "drift-bounded, the product default (EstimatorConfig::drift_bounded_default with the design's sample period, geometry and fusion variances; tremor_imu::design::DesignPoint::estimator_config) at rest; linearised model tremor_imu::inband; Monte Carlo of short runs, see McSettings; the paper's open-loop estimator on the same runs for the paper's and the recommended design (band_rms_um.monte_carlo_paper_estimator)",
        "sweep": {"designs": s.designs.len(), "seconds": s.sweep_seconds, "pareto": s.pareto.len(), "monte_carlo_seconds": s.mc_seconds},
        "paper": design_json(&s.paper),
        "recommended": s.recommended.map(|i| s.designs[i].id.clone()),
        "recommended_file": RECOMMENDED_FILE,
        "pareto": s.pareto.iter().map(|&i| s.designs[i].id.clone()).collect::<Vec<_>>(),
        "monte_carlo_confirmed": s.candidates.iter().map(|&i| s.designs[i].id.clone()).collect::<Vec<_>>(),
        // The Monte Carlo-confirmed designs (every field of the schema), then the rest of the
        // Pareto set (analytic figures only).
        "designs": s.candidates.iter().map(|&i| design_json(&s.designs[i])).collect::<Vec<_>>(),
        "pareto_analytic_only": s.pareto.iter().filter(|i| !s.candidates.contains(i)).map(|&i| design_json(&s.designs[i])).collect::<Vec<_>>(),
        "per_sensor": CATALOGUE.iter().filter(|p| in_sweep(p)).map(|p| {
            let mine: Vec<&Design> = s.designs.iter().filter(|d| d.part.id == p.id).collect();
            json!({
                "sensor_id": p.id,
                "designs": mine.len(),
                "meeting_analytically": mine.iter().filter(|d| d.meets().all()).count(),
                "best_worst_axis_8_12_um": mine.iter().map(|d| d.worst_8_12_m() * 1e6).fold(f64::INFINITY, f64::min),
            })
        }).collect::<Vec<_>>(),
        "catalogue": CATALOGUE,
    })
}

fn svg_plot(s: &Study) -> String {
    let (w, h, m) = (720.0, 420.0, 50.0);
    let (xmin, xmax) = (5.0, 50.0);
    let (ymin, ymax) = (-2.0f64, 1.5f64); // log10 um
    let sx = |x: f64| m + (x - xmin) / (xmax - xmin) * (w - 2.0 * m);
    let sy = |y: f64| h - m - (y.max(1e-9).log10() - ymin) / (ymax - ymin) * (h - 2.0 * m);
    let colour = |c: CostClass| match c {
        CostClass::Consumer => "#2a7",
        CostClass::Industrial => "#27c",
        CostClass::Tactical => "#c52",
    };
    let mut out = format!("<svg xmlns='http://www.w3.org/2000/svg' width='{w}' height='{h}' font-size='11'>");
    out += &format!(
        "<rect x='{m}' y='{m}' width='{}' height='{}' fill='none' stroke='#999'/>",
        w - 2.0 * m,
        h - 2.0 * m
    );
    for e in [-2, -1, 0, 1] {
        let y = sy(10f64.powi(e));
        out += &format!(
            "<line x1='{m}' x2='{}' y1='{y}' y2='{y}' stroke='#eee'/><text x='5' y='{y}'>{} um</text>",
            w - m,
            10f64.powi(e)
        );
    }
    for x in [10.0, 20.0, 30.0, 40.0, 50.0] {
        out += &format!("<text x='{}' y='{}'>{x} mm</text>", sx(x) - 10.0, h - m + 15.0);
    }
    let y1 = sy(1.0);
    out += &format!(
        "<line x1='{m}' x2='{}' y1='{y1}' y2='{y1}' stroke='#c00' stroke-dasharray='4'/>",
        w - m
    );
    for &i in &s.pareto {
        let d = &s.designs[i];
        let y = d.monte_carlo.as_ref().map_or(d.worst_8_12_m(), |mc| {
            mc.upper95_8_12_m.iter().copied().fold(0.0, f64::max)
        });
        out += &format!(
            "<circle cx='{:.1}' cy='{:.1}' r='3' fill='{}'><title>{}</title></circle>",
            sx(d.handle_diameter_m * 1e3),
            sy(y * 1e6),
            colour(d.part.cost_class),
            d.id
        );
    }
    let p = &s.paper;
    let py = p.monte_carlo.as_ref().map_or(p.worst_8_12_m(), |mc| {
        mc.upper95_8_12_m.iter().copied().fold(0.0, f64::max)
    });
    out += &format!(
        "<rect x='{:.1}' y='{:.1}' width='8' height='8' fill='#000'><title>paper design</title></rect><text x='{:.1}' y='{:.1}'>paper</text>",
        sx(p.handle_diameter_m * 1e3) - 4.0,
        sy(py * 1e6) - 4.0,
        sx(p.handle_diameter_m * 1e3) + 6.0,
        sy(py * 1e6)
    );
    if let Some(i) = s.recommended {
        let d = &s.designs[i];
        let y = d
            .monte_carlo
            .as_ref()
            .map_or(0.0, |mc| mc.upper95_8_12_m.iter().copied().fold(0.0, f64::max));
        out += &format!(
            "<circle cx='{:.1}' cy='{:.1}' r='7' fill='none' stroke='#000' stroke-width='2'/><text x='{:.1}' y='{:.1}'>recommended</text>",
            sx(d.handle_diameter_m * 1e3),
            sy(y * 1e6),
            sx(d.handle_diameter_m * 1e3) + 9.0,
            sy(y * 1e6) + 4.0
        );
    }
    out += &format!(
        "<text x='{}' y='{}'>handle diameter</text><text x='{m}' y='{}'>worst-axis 8-12 Hz tip noise (Monte Carlo upper 95 %), Pareto set; green consumer, blue industrial, red tactical</text></svg>",
        w / 2.0 - 40.0,
        h - 10.0,
        m - 10.0
    );
    out
}

fn row(d: &Design) -> String {
    let um = |v: [f64; 3]| format!("{:.2} / {:.2} / {:.2}", v[0] * 1e6, v[1] * 1e6, v[2] * 1e6);
    let mc = d.monte_carlo.as_ref();
    let pe = d.monte_carlo_paper_estimator.as_ref();
    let sim = d
        .tilt_sim
        .as_ref()
        .map_or("-".into(), |t| format!("{:.3} / {:.3}", t.rms_deg, t.max_deg));
    format!(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.0}</td><td>{:.0} x {:.0}</td><td>{:.0}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1}</td><td>{:.3} / {:.3}</td><td>{}</td><td>{}</td></tr>",
        d.id,
        d.part.name,
        d.part.noise_density_ug_per_rthz,
        d.sample_rate_hz,
        d.handle_diameter_m * 1e3,
        d.handle_length_m * 1e3,
        d.geometry.tip_distance_m() * 1e3,
        um(d.band_rms_8_12_m),
        mc.map_or("-".into(), |m| um(m.rms_8_12_m)),
        mc.map_or("-".into(), |m| um(m.upper95_8_12_m)),
        pe.map_or("-".into(), |m| format!(
            "{} (world); {} (instrument frame)",
            um(m.upper95_8_12_m),
            um(m.instrument_upper95_8_12_m)
        )),
        um(d.band_rms_6_16_m),
        d.bandwidth_hz,
        d.tilt.rms_deg,
        d.tilt.max_deg,
        sim,
        if d.meets().all() { "yes" } else { "no" }
    )
}

/// The HTML page: Pareto plot, the paper's design against the recommended ones.
pub fn study_html(s: &Study) -> String {
    let mut best: Vec<&Design> = Vec::new();
    for class in [CostClass::Consumer, CostClass::Industrial, CostClass::Tactical] {
        // The thinnest Monte Carlo-confirmed design of the class, with the most margin.
        if let Some(&i) = s
            .candidates
            .iter()
            .filter(|&&i| s.designs[i].part.cost_class == class && s.designs[i].meets().all())
            .min_by(|&&a, &&b| {
                let k = |d: &Design| (d.handle_diameter_m, d.worst_upper95_m());
                k(&s.designs[a]).partial_cmp(&k(&s.designs[b])).expect("finite")
            })
        {
            best.push(&s.designs[i]);
        }
    }
    let rec = s.recommended.map(|i| &s.designs[i]);
    let head = "<tr><th>design</th><th>sensor</th><th>ug/rtHz</th><th>Hz</th><th>handle mm</th><th>l1 mm</th><th>analytic 8-12 Hz x/y/z um</th><th>MC</th><th>MC upper 95 %</th><th>MC upper 95 %, paper estimator</th><th>analytic 6-16 Hz</th><th>BW Hz</th><th>tilt rms/max deg, analytic</th><th>tilt rms/max deg, simulated</th><th>meets</th></tr>";
    let mut rows = row(&s.paper);
    if let Some(r) = rec {
        rows += &row(r);
    }
    for d in best {
        if rec.map(|r| r.id != d.id).unwrap_or(true) {
            rows += &row(d);
        }
    }
    format!(
        "<!doctype html><html><head><meta charset='utf-8'><title>TremorIMU design study</title><style>body{{font-family:sans-serif}}td,th{{border:1px solid #ccc;padding:2px 5px;font-size:12px}}table{{border-collapse:collapse}}</style></head><body>\
         <h1>Design study: sensor, geometry and tip distance for &lt; 1 um in 8-12 Hz</h1>\
         <p>{} designs swept in {:.2} s; {} on the Pareto front (noise, handle diameter, handle length, cost); Monte Carlo of the confirmed ones in {:.1} s. Recommended: <b>{}</b>.</p>\
         <p>Noise rule: per-sample variance N<sup>2</sup> B with B = sample rate, the paper's assumption (3850 mm<sup>2</sup>/s<sup>4</sup>). Estimator: the drift-bounded product default on each design. Tilt: analytic from the drift loop's linear model (worst orientation; max = 5 % exceedance level of a 60 s run), simulated by one 60 s run at rest per orientation (four orientations, from 10 s). Monte Carlo: 16 runs of 20 s at rest (the paper's design 32), world frame; the paper's open-loop estimator on the same runs for the paper's and the recommended design.</p>\
         {}<h2>The paper's design, the recommended one and the thinnest confirmed design of each cost class</h2><table>{head}{rows}</table></body></html>",
        s.designs.len(),
        s.sweep_seconds,
        s.pareto.len(),
        s.mc_seconds,
        rec.map_or("none".into(), |d| d.id.clone()),
        svg_plot(s)
    )
}

/// `cargo xtask design`: fails when the recommendation differs from the checked-in
/// [`RECOMMENDED_FILE`] (after writing the files, so that the difference can be read).
pub fn run() -> Result<()> {
    let s = study(&Constraints::default(), &McSettings::default(), 64);
    let dir = root().join("target").join("design");
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let json = serde_json::to_string_pretty(&study_json(&s)).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("designs.json"), json).map_err(|e| format!("cannot write designs.json: {e}"))?;
    std::fs::write(dir.join("designs.html"), study_html(&s)).map_err(|e| format!("cannot write designs.html: {e}"))?;
    eprintln!(
        "design: {} designs in {:.2} s, {} on the Pareto front, Monte Carlo {:.1} s; recommended {}",
        s.designs.len(),
        s.sweep_seconds,
        s.pareto.len(),
        s.mc_seconds,
        s.recommended.map_or("none".into(), |i| s.designs[i].id.clone())
    );
    let p = &s.paper;
    eprintln!(
        "paper: analytic {:?} um, Monte Carlo {:?} um (upper 95 % {:?})",
        p.band_rms_8_12_m.map(|x| x * 1e6),
        p.monte_carlo.as_ref().map(|m| m.rms_8_12_m.map(|x| x * 1e6)),
        p.monte_carlo.as_ref().map(|m| m.upper95_8_12_m.map(|x| x * 1e6))
    );
    eprintln!(
        "paper estimator on the same runs: paper design upper 95 % {:?} um (world), {:?} um (instrument frame)",
        p.monte_carlo_paper_estimator
            .as_ref()
            .map(|m| m.upper95_8_12_m.map(|x| x * 1e6)),
        p.monte_carlo_paper_estimator
            .as_ref()
            .map(|m| m.instrument_upper95_8_12_m.map(|x| x * 1e6))
    );
    eprintln!(
        "tilt (analytic rms / max; simulated rms / max, deg): paper {:.3} / {:.3}; {:?}",
        p.tilt.rms_deg,
        p.tilt.max_deg,
        p.tilt_sim.as_ref().map(|t| (t.rms_deg, t.max_deg))
    );
    if let Some(i) = s.recommended {
        let d = &s.designs[i];
        eprintln!(
            "recommended: analytic {:?} um, MC {:?} um (upper 95 % {:?}); paper estimator upper 95 % {:?} um (world), {:?} um (instrument); bandwidth {:.1} Hz; tilt analytic {:.3} / {:.3}, simulated {:?} deg",
            d.band_rms_8_12_m.map(|x| x * 1e6),
            d.monte_carlo.as_ref().map(|m| m.rms_8_12_m.map(|x| x * 1e6)),
            d.monte_carlo.as_ref().map(|m| m.upper95_8_12_m.map(|x| x * 1e6)),
            d.monte_carlo_paper_estimator
                .as_ref()
                .map(|m| m.upper95_8_12_m.map(|x| x * 1e6)),
            d.monte_carlo_paper_estimator
                .as_ref()
                .map(|m| m.instrument_upper95_8_12_m.map(|x| x * 1e6)),
            d.bandwidth_hz,
            d.tilt.rms_deg,
            d.tilt.max_deg,
            d.tilt_sim.as_ref().map(|t| (t.rms_deg, t.max_deg))
        );
    }
    eprintln!("wrote {}", dir.display());
    let file = recommended_file()?;
    let mine = s.recommended.map(|i| spec(&s.designs[i]));
    if !mine.as_ref().is_some_and(|m| m.agrees(&file)) {
        return Err(format!(
            "the study recommends {:?}, {RECOMMENDED_FILE} holds {file:?}: update the file (and the verification snapshots) or find why they differ",
            mine
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> Constraints {
        Constraints {
            handle_diameters_m: vec![20e-3, 45e-3],
            back_radius_fractions: vec![1.0],
            front_radius_fractions: vec![0.0, 1.0],
            axial_baselines_m: vec![60e-3, 120e-3],
            front_setbacks_m: vec![0.0],
            tip_overhangs_m: vec![50e-3],
            sample_rates_hz: vec![1000.0],
            ..Constraints::default()
        }
    }

    #[test]
    fn paper_design_analytic_agrees_with_its_monte_carlo() {
        let p = paper_design();
        let mc = monte_carlo(
            &p,
            PAPER_INDEX,
            &McSettings {
                runs: 32,
                ..McSettings::default()
            },
        );
        for a in 0..3 {
            let (an, m, hi) = (p.band_rms_8_12_m[a], mc.rms_8_12_m[a], mc.upper95_8_12_m[a]);
            let lo = m - (hi - m);
            eprintln!(
                "axis {a}: analytic {:.3} um, Monte Carlo {:.3} [{:.3}, {:.3}] um",
                an * 1e6,
                m * 1e6,
                lo * 1e6,
                hi * 1e6
            );
            assert!(
                an > lo && an < hi,
                "axis {a}: analytic {an} outside the Monte Carlo interval [{lo}, {hi}]"
            );
        }
        // The paper's design misses the resolution goal by its own model.
        assert!(p.worst_8_12_m() > 2.0 * RESOLUTION_M);
    }

    #[test]
    fn sweep_is_deterministic_and_the_json_has_the_schema() {
        let c = small();
        let a = study(
            &c,
            &McSettings {
                runs: 8,
                duration_s: 12.0,
                discard_s: 5.0,
            },
            2,
        );
        let b = study(
            &c,
            &McSettings {
                runs: 8,
                duration_s: 12.0,
                discard_s: 5.0,
            },
            2,
        );
        let (ja, jb) = (study_json(&a), study_json(&b));
        assert_eq!(ja["designs"], jb["designs"]);
        assert_eq!(ja["paper"], jb["paper"]);
        assert!(!a.pareto.is_empty());
        check_schema(&ja, a.candidates.len());
        // Every Pareto design is undominated in the full set.
        for &i in &a.pareto {
            let di = &a.designs[i];
            assert!(!a.designs.iter().any(|o| o.worst_8_12_m() < di.worst_8_12_m()
                && o.handle_diameter_m <= di.handle_diameter_m
                && o.handle_length_m <= di.handle_length_m
                && o.cost_rank() <= di.cost_rank()));
        }
    }

    /// Every field of issue 14's schema, on the paper's design and every design of `designs`:
    /// `id`, `sensor`, `noise_density_ug_per_rthz`, `sample_rate_hz`, `positions_m` (three
    /// positions), `tip_m`, `band_rms_um` with `analytic`, `monte_carlo` and
    /// `monte_carlo_upper95` (each x, y, z), `meets`; the top level names `recommended`, a
    /// design of `designs` (or null when none qualifies).
    fn check_schema(j: &Value, confirmed: usize) {
        let designs = j["designs"].as_array().expect("designs is an array");
        assert_eq!(designs.len(), confirmed);
        for d in std::iter::once(&j["paper"]).chain(designs) {
            assert!(d["id"].is_string() && d["sensor"].is_string(), "{}", d["id"]);
            assert!(d["noise_density_ug_per_rthz"].as_f64().is_some_and(|x| x > 0.0));
            assert!(d["sample_rate_hz"].as_f64().is_some_and(|x| x > 0.0));
            let pos = d["positions_m"].as_array().expect("positions_m");
            assert_eq!(pos.len(), 3);
            for p in pos.iter().chain(std::iter::once(&d["tip_m"])) {
                let p = p.as_array().expect("a position");
                assert!(p.len() == 3 && p.iter().all(|x| x.is_f64()), "{p:?}");
            }
            for k in ["analytic", "monte_carlo", "monte_carlo_upper95"] {
                for a in ["x", "y", "z"] {
                    assert!(
                        d["band_rms_um"][k][a].as_f64().is_some_and(|x| x > 0.0),
                        "{}: {k}.{a}",
                        d["id"]
                    );
                }
            }
            for k in ["R-RES-E2E", "R-BW", "R-DRIFT-REST", "all"] {
                assert!(d["meets"][k].is_boolean(), "{}: meets.{k}", d["id"]);
            }
            assert!(d["tilt_deg"]["simulated_max"].is_f64() && d["tilt_deg"]["analytic_rms"].is_f64());
        }
        let rec = j.get("recommended").expect("top-level recommended");
        if let Some(id) = rec.as_str() {
            assert!(
                designs.iter().any(|d| d["id"] == id),
                "recommended {id} is not a design"
            );
        } else {
            assert!(rec.is_null());
        }
    }

    /// The checked-in recommended design is the study's: the full sweep, its Monte Carlo
    /// candidates confirmed group by group until the recommendation is found (the same rule and
    /// seeds as `cargo xtask design`, which checks the same against the file).
    #[test]
    fn the_checked_in_recommended_design_is_the_studys() {
        let file = recommended_file().unwrap();
        let d = recommended_lazily(&Constraints::default(), &McSettings::default(), 64).expect("a recommendation");
        assert!(spec(&d).agrees(&file), "study {:?}, file {file:?}", spec(&d));
        let m = d.meets();
        assert!(m.all(), "{m:?}");
        // The file's design, rebuilt by the core library, is the study's design point.
        let p = file.point().unwrap();
        assert_eq!((p.part.id, p.sample_rate_hz), (d.part.id, d.sample_rate_hz));
        assert!((p.geometry.p_d_inv() - d.geometry.p_d_inv()).norm() < 1e-6 * d.geometry.p_d_inv().norm());
    }

    #[test]
    fn fmu_start_values_name_the_tremor_imu_variables() {
        let xml = std::fs::read_to_string(root().join("modelDescription/fmi2/TremorImu.xml")).unwrap();
        let d = paper_design();
        let m = fmu_start_values(&d);
        assert!(m.len() > 20);
        for name in m.keys() {
            assert!(
                xml.contains(&format!("name=\"{name}\"")),
                "{name} is not a TremorImu variable"
            );
        }
        // The paper's design is the FMU's default: the paper's noise density and T = 1 ms.
        assert_eq!(m["sample_period"], json!(1e-3));
        let n = m["sensor.noise_density"].as_f64().unwrap();
        assert!((n / tremor_imu::sensor::ADXL202E_NOISE_DENSITY_MPS2_PER_RTHZ - 1.0).abs() < 1e-12);
    }

    #[test]
    fn band_power_of_white_noise_is_its_density_times_the_band() {
        // White noise of unit variance per sample from the sensor model, channel a1x.
        let params = tremor_imu::sensor::AccelParams {
            noise_density_mps2_per_rthz: 1e-3f64.sqrt(),
            ..tremor_imu::sensor::AccelParams::ideal()
        };
        let mut arr = AccelerometerArray::new(params, 1e-3, 7).unwrap();
        let zero = [nalgebra::Vector3::zeros(); 3];
        let x: Vec<f64> = (0..200_000).map(|_| arr.sample(&zero)[0]).collect();
        // Unit variance at T = 1 ms: one-sided density 2e-3 /Hz, so 8e-3 over 4 Hz.
        let p = band_power(&x, 1e-3, 8.0, 12.0);
        assert!((p / 8e-3 - 1.0).abs() < 0.05, "{p}");
    }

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
