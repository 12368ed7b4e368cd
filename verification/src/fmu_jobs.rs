//! The FMU part of the evaluation: jobs for the built FMUs (TremorImu and TremorImuEstimator,
//! FMI 2.0 and 3.0), run in-process with the `fmi` crate (`fmi_crate`) and, when configured,
//! also through FMPy (`verification/python/tremor_fmu.py`); their native mirrors with the FMU's
//! sample schedule, the bit-identity checks (core library vs fmi crate vs FMPy) and the FMU
//! figures.
//!
//! FMU schedule (crates/tremor-imu-fmu): sample 0 at ExitInitializationMode from the inputs at
//! startTime; `doStep(t, T)` takes the sample at `t + T` with the inputs set before the step.
//! FMPy (and `fmi_crate`, which follows FMPy's calling sequence) sets the inputs of time `t`
//! before that step, so sample k >= 1 sees the inputs of `(k - 1) T`: a one-sample
//! feedthrough delay, which the native mirrors reproduce and the FMU bandwidth figures include.

use crate::config::RunConfig;
use crate::evaluate::{Progress, db, gain_phase, rest_statistics, sweep_samples};
use crate::fmi_crate::{self, Columns, Job};
use crate::fmu::{FmuCheck, FmuFigure, FmuRest, FmuResults, FmuSweep, FmuTremor};
use crate::scenario::*;
use crate::stats::{Z95, Z999, nan_max, nan_min, variance_interval};
use nalgebra::{Complex, Quaternion, UnitQuaternion, Vector3};
use rayon::prelude::*;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use tremor_imu::analysis::{DEG2_PER_RAD2, increment_6a, known_state, per_sample_covariance_6a};
use tremor_imu::estimator::{AllAccelerometerEstimator, Estimate, EstimatorConfig};
use tremor_imu::geometry::Geometry;
use tremor_imu::kinematics::{BodyState, Trajectory, specific_forces};
use tremor_imu::sensor::{AccelParams, AccelerometerArray};
use tremor_imu::{Channel, Readings};

/// Input names of TremorImu, in [`inputs_of`] order.
pub const INPUTS: [&str; 13] = [
    "body.acceleration_w.x",
    "body.acceleration_w.y",
    "body.acceleration_w.z",
    "body.attitude_wb.w",
    "body.attitude_wb.x",
    "body.attitude_wb.y",
    "body.attitude_wb.z",
    "body.angular_velocity_b.x",
    "body.angular_velocity_b.y",
    "body.angular_velocity_b.z",
    "body.angular_acceleration_b.x",
    "body.angular_acceleration_b.y",
    "body.angular_acceleration_b.z",
];

/// Output of every TremorImu job: the tremor-band tip displacement X_W.
pub const TIP_X: &str = "estimate.tremor_tip_displacement_w.x";

pub fn inputs_of(s: &BodyState) -> [f64; 13] {
    let (a, q, w, al) = (
        s.acceleration_w_mps2,
        s.attitude_wb,
        s.angular_velocity_b_radps,
        s.angular_acceleration_b_radps2,
    );
    [a.x, a.y, a.z, q.w, q.i, q.j, q.k, w.x, w.y, w.z, al.x, al.y, al.z]
}

/// Input columns of a TremorImu job.
pub fn input_columns(u: &[[f64; 13]]) -> BTreeMap<String, Vec<f64>> {
    INPUTS
        .iter()
        .enumerate()
        .map(|(i, name)| ((*name).to_string(), u.iter().map(|r| r[i]).collect()))
        .collect()
}

/// The models whose FMUs the verify run loads (hashed in the identification block).
pub const RUN_MODELS: [&str; 3] = ["TremorImu", "TremorImuEstimator", "Manipulator"];

/// The FMUs of `model` that exist, as (label "fmi2" / "fmi3", path).
pub fn built_fmus(root: &Path, model: &str) -> Vec<(String, PathBuf)> {
    [2, 3]
        .iter()
        .map(|v| {
            (
                format!("fmi{v}"),
                root.join("fmu")
                    .join("dist")
                    .join(format!("fmi{v}"))
                    .join(format!("{model}.fmu")),
            )
        })
        .filter(|(_, p)| p.exists())
        .collect()
}

