//! The evaluation engine: every requirement of the register, three ways where it applies
//! (paper and closed form as printed, as-built covariance, Monte Carlo), natively and
//! through the FMUs.
//!
//! # Adding a requirement (fail closed)
//! 1. Add it to `register.toml`, with `fmu = "required"` if its acceptance text says
//!    "natively and through the FMU" (`"reported"` if FMU figures are only reported).
//! 2. Write an evaluator `fn my_req(cx: &mut Ctx)` called from [`evaluate`]: record figures with
//!    `cx.b.fig`, and at least one evidence check with `cx.b.check` (a requirement without one is
//!    "not evaluated").
//! 3. Put every figure the acceptance text decides on into an [`Acceptance`] with its bound
//!    (`a.native(what, value, Bound::Below(1.0))`, `a.fmu(..)` for figures through the FMU) and
//!    hand it over with `cx.verdict(id, a, findings)`. Never compute a verdict yourself: [`decide`]
//!    makes it from the criteria, the run's figures and checks and the FMU evidence, and gives
//!    "not evaluated" (listing what was missing) for a missing or non-finite figure, a missing
//!    or failed check, or missing required FMU evidence.
//! 4. Fold over axes with [`nan_max`] / [`nan_min`] (never `f64::max` from 0.0) and take roots
//!    of estimates with [`sqrt_floor0`], so that a NaN reaches the verdict.

use crate::config::RunConfig;
use crate::fmu::FmuResults;
use crate::register::{Register, Requirement};
use crate::report::{Builder, Method, Plots, Report, RequirementResult, Summary, Verdict, fmt, fmt_ci};
use crate::scenario::*;
use crate::signal::{Welch, sine_fit};
use crate::stats::{
    Interval, LogRatio, Moments, Z95, Z999, mean_interval, nan_max, nan_min, parallel_moments, rel_diff, splitmix64,
    sqrt_floor0, variance_interval,
};
use crate::verdict::{Acceptance, Bound, Evidence, decide};
use nalgebra::{Complex, UnitQuaternion, Vector3};
use rayon::prelude::*;
use std::collections::BTreeMap;
use tremor_imu::analysis::{
    DEG2_PER_RAD2, PerSampleCovariance, eq17_as_printed, eq21_gyro_angle_variance, eq26_as_printed, fused_std,
    per_sample_covariance_3g3a, per_sample_covariance_6a, six_a_angle_covariance_closed_form,
};
use tremor_imu::estimator::BandPassConfig;
use tremor_imu::estimator::{AllAccelerometerEstimator, ConventionalConfig, EstimatorConfig, OmegaVariant};
use tremor_imu::filter::BandPass;
use tremor_imu::geometry::{Geometry, PAPER_D1_M, PAPER_D2_M, PAPER_D3_M, PaperClosure};
use tremor_imu::kinematics::{BodyState, TREMOR_BAND_HZ, Tremor, ideal_readings};
use tremor_imu::sensor::{AccelParams, GyroParams, PAPER_ACCEL_VARIANCE_MPS2_SQ, PAPER_GYRO_VARIANCE_DEG2PS2};

const AXES: [&str; 3] = ["x", "y", "z"];

/// Progress reporting on stderr (indicatif), off in tests.
pub struct Progress {
    pub enabled: bool,
}

impl Progress {
    fn bar(&self, len: u64, msg: &str) -> Option<indicatif::ProgressBar> {
        if !self.enabled {
            return None;
        }
        let b = indicatif::ProgressBar::new(len);
        b.set_style(
            indicatif::ProgressStyle::with_template("{msg:>28} [{bar:40}] {pos}/{len} ({eta})")
                .expect("valid template")
                .progress_chars("=> "),
        );
        b.set_message(msg.to_string());
        Some(b)
    }
}

/// Everything the requirement verdicts are decided from.
struct Ctx<'a> {
    cfg: &'a RunConfig,
    reg: &'a Register,
    b: Builder,
    plots: Plots,
    results: BTreeMap<String, (Acceptance, Vec<String>)>,
    fmu: Option<&'a FmuResults>,
    /// Why the FMU part is missing (None: it ran).
    fmu_missing: Option<&'a str>,
    progress: &'a Progress,
    /// Other estimator variants evaluated on a requirement's acceptance criterion (reported
    /// beside the requirement's verdict, not decided on): (requirement, variant, criteria).
    variants: Vec<(String, String, Acceptance)>,
}

impl<'a> Ctx<'a> {
    fn new(
        cfg: &'a RunConfig,
        reg: &'a Register,
        fmu: Result<&'a FmuResults, &'a str>,
        progress: &'a Progress,
    ) -> Self {
        Ctx {
            cfg,
            reg,
            b: Builder::default(),
            plots: Plots::default(),
            results: BTreeMap::new(),
            fmu: fmu.ok(),
            fmu_missing: fmu.err(),
            progress,
            variants: Vec::new(),
        }
    }

    /// Hand over the evaluated acceptance criterion of `id`; the verdict is decided in
    /// [`assemble`] by [`decide`], once every figure and check of the run is in.
    fn verdict(&mut self, id: &str, acceptance: Acceptance, findings: Vec<String>) {
        assert!(self.reg.get(id).is_some(), "requirement {id} is not in the register");
        let old = self.results.insert(id.into(), (acceptance, findings));
        assert!(old.is_none(), "requirement {id} evaluated twice");
    }
}

/// Run the register in configuration `cfg`; `fmu` holds the FMU runs, or why they are missing
/// (requirements that need them are then "not evaluated").
pub fn evaluate(
    cfg: &RunConfig,
    reg: &Register,
    fmu: Result<&FmuResults, &str>,
    progress: &Progress,
) -> (Report, Plots) {
    let mut cx = Ctx::new(cfg, reg, fmu, progress);
    configurations(&mut cx);
    let ps = per_sample(&mut cx);
    table1(&mut cx, &ps);
    eq17(&mut cx, &ps);
    eq26(&mut cx, &ps);
    resolution_per_sample(&mut cx, &ps);
    resolution_end_to_end(&mut cx);
    bandwidth(&mut cx);
    tremor(&mut cx);
    drift::drift(&mut cx);
    cancellation::cancel(&mut cx);
    design::design(&mut cx);
    fmu_checks(&mut cx);
    let (mut report, plots) = assemble(cx);
    let start = std::time::Instant::now();
    report.credibility = Some(crate::credibility::evaluate(cfg, &report));
    report
        .host
        .insert("credibility_s".into(), format!("{:.1}", start.elapsed().as_secs_f64()));
    (report, plots)
}

#[path = "evaluate_drift.rs"]
pub(crate) mod drift;

#[path = "evaluate_cancel.rs"]
mod cancellation;

#[path = "evaluate_design.rs"]
mod design;

fn configurations(cx: &mut Ctx) {
    let n = cx.cfg.mc_trials;
    cx.b.config("persample.paper", "Values printed in the paper (Table I) and the paper's closed forms evaluated as printed: eq. (21) with 2.0 deg^2/s^2, eq. (26) with d1 = 20, d2 = 100, d3 = 12 mm, eq. (17).");
    cx.b.config("persample.cov", "Eq. (25) through the as-built estimator (analysis::per_sample_covariance_6a / _3g3a) at rest, Z_B up, T = 1 ms, default geometry (P12 = [-24, 24, 0] mm, P13 = [-12, 12, 100] mm, P23 = [12, -12, 100] mm), l1 = 150 mm; 3850 mm^2/s^4 per accelerometer channel, 2.0 deg^2/s^2 per gyro axis. Per-sample definition of review note 8.");
    cx.b.config("persample.mc", &format!("{n} trials per design through the as-built estimator (increment_6a / increment_3g3a) and the sensor model: AccelParams::adxl202e_paper() (3846.8 mm^2/s^4 per sample), GyroParams::tokin_cg16d_paper(); 6A: trials in chunks of 4096, four at a time on the lanes of one estimator, lane l of chunk c drawing consecutive pairs of samples from one array seeded splitmix64(base + 4 c + l) (the paper preset is memoryless, so the pairs are independent trials); 3G-3A: trial i from a fresh array and gyro triad seeded splitmix64(base + i); 3G-3A tri-axial accelerometer = channels a1x, a2y, a1z of an array at the origin of {{B}}. Gaussian chi-square (Wilson-Hilferty) 95 % interval of the variance."));
    cx.b.config(
        "persample.mc.scaled",
        &format!(
            "{} trials as persample.mc with every sensor position scaled by k = 2.",
            cx.cfg.mc_trials_scaled
        ),
    );
    cx.b.config("e2e.native", &format!("At rest, Z_B up, AccelParams::adxl202e_paper() (6A) or plus GyroParams::tokin_cg16d_paper() (3G-3A), default band-pass {}-{} Hz, l1 = 150 mm; {} runs of {} s, first {} s discarded; Welch PSD (Hann, {} samples, 50 % overlap) integrated over 8-12 Hz; t interval (95 %) over runs of the mean square, square-rooted.", BandPassConfig::default().highpass_hz, BandPassConfig::default().lowpass_hz, cx.cfg.e2e_runs, cx.cfg.e2e_duration_s, cx.cfg.e2e_discard_s, cx.cfg.welch_segment));
    cx.b.config("bw.native", &format!("Sine per frequency ({} per decade, 1-100 Hz), noise off, phase -pi/2, default initial conditions; core library (sensor model + 6A estimator); least-squares gain/phase of tremor-band tip X_W vs true tip X_W after {} s, over whole periods (>= max({} s, 4 periods)); -3 dB by linear interpolation in log f (grid) and by bisection (refined).", cx.cfg.sweep_per_decade, cx.cfg.sweep_transient_s, cx.cfg.sweep_min_window_s));
    cx.b.config("bw.model", "Analytic response: band-pass (filter::BandPass::response) times the trapezoidal double integration [(w T / 2) / tan(w T / 2)]^2.");
    cx.b.config("tremor.native", &format!("Tremor::paper_default(), known initial state, AccelParams::adxl202e_paper() seed {SEED_TREMOR:#x} (or noise off), {} s, analysed after {} s along X_W.", cx.cfg.tremor_duration_s, cx.cfg.e2e_discard_s));
    if let Some(f) = cx.fmu {
        let e = f.engine.clone();
        cx.b.config("fmu", &e);
    }
}

