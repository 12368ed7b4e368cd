//! The report: one entry per requirement with its verdict, a flat list of figures and the
//! evidence checks; rendered as JSON, Markdown and HTML (with inline SVG plots).

use crate::register::{Decision, Source};
use crate::stats::{Interval, round_sig};
use crate::verdict::{Criterion, Missing};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Significant digits of every value in the report.
pub const SIG_DIGITS: usize = 6;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Met,
    NotMet,
    NotEvaluated,
}

impl Verdict {
    pub fn label(self) -> &'static str {
        match self {
            Verdict::Met => "met",
            Verdict::NotMet => "NOT MET",
            Verdict::NotEvaluated => "not evaluated",
        }
    }
}

/// How a figure was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// The value printed in the paper.
    Paper,
    /// The paper's closed form, evaluated as printed.
    ClosedForm,
    /// First-order covariance of the as-built estimator (eq. 25).
    Covariance,
    /// Monte Carlo through the as-built estimator and sensor model, native Rust.
    MonteCarlo,
    /// Deterministic simulation through the core library (noise off).
    Simulation,
    /// Through the FMU (in-process with the `fmi` crate; FMPy in the verify run and the
    /// pytest suite, bit-identical).
    Fmu,
}

impl Method {
    pub fn label(self) -> &'static str {
        match self {
            Method::Paper => "paper (printed)",
            Method::ClosedForm => "closed form (as printed)",
            Method::Covariance => "covariance (eq. 25, as built)",
            Method::MonteCarlo => "Monte Carlo (native)",
            Method::Simulation => "simulation (native)",
            Method::Fmu => "FMU",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Figure {
    /// Stable id, e.g. `t1.var.6a.theta_x.cov`.
    pub id: String,
    pub requirement: String,
    pub quantity: String,
    pub method: Method,
    pub value: f64,
    pub unit: String,
    /// 95 % interval, where the figure has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ci95: Option<[f64; 2]>,
    /// Key into [`Report::configurations`].
    pub configuration: String,
}

/// An evidence check: that a figure was computed correctly (the tests assert these).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Check {
    pub id: String,
    pub requirement: String,
    pub description: String,
    pub passed: bool,
    pub detail: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RequirementResult {
    pub id: String,
    pub title: String,
    pub source: Source,
    pub statement: String,
    pub methods: Vec<String>,
    pub configuration: String,
    pub acceptance: String,
    /// Decided by [`crate::verdict::decide`] from `criteria` and the run's evidence.
    pub verdict: Verdict,
    /// The figures of the acceptance text and their bounds, as evaluated.
    pub criteria: Vec<Criterion>,
    /// Evidence that was not there, and why (blocking entries make the verdict "not evaluated").
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub missing: Vec<Missing>,
    /// What was found, with the numbers; disagreements and their causes.
    pub findings: Vec<String>,
    /// The requirement of the paper's design whose column this one fills for the recommended
    /// design ([`crate::register::Requirement::design_of`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub design_of: Option<String>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub met: usize,
    pub not_met: usize,
    pub not_evaluated: usize,
    pub checks_passed: usize,
    pub checks_failed: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    pub title: String,
    /// What produced the report: commit, versions, FMU hashes, configuration, date, host
    /// (volatile values redacted in the snapshots).
    pub identification: crate::identification::Identification,
    /// "full" or "test".
    pub run: String,
    pub paper: String,
    pub per_sample_definition: String,
    pub verdict_meaning: String,
    /// Statistical conventions of the intervals.
    pub statistics: Vec<String>,
    /// Context of use and model risk (`verification/context.toml`).
    pub context: crate::context::ContextOfUse,
    pub summary: Summary,
    /// The audit diff against an older report (`verify --compare OLD_REPORT.json`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comparison: Option<crate::compare::Comparison>,
    pub decisions: Vec<Decision>,
    pub requirements: Vec<RequirementResult>,
    pub figures: Vec<Figure>,
    pub checks: Vec<Check>,
    pub configurations: BTreeMap<String, String>,
    /// Host and timing details; redacted in the snapshots.
    pub host: BTreeMap<String, String>,
    /// Code and calculation verification, sensitivity, discrepancy accounting (issue 16).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub credibility: Option<crate::credibility::Credibility>,
    /// Verdict per estimator variant where a requirement is evaluated for more than one.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub variants: Vec<VariantVerdict>,
}

/// One estimator variant on one requirement's acceptance criterion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VariantVerdict {
    pub requirement: String,
    pub variant: String,
    pub verdict: Verdict,
    /// Whether this row is the requirement's own (decided) verdict or reported beside it.
    pub decides: bool,
    /// The criteria that do not hold (empty when met).
    pub failing: Vec<String>,
}

/// Rows of the variant table: for each requirement with other variants, its own verdict (the
/// drift-bounded product default) and each other variant's verdict on the same criteria (met
/// when every criterion holds; not evaluated when a figure is missing or not finite).
pub fn variant_rows(
    requirements: &[RequirementResult],
    others: Vec<(String, String, crate::verdict::Acceptance)>,
) -> Vec<VariantVerdict> {
    let mut rows = Vec::new();
    for (req, variant, acc) in others {
        let Some(r) = requirements.iter().find(|r| r.id == req) else {
            continue;
        };
        if !rows.iter().any(|v: &VariantVerdict| v.requirement == req) {
            rows.push(VariantVerdict {
                requirement: req.clone(),
                variant: "drift-bounded (product default)".into(),
                verdict: r.verdict,
                decides: true,
                failing: r.criteria.iter().filter(|c| !c.holds).map(|c| c.what.clone()).collect(),
            });
        }
        let verdict = if acc.criteria.is_empty() || acc.criteria.iter().any(|c| c.value.is_none_or(|x| !x.is_finite()))
        {
            Verdict::NotEvaluated
        } else if acc.criteria.iter().all(|c| c.holds) {
            Verdict::Met
        } else {
            Verdict::NotMet
        };
        rows.push(VariantVerdict {
            requirement: req,
            variant,
            verdict,
            decides: false,
            failing: acc
                .criteria
                .iter()
                .filter(|c| !c.holds)
                .map(|c| c.what.clone())
                .collect(),
        });
    }
    rows
}

/// Series for the HTML plots (not part of the JSON).
#[derive(Clone, Debug, Default)]
pub struct Plots {
    /// Tip-noise PSD at rest per axis (6A), and 3G-3A X: (label, f Hz, um^2/Hz).
    pub psd: Vec<(String, Vec<f64>, Vec<f64>)>,
    /// Bode: (label, f Hz, gain dB, phase deg).
    pub bode: Vec<(String, Vec<f64>, Vec<f64>, Vec<f64>)>,
    /// Tremor over time: (label, t s, um).
    pub tremor: Vec<(String, Vec<f64>, Vec<f64>)>,
    /// Tilt error over time at rest: (label, t s, deg).
    pub tilt: Vec<(String, Vec<f64>, Vec<f64>)>,
    /// Table I comparison: (cell label, printed, covariance, MC, MC lo, MC hi), in display units.
    pub table1: Vec<(String, f64, f64, f64, f64, f64)>,
    /// R-CANCEL: amplitude spectral density of the tip's tremor with and without cancellation:
    /// (label, f Hz, um/sqrt(Hz)).
    pub cancel: Vec<(String, Vec<f64>, Vec<f64>)>,
}

/// Collects figures and checks while the evaluators run.
#[derive(Default)]
pub struct Builder {
    pub figures: Vec<Figure>,
    pub checks: Vec<Check>,
    pub configurations: BTreeMap<String, String>,
}

impl Builder {
    pub fn config(&mut self, key: &str, text: &str) {
        self.configurations.insert(key.into(), text.into());
    }

