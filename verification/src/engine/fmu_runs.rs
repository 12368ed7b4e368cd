//! Every FMU job of the verify run: the TremorImu and TremorImuEstimator jobs of R-RES-E2E, R-BW
//! and R-TREMOR, then the R-CANCEL and drift-bounded jobs of their families; run with the `fmi`
//! crate and, when configured, through FMPy, with the bit-identity checks and the FMU figures.

use crate::fmu::fmi_crate::{self, Columns, Job};
use crate::fmu::jobs::*;
use crate::fmu::results::{FmuCheck, FmuFigure, FmuRest, FmuResults, FmuSweep};
use crate::numerics::response::{db, gain_phase, rest_statistics, sweep_samples};
use crate::numerics::stats::{Z95, Z999, nan_max, variance_interval};
use crate::run::Progress;
use crate::run::config::RunConfig;
use crate::run::scenario::*;
use nalgebra::{Complex, UnitQuaternion, Vector3};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use tremor_imu::analysis::{DEG2_PER_RAD2, per_sample_covariance_6a};
use tremor_imu::estimator::EstimatorConfig;
use tremor_imu::kinematics::BodyState;
use tremor_imu::sensor::AccelParams;
use tremor_imu::{Channel, Readings};

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Scenario {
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

pub(crate) struct Planned {
    pub(crate) scenario: Scenario,
    pub(crate) fmi: String,
    pub(crate) job: Job,
    pub(crate) core: Columns,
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
            "FMUs of fmu/dist (TremorImu: {}; TremorImuEstimator: {}) loaded in-process with the fmi crate 0.8 \
                (FMI 2.0 and FMI 3.0 importers), variables by name from each FMU's modelDescription.xml, \
                co-simulation with communication step T = 1 ms on FMPy's calling sequence (inputs of row k set \
                before doStep(kT, T), row 0 also at initialisation: sample k >= 1 sees the inputs of (k - 1) T); \
                same inputs and seeds as the native mirrors. FMPy simulate_fmu on the same {} jobs: {}.",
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

    agreement_checks(&plan, &got, &fmpy, &rest, &mut r)?;
    let of = |sc: Scenario, label: &str| results_of(&plan, &got, sc, label);

    // Figures at rest, from the fmi2 run.
    if let Some(v) = of(Scenario::Rest, "fmi2").first().copied() {
        rest_figures(cfg, v, &mut r)?;
    }

    sweep_figures(cfg, &freqs, &mirrors, &imus, &plan, &got, &mut r)?;

    // Tremor tracking, per FMI version.
    let start = (cfg.e2e_discard_s / T_S).round() as usize;
    for (label, _) in &imus {
        if let Some(v) = of(Scenario::Tremor, label).first().copied() {
            r.tremor.push(tremor_metrics(label, col(v, TIP_X)?, &tremor, start));
        }
    }
    // R-CANCEL through the estimator and manipulator FMUs (`fmu_cancel`); a failure to run
    // is a failed check, so R-CANCEL is not evaluated.
    if let Err(e) = crate::requirements::cancel::fmu::run(cfg, root, fmpy.is_ok().then_some(out), &mut r) {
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
    r.drift = crate::requirements::drift::fmu::run(cfg, root, &mut r.checks)?;
    if progress.enabled {
        eprintln!("verify: running the bias FMU jobs (R-BIAS-REST, R-BIAS-MOTION)");
    }
    r.bias = crate::requirements::bias::fmu::run(root, &mut r.checks)?;
    Ok(r)
}

/// The fmi-crate results of the jobs of `sc` on the `label` FMU, in plan order.
fn results_of<'a>(plan: &[Planned], got: &'a [Columns], sc: Scenario, label: &str) -> Vec<&'a Columns> {
    plan.iter()
        .zip(got)
        .filter(|(p, _)| p.scenario == sc && p.fmi == label)
        .map(|(_, g)| g)
        .collect()
}

/// Agreement: fmi crate vs core library, FMPy vs fmi crate, per scenario and FMI version.
fn agreement_checks(
    plan: &[Planned],
    got: &[Columns],
    fmpy: &Result<Vec<Columns>, String>,
    rest: &(Vec<Readings>, Vec<Vector3<f64>>, Vec<Vector3<f64>>),
    r: &mut FmuResults,
) -> Result<(), String> {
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
    Ok(())
}

/// Figures at rest from one run `v` of TremorImu: per-sample angle variances, reading
/// variances, the 8-12 Hz tip noise.
fn rest_figures(cfg: &RunConfig, v: &Columns, r: &mut FmuResults) -> Result<(), String> {
    let n = cfg.fmu_rest_samples;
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
    Ok(())
}

/// Sweeps, per FMI version; the native response (core library, no FMU schedule) once.
fn sweep_figures(
    cfg: &RunConfig,
    freqs: &[f64],
    mirrors: &[(Vec<[f64; 13]>, Vec<f64>, Vec<f64>)],
    imus: &[(String, PathBuf)],
    plan: &[Planned],
    got: &[Columns],
    r: &mut FmuResults,
) -> Result<(), String> {
    let native: Vec<Complex<f64>> = freqs
        .par_iter()
        .zip(mirrors)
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
    for (label, _) in imus {
        let mut resp = Vec::new();
        let (mut dg, mut dp) = (Vec::new(), Vec::new());
        for (i, v) in results_of(plan, got, Scenario::Sweep, label).into_iter().enumerate() {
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
            freqs_hz: freqs.to_vec(),
            response: resp,
            timing_note: "outputs at t_k against the true tip at t_k; the FMU's zero-order-hold input schedule adds one sample (1 ms) of delay, -3.6 deg at 10 Hz".into(),
        });
    }
    Ok(())
}
