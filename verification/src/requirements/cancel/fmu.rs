//! R-CANCEL through the FMUs: the chain of [`crate::requirements::cancel::chain`] with the TremorImuEstimator and
//! Manipulator FMUs (FMI 2.0 and 3.0), stage by stage (the manipulator moves the tip, not the
//! handle the IMU is on, so nothing feeds back): stage 1 the estimator FMU fed the recorded
//! readings of the native sensor model, stage 2 the manipulator FMU fed stage 1's
//! `tremor.cancel_command_b` as it came out of the FMU, with the true tip displacement and
//! attitude. On FMPy's calling sequence each stage adds one sample of delay
//! ([`crate::fmu::jobs`]): the estimator's, made up by one sample more of `cancel.lead`, and the
//! manipulator's command hold, which the native chain has too. The native mirror is
//! [`crate::requirements::cancel::chain::ChainConfig::fmu`]; the attenuation is computed from the FMU's actuator
//! displacement with the same code as the native figure.
//!
//! The cases: the tonal scenario and the replayed recording per preset, the safety scenarios
//! with the paper sensor, and members of R-CANCEL's stochastic ensemble per preset
//! ([`crate::requirements::cancel::ensemble::fmu_members`]). The tonal, replay and member runs
//! are each scored from the FMUs' outputs (actuator, {B} tremor estimate, supervisor gain) as
//! an ensemble member is natively ([`ensemble::score_ahead`]): the attenuation over the second
//! half beside the causal bound of the same FMU run, at the FMU chain's horizon
//! ([`crate::requirements::cancel::ensemble::bound_ahead`]). The noise-free preset is
//! `cancel.noise_scale` 0 ([`Sensor::canceller_noise_scale`]).

use crate::fmu::fmi_crate::{self, Columns, Job};
use crate::fmu::jobs::{built_fmus, compare, readings_columns, run_python};
use crate::fmu::results::{FmuCheck, FmuEnsembleMember, FmuFigure, FmuResults};
use crate::requirements::cancel::chain::{self as cancel, ChainConfig, ChainOutput, Motion, Sensor};
use crate::requirements::cancel::{bound, ensemble, replay, safe};
use crate::run::config::RunConfig;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use rayon::prelude::*;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use tremor_imu::Channel;
use tremor_imu::estimator::EstimatorConfig;

pub(crate) const REQ: &str = "R-CANCEL";
pub(crate) const XYZ: [&str; 3] = ["x", "y", "z"];

pub(crate) fn names(prefix: &str) -> Vec<String> {
    XYZ.iter().map(|a| format!("{prefix}.{a}")).collect()
}

pub(crate) fn vec_columns(prefix: &str, x: &[Vector3<f64>]) -> Columns {
    XYZ.iter()
        .enumerate()
        .map(|(k, a)| (format!("{prefix}.{a}"), x.iter().map(|v| v[k]).collect()))
        .collect()
}

pub(crate) fn vectors(c: &Columns, prefix: &str) -> Result<Vec<Vector3<f64>>, String> {
    let col = |a: &str| {
        c.get(&format!("{prefix}.{a}"))
            .ok_or_else(|| format!("FMU result has no column {prefix}.{a}"))
    };
    let (x, y, z) = (col("x")?, col("y")?, col("z")?);
    Ok((0..x.len()).map(|k| Vector3::new(x[k], y[k], z[k])).collect())
}