// ---- per-sample figures -----------------------------------------------------------------------

/// Covariances and Monte Carlo moments of the per-sample increments.
struct PerSample {
    /// At the paper's variances (3850 mm^2/s^4, 2.0 deg^2/s^2).
    c6: PerSampleCovariance,
    c3: PerSampleCovariance,
    /// At the sensor model's variances (what the Monte Carlo draws).
    c6m: PerSampleCovariance,
    c3m: PerSampleCovariance,
    m6: Moments<9>,
    m3: Moments<9>,
}

fn diag(c: &PerSampleCovariance, k: usize) -> f64 {
    match k / 3 {
        0 => c.angle_b_rad2[(k % 3, k % 3)],
        1 => c.origin_displacement_w_m2[(k % 3, k % 3)],
        _ => c.tip_displacement_w_m2[(k % 3, k % 3)],
    }
}

/// Display scale of quantity k of the 9-vector: deg^2 for angles, mm^2 for displacements.
fn var_scale(k: usize) -> f64 {
    if k < 3 { DEG2_PER_RAD2 } else { 1e6 }
}

fn per_sample(cx: &mut Ctx) -> PerSample {
    let rest = BodyState::at_rest(UnitQuaternion::identity());
    let c6cfg = EstimatorConfig::paper_default();
    let c3cfg = ConventionalConfig::paper_default();
    let gv = PAPER_GYRO_VARIANCE_DEG2PS2 / DEG2_PER_RAD2;
    let av = PAPER_ACCEL_VARIANCE_MPS2_SQ;
    let accel = AccelParams::adxl202e_paper();
    let gyro = GyroParams::tokin_cg16d_paper();
    let avm = accel.white_noise_variance_mps2_sq(T_S);
    let gvm = gyro.white_noise_variance_radps_sq(T_S);
    let c6 = per_sample_covariance_6a(&c6cfg, &rest, &[av; 6]).expect("valid");
    let c3 = per_sample_covariance_3g3a(&c3cfg, &rest, gv, av).expect("valid");
    let c6m = per_sample_covariance_6a(&c6cfg, &rest, &[avm; 6]).expect("valid");
    let c3m = per_sample_covariance_3g3a(&c3cfg, &rest, gvm, avm).expect("valid");
    let n = cx.cfg.mc_trials;
    let bar = cx.progress.bar(n, "Monte Carlo 6A");
    let m6 = per_sample_mc_6a(n, bar.as_ref(), &c6cfg, &accel, SEED_MC_6A).expect("the paper preset is memoryless");
    if let Some(b) = bar {
        b.finish()
    }
    let bar = cx.progress.bar(n, "Monte Carlo 3G-3A");
    let m3 = parallel_moments(n, bar.as_ref(), |i| {
        trial_3g3a(&c3cfg, &accel, &gyro, splitmix64(SEED_MC_3G3A + i))
    });
    if let Some(b) = bar {
        b.finish()
    }
    PerSample {
        c6,
        c3,
        c6m,
        c3m,
        m6,
        m3,
    }
}

fn axes_of(meas: &str) -> Vec<(usize, &'static str)> {
    match meas {
        "theta_xy" => vec![(0, "theta_x"), (1, "theta_y")],
        "theta_z" => vec![(2, "theta_z")],
        _ => vec![(3, "d_x"), (4, "d_y"), (5, "d_z")],
    }
}

/// The printed Table I value of a cell, read from the register (an input, not a result).
fn printed(reg: &Register, design: &str, kind: &str, meas: &str) -> f64 {
    reg.requirements
        .iter()
        .filter_map(|r| r.table1.as_ref())
        .find(|c| c.design == design && c.kind == kind && c.measurement == meas)
        .map(|c| c.printed)
        .unwrap_or_else(|| panic!("register has no Table I cell {design} {kind} {meas}"))
}

/// The paper's closed form of a variance cell, as printed (None: not derived in the paper).
fn closed_form_variance(reg: &Register, design: &str, meas: &str) -> Option<(f64, &'static str)> {
    let (xy, z) = eq26_as_printed(PAPER_D1_M * 1e3, PAPER_D2_M * 1e3, PAPER_D3_M * 1e3);
    match (design, meas) {
        ("3G-3A", "theta_xy" | "theta_z") => {
            Some((eq21_gyro_angle_variance(PAPER_GYRO_VARIANCE_DEG2PS2, T_S), "eq. (21)"))
        }
        ("6A", "theta_xy") => Some((xy, "eq. (26a)")),
        ("6A", "theta_z") => Some((z, "eq. (26b)")),
        // Eq. (17), corrected (note 6): the fused variance is half the single-sensor one.
        ("6A", "d") => Some((
            printed(reg, "3G-3A", "variance", "d") * fused_std(1.0, 1.0).powi(2),
            "eq. (17) on the printed 3G-3A value",
        )),
        _ => None,
    }
}

fn design_key(d: &str) -> &'static str {
    if d == "6A" { "6a" } else { "3g3a" }
}

