//! The unit contract's errors, typed: a description that breaks a rule, an
//! experiment's times, an output-derivative request, a start-values line, a
//! serialized state. Each message says what is wrong with the numbers and
//! names; the FMI layers log them as they are, after the function's name.

/// A [`crate::ModelInfo`] that breaks one of the rules
/// [`crate::ModelInfo::check`] enforces (`unit`: its model identifier).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DescriptionError {
    /// Two variables of one name.
    #[error("{unit}: two variables are called {name}")]
    DuplicateName {
        /// The unit.
        unit: &'static str,
        /// The name.
        name: &'static str,
    },
    /// Two variables of one value reference.
    #[error("{unit}: {a} and {b} share the value reference {vr}")]
    SharedValueReference {
        /// The unit.
        unit: &'static str,
        /// The first variable.
        a: &'static str,
        /// The second.
        b: &'static str,
        /// Their value reference.
        vr: u32,
    },
    /// A parameter that is not fixed: the layers set parameters only before
    /// ExitInitializationMode, and FMI has no discrete or continuous one.
    #[error(
        "{unit}: the parameter {name} is not fixed (the layers set parameters only before ExitInitializationMode)"
    )]
    TunableParameter {
        /// The unit.
        unit: &'static str,
        /// The parameter.
        name: &'static str,
    },
    /// An intermediate-update value reference that is no input.
    #[error("{unit}: value reference {vr} is set in intermediate updates but is no input")]
    IntermediateNotInput {
        /// The unit.
        unit: &'static str,
        /// The value reference.
        vr: u32,
    },
    /// An array whose dimension is not declared.
    #[error("{unit}: {array} has no dimension {dimension}")]
    NoDimension {
        /// The unit.
        unit: &'static str,
        /// The array.
        array: &'static str,
        /// The dimension's value reference.
        dimension: u32,
    },
    /// A dimension that starts outside its bounds.
    #[error("{unit}: {name} starts outside [{min}, {max}]")]
    DimensionStart {
        /// The unit.
        unit: &'static str,
        /// The dimension.
        name: &'static str,
        /// Its lower bound.
        min: u64,
        /// Its upper bound.
        max: u64,
    },
    /// An array whose start has another length than its dimension's start.
    #[error("{unit}: {array} starts with {len} values, {dimension} = {start}")]
    ArrayStart {
        /// The unit.
        unit: &'static str,
        /// The array.
        array: &'static str,
        /// Its start's length.
        len: usize,
        /// The dimension.
        dimension: &'static str,
        /// The dimension's start.
        start: u64,
    },
    /// A variable or array of a unit not declared.
    #[error("{unit}: {variable} has the undeclared unit {si}")]
    UndeclaredUnit {
        /// The unit (FMU).
        unit: &'static str,
        /// The variable.
        variable: &'static str,
        /// The SI unit's name.
        si: &'static str,
    },
    /// A standard log category not declared.
    #[error("{unit}: the log category {category} is not declared")]
    MissingCategory {
        /// The unit.
        unit: &'static str,
        /// The category.
        category: &'static str,
    },
    /// A variable of value reference 0.
    #[error(
        "{unit}: {variable} has the value reference 0, kept for FMI 3.0's independent variable (time)"
    )]
    ValueReferenceZero {
        /// The unit.
        unit: &'static str,
        /// The variable.
        variable: &'static str,
    },
    /// An enumeration variable of a type not declared.
    #[error("{unit}: {variable} has the undeclared type {declared_type}")]
    UndeclaredType {
        /// The unit.
        unit: &'static str,
        /// The variable.
        variable: &'static str,
        /// The type.
        declared_type: &'static str,
    },
    /// An enumeration variable that starts at no item.
    #[error("{unit}: {variable} starts at {start}, not an item")]
    StartNotAnItem {
        /// The unit.
        unit: &'static str,
        /// The variable.
        variable: &'static str,
        /// Its start.
        start: i32,
    },
}

/// The experiment's times refused (both versions' start of initialization).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExperimentError {
    /// The start time is not finite.
    #[error("startTime = {0} is not finite")]
    Start(f64),
    /// The stop time is before the start (or NaN).
    #[error("stopTime = {stop} is before startTime = {start}")]
    Stop {
        /// startTime, s.
        start: f64,
        /// stopTime, s.
        stop: f64,
    },
}

/// An output-derivative request refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DerivativeError {
    /// The variable is no output.
    #[error("'{0}' is not an output")]
    NotAnOutput(&'static str),
    /// The order is outside 1 ..= maxOutputDerivativeOrder.
    #[error(
        "order = {order} for '{name}': this unit provides orders 1 to {max} (maxOutputDerivativeOrder)"
    )]
    Order {
        /// The variable.
        name: &'static str,
        /// The order asked.
        order: i32,
        /// The unit's maxOutputDerivativeOrder.
        max: u32,
    },
    /// The unit gives none for this output now.
    #[error(
        "no derivative of '{0}' is available (this unit gives derivatives of the outputs its documentation lists, once initialized)"
    )]
    Unavailable(&'static str),
}