/// The venv's python of the FMPy runs (`TREMOR_PYTHON`, else `.venv/bin/python`).
pub fn python(root: &Path) -> PathBuf {
    std::env::var_os("TREMOR_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join(".venv").join("bin").join("python"))
}

/// Run `jobs` through FMPy (`tremor_fmu.py`, the venv's python); one result per job.
pub fn run_python(root: &Path, out: &Path, jobs: &[Job]) -> Result<Vec<Columns>, String> {
    let job_file = out.join("fmu_jobs.json");
    let res_file = out.join("fmu_results.json");
    std::fs::write(&job_file, serde_json::to_string(jobs).map_err(|e| e.to_string())?)
        .map_err(|e| format!("{}: {e}", job_file.display()))?;
    let py = python(root);
    let script = root.join("verification").join("python").join("tremor_fmu.py");
    let st = Command::new(&py)
        .arg(&script)
        .arg(&job_file)
        .arg(&res_file)
        .status()
        .map_err(|e| format!("cannot run {}: {e}", py.display()))?;
    if !st.success() {
        return Err(format!("{} {} failed: {st}", py.display(), script.display()));
    }
    let text = std::fs::read_to_string(&res_file).map_err(|e| format!("{}: {e}", res_file.display()))?;
    let v: Vec<Value> = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", res_file.display()))?;
    if v.len() != jobs.len() {
        return Err(format!("FMPy returned {} results for {} jobs", v.len(), jobs.len()));
    }
    v.iter()
        .zip(jobs)
        .map(|(r, j)| j.outputs.iter().map(|n| Ok((n.clone(), column(r, n)?))).collect())
        .collect()
}

fn column(v: &Value, name: &str) -> Result<Vec<f64>, String> {
    v.get(name)
        .and_then(|c| c.as_array())
        .map(|a| a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect())
        .ok_or_else(|| format!("FMU result has no column {name}"))
}

fn col<'a>(c: &'a Columns, name: &str) -> Result<&'a [f64], String> {
    c.get(name)
        .map(|v| v.as_slice())
        .ok_or_else(|| format!("FMU result has no column {name}"))
}

/// Native mirror of TremorImu at rest with the FMU defaults: readings, Omega and the
/// tremor-band tip displacement per sample.
pub fn native_rest(seed: u64, n: usize) -> (Vec<Readings>, Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let cfg = EstimatorConfig::paper_default();
    let f = specific_forces(&cfg.geometry, &BodyState::at_rest(UnitQuaternion::identity()));
    let mut arr = AccelerometerArray::new(AccelParams::adxl202e_paper(), T_S, seed).expect("valid");
    let mut est = AllAccelerometerEstimator::new(cfg).expect("valid");
    let (mut r, mut w, mut x) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    for _ in 0..n {
        let reading = arr.sample(&f);
        let e = est.step(&reading);
        r.push(reading);
        w.push(e.angular_velocity_b_radps);
        x.push(e.tremor_tip_displacement_w_m);
    }
    (r, w, x)
}

/// Output names of the runs at rest.
pub fn rest_outputs() -> Vec<String> {
    let mut outputs: Vec<String> = Channel::ALL.iter().map(|c| format!("readings.{}", c.name())).collect();
    for v in ["angular_velocity_b", "tremor_tip_displacement_w"] {
        for a in ["x", "y", "z"] {
            outputs.push(format!("estimate.{v}.{a}"));
        }
    }
    outputs
}

/// The run at rest with noise: the TremorImu job and its core-library columns.
pub fn rest_job(fmu: &Path, seed: u64, rest: &(Vec<Readings>, Vec<Vector3<f64>>, Vec<Vector3<f64>>)) -> (Job, Columns) {
    let (r, w, x) = rest;
    let mut core = Columns::new();
    for (c, ch) in Channel::ALL.iter().enumerate() {
        core.insert(format!("readings.{}", ch.name()), r.iter().map(|v| v[c]).collect());
    }
    for (d, a) in ["x", "y", "z"].iter().enumerate() {
        core.insert(
            format!("estimate.angular_velocity_b.{a}"),
            w.iter().map(|v| v[d]).collect(),
        );
        core.insert(
            format!("estimate.tremor_tip_displacement_w.{a}"),
            x.iter().map(|v| v[d]).collect(),
        );
    }
    let job = Job {
        fmu: fmu.into(),
        n: r.len(),
        start_values: [("sensor.seed".to_string(), json!(seed)), paper_variant()].into(),
        inputs: BTreeMap::new(),
        outputs: rest_outputs(),
    };
    (job, core)
}

/// Per-sample angle errors through a continuous run: `(T/2)(Omega[k+1] - Omega[k])` for even k.
/// For the as-built estimator (paper variant) this is the one-step increment from a known state
/// with readings k and k+1 (checked natively by [`persample_identity_error`]).
pub fn persample_angles(omega: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    (0..omega.len() - 1)
        .step_by(2)
        .map(|k| 0.5 * T_S * (omega[k + 1] - omega[k]))
        .collect()
}