fn table1(cx: &mut Ctx, ps: &PerSample) {
    let cells: Vec<Requirement> = cx
        .reg
        .requirements
        .iter()
        .filter(|r| r.table1.is_some())
        .cloned()
        .collect();
    // Evidence checks, once per design and quantity.
    for (design, cm, m) in [("6A", &ps.c6m, &ps.m6), ("3G-3A", &ps.c3m, &ps.m3)] {
        for k in 0..6 {
            let req = if k < 2 {
                "theta_xy"
            } else if k == 2 {
                "theta_z"
            } else {
                "d"
            };
            let rid = format!(
                "T1-VAR-{}-{}",
                design.replace('-', ""),
                match req {
                    "theta_xy" => "THXY",
                    "theta_z" => "THZ",
                    _ => "D",
                }
            );
            let name = axes_of(req).into_iter().find(|a| a.0 == k).map(|a| a.1).unwrap_or("?");
            let s2 = m.variance(k);
            let ci = variance_interval(s2, m.n, Z999);
            let ci95 = variance_interval(s2, m.n, Z95);
            let c = diag(cm, k);
            let sc = var_scale(k);
            cx.b.check(
                &format!("chk.t1.mc_vs_cov.{}.{name}", design_key(design)),
                &rid,
                "Monte Carlo 99.9 % interval of the variance contains the covariance at the sensor model's variance",
                ci.contains(c),
                format!(
                    "cov {} in MC {} (95 %: {}, inside: {})",
                    fmt(c * sc),
                    fmt_ci(&ci.map(|x| x * sc)),
                    fmt_ci(&ci95.map(|x| x * sc)),
                    ci95.contains(c)
                ),
            );
        }
    }
    let closed =
        six_a_angle_covariance_closed_form(&Geometry::paper_default(), &[PAPER_ACCEL_VARIANCE_MPS2_SQ; 6], T_S);
    let rel = rel_diff(&ps.c6.angle_b_rad2, &closed);
    cx.b.check(
        "chk.t1.cov6a_vs_closed_form",
        "T1-VAR-6A-THXY",
        "Linearised 6A angle covariance equals the closed form (T^4/16) P_D^-1 diag(2(s_i^2+s_j^2)) P_D^-T",
        rel < 1e-6,
        format!("relative difference {rel:.2e}"),
    );
    let e21 = eq21_gyro_angle_variance(PAPER_GYRO_VARIANCE_DEG2PS2 / DEG2_PER_RAD2, T_S);
    let worst = nan_max((0..3).map(|k| (ps.c3.angle_b_rad2[(k, k)] / e21 - 1.0).abs()));
    cx.b.check(
        "chk.t1.cov3g3a_vs_eq21",
        "T1-VAR-3G3A-THXY",
        "Linearised 3G-3A angle covariance equals eq. (21)",
        worst < 1e-6,
        format!("max relative difference {worst:.2e}"),
    );

    for r in cells {
        let c = r.table1.as_ref().expect("cell");
        let (design, kind, meas) = (c.design.as_str(), c.kind.as_str(), c.measurement.as_str());
        let id = r.id.clone();
        let mut findings = Vec::new();
        let mut acc = Acceptance::new();
        let paper = c.printed;
        match kind {
            "variance" | "std" => {
                let dk = design_key(design);
                let is_std = kind == "std";
                let unit = c.unit.clone();
                let kk = if is_std { "std" } else { "var" };
                let fig_base = format!("t1.{kk}.{dk}.{meas}");
                cx.b.fig(
                    &format!("{fig_base}.paper"),
                    &id,
                    &format!("Table I {design} {kind} {meas}"),
                    Method::Paper,
                    paper,
                    &unit,
                    None,
                    "persample.paper",
                );
                if let Some((cf, which)) = closed_form_variance(cx.reg, design, meas) {
                    let v = if is_std { cf.sqrt() } else { cf };
                    cx.b.fig(
                        &format!("{fig_base}.closed_form"),
                        &id,
                        &format!("{which} as printed"),
                        Method::ClosedForm,
                        v,
                        &unit,
                        None,
                        "persample.paper",
                    );
                    findings.push(format!(
                        "closed form {which} as printed: {} {unit} (printed/closed form = {})",
                        fmt(v),
                        fmt(paper / v)
                    ));
                } else {
                    findings.push("no closed form in the paper (review note 9: the translational variances of Table I are not derived)".into());
                }
                let (cov, m) = if design == "6A" {
                    (&ps.c6, &ps.m6)
                } else {
                    (&ps.c3, &ps.m3)
                };
                for (k, name) in axes_of(meas) {
                    let sc = var_scale(k);
                    let cv = diag(cov, k) * sc;
                    let s2 = m.variance(k);
                    let ci = variance_interval(s2, m.n, Z95).map(|x| x * sc);
                    let (cv_d, mc_d, ci_d) = if is_std {
                        (cv.sqrt(), (s2 * sc).sqrt(), ci.map(f64::sqrt))
                    } else {
                        (cv, s2 * sc, ci)
                    };
                    cx.b.fig(
                        &format!("t1.{kk}.{dk}.{name}.cov"),
                        &id,
                        &format!("{design} {kind} of {name}"),
                        Method::Covariance,
                        cv_d,
                        &unit,
                        None,
                        "persample.cov",
                    );
                    cx.b.fig(
                        &format!("t1.{kk}.{dk}.{name}.mc"),
                        &id,
                        &format!("{design} {kind} of {name}"),
                        Method::MonteCarlo,
                        mc_d,
                        &unit,
                        Some(ci_d),
                        "persample.mc",
                    );
                    if is_std {
                        let cm = if design == "6A" { &ps.c6m } else { &ps.c3m };
                        let c = diag(cm, k).sqrt();
                        let ci9 = variance_interval(s2, m.n, Z999).map(f64::sqrt);
                        cx.b.check(
                            &format!("chk.t1.std.mc_vs_cov.{dk}.{name}"),
                            &id,
                            "Monte Carlo 99.9 % interval of the std contains the covariance std at the sensor model's variance",
                            ci9.contains(c),
                            format!("cov {} in MC {}", fmt(c * sc.sqrt()), fmt_ci(&ci9.map(|x| x * sc.sqrt()))),
                        );
                    }
                    let ratio = cv_d / paper;
                    let pass = acc.native(
                        format!("{name}: as-built (covariance) / printed"),
                        ratio,
                        Bound::Within { target: 1.0, tol: 0.02 },
                    );
                    findings.push(format!(
                        "{name}: as built {} {unit} (covariance), Monte Carlo {} {} {unit}; printed {}; as-built / printed = {}{}",
                        fmt(cv_d), fmt(mc_d), fmt_ci(&ci_d), fmt(paper), fmt(ratio), if pass { "" } else { " (beyond 2 %)" }
                    ));
                    if !is_std {
                        cx.plots
                            .table1
                            .push((format!("{design} var {name}"), paper, cv_d, mc_d, ci_d.lo, ci_d.hi));
                    }
                }
                if is_std {
                    let pv = printed(cx.reg, design, "variance", meas);
                    findings.push(format!(
                        "paper internal consistency: sqrt(printed variance {}) = {} against the printed std {}",
                        fmt(pv),
                        fmt(pv.sqrt()),
                        fmt(paper)
                    ));
                }
                findings.extend(cause(
                    design,
                    meas,
                    ps,
                    printed(cx.reg, design, "variance", meas),
                    cx.reg,
                ));
            }
            _ => {
                // % reduction of the std, 6A vs 3G-3A.
                let fig_base = format!("t1.red.{meas}");
                cx.b.fig(
                    &format!("{fig_base}.paper"),
                    &id,
                    &format!("Table I % reduction {meas}"),
                    Method::Paper,
                    paper,
                    "%",
                    None,
                    "persample.paper",
                );
                let cf = if meas == "d" {
                    (1.0 - eq17_as_printed(1.0, 1.0)) * 100.0
                } else {
                    let (v6, _) = closed_form_variance(cx.reg, "6A", meas).expect("closed form");
                    let (v3, _) = closed_form_variance(cx.reg, "3G-3A", meas).expect("closed form");
                    (1.0 - (v6 / v3).sqrt()) * 100.0
                };
                cx.b.fig(
                    &format!("{fig_base}.closed_form"),
                    &id,
                    if meas == "d" {
                        "1 - eq. (17) as printed"
                    } else {
                        "1 - sqrt(eq. 26 / eq. 21)"
                    },
                    Method::ClosedForm,
                    cf,
                    "%",
                    None,
                    "persample.paper",
                );
                findings.push(format!("closed form as printed: {} %", fmt(cf)));
                for (k, name) in axes_of(meas) {
                    let red = (1.0 - (diag(&ps.c6, k) / diag(&ps.c3, k)).sqrt()) * 100.0;
                    let redm = (1.0 - (diag(&ps.c6m, k) / diag(&ps.c3m, k)).sqrt()) * 100.0;
                    let lr = LogRatio::independent(&ps.m6, k, &ps.m3, k).of_std();
                    let mc = (1.0 - lr.value.exp()) * 100.0;
                    let to_red = |z: f64| lr.interval(z).map(|x| (1.0 - x.exp()) * 100.0);
                    cx.b.fig(
                        &format!("{fig_base}.{name}.cov"),
                        &id,
                        &format!("% reduction of the std of {name}"),
                        Method::Covariance,
                        red,
                        "%",
                        None,
                        "persample.cov",
                    );
                    cx.b.fig(
                        &format!("{fig_base}.{name}.mc"),
                        &id,
                        &format!("% reduction of the std of {name}"),
                        Method::MonteCarlo,
                        mc,
                        "%",
                        Some(to_red(Z95)),
                        "persample.mc",
                    );
                    cx.b.check(&format!("chk.t1.red.{name}"), &id, "Monte Carlo 99.9 % interval of the reduction (normal approximation of the log std ratio) contains the covariance value at the sensor model's variances", to_red(Z999).contains(redm), format!("cov {} % in {}", fmt(redm), fmt_ci(&to_red(Z999))));
                    let pass = acc.native(
                        format!("{name}: as-built reduction (covariance), %"),
                        red,
                        Bound::Within {
                            target: paper,
                            tol: 0.5,
                        },
                    );
                    findings.push(format!(
                        "{name}: as built {} % (covariance), Monte Carlo {} % {}; printed {} %{}",
                        fmt(red),
                        fmt(mc),
                        fmt_ci(&to_red(Z95)),
                        fmt(paper),
                        if pass { "" } else { " (beyond 0.5 pp)" }
                    ));
                }
            }
        }
        cx.verdict(&id, acc, findings);
    }
}

/// Where the as-built value differs from the paper, what the numbers show.
fn cause(design: &str, meas: &str, ps: &PerSample, paper_value: f64, reg: &Register) -> Vec<String> {
    let mut out = Vec::new();
    match (design, meas) {
        ("6A", "theta_xy" | "theta_z") => {
            let (xy, z) = eq26_as_printed(PAPER_D1_M * 1e3, PAPER_D2_M * 1e3, PAPER_D3_M * 1e3);
            let k = if meas == "theta_z" { 2 } else { 0 };
            let cv = diag(&ps.c6, k) * DEG2_PER_RAD2;
            let e = if meas == "theta_z" { z } else { xy };
            let pv = printed(reg, "6A", "variance", meas);
            out.push(format!(
                "cause: the as-built per-sample angle error is (T^2/4) P_D^-1 (dA_D[t] + dA_D[t+T]) (checked against its closed form); its variance is {} x eq. (26) as printed and {} x Table I; Table I itself is {} x eq. (26) (review note 7). The paper's derivation of the 2.76e-8 coefficient is not given, so the factor cannot be traced further (closure sensitivity: see R-EQ26-COEF).",
                fmt(cv / e), fmt(cv / pv), fmt(pv / e)
            ));
        }
        ("6A", "d") => {
            let j = fused_force_jacobian();
            let row = |d: usize| {
                tremor_imu::Channel::ALL
                    .iter()
                    .enumerate()
                    .filter(|(c, _)| j[d][*c].abs() > 1e-12)
                    .map(|(c, ch)| format!("{:+.4} {}", j[d][c], ch.name()))
                    .collect::<Vec<_>>()
                    .join(" ")
            };
            let ss = |d: usize| j[d].iter().map(|v| v * v).sum::<f64>();
            out.push(format!(
                "cause: the as-built fusion of eq. (14), with the lever-arm terms alpha x p_i computed from the same readings (alpha = P_D^-1 A_D), gives the origin specific force f_x = {}, f_y = {}, f_z = {} (Jacobian of the first-sample estimate). On Z_B sensors 1 and 2 are symmetric about Z_B, their lever terms cancel and the weights are 1/2, 1/2 (sum of squares {}: eq. 17 holds). On X_B and Y_B the lever terms bring in the short-baseline difference a2z - a1z (|P12| = 34 mm) with weight d2 / (4 d3) = 2.083, so the sum of squared weights is {} instead of 1/2; the variance is {} x the 3G-3A value.",
                row(0), row(1), row(2), fmt(ss(2)), fmt(ss(0)), fmt(diag(&ps.c6, 3) / diag(&ps.c3, 3))
            ));
        }
        ("3G-3A", "d") => {
            let cv = diag(&ps.c3, 3) * 1e6;
            let s = PAPER_ACCEL_VARIANCE_MPS2_SQ * 1e6;
            out.push(format!(
                "cause: the as-built one-step origin displacement from a known state is (T^2/4)(a[t] + a[t+T]), variance T^4 s^2 / 8 = {} mm^2 with s^2 = 3850 mm^2/s^4; the printed {} mm^2 equals {} T^4 s^2 (ratio printed / as built = {}); the paper does not derive it (review note 9).",
                fmt(cv), fmt(paper_value), fmt(paper_value / (s * T_S.powi(4))), fmt(paper_value / cv)
            ));
        }
        _ => {}
    }
    out
}

/// Jacobian of the first-sample origin specific force estimate of the 6A estimator with respect
/// to the six readings (exact: the map is affine).
pub fn fused_force_jacobian() -> [[f64; 6]; 3] {
    let cfg = EstimatorConfig::paper_default();
    let r0 = ideal_readings(&cfg.geometry, &BodyState::at_rest(UnitQuaternion::identity()));
    let f = |r: &tremor_imu::Readings| {
        let mut e = AllAccelerometerEstimator::new(cfg).expect("valid");
        e.step(r).origin_specific_force_b_mps2
    };
    let mut j = [[0.0; 6]; 3];
    for c in 0..6 {
        let (mut p, mut m) = (r0, r0);
        p[c] += 1e-3;
        m[c] -= 1e-3;
        let d = (f(&p) - f(&m)) / 2e-3;
        for (row, v) in j.iter_mut().zip(d.iter()) {
            row[c] = (v * 1e9).round() / 1e9;
        }
    }
    j
}

