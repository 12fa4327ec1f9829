//! The cold marker of rare branches.

/// Marks the branch it is called in as rare (an error, a table-search miss):
/// the compiler lays such branches out of the hot path, which keeps the
/// code a step runs through short and contiguous. It does nothing.
#[cold]
#[inline(never)]
pub(crate) fn rare() {}

/// Counters of the performance shortcuts, in the crate's own tests only: how
/// often each was taken and missed on this thread, so that a test sees a
/// shortcut stop engaging (which changes no value, only the cost).
#[cfg(test)]
pub(crate) mod shortcuts {
    use std::cell::Cell;

    thread_local! {
        /// [`crate::atmosphere::Atmosphere::near`]: (series taken, direct form).
        pub static NEAR: Cell<(u64, u64)> = const { Cell::new((0, 0)) };
        /// The spline's interval hint: (hit, search).
        pub static HINT: Cell<(u64, u64)> = const { Cell::new((0, 0)) };
        /// The Runge-Kutta step's start from the previous step's end
        /// conditions: (reused, evaluated).
        pub static REUSE: Cell<(u64, u64)> = const { Cell::new((0, 0)) };
    }

    /// Counts one use of a shortcut.
    pub fn count(which: &'static std::thread::LocalKey<Cell<(u64, u64)>>, taken: bool) {
        which.with(|c| {
            let (t, m) = c.get();
            c.set(if taken { (t + 1, m) } else { (t, m + 1) });
        });
    }

    /// Reads and clears a counter.
    pub fn take(which: &'static std::thread::LocalKey<Cell<(u64, u64)>>) -> (u64, u64) {
        which.with(|c| c.replace((0, 0)))
    }
}
