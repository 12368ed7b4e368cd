//! `MotionSource`: no inputs; the true rigid-body kinematics of a scenario out, named as
//! `TremorImu`'s inputs so that a system connects them one to one, plus the truth to score the
//! estimate against: the tip displacement since the start and its tremor band.
//!
//! The trajectories are the core library's analytic generators (`tremor_imu::kinematics`).

use super::motion_scenarios::{self as extra, ExtraVrs};
use super::{Model, ModelInfo, set_vec3};
use crate::variables::{Causality::*, Scalar, TableBuilder, Variable};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tremor_imu::DEFAULT_SAMPLE_PERIOD_S;
use tremor_imu::filter::{BandPass, BandPassConfig, BandPassState};
use tremor_imu::geometry::DEFAULT_TIP_DISTANCE_M;
use tremor_imu::kinematics::{
    AnyTrajectory, BodyState, Chirp, PAPER_TREMOR_FREQUENCY_HZ, Rest, Sine, SweepMotion, Trajectory, Tremor, Waveform,
};
use tremor_imu::numerics::splitmix64_next;

pub const INFO: ModelInfo = ModelInfo {
    identifier: "MotionSource",
    description: "True motion of a hand-held instrument (rest, physiological tremor with or without \
                  voluntary motion, sine, chirp, stochastic narrowband tremor, a replayed recording; \
                  optional vibration): the body kinematics TremorImu takes, and the true tool-tip \
                  displacement and tremor to score the estimate against",
    build,
};

/// The scenarios, the values of the Integer parameter `scenario` (an Integer rather than an
/// Enumeration: ecos and libcosim skip Enumeration parameters).
pub const SCENARIOS: [(i64, &str); 8] = [
    (0, "rest, level (Z_B up)"),
    (
        1,
        "physiological tremor on voluntary motion (Tremor::paper: 50 um p-p at the tip at 10 Hz, \
         voluntary motion of millimetres and degrees below 1 Hz)",
    ),
    (2, "the same tremor without voluntary motion"),
    (
        3,
        "sine at sine.frequency: translation along X_W by sweep.translation_amplitude and rotation \
         about Y_B by sweep.rotation_amplitude",
    ),
    (
        4,
        "logarithmic chirp from chirp.start_frequency to chirp.end_frequency over chirp.duration, \
         the same motion as the sine",
    ),
    (
        5,
        "stochastic physiological tremor on voluntary motion: narrowband Gaussian components with the RMS, \
         frequencies and mode shapes of scenario 1 (17.7 um tip RMS on X_W), quality factor stochastic.q, \
         drawn from seed (StochasticTremor::physiological)",
    ),
    (6, "the stochastic tremor of scenario 5 without voluntary motion"),
    (
        7,
        "replay of the recording replay.file (band-limited integration between replay.high_pass and \
         replay.low_pass, scaled to replay.tip_rms)",
    ),
];

/// Default of `scenario`: tremor on voluntary motion.
pub const DEFAULT_SCENARIO: i64 = 1;

#[derive(Clone, Copy, Debug)]
struct Vrs {
    sample_period: usize,
    scenario: usize,
    seed: usize,
    tremor_scale: usize,
    voluntary_scale: usize,
    translation_amplitude: usize,
    rotation_amplitude: usize,
    sine_frequency: usize,
    chirp_start: usize,
    chirp_end: usize,
    chirp_duration: usize,
    tip_distance: usize,
    highpass: usize,
    lowpass: usize,
    out: Outputs,
    extra: ExtraVrs,
}

const HOLD: &str = "; value at the last internal sample at or before the communication point";

fn build() -> (Vec<Variable>, Box<dyn Model>) {
    let (vars, model) = new();
    (vars, Box::new(model))
}

