//! Tremor estimation and cancellation: from the estimator's tremor-band tip displacement (the
//! band-passed output of [`crate::filter`]) to a displacement command for a tip manipulator,
//! minus the tremor predicted `lead` beyond the next sample (the delay of the actuator and of
//! the master that carries the command).
//!
//! One file per method, all behind [`Canceller`] ([`Method`] selects):
//! - [`wflc`]: the WFLC-FLC of Riviere, Rader and Thakor (1998), one tracked frequency;
//! - [`bmflc`]: the band-limited multiple Fourier linear combiner (BMFLC) of Veluvolu, Latt
//!   and Ang, a fixed frequency grid across the band adapted by LMS;
//! - [`kalman`]: the BMFLC-KF of Veluvolu and Ang (2011), the same grid with its weights
//!   estimated by a Kalman filter;
//! - [`wiener`]: an adaptive Wiener predictor, the causal FIR of the normal equations solved
//!   on running correlations of the input;
//! - [`supervisor`]: the fade-out that keeps a canceller from adding motion;
//! - [`bound`]: the causal linear bound (analysis code, allocates).
//!
//! Every step allocates nothing, every state is bounded for any input, and a non-finite or
//! implausibly large input component never reaches the command.

// Index loops run over the first `n` of fixed-size arrays (n a run-time size) in step with
// other arrays; the negated comparisons are deliberate: NaN must take the safe branch.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::fmt;

mod bank;
pub mod bmflc;
pub mod bound;
pub mod kalman;
mod memo;
pub mod supervisor;
pub mod wflc;
pub mod wiener;

pub use bank::{BandGrid, MAX_BINS};
pub use bmflc::{Bmflc, BmflcConfig, BmflcState};
pub use kalman::{BmflcKf, BmflcKfConfig, BmflcKfState};
pub use supervisor::{Supervisor, SupervisorConfig, SupervisorState};
pub use wflc::*;
pub use wiener::{Wiener, WienerConfig, WienerState};

/// Free every design memo of the tremor module ([`memo`]): the Wiener predictor's filters and
/// the supervisor's noise integral. For a shared library about to be unloaded (its statics go
/// with it, so what they hold would be lost memory); objects already built keep their designs,
/// later constructions design anew, with the same values.
pub fn release_memos() {
    wiener::DESIGNS.clear();
    supervisor::UNIT_NOISE.clear();
}

/// Why a tremor estimator could not be built.
#[derive(Clone, Debug, PartialEq)]
pub struct TremorError(pub String);

impl fmt::Display for TremorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "tremor estimator: {}", self.0)
    }
}

impl std::error::Error for TremorError {}

/// The shape of the input noise model, `|H(f)|^2 |Tr(f)|^4` normalised to 1 at 10 Hz: white
/// channel noise twice integrated by the trapezoidal rule `Tr(z) = (T/2)(1 + z^-1)/(1 - z^-1)`
/// and band-passed by `H` (the dominant term of [`crate::inband`] in the band).
pub fn noise_shape(band: &crate::filter::BandPass, t_s: f64, f_hz: f64) -> f64 {
    let s = |f: f64| band.response(f, t_s).norm_sqr() * (0.5 * t_s / (std::f64::consts::PI * f * t_s).tan()).powi(4);
    s(f_hz) / s(10.0)
}

/// The one-sided density at 10 Hz (m^2/Hz) of white acceleration noise of per-sample standard
/// deviation `sigma_mps2` twice integrated and band-passed: `2 sigma^2 T |H|^2 |Tr|^4` at 10 Hz.
pub fn double_integral_density(sigma_mps2: f64, t_s: f64, band: &crate::filter::BandPass) -> f64 {
    let tr = 0.5 * t_s / (std::f64::consts::PI * 10.0 * t_s).tan();
    2.0 * sigma_mps2 * sigma_mps2 * t_s * band.response(10.0, t_s).norm_sqr() * tr.powi(4)
}

/// A method's estimates after one sample, per axis, of the displacement before the band-pass.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Prediction {
    /// At the sample just taken.
    pub now: Vector3<f64>,
    /// At the next sample.
    pub next: Vector3<f64>,
    /// `lead` after the next sample.
    pub ahead: Vector3<f64>,
    pub frequency_hz: Vector3<f64>,
    pub amplitude_m: Vector3<f64>,
}

/// The canceller method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Method {
    /// [`WflcEngine`]: one tracked frequency per axis.
    Wflc,
    /// [`Bmflc`]: a fixed grid adapted by LMS.
    Bmflc,
    /// [`BmflcKf`]: the grid's weights by a Kalman filter.
    BmflcKf,
    /// [`Wiener`]: the adaptive causal Wiener FIR.
    Wiener,
}

impl Method {
    pub const ALL: [Method; 4] = [Method::Wflc, Method::Bmflc, Method::BmflcKf, Method::Wiener];

    /// The FMU's `cancel.method` code: 1 WFLC, 2 BMFLC, 3 BMFLC-KF, 4 Wiener.
    pub fn code(self) -> i64 {
        match self {
            Method::Wflc => 1,
            Method::Bmflc => 2,
            Method::BmflcKf => 3,
            Method::Wiener => 4,
        }
    }