/// Largest relative difference between [`persample_angles`] of a continuous run and
/// `increment_6a` from the known state with the same readings.
pub fn persample_identity_error(readings: &[Readings], omega: &[Vector3<f64>], pairs: usize) -> f64 {
    let cfg = EstimatorConfig::paper_default();
    let known = known_state(&cfg, &BodyState::at_rest(UnitQuaternion::identity()));
    let a = persample_angles(omega);
    nan_max((0..pairs.min(a.len())).map(|i| {
        let inc = increment_6a(&known, &readings[2 * i], &readings[2 * i + 1]).expect("valid");
        (inc.angle_b_rad - a[i]).norm() / inc.angle_b_rad.norm()
    }))
}

/// The sweep inputs of TremorImu per sample, the native mirror with the FMU schedule (tremor-band
/// tip X_W) and the true tip X_W.
pub fn sweep_inputs_and_mirror(f_hz: f64, n: usize) -> (Vec<[f64; 13]>, Vec<f64>, Vec<f64>) {
    let traj = sweep_trajectory(SweepKind::Translation, f_hz);
    let u: Vec<[f64; 13]> = (0..n).map(|k| inputs_of(&traj.state(k as f64 * T_S))).collect();
    let delayed = |k: usize| traj.state(k.saturating_sub(1) as f64 * T_S);
    let cfg = EstimatorConfig::paper_default();
    let mut arr = AccelerometerArray::new(AccelParams::adxl202e_paper().with_noise(false), T_S, 1).expect("valid");
    let mut est = AllAccelerometerEstimator::new(cfg).expect("valid");
    let out: Vec<f64> = (0..n)
        .map(|k| {
            est.step(&arr.sample(&specific_forces(&cfg.geometry, &delayed(k))))
                .tremor_tip_displacement_w_m
                .x
        })
        .collect();
    let truth: Vec<f64> = true_tip_displacement(&traj, n).iter().map(|v| v.x).collect();
    (u, out, truth)
}

/// A sweep job (noise off) on the inputs `u`.
pub fn sweep_job(fmu: &Path, u: &[[f64; 13]]) -> Job {
    Job {
        fmu: fmu.into(),
        n: u.len(),
        start_values: [("sensor.noise_enabled".to_string(), json!(false)), paper_variant()].into(),
        inputs: input_columns(u),
        outputs: vec![TIP_X.into()],
    }
}

/// Outputs of the TremorImuEstimator jobs.
pub fn estimator_outputs() -> Vec<String> {
    let mut v = Vec::new();
    for q in ["angular_velocity_b", "tremor_tip_displacement_w"] {
        for a in ["x", "y", "z"] {
            v.push(format!("estimate.{q}.{a}"));
        }
    }
    v
}

/// TremorImuEstimator fed recorded readings (one row per sample): the job and the core library
/// on the FMU's zero-order-hold schedule (sample 0 with row 0, sample k >= 1 with row k - 1).
pub fn estimator_job(fmu: &Path, readings: &[Readings]) -> (Job, Columns) {
    let inputs: BTreeMap<String, Vec<f64>> = Channel::ALL
        .iter()
        .enumerate()
        .map(|(c, ch)| {
            (
                format!("readings.{}", ch.name()),
                readings.iter().map(|r| r[c]).collect(),
            )
        })
        .collect();
    let mut est = AllAccelerometerEstimator::new(EstimatorConfig::paper_default()).expect("valid");
    let e: Vec<Estimate> = (0..readings.len())
        .map(|k| *est.step(&readings[k.saturating_sub(1)]))
        .collect();
    let mut core = Columns::new();
    for (d, a) in ["x", "y", "z"].iter().enumerate() {
        core.insert(
            format!("estimate.angular_velocity_b.{a}"),
            e.iter().map(|v| v.angular_velocity_b_radps[d]).collect(),
        );
        core.insert(
            format!("estimate.tremor_tip_displacement_w.{a}"),
            e.iter().map(|v| v.tremor_tip_displacement_w_m[d]).collect(),
        );
    }
    (
        Job {
            fmu: fmu.into(),
            n: readings.len(),
            start_values: [paper_variant()].into(),
            inputs,
            outputs: estimator_outputs(),
        },
        core,
    )
}

