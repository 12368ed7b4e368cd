//! `cargo xtask design`: runs the design study of the core library ([`tremor_imu::design`]:
//! sensor x geometry x tip distance x sample rate, its Monte Carlo and its recommendation) and
//! writes it out: `target/design/designs.json` (with each design's FMU start values, named by
//! the TremorImu variable table of the FMU crate) and `designs.html` (a table and a Pareto plot).
//! Fails when the study's recommendation and the checked-in [`RECOMMENDED_FILE`] disagree.

use crate::{Result, root};
use serde_json::{Value, json};
use tremor_imu::design::{
    BANDWIDTH_HZ, BIAS_UNITS, Constraints, DESIGN_TEMPERATURE_CHANGE_K, Design, DesignSpec, McResult, McSettings,
    RESOLUTION_M, Study, TILT_MAX_DEG, TILT_ORIENTATIONS, TILT_RMS_DEG, TILT_RUN_S, TILT_SETTLE_S, UNIT_EXCEEDANCE,
    WARM_UP_TIME_CONSTANT_S, in_sweep, spec, study,
};
use tremor_imu::sensor::catalogue::{CATALOGUE, CostClass};

/// The checked-in definition of the recommended design, relative to the repository root.
pub const RECOMMENDED_FILE: &str = "verification/recommended_design.json";

/// The TremorImu FMU's start values that make it this design (names of its variable table):
/// sample period, geometry, fusion variances, and the part's sensor model
/// ([`tremor_imu_fmu::models::tremor_imu::sensor_parameters`]). The seed is left to the run.
pub fn fmu_start_values(d: &Design) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    m.insert("sample_period".into(), json!(1.0 / d.sample_rate_hz));
    // The drift-bounded estimator (the FMU's default, named so that a changed default cannot
    // change the runs).
    m.insert("estimator.variant".into(), json!(3));
    for (i, p) in d.geometry.positions().iter().enumerate() {
        for (a, v) in ["x", "y", "z"].iter().zip(p.iter()) {
            m.insert(format!("geometry.p{}.{a}", i + 1), json!(v));
        }
    }
    m.insert("geometry.tip_distance".into(), json!(d.geometry.tip_distance_m()));
    for c in tremor_imu::Channel::ALL {
        m.insert(
            format!("estimator.channel_noise_variance.{}", c.name()),
            json!(d.channel_variance_mps2_sq),
        );
    }
    let params = d.part.accel_params(d.sample_rate_hz, d.noise_bandwidth_hz());
    for (name, v) in tremor_imu_fmu::models::tremor_imu::sensor_parameters(&params) {
        m.insert(name, json!(v));
    }
    m
}

fn xyz_um(v: [f64; 3]) -> Value {
    json!({"x": v[0] * 1e6, "y": v[1] * 1e6, "z": v[2] * 1e6})
}

fn mc_json(mc: &McResult, estimator: &str) -> Value {
    json!({
        "estimator": estimator,
        "runs": mc.runs,
        "duration_s": mc.duration_s,
        "discard_s": mc.discard_s,
        "world_frame": xyz_um(mc.rms_8_12_m),
        "world_frame_upper95": xyz_um(mc.upper95_8_12_m),
        "instrument_frame": xyz_um(mc.instrument_rms_8_12_m),
        "instrument_frame_upper95": xyz_um(mc.instrument_upper95_8_12_m),
    })
}

/// The tilt screen with the bias figures of one design ([`tremor_imu::design::bias`]).
fn screen_json(d: &Design) -> Value {
    let s = &d.tilt_screen;
    let b = &s.bias;
    json!({
        "rms": s.rms_deg,
        "max": s.max_deg,
        "bias_rms": b.rms_deg,
        "bias_unit_level": b.unit_level_deg,
        "bias_per_orientation_rms": b.per_orientation_rms_deg,
        "common_mode": b.common_mode_deg,
        "differential_at_rest": b.differential_deg,
        "differential_unlearnt": b.differential_unlearnt_deg,
        "temperature_change_k": b.temperature_change_k,
        "source": format!("tremor_imu::design::DesignPoint::tilt_screen: the noise of the loop's linear model and the part's error figures after a turn-on calibration and a warm-up by {} K (tau {WARM_UP_TIME_CONSTANT_S} s): offset tempco, sensitivity tempco x 1 g along gravity, bias instability and random walk, as common mode across gravity and as differential bias through the loop (Ki), learnt at rest but for the learning's lag; per orientation gravity along X_B, Y_B, Z_B; rms = RMS over units in quadrature with the noise, max = noise 5 % level of a run + the level a unit exceeds with probability {UNIT_EXCEEDANCE}", b.temperature_change_k),
    })
}