fn eq17(cx: &mut Ctx, ps: &PerSample) {
    let id = "R-EQ17";
    let mut findings = Vec::new();
    let printed_ratio = eq17_as_printed(1.0, 1.0);
    cx.b.fig(
        "eq17.as_printed",
        id,
        "eq. (17) as printed, sqrt(s^2 / (s^2 + s^2)) (dimensionless)",
        Method::ClosedForm,
        printed_ratio,
        "1",
        None,
        "persample.paper",
    );
    let s = PAPER_ACCEL_VARIANCE_MPS2_SQ.sqrt();
    cx.b.fig(
        "eq17.corrected_ratio",
        id,
        "corrected eq. (17): fused std / single std",
        Method::ClosedForm,
        fused_std(s, s) / s,
        "1",
        None,
        "persample.paper",
    );
    findings.push(format!("eq. (17) as printed evaluates to {} (a ratio, review note 6); the corrected fused std is sigma/sqrt(2), ratio {}", fmt(printed_ratio), fmt(fused_std(s, s) / s)));
    let mut acc = Acceptance::new();
    let mut ok = true;
    for k in 3..6 {
        let a = AXES[k - 3];
        let r = (diag(&ps.c6, k) / diag(&ps.c3, k)).sqrt();
        let l = LogRatio::independent(&ps.m6, k, &ps.m3, k).of_std();
        let (lr, ci, ci9) = (l.value, l.interval(Z95).map(f64::exp), l.interval(Z999).map(f64::exp));
        let rm = (diag(&ps.c6m, k) / diag(&ps.c3m, k)).sqrt();
        cx.b.check(
            &format!("chk.eq17.mc_vs_cov.d_{a}"),
            id,
            "Monte Carlo 99.9 % interval of sigma_6A / sigma_3G3A (normal approximation of the log ratio) contains the covariance ratio at the sensor model's variances",
            ci9.contains(rm),
            format!("cov {} in {}", fmt(rm), fmt_ci(&ci9)),
        );
        cx.b.fig(
            &format!("eq17.ratio.d_{a}.cov"),
            id,
            &format!("sigma_6A / sigma_3G3A of the origin displacement d_{a}"),
            Method::Covariance,
            r,
            "1",
            None,
            "persample.cov",
        );
        cx.b.fig(
            &format!("eq17.ratio.d_{a}.mc"),
            id,
            &format!("sigma_6A / sigma_3G3A of the origin displacement d_{a}"),
            Method::MonteCarlo,
            lr.exp(),
            "1",
            Some(ci),
            "persample.mc",
        );
        let pass = acc.native(
            format!("d_{a}: sqrt(2) sigma_6A / sigma_3G3A (covariance)"),
            r * std::f64::consts::SQRT_2,
            Bound::Within { target: 1.0, tol: 0.01 },
        );
        ok &= pass;
        findings.push(format!(
            "d_{a}: ratio {} (covariance), {} {} (Monte Carlo); 1/sqrt(2) = 0.7071 {}",
            fmt(r),
            fmt(lr.exp()),
            fmt_ci(&ci),
            if pass { "holds" } else { "does not hold" }
        ));
    }
    if !ok {
        findings.push("cause: see T1-VAR-6A-D: on X_B and Y_B the two estimates are not independent estimates of the same quantity once the lever-arm terms are computed from the same readings (review note 9).".into());
    }
    cx.verdict(id, acc, findings);
}

fn angle_cov_at(scale: f64, closure: PaperClosure) -> PerSampleCovariance {
    let mut cfg = EstimatorConfig::paper_default();
    cfg.geometry = Geometry::paper_with(
        scale * PAPER_D1_M,
        scale * PAPER_D2_M,
        scale * PAPER_D3_M,
        closure,
        cfg.geometry.tip_distance_m(),
    )
    .expect("regular");
    per_sample_covariance_6a(
        &cfg,
        &BodyState::at_rest(UnitQuaternion::identity()),
        &[PAPER_ACCEL_VARIANCE_MPS2_SQ; 6],
    )
    .expect("valid")
}

fn eq26(cx: &mut Ctx, ps: &PerSample) {
    // Inverse-square law.
    let id = "R-EQ26-LAW";
    let mut findings = Vec::new();
    let base = angle_cov_at(1.0, PaperClosure::default());
    let mut acc = Acceptance::new();
    for k in [0.5, 2.0] {
        let c = angle_cov_at(k, PaperClosure::default());
        for d in 0..3 {
            let ratio = base.angle_b_rad2[(d, d)] / c.angle_b_rad2[(d, d)];
            cx.b.fig(
                &format!("eq26.law.k{k}.theta_{}.cov", AXES[d]),
                id,
                &format!("var(k=1)/var(k={k}) of theta_{}", AXES[d]),
                Method::Covariance,
                ratio,
                "1",
                None,
                "persample.cov",
            );
            acc.native(
                format!("k = {k}, theta_{}: var(1)/var(k) / k^2 (covariance)", AXES[d]),
                ratio / (k * k),
                Bound::Within { target: 1.0, tol: 1e-6 },
            );
            findings.push(format!(
                "k = {k}, theta_{}: var(1)/var(k) = {} (k^2 = {})",
                AXES[d],
                fmt(ratio),
                fmt(k * k)
            ));
        }
    }
    let (xy, _) = eq26_as_printed(40.0, 200.0, 24.0);
    let (xy1, _) = eq26_as_printed(20.0, 100.0, 12.0);
    cx.b.fig(
        "eq26.law.k2.closed_form",
        id,
        "eq. (26a) as printed, var(d)/var(2d)",
        Method::ClosedForm,
        xy1 / xy,
        "1",
        None,
        "persample.paper",
    );
    // Monte Carlo at k = 2.
    let mut cfg2 = EstimatorConfig::paper_default();
    cfg2.geometry = Geometry::paper_with(
        2.0 * PAPER_D1_M,
        2.0 * PAPER_D2_M,
        2.0 * PAPER_D3_M,
        PaperClosure::default(),
        cfg2.geometry.tip_distance_m(),
    )
    .expect("regular");
    let accel = AccelParams::adxl202e_paper();
    let n2 = cx.cfg.mc_trials_scaled;
    let bar = cx.progress.bar(n2, "Monte Carlo 6A, k = 2");
    let m2 =
        per_sample_mc_6a(n2, bar.as_ref(), &cfg2, &accel, SEED_MC_6A_SCALED).expect("the paper preset is memoryless");
    if let Some(b) = bar {
        b.finish()
    }
    for d in [0usize, 2] {
        let l = LogRatio::independent(&ps.m6, d, &m2, d);
        let (lr, ci, ci9) = (l.value, l.interval(Z95).map(f64::exp), l.interval(Z999).map(f64::exp));
        cx.b.fig(
            &format!("eq26.law.k2.theta_{}.mc", AXES[d]),
            id,
            &format!("var(k=1)/var(k=2) of theta_{}", AXES[d]),
            Method::MonteCarlo,
            lr.exp(),
            "1",
            Some(ci),
            "persample.mc.scaled",
        );
        cx.b.check(
            &format!("chk.eq26.law.mc.theta_{}", AXES[d]),
            id,
            "Monte Carlo 99.9 % interval of var(1)/var(2) contains 4",
            ci9.contains(4.0),
            format!("{} in {}", fmt(lr.exp()), fmt_ci(&ci9)),
        );
        findings.push(format!(
            "Monte Carlo theta_{}: var(1)/var(2) = {} {}",
            AXES[d],
            fmt(lr.exp()),
            fmt_ci(&ci)
        ));
    }
    cx.verdict(id, acc, findings);

    // sigma_x = sigma_y.
    let id = "R-EQ26-XY";
    let r = (ps.c6.angle_b_rad2[(0, 0)] / ps.c6.angle_b_rad2[(1, 1)]).sqrt();
    cx.b.fig(
        "eq26.xy.ratio.cov",
        id,
        "sigma_theta_x / sigma_theta_y (6A)",
        Method::Covariance,
        r,
        "1",
        None,
        "persample.cov",
    );
    // theta_x and theta_y increments are correlated (same readings): the log ratio's error
    // takes their sample correlation (LogRatio::paired).
    let l = LogRatio::paired(&ps.m6, 0, 1);
    let (lr, rho) = (l.value, ps.m6.correlation(0, 1));
    let ci = l.interval(Z95).map(f64::exp);
    cx.b.fig(
        "eq26.xy.var_ratio.mc",
        id,
        "var theta_x / var theta_y (6A)",
        Method::MonteCarlo,
        lr.exp(),
        "1",
        Some(ci),
        "persample.mc",
    );
    let ci9 = l.interval(Z999).map(f64::exp);
    cx.b.check("chk.eq26.xy.mc", id, "Monte Carlo 99.9 % interval of var theta_x / var theta_y (log ratio, with the sample correlation of theta_x and theta_y) contains 1", ci9.contains(1.0), format!("{} in {} (sample correlation {})", fmt(lr.exp()), fmt_ci(&ci9), fmt(rho)));
    let mut acc = Acceptance::new();
    acc.native(
        "sigma_theta_x / sigma_theta_y (covariance)",
        r,
        Bound::Within { target: 1.0, tol: 1e-9 },
    );
    cx.verdict(
        id,
        acc,
        vec![format!(
            "sigma_theta_x / sigma_theta_y = {} (covariance); Monte Carlo variance ratio {} {}",
            fmt(r),
            fmt(lr.exp()),
            fmt_ci(&ci)
        )],
    );

    // Coefficient.
    let id = "R-EQ26-COEF";
    let (xy, z) = eq26_as_printed(PAPER_D1_M * 1e3, PAPER_D2_M * 1e3, PAPER_D3_M * 1e3);
    let mut findings = Vec::new();
    let mut acc = Acceptance::new();
    for (meas, e, name) in [("theta_xy", xy, "xy"), ("theta_z", z, "z")] {
        let p = printed(cx.reg, "6A", "variance", meas);
        cx.b.fig(
            &format!("eq26.coef.{name}.closed_form"),
            id,
            &format!("eq. (26) as printed, theta_{name}"),
            Method::ClosedForm,
            e,
            "deg^2",
            None,
            "persample.paper",
        );
        cx.b.fig(
            &format!("eq26.coef.{name}.table1_over_eq26"),
            id,
            &format!("Table I / eq. (26), theta_{name}"),
            Method::ClosedForm,
            p / e,
            "1",
            None,
            "persample.paper",
        );
        acc.native(
            format!("theta_{name}: Table I / eq. (26) as printed"),
            p / e,
            Bound::Within { target: 1.0, tol: 0.02 },
        );
        findings.push(format!(
            "theta_{name}: eq. (26) = {} deg^2, Table I = {} deg^2, Table I / eq. (26) = {}",
            fmt(e),
            fmt(p),
            fmt(p / e)
        ));
    }
    for (closure, name) in [
        (PaperClosure::KeepP13P23, "keep_p13_p23"),
        (PaperClosure::KeepP12P13, "keep_p12_p13"),
        (PaperClosure::KeepP12P23, "keep_p12_p23"),
    ] {
        let c = angle_cov_at(1.0, closure);
        if closure == PaperClosure::default() {
            let rel = rel_diff(&c.angle_b_rad2, &ps.c6.angle_b_rad2);
            cx.b.check(
                "chk.eq26.coef.default_closure",
                id,
                "As-built angle covariance of the default closure through Geometry::paper_with equals that of the default geometry (the closure figures and Table I are computed alike)",
                rel < 1e-12,
                format!("relative difference {rel:.2e}"),
            );
        }
        let (vx, vz) = (
            c.angle_b_rad2[(0, 0)] * DEG2_PER_RAD2,
            c.angle_b_rad2[(2, 2)] * DEG2_PER_RAD2,
        );
        cx.b.fig(
            &format!("eq26.closure.{name}.theta_x.cov"),
            id,
            &format!("as-built var theta_x, closure {name}"),
            Method::Covariance,
            vx,
            "deg^2",
            None,
            "persample.cov",
        );
        cx.b.fig(
            &format!("eq26.closure.{name}.theta_z.cov"),
            id,
            &format!("as-built var theta_z, closure {name}"),
            Method::Covariance,
            vz,
            "deg^2",
            None,
            "persample.cov",
        );
        findings.push(format!(
            "as built, closure {name}: var theta_x = {} deg^2 ({} x eq. 26a), var theta_z = {} deg^2 ({} x eq. 26b)",
            fmt(vx),
            fmt(vx / xy),
            fmt(vz),
            fmt(vz / z)
        ));
    }
    cx.verdict(id, acc, findings);
}

