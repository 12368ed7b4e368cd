//! Markdown and HTML renderings of a [`Report`].

use crate::report::{Figure, Plots, Report, RequirementResult, Verdict, fmt};
use crate::svg::{Axis, Series, bar_chart_log, esc, line_chart};
use std::fmt::Write;

fn fig_value(f: &Figure) -> String {
    match f.ci95 {
        Some([lo, hi]) => format!("{} [{}, {}]", fmt(f.value), fmt(lo), fmt(hi)),
        None => fmt(f.value),
    }
}

/// The criteria a verdict was decided on and the missing evidence, one line each (Markdown and
/// HTML alike).
fn decision_lines(q: &RequirementResult) -> Vec<String> {
    let mut out: Vec<String> = q
        .criteria
        .iter()
        .map(|c| {
            let v = c.value.map_or("not computed".into(), fmt);
            let state = if c.holds {
                "holds"
            } else if c.value.is_some_and(f64::is_finite) {
                "does not hold"
            } else {
                "missing"
            };
            format!("Criterion: {} = {v}, {} ({state})", c.what, c.bound.describe())
        })
        .collect();
    out.extend(q.missing.iter().map(|m| {
        format!(
            "Missing{}: {}: {}",
            if m.blocks_verdict {
                ""
            } else {
                " (reported only, not decided on)"
            },
            m.evidence,
            m.reason
        )
    }));
    out
}

/// The Table I comparison: one row per cell and axis, the three ways side by side.
fn table1_rows(r: &Report) -> Vec<[String; 7]> {
    let get = |id: &str| r.figures.iter().find(|f| f.id == id);
    let mut rows = Vec::new();
    for q in r.requirements.iter().filter(|q| q.id.starts_with("T1-")) {
        let Some(paper) = r
            .figures
            .iter()
            .find(|f| f.requirement == q.id && f.id.ends_with(".paper"))
        else {
            continue;
        };
        let base = paper.id.trim_end_matches(".paper").to_string();
        let cf = get(&format!("{base}.closed_form")).map_or("not derived".into(), fig_value);
        let prefix = base.rsplit_once('.').map(|(a, _)| a.to_string()).unwrap_or_default();
        let axes: Vec<&Figure> = r
            .figures
            .iter()
            .filter(|f| f.requirement == q.id && f.id.ends_with(".cov") && f.id.starts_with(&prefix))
            .collect();
        for cov in axes {
            let name = cov
                .id
                .trim_end_matches(".cov")
                .rsplit('.')
                .next()
                .unwrap_or("")
                .to_string();
            let mc = get(&cov.id.replace(".cov", ".mc")).map_or("-".into(), fig_value);
            let fmu = get(&cov.id.replace(".cov", ".mc_fmu")).map_or("-".into(), fig_value);
            rows.push([
                format!("{} ({})", q.id, name),
                format!("{} {}", fmt(paper.value), paper.unit),
                cf.clone(),
                fmt(cov.value),
                mc,
                fmu,
                q.verdict.label().into(),
            ]);
        }
    }
    rows
}

