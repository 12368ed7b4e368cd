//! Minimal hand-written SVG line and bar charts (no fonts or system libraries needed).

use std::fmt::Write;

const COLORS: [&str; 6] = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"];

/// An axis: linear or log10.
#[derive(Clone, Copy)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
}

impl Axis {
    fn frac(&self, v: f64) -> f64 {
        if self.log {
            (v.max(1e-300).log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }
    fn ticks(&self) -> Vec<f64> {
        if self.log {
            let (a, b) = (self.lo.log10().floor() as i32, self.hi.log10().ceil() as i32);
            (a..=b)
                .map(|e| 10f64.powi(e))
                .filter(|v| *v >= self.lo * 0.999 && *v <= self.hi * 1.001)
                .collect()
        } else {
            let span = self.hi - self.lo;
            let step = 10f64.powf((span / 5.0).log10().floor());
            let step = [1.0, 2.0, 5.0, 10.0]
                .iter()
                .map(|m| m * step)
                .find(|s| span / s <= 7.0)
                .unwrap_or(step);
            let mut v = (self.lo / step).ceil() * step;
            let mut out = Vec::new();
            while v <= self.hi + 1e-9 * span {
                out.push(if v.abs() < 1e-12 * span { 0.0 } else { v });
                v += step;
            }
            out
        }
    }
    /// Bounds covering `values` (log: positive values only).
    pub fn fit(values: impl Iterator<Item = f64>, log: bool) -> Axis {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if !lo.is_finite() {
            return Axis {
                lo: 0.0,
                hi: 1.0,
                log: false,
            };
        }
        if log {
            Axis {
                lo: 10f64.powf(lo.log10().floor()),
                hi: 10f64.powf(hi.log10().ceil()),
                log,
            }
        } else {
            let pad = 0.05 * (hi - lo).max(1e-30);
            Axis {
                lo: lo - pad,
                hi: hi + pad,
                log,
            }
        }
    }
}

fn tick_label(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if (1e-2..1e4).contains(&a) {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.0e}")
    }
}

/// One line series.
pub struct Series<'a> {
    pub label: &'a str,
    pub x: &'a [f64],
    pub y: &'a [f64],
}

/// The opening `<svg>` element of a `w` x `h` chart and its title centred at `x_title`.
fn header(w: f64, h: f64, x_title: f64, title: &str) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="11">"#
    );
    let _ = write!(
        s,
        r#"<text x="{x_title}" y="18" text-anchor="middle" font-size="13">{}</text>"#,
        esc(title)
    );
    s
}