/// Stage 1: the estimator FMU on the mirror's readings, with the mirror's initial state, lead,
/// noise variances and the scale of the canceller's noise model
/// ([`Sensor::canceller_noise_scale`]: `cancel.noise_scale` 0 expresses the noise-free sensor).
pub(crate) fn estimator_job(fmu: &Path, sensor: Sensor, cfg: &ChainConfig, m: &ChainOutput) -> (Job, Columns) {
    let s0 = &m.body[0];
    // The truth's quaternion as it is: the FMU normalises it once, as the mirror's
    // `initial_attitude` does (a second normalisation would move its last bits).
    let q = s0.attitude_wb.quaternion();
    let mut sv: BTreeMap<String, Value> = BTreeMap::new();
    sv.insert("estimator.variant".into(), json!(3));
    sv.insert("cancel.lead".into(), json!(cfg.lead_s));
    // The native sensor models do not clip, but the estimator FMU's screening takes a reading
    // at or beyond `screening.range` (default 2 g, the ADXL-202E's full scale) as railed and
    // replaces it. Where the run's readings reach that (the handpiece-vibration scenarios of
    // R-CANCEL-SAFE), the FMU is given a range above them, so that both see the same readings.
    let peak = m
        .readings
        .iter()
        .flat_map(|r| r.iter())
        .fold(0.0f64, |a, x| a.max(x.abs()));
    if peak >= SCREENING_RANGE_MPS2 {
        sv.insert("screening.range".into(), json!(2.0 * peak));
    }
    for (c, x) in ["w", "x", "y", "z"].iter().zip([q.w, q.i, q.j, q.k]) {
        sv.insert(format!("estimator.initial.attitude_wb.{c}"), json!(x));
    }
    for (k, a) in XYZ.iter().enumerate() {
        sv.insert(
            format!("estimator.initial.angular_velocity_b.{a}"),
            json!(s0.angular_velocity_b_radps[k]),
        );
        sv.insert(format!("estimator.initial.velocity_w.{a}"), json!(s0.velocity_w_mps[k]));
    }
    sv.insert("cancel.noise_scale".into(), json!(sensor.canceller_noise_scale()));
    let var = sensor.estimator().channel_noise_variance_mps2_sq;
    for (c, ch) in Channel::ALL.iter().enumerate() {
        sv.insert(format!("estimator.channel_noise_variance.{}", ch.name()), json!(var[c]));
    }
    let inputs = readings_columns(&m.readings);
    let mut outputs = names("tremor.cancel_command_b");
    outputs.extend(names("tremor.estimate_b"));
    outputs.extend(names("tremor.frequency_b"));
    let mut core = vec_columns("tremor.cancel_command_b", &m.command_b);
    core.extend(vec_columns("tremor.estimate_b", &m.estimate_b));
    core.extend(vec_columns("tremor.frequency_b", &m.frequency_hz));
    (
        Job {
            fmu: fmu.into(),
            n: m.readings.len(),
            start_values: sv,
            inputs,
            outputs,
        },
        core,
    )
}

/// Stage 2: the manipulator FMU on stage 1's command, the true tip displacement and attitude.
/// Its mirror: the actuator displacement of the chain, and the tip output of row j =
/// (tip input + attitude input x actuator displacement) with the inputs of row j - 1.
pub(crate) fn manipulator_job(fmu: &Path, command: &Columns, m: &ChainOutput) -> (Job, Columns) {
    let tip_b = EstimatorConfig::paper_default().geometry.tip();
    let tip0 = m.body[0].point_position_w(&tip_b);
    let tip: Vec<Vector3<f64>> = m.body.iter().map(|b| b.point_position_w(&tip_b) - tip0).collect();
    let mut inputs: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for a in XYZ {
        inputs.insert(
            format!("command_b.{a}"),
            command[&format!("tremor.cancel_command_b.{a}")].clone(),
        );
    }
    inputs.extend(vec_columns("instrument.tip_displacement_w", &tip));
    for (c, name) in ["w", "x", "y", "z"].iter().enumerate() {
        inputs.insert(
            format!("instrument.attitude_wb.{name}"),
            m.body.iter().map(|b| b.attitude_wb.coords[(c + 3) % 4]).collect(),
        );
    }
    let unit = |b: &tremor_imu::kinematics::BodyState| {
        let q = b.attitude_wb.quaternion();
        UnitQuaternion::from_quaternion(Quaternion::new(q.w, q.i, q.j, q.k))
    };
    let tip_out: Vec<Vector3<f64>> = (0..m.body.len())
        .map(|j| {
            let i = j.saturating_sub(1);
            tip[i] + unit(&m.body[i]) * m.actuator_b[j]
        })
        .collect();
    let mut outputs = names("actuator.displacement_b");
    outputs.extend(names("tip_displacement_w"));
    let mut core = vec_columns("actuator.displacement_b", &m.actuator_b);
    core.extend(vec_columns("tip_displacement_w", &tip_out));
    (
        Job {
            fmu: fmu.into(),
            n: m.body.len(),
            start_values: BTreeMap::new(),
            inputs,
            outputs,
        },
        core,
    )
}

