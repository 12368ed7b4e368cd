//! What the confirmation runs of a design give: its Monte Carlo figures and its tilt runs
//! (computed by [`super::monte_carlo`], held by [`super::candidate::Design`]).

/// Monte Carlo figures of one design: 8-12 Hz RMS per axis over independent runs.
#[derive(Clone, Debug, PartialEq)]
pub struct McResult {
    pub runs: usize,
    pub duration_s: f64,
    pub discard_s: f64,
    /// sqrt of the mean band power of the world-frame tremor output, m.
    pub rms_8_12_m: [f64; 3],
    /// sqrt of the upper 95 % bound (t interval) of the mean band power, m.
    pub upper95_8_12_m: [f64; 3],
    /// The same of the output turned into the estimated instrument frame, `q_WB^-1 p` (for
    /// the paper's open-loop estimator, whose attitude drift mixes the world axes, the per-axis
    /// figure of the linearised model), m.
    pub instrument_rms_8_12_m: [f64; 3],
    pub instrument_upper95_8_12_m: [f64; 3],
}

/// Tilt runs at rest through the drift-bounded estimator: one run of [`TILT_RUN_S`](super::TILT_RUN_S) per
/// orientation of [`TILT_ORIENTATIONS`](super::TILT_ORIENTATIONS) and unit, started from the true state, tilt error (angle between
/// estimated and true Z_W in {B}, as R-DRIFT-REST) after [`TILT_SETTLE_S`](super::TILT_SETTLE_S).
#[derive(Clone, Debug, PartialEq)]
pub struct TiltSim {
    /// Per orientation: (max, RMS), deg.
    pub per_orientation_deg: Vec<(f64, f64)>,
    /// Worst over the orientations, deg.
    pub max_deg: f64,
    pub rms_deg: f64,
    /// The units of the part run ([`BIAS_UNITS`](super::BIAS_UNITS)), calibrated at turn-on.
    pub units: Vec<u64>,
    /// Per orientation, per unit: (max, RMS), deg (`per_orientation_deg` is their worst).
    pub per_unit_deg: Vec<Vec<(f64, f64)>>,
    /// The warm-up since the calibration, K.
    pub temperature_change_k: f64,
}