    /// The method of a code of [`Self::code`].
    pub fn from_code(c: i64) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.code() == c)
    }

    /// A short name.
    pub fn name(self) -> &'static str {
        match self {
            Method::Wflc => "WFLC-FLC",
            Method::Bmflc => "BMFLC",
            Method::BmflcKf => "BMFLC-KF",
            Method::Wiener => "Wiener",
        }
    }
}

/// Parameters of a [`Canceller`]: the method, each method's parameters (only the selected
/// one is used), the lead and the supervisor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CancellerConfig {
    pub method: Method,
    /// The WFLC of each axis (its FLC takes the same gains); its sample period is the
    /// canceller's.
    pub tracker: WflcConfig,
    pub bmflc: BmflcConfig,
    pub kalman: BmflcKfConfig,
    pub wiener: WienerConfig,
    pub supervisor: SupervisorConfig,
    /// How far ahead of the next sample the command predicts the tremor, s: the delay of
    /// what follows the command (an actuator's group delay,
    /// [`crate::manipulator::ManipulatorConfig::group_delay_s`], plus a master's delay).
    pub lead_s: f64,
    /// One-sided density of the input's noise at 10 Hz per axis, m^2/Hz, of the shape
    /// [`noise_shape`] (the estimator's in-band floor, [`crate::inband::InbandModel::psd_m2_per_hz`]);
    /// 0 for noise-free readings. Used by the Wiener predictor and the supervisor.
    pub noise_density_m2_per_hz: [f64; 3],
}

impl CancellerConfig {
    /// The product default at `sample_period_s` with `lead_s`: the method and gains chosen on
    /// the stochastic tremor ensemble (see [`Self::with_method`] for the others).
    pub fn product_default(sample_period_s: f64, lead_s: f64) -> Self {
        Self::with_method(Method::Wiener, sample_period_s, lead_s)
    }

    /// Every method's tuned default at `sample_period_s`, `method` selected.
    pub fn with_method(method: Method, sample_period_s: f64, lead_s: f64) -> Self {
        CancellerConfig {
            method,
            // Envelope time constant 0.1 s: the best of {0.1, 0.2, 0.5} s on the ensemble.
            tracker: WflcConfig::with_time_constant(sample_period_s, 0.5e-6, 0.1),
            bmflc: BmflcConfig::tremor_default(),
            kalman: BmflcKfConfig::tremor_default(),
            wiener: WienerConfig::tremor_default(),
            supervisor: SupervisorConfig::tremor_default(),
            lead_s,
            noise_density_m2_per_hz: [0.0; 3],
        }
    }

    /// The WFLC-FLC with `tracker` (the canceller before the method choice), supervised.
    pub fn wflc(tracker: WflcConfig, lead_s: f64) -> Self {
        CancellerConfig {
            tracker,
            ..Self::with_method(Method::Wflc, tracker.sample_period_s, lead_s)
        }
    }

    /// The sample period, s.
    pub fn sample_period_s(&self) -> f64 {
        self.tracker.sample_period_s
    }
}

/// What a [`Canceller`] gives after a sample, per axis of the frame its input is in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CancellerOutput {
    /// Zero-phase tremor displacement at the next sample, m.
    pub tremor_m: Vector3<f64>,
    /// Zero-phase tremor displacement at the sample just taken (the time of the input), m.
    pub tremor_now_m: Vector3<f64>,
    /// Displacement command: minus the supervisor's gain times the tremor `lead_s` after the
    /// next sample, m.
    pub command_m: Vector3<f64>,
    /// Tremor frequency per axis, Hz.
    pub frequency_hz: Vector3<f64>,
    /// Tremor amplitude per axis (before the band-pass), m.
    pub amplitude_m: Vector3<f64>,
    /// The supervisor's gain per axis, in [0, 1].
    pub gain: Vector3<f64>,
    /// Whether the supervisor has each axis engaged (its prediction error below the signal).
    pub engaged: [bool; 3],
}

/// The method's state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum EngineState {
    Wflc(WflcEngineState),
    Bmflc(BmflcState),
    BmflcKf(BmflcKfState),
    Wiener(WienerState),
}

/// Plain-data state of a [`Canceller`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CancellerState {
    pub engine: EngineState,
    pub supervisor: SupervisorState,
}

#[derive(Clone, Debug, PartialEq)]
enum Engine {
    Wflc(Box<WflcEngine>),
    Bmflc(Box<Bmflc>),
    BmflcKf(Box<BmflcKf>),
    Wiener(Box<Wiener>),
}

/// Zero-phase tremor estimate and cancellation command from the estimator's tremor-band
/// displacement, three axes, by the method of [`CancellerConfig::method`], supervised.
///
/// An input component that is not finite or exceeds [`SupervisorConfig::max_input_m`] is a
/// bad sample: its axis adapts nothing (the method free-runs on its own prediction) and the
/// supervisor fades that axis out; bad data never reaches the command.
#[derive(Clone, Debug, PartialEq)]
pub struct Canceller {
    config: CancellerConfig,
    engine: Engine,
    supervisor: Supervisor,
}