/// A line of `startValues.txt` refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StartValueError {
    /// Not of the form `name = value`.
    #[error("expected 'name = value'")]
    Syntax,
    /// The name is no parameter of the unit.
    #[error("'{0}' is not a parameter")]
    NotAParameter(String),
    /// The value does not parse as the parameter's type.
    #[error("'{value}' is not a valid value of {name}")]
    Value {
        /// The parameter.
        name: &'static str,
        /// The text given.
        value: String,
    },
}

/// A serialized state refused, with the reason (see
/// [`crate::snapshot::deserialize`]).
#[derive(Debug, thiserror::Error)]
pub enum SnapshotError {
    /// Not this layer's magic bytes (`other`: whose they are, if known).
    #[error("not a serialized FMU state of this layer (bad magic bytes){other}")]
    Magic {
        /// " (it is a state of the FMI2 layer)" or empty.
        other: String,
    },
    /// Another format version.
    #[error("serialized with format version {found}; this unit reads version {reads}")]
    Version {
        /// The state's.
        found: u32,
        /// This build's (`snapshot::SNAPSHOT_VERSION`).
        reads: u32,
    },
    /// Fewer bytes than a field needs.
    #[error("truncated: {len} bytes where at least {needed} are needed")]
    Truncated {
        /// The bytes given.
        len: usize,
        /// The bytes needed.
        needed: usize,
    },
    /// Another length than the header says.
    #[error("{what}: {len} bytes where the header says {total}")]
    Length {
        /// "truncated" or "too long".
        what: &'static str,
        /// The bytes given.
        len: usize,
        /// The header's count.
        total: usize,
    },
    /// The CRC-32 does not match.
    #[error("corrupted: the CRC-32 checksum does not match")]
    Checksum,
    /// A name that is not UTF-8.
    #[error("a name is not UTF-8")]
    NotUtf8,
    /// Another unit's state.
    #[error("the state belongs to '{found}', not to '{expected}'")]
    OtherUnit {
        /// The state's unit.
        found: String,
        /// This one.
        expected: &'static str,
    },
    /// Another build's state.
    #[error("the state was written by a unit with GUID {found}; this one is {expected}")]
    OtherBuild {
        /// The state's GUID.
        found: String,
        /// This binary's.
        expected: &'static str,
    },
    /// Bytes after the state.
    #[error("{0} unexpected bytes after the state")]
    Trailing(usize),
    /// A machine state the layer does not have.
    #[error("unknown machine state {0}")]
    UnknownState(u8),
    /// The model refused its part.
    #[error(transparent)]
    Model(Box<dyn std::error::Error + Send + Sync>),
}

/// A get or set the layer refuses before the model sees it: what the value
/// reference names, whether it may be set in this state. `ty`, `is`,
/// `asked` are the version's type names (FMI 2.0 Real, 3.0 Float64, ...),
/// `until` its end-of-initialization call.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Refusal {
    /// No variable of that type (FMI 2.0 counts value references per type).
    #[error("value reference {vr} is not a {ty} variable of {unit}")]
    NotOfType {
        /// The value reference.
        vr: u32,
        /// The type asked.
        ty: &'static str,
        /// The unit.
        unit: &'static str,
    },
    /// No variable at all (FMI 3.0: one value reference across types).
    #[error("value reference {vr} is no variable of {unit}")]
    NoVariable {
        /// The value reference.
        vr: u32,
        /// The unit.
        unit: &'static str,
    },
    /// A variable of another type.
    #[error("value reference {vr} is '{name}', a {is}, not a {asked}")]
    WrongType {
        /// The value reference.
        vr: u32,
        /// The variable.
        name: &'static str,
        /// Its type.
        is: &'static str,
        /// The type asked.
        asked: &'static str,
    },
    /// An array read or written as a scalar.
    #[error("'{name}' is an array: read it with {getter}")]
    Array {
        /// The array.
        name: &'static str,
        /// The version's getter.
        getter: &'static str,
    },
    /// An output set.
    #[error("'{0}' is an output and cannot be set")]
    Output(&'static str),
    /// FMI 3.0's independent variable set.
    #[error("'time' is the independent variable and cannot be set")]
    Time,
    /// A fixed parameter set after initialization.
    #[error(
        "'{name}' is a fixed parameter: it can be set only before {until} (the instance is in state {state})"
    )]
    Fixed {
        /// The parameter.
        name: &'static str,
        /// The version's end-of-initialization call.
        until: &'static str,
        /// The state the instance is in.
        state: &'static str,
    },
    /// A variable set during an intermediate update that is not one of
    /// those the unit takes there.
    #[error("'{name}' cannot be set during an intermediate update (only {allowed:?} can)")]
    NotIntermediate {
        /// The variable.
        name: &'static str,
        /// The ones that can.
        allowed: Vec<&'static str>,
    },
    /// A non-structural variable set in (re)configuration mode.
    #[error("'{name}' is not a structural parameter: in state {state} only those can be set")]
    NotStructural {
        /// The variable.
        name: &'static str,
        /// The state.
        state: &'static str,
    },
    /// A C string argument that is not UTF-8.
    #[error("{0} is not UTF-8")]
    NotUtf8(String),
    /// An output-derivative request refused.
    #[error(transparent)]
    Derivative(#[from] DerivativeError),
    /// A start value of `startValues.txt` the set refused.
    #[error("{name} = {value} was refused")]
    StartValue {
        /// The parameter.
        name: &'static str,
        /// The value, as `Real(1.0)`, `String("x")`.
        value: String,
    },
}