/// The JSON of one design (the schema of `designs.json`, plus descriptive fields).
pub fn design_json(d: &Design) -> Value {
    let m = d.meets();
    let p = d.geometry.positions();
    json!({
        "id": d.id,
        "sensor": d.part.name,
        "sensor_id": d.part.id,
        "noise_density_ug_per_rthz": d.part.noise_density_ug_per_rthz,
        "sample_rate_hz": d.sample_rate_hz,
        "noise_bandwidth_hz": d.noise_bandwidth_hz(),
        "positions_m": p.iter().map(|v| [v.x, v.y, v.z]).collect::<Vec<_>>(),
        "tip_m": [0.0, 0.0, d.geometry.tip_distance_m()],
        "handle_diameter_m": d.handle_diameter_m,
        "handle_length_m": d.handle_length_m,
        "packages": d.part.packages_per_array(),
        "cost_class": format!("{:?}", d.part.cost_class),
        "band_rms_um": {
            "analytic": xyz_um(d.band_rms_8_12_m),
            "monte_carlo": d.monte_carlo.as_ref().map(|mc| xyz_um(mc.rms_8_12_m)),
            "monte_carlo_upper95": d.monte_carlo.as_ref().map(|mc| xyz_um(mc.upper95_8_12_m)),
            "monte_carlo_frame": "world frame of the drift-bounded estimator (EstimatorConfig::drift_bounded_default on the design; McSettings, monte_carlo)",
            "monte_carlo_runs": d.monte_carlo.as_ref().map(|mc| mc_json(mc, "drift-bounded (product default)")),
            "monte_carlo_paper_estimator": d.monte_carlo_paper_estimator.as_ref().map(|mc| mc_json(mc, "paper (eqs. 2-16 as printed, open loop); its attitude drift mixes the world axes, the instrument frame is the per-axis figure")),
            "analytic_6_16_hz": xyz_um(d.band_rms_6_16_m),
        },
        "bandwidth_hz": d.bandwidth_hz,
        "fmu_start_values": fmu_start_values(d),
        "tilt_deg": {
            "analytic_rms": d.tilt.rms_deg,
            "analytic_max": d.tilt.max_deg,
            "loop_hz": d.tilt.loop_hz,
            "analytic_source": "linear model of the drift-bounded loop (tremor_imu::drift::tilt_variance_at_rest via tremor_imu::design::DesignPoint::tilt_bound): RMS of the worst orientation with gravity along a body axis; max = the level exceeded with probability <= 5 % in a 60 s run after 10 s (Rayleigh union bound)",
            "simulated_max": d.tilt_sim.as_ref().map(|t| t.max_deg),
            "simulated_rms": d.tilt_sim.as_ref().map(|t| t.rms_deg),
            "simulated_per_orientation": d.tilt_sim.as_ref().map(|t| TILT_ORIENTATIONS.iter().zip(&t.per_orientation_deg).zip(&t.per_unit_deg).map(|((o, (mx, rms)), u)| json!({"orientation": o.0, "max": mx, "rms": rms, "per_unit": u.iter().zip(&t.units).map(|((a, b), n)| json!({"unit": n, "max": a, "rms": b})).collect::<Vec<_>>()})).collect::<Vec<_>>()),
            "simulated_source": format!("drift-bounded estimator at rest, one {TILT_RUN_S} s run per orientation and unit ({BIAS_UNITS:?} of the part's datasheet preset, calibrated at turn-on, warming by {DESIGN_TEMPERATURE_CHANGE_K} K with tau {WARM_UP_TIME_CONSTANT_S} s) from the true state, tilt from {TILT_SETTLE_S} s (design::tilt_runs)"),
            "screen_with_bias": screen_json(d),
        },
        "meets": {
            "R-RES-E2E": m.resolution,
            "R-BW": m.bandwidth,
            "R-DRIFT-REST": m.tilt,
            "range >= 2 g": m.range,
            "all": m.all(),
        },
    })
}

