//! One declaration per variable: a unit's own variables are written once, in
//! a [`declare!`](crate::declare) list, each entry its value reference, its
//! [`Variable`] (name, causality, variability, type, unit, start,
//! description) and how it is read, written and, for a Real output,
//! differentiated. The value-reference constants, the unit's variable table
//! and the get, set and derivative dispatch all come from that list.
//!
//! ```
//! use fmi_unit::description::{Causality, Kind, Variability, Variable};
//!
//! #[derive(Default)]
//! struct Lamp {
//!     power: f64,
//! }
//!
//! const fn real(name: &'static str, causality: Causality, variability: Variability) -> Variable {
//!     Variable {
//!         name,
//!         vr: 0,
//!         description: "",
//!         causality,
//!         variability,
//!         kind: Kind::Real { start: None, unit: Some("W"), display_unit: None, min: None, max: None },
//!     }
//! }
//!
//! fmi_unit::declare! {
//!     Lamp;
//!     /// The power drawn.
//!     POWER = 1 => Declared::real(real("power", Causality::Input, Variability::Continuous), |l| l.power)
//!         .set_real(|l, v| l.power = v);
//!     /// Twice that, as an output.
//!     TWICE = 2 => Declared::real(real("twice", Causality::Output, Variability::Continuous), |l| 2.0 * l.power);
//! }
//!
//! let mut lamp = Lamp::default();
//! assert!(DECLARED.set_real(&mut lamp, vr::POWER, 3.0));
//! assert_eq!(DECLARED.get_real(&lamp, vr::TWICE), Some(6.0));
//! assert!(!DECLARED.set_real(&mut lamp, vr::TWICE, 1.0)); // an output
//! assert_eq!(VARIABLES[1].name, "twice");
//! assert_eq!(VARIABLES[1].vr, 2);
//! ```

use crate::description::Variable;

/// A Real output's first and second time derivatives, if available now.
pub type Rates<M> = fn(&M) -> Option<[f64; 2]>;

/// How a variable is read and written.
pub enum Access<M: 'static> {
    /// A Real: its value, how it is set (`None`: it cannot be), and its
    /// first and second time derivatives (`None`: none are given; the
    /// getter's `None`: not now, before initialization).
    Real {
        /// The value.
        get: fn(&M) -> f64,
        /// Sets it.
        set: Option<fn(&mut M, f64)>,
        /// `[first, second]` time derivative.
        rates: Option<Rates<M>>,
    },
    /// An Integer or an Enumeration (the layer has checked the items).
    Integer {
        /// The value.
        get: fn(&M) -> i32,
        /// Sets it.
        set: Option<fn(&mut M, i32)>,
    },
    /// A String.
    String {
        /// The value.
        get: fn(&M) -> &str,
        /// Sets it.
        set: Option<fn(&mut M, &str)>,
    },
    /// A Boolean (read only: the units have Boolean outputs, no Boolean
    /// inputs or parameters).
    Boolean {
        /// The value.
        get: fn(&M) -> bool,
    },
}

/// One variable as declared: its description and its access.
pub struct Declared<M: 'static> {
    /// The variable (its `vr` set by [`declare!`](crate::declare)).
    pub variable: Variable,
    /// How it is read and written.
    pub access: Access<M>,
}

impl<M> Declared<M> {
    /// A Real read by `get`.
    pub const fn real(variable: Variable, get: fn(&M) -> f64) -> Self {
        Declared {
            variable,
            access: Access::Real {
                get,
                set: None,
                rates: None,
            },
        }
    }

    /// An Integer or Enumeration read by `get`.
    pub const fn integer(variable: Variable, get: fn(&M) -> i32) -> Self {
        Declared {
            variable,
            access: Access::Integer { get, set: None },
        }
    }

    /// A String read by `get`.
    pub const fn string(variable: Variable, get: fn(&M) -> &str) -> Self {
        Declared {
            variable,
            access: Access::String { get, set: None },
        }
    }

    /// A Boolean read by `get`.
    pub const fn boolean(variable: Variable, get: fn(&M) -> bool) -> Self {
        Declared {
            variable,
            access: Access::Boolean { get },
        }
    }

    /// A Real set by `set`.
    pub const fn set_real(self, set: fn(&mut M, f64)) -> Self {
        match self.access {
            Access::Real { get, rates, .. } => Declared {
                access: Access::Real {
                    get,
                    set: Some(set),
                    rates,
                },
                ..self
            },
            _ => panic!("set_real on a variable that is not a Real"),
        }
    }

    /// An Integer or Enumeration set by `set`.
    pub const fn set_integer(self, set: fn(&mut M, i32)) -> Self {
        match self.access {
            Access::Integer { get, .. } => Declared {
                access: Access::Integer {
                    get,
                    set: Some(set),
                },
                ..self
            },
            _ => panic!("set_integer on a variable that is not an Integer"),
        }
    }

