//! R-CANCEL, R-CANCEL-SAFE and R-CANCEL-REPLAY: the cancellation chain ([`chain`]), evaluated natively ([`native`]) and through
//! the FMUs ([`fmu`]).

pub mod bound;
pub mod chain;
pub mod ensemble;
pub mod fmu;
pub mod native;
pub mod replay;
pub mod safe;

pub(crate) use native::cancel;