fn resolution_per_sample(cx: &mut Ctx, ps: &PerSample) {
    let id = "R-RES-PS";
    let mut findings = Vec::new();
    let mut cov = [0.0; 3];
    let mut hi = [0.0; 3];
    for d in 0..3 {
        let k = 6 + d;
        let sc = 1e12; // m^2 -> um^2
        let cv = (diag(&ps.c6, k) * sc).sqrt();
        let s2 = ps.m6.variance(k);
        let ci = variance_interval(s2, ps.m6.n, Z95).map(|x| (x * sc).sqrt());
        cx.b.fig(
            &format!("res.ps.6a.tip_{}.cov", AXES[d]),
            id,
            &format!("per-sample std of the tip displacement {} (6A)", AXES[d]),
            Method::Covariance,
            cv,
            "um",
            None,
            "persample.cov",
        );
        cx.b.fig(
            &format!("res.ps.6a.tip_{}.mc", AXES[d]),
            id,
            &format!("per-sample std of the tip displacement {} (6A)", AXES[d]),
            Method::MonteCarlo,
            (s2 * sc).sqrt(),
            "um",
            Some(ci),
            "persample.mc",
        );
        let ci9 = variance_interval(s2, ps.m6.n, Z999);
        cx.b.check(
            &format!("chk.res.ps.mc_vs_cov.tip_{}", AXES[d]),
            id,
            "Monte Carlo 99.9 % interval contains the covariance (sensor model variance)",
            ci9.contains(diag(&ps.c6m, k)),
            format!(
                "cov {} um^2 in {}",
                fmt(diag(&ps.c6m, k) * sc),
                fmt_ci(&ci9.map(|x| x * sc))
            ),
        );
        let cv3 = (diag(&ps.c3, k) * sc).sqrt();
        cx.b.fig(
            &format!("res.ps.3g3a.tip_{}.cov", AXES[d]),
            id,
            &format!("per-sample std of the tip displacement {} (3G-3A)", AXES[d]),
            Method::Covariance,
            cv3,
            "um",
            None,
            "persample.cov",
        );
        let cvo = (diag(&ps.c6, 3 + d) * sc).sqrt();
        cx.b.fig(
            &format!("res.ps.6a.origin_{}.cov", AXES[d]),
            id,
            &format!("per-sample std of the origin displacement {} (6A)", AXES[d]),
            Method::Covariance,
            cvo,
            "um",
            None,
            "persample.cov",
        );
        (cov[d], hi[d]) = (cv, ci.hi);
        findings.push(format!(
            "tip {}: 6A {} um (covariance), Monte Carlo {} um; 3G-3A {} um (covariance)",
            AXES[d],
            fmt(cv),
            fmt_ci(&ci),
            fmt(cv3)
        ));
    }
    let (worst_cov, worst_hi) = (nan_max(cov), nan_max(hi));
    findings.insert(
        0,
        format!(
            "worst axis: {} um (covariance), Monte Carlo upper 95 % bound {} um, against 1 um",
            fmt(worst_cov),
            fmt(worst_hi)
        ),
    );
    let mut acc = Acceptance::new();
    acc.native("worst-axis tip std (covariance), um", worst_cov, Bound::Below(1.0));
    acc.native(
        "worst-axis Monte Carlo upper 95 % bound of the tip std, um",
        worst_hi,
        Bound::Below(1.0),
    );
    cx.verdict(id, acc, findings);
}

/// Per-run statistics of a run at rest: mean square of the output and 8-12 Hz band power
/// per axis (m^2), and the PSD per axis (m^2/Hz).
struct RunStats {
    ms: [f64; 3],
    band: [f64; 3],
    psd: [Vec<f64>; 3],
    /// |Welch total power / window-weighted mean square of the segments - 1| per axis
    /// (Parseval: zero up to rounding).
    parseval: [f64; 3],
}

pub fn rest_statistics(out: &[Vector3<f64>], discard: usize, segment: usize) -> ([f64; 3], [f64; 3], [Vec<f64>; 3]) {
    let w = Welch { segment, t_s: T_S };
    let tail = &out[discard..];
    let mut ms = [0.0; 3];
    let mut band = [0.0; 3];
    let psd = std::array::from_fn(|d| {
        let x: Vec<f64> = tail.iter().map(|v| v[d]).collect();
        ms[d] = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
        let p = w.psd(&x);
        band[d] = w.band_power(&p, TREMOR_BAND_HZ[0], TREMOR_BAND_HZ[1]);
        p
    });
    (ms, band, psd)
}

fn resolution_end_to_end(cx: &mut Ctx) {
    let n = (cx.cfg.e2e_duration_s / T_S).round() as usize;
    let discard = (cx.cfg.e2e_discard_s / T_S).round() as usize;
    let seg = cx.cfg.welch_segment;
    let runs = cx.cfg.e2e_runs;
    let bar = cx.progress.bar(2 * runs as u64, "runs at rest");
    let w = Welch { segment: seg, t_s: T_S };
    let run_stats = |out: &[Vector3<f64>]| {
        let (ms, band, psd) = rest_statistics(out, discard, seg);
        let parseval = std::array::from_fn(|d| {
            let x: Vec<f64> = out[discard..].iter().map(|v| v[d]).collect();
            (w.band_power(&psd[d], 0.0, f64::INFINITY) / w.weighted_mean_square(&x) - 1.0).abs()
        });
        if let Some(b) = &bar {
            b.inc(1)
        }
        RunStats {
            ms,
            band,
            psd,
            parseval,
        }
    };
    let s6 = rest_runs_6a(runs, n, SEED_E2E_6A, |_, out| run_stats(out));
    let s3: Vec<RunStats> = (0..runs)
        .into_par_iter()
        .map(|r| run_stats(&rest_run_3g3a(splitmix64(SEED_E2E_3G3A + r as u64), n)))
        .collect();
    if let Some(b) = bar {
        b.finish()
    }
    end_to_end_figures(cx, &s6, &s3);
}

/// R-RES-E2E from the per-run statistics of the 6A and 3G-3A runs at rest.
fn end_to_end_figures(cx: &mut Ctx, s6: &[RunStats], s3: &[RunStats]) {
    let id = "R-RES-E2E";
    let w = Welch {
        segment: cx.cfg.welch_segment,
        t_s: T_S,
    };
    let parseval = nan_max(s6.iter().chain(s3).flat_map(|r| r.parseval));
    cx.b.check(
        "chk.e2e.welch_parseval",
        id,
        "Welch PSD integrated over 0 to Nyquist equals the Hann-weighted mean square of the segments (Parseval), every run and axis, within 1e-9",
        parseval < 1e-9,
        format!("max relative difference {parseval:.2e}"),
    );
    let mut findings = Vec::new();
    let mut hi6 = [0.0; 3];
    for (design, s) in [("6a", s6), ("3g3a", s3)] {
        for d in 0..3 {
            let a = AXES[d];
            let band: Vec<f64> = s.iter().map(|r| r.band[d]).collect();
            let ms: Vec<f64> = s.iter().map(|r| r.ms[d]).collect();
            let (bm, bci) = mean_interval(&band, 0.95);
            let (mm, mci) = mean_interval(&ms, 0.95);
            let um = |x: f64| sqrt_floor0(x) * 1e6;
            cx.b.fig(
                &format!("res.e2e.{design}.band_rms_{a}"),
                id,
                &format!("tip noise at rest, RMS in 8-12 Hz, {a} ({design})"),
                Method::MonteCarlo,
                um(bm),
                "um",
                Some(bci.map(um)),
                "e2e.native",
            );
            cx.b.fig(
                &format!("res.e2e.{design}.output_rms_{a}"),
                id,
                &format!(
                    "tip noise at rest, RMS of the tremor-band output ({}-{} Hz), {a} ({design})",
                    BandPassConfig::default().highpass_hz,
                    BandPassConfig::default().lowpass_hz
                ),
                Method::MonteCarlo,
                um(mm),
                "um",
                Some(mci.map(um)),
                "e2e.native",
            );
            if design == "6a" {
                hi6[d] = um(bci.hi);
            }
            findings.push(format!(
                "{} {a}: RMS in 8-12 Hz {} um {}; RMS of the whole tremor-band output {} um {}",
                if design == "6a" { "6A" } else { "3G-3A" },
                fmt(um(bm)),
                fmt_ci(&bci.map(um)),
                fmt(um(mm)),
                fmt_ci(&mci.map(um))
            ));
            // Mean PSD for the plot, um^2/Hz, up to 100 Hz.
            if design == "6a" || d == 0 {
                let kmax = (100.0 / w.freq(1)) as usize;
                let f: Vec<f64> = (1..=kmax).map(|k| w.freq(k)).collect();
                let p: Vec<f64> = (1..=kmax)
                    .map(|k| crate::stats::mean(s.iter().map(|r| r.psd[d][k])) * 1e12)
                    .collect();
                cx.plots
                    .psd
                    .push((format!("{} tip {a}", if design == "6a" { "6A" } else { "3G-3A" }), f, p));
            }
        }
    }
    let worst_hi = nan_max(hi6);
    findings.insert(0, format!("6A worst axis: upper 95 % bound of the 8-12 Hz RMS {} um against 1 um (band 8-12 Hz of the tremor-band output, l1 = 150 mm)", fmt(worst_hi)));
    if let Some(f) = cx.fmu.and_then(|f| f.rest.as_ref()) {
        for d in 0..3 {
            cx.b.fig(
                &format!("res.e2e.6a.band_rms_{}.fmu", AXES[d]),
                id,
                &format!("tip noise at rest, RMS in 8-12 Hz, {} (one FMU run)", AXES[d]),
                Method::Fmu,
                f.band_rms_um[d],
                "um",
                None,
                "fmu",
            );
        }
        findings.push(format!("through the FMU ({} samples, seed {SEED_FMU_REST:#x}): RMS in 8-12 Hz {} / {} / {} um (x / y / z), one run", f.samples, fmt(f.band_rms_um[0]), fmt(f.band_rms_um[1]), fmt(f.band_rms_um[2])));
    }
    let mut acc = Acceptance::new();
    acc.native(
        "6A worst-axis upper 95 % bound of the 8-12 Hz RMS of the tremor-band tip, um",
        worst_hi,
        Bound::Below(1.0),
    );
    cx.verdict(id, acc, findings);
}