fn new() -> (Vec<Variable>, MotionSource) {
    let mut b = TableBuilder::new();
    let sample_period = b.real(
        "sample_period",
        Parameter,
        DEFAULT_SAMPLE_PERIOD_S,
        "s",
        "Internal sample period T: the outputs are the motion at t_k = startTime + k T (set it to \
         TremorImu's sample_period)",
    );
    b.range(sample_period, 1e-6, 1.0);
    let list: Vec<String> = SCENARIOS.iter().map(|(v, d)| format!("{v} = {d}")).collect();
    let scenario = b.count(
        "scenario",
        Parameter,
        DEFAULT_SCENARIO,
        &format!("Scenario: {}", list.join("; ")),
    );
    let seed = b.seed(
        "seed",
        0,
        "0 = the phases as documented; otherwise the phase of every tremor component (scenarios \
         1, 2) or of the sine and chirp (3, 4) is drawn uniformly in [0, 2 pi) from this seed \
         (the 50 um peak-to-peak tip amplitude of scenario 1 then holds only on average)",
    );
    let tremor_scale = b.real(
        "tremor.scale",
        Parameter,
        1.0,
        "1",
        "Factor on every tremor amplitude of scenarios 1 and 2 (1 = 50 um peak-to-peak at the tip)",
    );
    let voluntary_scale = b.real(
        "voluntary.scale",
        Parameter,
        1.0,
        "1",
        "Factor on every voluntary-motion amplitude of scenario 1",
    );
    let sweep = SweepMotion::default();
    let translation_amplitude = b.real(
        "sweep.translation_amplitude",
        Parameter,
        sweep.translation_amplitude_m,
        "m",
        "Sine and chirp: displacement amplitude (zero to peak) of the origin of {B} along X_W",
    );
    let rotation_amplitude = b.real(
        "sweep.rotation_amplitude",
        Parameter,
        0.0,
        "rad",
        "Sine and chirp: angular amplitude (zero to peak) about Y_B",
    );
    let sine_frequency = b.real(
        "sine.frequency",
        Parameter,
        PAPER_TREMOR_FREQUENCY_HZ,
        "Hz",
        "Frequency of the sine",
    );
    let chirp = Chirp::default();
    let chirp_start = b.real(
        "chirp.start_frequency",
        Parameter,
        chirp.start_frequency_hz,
        "Hz",
        "Frequency of the chirp at startTime",
    );
    let chirp_end = b.real(
        "chirp.end_frequency",
        Parameter,
        chirp.end_frequency_hz,
        "Hz",
        "Frequency of the chirp at startTime + chirp.duration (held after)",
    );
    let chirp_duration = b.real(
        "chirp.duration",
        Parameter,
        chirp.duration_s,
        "s",
        "Duration of the logarithmic sweep",
    );
    let tip_distance = b.real(
        "geometry.tip_distance",
        Parameter,
        DEFAULT_TIP_DISTANCE_M,
        "m",
        "l1 of eq. (15): the tool tip is at [0, 0, l1] in {B} (set it to TremorImu's)",
    );
    let band = BandPassConfig::default();
    let highpass = b.real(
        "truth.band_pass.highpass",
        Parameter,
        band.highpass_hz,
        "Hz",
        "Corner of the tremor band-pass applied to the true tip displacement (set it to the \
         estimator's estimator.band_pass.highpass)",
    );
    let lowpass = b.real(
        "truth.band_pass.lowpass",
        Parameter,
        band.lowpass_hz,
        "Hz",
        "Low-pass corner of the tremor band-pass applied to the true tip displacement (set it to \
         the estimator's estimator.band_pass.lowpass)",
    );
    let out = outputs(&mut b);
    let vrs = Vrs {
        sample_period,
        scenario,
        seed,
        tremor_scale,
        voluntary_scale,
        translation_amplitude,
        rotation_amplitude,
        sine_frequency,
        chirp_start,
        chirp_end,
        chirp_duration,
        tip_distance,
        highpass,
        lowpass,
        out,
        extra: extra::declare(&mut b),
    };
    (
        b.finish(),
        MotionSource {
            vrs,
            run: None,
            resource_dir: None,
        },
    )
}

/// The value references of the motion outputs.
#[derive(Clone, Copy, Debug)]
struct Outputs {
    acceleration: [usize; 3],
    attitude: [usize; 4],
    angular_velocity: [usize; 3],
    angular_acceleration: [usize; 3],
    tip_displacement: [usize; 3],
    tremor_tip_displacement: [usize; 3],
    tip_tremor: [usize; 3],
}

