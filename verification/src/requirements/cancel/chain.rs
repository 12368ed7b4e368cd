//! The tremor-cancellation chain of R-CANCEL, natively: true motion -> sensor model -> 6A
//! estimator (drift-bounded, the product default) -> the product canceller (the adaptive Wiener
//! predictor, supervised) on the instrument-frame tremor output -> tip manipulator in {B}. The manipulator moves the tip relative to the
//! handle, so the IMU on the handle does not see it: the chain is feed-forward, and the FMU
//! chain can be run stage by stage with recorded signals (`fmu_cancel`).
//!
//! Sample schedule: the actuator displacement `m_j` is the tip offset at `t_j = j T`; the
//! command computed at row `j` is held over `[t_j, t_(j+1)]`, so `m_(j+1)` is the actuator after
//! it. Row `j` of the estimator takes the readings of sample `j - delay` (clamped at 0):
//! `delay` = 0 is the native chain, 1 the FMU schedule (FMPy's calling sequence: sample `k >= 1`
//! of an FMU sees the inputs of `(k - 1) T`, and sample 0 and 1 both see row 0), which the
//! canceller's lead makes up for by one more sample. The tip's tremor with cancellation is
//! `tremor_w(t_j) + R_WB(t_j) m_j`.

use crate::numerics::signal::Welch;
use crate::numerics::stats::sqrt_floor0;
use crate::run::scenario::T_S;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::cmp::Ordering::{Equal, Less};
use tremor_imu::analysis::known_state;
use tremor_imu::estimator::{AllAccelerometerEstimator, EstimatorConfig};
use tremor_imu::filter::{BandPass, BandPassState};
use tremor_imu::inband::InbandModel;
use tremor_imu::kinematics::{BodyState, Trajectory, Tremor, specific_forces};
use tremor_imu::manipulator::{Manipulator, ManipulatorConfig};
use tremor_imu::sensor::catalogue::{self, DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE};
use tremor_imu::sensor::{AccelParams, AccelerometerArray};
use tremor_imu::tremor::{Canceller, CancellerConfig};

/// The band the attenuation is measured in (RRT98's 6-16 Hz).
pub const BAND_HZ: [f64; 2] = [6.0, 16.0];
/// Convergence allowance: figures from here on.
pub const SETTLE_S: f64 = 10.0;
/// Length of a run.
pub const DURATION_S: f64 = 30.0;
/// Seed of the sensor noise.
pub const SEED_CANCEL: u64 = 0xCA9C_E100;
/// Welch segment of the band figures and the spectrum.
pub const SEGMENT: usize = 4096;
/// Settling band of the frequency estimate: 5 % of the true frequency.
pub const SETTLING_FRACTION: f64 = 0.05;

/// The sensor presets of R-CANCEL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sensor {
    /// The paper's ADXL-202E (`AccelParams::adxl202e_paper`).
    Paper,
    /// The catalogue's ADXL355 at 1 kHz (the design study's recommended part), paper geometry.
    Adxl355,
    /// Noise-free readings (the estimator's systematic error alone).
    Ideal,
}

impl Sensor {
    pub const ALL: [Sensor; 3] = [Sensor::Paper, Sensor::Adxl355, Sensor::Ideal];