    /// A String set by `set`.
    pub const fn set_string(self, set: fn(&mut M, &str)) -> Self {
        match self.access {
            Access::String { get, .. } => Declared {
                access: Access::String {
                    get,
                    set: Some(set),
                },
                ..self
            },
            _ => panic!("set_string on a variable that is not a String"),
        }
    }

    /// A Real output whose first and second time derivatives `rates` gives.
    pub const fn rates(self, rates: Rates<M>) -> Self {
        match self.access {
            Access::Real { get, set, .. } => Declared {
                access: Access::Real {
                    get,
                    set,
                    rates: Some(rates),
                },
                ..self
            },
            _ => panic!("rates on a variable that is not a Real"),
        }
    }

    /// The same with the value reference `vr` ([`declare!`](crate::declare)
    /// calls it).
    pub const fn at(mut self, vr: u32) -> Self {
        self.variable.vr = vr;
        self
    }
}

/// The largest value reference a [`Table`] indexes, plus one.
pub const MAX_VR: usize = 1024;

/// A unit's declared variables, indexed by value reference at compile time.
pub struct Table<M: 'static, const N: usize> {
    items: [Declared<M>; N],
    /// Value reference → position in `items` (`u16::MAX`: none).
    index: [u16; MAX_VR],
}

impl<M, const N: usize> Table<M, N> {
    /// The table of `items`; refuses (at compile time) a value reference
    /// given twice or not below [`MAX_VR`].
    pub const fn new(items: [Declared<M>; N]) -> Self {
        let mut index = [u16::MAX; MAX_VR];
        let mut i = 0;
        while i < N {
            let vr = items[i].variable.vr as usize;
            assert!(vr < MAX_VR, "a value reference is below MAX_VR");
            assert!(
                index[vr] == u16::MAX,
                "each value reference is declared once"
            );
            index[vr] = i as u16;
            i += 1;
        }
        Table { items, index }
    }

    /// The variables, in the order declared.
    pub const fn variables(&self) -> [Variable; N] {
        let mut out = [self.items[0].variable; N];
        let mut i = 0;
        while i < N {
            out[i] = self.items[i].variable;
            i += 1;
        }
        out
    }

    /// The declaration of `vr`, if it is one of the table's.
    #[inline]
    pub fn find(&self, vr: u32) -> Option<&Declared<M>> {
        let i = *self.index.get(vr as usize)?;
        self.items.get(i as usize)
    }

    /// The Real `vr` of `m`.
    #[inline]
    pub fn get_real(&self, m: &M, vr: u32) -> Option<f64> {
        match self.find(vr)?.access {
            Access::Real { get, .. } => Some(get(m)),
            _ => None,
        }
    }

    /// The Integer or Enumeration `vr` of `m`.
    pub fn get_integer(&self, m: &M, vr: u32) -> Option<i32> {
        match self.find(vr)?.access {
            Access::Integer { get, .. } => Some(get(m)),
            _ => None,
        }
    }

    /// The Boolean `vr` of `m`.
    pub fn get_boolean(&self, m: &M, vr: u32) -> Option<bool> {
        match self.find(vr)?.access {
            Access::Boolean { get } => Some(get(m)),
            _ => None,
        }
    }

    /// The String `vr` of `m`.
    pub fn get_string<'a>(&self, m: &'a M, vr: u32) -> Option<&'a str> {
        match self.find(vr)?.access {
            Access::String { get, .. } => Some(get(m)),
            _ => None,
        }
    }

    /// Sets the Real `vr` of `m`; false if it is not a settable Real of the
    /// table.
    pub fn set_real(&self, m: &mut M, vr: u32, v: f64) -> bool {
        match self.find(vr).map(|d| &d.access) {
            Some(Access::Real { set: Some(set), .. }) => {
                set(m, v);
                true
            }
            _ => false,
        }
    }

    /// Sets the Integer or Enumeration `vr` of `m`; false if it is not a
    /// settable Integer of the table.
    pub fn set_integer(&self, m: &mut M, vr: u32, v: i32) -> bool {
        match self.find(vr).map(|d| &d.access) {
            Some(Access::Integer { set: Some(set), .. }) => {
                set(m, v);
                true
            }
            _ => false,
        }
    }

    /// Sets the String `vr` of `m`; false if it is not a settable String of
    /// the table.
    pub fn set_string(&self, m: &mut M, vr: u32, v: &str) -> bool {
        match self.find(vr).map(|d| &d.access) {
            Some(Access::String { set: Some(set), .. }) => {
                set(m, v);
                true
            }
            _ => false,
        }
    }

    /// The `order`-th (1 or 2) time derivative of the Real `vr` of `m`, if
    /// it declares them and they are available now.
    pub fn derivative(&self, m: &M, vr: u32, order: i32) -> Option<f64> {
        match self.find(vr)?.access {
            Access::Real {
                rates: Some(rates), ..
            } => {
                let r = rates(m)?;
                r.get(usize::try_from(order).ok()?.checked_sub(1)?).copied()
            }
            _ => None,
        }
    }
}