/// Declare the motion outputs (after the parameters: their value references follow them).
fn outputs(b: &mut TableBuilder) -> Outputs {
    let z = [0.0; 3];
    let acceleration = b.vec3(
        "body.acceleration_w",
        Output,
        z,
        "m/s2",
        &format!("True acceleration of the origin of {{B}} in {{W}}, inertial, without gravity{HOLD}"),
    );
    let attitude = b.quat(
        "body.attitude_wb",
        Output,
        [1.0, 0.0, 0.0, 0.0],
        &format!("True attitude q_WB (body to world){HOLD}"),
    );
    let angular_velocity = b.vec3(
        "body.angular_velocity_b",
        Output,
        z,
        "rad/s",
        &format!("True angular velocity of {{B}} relative to {{W}}, in {{B}}{HOLD}"),
    );
    let angular_acceleration = b.vec3(
        "body.angular_acceleration_b",
        Output,
        z,
        "rad/s2",
        &format!("True angular acceleration of {{B}}, in {{B}}{HOLD}"),
    );
    let tip_displacement = b.vec3(
        "truth.tip_displacement_w",
        Output,
        z,
        "m",
        &format!("True tool-tip displacement since startTime, in {{W}} (compare estimate.tip_displacement_w){HOLD}"),
    );
    let tremor_tip_displacement = b.vec3(
        "truth.tremor_tip_displacement_w",
        Output,
        z,
        "m",
        &format!(
            "True tool-tip displacement in the tremor band: truth.tip_displacement_w through the \
             estimator's band-pass (compare estimate.tremor_tip_displacement_w){HOLD}"
        ),
    );
    let tip_tremor = b.vec3(
        "truth.tip_tremor_w",
        Output,
        z,
        "m",
        &format!(
            "The tremor part of the true tool-tip displacement, in {{W}}: scenarios 1, 2, 5 and 6 the tip position \
             minus its position under the voluntary motion alone (Tremor::tip_tremor_w_m, \
             StochasticTremor::tip_tremor_w_m), not filtered; scenarios 3, 4 and 7 truth.tip_displacement_w; 0 at \
             rest; with vibration.enabled the vibration's tip motion counts as involuntary and is included (score \
             a tremor canceller against it){HOLD}"
        ),
    );
    Outputs {
        acceleration,
        attitude,
        angular_velocity,
        angular_acceleration,
        tip_displacement,
        tremor_tip_displacement,
        tip_tremor,
    }
}

/// A phase uniform in [0, 2 pi) (53 random bits) from the SplitMix64 stream of a seed
/// ([`splitmix64_next`]).
fn random_phase(state: &mut u64) -> f64 {
    (splitmix64_next(state) >> 11) as f64 / (1u64 << 53) as f64 * std::f64::consts::TAU
}

/// Scale the amplitudes of `w` by `k`, and draw its phases when `phases` is given.
fn adjust(w: &mut Waveform, k: f64, phases: &mut Option<u64>) {
    for s in &mut w.sines {
        s.amplitude *= k;
        if let Some(state) = phases.as_mut() {
            s.phase_rad = random_phase(state);
        }
    }
}

struct Scenario {
    trajectory: AnyTrajectory,
    tip_b: Vector3<f64>,
    band: BandPass,
    period_s: f64,
}