/// The body state the TremorImu FMU builds from one input row: attitude normalised
/// (`UnitQuaternion::from_quaternion`), position and velocity zero (they do not enter the
/// specific forces).
pub fn body_from_inputs(u: &[f64; 13]) -> BodyState {
    BodyState {
        position_w_m: Vector3::zeros(),
        velocity_w_mps: Vector3::zeros(),
        acceleration_w_mps2: Vector3::new(u[0], u[1], u[2]),
        attitude_wb: UnitQuaternion::from_quaternion(Quaternion::new(u[3], u[4], u[5], u[6])),
        angular_velocity_b_radps: Vector3::new(u[7], u[8], u[9]),
        angular_acceleration_b_radps2: Vector3::new(u[10], u[11], u[12]),
    }
}

/// The TremorImu FMU computed with the core library on input rows `u`: default parameters
/// except the noise switch, the seed and the estimator's initial velocity; initial attitude and
/// rate from row 0 (`estimator.initial.from_inputs`, the default); sample 0 from row 0, sample
/// k >= 1 from row k - 1. Returns the tremor-band tip X_W per sample.
pub fn imu_mirror_tip_x(u: &[[f64; 13]], noise: bool, seed: u64, initial_velocity_w: Vector3<f64>) -> Vec<f64> {
    let mut cfg = EstimatorConfig::paper_default();
    let b0 = body_from_inputs(&u[0]);
    cfg.initial.attitude_wb = b0.attitude_wb;
    cfg.initial.angular_velocity_b_radps = b0.angular_velocity_b_radps;
    cfg.initial.velocity_w_mps = initial_velocity_w;
    let mut arr =
        AccelerometerArray::new(AccelParams::adxl202e_paper().with_noise(noise), T_S, seed).expect("valid sensor");
    let mut est = AllAccelerometerEstimator::new(cfg).expect("valid config");
    (0..u.len())
        .map(|k| {
            est.step(&arr.sample(&specific_forces(
                &cfg.geometry,
                &body_from_inputs(&u[k.saturating_sub(1)]),
            )))
            .tremor_tip_displacement_w_m
            .x
        })
        .collect()
}

/// The tremor scenario through TremorImu: input rows (the truth at k T), the estimator's
/// initial velocity, the truth (tip tremor X_W and the band-passed true tip displacement X_W
/// at k T).
pub struct TremorRun {
    pub inputs: Vec<[f64; 13]>,
    pub initial_velocity_w: Vector3<f64>,
    pub truth_tremor_x: Vec<f64>,
    pub truth_bandpassed_x: Vec<f64>,
}

pub fn tremor_run(n: usize) -> TremorRun {
    let (traj, init) = tremor_scenario();
    let tip = Geometry::paper_default().tip();
    TremorRun {
        inputs: (0..n).map(|k| inputs_of(&traj.state(k as f64 * T_S))).collect(),
        initial_velocity_w: init.velocity_w_mps,
        truth_tremor_x: (0..n).map(|k| traj.tip_tremor_w_m(&tip, k as f64 * T_S).x).collect(),
        truth_bandpassed_x: band_passed(&true_tip_displacement(&traj, n))
            .iter()
            .map(|v| v.x)
            .collect(),
    }
}

/// `estimator.variant = 1`: the jobs verify the paper's design (the register's design under
/// verification), not the FMUs' default, the drift-bounded estimator (issue 11).
pub fn paper_variant() -> (String, serde_json::Value) {
    ("estimator.variant".to_string(), json!(1))
}

/// The tremor job (noise on, seed `seed`).
pub fn tremor_job(fmu: &Path, run: &TremorRun, seed: u64) -> Job {
    let v = run.initial_velocity_w;
    let start_values = [
        ("sensor.seed".to_string(), json!(seed)),
        ("estimator.initial.velocity_w.x".to_string(), json!(v.x)),
        ("estimator.initial.velocity_w.y".to_string(), json!(v.y)),
        ("estimator.initial.velocity_w.z".to_string(), json!(v.z)),
        paper_variant(),
    ]
    .into();
    Job {
        fmu: fmu.into(),
        n: run.inputs.len(),
        start_values,
        inputs: input_columns(&run.inputs),
        outputs: vec![TIP_X.into()],
    }
}