// ---- bandwidth --------------------------------------------------------------------------------

/// Gain and phase of the tremor-band tip X_W against the true tip X_W from one run.
pub fn gain_phase(est: &[f64], truth: &[f64], f_hz: f64, transient_s: f64, min_window_s: f64) -> Complex<f64> {
    let start = (transient_s / T_S).round() as usize;
    let periods = (min_window_s * f_hz).max(4.0).ceil();
    let len = (periods / f_hz / T_S).round() as usize;
    let t: Vec<f64> = (start..start + len).map(|k| k as f64 * T_S).collect();
    let pe = sine_fit(&t, &est[start..start + len], f_hz);
    let pt = sine_fit(&t, &truth[start..start + len], f_hz);
    pe / pt
}

/// Samples of a sweep run at `f_hz`.
pub fn sweep_samples(f_hz: f64, transient_s: f64, min_window_s: f64) -> usize {
    let periods = (min_window_s * f_hz).max(4.0).ceil();
    (transient_s / T_S).round() as usize + (periods / f_hz / T_S).round() as usize + 1
}

fn native_response(kind: SweepKind, f: f64, cfg: &RunConfig) -> Complex<f64> {
    let traj = sweep_trajectory(kind, f);
    let n = sweep_samples(f, cfg.sweep_transient_s, cfg.sweep_min_window_s);
    let (_, out) = imu_run(&traj, n, false, 0, None);
    let truth = true_tip_displacement(&traj, n);
    let e: Vec<f64> = out.iter().map(|v| v.x).collect();
    let t: Vec<f64> = truth.iter().map(|v| v.x).collect();
    gain_phase(&e, &t, f, cfg.sweep_transient_s, cfg.sweep_min_window_s)
}

pub fn db(h: Complex<f64>) -> f64 {
    20.0 * h.norm().log10()
}

/// Upper and lower -3 dB frequencies by linear interpolation of dB in log f.
pub fn minus3db(f: &[f64], g_db: &[f64]) -> (Option<f64>, Option<f64>) {
    let peak = (0..f.len()).max_by(|&a, &b| g_db[a].total_cmp(&g_db[b])).unwrap_or(0);
    let interp = |i: usize, j: usize| {
        let (a, b) = (g_db[i] + 3.0103, g_db[j] + 3.0103);
        let u = a / (a - b);
        (f[i].ln() + u * (f[j].ln() - f[i].ln())).exp()
    };
    let upper = (peak..f.len().saturating_sub(1))
        .find(|&i| g_db[i + 1] < -3.0103)
        .map(|i| interp(i, i + 1));
    let lower = (1..=peak)
        .rev()
        .find(|&i| g_db[i - 1] < -3.0103)
        .map(|i| interp(i, i - 1));
    (upper, lower)
}

fn model_response(f: f64) -> Complex<f64> {
    let bp = BandPass::new(&EstimatorConfig::paper_default().band_pass, T_S);
    let x = std::f64::consts::PI * f * T_S;
    bp.response(f, T_S) * (x / x.tan()).powi(2)
}

fn bandwidth(cx: &mut Ctx) {
    let id = "R-BW";
    let freqs = cx.cfg.sweep_frequencies_hz();
    let mut findings = Vec::new();
    let mut acc = Acceptance::new();
    let cfg = cx.cfg.clone();
    for kind in [SweepKind::Translation, SweepKind::Rotation] {
        let k = kind.name();
        let h: Vec<Complex<f64>> = freqs.par_iter().map(|&f| native_response(kind, f, &cfg)).collect();
        let g: Vec<f64> = h.iter().map(|&x| db(x)).collect();
        let p: Vec<f64> = h.iter().map(|x| x.arg().to_degrees()).collect();
        let mut dg = Vec::new();
        let mut dp = Vec::new();
        for (i, &f) in freqs.iter().enumerate() {
            cx.b.fig(
                &format!("bw.native.{k}.gain_db@{f:.3}Hz"),
                id,
                &format!("gain at {f:.3} Hz ({k})"),
                Method::Simulation,
                g[i],
                "dB",
                None,
                "bw.native",
            );
            cx.b.fig(
                &format!("bw.native.{k}.phase_deg@{f:.3}Hz"),
                id,
                &format!("phase at {f:.3} Hz ({k})"),
                Method::Simulation,
                p[i],
                "deg",
                None,
                "bw.native",
            );
            let m = model_response(f);
            dg.push((g[i] - db(m)).abs());
            dp.push((p[i] - m.arg().to_degrees()).abs());
        }
        let (worst_g, worst_p) = (nan_max(dg), nan_max(dp));
        cx.b.check(
            &format!("chk.bw.native_vs_model.{k}"),
            id,
            "Native gain/phase agree with band-pass x trapezoidal double integration within 0.05 dB / 0.5 deg",
            worst_g < 0.05 && worst_p < 0.5,
            format!("max |dgain| {worst_g:.2e} dB, max |dphase| {worst_p:.2e} deg"),
        );
        let (up, lo) = minus3db(&freqs, &g);
        // Bisection of the upper corner.
        let refined = up.map(|u| {
            let (mut a, mut b) = (u / 1.5, u * 1.5);
            for _ in 0..cx.cfg.sweep_per_decade.min(12) + 4 {
                let m = (a * b).sqrt();
                if db(native_response(kind, m, &cfg)) > -3.0103 {
                    a = m
                } else {
                    b = m
                }
            }
            (a * b).sqrt()
        });
        let i10 = freqs
            .iter()
            .position(|&f| (f - 10.0).abs() < 1e-9)
            .expect("10 Hz on the grid");
        cx.b.fig(
            &format!("bw.native.{k}.upper_3db_hz"),
            id,
            &format!("upper -3 dB frequency, grid interpolation ({k})"),
            Method::Simulation,
            up.unwrap_or(f64::NAN),
            "Hz",
            None,
            "bw.native",
        );
        cx.b.fig(
            &format!("bw.native.{k}.upper_3db_hz.refined"),
            id,
            &format!("upper -3 dB frequency, bisection ({k})"),
            Method::Simulation,
            refined.unwrap_or(f64::NAN),
            "Hz",
            None,
            "bw.native",
        );
        cx.b.fig(
            &format!("bw.native.{k}.lower_3db_hz"),
            id,
            &format!("lower -3 dB frequency ({k})"),
            Method::Simulation,
            lo.unwrap_or(f64::NAN),
            "Hz",
            None,
            "bw.native",
        );
        cx.b.fig(
            &format!("bw.native.{k}.phase_at_10hz"),
            id,
            &format!("phase at 10 Hz ({k})"),
            Method::Simulation,
            p[i10],
            "deg",
            None,
            "bw.native",
        );
        acc.native(
            format!("upper -3 dB frequency, native, {k} (grid), Hz"),
            up,
            Bound::Above(15.0),
        );
        findings.push(format!(
            "native, {k}: upper -3 dB at {} Hz (grid), {} Hz (bisection); lower -3 dB at {} Hz; gain at 10 Hz {} dB, phase at 10 Hz {} deg (positive = lead: the {} Hz high-pass leads more than the {} Hz low-pass lags)",
            up.map_or("-".into(), fmt), refined.map_or("-".into(), fmt), lo.map_or("-".into(), fmt), fmt(g[i10]), fmt(p[i10]),
            BandPassConfig::default().highpass_hz, BandPassConfig::default().lowpass_hz
        ));
        cx.plots.bode.push((format!("native {k}"), freqs.clone(), g, p));
    }
    let m10 = model_response(10.0);
    cx.b.fig(
        "bw.model.phase_at_10hz",
        id,
        "phase at 10 Hz, analytic model",
        Method::ClosedForm,
        m10.arg().to_degrees(),
        "deg",
        None,
        "bw.model",
    );
    cx.b.fig(
        "bw.model.gain_at_10hz",
        id,
        "gain at 10 Hz, analytic model",
        Method::ClosedForm,
        db(m10),
        "dB",
        None,
        "bw.model",
    );
    let sweeps = cx.fmu.map(|f| f.sweeps.as_slice()).unwrap_or_default();
    for s in sweeps {
        // Figure ids of the FMI 2.0 sweep are bw.fmu.translation.* (stable); other versions
        // carry the version: bw.fmu.fmi3.translation.*.
        let base = if s.fmi == "fmi2" {
            "bw.fmu.translation".to_string()
        } else {
            format!("bw.fmu.{}.translation", s.fmi)
        };
        let tag = if s.fmi == "fmi2" {
            "FMU, translation".to_string()
        } else {
            format!("FMU {}, translation", s.fmi)
        };
        let g: Vec<f64> = s.response.iter().map(|&(re, im)| db(Complex::new(re, im))).collect();
        let p: Vec<f64> = s
            .response
            .iter()
            .map(|&(re, im)| Complex::new(re, im).arg().to_degrees())
            .collect();
        for (i, f) in s.freqs_hz.iter().enumerate() {
            cx.b.fig(
                &format!("{base}.gain_db@{f:.3}Hz"),
                id,
                &format!("gain at {f:.3} Hz ({tag})"),
                Method::Fmu,
                g[i],
                "dB",
                None,
                "fmu",
            );
            cx.b.fig(
                &format!("{base}.phase_deg@{f:.3}Hz"),
                id,
                &format!("phase at {f:.3} Hz ({tag})"),
                Method::Fmu,
                p[i],
                "deg",
                None,
                "fmu",
            );
        }
        let (up, lo) = minus3db(&s.freqs_hz, &g);
        let i10 = s.freqs_hz.iter().position(|&f| (f - 10.0).abs() < 1e-9);
        cx.b.fig(
            &format!("{base}.upper_3db_hz"),
            id,
            &format!("upper -3 dB frequency ({tag})"),
            Method::Fmu,
            up.unwrap_or(f64::NAN),
            "Hz",
            None,
            "fmu",
        );
        cx.b.fig(
            &format!("{base}.lower_3db_hz"),
            id,
            &format!("lower -3 dB frequency ({tag})"),
            Method::Fmu,
            lo.unwrap_or(f64::NAN),
            "Hz",
            None,
            "fmu",
        );
        if let Some(i) = i10 {
            cx.b.fig(
                &format!("{base}.phase_at_10hz"),
                id,
                &format!("phase at 10 Hz ({tag})"),
                Method::Fmu,
                p[i],
                "deg",
                None,
                "fmu",
            );
        }
        findings.push(format!("through the FMU ({}), translation: upper -3 dB at {} Hz, lower {} Hz, phase at 10 Hz {} deg; FMU timing: {}", s.fmu, up.map_or("-".into(), fmt), lo.map_or("-".into(), fmt), i10.map_or("-".into(), |i| fmt(p[i])), s.timing_note));
        acc.fmu(
            format!("upper -3 dB frequency, through the FMU ({}), translation, Hz", s.fmi),
            up,
            Bound::Above(15.0),
        );
        cx.plots
            .bode
            .push((format!("FMU translation ({})", s.fmi), s.freqs_hz.clone(), g, p));
    }
    if sweeps.is_empty() {
        findings.push("through the FMU: not run (the FMU part needs the FMUs of fmu/dist: `cargo xtask fmu`)".into());
    }
    cx.verdict(id, acc, findings);
}