/// The checked-in recommended design (`verification/recommended_design.json`).
pub fn recommended_file() -> Result<DesignSpec> {
    let path = root().join(RECOMMENDED_FILE);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The JSON document.
pub fn study_json(s: &Study) -> Value {
    json!({
        "requirements": {
            "resolution_um_8_12_hz": RESOLUTION_M * 1e6,
            "bandwidth_hz": BANDWIDTH_HZ,
            "tilt_max_deg": TILT_MAX_DEG,
            "tilt_rms_deg": TILT_RMS_DEG,
        },
        "noise_rule": "per-sample variance N^2 B with B = sample rate (the paper's 3850 mm^2/s^4 = (200 ug)^2 x 1 kHz); tremor_imu::sensor::catalogue",
        "estimator": "drift-bounded, the product default (EstimatorConfig::drift_bounded_default with the design's sample period, geometry and fusion variances; tremor_imu::design::DesignPoint::estimator_config) at rest; linearised model tremor_imu::inband; Monte Carlo of short runs, see McSettings; the paper's open-loop estimator on the same runs for the paper's and the recommended design (band_rms_um.monte_carlo_paper_estimator)",
        "bias_figures": {
            "temperature_change_k": DESIGN_TEMPERATURE_CHANGE_K,
            "warm_up_time_constant_s": WARM_UP_TIME_CONSTANT_S,
            "units": BIAS_UNITS,
            "rule": "the tilt screen carries the parts' error figures after a turn-on calibration (tremor_imu::design::bias); the tilt runs confirm on calibrated units of the part's datasheet preset warming by the temperature change; the in-band Monte Carlo stays on the noise (the bias drift is below the band)",
        },
        "checked_in_design_with_bias_figures": checked_in_json(s),
        "sweep": {"designs": s.designs.len(), "seconds": s.sweep_seconds, "pareto": s.pareto.len(), "monte_carlo_seconds": s.mc_seconds},
        "paper": design_json(&s.paper),
        "recommended": s.recommended.map(|i| s.designs[i].id.clone()),
        "recommended_file": RECOMMENDED_FILE,
        "pareto": s.pareto.iter().map(|&i| s.designs[i].id.clone()).collect::<Vec<_>>(),
        "monte_carlo_confirmed": s.candidates.iter().map(|&i| s.designs[i].id.clone()).collect::<Vec<_>>(),
        // The Monte Carlo-confirmed designs (every field of the schema), then the rest of the
        // Pareto set (analytic figures only).
        "designs": s.candidates.iter().map(|&i| design_json(&s.designs[i])).collect::<Vec<_>>(),
        "pareto_analytic_only": s.pareto.iter().filter(|i| !s.candidates.contains(i)).map(|&i| design_json(&s.designs[i])).collect::<Vec<_>>(),
        "per_sensor": CATALOGUE.iter().filter(|p| in_sweep(p)).map(|p| {
            let mine: Vec<&Design> = s.designs.iter().filter(|d| d.part.id == p.id).collect();
            json!({
                "sensor_id": p.id,
                "designs": mine.len(),
                "meeting_analytically": mine.iter().filter(|d| d.meets().all()).count(),
                "best_worst_axis_8_12_um": mine.iter().map(|d| d.worst_8_12_m() * 1e6).fold(f64::INFINITY, f64::min),
            })
        }).collect::<Vec<_>>(),
        "catalogue": CATALOGUE,
    })
}

/// Whether the checked-in design ([`RECOMMENDED_FILE`]) meets its requirements with the bias
/// figures, as the study evaluated it (null when the file cannot be read or the design is not
/// in the sweep).
fn checked_in_json(s: &Study) -> Value {
    let Ok(file) = recommended_file() else {
        return Value::Null;
    };
    let Some(d) = s.designs.iter().find(|d| d.id == file.id) else {
        return Value::Null;
    };
    let m = d.meets();
    let (max, rms) = d.tilt_deg();
    json!({
        "id": d.id,
        "confirmed": d.tilt_sim.is_some(),
        "tilt_max_deg": max,
        "tilt_rms_deg": rms,
        "tilt_bounds_deg": [TILT_MAX_DEG, TILT_RMS_DEG],
        "tilt_from": if d.tilt_sim.is_some() { "tilt runs on calibrated units with the warm-up" } else { "analytic screen with the bias figures" },
        "screen_with_bias": screen_json(d),
        "meets": {"R-RES-E2E": m.resolution, "R-BW": m.bandwidth, "R-DRIFT-REST": m.tilt, "all": m.all()},
    })
}

fn svg_plot(s: &Study) -> String {
    let (w, h, m) = (720.0, 420.0, 50.0);
    let (xmin, xmax) = (5.0, 50.0);
    let (ymin, ymax) = (-2.0f64, 1.5f64); // log10 um
    let sx = |x: f64| m + (x - xmin) / (xmax - xmin) * (w - 2.0 * m);
    let sy = |y: f64| h - m - (y.max(1e-9).log10() - ymin) / (ymax - ymin) * (h - 2.0 * m);
    let colour = |c: CostClass| match c {
        CostClass::Consumer => "#2a7",
        CostClass::Industrial => "#27c",
        CostClass::Tactical => "#c52",
    };
    let mut out = format!("<svg xmlns='http://www.w3.org/2000/svg' width='{w}' height='{h}' font-size='11'>");
    out += &format!(
        "<rect x='{m}' y='{m}' width='{}' height='{}' fill='none' stroke='#999'/>",
        w - 2.0 * m,
        h - 2.0 * m
    );
    for e in [-2, -1, 0, 1] {
        let y = sy(10f64.powi(e));
        out += &format!(
            "<line x1='{m}' x2='{}' y1='{y}' y2='{y}' stroke='#eee'/><text x='5' y='{y}'>{} um</text>",
            w - m,
            10f64.powi(e)
        );
    }
    for x in [10.0, 20.0, 30.0, 40.0, 50.0] {
        out += &format!("<text x='{}' y='{}'>{x} mm</text>", sx(x) - 10.0, h - m + 15.0);
    }
    let y1 = sy(1.0);
    out += &format!(
        "<line x1='{m}' x2='{}' y1='{y1}' y2='{y1}' stroke='#c00' stroke-dasharray='4'/>",
        w - m
    );
    for &i in &s.pareto {
        let d = &s.designs[i];
        let y = d.monte_carlo.as_ref().map_or(d.worst_8_12_m(), |mc| {
            mc.upper95_8_12_m.iter().copied().fold(0.0, f64::max)
        });
        out += &format!(
            "<circle cx='{:.1}' cy='{:.1}' r='3' fill='{}'><title>{}</title></circle>",
            sx(d.handle_diameter_m * 1e3),
            sy(y * 1e6),
            colour(d.part.cost_class),
            d.id
        );
    }
    let p = &s.paper;
    let py = p.monte_carlo.as_ref().map_or(p.worst_8_12_m(), |mc| {
        mc.upper95_8_12_m.iter().copied().fold(0.0, f64::max)
    });
    out += &format!(
        "<rect x='{:.1}' y='{:.1}' width='8' height='8' fill='#000'><title>paper design</title></rect><text x='{:.1}' y='{:.1}'>paper</text>",
        sx(p.handle_diameter_m * 1e3) - 4.0,
        sy(py * 1e6) - 4.0,
        sx(p.handle_diameter_m * 1e3) + 6.0,
        sy(py * 1e6)
    );
    if let Some(i) = s.recommended {
        let d = &s.designs[i];
        let y = d
            .monte_carlo
            .as_ref()
            .map_or(0.0, |mc| mc.upper95_8_12_m.iter().copied().fold(0.0, f64::max));
        out += &format!(
            "<circle cx='{:.1}' cy='{:.1}' r='7' fill='none' stroke='#000' stroke-width='2'/><text x='{:.1}' y='{:.1}'>recommended</text>",
            sx(d.handle_diameter_m * 1e3),
            sy(y * 1e6),
            sx(d.handle_diameter_m * 1e3) + 9.0,
            sy(y * 1e6) + 4.0
        );
    }
    out += &format!(
        "<text x='{}' y='{}'>handle diameter</text><text x='{m}' y='{}'>worst-axis 8-12 Hz tip noise (Monte Carlo upper 95 %), Pareto set; green consumer, blue industrial, red tactical</text></svg>",
        w / 2.0 - 40.0,
        h - 10.0,
        m - 10.0
    );
    out
}

fn row(d: &Design) -> String {
    let um = |v: [f64; 3]| format!("{:.2} / {:.2} / {:.2}", v[0] * 1e6, v[1] * 1e6, v[2] * 1e6);
    let mc = d.monte_carlo.as_ref();
    let pe = d.monte_carlo_paper_estimator.as_ref();
    let sim = d
        .tilt_sim
        .as_ref()
        .map_or("-".into(), |t| format!("{:.3} / {:.3}", t.rms_deg, t.max_deg));
    format!(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.0}</td><td>{:.0} x {:.0}</td><td>{:.0}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1}</td><td>{:.3} / {:.3}</td><td>{:.3} / {:.3}</td><td>{}</td><td>{}</td></tr>",
        d.id,
        d.part.name,
        d.part.noise_density_ug_per_rthz,
        d.sample_rate_hz,
        d.handle_diameter_m * 1e3,
        d.handle_length_m * 1e3,
        d.geometry.tip_distance_m() * 1e3,
        um(d.band_rms_8_12_m),
        mc.map_or("-".into(), |m| um(m.rms_8_12_m)),
        mc.map_or("-".into(), |m| um(m.upper95_8_12_m)),
        pe.map_or("-".into(), |m| format!(
            "{} (world); {} (instrument frame)",
            um(m.upper95_8_12_m),
            um(m.instrument_upper95_8_12_m)
        )),
        um(d.band_rms_6_16_m),
        d.bandwidth_hz,
        d.tilt.rms_deg,
        d.tilt.max_deg,
        d.tilt_screen.rms_deg,
        d.tilt_screen.max_deg,
        sim,
        if d.meets().all() { "yes" } else { "no" }
    )
}