    pub fn key(self) -> &'static str {
        match self {
            Sensor::Paper => "paper",
            Sensor::Adxl355 => "adxl355",
            Sensor::Ideal => "ideal",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Sensor::Paper => "ADXL-202E (paper)",
            Sensor::Adxl355 => "ADXL355",
            Sensor::Ideal => "noise-free",
        }
    }

    fn part() -> &'static catalogue::Part {
        catalogue::part("adxl355").expect("the catalogue has the ADXL355")
    }

    /// The sensor model.
    pub fn params(self) -> AccelParams {
        let fs = 1.0 / T_S;
        match self {
            Sensor::Paper => AccelParams::adxl202e_paper(),
            Sensor::Adxl355 => Self::part().accel_params(fs, fs * DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE),
            Sensor::Ideal => AccelParams::ideal(),
        }
    }

    /// The drift-bounded estimator with this preset's per-sample variance (the fusion weights
    /// and the loop's per-axis scales depend only on ratios, so this is for the record).
    pub fn estimator(self) -> EstimatorConfig {
        let mut c = EstimatorConfig::drift_bounded_default();
        if self == Sensor::Adxl355 {
            let fs = 1.0 / T_S;
            c.channel_noise_variance_mps2_sq =
                [Self::part().per_sample_variance_mps2_sq(fs * DEFAULT_NOISE_BANDWIDTH_PER_SAMPLE_RATE); 6];
        }
        c
    }

    /// The index in [`Sensor::ALL`] of the preset whose key is a dot-separated component of
    /// the figure id `id`.
    pub fn position_in_id(id: &str) -> Option<usize> {
        Self::ALL.iter().position(|s| id.split('.').any(|c| c == s.key()))
    }

    /// The scale of the canceller's input noise model for this preset, the estimator FMU's
    /// `cancel.noise_scale`: 1, the in-band floor of the estimator's channel variances; 0 for the
    /// noise-free sensor, whose readings carry none (the estimator's variances are then only
    /// the fusion weights of [`Sensor::estimator`]).
    pub fn canceller_noise_scale(self) -> f64 {
        match self {
            Sensor::Ideal => 0.0,
            Sensor::Paper | Sensor::Adxl355 => 1.0,
        }
    }
}

/// What drives the canceller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// The estimator's instrument-frame tremor output `tremor_tip_displacement_b`.
    Estimator,
    /// A perfect estimate: the true tip tremor in the true {B} through the same band-pass.
    Truth,
}

/// A motion: the body state and the true tip tremor in {W} at `t`.
pub type Motion<'a> = &'a (dyn Fn(f64) -> (BodyState, Vector3<f64>) + Sync);

/// The tremor scenario with voluntary motion (`Tremor::paper_default`).
pub fn tremor_motion(t: f64) -> (BodyState, Vector3<f64>) {
    let traj = Tremor::paper_default();
    let tip = EstimatorConfig::paper_default().geometry.tip();
    (traj.state(t), traj.tip_tremor_w_m(&tip, t))
}

/// One run's configuration.
#[derive(Clone, Copy, Debug)]
pub struct ChainConfig {
    pub sensor: Sensor,
    pub input: Input,
    /// Samples of delay between the readings and the estimator (0 native, 1 FMU schedule).
    pub delay: usize,
    /// The canceller's lead, s.
    pub lead_s: f64,
    pub seed: u64,
    pub duration_s: f64,
    /// Corrupt the canceller's input ([`corrupt`]): bad readings as the canceller sees them.
    pub bad_input: bool,
}

/// The bad samples of a run with [`ChainConfig::bad_input`]: every 211th row all three
/// components NaN, the next row X infinite, the one after Y 0.5 m (beyond any plausible
/// tremor), 1.4 % of the rows.
pub fn corrupt(j: usize, mut y: Vector3<f64>) -> Vector3<f64> {
    match j % 211 {
        0 => y = Vector3::repeat(f64::NAN),
        1 => y.x = f64::INFINITY,
        2 => y.y = 0.5,
        _ => {}
    }
    y
}

impl ChainConfig {
    /// The native chain: lead = the manipulator's group delay.
    pub fn native(sensor: Sensor, input: Input) -> Self {
        ChainConfig {
            sensor,
            input,
            delay: 0,
            lead_s: manipulator().group_delay_s(),
            seed: SEED_CANCEL,
            duration_s: DURATION_S,
            bad_input: false,
        }
    }

    /// The FMU schedule: one sample of delay before the estimator, made up by the lead.
    pub fn fmu(sensor: Sensor) -> Self {
        ChainConfig {
            delay: 1,
            lead_s: manipulator().group_delay_s() + T_S,
            ..Self::native(sensor, Input::Estimator)
        }
    }
}