/// A line chart; `bands` are shaded x ranges (e.g. the tremor band), `hlines` horizontal
/// reference lines (value, label).
pub fn line_chart(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    xa: Axis,
    ya: Axis,
    series: &[Series],
    bands: &[(f64, f64, &str)],
    hlines: &[(f64, &str)],
) -> String {
    let (w, h, l, r, t, b) = (720.0, 360.0, 70.0, 170.0, 30.0, 45.0);
    let pw = w - l - r;
    let ph = h - t - b;
    let px = |v: f64| l + xa.frac(v).clamp(-0.02, 1.02) * pw;
    let py = |v: f64| t + (1.0 - ya.frac(v).clamp(-0.02, 1.02)) * ph;
    let mut s = header(w, h, l + pw / 2.0, title);
    for (lo, hi, label) in bands {
        let (x0, x1) = (px(*lo), px(*hi));
        let _ = write!(
            s,
            r##"<rect x="{x0:.1}" y="{t}" width="{:.1}" height="{ph}" fill="#ffe9a8" opacity="0.6"/><text x="{:.1}" y="{:.1}" text-anchor="middle" fill="#8a6d00">{}</text>"##,
            x1 - x0,
            (x0 + x1) / 2.0,
            t + 12.0,
            esc(label)
        );
    }
    for v in xa.ticks() {
        let x = px(v);
        let _ = write!(
            s,
            r##"<line x1="{x:.1}" y1="{t}" x2="{x:.1}" y2="{}" stroke="#ddd"/><text x="{x:.1}" y="{}" text-anchor="middle">{}</text>"##,
            t + ph,
            t + ph + 14.0,
            tick_label(v)
        );
    }
    for v in ya.ticks() {
        let y = py(v);
        let _ = write!(
            s,
            r##"<line x1="{l}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#ddd"/><text x="{}" y="{:.1}" text-anchor="end">{}</text>"##,
            l + pw,
            l - 4.0,
            y + 4.0,
            tick_label(v)
        );
    }
    for (v, label) in hlines {
        let y = py(*v);
        let _ = write!(
            s,
            r##"<line x1="{l}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#555" stroke-dasharray="5,3"/><text x="{}" y="{:.1}" fill="#555">{}</text>"##,
            l + pw,
            l + 4.0,
            y - 3.0,
            esc(label)
        );
    }
    let _ = write!(
        s,
        r##"<rect x="{l}" y="{t}" width="{pw}" height="{ph}" fill="none" stroke="#333"/>"##
    );
    for (i, se) in series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        let mut d = String::new();
        for (k, (&x, &y)) in se.x.iter().zip(se.y).enumerate() {
            if !(x.is_finite() && y.is_finite()) || (ya.log && y <= 0.0) {
                continue;
            }
            let _ = write!(
                d,
                "{}{:.1},{:.1}",
                if k == 0 || d.is_empty() { "M" } else { " L" },
                px(x),
                py(y)
            );
        }
        let _ = write!(s, r#"<path d="{d}" fill="none" stroke="{c}" stroke-width="1.5"/>"#);
        let ly = t + 14.0 + 16.0 * i as f64;
        let _ = write!(
            s,
            r#"<line x1="{}" y1="{ly}" x2="{}" y2="{ly}" stroke="{c}" stroke-width="2"/><text x="{}" y="{}">{}</text>"#,
            l + pw + 8.0,
            l + pw + 26.0,
            l + pw + 30.0,
            ly + 4.0,
            esc(se.label)
        );
    }
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        l + pw / 2.0,
        h - 8.0,
        esc(xlabel)
    );
    let _ = write!(
        s,
        r#"<text x="14" y="{}" text-anchor="middle" transform="rotate(-90 14 {})">{}</text>"#,
        t + ph / 2.0,
        t + ph / 2.0,
        esc(ylabel)
    );
    s.push_str("</svg>");
    s
}

/// Grouped bars on a log axis: per group (label, values per series, optional interval of the
/// last series).
pub fn bar_chart_log(
    title: &str,
    ylabel: &str,
    series: &[&str],
    groups: &[(String, Vec<f64>, Option<(f64, f64)>)],
) -> String {
    let n = groups.len().max(1) as f64;
    let (w, h, l, r, t, b) = (80.0 + 70.0 * n + 170.0, 380.0, 70.0, 170.0, 30.0, 110.0);
    let pw = w - l - r;
    let ph = h - t - b;
    let ya = Axis::fit(
        groups.iter().flat_map(|g| g.1.iter().copied().chain(g.2.map(|c| c.1))),
        true,
    );
    let py = |v: f64| t + (1.0 - ya.frac(v).clamp(0.0, 1.0)) * ph;
    let mut s = header(w, h, l + pw / 2.0, title);
    for v in ya.ticks() {
        let y = py(v);
        let _ = write!(
            s,
            r##"<line x1="{l}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#ddd"/><text x="{}" y="{:.1}" text-anchor="end">{}</text>"##,
            l + pw,
            l - 4.0,
            y + 4.0,
            tick_label(v)
        );
    }
    let gw = pw / n;
    let bw = gw * 0.8 / series.len().max(1) as f64;
    for (gi, (label, vals, ci)) in groups.iter().enumerate() {
        let x0 = l + gi as f64 * gw + 0.1 * gw;
        for (si, v) in vals.iter().enumerate() {
            if !(v.is_finite() && *v > 0.0) {
                continue;
            }
            let x = x0 + si as f64 * bw;
            let y = py(*v);
            let _ = write!(
                s,
                r#"<rect x="{x:.1}" y="{y:.1}" width="{:.1}" height="{:.1}" fill="{}"/>"#,
                bw * 0.9,
                t + ph - y,
                COLORS[si % COLORS.len()]
            );
            if let (true, Some((lo, hi))) = (si + 1 == vals.len(), ci) {
                let xc = x + bw * 0.45;
                let _ = write!(
                    s,
                    r##"<line x1="{xc:.1}" y1="{:.1}" x2="{xc:.1}" y2="{:.1}" stroke="#000"/>"##,
                    py(*lo),
                    py(*hi)
                );
            }
        }
        let xc = x0 + 0.4 * gw;
        let _ = write!(
            s,
            r#"<text x="{xc:.1}" y="{}" text-anchor="end" transform="rotate(-40 {xc:.1} {})">{}</text>"#,
            t + ph + 14.0,
            t + ph + 14.0,
            esc(label)
        );
    }
    let _ = write!(
        s,
        r##"<rect x="{l}" y="{t}" width="{pw}" height="{ph}" fill="none" stroke="#333"/>"##
    );
    for (i, name) in series.iter().enumerate() {
        let ly = t + 14.0 + 16.0 * i as f64;
        let _ = write!(
            s,
            r#"<rect x="{}" y="{}" width="14" height="10" fill="{}"/><text x="{}" y="{}">{}</text>"#,
            l + pw + 8.0,
            ly - 6.0,
            COLORS[i % COLORS.len()],
            l + pw + 26.0,
            ly + 4.0,
            esc(name)
        );
    }
    let _ = write!(
        s,
        r#"<text x="14" y="{}" text-anchor="middle" transform="rotate(-90 14 {})">{}</text>"#,
        t + ph / 2.0,
        t + ph / 2.0,
        esc(ylabel)
    );
    s.push_str("</svg>");
    s
}

pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A tornado chart: one horizontal bar per parameter from its low-setting change to its
/// high-setting change (`(label, low, high)`, in `xlabel` units about a baseline at 0), sorted
/// by the larger magnitude, largest on top. Low settings blue, high settings red.
pub fn tornado_chart(title: &str, xlabel: &str, bars: &[(String, f64, f64)]) -> String {
    let mut rows: Vec<&(String, f64, f64)> = bars.iter().collect();
    rows.sort_by(|a, b| b.1.abs().max(b.2.abs()).total_cmp(&a.1.abs().max(a.2.abs())));
    let n = rows.len().max(1) as f64;
    let (w, l, r, t, b, rh) = (720.0, 300.0, 30.0, 30.0, 40.0, 26.0);
    let h = t + b + rh * n;
    let pw = w - l - r;
    let m = rows
        .iter()
        .flat_map(|x| [x.1.abs(), x.2.abs()])
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let m = if m > 0.0 { m * 1.1 } else { 1.0 };
    let xa = Axis {
        lo: -m,
        hi: m,
        log: false,
    };
    let px = |v: f64| l + xa.frac(v.clamp(-m, m)) * pw;
    let mut s = header(w, h, l + pw / 2.0, title);
    for v in xa.ticks() {
        let x = px(v);
        let _ = write!(
            s,
            r##"<line x1="{x:.1}" y1="{t}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{}</text>"##,
            h - b,
            h - b + 14.0,
            tick_label(v)
        );
    }
    for (i, (label, lo, hi)) in rows.iter().enumerate() {
        let y = t + rh * i as f64 + 4.0;
        for (v, color) in [(*lo, COLORS[0]), (*hi, COLORS[1])] {
            if !v.is_finite() {
                continue;
            }
            let (x0, x1) = (px(0.0).min(px(v)), px(0.0).max(px(v)));
            let _ = write!(
                s,
                r#"<rect class="tornado-bar" x="{x0:.1}" y="{y:.1}" width="{:.1}" height="{:.1}" fill="{color}" fill-opacity="0.8"/>"#,
                (x1 - x0).max(0.5),
                rh - 8.0
            );
        }
        let _ = write!(
            s,
            r#"<text x="{}" y="{:.1}" text-anchor="end">{}</text>"#,
            l - 6.0,
            y + rh / 2.0,
            esc(label)
        );
    }
    let _ = write!(
        s,
        r##"<line x1="{0:.1}" y1="{t}" x2="{0:.1}" y2="{1:.1}" stroke="#000"/><rect x="{l}" y="{t}" width="{pw}" height="{2:.1}" fill="none" stroke="#333"/>"##,
        px(0.0),
        h - b,
        h - b - t
    );
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{} (blue: low setting, red: high setting)</text>"#,
        l + pw / 2.0,
        h - 6.0,
        esc(xlabel)
    );
    s.push_str("</svg>");
    s
}