pub fn markdown(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# {} ({} configuration)\n", r.title, r.run);
    let _ = writeln!(s, "Paper: {}.\n", r.paper);
    let _ = writeln!(s, "Per-sample definition: {}\n", r.per_sample_definition);
    let _ = writeln!(s, "Verdicts: {}\n", r.verdict_meaning);
    let m = &r.summary;
    let _ = writeln!(
        s,
        "**Summary:** {} met, {} not met, {} not evaluated; evidence checks: {} passed, {} failed.\n",
        m.met, m.not_met, m.not_evaluated, m.checks_passed, m.checks_failed
    );
    let _ = writeln!(s, "## Requirements\n\n| ID | Title | Verdict |\n|---|---|---|");
    for q in &r.requirements {
        let v = if q.verdict == Verdict::NotMet {
            format!("**{}**", q.verdict.label())
        } else {
            q.verdict.label().into()
        };
        let _ = writeln!(s, "| {} | {} | {} |", q.id, q.title, v);
    }
    if !r.variants.is_empty() {
        let _ = writeln!(
            s,
            "\n## Verdicts per estimator variant\n\nThe same acceptance criteria applied to each estimator variant; the requirement's verdict is the product default's, the others are reported.\n\n| ID | Variant | Verdict | Criteria not met |\n|---|---|---|---|"
        );
        for v in &r.variants {
            let label = if v.verdict == Verdict::NotMet {
                format!("**{}**", v.verdict.label())
            } else {
                v.verdict.label().into()
            };
            let _ = writeln!(
                s,
                "| {} | {}{} | {} | {} |",
                v.requirement,
                v.variant,
                if v.decides { "" } else { " (reported)" },
                label,
                if v.failing.is_empty() {
                    "-".to_string()
                } else {
                    v.failing.join("; ")
                }
            );
        }
    }
    let _ = writeln!(
        s,
        "\n## Table I, three ways\n\nUnits as printed (deg^2, mm^2, deg, mm, %). Monte Carlo with 95 % interval.\n\n| Cell | Paper | Closed form as printed | Covariance (as built) | Monte Carlo (native) | Monte Carlo (FMU) | Verdict |\n|---|---|---|---|---|---|---|"
    );
    for row in table1_rows(r) {
        let _ = writeln!(s, "| {} |", row.join(" | "));
    }
    let _ = writeln!(s, "\n## Findings per requirement\n");
    for q in &r.requirements {
        let _ = writeln!(s, "### {}: {} — {}\n", q.id, q.title, q.verdict.label());
        let _ = writeln!(
            s,
            "- Source: section {}, {}: \"{}\"",
            q.source.section, q.source.reference, q.source.quote
        );
        let _ = writeln!(s, "- Statement: {}", q.statement);
        let _ = writeln!(s, "- Methods: {}", q.methods.join(", "));
        let _ = writeln!(s, "- Configuration: {}", q.configuration);
        let _ = writeln!(s, "- Acceptance: {}", q.acceptance);
        for l in decision_lines(q) {
            let _ = writeln!(s, "- {l}");
        }
        for f in &q.findings {
            let _ = writeln!(s, "- Finding: {f}");
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(
        s,
        "## Review-note decisions\n\n| Note | Topic | Decision |\n|---|---|---|"
    );
    for d in &r.decisions {
        let _ = writeln!(s, "| {} | {} | {} |", d.review_note, d.topic, d.decision);
    }
    let _ = writeln!(
        s,
        "\n## Evidence checks\n\n| Check | Requirement | Passed | Detail |\n|---|---|---|---|"
    );
    for c in &r.checks {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            c.id,
            c.requirement,
            if c.passed { "yes" } else { "**NO**" },
            c.detail
        );
    }
    let _ = writeln!(
        s,
        "\n## Figures\n\n| ID | Quantity | Method | Value [95 % CI] | Unit | Configuration |\n|---|---|---|---|---|---|"
    );
    for f in &r.figures {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            f.id,
            f.quantity,
            f.method.label(),
            fig_value(f),
            f.unit,
            f.configuration
        );
    }
    let _ = writeln!(s, "\n## Configurations\n");
    for (k, v) in &r.configurations {
        let _ = writeln!(s, "- `{k}`: {v}");
    }
    let _ = writeln!(s, "\n## Statistics\n");
    for v in &r.statistics {
        let _ = writeln!(s, "- {v}");
    }
    let _ = writeln!(s, "\n## Host\n");
    for (k, v) in &r.host {
        let _ = writeln!(s, "- {k}: {v}");
    }
    s
}