/// The manipulator of R-CANCEL (Micron's stage as the issue states it).
pub fn manipulator() -> ManipulatorConfig {
    ManipulatorConfig::micron_default(T_S)
}

/// The canceller of R-CANCEL with lead `lead_s`: what the estimator FMU ships
/// (`CancellerConfig::product_default`, the supervised Wiener predictor), told the in-band
/// noise floor of the run's estimator `est` at 10 Hz times
/// [`Sensor::canceller_noise_scale`], as the FMU's `cancel.noise_scale` scales it
/// (`tremor-imu-fmu` `models::cancel::config`). The floor depends on the estimator's initial
/// attitude, as the FMU's does.
pub fn canceller_config(sensor: Sensor, est: &EstimatorConfig, lead_s: f64) -> CancellerConfig {
    let mut c = CancellerConfig::product_default(T_S, lead_s);
    let scale = sensor.canceller_noise_scale();
    if scale > 0.0 {
        c.noise_density_m2_per_hz = InbandModel::new(est, est.channel_noise_variance_mps2_sq)
            .expect("valid in-band model")
            .psd_m2_per_hz(10.0)
            .map(|d| d * scale);
    }
    c
}

/// Per row `j` of a run.
#[derive(Clone, Debug, Default)]
pub struct ChainOutput {
    /// The readings of each sample (what the FMU estimator is fed, row j = sample j).
    pub readings: Vec<tremor_imu::Readings>,
    /// The body state at `t_j`.
    pub body: Vec<BodyState>,
    /// True tip tremor at `t_j`, {W}.
    pub tremor_w: Vec<Vector3<f64>>,
    /// Actuator displacement `m_j` in {B} (canceller) and `R_WB(t_j) m_j`.
    pub actuator_b: Vec<Vector3<f64>>,
    pub actuator_w: Vec<Vector3<f64>>,
    /// The same with the band-pass output used directly as the command, {W}.
    pub direct_w: Vec<Vector3<f64>>,
    /// Command of row j, {B}.
    pub command_b: Vec<Vector3<f64>>,
    /// Zero-phase estimate of row j (at the time of its input sample) and the true tremor in
    /// the true {B} at that time.
    pub estimate_b: Vec<Vector3<f64>>,
    pub truth_b: Vec<Vector3<f64>>,
    pub frequency_hz: Vec<Vector3<f64>>,
    pub amplitude_m: Vec<Vector3<f64>>,
    /// What drove the canceller at row j (the estimator's `tremor_tip_displacement_b`, or
    /// the band-passed truth), {B}.
    pub band_b: Vec<Vector3<f64>>,
    /// The supervisor's gain of row j.
    pub gain: Vec<Vector3<f64>>,
}

impl ChainOutput {
    /// The tip's tremor with cancellation at `t_j`, {W}.
    pub fn residual_w(&self) -> Vec<Vector3<f64>> {
        self.tremor_w.iter().zip(&self.actuator_w).map(|(a, b)| a + b).collect()
    }

    /// The same with the band-pass output as the command.
    pub fn direct_residual_w(&self) -> Vec<Vector3<f64>> {
        self.tremor_w.iter().zip(&self.direct_w).map(|(a, b)| a + b).collect()
    }
}

/// The estimator's initial attitude from the true one, normalised as the FMU normalises its
/// `estimator.initial.attitude_wb` (so that the native chain and the FMU start from the same bits).
pub fn initial_attitude(s0: &BodyState) -> UnitQuaternion<f64> {
    let q = s0.attitude_wb.quaternion();
    UnitQuaternion::from_quaternion(Quaternion::new(q.w, q.i, q.j, q.k))
}

