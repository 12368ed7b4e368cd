//! The design Monte Carlo ([`monte_carlo`]): runs at rest through an estimator on the sensor
//! model of the design's part, the 8-12 Hz band power of the tip output per run, and its mean
//! and upper 95 % bound over the runs; the tilt runs at rest on calibrated units of the part
//! with a warm-up ([`tilt_runs`]).

use super::TILT_SETTLE_S;
use super::bias::{BIAS_UNITS, calibrated_unit, warm_up_k};
use super::candidate::Design;
use super::results::{McResult, TiltSim};
use crate::estimator::{AllAccelerometerEstimator, EstimatorConfig};
use crate::kinematics::{BodyState, specific_forces};
use crate::lanes::{F64x4, LANES, lane3, pack_readings};
use crate::numerics::{band_power, t95_cornish_fisher};
use crate::sensor::AccelerometerArray;
use nalgebra::UnitQuaternion;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Seed base of the design Monte Carlo; run `r` of design number `i` is seeded
/// `SEED_DESIGN_MC + (i << 20) + r`.
pub const SEED_DESIGN_MC: u64 = 0xD351_0000_0000;
/// Step of the warm-up in the tilt runs, s.
pub const WARM_UP_STEP_S: f64 = 0.01;
/// Seed base of the tilt runs; orientation `o` of design number `i` is seeded
/// `SEED_DESIGN_TILT + (i << 4) + o`.
pub const SEED_DESIGN_TILT: u64 = 0xD352_0000_0000;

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
        hi[a] = (m + t95_cornish_fisher(n - 1.0) * (var / n).sqrt()).sqrt();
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

/// The orientations of R-DRIFT-REST (verification/src/requirements/drift/native.rs): (name, roll, pitch,
/// yaw), rad.
pub const TILT_ORIENTATIONS: [(&str, f64, f64, f64); 4] = [
    ("Z_B up", 0.0, 0.0, 0.0),
    ("Z_B horizontal", std::f64::consts::FRAC_PI_2, 0.0, 0.0),
    ("Z_B at 45 deg", 0.0, std::f64::consts::FRAC_PI_4, 0.3),
    ("Z_B down", PI, 0.0, 0.0),
];

/// The tilt runs of design number `index` ([`TiltSim`]); `duration_s` normally
/// [`TILT_RUN_S`](super::TILT_RUN_S): per orientation of [`TILT_ORIENTATIONS`], the units
/// [`BIAS_UNITS`] of the design's part ([`Part::datasheet_params`](crate::sensor::catalogue::Part::datasheet_params)),
/// calibrated at turn-on ([`calibrated_unit`]) and warming by `temperature_change_k` over the
/// run ([`warm_up_k`], [`AccelerometerArray::set_temperature_offset`] every [`WARM_UP_STEP_S`]), one per lane
/// of one four-lane estimator, the product default started from the true state. Unit lane `l`
/// of orientation `o` is seeded `SEED_DESIGN_TILT + (index << 4) + 4 o + l`.
pub fn tilt_runs(d: &Design, index: usize, duration_s: f64, temperature_change_k: f64) -> TiltSim {
    let per_unit: Vec<[(f64, f64); LANES]> = (0..TILT_ORIENTATIONS.len())
        .into_par_iter()
        .map(|o| tilt_run_units(d, index, o, duration_s, temperature_change_k))
        .collect();
    // NaN propagates into the max (f64::max would drop it).
    let nan_max = |a: f64, b: f64| if b.is_nan() || b > a { b } else { a };
    let per: Vec<(f64, f64)> = per_unit
        .iter()
        .map(|u| {
            u.iter()
                .fold((0.0, 0.0), |(m, r), &(a, b)| (nan_max(m, a), nan_max(r, b)))
        })
        .collect();
    let worst = |f: fn(&(f64, f64)) -> f64| per.iter().map(f).fold(0.0, nan_max);
    TiltSim {
        max_deg: worst(|p| p.0),
        rms_deg: worst(|p| p.1),
        per_orientation_deg: per,
        units: BIAS_UNITS.to_vec(),
        per_unit_deg: per_unit.iter().map(|u| u.to_vec()).collect(),
        temperature_change_k,
    }
}

/// The four units of [`tilt_runs`] in orientation `o`: (max, RMS) tilt per unit, deg.
fn tilt_run_units(d: &Design, index: usize, o: usize, duration_s: f64, dt_k: f64) -> [(f64, f64); LANES] {
    let (_, r, p, y) = TILT_ORIENTATIONS[o];
    let q = UnitQuaternion::from_euler_angles(r, p, y);
    let state = BodyState::at_rest(q);
    let cfg = crate::analysis::known_state(&d.config(), &state);
    let t = cfg.sample_period_s;
    let f = specific_forces(&cfg.geometry, &state);
    let mut arrays: [AccelerometerArray; LANES] = std::array::from_fn(|l| {
        let seed = SEED_DESIGN_TILT + ((index as u64) << 4) + (LANES * o + l) as u64;
        AccelerometerArray::new(calibrated_unit(d.part, BIAS_UNITS[l]), t, seed).expect("a valid part")
    });
    let mut est = AllAccelerometerEstimator::<F64x4>::new_lanes(cfg).expect("a valid design");
    let up = q.inverse_transform_vector(&nalgebra::Vector3::z());
    let (n, settle) = ((duration_s / t).round() as usize, (TILT_SETTLE_S / t).round() as usize);
    let (mut max, mut sq) = ([0.0f64; LANES], [0.0; LANES]);
    // The temperature is set every WARM_UP_STEP_S, piecewise constant: within dT T_w / tau_w
    // of the warm-up (8e-4 K at 5 K, 10 ms, 60 s: 8e-7 m/s^2 at the ADXL355's 1e-4/K x 1 g).
    // Set every sample, rebuilding the sensor rows took about 40 % of the run.
    let stride = ((WARM_UP_STEP_S / t).round() as usize).max(1);
    for k in 0..n {
        if k % stride == 0 {
            let warm = warm_up_k(dt_k, k as f64 * t);
            for a in arrays.iter_mut() {
                a.set_temperature_offset(warm).expect("a finite temperature");
            }
        }
        let readings = std::array::from_fn(|l| arrays[l].sample(&f));
        let e = est.step_simd(&pack_readings(&readings));
        if k >= settle {
            let z = e.attitude_wb.inverse_transform_vector(&nalgebra::Vector3::z());
            for l in 0..LANES {
                let a = lane3(&z, l).angle(&up).to_degrees();
                max[l] = if a.is_nan() || a > max[l] { a } else { max[l] };
                sq[l] += a * a;
            }
        }
    }
    std::array::from_fn(|l| (max[l], (sq[l] / (n - settle) as f64).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{PAPER_INDEX, RESOLUTION_M, paper_design};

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
}