pub fn html(r: &Report, p: &Plots) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{}</title><style>body{{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}}table{{border-collapse:collapse;font-size:12px}}td,th{{border:1px solid #ccc;padding:3px 6px;vertical-align:top}}.met{{color:#176a1a}}.not_met{{color:#b00;font-weight:bold}}.not_evaluated{{color:#777}}figure{{margin:1em 0}}</style></head><body>",
        esc(&r.title)
    );
    let _ = write!(
        s,
        "<h1>{} ({} configuration)</h1><p>{}</p><p><b>Per-sample definition:</b> {}</p>",
        esc(&r.title),
        esc(&r.run),
        esc(&r.paper),
        esc(&r.per_sample_definition)
    );
    let m = &r.summary;
    let _ = write!(
        s,
        "<p><b>Summary:</b> {} met, {} not met, {} not evaluated; evidence checks {} passed, {} failed.</p>",
        m.met, m.not_met, m.not_evaluated, m.checks_passed, m.checks_failed
    );
    let _ = write!(
        s,
        "<h2>Requirements</h2><table><tr><th>ID</th><th>Title</th><th>Verdict</th><th>Findings</th></tr>"
    );
    for q in &r.requirements {
        let class = serde_json::to_value(q.verdict)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default();
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}<br><small>§{} {}: “{}”</small></td><td class=\"{class}\">{}</td><td><ul>",
            esc(&q.id),
            esc(&q.title),
            esc(&q.source.section),
            esc(&q.source.reference),
            esc(&q.source.quote),
            q.verdict.label()
        );
        for l in decision_lines(q) {
            let _ = write!(s, "<li><b>{}</b></li>", esc(&l));
        }
        for f in &q.findings {
            let _ = write!(s, "<li>{}</li>", esc(f));
        }
        s.push_str("</ul></td></tr>");
    }
    s.push_str("</table>");
    if !r.variants.is_empty() {
        s.push_str("<h2>Verdicts per estimator variant</h2><p>The same acceptance criteria applied to each estimator variant; the requirement's verdict is the product default's, the others are reported.</p><table><tr><th>ID</th><th>Variant</th><th>Verdict</th><th>Criteria not met</th></tr>");
        for v in &r.variants {
            let class = serde_json::to_value(v.verdict)
                .ok()
                .and_then(|x| x.as_str().map(String::from))
                .unwrap_or_default();
            let _ = write!(
                s,
                "<tr><td>{}</td><td>{}{}</td><td class=\"{class}\">{}</td><td>{}</td></tr>",
                esc(&v.requirement),
                esc(&v.variant),
                if v.decides { "" } else { " (reported)" },
                v.verdict.label(),
                esc(&v.failing.join("; "))
            );
        }
        s.push_str("</table>");
    }
    s.push_str("<h2>Table I comparison</h2>");
    let groups: Vec<(String, Vec<f64>, Option<(f64, f64)>)> = p
        .table1
        .iter()
        .map(|(l, pa, cv, mc, lo, hi)| (l.clone(), vec![*pa, *cv, *mc], Some((*lo, *hi))))
        .collect();
    if !groups.is_empty() {
        let _ = write!(
            s,
            "<figure>{}</figure>",
            bar_chart_log(
                "Table I error variances: printed vs as built",
                "variance (deg^2 or mm^2)",
                &["paper", "covariance", "Monte Carlo"],
                &groups
            )
        );
    }
    s.push_str("<table><tr><th>Cell</th><th>Paper</th><th>Closed form</th><th>Covariance</th><th>Monte Carlo</th><th>MC (FMU)</th><th>Verdict</th></tr>");
    for row in table1_rows(r) {
        s.push_str("<tr>");
        for c in row {
            let _ = write!(s, "<td>{}</td>", esc(&c));
        }
        s.push_str("</tr>");
    }
    s.push_str("</table><h2>Tip noise at rest</h2>");
    if !p.psd.is_empty() {
        let series: Vec<Series> = p.psd.iter().map(|(l, f, y)| Series { label: l, x: f, y }).collect();
        let xa = Axis {
            lo: 0.5,
            hi: 100.0,
            log: true,
        };
        let ya = Axis::fit(
            p.psd
                .iter()
                .flat_map(|(_, f, y)| f.iter().zip(y).filter(|(f, _)| **f >= 0.5).map(|(_, y)| *y)),
            true,
        );
        let _ = write!(
            s,
            "<figure>{}</figure>",
            line_chart(
                "PSD of the tremor-band tip displacement at rest",
                "frequency (Hz)",
                "um^2/Hz",
                xa,
                ya,
                &series,
                &[(8.0, 12.0, "tremor band")],
                &[]
            )
        );
    }
    s.push_str("<h2>Bandwidth sweep</h2>");
    if !p.bode.is_empty() {
        let gains: Vec<Series> = p
            .bode
            .iter()
            .map(|(l, f, g, _)| Series { label: l, x: f, y: g })
            .collect();
        let phases: Vec<Series> = p
            .bode
            .iter()
            .map(|(l, f, _, ph)| Series { label: l, x: f, y: ph })
            .collect();
        let xa = Axis {
            lo: 1.0,
            hi: 100.0,
            log: true,
        };
        let ga = Axis::fit(
            p.bode.iter().flat_map(|b| b.2.iter().copied()).chain([0.5, -6.0]),
            false,
        );
        let pa = Axis::fit(p.bode.iter().flat_map(|b| b.3.iter().copied()), false);
        let _ = write!(
            s,
            "<figure>{}</figure>",
            line_chart(
                "Gain: tremor-band tip X_W / true tip X_W",
                "frequency (Hz)",
                "gain (dB)",
                xa,
                ga,
                &gains,
                &[(8.0, 12.0, "tremor"), (15.0, 15.3, "15 Hz")],
                &[(-3.0103, "-3 dB")]
            )
        );
        let _ = write!(
            s,
            "<figure>{}</figure>",
            line_chart(
                "Phase",
                "frequency (Hz)",
                "phase (deg)",
                xa,
                pa,
                &phases,
                &[(8.0, 12.0, "tremor")],
                &[(0.0, "0")]
            )
        );
    }
    s.push_str("<h2>Tremor over time</h2>");
    if !p.tremor.is_empty() {
        let series: Vec<Series> = p.tremor.iter().map(|(l, t, y)| Series { label: l, x: t, y }).collect();
        let xa = Axis::fit(p.tremor.iter().flat_map(|x| x.1.iter().copied()), false);
        let ya = Axis::fit(p.tremor.iter().flat_map(|x| x.2.iter().copied()), false);
        let _ = write!(
            s,
            "<figure>{}</figure>",
            line_chart(
                "Tip tremor along X_W (noise on)",
                "time (s)",
                "um",
                Axis {
                    lo: xa.lo,
                    hi: xa.hi,
                    log: false
                },
                ya,
                &series,
                &[],
                &[]
            )
        );
    }
    s.push_str("<h2>Tilt error at rest (paper sensor noise)</h2>");
    if !p.tilt.is_empty() {
        let series: Vec<Series> = p.tilt.iter().map(|(l, t, y)| Series { label: l, x: t, y }).collect();
        let xa = Axis::fit(p.tilt.iter().flat_map(|x| x.1.iter().copied()), false);
        let ya = Axis::fit(
            p.tilt
                .iter()
                .flat_map(|x| x.2.iter().copied())
                .filter(|v| v.is_finite() && *v > 1e-6),
            true,
        );
        let _ = write!(
            s,
            "<figure>{}</figure>",
            line_chart(
                "Tilt error (angle between estimated and true Z_W in {B}), Z_B up",
                "time (s)",
                "deg",
                xa,
                ya,
                &series,
                &[],
                &[(1.0, "1 deg"), (0.25, "0.25 deg")]
            )
        );
    }
    s.push_str(
        "<h2>Evidence checks</h2><table><tr><th>Check</th><th>Requirement</th><th>Passed</th><th>Detail</th></tr>",
    );
    for c in &r.checks {
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{}</td></tr>",
            esc(&c.id),
            esc(&c.requirement),
            if c.passed { "met" } else { "not_met" },
            if c.passed { "yes" } else { "NO" },
            esc(&c.detail)
        );
    }
    s.push_str("</table><h2>Review-note decisions</h2><table>");
    for d in &r.decisions {
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td></tr>",
            d.review_note,
            esc(&d.topic),
            esc(&d.decision)
        );
    }
    s.push_str("</table><h2>All figures</h2><table><tr><th>ID</th><th>Quantity</th><th>Method</th><th>Value [95 % CI]</th><th>Unit</th><th>Config</th></tr>");
    for f in &r.figures {
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&f.id),
            esc(&f.quantity),
            f.method.label(),
            esc(&fig_value(f)),
            esc(&f.unit),
            esc(&f.configuration)
        );
    }
    s.push_str("</table><h2>Configurations</h2><ul>");
    for (k, v) in &r.configurations {
        let _ = write!(s, "<li><code>{}</code>: {}</li>", esc(k), esc(v));
    }
    s.push_str("</ul></body></html>");
    s
}