impl Canceller {
    /// Build for a tremor band `band` (the estimator's band-pass).
    pub fn new(config: CancellerConfig, band: &crate::filter::BandPassConfig) -> Result<Self, TremorError> {
        let t_s = config.sample_period_s();
        config.tracker.validate()?;
        band.validate(t_s).map_err(TremorError)?;
        let noise = config.noise_density_m2_per_hz;
        if !noise.iter().all(|v| v.is_finite() && *v >= 0.0) {
            return Err(TremorError(format!(
                "noise densities must be finite and >= 0, got {noise:?} m^2/Hz"
            )));
        }
        if !(config.lead_s.is_finite() && config.lead_s >= 0.0) {
            return Err(TremorError(format!(
                "lead must be finite and >= 0, got {} s",
                config.lead_s
            )));
        }
        let bp = crate::filter::BandPass::new(band, t_s);
        let lead = config.lead_s;
        let engine = match config.method {
            Method::Wflc => Engine::Wflc(Box::new(WflcEngine::new(config.tracker, bp, lead)?)),
            Method::Bmflc => Engine::Bmflc(Box::new(Bmflc::new(&config.bmflc, t_s, &bp, lead)?)),
            Method::BmflcKf => Engine::BmflcKf(Box::new(BmflcKf::new(&config.kalman, t_s, &bp, lead)?)),
            Method::Wiener => Engine::Wiener(Box::new(Wiener::new(&config.wiener, t_s, &bp, lead, &noise)?)),
        };
        let supervisor = Supervisor::new(&config.supervisor, t_s, bp, lead, &noise)?;
        Ok(Canceller {
            config,
            engine,
            supervisor,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &CancellerConfig {
        &self.config
    }

    /// The supervisor.
    pub fn supervisor(&self) -> &Supervisor {
        &self.supervisor
    }

    /// The WFLC-FLC method, when it is the one selected.
    pub fn wflc(&self) -> Option<&WflcEngine> {
        match &self.engine {
            Engine::Wflc(e) => Some(e),
            _ => None,
        }
    }

    /// The state (plain data), for save and restore.
    pub fn state(&self) -> CancellerState {
        CancellerState {
            engine: match &self.engine {
                Engine::Wflc(e) => EngineState::Wflc(e.state()),
                Engine::Bmflc(e) => EngineState::Bmflc(e.state()),
                Engine::BmflcKf(e) => EngineState::BmflcKf(e.state()),
                Engine::Wiener(e) => EngineState::Wiener(e.state()),
            },
            supervisor: self.supervisor.state(),
        }
    }

    /// Restore a state taken with [`Self::state`] of a canceller with the same configuration;
    /// an error (nothing changed) when it is another method's or its sizes differ.
    pub fn set_state(&mut self, s: &CancellerState) -> Result<(), TremorError> {
        let mismatch = || TremorError("the state is not one of this canceller's method and sizes".into());
        let mut engine = self.engine.clone();
        match (&mut engine, &s.engine) {
            (Engine::Wflc(e), EngineState::Wflc(x)) => e.set_state(x),
            (Engine::Bmflc(e), EngineState::Bmflc(x)) => e.set_state(x).ok_or_else(mismatch)?,
            (Engine::BmflcKf(e), EngineState::BmflcKf(x)) => e.set_state(x).ok_or_else(mismatch)?,
            (Engine::Wiener(e), EngineState::Wiener(x)) => e.set_state(x).ok_or_else(mismatch)?,
            _ => return Err(mismatch()),
        }
        let mut sup = self.supervisor.clone();
        sup.set_state(&s.supervisor).ok_or_else(mismatch)?;
        self.engine = engine;
        self.supervisor = sup;
        Ok(())
    }

    /// One sample of the tremor-band displacement (m, any frame); the outputs are in the same
    /// frame.
    pub fn step(&mut self, band_displacement_m: &Vector3<f64>) -> CancellerOutput {
        let (y, valid) = self.supervisor.screen(band_displacement_m);
        let p = match &mut self.engine {
            Engine::Wflc(e) => {
                // The WFLC-FLC's own missing-sample handling: a NaN adapts nothing.
                let masked = Vector3::from_fn(|k, _| if valid[k] { y[k] } else { f64::NAN });
                e.step(&masked)
            }
            Engine::Bmflc(e) => e.step(&y, valid),
            Engine::BmflcKf(e) => e.step(&y, valid),
            Engine::Wiener(e) => e.step(&y, valid),
        };
        let (gain, engaged) = self.supervisor.update(&y, valid, &p.ahead);
        CancellerOutput {
            tremor_m: p.next,
            tremor_now_m: p.now,
            command_m: -p.ahead.component_mul(&gain),
            frequency_hz: p.frequency_hz,
            amplitude_m: p.amplitude_m,
            gain,
            engaged,
        }
    }
}

#[cfg(test)]
mod tests;