/// The estimator FMU's default `screening.range`, m/s^2 (2 g).
pub use tremor_imu_fmu::models::tremor_imu_estimator::DEFAULT_RANGE_MPS2 as SCREENING_RANGE_MPS2;

/// What a case of the FMU chain is judged on.
#[derive(Clone, Copy)]
enum Kind {
    /// R-CANCEL's tonal scenario.
    Tonal,
    /// R-CANCEL-REPLAY's recording.
    Replay,
    /// An R-CANCEL-SAFE scenario: its key and motion.
    Safe(&'static str, Motion<'static>),
    /// Member `i` of R-CANCEL's stochastic ensemble ([`ensemble::ensemble`]).
    Ensemble(usize),
}

/// One run of the FMU chain: the preset, what it is judged on, whether FMPy runs it too.
#[derive(Clone, Copy)]
struct Case {
    sensor: Sensor,
    kind: Kind,
    fmpy: bool,
}

/// The FMU cases: R-CANCEL's tonal scenario and R-CANCEL-REPLAY's recording with every preset;
/// the safety scenarios of R-CANCEL-SAFE's FMU part ([`safe::fmu_scenarios`]) with every preset,
/// FMPy on the paper sensor's; R-CANCEL's ensemble members of `cfg.cancel_ensemble_fmu_families`
/// ([`ensemble::fmu_members`]) with every preset, FMPy on those of [`ensemble::FMPY_FAMILY`]
/// only.
fn cases(cfg: &RunConfig) -> Vec<Case> {
    let case = |sensor, kind, fmpy| Case { sensor, kind, fmpy };
    let mut v: Vec<Case> = Vec::new();
    for kind in [Kind::Tonal, Kind::Replay] {
        v.extend(Sensor::ALL.iter().map(|&s| case(s, kind, true)));
    }
    for s in Sensor::ALL {
        v.extend(
            safe::fmu_scenarios()
                .into_iter()
                .map(|(k, m)| case(s, Kind::Safe(k, m), s == Sensor::Paper)),
        );
    }
    let ens = ensemble::ensemble(cfg.cancel_ensemble_seeds);
    for s in Sensor::ALL {
        for i in ensemble::fmu_members(cfg.cancel_ensemble_seeds, &cfg.cancel_ensemble_fmu_families) {
            let m = ens.member(i).expect("member");
            let fmpy = (m.q, m.centre_frequency_hz) == ensemble::FMPY_FAMILY;
            v.push(case(s, Kind::Ensemble(i), fmpy));
        }
    }
    v
}

impl Case {
    /// The native mirror on the FMU schedule.
    fn mirror(&self, cfg: &RunConfig) -> (ChainConfig, ChainOutput) {
        let c = ChainConfig::fmu(self.sensor);
        match self.kind {
            Kind::Tonal => (c, cancel::run(&c, &cancel::tremor_motion)),
            Kind::Replay => (c, cancel::run(&c, &replay::replay_motion)),
            Kind::Safe(_, motion) => (c, cancel::run(&c, motion)),
            Kind::Ensemble(i) => {
                let base = ChainConfig {
                    duration_s: cfg.cancel_ensemble_duration_s,
                    ..c
                };
                let (_, c, o) = ensemble::member_run(&ensemble::ensemble(cfg.cancel_ensemble_seeds), i, &base);
                (c, o)
            }
        }
    }

