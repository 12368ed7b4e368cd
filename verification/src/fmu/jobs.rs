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

use crate::fmu::fmi_crate::{Columns, Job};
use crate::fmu::results::FmuTremor;
use crate::numerics::stats::{nan_max, nan_min};
use crate::run::scenario::*;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use tremor_imu::analysis::{increment_6a, known_state};
use tremor_imu::estimator::{AllAccelerometerEstimator, Estimate, EstimatorConfig};
use tremor_imu::geometry::Geometry;
use tremor_imu::kinematics::{BodyState, Trajectory, specific_forces};
use tremor_imu::sensor::{AccelParams, AccelerometerArray};
use tremor_imu::{Channel, Readings};

/// Input names of TremorImu, in [`inputs_of`] order.
pub use tremor_imu_fmu::reference::IMU_INPUTS as INPUTS;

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

pub(crate) fn column(v: &Value, name: &str) -> Result<Vec<f64>, String> {
    v.get(name)
        .and_then(|c| c.as_array())
        .map(|a| a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect())
        .ok_or_else(|| format!("FMU result has no column {name}"))
}

pub(crate) fn col<'a>(c: &'a Columns, name: &str) -> Result<&'a [f64], String> {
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

/// The TremorImuEstimator's inputs `readings.<channel>`, one row per sample.
pub fn readings_columns(readings: &[Readings]) -> BTreeMap<String, Vec<f64>> {
    Channel::ALL
        .iter()
        .enumerate()
        .map(|(c, ch)| {
            (
                format!("readings.{}", ch.name()),
                readings.iter().map(|r| r[c]).collect(),
            )
        })
        .collect()
}

/// TremorImuEstimator fed recorded readings (one row per sample): the job and the core library
/// on the FMU's zero-order-hold schedule (sample 0 with row 0, sample k >= 1 with row k - 1).
pub fn estimator_job(fmu: &Path, readings: &[Readings]) -> (Job, Columns) {
    let inputs = readings_columns(readings);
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
/// verification), not the FMUs' default, the drift-bounded estimator.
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