/// Run the chain on `motion`.
pub fn run(cfg: &ChainConfig, motion: Motion) -> ChainOutput {
    let (s0, _) = motion(0.0);
    let mut ecfg = known_state(&cfg.sensor.estimator(), &s0);
    ecfg.initial.attitude_wb = initial_attitude(&s0);
    let geo = ecfg.geometry;
    let mut est = AllAccelerometerEstimator::new(ecfg).expect("valid estimator");
    let mut sensor = AccelerometerArray::new(cfg.sensor.params(), T_S, cfg.seed).expect("valid sensor");
    let mut canc =
        Canceller::new(canceller_config(cfg.sensor, &ecfg, cfg.lead_s), &ecfg.band_pass).expect("valid canceller");
    let mut man = Manipulator::new(manipulator()).expect("valid manipulator");
    let mut direct = Manipulator::new(manipulator()).expect("valid manipulator");
    let bp = BandPass::new(&ecfg.band_pass, T_S);
    let mut truth_band: [BandPassState; 3] = Default::default();
    let n = (cfg.duration_s / T_S).round() as usize;
    let mut o = ChainOutput::default();
    for j in 0..n {
        let t = j as f64 * T_S;
        let (s, tremor) = motion(t);
        let q = s.attitude_wb;
        o.actuator_b.push(man.state().displacement_b_m);
        o.actuator_w.push(q * man.state().displacement_b_m);
        o.direct_w.push(q * direct.state().displacement_b_m);
        o.tremor_w.push(tremor);
        o.readings.push(sensor.sample(&specific_forces(&geo, &s)));
        o.body.push(s);
        let i = j.saturating_sub(cfg.delay);
        let e = est.step(&o.readings[i]);
        let (si, ti) = (&o.body[i], o.tremor_w[i]);
        let truth_b = si.attitude_wb.inverse_transform_vector(&ti);
        let band = match cfg.input {
            Input::Estimator => e.tremor_tip_displacement_b_m,
            Input::Truth => Vector3::from_fn(|k, _| bp.run(&mut truth_band[k], truth_b[k])),
        };
        let out = canc.step(&if cfg.bad_input { corrupt(j, band) } else { band });
        man.step(&out.command_m);
        direct.step(&(-band));
        o.command_b.push(out.command_m);
        o.estimate_b.push(out.tremor_now_m);
        o.truth_b.push(truth_b);
        o.frequency_hz.push(out.frequency_hz);
        o.amplitude_m.push(out.amplitude_m);
        o.band_b.push(band);
        o.gain.push(out.gain);
    }
    o
}

/// Welch PSD per axis of `x[from..]`, and the one of the 3-D total (sum over axes).
pub fn psd3(x: &[Vector3<f64>], from: usize) -> ([Vec<f64>; 3], Vec<f64>) {
    let w = Welch {
        segment: SEGMENT,
        t_s: T_S,
    };
    let axes: [Vec<f64>; 3] = std::array::from_fn(|a| w.psd(&x[from..].iter().map(|v| v[a]).collect::<Vec<_>>()));
    let total = (0..axes[0].len()).map(|k| axes.iter().map(|p| p[k]).sum()).collect();
    (axes, total)
}

/// RMS in [`BAND_HZ`] of the 3-D motion `x[from..]` (the square root of the sum over axes of
/// the band power), m.
pub fn band_rms3(x: &[Vector3<f64>], from: usize) -> f64 {
    let w = Welch {
        segment: SEGMENT,
        t_s: T_S,
    };
    let (_, total) = psd3(x, from);
    sqrt_floor0(w.band_power(&total, BAND_HZ[0], BAND_HZ[1]))
}

/// RMS in [`BAND_HZ`] of one axis `a` of `x[from..]`, m.
pub fn band_rms_axis(x: &[Vector3<f64>], from: usize, a: usize) -> f64 {
    let w = Welch {
        segment: SEGMENT,
        t_s: T_S,
    };
    let p = w.psd(&x[from..].iter().map(|v| v[a]).collect::<Vec<_>>());
    sqrt_floor0(w.band_power(&p, BAND_HZ[0], BAND_HZ[1]))
}