/// The scenario of the parameters; errors name the offending parameter.
fn scenario(v: &[Scalar], p: &Vrs, resources: Option<&std::path::Path>) -> Result<Scenario, String> {
    let r = |i: usize| v[i].real();
    let l1 = r(p.tip_distance);
    if l1 <= 0.0 {
        // finite: the wrapper rejects NaN and Inf for parameters
        return Err(format!("geometry.tip_distance = {l1} m must be positive"));
    }
    let period_s = r(p.sample_period);
    let band_config = BandPassConfig {
        highpass_hz: r(p.highpass),
        lowpass_hz: r(p.lowpass),
    };
    band_config
        .validate(period_s)
        .map_err(|e| format!("invalid parameters truth.band_pass.*: {e}"))?;
    let mut phases = (v[p.seed].u64() != 0).then(|| v[p.seed].u64());
    let sweep = SweepMotion::translation(Vector3::x(), r(p.translation_amplitude))
        .with_rotation(Vector3::y(), r(p.rotation_amplitude));
    let trajectory = match v[p.scenario].int() {
        0 => AnyTrajectory::Rest(Rest::default()),
        s @ (1 | 2) => {
            let mut t = Tremor::paper(l1);
            if s == 2 {
                t = t.without_voluntary();
            }
            for w in t.tremor_translation_w_m.iter_mut().chain(&mut t.tremor_rotation_b_rad) {
                adjust(w, r(p.tremor_scale), &mut phases);
            }
            let mut none = None;
            for w in t
                .voluntary_translation_w_m
                .iter_mut()
                .chain(&mut t.voluntary_rotation_b_rad)
            {
                adjust(w, r(p.voluntary_scale), &mut none);
            }
            AnyTrajectory::Tremor(t)
        }
        3 => {
            let f = r(p.sine_frequency);
            if !(f > 0.0 && f < 0.5 / period_s) {
                return Err(format!(
                    "sine.frequency = {f} Hz must be positive and below the Nyquist frequency {} Hz",
                    0.5 / period_s
                ));
            }
            let mut s = Sine::new(sweep, f);
            if let Some(state) = phases.as_mut() {
                s.phase_rad = random_phase(state);
            }
            AnyTrajectory::Sine(s)
        }
        4 => {
            let (f0, f1, d) = (r(p.chirp_start), r(p.chirp_end), r(p.chirp_duration));
            let nyquist = 0.5 / period_s;
            if !(f0 > 0.0 && f1 > 0.0 && f0 < nyquist && f1 < nyquist && d > 0.0) {
                return Err(format!(
                    "chirp.start_frequency = {f0} Hz and chirp.end_frequency = {f1} Hz must be positive and \
                     below the Nyquist frequency {nyquist} Hz, chirp.duration = {d} s positive"
                ));
            }
            let mut c = Chirp::new(sweep, f0, f1, d);
            if let Some(state) = phases.as_mut() {
                c.phase_rad = random_phase(state);
            }
            AnyTrajectory::Chirp(c)
        }
        s @ (5 | 6) => extra::stochastic(
            v,
            &p.extra,
            l1,
            v[p.seed].u64(),
            s == 5,
            [r(p.tremor_scale), r(p.voluntary_scale)],
        )?,
        7 => extra::replay(v, &p.extra, resources, Vector3::new(0.0, 0.0, l1), period_s)?,
        other => {
            let list: Vec<String> = SCENARIOS.iter().map(|(v, d)| format!("{v} ({d})")).collect();
            return Err(format!("scenario = {other} is not one of {}", list.join(", ")));
        }
    };
    let trajectory = extra::with_vibration(trajectory, v, &p.extra, v[p.seed].u64())?;
    Ok(Scenario {
        trajectory,
        tip_b: Vector3::new(0.0, 0.0, l1),
        band: BandPass::new(&band_config, period_s),
        period_s,
    })
}

/// The true body state at t = 0 of the scenario the default parameters select (what an
/// estimator that is not told the truth at the start needs as its initial conditions).
pub fn default_initial_state() -> BodyState {
    let (vars, model) = new();
    let sc = scenario(&crate::variables::start_values(&vars), &model.vrs, None).expect("the defaults are valid");
    sc.trajectory.state(0.0)
}

/// The state of a run: the next sample and the band-pass of the truth.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct State {
    start_time_s: f64,
    /// Index of the next sample.
    next: u64,
    /// Tip position at startTime, m.
    tip0_w_m: Vector3<f64>,
    band: [BandPassState; 3],
}

struct Running {
    scenario: Scenario,
    state: State,
}

pub struct MotionSource {
    vrs: Vrs,
    run: Option<Running>,
    resource_dir: Option<std::path::PathBuf>,
}

