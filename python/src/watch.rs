//! Long calls that a user can watch and stop: the work runs on a worker
//! thread (and its pool) with the interpreter released, while the calling
//! thread wakes every [`POLL`] to check for a signal (Ctrl-C raises
//! `KeyboardInterrupt` there, and only there: CPython runs signal handlers
//! in the main thread) and to report progress, with the interpreter held.
//! A signal sets the work's stop flag; the call returns once the workers
//! have seen it (between two cases), so nothing is left running.

use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// How often the calling thread wakes.
pub const POLL: Duration = Duration::from_millis(50);

/// What the work sees: whether to stop, and where to count what it did.
pub struct Watch {
    stop: AtomicBool,
    done: AtomicUsize,
}

impl Watch {
    /// Whether the caller asked to stop.
    pub fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// One more unit of work done.
    pub fn tick(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
    }
}

/// Runs `work` on a worker thread while this one watches: `progress(done,
/// total)`, if given, at each wake-up and once at the end. A signal's
/// exception (or the progress function's) is returned once `work` has
/// returned, its result dropped.
pub fn watched<T: Send>(
    py: Python<'_>,
    total: usize,
    progress: Option<Py<PyAny>>,
    work: impl FnOnce(&Watch) -> T + Send,
) -> PyResult<T> {
    let watch = Watch {
        stop: AtomicBool::new(false),
        done: AtomicUsize::new(0),
    };
    let mut raised: Option<PyErr> = None;
    let report = |raised: &mut Option<PyErr>, watch: &Watch| {
        Python::attach(|py| {
            let checked = py.check_signals().and_then(|()| match &progress {
                Some(f) => f
                    .call1(py, (watch.done.load(Ordering::Relaxed), total))
                    .map(drop),
                None => Ok(()),
            });
            if let Err(e) = checked {
                watch.stop.store(true, Ordering::Relaxed);
                raised.get_or_insert(e);
            }
        });
    };
    let result = py.detach(|| {
        std::thread::scope(|scope| {
            let (finished, wait) = mpsc::channel();
            let watch = &watch;
            let worker = scope.spawn(move || {
                let result = work(watch);
                // The receiver may be gone only if this thread panicked.
                finished.send(()).ok();
                result
            });
            while let Err(mpsc::RecvTimeoutError::Timeout) = wait.recv_timeout(POLL) {
                if raised.is_none() {
                    report(&mut raised, watch);
                }
            }
            worker.join()
        })
    });
    let result = match result {
        Ok(r) => r,
        Err(panic) => std::panic::resume_unwind(panic),
    };
    if raised.is_none() {
        report(&mut raised, &watch);
    }
    match raised {
        Some(e) => Err(e),
        None => Ok(result),
    }
}
