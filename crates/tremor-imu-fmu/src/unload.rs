//! Process-wide memory given back when the shared library is unloaded.
//!
//! Statics outlive every instance by design: the string interner ([`crate::variables`])
//! and the tremor module's design memos (the Wiener predictor's filters and the supervisor's
//! noise integral, `tremor_imu::tremor::release_memos`). An importer that
//! unloads the FMU's library (`dlclose`, as FMPy does after `freeInstance`) unmaps those statics
//! and would lose what they point to; [`release`] frees it first. It runs from the ELF
//! `.fini_array` (System V gABI, "Initialization and Termination Functions"), which the dynamic
//! linker calls when the library's last reference is closed, and at process exit. No FMI call
//! can reach the library at that point.

/// Free the interner and the design memos. No panic leaves it.
pub extern "C" fn release() {
    let _ = std::panic::catch_unwind(|| {
        tremor_imu::tremor::release_memos();
        // SAFETY: called only from `.fini_array`, when no instance and no FMI call is left.
        unsafe { crate::variables::release_interned() };
    });
}

#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".fini_array")]
static RELEASE_AT_UNLOAD: extern "C" fn() = release;