// ---- tremor tracking --------------------------------------------------------------------------

fn tremor(cx: &mut Ctx) {
    let id = "R-TREMOR";
    let (traj, init) = tremor_scenario();
    let n = (cx.cfg.tremor_duration_s / T_S).round() as usize;
    let start = (cx.cfg.e2e_discard_s / T_S).round() as usize;
    let tip = Geometry::paper_default().tip();
    let truth_tremor: Vec<f64> = (0..n).map(|k| traj.tip_tremor_w_m(&tip, k as f64 * T_S).x).collect();
    let truth_bp: Vec<f64> = band_passed(&true_tip_displacement(&traj, n))
        .iter()
        .map(|v| v.x)
        .collect();
    let mut findings = Vec::new();
    let rms = |a: &[f64], b: &[f64]| {
        (a[start..]
            .iter()
            .zip(&b[start..])
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            / (n - start) as f64)
            .sqrt()
            * 1e6
    };
    let p2p = |a: &[f64]| (nan_max(a[start..].iter().copied()) - nan_min(a[start..].iter().copied())) * 1e6;
    let mut acc = Acceptance::new();
    for noise in [true, false] {
        let tag = if noise { "noise" } else { "noise_free" };
        let (_, out) = imu_run(&traj, n, noise, SEED_TREMOR, Some(init));
        let est: Vec<f64> = out.iter().map(|v| v.x).collect();
        let e1 = rms(&est, &truth_tremor);
        let e2 = rms(&est, &truth_bp);
        let pe = p2p(&est);
        cx.b.fig(
            &format!("tremor.{tag}.err_vs_true_rms_x"),
            id,
            "RMS error of the tremor-band tip X_W against the true tip tremor",
            Method::MonteCarlo,
            e1,
            "um",
            None,
            "tremor.native",
        );
        cx.b.fig(
            &format!("tremor.{tag}.err_vs_bandpassed_truth_rms_x"),
            id,
            "RMS error of the tremor-band tip X_W against the band-passed true tip displacement",
            Method::MonteCarlo,
            e2,
            "um",
            None,
            "tremor.native",
        );
        cx.b.fig(
            &format!("tremor.{tag}.estimate_p2p_x"),
            id,
            "peak-to-peak of the tremor-band tip X_W",
            Method::MonteCarlo,
            pe,
            "um",
            None,
            "tremor.native",
        );
        if noise {
            acc.native(
                "RMS of error (ii) against the band-passed truth, noise on, X_W, um",
                e2,
                Bound::Below(1.0),
            );
            acc.native(
                "estimated / true tremor peak-to-peak, noise on, X_W",
                pe / p2p(&truth_tremor),
                Bound::Within { target: 1.0, tol: 0.1 },
            );
            let t0 = (10.0f64.min(cx.cfg.tremor_duration_s - 1.0) / T_S) as usize;
            let w = t0..t0 + 1000;
            let t: Vec<f64> = w.clone().map(|k| k as f64 * T_S).collect();
            cx.plots.tremor.push((
                "true tip tremor".into(),
                t.clone(),
                truth_tremor[w.clone()].iter().map(|x| x * 1e6).collect(),
            ));
            cx.plots.tremor.push((
                "band-passed truth".into(),
                t.clone(),
                truth_bp[w.clone()].iter().map(|x| x * 1e6).collect(),
            ));
            cx.plots.tremor.push((
                "6A tremor-band estimate".into(),
                t,
                est[w].iter().map(|x| x * 1e6).collect(),
            ));
        }
        findings.push(format!(
            "{}: RMS error against the true tremor {} um, against the band-passed truth {} um; estimate p-p {} um",
            if noise { "noise on" } else { "noise off" },
            fmt(e1),
            fmt(e2),
            fmt(pe)
        ));
    }
    {
        let tag = "compensated";
        let (_, out) = imu_run_variant(
            &traj,
            n,
            false,
            SEED_TREMOR,
            Some(init),
            OmegaVariant::CentripetalCompensated,
        );
        let est: Vec<f64> = out.iter().map(|v| v.x).collect();
        let e2 = rms(&est, &truth_bp);
        cx.b.fig(
            &format!("tremor.noise_free.{tag}.err_vs_bandpassed_truth_rms_x"),
            id,
            "RMS error against the band-passed truth, noise off, centripetal-compensated variant (review note 5)",
            Method::Simulation,
            e2,
            "um",
            None,
            "tremor.native",
        );
        findings.push(format!("cause of the noise-free error: with the centripetal-compensated variant of review note 5 the noise-free error against the band-passed truth is {} um: the paper's eqs. (3)-(4) take the centripetal term of the voluntary rotation for angular velocity, and the resulting attitude error leaks gravity into the tip estimate", fmt(e2)));
    }
    {
        // Evidence that the error figures are computed right (truth, alignment, window): on
        // the tremor alone (no voluntary rotation, so no centripetal leak) and noise off, the
        // only error left is the trapezoidal double integration's, relative 1 - (x / tan x)^2
        // ~ (2/3) x^2 with x = pi f T (bw.model), at most 9.5e-4 at 12 Hz. Bound: 3 x that
        // times the RMS of the band-passed truth. A one-sample misalignment would give
        // 2 pi f T ~ 6 % of it.
        let only = Tremor::tremor_only();
        let (_, out) = imu_run(&only, n, false, SEED_TREMOR, Some(initial_conditions_of(&only)));
        let est: Vec<f64> = out.iter().map(|v| v.x).collect();
        let truth: Vec<f64> = band_passed(&true_tip_displacement(&only, n))
            .iter()
            .map(|v| v.x)
            .collect();
        let err = rms(&est, &truth);
        let x = std::f64::consts::PI * TREMOR_BAND_HZ[1] * T_S;
        let bound = 3.0 * (1.0 - (x / x.tan()).powi(2)) * rms(&truth, &vec![0.0; n]);
        cx.b.check(
            "chk.tremor.integration_error",
            id,
            "Tremor alone, noise off: RMS error against the band-passed truth within 3 x the trapezoidal integration error at 12 Hz",
            err < bound,
            format!("{} um against {} um", fmt(err), fmt(bound)),
        );
    }
    let pt = p2p(&truth_tremor);
    cx.b.fig(
        "tremor.true_p2p_x",
        id,
        "peak-to-peak of the true tip tremor X_W",
        Method::Simulation,
        pt,
        "um",
        None,
        "tremor.native",
    );
    findings.insert(
        0,
        format!("true tip tremor X_W: {} um peak-to-peak over the window", fmt(pt)),
    );
    for f in cx.fmu.map(|f| f.tremor.as_slice()).unwrap_or_default() {
        let base = format!("tremor.fmu.{}.noise", f.fmi);
        cx.b.fig(&format!("{base}.err_vs_true_rms_x"), id, "RMS error of the tremor-band tip X_W through the FMU against the true tip tremor (output k against the truth at (k - 1) T, the time of its inputs)", Method::Fmu, f.err_vs_true_rms_um, "um", None, "fmu");
        cx.b.fig(&format!("{base}.err_vs_bandpassed_truth_rms_x"), id, "RMS error of the tremor-band tip X_W through the FMU against the band-passed true tip displacement (output k against the truth at (k - 1) T)", Method::Fmu, f.err_vs_bandpassed_rms_um, "um", None, "fmu");
        cx.b.fig(&format!("{base}.err_vs_bandpassed_truth_at_output_time_rms_x"), id, "RMS error of the tremor-band tip X_W through the FMU against the band-passed true tip displacement at the output time k T (includes the one-sample co-simulation delay)", Method::Fmu, f.err_vs_bandpassed_at_output_time_rms_um, "um", None, "fmu");
        cx.b.fig(
            &format!("{base}.estimate_p2p_x"),
            id,
            "peak-to-peak of the tremor-band tip X_W through the FMU",
            Method::Fmu,
            f.estimate_p2p_um,
            "um",
            None,
            "fmu",
        );
        let pass = acc.fmu(
            format!("RMS of error (ii) through the FMU ({}), noise on, X_W, um", f.fmi),
            f.err_vs_bandpassed_rms_um,
            Bound::Below(1.0),
        ) & acc.fmu(
            format!("estimated / true tremor peak-to-peak through the FMU ({})", f.fmi),
            f.estimate_p2p_um / f.true_p2p_um,
            Bound::Within { target: 1.0, tol: 0.1 },
        );
        findings.push(format!(
            "through the {} TremorImu FMU (noise on, seed {SEED_TREMOR:#x}, {} samples; output k compared with the truth at (k - 1) T, the time of the inputs it was computed from): RMS error against the true tremor {} um, against the band-passed truth {} um ({} um against the truth at the output time, with the one-sample co-simulation delay); estimate p-p {} um against the true {} um{}",
            f.fmi, f.samples, fmt(f.err_vs_true_rms_um), fmt(f.err_vs_bandpassed_rms_um), fmt(f.err_vs_bandpassed_at_output_time_rms_um), fmt(f.estimate_p2p_um), fmt(f.true_p2p_um), if pass { "" } else { " (not met)" }
        ));
        if f.fmi == "fmi2" {
            cx.plots.tremor.push((
                "6A estimate through the FMU (fmi2, at its input time)".into(),
                f.plot.0.clone(),
                f.plot.1.clone(),
            ));
        }
    }
    findings.push("the error against the true tremor includes the band-pass's own gain and phase at 8-12 Hz (see R-BW), which the paper's filtering stage compensates; the error against the band-passed truth is the sensing error.".into());
    cx.verdict(id, acc, findings);
}