/// The HTML page: Pareto plot, the paper's design against the recommended ones.
pub fn study_html(s: &Study) -> String {
    let mut best: Vec<&Design> = Vec::new();
    for class in [CostClass::Consumer, CostClass::Industrial, CostClass::Tactical] {
        // The thinnest Monte Carlo-confirmed design of the class, with the most margin.
        if let Some(&i) = s
            .candidates
            .iter()
            .filter(|&&i| s.designs[i].part.cost_class == class && s.designs[i].meets().all())
            .min_by(|&&a, &&b| {
                let k = |d: &Design| (d.handle_diameter_m, d.worst_upper95_m());
                k(&s.designs[a]).partial_cmp(&k(&s.designs[b])).expect("finite")
            })
        {
            best.push(&s.designs[i]);
        }
    }
    let rec = s.recommended.map(|i| &s.designs[i]);
    let head = "<tr><th>design</th><th>sensor</th><th>ug/rtHz</th><th>Hz</th><th>handle mm</th><th>l1 mm</th><th>analytic 8-12 Hz x/y/z um</th><th>MC</th><th>MC upper 95 %</th><th>MC upper 95 %, paper estimator</th><th>analytic 6-16 Hz</th><th>BW Hz</th><th>tilt rms/max deg, analytic (noise)</th><th>tilt rms/max deg, screen with bias</th><th>tilt rms/max deg, simulated (calibrated units, warm-up)</th><th>meets</th></tr>";
    let mut rows = row(&s.paper);
    if let Some(r) = rec {
        rows += &row(r);
    }
    for d in best {
        if rec.map(|r| r.id != d.id).unwrap_or(true) {
            rows += &row(d);
        }
    }
    format!(
        "<!doctype html><html><head><meta charset='utf-8'><title>TremorIMU design study</title><style>body{{font-family:sans-serif}}td,th{{border:1px solid #ccc;padding:2px 5px;font-size:12px}}table{{border-collapse:collapse}}</style></head><body>\
         <h1>Design study: sensor, geometry and tip distance for &lt; 1 um in 8-12 Hz</h1>\
         <p>{} designs swept in {:.2} s; {} on the Pareto front (noise, handle diameter, handle length, cost); Monte Carlo of the confirmed ones in {:.1} s. Recommended: <b>{}</b>.</p>\
         <p>Noise rule: per-sample variance N<sup>2</sup> B with B = sample rate, the paper's assumption (3850 mm<sup>2</sup>/s<sup>4</sup>). Estimator: the drift-bounded product default on each design. Tilt: analytic from the drift loop's linear model (worst orientation; max = 5 % exceedance level of a 60 s run), with the parts' bias figures after a turn-on calibration and a warm-up by {} K (the screen), simulated by one 60 s run at rest per orientation (four orientations, from 10 s) and unit (units {:?}, calibrated, warming). Monte Carlo: 16 runs of 20 s at rest (the paper's design 32), world frame; the paper's open-loop estimator on the same runs for the paper's and the recommended design.</p>\
         {}<h2>The paper's design, the recommended one and the thinnest confirmed design of each cost class</h2><table>{head}{rows}</table></body></html>",
        s.designs.len(),
        s.sweep_seconds,
        s.pareto.len(),
        s.mc_seconds,
        rec.map_or("none".into(), |d| d.id.clone()),
        DESIGN_TEMPERATURE_CHANGE_K,
        BIAS_UNITS,
        svg_plot(s)
    )
}