/// R-TREMOR figures of an FMU output `est` (tremor-band tip X_W per output sample) over the
/// output samples `start + 1 .. n`: output k was computed from the inputs of (k - 1) T, so it is
/// compared with the truth at (k - 1) T (the sensing error) and, separately, at k T (including
/// the one-sample co-simulation delay).
pub fn tremor_metrics(fmi: &str, est: &[f64], run: &TremorRun, start: usize) -> FmuTremor {
    let n = est.len();
    let rms = |pairs: &mut dyn Iterator<Item = (f64, f64)>| {
        let (s, m) = pairs.fold((0.0, 0usize), |(s, m), (a, b)| (s + (a - b).powi(2), m + 1));
        (s / m as f64).sqrt() * 1e6
    };
    let outs = start + 1..n;
    let p2p = |x: &[f64]| (nan_max(x.iter().copied()) - nan_min(x.iter().copied())) * 1e6;
    let t0 = (10.0f64.min(n as f64 * T_S - 2.0) / T_S) as usize;
    let w = t0..(t0 + 1000).min(n - 1);
    FmuTremor {
        fmi: fmi.into(),
        samples: n,
        err_vs_true_rms_um: rms(&mut outs.clone().map(|k| (est[k], run.truth_tremor_x[k - 1]))),
        err_vs_bandpassed_rms_um: rms(&mut outs.clone().map(|k| (est[k], run.truth_bandpassed_x[k - 1]))),
        err_vs_bandpassed_at_output_time_rms_um: rms(&mut outs.clone().map(|k| (est[k], run.truth_bandpassed_x[k]))),
        estimate_p2p_um: p2p(&est[outs.clone()]),
        true_p2p_um: p2p(&run.truth_tremor_x[start..n - 1]),
        plot: (
            w.clone().map(|j| j as f64 * T_S).collect(),
            w.map(|j| est[j + 1] * 1e6).collect(),
        ),
    }
}

/// Whether two runs are bit-identical on the columns of `want`: (identical, differing values,
/// compared values). A missing column is an error.
pub fn compare(got: &Columns, want: &Columns) -> Result<(bool, usize, usize), String> {
    let (mut diff, mut total) = (0, 0);
    for (name, w) in want {
        let g = col(got, name)?;
        diff += g.iter().zip(w).filter(|(a, b)| a.to_bits() != b.to_bits()).count() + g.len().abs_diff(w.len());
        total += w.len();
    }
    Ok((diff == 0, diff, total))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Scenario {
    Rest,
    Sweep,
    Estimator,
    Tremor,
}

impl Scenario {
    fn name(self) -> &'static str {
        match self {
            Scenario::Rest => "rest",
            Scenario::Sweep => "sweep",
            Scenario::Estimator => "estimator",
            Scenario::Tremor => "tremor",
        }
    }
    fn requirement(self) -> &'static str {
        match self {
            Scenario::Rest | Scenario::Estimator => "R-RES-E2E",
            Scenario::Sweep => "R-BW",
            Scenario::Tremor => "R-TREMOR",
        }
    }
    fn what(self) -> &'static str {
        match self {
            Scenario::Rest => "TremorImu at rest with noise (readings, Omega, tremor-band tip)",
            Scenario::Sweep => "TremorImu sine sweep, noise off (tremor-band tip X_W)",
            Scenario::Estimator => {
                "TremorImuEstimator fed the recorded readings of the run at rest (Omega, tremor-band tip)"
            }
            Scenario::Tremor => "TremorImu on the tremor scenario with noise (tremor-band tip X_W)",
        }
    }
}

struct Planned {
    scenario: Scenario,
    fmi: String,
    job: Job,
    core: Columns,
}

