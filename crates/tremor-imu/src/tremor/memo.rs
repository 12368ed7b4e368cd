//! Per-process memos of construction-time designs: a design that costs milliseconds and
//! depends only on its parameters (the Wiener predictor's filters, the supervisor's noise
//! integral) is computed once per parameter set, because an FMU is instantiated, reset and
//! restored again and again with the same parameters, and an ensemble builds thousands of
//! cancellers alike. Only construction touches a memo, never a step. [`super::release_memos`]
//! frees them (a shared library about to be unloaded).

use std::sync::Mutex;

/// Distinct parameter sets each memo keeps, the oldest dropped first.
const ENTRIES: usize = 16;

/// A memo of values by key. The key is the `Debug` text of the inputs: it prints every `f64`
/// in its shortest round-trip form, so equal keys are equal inputs.
pub(crate) struct Memo<T: Clone>(Mutex<Vec<(String, T)>>);

impl<T: Clone> Memo<T> {
    pub(crate) const fn new() -> Self {
        Memo(Mutex::new(Vec::new()))
    }

    /// The value of `key`, made by `make` (outside the lock) when it is not kept.
    pub(crate) fn get(&self, key: String, make: impl FnOnce() -> T) -> T {
        let lock = || self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(v) = lock().iter().find(|(k, _)| *k == key).map(|(_, v)| v.clone()) {
            return v;
        }
        let v = make();
        let mut kept = lock();
        // Another thread may have made the same value meanwhile: keep one entry per key.
        if !kept.iter().any(|(k, _)| *k == key) {
            if kept.len() >= ENTRIES {
                kept.remove(0);
            }
            kept.push((key, v.clone()));
        }
        v
    }

    /// Drop every value and the memo's own buffer.
    pub(crate) fn clear(&self) {
        drop(std::mem::take(&mut *self.0.lock().unwrap_or_else(|e| e.into_inner())));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A kept value is returned without making it again; the oldest goes when the memo is full.
    #[test]
    fn memo_keeps_values_by_key() {
        let m: Memo<u32> = Memo::new();
        let mut made = 0;
        for k in [1, 2, 1, 1] {
            m.get(format!("{k}"), || {
                made += 1;
                k
            });
        }
        assert_eq!(made, 2);
        for k in 0..ENTRIES as u32 {
            m.get(format!("x{k}"), || k);
        }
        assert_eq!(m.get("1".into(), || 99), 99, "the oldest entry was dropped");
        m.clear();
        assert_eq!(m.get("x3".into(), || 7), 7);
    }
}
