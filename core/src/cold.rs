//! The cold marker of rare branches.

/// Marks the branch it is called in as rare (an error, a table-search miss):
/// the compiler lays such branches out of the hot path, which keeps the
/// code a step runs through short and contiguous. It does nothing.
#[cold]
#[inline(never)]
pub(crate) fn rare() {}