impl MotionSource {
    fn write(
        &self,
        v: &mut [Scalar],
        s: &BodyState,
        tip: &Vector3<f64>,
        tremor: &Vector3<f64>,
        tip_tremor: &Vector3<f64>,
    ) {
        let o = &self.vrs.out;
        set_vec3(v, &o.acceleration, &s.acceleration_w_mps2);
        let q = s.attitude_wb;
        for (vr, x) in o.attitude.iter().zip([q.w, q.i, q.j, q.k]) {
            v[*vr] = Scalar::Real(x);
        }
        set_vec3(v, &o.angular_velocity, &s.angular_velocity_b_radps);
        set_vec3(v, &o.angular_acceleration, &s.angular_acceleration_b_radps2);
        set_vec3(v, &o.tip_displacement, tip);
        set_vec3(v, &o.tremor_tip_displacement, tremor);
        set_vec3(v, &o.tip_tremor, tip_tremor);
    }
}

impl Model for MotionSource {
    /// `v[0]` (`time`) holds startTime in Initialization Mode.
    fn initialize(&mut self, v: &[Scalar]) -> Result<(), String> {
        let scenario = scenario(v, &self.vrs, self.resource_dir.as_deref())?;
        let start_time_s = v[0].real();
        let tip0_w_m = scenario
            .trajectory
            .state(start_time_s)
            .point_position_w(&scenario.tip_b);
        self.run = Some(Running {
            scenario,
            state: State {
                start_time_s,
                next: 0,
                tip0_w_m,
                band: Default::default(),
            },
        });
        Ok(())
    }

    fn step(&mut self, v: &mut [Scalar], n: u64) -> Result<(), String> {
        let Some(run) = self.run.as_mut().filter(|_| n > 0) else {
            return Ok(());
        };
        let (sc, st) = (&run.scenario, &mut run.state);
        let mut last = None;
        for _ in 0..n {
            let t = st.start_time_s + st.next as f64 * sc.period_s;
            let body = sc.trajectory.state(t);
            let tip = body.point_position_w(&sc.tip_b) - st.tip0_w_m;
            let tremor = Vector3::from_fn(|k, _| sc.band.run(&mut st.band[k], tip[k]));
            st.next += 1;
            last = Some((t, body, tip, tremor));
        }
        if let Some((t, body, tip, tremor)) = last {
            let tip_tremor = extra::tip_tremor(&sc.trajectory, &sc.tip_b, t, &tip);
            self.write(v, &body, &tip, &tremor, &tip_tremor);
        }
        Ok(())
    }

    fn save(&self) -> Result<Option<serde_json::Value>, String> {
        match &self.run {
            None => Ok(None),
            Some(run) => super::save_checked(&run.state),
        }
    }

    fn restore(&mut self, v: &[Scalar], state: Option<&serde_json::Value>) -> Result<(), String> {
        let Some(state) = state else {
            self.run = None;
            return Ok(());
        };
        let state: State = serde_json::from_value(state.clone()).map_err(|e| format!("model state: {e}"))?;
        self.run = Some(Running {
            scenario: scenario(v, &self.vrs, self.resource_dir.as_deref())?,
            state,
        });
        Ok(())
    }

    fn reset(&mut self) {
        self.run = None;
    }