    /// The requirement, the key in the check ids and the description of the case.
    fn ids(&self, cfg: &RunConfig) -> (&'static str, String, String) {
        let (key, label) = (self.sensor.key(), self.sensor.label());
        match self.kind {
            Kind::Tonal => (REQ, key.to_string(), label.to_string()),
            Kind::Replay => (
                replay::ID,
                format!("{key}.replay"),
                format!("{label}, replayed recording"),
            ),
            Kind::Safe(k, _) => (safe::ID, format!("{key}.{k}"), format!("{label}, {k}")),
            Kind::Ensemble(i) => {
                let m = ensemble::ensemble(cfg.cancel_ensemble_seeds).member(i).expect("member");
                (
                    REQ,
                    format!(
                        "{key}.ensemble.{}",
                        ensemble::member_key(m.seed, m.q, m.centre_frequency_hz)
                    ),
                    format!(
                        "{label}, stochastic ensemble member seed {}, Q {}, {} Hz",
                        m.seed, m.q, m.centre_frequency_hz
                    ),
                )
            }
        }
    }
}

/// The FMU pairs of `root`: (FMI label, TremorImuEstimator, Manipulator).
fn pairs(root: &Path) -> Vec<(String, PathBuf, PathBuf)> {
    let mans = built_fmus(root, "Manipulator");
    built_fmus(root, "TremorImuEstimator")
        .into_iter()
        .filter_map(|(l, e)| mans.iter().find(|(m, _)| *m == l).map(|(_, m)| (l, e, m.clone())))
        .collect()
}

/// Ensemble members per batch: the mirrors and FMU results of one batch are held at a time.
const BATCH: usize = 9;

/// Run both stages for every case of [`cases`] on every built FMI version, the scenarios in one
/// batch, then the ensemble members in batches of [`BATCH`]; push the checks and figures into
/// `r`. `fmpy_out`: where FMPy's job files go (None: FMPy not run).
pub fn run(cfg: &RunConfig, root: &Path, fmpy_out: Option<&Path>, r: &mut FmuResults) -> Result<(), String> {
    let pairs = pairs(root);
    if pairs.is_empty() {
        return Err("no TremorImuEstimator + Manipulator FMU pair in fmu/dist (run `cargo xtask fmu`)".into());
    }
    let (members, scenarios): (Vec<Case>, Vec<Case>) = cases(cfg)
        .into_iter()
        .partition(|c| matches!(c.kind, Kind::Ensemble(_)));
    run_batch(cfg, root, &pairs, &scenarios, fmpy_out, r)?;
    for batch in members.chunks(BATCH) {
        run_batch(cfg, root, &pairs, batch, fmpy_out, r)?;
    }
    Ok(())
}

/// The stage-1 and stage-2 jobs of every case on every pair, and their results: (FMI label,
/// case index, estimator job and core columns, manipulator job and core columns, FMU results
/// of both stages).
struct Staged {
    plan: Vec<(String, usize)>,
    jobs: [Vec<Job>; 2],
    core: [Vec<Columns>; 2],
    got: [Vec<Columns>; 2],
}

