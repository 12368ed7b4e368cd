//! Run configurations: the full verify run and the smaller test configuration.

use serde::{Deserialize, Serialize};

/// How big each evaluation is. Seeds are fixed per configuration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunConfig {
    /// "full" (`cargo xtask verify`) or "test" (`cargo test -p verification`).
    pub name: String,
    /// Monte Carlo trials per design for the per-sample figures.
    pub mc_trials: u64,
    /// Trials of the scaled-geometry Monte Carlo (eq. 26 law).
    pub mc_trials_scaled: u64,
    /// Independent runs at rest for the end-to-end noise.
    pub e2e_runs: usize,
    /// Length of each run at rest, s.
    pub e2e_duration_s: f64,
    /// Filter transient discarded at the start of each run, s.
    pub e2e_discard_s: f64,
    /// Welch segment, samples.
    pub welch_segment: usize,
    /// Bandwidth sweep: frequencies per decade from 1 to 100 Hz (10 Hz is on every grid).
    pub sweep_per_decade: usize,
    /// Transient before the gain/phase window, s.
    pub sweep_transient_s: f64,
    /// Minimum gain/phase window, s (and at least 4 periods).
    pub sweep_min_window_s: f64,
    /// Tremor tracking run, s (analysed after `e2e_discard_s`).
    pub tremor_duration_s: f64,
    /// Runs at rest and in motion of R-DRIFT-REST / R-DRIFT-MOTION, s.
    pub drift_duration_s: f64,
    /// The soak of R-SOAK at rest, s (8 hours in the full run).
    pub soak_duration_s: f64,
    /// First and last window of the soak compared in the tremor band, s.
    pub soak_window_s: f64,
    /// Seeds of R-CANCEL's stochastic ensemble (x 9 families of Q and centre frequency).
    pub cancel_ensemble_seeds: u64,
    /// Length of each ensemble run, s (scored over its second half).
    pub cancel_ensemble_duration_s: f64,
    /// The families of R-CANCEL's ensemble (indices into
    /// `requirements::cancel::ensemble::FAMILIES`) whose first seed runs through the FMUs, per
    /// sensor preset.
    pub cancel_ensemble_fmu_families: Vec<usize>,
    /// Samples of the FMU run at rest (FMU per-sample and end-to-end figures).
    pub fmu_rest_samples: usize,
    /// Whether the FMU part is run (needs the built FMUs of fmu/dist; runs them in-process with
    /// the `fmi` crate).
    pub run_fmu: bool,
    /// Whether the FMU jobs are also run through FMPy and compared with the fmi-crate runs
    /// (needs the venv's python).
    pub run_fmpy: bool,
}

impl RunConfig {
    /// The full report of `cargo xtask verify`.
    pub fn full() -> Self {
        RunConfig {
            name: "full".into(),
            mc_trials: 1_000_000,
            mc_trials_scaled: 250_000,
            e2e_runs: 32,
            e2e_duration_s: 65.0,
            e2e_discard_s: 5.0,
            welch_segment: 4096,
            sweep_per_decade: 12,
            sweep_transient_s: 3.0,
            sweep_min_window_s: 1.0,
            tremor_duration_s: 30.0,
            drift_duration_s: 600.0,
            soak_duration_s: 28_800.0,
            soak_window_s: 600.0,
            cancel_ensemble_seeds: 32,
            cancel_ensemble_duration_s: 30.0,
            cancel_ensemble_fmu_families: (0..9).collect(),
            fmu_rest_samples: 65_000,
            run_fmu: true,
            run_fmpy: true,
        }
    }

    /// The smaller configuration of `cargo test` (and of the committed snapshots).
    pub fn test() -> Self {
        RunConfig {
            name: "test".into(),
            mc_trials: 20_000,
            mc_trials_scaled: 10_000,
            e2e_runs: 4,
            e2e_duration_s: 25.0,
            e2e_discard_s: 5.0,
            welch_segment: 4096,
            sweep_per_decade: 4,
            sweep_transient_s: 3.0,
            sweep_min_window_s: 1.0,
            tremor_duration_s: 15.0,
            drift_duration_s: 60.0,
            soak_duration_s: 600.0,
            soak_window_s: 120.0,
            cancel_ensemble_seeds: 1,
            cancel_ensemble_duration_s: 20.0,
            cancel_ensemble_fmu_families: vec![4],
            fmu_rest_samples: 25_000,
            run_fmu: true,
            run_fmpy: false,
        }
    }

    /// Sweep frequencies 1-100 Hz, `10^(k / per_decade)`, Hz.
    pub fn sweep_frequencies_hz(&self) -> Vec<f64> {
        let n = self.sweep_per_decade;
        (0..=2 * n).map(|k| 10f64.powf(k as f64 / n as f64)).collect()
    }
}