/// Build and run every FMU job; figures and checks for the report.
pub fn run_all(cfg: &RunConfig, root: &Path, out: &Path, progress: &Progress) -> Result<FmuResults, String> {
    let imus = built_fmus(root, "TremorImu");
    if imus.is_empty() {
        return Err("no TremorImu FMU in fmu/dist (run `cargo xtask fmu`)".into());
    }
    let ests = built_fmus(root, "TremorImuEstimator");
    let n = cfg.fmu_rest_samples;
    let rest = native_rest(SEED_FMU_REST, n);
    let freqs = cfg.sweep_frequencies_hz();
    let mirrors: Vec<_> = freqs
        .par_iter()
        .map(|&f| sweep_inputs_and_mirror(f, sweep_samples(f, cfg.sweep_transient_s, cfg.sweep_min_window_s)))
        .collect();
    let nt = (cfg.tremor_duration_s / T_S).round() as usize;
    let tremor = tremor_run(nt);
    let tremor_core: Columns = [(
        TIP_X.to_string(),
        imu_mirror_tip_x(&tremor.inputs, true, SEED_TREMOR, tremor.initial_velocity_w),
    )]
    .into();

    let mut plan = Vec::new();
    for (label, p) in &imus {
        let (job, core) = rest_job(p, SEED_FMU_REST, &rest);
        plan.push(Planned {
            scenario: Scenario::Rest,
            fmi: label.clone(),
            job,
            core,
        });
        for (u, m, _) in &mirrors {
            plan.push(Planned {
                scenario: Scenario::Sweep,
                fmi: label.clone(),
                job: sweep_job(p, u),
                core: [(TIP_X.to_string(), m.clone())].into(),
            });
        }
        plan.push(Planned {
            scenario: Scenario::Tremor,
            fmi: label.clone(),
            job: tremor_job(p, &tremor, SEED_TREMOR),
            core: tremor_core.clone(),
        });
    }
    for (label, p) in &ests {
        let (job, core) = estimator_job(p, &rest.0);
        plan.push(Planned {
            scenario: Scenario::Estimator,
            fmi: label.clone(),
            job,
            core,
        });
    }
    let jobs: Vec<Job> = plan.iter().map(|p| p.job.clone()).collect();
    let steps: usize = jobs.iter().map(|j| j.n).sum();
    if progress.enabled {
        eprintln!(
            "verify: running {} FMU jobs ({steps} steps) with the fmi crate ({} samples at rest, {} sweep frequencies, {} s tremor per FMU)",
            jobs.len(),
            n,
            freqs.len(),
            cfg.tremor_duration_s
        );
    }
    let got = fmi_crate::run_all(&jobs)?;
    let fmpy = if cfg.run_fmpy {
        if progress.enabled {
            eprintln!("verify: running the same {} jobs through FMPy", jobs.len());
        }
        match run_python(root, out, &jobs) {
            Ok(v) => Ok(v),
            Err(e) => {
                eprintln!("verify: FMPy cross-check not run: {e}");
                Err(e)
            }
        }
    } else {
        Err("not run in this configuration (FMPy runs the same scenarios in `cargo xtask verify` and in verification/python)".to_string())
    };
    let mut r = FmuResults {
        engine: format!(
            "FMUs of fmu/dist (TremorImu: {}; TremorImuEstimator: {}) loaded in-process with the fmi crate 0.8 (FMI 2.0 and FMI 3.0 importers), variables by name from each FMU's modelDescription.xml, co-simulation with communication step T = 1 ms on FMPy's calling sequence (inputs of row k set before doStep(kT, T), row 0 also at initialisation: sample k >= 1 sees the inputs of (k - 1) T); same inputs and seeds as the native mirrors. FMPy simulate_fmu on the same {} jobs: {}.",
            imus.iter().map(|x| x.0.as_str()).collect::<Vec<_>>().join(", "),
            if ests.is_empty() {
                "none".to_string()
            } else {
                ests.iter().map(|x| x.0.as_str()).collect::<Vec<_>>().join(", ")
            },
            jobs.len(),
            match &fmpy {
                Ok(_) => "run, compared bit for bit with the fmi-crate runs (chk.fmu.*.fmpy_agrees)".to_string(),
                Err(e) => e.clone(),
            }
        ),
        ..Default::default()
    };

    // Agreement: fmi crate vs core library, FMPy vs fmi crate, per scenario and FMI version.
    let mut groups: BTreeMap<(Scenario, String), (usize, usize, usize, usize, usize)> = BTreeMap::new();
    for (i, p) in plan.iter().enumerate() {
        let (_, d, t) = compare(&got[i], &p.core)?;
        let g = groups.entry((p.scenario, p.fmi.clone())).or_default();
        g.0 += 1;
        g.1 += d;
        g.2 += t;
        if let Ok(f) = &fmpy {
            let all: Columns = p.job.outputs.iter().map(|n| (n.clone(), got[i][n].clone())).collect();
            let (_, d2, t2) = compare(&f[i], &all)?;
            g.3 += d2;
            g.4 += t2;
        }
    }
    let (nr, nw, _) = &rest;
    let ident = persample_identity_error(nr, nw, 2000);
    r.checks.push(FmuCheck {
        id: "chk.fmu.persample_identity".into(),
        requirement: "T1-VAR-6A-THXY".into(),
        description: "Natively, (T/2)(Omega[k+1] - Omega[k]) of a continuous run equals the one-step increment from a known state (increment_6a) with readings k, k+1".into(),
        passed: ident < 1e-6,
        detail: format!("max relative difference {ident:.2e} over 2000 pairs"),
    });
    for ((sc, label), (runs, d, t, d2, t2)) in &groups {
        r.checks.push(FmuCheck {
            id: format!("chk.fmu.{label}.{}.bit_identical", sc.name()),
            requirement: sc.requirement().into(),
            description: format!("{} through the {label} FMU (fmi crate) is bit-identical to the core library on the FMU's sample schedule", sc.what()),
            passed: *d == 0,
            detail: format!("{runs} run(s), {t} values, {d} differ"),
        });
        if fmpy.is_ok() {
            r.checks.push(FmuCheck {
                id: format!("chk.fmu.{label}.{}.fmpy_agrees", sc.name()),
                requirement: sc.requirement().into(),
                description: format!("{} through the {label} FMU: FMPy simulate_fmu is bit-identical to the fmi-crate run of the same job", sc.what()),
                passed: *d2 == 0,
                detail: format!("{runs} run(s), {t2} values, {d2} differ"),
            });
        }
    }

    let of = |sc: Scenario, label: &str| -> Vec<&Columns> {
        plan.iter()
            .zip(&got)
            .filter(|(p, _)| p.scenario == sc && p.fmi == label)
            .map(|(_, g)| g)
            .collect()
    };

    // Figures at rest, from the fmi2 run.
    if let Some(v) = of(Scenario::Rest, "fmi2").first().copied() {
        let vec3 = |q: &str| -> Result<Vec<Vector3<f64>>, String> {
            let (x, y, z) = (
                col(v, &format!("{q}.x"))?,
                col(v, &format!("{q}.y"))?,
                col(v, &format!("{q}.z"))?,
            );
            Ok((0..n).map(|k| Vector3::new(x[k], y[k], z[k])).collect())
        };
        let omega = vec3("estimate.angular_velocity_b")?;
        let ang = persample_angles(&omega);
        let c6m = per_sample_covariance_6a(
            &EstimatorConfig::paper_default(),
            &BodyState::at_rest(UnitQuaternion::identity()),
            &[AccelParams::adxl202e_paper().white_noise_variance_mps2_sq(T_S); 6],
        )
        .expect("valid");
        for (d, name) in ["theta_x", "theta_y", "theta_z"].iter().enumerate() {
            let m = ang.len() as u64;
            let s2 = ang.iter().map(|x| x[d] * x[d]).sum::<f64>() / (m - 1) as f64
                - ang.iter().map(|x| x[d]).sum::<f64>().powi(2) / (m * (m - 1)) as f64;
            let ci = variance_interval(s2, m, Z95);
            let ci9 = variance_interval(s2, m, Z999);
            let req = if d == 2 { "T1-VAR-6A-THZ" } else { "T1-VAR-6A-THXY" };
            let reqs = if d == 2 { "T1-STD-6A-THZ" } else { "T1-STD-6A-THXY" };
            r.figures.push(FmuFigure {
                id: format!("t1.var.6a.{name}.mc_fmu"),
                requirement: req.into(),
                quantity: format!("6A variance of {name} through the TremorImu FMU ({m} disjoint pairs)"),
                value: s2 * DEG2_PER_RAD2,
                unit: "deg^2".into(),
                ci95: Some([ci.lo * DEG2_PER_RAD2, ci.hi * DEG2_PER_RAD2]),
            });
            r.figures.push(FmuFigure {
                id: format!("t1.std.6a.{name}.mc_fmu"),
                requirement: reqs.into(),
                quantity: format!("6A std of {name} through the TremorImu FMU"),
                value: (s2 * DEG2_PER_RAD2).sqrt(),
                unit: "deg".into(),
                ci95: Some([(ci.lo * DEG2_PER_RAD2).sqrt(), (ci.hi * DEG2_PER_RAD2).sqrt()]),
            });
            let c = c6m.angle_b_rad2[(d, d)];
            r.checks.push(FmuCheck {
                id: format!("chk.fmu.mc_vs_cov.{name}"),
                requirement: req.into(),
                description: "FMU Monte Carlo 99.9 % interval contains the covariance at the sensor model's variance"
                    .into(),
                passed: ci9.contains(c),
                detail: format!(
                    "cov {:.4e} deg^2 in [{:.4e}, {:.4e}]",
                    c * DEG2_PER_RAD2,
                    ci9.lo * DEG2_PER_RAD2,
                    ci9.hi * DEG2_PER_RAD2
                ),
            });
        }
        for ch in Channel::ALL.iter() {
            let x = col(v, &format!("readings.{}", ch.name()))?;
            let m = x.len() as f64;
            let mean = x.iter().sum::<f64>() / m;
            let s2 = x.iter().map(|y| (y - mean).powi(2)).sum::<f64>() / (m - 1.0);
            let ci = variance_interval(s2, x.len() as u64, Z95);
            r.figures.push(FmuFigure {
                id: format!("fmu.rest.reading_variance.{}", ch.name()),
                requirement: "T1-VAR-6A-D".into(),
                quantity: format!("variance of reading {} at rest through the FMU", ch.name()),
                value: s2 * 1e6,
                unit: "mm^2/s^4".into(),
                ci95: Some([ci.lo * 1e6, ci.hi * 1e6]),
            });
        }
        let tip = vec3("estimate.tremor_tip_displacement_w")?;
        let discard = (cfg.e2e_discard_s / T_S).round() as usize;
        let (_, band, _) = rest_statistics(&tip, discard.min(n / 2), cfg.welch_segment);
        r.rest = Some(FmuRest {
            samples: n,
            band_rms_um: band.map(|b| b.sqrt() * 1e6),
        });
    }

    // Sweeps, per FMI version; the native response (core library, no FMU schedule) once.
    let native: Vec<Complex<f64>> = freqs
        .par_iter()
        .zip(&mirrors)
        .map(|(&f, (_, m, truth))| {
            let (_, nat) = imu_run(&sweep_trajectory(SweepKind::Translation, f), m.len(), false, 0, None);
            gain_phase(
                &nat.iter().map(|v| v.x).collect::<Vec<_>>(),
                truth,
                f,
                cfg.sweep_transient_s,
                cfg.sweep_min_window_s,
            )
        })
        .collect();
    for (label, _) in &imus {
        let mut resp = Vec::new();
        let (mut dg, mut dp) = (Vec::new(), Vec::new());
        for (i, v) in of(Scenario::Sweep, label).into_iter().enumerate() {
            let f = freqs[i];
            let h = gain_phase(
                col(v, TIP_X)?,
                &mirrors[i].2,
                f,
                cfg.sweep_transient_s,
                cfg.sweep_min_window_s,
            );
            let expect = native[i] * Complex::from_polar(1.0, -2.0 * std::f64::consts::PI * f * T_S);
            dg.push((db(h) - db(expect)).abs());
            dp.push((h.arg() - expect.arg()).to_degrees().abs());
            resp.push((h.re, h.im));
        }
        let worst = (nan_max(dg), nan_max(dp));
        r.checks.push(FmuCheck {
            id: if label == "fmi2" { "chk.fmu.sweep.delay".into() } else { format!("chk.fmu.{label}.sweep.delay") },
            requirement: "R-BW".into(),
            description: format!("{label} FMU response = native response x exp(-j w T) (the one-sample feedthrough delay) within 1e-3 dB / 0.01 deg"),
            passed: worst.0 < 1e-3 && worst.1 < 0.01,
            detail: format!("max |dgain| {:.2e} dB, max |dphase| {:.2e} deg", worst.0, worst.1),
        });
        r.sweeps.push(FmuSweep {
            fmi: label.clone(),
            fmu: format!("{label} TremorImu, fmi crate"),
            freqs_hz: freqs.clone(),
            response: resp,
            timing_note: "outputs at t_k against the true tip at t_k; the FMU's zero-order-hold input schedule adds one sample (1 ms) of delay, -3.6 deg at 10 Hz".into(),
        });
    }

    // Tremor tracking, per FMI version.
    let start = (cfg.e2e_discard_s / T_S).round() as usize;
    for (label, _) in &imus {
        if let Some(v) = of(Scenario::Tremor, label).first().copied() {
            r.tremor.push(tremor_metrics(label, col(v, TIP_X)?, &tremor, start));
        }
    }
    // R-CANCEL through the estimator and manipulator FMUs (`fmu_cancel`); a failure to run
    // is a failed check, so R-CANCEL is not evaluated.
    if let Err(e) = crate::fmu_cancel::run(root, fmpy.is_ok().then_some(out), &mut r) {
        r.checks.push(FmuCheck {
            id: "chk.fmu.cancel.ran".into(),
            requirement: "R-CANCEL".into(),
            description: "The cancellation chain ran through the TremorImuEstimator and Manipulator FMUs".into(),
            passed: false,
            detail: e,
        });
    }
    if progress.enabled {
        eprintln!("verify: running the drift-bounded FMU jobs (R-DRIFT-REST, R-TREMOR-DB, R-RES-E2E-DB)");
    }
    r.drift = crate::fmu_drift::run(cfg, root, &mut r.checks)?;
    Ok(r)
}