fn stages(
    pairs: &[(String, PathBuf, PathBuf)],
    cases: &[Case],
    mirrors: &[(ChainConfig, ChainOutput)],
) -> Result<Staged, String> {
    let mut plan = Vec::new();
    let (mut jobs1, mut core1) = (Vec::new(), Vec::new());
    for (label, est, _) in pairs {
        for (i, c) in cases.iter().enumerate() {
            let (mut job, mut core) = estimator_job(est, c.sensor, &mirrors[i].0, &mirrors[i].1);
            if !matches!(c.kind, Kind::Safe(..)) {
                // The bound's input and the supervisor's gain, for the run's score.
                job.outputs.extend(names(ESTIMATE_B));
                job.outputs.extend(names(GAIN_B));
                core.extend(vec_columns(ESTIMATE_B, &mirrors[i].1.band_b));
                core.extend(vec_columns(GAIN_B, &mirrors[i].1.gain));
            }
            plan.push((label.clone(), i));
            jobs1.push(job);
            core1.push(core);
        }
    }
    let got1 = fmi_crate::run_all(&jobs1)?;
    // Stage 2, on stage 1's own outputs.
    let (mut jobs2, mut core2) = (Vec::new(), Vec::new());
    for (k, (label, i)) in plan.iter().enumerate() {
        let man = &pairs.iter().find(|p| &p.0 == label).expect("pair").2;
        let (job, core) = manipulator_job(man, &got1[k], &mirrors[*i].1);
        jobs2.push(job);
        core2.push(core);
    }
    let got2 = fmi_crate::run_all(&jobs2)?;
    Ok(Staged {
        plan,
        jobs: [jobs1, jobs2],
        core: [core1, core2],
        got: [got1, got2],
    })
}

/// The estimator FMU's {B} tremor output (the bound's input) and the supervisor's gain.
const ESTIMATE_B: &str = "estimate.tremor_tip_displacement_b";
const GAIN_B: &str = "tremor.cancel_gain_b";

/// FMPy on the jobs of the cases it runs, both stages; per job of `s`, its FMPy results (None
/// where FMPy does not run the case), or why FMPy failed.
type FmpyRuns = Result<Vec<Option<[Columns; 2]>>, String>;

fn fmpy_runs(root: &Path, out: &Path, cases: &[Case], s: &Staged) -> FmpyRuns {
    let picked: Vec<usize> = (0..s.plan.len()).filter(|&k| cases[s.plan[k].1].fmpy).collect();
    let mut v: Vec<Option<[Columns; 2]>> = vec![None; s.plan.len()];
    if picked.is_empty() {
        return Ok(v);
    }
    let pick = |jobs: &[Job]| picked.iter().map(|&k| jobs[k].clone()).collect::<Vec<_>>();
    let a = run_python(root, out, &pick(&s.jobs[0]))?;
    let b = run_python(root, out, &pick(&s.jobs[1]))?;
    for ((k, a), b) in picked.into_iter().zip(a).zip(b) {
        v[k] = Some([a, b]);
    }
    Ok(v)
}