    fn set_resource_dir(&mut self, dir: Option<&std::path::Path>) {
        self.resource_dir = dir.map(std::path::Path::to_path_buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::start_values;

    fn run(set: &[(&str, Scalar)], samples: usize) -> (Vec<Variable>, Vec<Vec<Scalar>>) {
        let (vars, mut m) = build();
        let mut v = start_values(&vars);
        for (name, x) in set {
            v[vars.iter().position(|w| w.name == *name).unwrap()] = *x;
        }
        m.initialize(&v).unwrap();
        let rows = (0..samples)
            .map(|_| {
                m.step(&mut v, 1).unwrap();
                v.clone()
            })
            .collect();
        (vars, rows)
    }

    fn col(vars: &[Variable], rows: &[Vec<Scalar>], name: &str) -> Vec<f64> {
        let i = vars.iter().position(|w| w.name == name).unwrap();
        rows.iter().map(|r| r[i].real()).collect()
    }

    #[test]
    fn tremor_scenario_outputs_the_core_trajectory_and_its_tip() {
        let (vars, rows) = run(&[], 300);
        let traj = Tremor::paper(DEFAULT_TIP_DISTANCE_M);
        let tip = Vector3::new(0.0, 0.0, DEFAULT_TIP_DISTANCE_M);
        for (k, name) in [
            (17usize, "body.angular_velocity_b.y"),
            (250, "truth.tip_displacement_w.x"),
        ] {
            let s = traj.state(k as f64 * 1e-3);
            let want = if name.starts_with("body") {
                s.angular_velocity_b_radps.y
            } else {
                s.point_position_w(&tip).x - traj.state(0.0).point_position_w(&tip).x
            };
            assert_eq!(col(&vars, &rows, name)[k], want, "{name}");
        }
        // The band-passed truth keeps the 10 Hz tremor (50 um p-p on X_W) and drops the
        // millimetre voluntary motion: after the filter settles its p-p is within 15 % of it.
        let x = col(&vars, &rows, "truth.tremor_tip_displacement_w.x");
        let tail = &x[200..];
        let pp = tail.iter().cloned().fold(f64::MIN, f64::max) - tail.iter().cloned().fold(f64::MAX, f64::min);
        assert!((pp - 51.4e-6).abs() < 0.15 * 51.4e-6, "{pp}");
    }

    #[test]
    fn seeds_draw_reproducible_phases_and_zero_keeps_the_documented_ones() {
        let s = |seed: u64| run(&[("seed", Scalar::U64(seed)), ("scenario", Scalar::Int(2))], 50);
        let (vars, a) = s(7);
        let (_, b) = s(7);
        let (_, c) = s(8);
        let (_, d) = s(0);
        let x = |r: &[Vec<Scalar>]| col(&vars, r, "body.acceleration_w.x");
        assert_eq!(x(&a), x(&b));
        assert_ne!(x(&a), x(&c));
        let traj = Tremor::tremor_only();
        assert_eq!(x(&d)[10], traj.state(0.01).acceleration_w_mps2.x);
    }

    #[test]
    fn rest_sine_and_chirp_and_bad_parameters() {
        let (vars, rows) = run(&[("scenario", Scalar::Int(0))], 3);
        assert_eq!(col(&vars, &rows, "body.attitude_wb.w"), [1.0; 3]);
        assert_eq!(col(&vars, &rows, "truth.tip_displacement_w.z"), [0.0; 3]);
        let (vars, rows) = run(&[("scenario", Scalar::Int(3))], 30);
        let want = Sine::new(SweepMotion::default(), 10.0)
            .state(0.025)
            .acceleration_w_mps2
            .x;
        assert_eq!(col(&vars, &rows, "body.acceleration_w.x")[25], want);
        let (vars, rows) = run(&[("scenario", Scalar::Int(4))], 30);
        let want = Chirp::default().state(0.029).acceleration_w_mps2.x;
        assert_eq!(col(&vars, &rows, "body.acceleration_w.x")[29], want);
        let (vars, mut m) = build();
        let mut v = start_values(&vars);
        let i = vars.iter().position(|w| w.name == "scenario").unwrap();
        v[i] = Scalar::Int(9);
        let e = m.initialize(&v).err().unwrap();
        assert!(e.contains("scenario = 9 is not one of 0 (rest"), "{e}");
    }

    #[test]
    fn stochastic_scenarios_are_the_core_model_of_the_seed() {
        let q = Scalar::Real(5.0);
        let (vars, rows) = run(
            &[
                ("scenario", Scalar::Int(6)),
                ("seed", Scalar::U64(9)),
                ("stochastic.q", q),
            ],
            40,
        );
        let want = tremor_imu::kinematics::StochasticTremorConfig::physiological(DEFAULT_TIP_DISTANCE_M, 9)
            .with_q(5.0)
            .without_voluntary()
            .build()
            .unwrap();
        let tip = Vector3::new(0.0, 0.0, DEFAULT_TIP_DISTANCE_M);
        assert_eq!(
            col(&vars, &rows, "body.acceleration_w.y")[33],
            want.state(0.033).acceleration_w_mps2.y
        );
        assert_eq!(
            col(&vars, &rows, "truth.tip_tremor_w.x")[39],
            want.tip_tremor_w_m(&tip, 0.039).x
        );
        // Scenario 5 carries the voluntary motion, and a bad Q is an error naming it.
        let (_, with) = run(
            &[
                ("scenario", Scalar::Int(5)),
                ("seed", Scalar::U64(9)),
                ("stochastic.q", q),
            ],
            40,
        );
        assert_ne!(
            col(&vars, &with, "body.acceleration_w.y")[33],
            col(&vars, &rows, "body.acceleration_w.y")[33]
        );
        let (vars, mut m) = build();
        let mut v = start_values(&vars);
        v[vars.iter().position(|w| w.name == "scenario").unwrap()] = Scalar::Int(5);
        v[vars.iter().position(|w| w.name == "stochastic.q").unwrap()] = Scalar::Real(1.0);
        let e = m.initialize(&v).unwrap_err();
        assert!(e.contains("stochastic.*") && e.contains("Q = 1 must be"), "{e}");
    }

    #[test]
    fn vibration_adds_to_a_scenario_and_off_leaves_it_bit_identical() {
        let (vars, plain) = run(&[], 30);
        let (_, off) = run(
            &[
                ("vibration.enabled", Scalar::Bool(false)),
                ("vibration.angular_rms", Scalar::Real(7.0)),
            ],
            30,
        );
        let (_, on) = run(&[("vibration.enabled", Scalar::Bool(true))], 30);
        for name in [
            "body.acceleration_w.x",
            "body.angular_acceleration_b.z",
            "truth.tip_tremor_w.x",
        ] {
            assert_eq!(col(&vars, &plain, name), col(&vars, &off, name), "{name}");
            assert_ne!(col(&vars, &plain, name), col(&vars, &on, name), "{name}");
        }
        // The added acceleration is of the vibration's size (3 m/s^2 RMS per axis).
        let d: Vec<f64> = col(&vars, &on, "body.acceleration_w.x")
            .iter()
            .zip(col(&vars, &plain, "body.acceleration_w.x"))
            .map(|(a, b)| a - b)
            .collect();
        let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
        assert!(rms > 1.0 && rms < 6.0, "{rms}");
    }

    #[test]
    fn replay_scenario_reads_the_shipped_recording() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fmu/resources");
        let (vars, mut m) = build();
        let mut v = start_values(&vars);
        v[vars.iter().position(|w| w.name == "scenario").unwrap()] = Scalar::Int(7);
        // Relative to a resources directory: none given is an error naming the parameter.
        let e = m.initialize(&v).unwrap_err();
        assert!(
            e.contains("replay.file = 'recordings/synthetic_physiological_tremor.csv' is relative"),
            "{e}"
        );
        m.set_resource_dir(Some(&dir));
        m.initialize(&v).unwrap();
        m.step(&mut v, 1000).unwrap();
        let i = vars.iter().position(|w| w.name == "body.acceleration_w.x").unwrap();
        let rec = tremor_imu::kinematics::Replay::from_csv_path(
            &dir.join(extra::DEFAULT_RECORDING),
            tremor_imu::kinematics::ReplayConfig::default(),
        )
        .unwrap();
        assert_eq!(v[i].real(), rec.state(0.999).acceleration_w_mps2.x);
        // A missing file is an error at initialisation.
        let f = vars.iter().position(|w| w.name == "replay.file").unwrap();
        v[f] = Scalar::Str(crate::variables::intern_str("recordings/missing.csv"));
        let e = m.initialize(&v).unwrap_err();
        assert!(
            e.contains("cannot read the recording") && e.contains("missing.csv"),
            "{e}"
        );
    }
}