fn fmu_checks(cx: &mut Ctx) {
    let Some(f) = cx.fmu else { return };
    for c in &f.checks {
        cx.b.check(&c.id, &c.requirement, &c.description, c.passed, c.detail.clone());
    }
    for fig in &f.figures {
        cx.b.fig(
            &fig.id,
            &fig.requirement,
            &fig.quantity,
            Method::Fmu,
            fig.value,
            &fig.unit,
            fig.ci95.map(|c| Interval::new(c[0], c[1])),
            "fmu",
        );
    }
}

fn assemble(cx: Ctx) -> (Report, Plots) {
    let Ctx {
        cfg,
        reg,
        b,
        plots,
        mut results,
        fmu_missing,
        variants,
        ..
    } = cx;
    let evidence = Evidence {
        figures: &b.figures,
        checks: &b.checks,
        fmu_missing,
    };
    let requirements: Vec<RequirementResult> = reg
        .requirements
        .iter()
        .map(|r| {
            let (acceptance, findings) = results.remove(&r.id).unzip();
            let (verdict, missing) = decide(r, acceptance.as_ref(), &evidence);
            RequirementResult {
                id: r.id.clone(),
                title: r.title.clone(),
                source: r.source.clone(),
                statement: r.statement.clone(),
                methods: r.methods.clone(),
                configuration: r.configuration.clone(),
                acceptance: r.acceptance.clone(),
                verdict,
                criteria: acceptance.map(|a| a.criteria).unwrap_or_default(),
                missing,
                findings: findings.unwrap_or_default(),
                design_of: r.design_of.clone(),
            }
        })
        .collect();
    let variants = crate::report::variant_rows(&requirements, variants);
    let count = |v: Verdict| requirements.iter().filter(|r| r.verdict == v).count();
    let summary = Summary {
        met: count(Verdict::Met),
        not_met: count(Verdict::NotMet),
        not_evaluated: count(Verdict::NotEvaluated),
        checks_passed: b.checks.iter().filter(|c| c.passed).count(),
        checks_failed: b.checks.iter().filter(|c| !c.passed).count(),
    };
    let mut host = BTreeMap::new();
    host.insert("threads".into(), rayon::current_num_threads().to_string());
    let report = Report {
        title: "TremorIMU verification report".into(),
        identification: Default::default(),
        run: cfg.name.clone(),
        paper: reg.meta.paper.clone(),
        per_sample_definition: reg.meta.per_sample_definition.clone(),
        verdict_meaning: reg.meta.verdicts.clone(),
        statistics: vec![
            "Variance intervals: Gaussian chi-square with n - 1 degrees of freedom (Wilson-Hilferty quantiles), 95 %; std intervals are their square roots.".into(),
            "Ratios and % reductions of two independent Monte Carlo variances: normal approximation of the log ratio, Var(ln s^2) = 2 / (n - 1). The ratio var theta_x / var theta_y of one Monte Carlo: Var ln(s_x^2 / s_y^2) = 4 (1 - rho^2) / (n - 1) with the sample correlation rho.".into(),
            "End-to-end noise: Student t interval (95 %, exact t quantile) of the mean over independent runs of the per-run mean square, then square-rooted.".into(),
            "Evidence checks compare against 99.9 % intervals so that chance failures across all checks stay rare; each figure shows its 95 % interval.".into(),
            format!("Values are rounded to {} significant digits.", crate::report::SIG_DIGITS),
        ],
        context: crate::context::load().unwrap_or_else(crate::context::ContextOfUse::unavailable),
        summary,
        comparison: None,
        decisions: reg.decisions.clone(),
        requirements,
        figures: b.figures,
        checks: b.checks,
        configurations: b.configurations,
        host,
        credibility: None,
        variants,
    };
    (report, plots)
}

#[cfg(test)]
mod tests {
    //! Fail-closed verdicts on injected figures: the NaN mutant (the estimator's tip output
    //! NaN) and the run without FMUs give "not evaluated" and a failing exit, never a verdict.
    use super::*;

    const NO_FMU: &str = "the FMU part was not run (--no-fmu)";

    fn verdict_of<'r>(r: &'r Report, id: &str) -> &'r RequirementResult {
        r.requirements.iter().find(|q| q.id == id).expect("in the report")
    }

    /// Per-run statistics at rest with every axis's figures set to `x` (m^2), PSD flat.
    fn rest_stats(x: f64, runs: usize) -> Vec<RunStats> {
        (0..runs)
            .map(|r| RunStats {
                ms: [x * (1.0 + r as f64 * 0.01); 3],
                band: [x * (1.0 + r as f64 * 0.01); 3],
                psd: std::array::from_fn(|_| vec![x; 2049]),
                parseval: [if x.is_nan() { f64::NAN } else { 0.0 }; 3],
            })
            .collect()
    }

    #[test]
    fn nan_tip_gives_not_evaluated_and_a_failing_exit() {
        let reg = Register::load().unwrap();
        let cfg = RunConfig {
            mc_trials: CHUNK_FOR_TESTS,
            ..RunConfig::test()
        };
        let progress = Progress { enabled: false };
        for nan in [false, true] {
            let mut cx = Ctx::new(&cfg, &reg, Err(NO_FMU), &progress);
            let mut ps = per_sample(&mut cx);
            let e2e = if nan {
                // The estimator's tip output NaN: every tip figure is NaN.
                for d in 0..3 {
                    ps.c6.tip_displacement_w_m2[(d, d)] = f64::NAN;
                    ps.c6m.tip_displacement_w_m2[(d, d)] = f64::NAN;
                    ps.m6.sum_sq[6 + d] = f64::NAN;
                }
                rest_stats(f64::NAN, 4)
            } else {
                rest_stats(1e-14, 4)
            };
            resolution_per_sample(&mut cx, &ps);
            end_to_end_figures(&mut cx, &e2e, &rest_stats(1e-14, 4));
            let (report, _) = assemble(cx);
            for id in ["R-RES-PS", "R-RES-E2E"] {
                let q = verdict_of(&report, id);
                if nan {
                    assert_eq!(q.verdict, Verdict::NotEvaluated, "{id}: {:?}", q.missing);
                    assert!(q.missing.iter().any(|m| m.blocks_verdict && m.reason.contains("NaN")));
                } else {
                    assert_eq!(q.verdict, Verdict::Met, "{id}: {:?} {:?}", q.criteria, q.missing);
                }
            }
            let problems = report.exit_problems(false);
            assert_eq!(
                problems.iter().any(|p| p.starts_with("R-RES-PS not evaluated")),
                nan,
                "{problems:?}"
            );
            // A NaN also fails the evidence checks, so not even --allow-partial exits 0.
            assert_eq!(!report.exit_problems(true).is_empty(), nan);
        }
    }

    /// Trials of the Monte Carlo in the tests above: one chunk.
    const CHUNK_FOR_TESTS: u64 = crate::stats::CHUNK;

    #[test]
    fn without_fmu_bw_and_tremor_are_not_evaluated() {
        let reg = Register::load().unwrap();
        let cfg = RunConfig::test();
        let progress = Progress { enabled: false };
        let mut cx = Ctx::new(&cfg, &reg, Err(NO_FMU), &progress);
        bandwidth(&mut cx);
        tremor(&mut cx);
        let (report, _) = assemble(cx);
        for id in ["R-BW", "R-TREMOR"] {
            let q = verdict_of(&report, id);
            assert_eq!(q.verdict, Verdict::NotEvaluated, "{id}");
            assert!(
                q.missing.iter().any(|m| m.blocks_verdict && m.reason == NO_FMU),
                "{id}: {:?}",
                q.missing
            );
            // The native part was evaluated and is reported.
            assert!(!q.criteria.is_empty() && q.criteria.iter().all(|c| c.value.is_some_and(f64::is_finite)));
        }
        let problems = report.exit_problems(false);
        assert!(
            problems
                .iter()
                .any(|p| p.starts_with("R-BW not evaluated") && p.contains(NO_FMU))
        );
        // The native evidence checks passed: --allow-partial exits 0.
        assert!(
            report.exit_problems(true).is_empty(),
            "{:?}",
            report.exit_problems(true)
        );
    }
}
