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

/// A state machine of one FMI version: its states, each one bit, and the
/// table of the functions that take an instance with the states each is
/// allowed in. Written with [`machine_states!`](crate::machine_states).
pub trait Machine: Copy + Eq + std::fmt::Debug + 'static {
    /// Every state, in the order of their bits.
    const ALL: &'static [Self];
    /// The state after instantiation and reset.
    const INSTANTIATED: Self;
    /// The state after a failure of the model (`fmiXError`).
    const ERROR: Self;
    /// The state after a panic: only the version's FreeInstance is allowed.
    const FATAL: Self;
    /// The functions that take an instance, each with its mask of states.
    const TABLE: &'static [(&'static str, u16)];

    /// The state's bit.
    fn bit(self) -> u16;

    /// The standard's name of the state.
    fn name(self) -> &'static str;

    /// As a byte (the bit's index), for snapshots.
    fn to_u8(self) -> u8 {
        self.bit().trailing_zeros() as u8
    }

    /// From [`Machine::to_u8`].
    fn from_u8(b: u8) -> Option<Self> {
        Self::ALL.get(b as usize).copied()
    }

    /// Whether `function` may be called in `state`.
    fn allowed(function: &str, state: Self) -> bool {
        allowed_in(Self::TABLE, function, state.bit())
    }

    /// The states `function` may be called in, by name (for messages).
    fn allowed_states(function: &str) -> Vec<&'static str> {
        Self::ALL
            .iter()
            .filter(|s| Self::allowed(function, **s))
            .map(|s| s.name())
            .collect()
    }
}

/// Declares a version's machine state: the enum (one bit a state, in the
/// order given), its [`Machine`] implementation with the table `$table`, and
/// `mask` and `mask_of` for constant code (a function name not in the table
/// fails to compile, with `$version` in the message).
///
/// ```ignore
/// fmi_unit::machine_states! {
///     /// A state of the machine.
///     pub enum MachineState: ALLOWED, "FMI 2.0" {
///         /// After instantiation.
///         Instantiated = "instantiated",
///         ...
///     }
///     instantiated: Instantiated, error: Error, fatal: Fatal
/// }
/// ```
#[macro_export]
macro_rules! machine_states {
    (
        $(#[$meta:meta])*
        pub enum $name:ident: $table:ident, $version:literal {
            $($(#[$vmeta:meta])* $variant:ident = $text:literal,)*
        }
        instantiated: $inst:ident, error: $error:ident, fatal: $fatal:ident
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        #[repr(u16)]
        pub enum $name {
            $($(#[$vmeta])* $variant,)*
        }

        impl $name {
            /// Every state, for tests that walk the machine.
            pub const ALL: [$name; [$($name::$variant),*].len()] = [$($name::$variant),*];

            /// The state's bit.
            pub const fn bit(self) -> u16 {
                1 << (self as u16)
            }

            /// The standard's name of the state.
            pub fn name(self) -> &'static str {
                match self {
                    $($name::$variant => $text,)*
                }
            }

            /// As a byte (the bit's index), for snapshots.
            pub fn to_u8(self) -> u8 {
                <$name as $crate::machine::Machine>::to_u8(self)
            }

            /// From [`Self::to_u8`].
            pub fn from_u8(b: u8) -> Option<Self> {
                <$name as $crate::machine::Machine>::from_u8(b)
            }
        }

        impl $crate::machine::Machine for $name {
            const ALL: &'static [Self] = &$name::ALL;
            const INSTANTIATED: Self = $name::$inst;
            const ERROR: Self = $name::$error;
            const FATAL: Self = $name::$fatal;
            const TABLE: &'static [(&'static str, u16)] = $table;

            fn bit(self) -> u16 {
                $name::bit(self)
            }

            fn name(self) -> &'static str {
                $name::name(self)
            }
        }

        /// The mask of a set of states.
        const fn mask(states: &[$name]) -> u16 {
            let mut m = 0;
            let mut i = 0;
            while i < states.len() {
                m |= states[i].bit();
                i += 1;
            }
            m
        }

        /// The mask of `function` in the table, for use in constants (a name
        /// not in the table fails to compile).
        pub const fn mask_of(function: &str) -> u16 {
            match $crate::machine::mask_in($table, function) {
                Some(m) => m,
                None => panic!(concat!("not an ", $version, " function with an instance")),
            }
        }

        /// Whether `function` may be called in `state`.
        pub fn allowed(function: &str, state: $name) -> bool {
            <$name as $crate::machine::Machine>::allowed(function, state)
        }

        /// The states `function` may be called in, by name (for messages).
        pub fn allowed_states(function: &str) -> Vec<&'static str> {
            <$name as $crate::machine::Machine>::allowed_states(function)
        }
    };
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
