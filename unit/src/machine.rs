//! The machinery both layers' state machines are written with: a machine
//! state is one bit of a `u16`, a function's allowed states are a mask, and
//! the table of (function, mask) pairs is data that constant code can read
//! (so a layer looks its masks up at compile time, and a misspelt function
//! name fails to compile).

/// Whether two strings are equal, in constant code.
pub const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The mask of `function` in `table`, or `None` if it is not there.
pub const fn mask_in(table: &[(&str, u16)], function: &str) -> Option<u16> {
    let mut i = 0;
    while i < table.len() {
        if same(table[i].0, function) {
            return Some(table[i].1);
        }
        i += 1;
    }
    None
}

/// Whether `function` of `table` may be called in the state of bit `state`.
pub fn allowed_in(table: &[(&str, u16)], function: &str, state: u16) -> bool {
    mask_in(table, function).is_some_and(|m| m & state != 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &[(&str, u16)] = &[("f", 0b01), ("g", 0b10), ("fg", 0b11)];

    #[test]
    fn masks_are_looked_up_by_the_whole_name() {
        assert_eq!(mask_in(TABLE, "f"), Some(1));
        assert_eq!(mask_in(TABLE, "fg"), Some(3));
        assert_eq!(mask_in(TABLE, "h"), None);
        assert_eq!(mask_in(TABLE, ""), None);
        assert!(allowed_in(TABLE, "g", 0b10));
        assert!(!allowed_in(TABLE, "g", 0b01));
        assert!(!allowed_in(TABLE, "h", 0b11));
        assert!(same("abc", "abc") && !same("abc", "abd") && !same("ab", "abc"));
    }
}
