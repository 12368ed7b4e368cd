//! Verification of TremorIMU against the paper (Ang, Khosla, Riviere): the requirements
//! register, the evaluation engine (paper and closed forms as printed, as-built covariance,
//! Monte Carlo natively and through the FMUs) and the report (JSON, Markdown, HTML).

// Numeric code indexes axes by number; plot series are plain tuples.
#![allow(clippy::needless_range_loop, clippy::type_complexity, clippy::too_many_arguments)]

pub mod browser;
pub mod cancel;
pub mod compare;
pub mod config;
pub mod context;
pub mod credibility;
pub mod evaluate;
pub mod fmi_crate;
pub mod fmu;
pub mod fmu_cancel;
pub mod fmu_drift;
pub mod fmu_jobs;
pub mod identification;
pub mod recommended;
pub mod reference;
pub mod register;
pub mod render;
pub mod report;
pub mod scenario;
pub mod signal;
pub mod stats;
pub mod summary;
pub mod svg;
pub mod verdict;

pub use config::RunConfig;
pub use evaluate::{Progress, evaluate};
pub use register::Register;
pub use report::{Plots, Report, Verdict};