/// Attenuation `20 log10(without / with)`, dB.
pub fn attenuation_db(without: f64, with: f64) -> f64 {
    20.0 * (without / with).log10()
}

/// Settling time of `f[from..]` on axis `a` to within [`SETTLING_FRACTION`] of `f_true`: the
/// time of the first sample after which every sample stays in the band (s from `from`; the
/// run's length when it never settles, NaN for an empty record).
pub fn settling_time_s(f: &[Vector3<f64>], from: usize, a: usize, f_true: f64) -> f64 {
    let tol = SETTLING_FRACTION * f_true;
    let x = &f[from..];
    if x.is_empty() {
        return f64::NAN;
    }
    // Outside the band, or NaN.
    let inside = |v: &Vector3<f64>| matches!((v[a] - f_true).abs().partial_cmp(&tol), Some(Less | Equal));
    let last_out = x.iter().rposition(|v| !inside(v));
    match last_out {
        None => 0.0,
        Some(k) => (k + 1) as f64 * T_S,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A perfect estimate through the chain removes more than 20 dB (the core library's own
    /// closed-chain test measures 26.8 dB with voluntary motion), and the band-pass output used
    /// directly removes 3-6 dB (|1 - H A| at 8.5-11.5 Hz).
    #[test]
    fn perfect_estimate_and_direct_band_pass() {
        let r = run(&ChainConfig::native(Sensor::Ideal, Input::Truth), &tremor_motion);
        let from = (SETTLE_S / T_S) as usize;
        let tr = band_rms3(&r.tremor_w, from);
        let a = attenuation_db(tr, band_rms3(&r.residual_w(), from));
        let d = attenuation_db(tr, band_rms3(&r.direct_residual_w(), from));
        assert!(a > 20.0, "{a} dB");
        assert!((3.0..6.0).contains(&d), "{d} dB");
    }

    #[test]
    fn settling_time_finds_the_last_excursion() {
        let f: Vec<Vector3<f64>> = (0..100)
            .map(|k| Vector3::repeat(if k < 40 { 8.0 } else { 10.0 }))
            .collect();
        assert!((settling_time_s(&f, 0, 0, 10.0) - 40.0 * T_S).abs() < 1e-12);
        assert_eq!(settling_time_s(&f, 50, 0, 10.0), 0.0);
    }

    /// The figures of R-CANCEL, printed (`cargo test --release -p verification --lib
    /// cancel::tests::experiment -- --ignored --nocapture`).
    #[test]
    #[ignore]
    fn experiment() {
        let from = (SETTLE_S / T_S) as usize;
        for (s, i) in [
            (Sensor::Paper, Input::Estimator),
            (Sensor::Adxl355, Input::Estimator),
            (Sensor::Ideal, Input::Estimator),
            (Sensor::Ideal, Input::Truth),
        ] {
            for cfg in [ChainConfig::native(s, i), ChainConfig::fmu(s)] {
                let r = run(&cfg, &tremor_motion);
                let tr = band_rms3(&r.tremor_w, from);
                let res = band_rms3(&r.residual_w(), from);
                let d = band_rms3(&r.direct_residual_w(), from);
                let f = r.frequency_hz.last().unwrap();
                eprintln!(
                    "{s:?} {i:?} delay {}: tremor {:.2} um residual {:.2} um ({:.2} dB), direct {:.2} dB, f {:.2?}, settle x {:.2} y {:.2} z {:.2}",
                    cfg.delay,
                    tr * 1e6,
                    res * 1e6,
                    attenuation_db(tr, res),
                    attenuation_db(tr, d),
                    f,
                    settling_time_s(&r.frequency_hz, 0, 0, 10.0),
                    settling_time_s(&r.frequency_hz, 0, 1, 9.0),
                    settling_time_s(&r.frequency_hz, 0, 2, 11.5),
                );
            }
        }
    }
}