/// `cargo xtask design`: fails when the recommendation differs from the checked-in
/// [`RECOMMENDED_FILE`] (after writing the files, so that the difference can be read).
pub fn run() -> Result<()> {
    let s = study(&Constraints::default(), &McSettings::default(), 64);
    let dir = root().join("target").join("design");
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let json = serde_json::to_string_pretty(&study_json(&s)).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("designs.json"), json).map_err(|e| format!("cannot write designs.json: {e}"))?;
    std::fs::write(dir.join("designs.html"), study_html(&s)).map_err(|e| format!("cannot write designs.html: {e}"))?;
    eprintln!(
        "design: {} designs in {:.2} s, {} on the Pareto front, Monte Carlo {:.1} s; recommended {}",
        s.designs.len(),
        s.sweep_seconds,
        s.pareto.len(),
        s.mc_seconds,
        s.recommended.map_or("none".into(), |i| s.designs[i].id.clone())
    );
    let p = &s.paper;
    eprintln!(
        "paper: analytic {:?} um, Monte Carlo {:?} um (upper 95 % {:?})",
        p.band_rms_8_12_m.map(|x| x * 1e6),
        p.monte_carlo.as_ref().map(|m| m.rms_8_12_m.map(|x| x * 1e6)),
        p.monte_carlo.as_ref().map(|m| m.upper95_8_12_m.map(|x| x * 1e6))
    );
    eprintln!(
        "paper estimator on the same runs: paper design upper 95 % {:?} um (world), {:?} um (instrument frame)",
        p.monte_carlo_paper_estimator
            .as_ref()
            .map(|m| m.upper95_8_12_m.map(|x| x * 1e6)),
        p.monte_carlo_paper_estimator
            .as_ref()
            .map(|m| m.instrument_upper95_8_12_m.map(|x| x * 1e6))
    );
    eprintln!(
        "tilt (analytic rms / max; simulated rms / max, deg): paper {:.3} / {:.3}; {:?}",
        p.tilt.rms_deg,
        p.tilt.max_deg,
        p.tilt_sim.as_ref().map(|t| (t.rms_deg, t.max_deg))
    );
    if let Some(i) = s.recommended {
        let d = &s.designs[i];
        eprintln!(
            "recommended: analytic {:?} um, MC {:?} um (upper 95 % {:?}); paper estimator upper 95 % {:?} um (world), {:?} um (instrument); bandwidth {:.1} Hz; tilt analytic {:.3} / {:.3}, simulated {:?} deg",
            d.band_rms_8_12_m.map(|x| x * 1e6),
            d.monte_carlo.as_ref().map(|m| m.rms_8_12_m.map(|x| x * 1e6)),
            d.monte_carlo.as_ref().map(|m| m.upper95_8_12_m.map(|x| x * 1e6)),
            d.monte_carlo_paper_estimator
                .as_ref()
                .map(|m| m.upper95_8_12_m.map(|x| x * 1e6)),
            d.monte_carlo_paper_estimator
                .as_ref()
                .map(|m| m.instrument_upper95_8_12_m.map(|x| x * 1e6)),
            d.bandwidth_hz,
            d.tilt.rms_deg,
            d.tilt.max_deg,
            d.tilt_sim.as_ref().map(|t| (t.rms_deg, t.max_deg))
        );
    }
    let c = checked_in_json(&s);
    eprintln!(
        "checked-in {} with the bias figures ({DESIGN_TEMPERATURE_CHANGE_K} K, units {BIAS_UNITS:?}): tilt max {} / RMS {} deg ({}) against {TILT_MAX_DEG} / {TILT_RMS_DEG}; bias term RMS {} deg (unlearnt differential {}); meets all: {}",
        c["id"],
        c["tilt_max_deg"],
        c["tilt_rms_deg"],
        c["tilt_from"],
        c["screen_with_bias"]["bias_rms"],
        c["screen_with_bias"]["differential_unlearnt"],
        c["meets"]["all"]
    );
    eprintln!("wrote {}", dir.display());
    let file = recommended_file()?;
    let mine = s.recommended.map(|i| spec(&s.designs[i]));
    if !mine.as_ref().is_some_and(|m| m.agrees(&file)) {
        return Err(format!(
            "the study recommends {:?}, {RECOMMENDED_FILE} holds {file:?}: update the file (and the verification snapshots) or find why they differ",
            mine
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use tremor_imu::design::{paper_design, recommended_lazily};

    fn small() -> Constraints {
        Constraints {
            handle_diameters_m: vec![20e-3, 45e-3],
            back_radius_fractions: vec![1.0],
            front_radius_fractions: vec![0.0, 1.0],
            axial_baselines_m: vec![60e-3, 120e-3],
            front_setbacks_m: vec![0.0],
            tip_overhangs_m: vec![50e-3],
            sample_rates_hz: vec![1000.0],
            ..Constraints::default()
        }
    }

    #[test]
    fn sweep_is_deterministic_and_the_json_has_the_schema() {
        let c = small();
        let a = study(
            &c,
            &McSettings {
                runs: 8,
                duration_s: 12.0,
                discard_s: 5.0,
            },
            2,
        );
        let b = study(
            &c,
            &McSettings {
                runs: 8,
                duration_s: 12.0,
                discard_s: 5.0,
            },
            2,
        );
        let (ja, jb) = (study_json(&a), study_json(&b));
        assert_eq!(ja["designs"], jb["designs"]);
        assert_eq!(ja["paper"], jb["paper"]);
        assert!(!a.pareto.is_empty());
        check_schema(&ja, a.candidates.len());
        // Every Pareto design is undominated in the full set.
        for &i in &a.pareto {
            let di = &a.designs[i];
            assert!(!a.designs.iter().any(|o| o.worst_8_12_m() < di.worst_8_12_m()
                && o.handle_diameter_m <= di.handle_diameter_m
                && o.handle_length_m <= di.handle_length_m
                && o.cost_rank() <= di.cost_rank()));
        }
    }

    /// Every field of the schema of `designs.json`, on the paper's design and every design of `designs`:
    /// `id`, `sensor`, `noise_density_ug_per_rthz`, `sample_rate_hz`, `positions_m` (three
    /// positions), `tip_m`, `band_rms_um` with `analytic`, `monte_carlo` and
    /// `monte_carlo_upper95` (each x, y, z), `meets`; the top level names `recommended`, a
    /// design of `designs` (or null when none qualifies).
    fn check_schema(j: &Value, confirmed: usize) {
        let designs = j["designs"].as_array().expect("designs is an array");
        assert_eq!(designs.len(), confirmed);
        for d in std::iter::once(&j["paper"]).chain(designs) {
            assert!(d["id"].is_string() && d["sensor"].is_string(), "{}", d["id"]);
            assert!(d["noise_density_ug_per_rthz"].as_f64().is_some_and(|x| x > 0.0));
            assert!(d["sample_rate_hz"].as_f64().is_some_and(|x| x > 0.0));
            let pos = d["positions_m"].as_array().expect("positions_m");
            assert_eq!(pos.len(), 3);
            for p in pos.iter().chain(std::iter::once(&d["tip_m"])) {
                let p = p.as_array().expect("a position");
                assert!(p.len() == 3 && p.iter().all(|x| x.is_f64()), "{p:?}");
            }
            for k in ["analytic", "monte_carlo", "monte_carlo_upper95"] {
                for a in ["x", "y", "z"] {
                    assert!(
                        d["band_rms_um"][k][a].as_f64().is_some_and(|x| x > 0.0),
                        "{}: {k}.{a}",
                        d["id"]
                    );
                }
            }
            for k in ["R-RES-E2E", "R-BW", "R-DRIFT-REST", "all"] {
                assert!(d["meets"][k].is_boolean(), "{}: meets.{k}", d["id"]);
            }
            assert!(d["tilt_deg"]["simulated_max"].is_f64() && d["tilt_deg"]["analytic_rms"].is_f64());
        }
        let rec = j.get("recommended").expect("top-level recommended");
        if let Some(id) = rec.as_str() {
            assert!(
                designs.iter().any(|d| d["id"] == id),
                "recommended {id} is not a design"
            );
        } else {
            assert!(rec.is_null());
        }
    }

    /// The checked-in recommended design is the study's: the full sweep, its Monte Carlo
    /// candidates confirmed group by group until the recommendation is found (the same rule and
    /// seeds as `cargo xtask design`, which checks the same against the file).
    #[test]
    fn the_checked_in_recommended_design_is_the_studys() {
        let file = recommended_file().unwrap();
        let d = recommended_lazily(&Constraints::default(), &McSettings::default(), 64).expect("a recommendation");
        assert!(spec(&d).agrees(&file), "study {:?}, file {file:?}", spec(&d));
        let m = d.meets();
        assert!(m.all(), "{m:?}");
        // The file's design, rebuilt by the core library, is the study's design point.
        let p = file.point().unwrap();
        assert_eq!((p.part.id, p.sample_rate_hz), (d.part.id, d.sample_rate_hz));
        assert!((p.geometry.p_d_inv() - d.geometry.p_d_inv()).norm() < 1e-6 * d.geometry.p_d_inv().norm());
    }

    #[test]
    fn fmu_start_values_name_the_tremor_imu_variables() {
        let xml = std::fs::read_to_string(root().join("modelDescription/fmi2/TremorImu.xml")).unwrap();
        let d = paper_design();
        let m = fmu_start_values(&d);
        assert!(m.len() > 20);
        for name in m.keys() {
            assert!(
                xml.contains(&format!("name=\"{name}\"")),
                "{name} is not a TremorImu variable"
            );
        }
        // The paper's design is the FMU's default: the paper's noise density and T = 1 ms.
        assert_eq!(m["sample_period"], json!(1e-3));
        let n = m["sensor.noise_density"].as_f64().unwrap();
        assert!((n / tremor_imu::sensor::ADXL202E_NOISE_DENSITY_MPS2_PER_RTHZ - 1.0).abs() < 1e-12);
    }
}