/// Declares a unit's own variables once: `declare! { Model; CONST = vr =>
/// declaration; … }` (optionally `declare! { Model, reexport path; … }` to
/// re-export more value-reference constants from `vr`). It writes
///
/// * `pub mod vr` with a `pub const CONST: u32 = vr` for each entry;
/// * `pub const TABLE` and `pub static DECLARED`, the
///   [`Table`](crate::access::Table) of the entries, for the get, set and
///   derivative dispatch;
/// * `pub const VARIABLES`, their [`Variable`]s in the order declared.
///
/// Each declaration is an expression of type
/// [`Declared<Model>`](crate::access::Declared), which the entry can name
/// `Declared` (its value reference is set from the entry's).
#[macro_export]
macro_rules! declare {
    ($model:ty $(, reexport $reexport:path)?; $($(#[$doc:meta])* $name:ident = $vr:literal => $decl:expr;)+) => {
        /// Value references of the unit's variables.
        pub mod vr {
            #![allow(missing_docs)]
            $(pub use $reexport::*;)?
            $($(#[$doc])* pub const $name: u32 = $vr;)+
        }
        /// The unit's own variables, each declared once.
        pub const TABLE: $crate::access::Table<$model, { [$($vr),+].len() }> =
            $crate::access::Table::new([$({
                // `Declared` in the entry is the unit's.
                #[allow(dead_code)]
                type Declared = $crate::access::Declared<$model>;
                ($decl).at($vr)
            }),+]);
        /// [`TABLE`], in one place in memory, for the dispatch.
        pub static DECLARED: $crate::access::Table<$model, { [$($vr),+].len() }> = TABLE;
        /// The unit's own variables' descriptions, in the order declared.
        pub const VARIABLES: [$crate::description::Variable; { [$($vr),+].len() }] = TABLE.variables();
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::{Causality, Kind, Variability};

    #[derive(Default)]
    pub struct M {
        x: f64,
        n: i32,
        s: String,
        on: bool,
    }

    const fn var(name: &'static str, causality: Causality, kind: Kind) -> Variable {
        Variable {
            name,
            vr: 0,
            description: "",
            causality,
            variability: Variability::Continuous,
            kind,
        }
    }

    const REAL: Kind = Kind::Real {
        start: None,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
    };

    crate::declare! {
        M;
        X = 3 => Declared::real(var("x", Causality::Input, REAL), |m| m.x)
            .set_real(|m, v| m.x = v);
        TWICE = 7 => Declared::real(var("twice", Causality::Output, REAL), |m| 2.0 * m.x)
            .rates(|m| m.on.then_some([1.5, -2.5]));
        N = 1000 => Declared::integer(var("n", Causality::Parameter, Kind::Integer { start: None }), |m| m.n)
            .set_integer(|m, v| m.n = v);
        COUNT = 5 => Declared::integer(var("count", Causality::Output, Kind::Integer { start: None }), |m| m.n + 1);
        S = 9 => Declared::string(var("s", Causality::Parameter, Kind::String { start: None }), |m| &m.s)
            .set_string(|m, v| m.s = v.to_string());
        LABEL = 11 => Declared::string(var("label", Causality::Output, Kind::String { start: None }), |_| "fixed");
    }

    /// Each access reaches its own variable only; a variable of another
    /// type, one without a setter, or a value reference not declared (below
    /// and beyond the index) is refused with None or false, changing nothing.
    #[test]
    fn each_access_reaches_its_variable_only() {
        let mut m = M::default();
        assert!(DECLARED.set_real(&mut m, vr::X, 2.0));
        assert_eq!(DECLARED.get_real(&m, vr::X), Some(2.0));
        assert_eq!(DECLARED.get_real(&m, vr::TWICE), Some(4.0));
        assert!(!DECLARED.set_real(&mut m, vr::TWICE, 9.0));
        assert!(!DECLARED.set_real(&mut m, vr::N, 9.0));
        assert!(!DECLARED.set_real(&mut m, 4, 9.0));
        assert_eq!(m.x, 2.0);
        assert!(DECLARED.set_integer(&mut m, vr::N, 41));
        assert_eq!(DECLARED.get_integer(&m, vr::N), Some(41));
        assert_eq!(DECLARED.get_integer(&m, vr::COUNT), Some(42));
        assert!(!DECLARED.set_integer(&mut m, vr::COUNT, 1));
        assert!(!DECLARED.set_integer(&mut m, vr::X, 1));
        assert_eq!(m.n, 41);
        assert!(DECLARED.set_string(&mut m, vr::S, "abc"));
        assert_eq!(DECLARED.get_string(&m, vr::S), Some("abc"));
        assert_eq!(DECLARED.get_string(&m, vr::LABEL), Some("fixed"));
        assert!(!DECLARED.set_string(&mut m, vr::LABEL, "x"));
        assert!(!DECLARED.set_string(&mut m, vr::X, "x"));
        assert_eq!(m.s, "abc");
        for other in [0, 4, 999, MAX_VR as u32, u32::MAX] {
            assert!(DECLARED.find(other).is_none(), "{other}");
            assert_eq!(DECLARED.get_real(&m, other), None);
            assert_eq!(DECLARED.get_integer(&m, other), None);
            assert_eq!(DECLARED.get_string(&m, other), None);
        }
        assert_eq!(DECLARED.get_real(&m, vr::N), None);
        assert_eq!(DECLARED.get_integer(&m, vr::S), None);
        assert_eq!(DECLARED.get_string(&m, vr::X), None);
    }

    /// The derivatives: orders 1 and 2 of a Real that declares them, when
    /// its getter has them; nothing for order 0 or 3, for a Real without
    /// them, for another type.
    #[test]
    fn derivatives_are_declared_per_variable() {
        let mut m = M::default();
        assert_eq!(DECLARED.derivative(&m, vr::TWICE, 1), None, "not yet");
        m.on = true;
        assert_eq!(DECLARED.derivative(&m, vr::TWICE, 1), Some(1.5));
        assert_eq!(DECLARED.derivative(&m, vr::TWICE, 2), Some(-2.5));
        for order in [0, 3, -1, i32::MAX] {
            assert_eq!(DECLARED.derivative(&m, vr::TWICE, order), None, "{order}");
        }
        assert_eq!(DECLARED.derivative(&m, vr::X, 1), None);
        assert_eq!(DECLARED.derivative(&m, vr::N, 1), None);
        assert_eq!(DECLARED.derivative(&m, 4, 1), None);
    }

    /// The variables keep the declared order and get their value
    /// references; the constants are the entries'.
    #[test]
    fn the_table_is_the_declarations() {
        let names: Vec<_> = VARIABLES.iter().map(|v| (v.name, v.vr)).collect();
        assert_eq!(
            names,
            [
                ("x", 3),
                ("twice", 7),
                ("n", 1000),
                ("count", 5),
                ("s", 9),
                ("label", 11)
            ]
        );
        assert_eq!((vr::X, vr::N, vr::LABEL), (3, 1000, 11));
        assert_eq!(DECLARED.find(vr::S).map(|d| d.variable.name), Some("s"));
    }

    #[test]
    #[should_panic(expected = "not a Real")]
    fn a_real_setter_on_an_integer_is_refused() {
        let _ = Declared::<M>::integer(
            var("n", Causality::Parameter, Kind::Integer { start: None }),
            |m| m.n,
        )
        .set_real(|m, v| m.x = v);
    }

    #[test]
    #[should_panic(expected = "not an Integer")]
    fn an_integer_setter_on_a_real_is_refused() {
        let _ = Declared::<M>::real(var("x", Causality::Input, REAL), |m| m.x)
            .set_integer(|m, v| m.n = v);
    }

    #[test]
    #[should_panic(expected = "not a String")]
    fn a_string_setter_on_a_real_is_refused() {
        let _ =
            Declared::<M>::real(var("x", Causality::Input, REAL), |m| m.x).set_string(|_, _| {});
    }

    #[test]
    #[should_panic(expected = "rates on a variable that is not a Real")]
    fn rates_on_a_string_are_refused() {
        let _ = Declared::<M>::string(
            var("s", Causality::Parameter, Kind::String { start: None }),
            |m| &m.s,
        )
        .rates(|_| None);
    }

    #[test]
    #[should_panic(expected = "declared once")]
    fn a_value_reference_declared_twice_is_refused() {
        let a = Declared::<M>::real(var("a", Causality::Input, REAL), |m| m.x).at(4);
        let b = Declared::<M>::real(var("b", Causality::Input, REAL), |m| m.x).at(4);
        let _ = Table::new([a, b]);
    }

    #[test]
    #[should_panic(expected = "below MAX_VR")]
    fn a_value_reference_beyond_the_index_is_refused() {
        let _ = Table::new([
            Declared::<M>::real(var("a", Causality::Input, REAL), |m| m.x).at(MAX_VR as u32),
        ]);
    }
}
