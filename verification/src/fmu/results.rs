//! Runs through the FMUs: `fmu_jobs` builds the jobs (inputs, parameters, seeds), runs them
//! in-process with the `fmi` crate (`fmi_crate`) and, in the verify run, also with FMPy
//! (`verification/python/tremor_fmu.py`, the venv's python); the figures are computed here
//! from the FMU outputs with the same code as the native ones.

use serde::{Deserialize, Serialize};

/// Figures obtained through the FMUs, ready for the report.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FmuResults {
    /// How the FMUs were run (for the report's `fmu` configuration).
    pub engine: String,
    pub rest: Option<FmuRest>,
    /// One sweep per FMI version of TremorImu.
    pub sweeps: Vec<FmuSweep>,
    /// One tremor-tracking run per FMI version of TremorImu.
    pub tremor: Vec<FmuTremor>,
    pub checks: Vec<FmuCheck>,
    pub figures: Vec<FmuFigure>,
    /// The drift-bounded estimator through the TremorImu FMUs (`fmu_drift`).
    #[serde(default)]
    pub drift: FmuDrift,
    /// The bias cases through the TremorImuEstimator FMUs (R-BIAS-REST, R-BIAS-MOTION).
    #[serde(default)]
    pub bias: FmuBias,
    /// R-CANCEL's ensemble members through the TremorImuEstimator and Manipulator FMUs.
    #[serde(default)]
    pub cancel_ensemble: Vec<FmuEnsembleMember>,
}

/// One member of R-CANCEL's stochastic ensemble through one FMI version's TremorImuEstimator
/// and Manipulator, scored from the FMUs' outputs over the second half of the run.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuEnsembleMember {
    /// "fmi2" or "fmi3".
    pub fmi: String,
    /// The sensor preset's key (`requirements::cancel::chain::Sensor::key`).
    pub sensor: String,
    /// Index into the ensemble (`requirements::cancel::ensemble::ensemble`).
    pub member: usize,
    /// Attenuation of the tip's 6-16 Hz motion, dB.
    pub attenuation_db: f64,
    /// The causal bound of the run at the FMU chain's horizon, dB.
    pub bound_db: f64,
    /// Mean supervisor gain.
    pub mean_gain: f64,
    /// Whether FMPy ran the member too (its check is `chk.fmu.<fmi>.cancel.*.fmpy_agrees`).
    pub fmpy: bool,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuRest {
    pub samples: usize,
    pub band_rms_um: [f64; 3],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuSweep {
    /// "fmi2" or "fmi3".
    pub fmi: String,
    pub fmu: String,
    pub freqs_hz: Vec<f64>,
    /// Complex response (re, im) of tremor-band tip X_W against the true tip X_W.
    pub response: Vec<(f64, f64)>,
    pub timing_note: String,
}

/// R-TREMOR through the TremorImu FMU (noise on), X_W, over the analysis window.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuTremor {
    /// "fmi2" or "fmi3".
    pub fmi: String,
    pub samples: usize,
    /// RMS error against the true tip tremor at the time of the inputs the output was computed
    /// from ((k - 1) T for output k), um.
    pub err_vs_true_rms_um: f64,
    /// RMS error against the band-passed true tip displacement, same alignment (the sensing
    /// error), um.
    pub err_vs_bandpassed_rms_um: f64,
    /// As `err_vs_bandpassed_rms_um` but against the truth at the output time k T (includes the
    /// one-sample co-simulation delay), um.
    pub err_vs_bandpassed_at_output_time_rms_um: f64,
    /// Peak-to-peak of the FMU's tremor-band tip X_W, um.
    pub estimate_p2p_um: f64,
    /// Peak-to-peak of the true tip tremor over the same (aligned) window, um.
    pub true_p2p_um: f64,
    /// Plot window: time of the inputs (s) and the FMU's tremor-band tip X_W (um).
    pub plot: (Vec<f64>, Vec<f64>),
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuCheck {
    pub id: String,
    pub requirement: String,
    pub description: String,
    pub passed: bool,
    pub detail: String,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuFigure {
    pub id: String,
    pub requirement: String,
    pub quantity: String,
    pub value: f64,
    pub unit: String,
    pub ci95: Option<[f64; 2]>,
}

/// The drift-bounded estimator through the TremorImu FMUs, default parameters.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FmuDrift {
    /// R-DRIFT-REST, per orientation and FMI version.
    pub rest: Vec<FmuTilt>,
    /// R-TREMOR-DB, per FMI version.
    pub tremor: Vec<FmuTremorDb>,
    /// R-RES-E2E-DB, per FMI version.
    pub e2e: Vec<FmuBandRest>,
    /// R-VIBRATION, per FMI version.
    #[serde(default)]
    pub vibration: Vec<FmuVibration>,
}

/// R-VIBRATION through the TremorImuEstimator FMU: the drift-bounded (default) and the paper
/// variant fed the same noise-free readings under vibration, on the FMU's sample schedule.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FmuVibration {
    pub fmi: String,
    pub samples: usize,
    /// RMS of drift-bounded minus paper variant, {B} tremor output, per axis, um.
    pub db_minus_paper_um: [f64; 3],
    /// Largest tilt error of the drift-bounded run after the discarded start, deg.
    pub tilt_max_deg: f64,
}

/// Tilt error at rest through the FMU, after the 10 s settling.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FmuTilt {
    pub fmi: String,
    /// Index into the orientations of R-DRIFT-REST.
    pub orientation: usize,
    pub samples: usize,
    pub max_deg: f64,
    pub rms_deg: f64,
}

/// R-TREMOR-DB through the FMU, per frame ({W}, {B}) and axis; output k against the truth at
/// (k - 1) T.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FmuTremorDb {
    pub fmi: String,
    pub samples: usize,
    /// Noise-free RMS error against the band-passed truth, um.
    pub noise_free_err_um: [[f64; 3]; 2],
    /// RMS error with noise, um.
    pub err_um: [[f64; 3]; 2],
    /// RMS of the output at rest with noise, um.
    pub rest_um: [[f64; 3]; 2],
    /// Estimated over true peak-to-peak along X, per frame.
    pub ptp_ratio: [f64; 2],
}

/// R-RES-E2E-DB through the FMU: 8-12 Hz power of each run at rest, m^2, per axis.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FmuBandRest {
    pub fmi: String,
    pub samples: usize,
    pub band_ms_m2: Vec<[f64; 3]>,
}

/// The bias cases through the FMUs.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FmuBias {
    pub runs: Vec<FmuBiasRun>,
}

/// One biased case through one FMU.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuBiasRun {
    /// "fmi2" or "fmi3".
    pub fmi: String,
    /// Index into `requirements::bias::native::SENSORS`.
    pub sensor: usize,
    pub moving: bool,
    pub samples: usize,
    pub metrics: BiasMetrics,
}

/// The figures of one run of R-BIAS-REST / R-BIAS-MOTION (`requirements::bias::native`).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct BiasMetrics {
    pub tilt_max_deg: f64,
    pub tilt_rms_deg: f64,
    pub rate_rms_radps: [f64; 3],
    /// 8-12 Hz RMS of the {B} tremor output, m.
    pub band_rms_m: [f64; 3],
    /// RMS of the {B} tremor output less the band-passed truth in the true {B}, m (in motion
    /// from `ERROR_DISCARD_S` after the start of the window).
    pub err_rms_m: [f64; 3],
    /// Fraction of the samples declared stationary (NaN where the flag was not recorded).
    pub stationary: f64,
    /// The learnt angular-acceleration bias at the last sample, rad/s^2.
    pub alpha_bias_radps2: [f64; 3],
}