    /// Record a figure (value rounded to [`SIG_DIGITS`]); returns the unrounded value.
    #[allow(clippy::too_many_arguments)]
    pub fn fig(
        &mut self,
        id: &str,
        req: &str,
        quantity: &str,
        method: Method,
        value: f64,
        unit: &str,
        ci: Option<Interval>,
        cfg: &str,
    ) -> f64 {
        debug_assert!(!self.figures.iter().any(|f| f.id == id), "duplicate figure id {id}");
        self.figures.push(Figure {
            id: id.into(),
            requirement: req.into(),
            quantity: quantity.into(),
            method,
            value: round_sig(value, SIG_DIGITS),
            unit: unit.into(),
            ci95: ci.map(|c| [round_sig(c.lo, SIG_DIGITS), round_sig(c.hi, SIG_DIGITS)]),
            configuration: cfg.into(),
        });
        value
    }

    pub fn check(&mut self, id: &str, req: &str, description: &str, passed: bool, detail: String) -> bool {
        self.checks.push(Check {
            id: id.into(),
            requirement: req.into(),
            description: description.into(),
            passed,
            detail,
        });
        passed
    }
}

/// `x` with `SIG_DIGITS - 2` significant digits for prose (findings, tables).
pub fn fmt(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-3..1e5).contains(&a) {
        let digits = (SIG_DIGITS as i32 - 2 - 1 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    } else {
        format!("{:.*e}", SIG_DIGITS - 3, x)
    }
}

pub fn fmt_ci(c: &Interval) -> String {
    format!("[{}, {}]", fmt(c.lo), fmt(c.hi))
}

impl Report {
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("report serialises")
    }

    /// The report with host and timing details and the volatile values of the identification
    /// block replaced (for the snapshots).
    pub fn redacted(&self) -> Report {
        let mut r = self.clone();
        r.identification = r.identification.redacted();
        for v in r.host.values_mut() {
            *v = "[redacted]".into();
        }
        r
    }

    pub fn to_markdown(&self) -> String {
        crate::render::markdown(self)
    }

    /// Why a verify run with this report must exit non-zero: failed evidence checks, and
    /// requirements not evaluated (unless `allow_partial`). Empty: exit 0.
    pub fn exit_problems(&self, allow_partial: bool) -> Vec<String> {
        let mut out = Vec::new();
        if self.summary.checks_failed > 0 {
            out.push(format!(
                "{} evidence checks failed (a figure was not computed consistently)",
                self.summary.checks_failed
            ));
        }
        if let Some(c) = &self.credibility {
            for k in c.failed_checks() {
                out.push(format!("credibility check {} failed: {}", k.id, k.detail));
            }
        }
        if !allow_partial {
            for q in self.requirements.iter().filter(|q| q.verdict == Verdict::NotEvaluated) {
                let why: Vec<String> = q
                    .missing
                    .iter()
                    .filter(|m| m.blocks_verdict)
                    .map(|m| format!("{}: {}", m.evidence, m.reason))
                    .collect();
                out.push(format!("{} not evaluated ({})", q.id, why.join("; ")));
            }
        }
        out
    }
}