fn run_batch(
    cfg: &RunConfig,
    root: &Path,
    pairs: &[(String, PathBuf, PathBuf)],
    cases: &[Case],
    fmpy_out: Option<&Path>,
    r: &mut FmuResults,
) -> Result<(), String> {
    let mirrors: Vec<(ChainConfig, ChainOutput)> = cases.par_iter().map(|c| c.mirror(cfg)).collect();
    let s = stages(pairs, cases, &mirrors)?;
    let fmpy = fmpy_out.map(|out| fmpy_runs(root, out, cases, &s));
    for (k, (label, i)) in s.plan.iter().enumerate() {
        let case = &cases[*i];
        let (req, key, what) = case.ids(cfg);
        let (_, d1, t1) = compare(&s.got[0][k], &s.core[0][k])?;
        let (_, d2, t2) = compare(&s.got[1][k], &s.core[1][k])?;
        r.checks.push(FmuCheck {
            id: format!("chk.fmu.{label}.cancel.{key}.bit_identical"),
            requirement: req.into(),
            description: format!(
                "Cancellation chain through the {label} TremorImuEstimator and Manipulator FMUs (fmi crate), {what}: the command, estimate and frequency of the estimator FMU and the actuator displacement and tip of the manipulator FMU are bit-identical to the core library on the FMU schedule"
            ),
            passed: d1 + d2 == 0,
            detail: format!("estimator {t1} values, {d1} differ; manipulator {t2} values, {d2} differ"),
        });
        if let Some(f) = fmpy.as_ref().filter(|_| case.fmpy) {
            let what = match case.kind {
                Kind::Ensemble(_) => format!(
                    "{what} (for its cost FMPy runs this one of the preset's ensemble members through the FMUs, Q {}, {} Hz)",
                    ensemble::FMPY_FAMILY.0,
                    ensemble::FMPY_FAMILY.1
                ),
                _ => what.clone(),
            };
            r.checks.push(fmpy_check(f, k, &s, label, req, &key, &what)?);
        }
        let (c, m) = &mirrors[*i];
        // The physical tip: true tremor plus the FMU's actuator displacement in {W}.
        let disp = vectors(&s.got[1][k], "actuator.displacement_b")?;
        let act: Vec<Vector3<f64>> = (0..m.tremor_w.len()).map(|j| m.body[j].attitude_wb * disp[j]).collect();
        let quantity = format!("{what}, through the {label} TremorImuEstimator and Manipulator FMUs");
        let figure = |id: String, requirement: &str, quantity: String, value: f64| FmuFigure {
            id,
            requirement: requirement.into(),
            quantity,
            value,
            unit: "dB".into(),
            ci95: None,
        };
        // The run's score from the FMUs' outputs: the actuator, the estimator's {B} output and
        // the supervisor's gain; the truth of the mirror.
        let score = |act: Vec<Vector3<f64>>| -> Result<ensemble::Scored, String> {
            let o = ChainOutput {
                actuator_w: act,
                band_b: vectors(&s.got[0][k], ESTIMATE_B)?,
                gain: vectors(&s.got[0][k], GAIN_B)?,
                ..m.clone()
            };
            Ok(ensemble::score_ahead(&o, ensemble::bound_ahead(c)))
        };
        match case.kind {
            Kind::Safe(scenario, _) => {
                let (change, _) = safe::change_db(&m.tremor_w, &act, crate::run::scenario::T_S);
                let id = format!("cancel_safe.fmu.{label}.{}.{scenario}.change_db", case.sensor.key());
                r.figures.push(figure(id, safe::ID, quantity, change));
            }
            Kind::Tonal | Kind::Replay => {
                let sc = score(act)?;
                let id = match case.kind {
                    Kind::Tonal => format!("cancel.fmu.{label}.{}", case.sensor.key()),
                    _ => format!("cancel_replay.fmu.{label}.{}", case.sensor.key()),
                };
                r.figures.push(figure(
                    format!("{id}.attenuation"),
                    req,
                    format!("{quantity}: {}", bound::ATTENUATION),
                    sc.attenuation_db,
                ));
                r.figures.push(figure(
                    format!("{id}.bound"),
                    req,
                    format!("{quantity}: {}", bound::BOUND),
                    sc.bound_db,
                ));
            }
            Kind::Ensemble(member) => {
                let sc = score(act)?;
                r.cancel_ensemble.push(FmuEnsembleMember {
                    fmi: label.clone(),
                    sensor: case.sensor.key().into(),
                    member,
                    attenuation_db: sc.attenuation_db,
                    bound_db: sc.bound_db,
                    mean_gain: sc.mean_gain,
                    fmpy: case.fmpy && fmpy.is_some(),
                });
            }
        }
    }
    Ok(())
}

/// The FMPy check of job `k` of `s`, a job of a case FMPy runs.
fn fmpy_check(
    fmpy: &FmpyRuns,
    k: usize,
    s: &Staged,
    label: &str,
    req: &str,
    key: &str,
    what: &str,
) -> Result<FmuCheck, String> {
    let (passed, detail) = match fmpy {
        Ok(v) => match &v[k] {
            Some([a, b]) => {
                let (_, e1, n1) = compare(a, &s.got[0][k])?;
                let (_, e2, n2) = compare(b, &s.got[1][k])?;
                (e1 + e2 == 0, format!("{} values, {} differ", n1 + n2, e1 + e2))
            }
            None => (false, "FMPy did not return this job".to_string()),
        },
        Err(e) => (false, format!("FMPy not run: {e}")),
    };
    Ok(FmuCheck {
        id: format!("chk.fmu.{label}.cancel.{key}.fmpy_agrees"),
        requirement: req.into(),
        description: format!(
            "Cancellation chain, {label}, {what}: FMPy simulate_fmu is bit-identical to the fmi-crate runs of both stages"
        ),
        passed,
        detail,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FMU cases of a configuration (`FMU_CONFIG=full`, default the test configuration)
    /// with the built FMUs, fmi crate only (`FMU_FMPY=1`: FMPy too; `FMU_MEMBERS=0`: no
    /// ensemble member): every check, figure and ensemble member printed, with the time they
    /// took (`cargo test --release -p verification --lib cancel::fmu::tests::print -- --ignored
    /// --nocapture`).
    #[test]
    #[ignore]
    fn print() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let env = |k: &str, v: &str| std::env::var(k).is_ok_and(|x| x == v);
        let mut cfg = if env("FMU_CONFIG", "full") {
            RunConfig::full()
        } else {
            RunConfig::test()
        };
        if env("FMU_MEMBERS", "0") {
            cfg.cancel_ensemble_fmu_families.clear();
        }
        let out = root.join("target").join("verification-fmu-print");
        std::fs::create_dir_all(&out).unwrap();
        let t0 = std::time::Instant::now();
        let mut r = FmuResults::default();
        run(&cfg, &root, env("FMU_FMPY", "1").then_some(out.as_path()), &mut r).unwrap();
        eprintln!("{} cases in {:.1} s", cases(&cfg).len(), t0.elapsed().as_secs_f64());
        for c in &r.checks {
            eprintln!("{} {}: {}", if c.passed { "ok  " } else { "FAIL" }, c.id, c.detail);
        }
        for f in &r.figures {
            eprintln!("{}: {:.3} {}", f.id, f.value, f.unit);
        }
        for m in &r.cancel_ensemble {
            eprintln!(
                "{} {} member {}: {:.3} dB, bound {:.3} dB, gain {:.3}",
                m.fmi, m.sensor, m.member, m.attenuation_db, m.bound_db, m.mean_gain
            );
        }
    }

    /// Where the estimator FMU first departs from the core library on a case (`FMU_CASE`, an
    /// index into [`cases`]), printed per column.
    #[test]
    #[ignore]
    fn first_difference() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let i: usize = std::env::var("FMU_CASE").ok().and_then(|v| v.parse().ok()).unwrap_or(5);
        let cfg = RunConfig::test();
        let case = cases(&cfg)[i];
        let (s, (_, name, _)) = (case.sensor, case.ids(&cfg));
        let (c, m) = case.mirror(&cfg);
        let ests = built_fmus(&root, "TremorImuEstimator");
        let (mut job, mut core) = estimator_job(&ests[0].1, s, &c, &m);
        // The estimator itself, natively, on the FMU schedule (row j takes sample j - 1).
        let mut ecfg = tremor_imu::analysis::known_state(&s.estimator(), &m.body[0]);
        ecfg.initial.attitude_wb = cancel::initial_attitude(&m.body[0]);
        let mut est = tremor_imu::estimator::AllAccelerometerEstimator::new(ecfg).unwrap();
        let w: Vec<Vector3<f64>> = (0..m.readings.len())
            .map(|j| est.step(&m.readings[j.saturating_sub(1)]).angular_velocity_b_radps)
            .collect();
        job.outputs.extend(names("estimate.angular_velocity_b"));
        core.extend(vec_columns("estimate.angular_velocity_b", &w));
        let got = fmi_crate::run_all(&[job]).unwrap();
        for (col, w) in &core {
            let g = &got[0][col];
            if let Some(k) = g.iter().zip(w).position(|(a, b)| a.to_bits() != b.to_bits()) {
                eprintln!("{name}: {col} first differs at row {k}: FMU {} core {}", g[k], w[k]);
            }
        }
    }
}
