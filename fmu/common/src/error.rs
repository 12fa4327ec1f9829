//! Why a rocket unit refuses its parameters, its tables or a saved state.
//! Each message names the variable and, for a table, the file (and its row
//! and column, from the core's [`TableError`]); the FMI layers log it as it
//! is.

use rocket_guidance::GuidanceError;
use rocket_guidance::error::InvalidParameter;
use rocket_guidance::tables::TableError;

/// A rocket unit's refusal.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RocketError {
    /// A parameter outside its range (its name, value and range).
    #[error(transparent)]
    Parameter(#[from] InvalidParameter),
    /// The model refused its parameters or tables, or the solver could not
    /// start.
    #[error(transparent)]
    Model(#[from] GuidanceError),
    /// The initial incidence (24)-(27) could not be found.
    #[error("initial incidence: {0}")]
    InitialIncidence(GuidanceError),
    /// A table parameter is empty where a file is needed.
    #[error("{name} is empty: give a table file path")]
    EmptyTable {
        /// The table parameter.
        name: &'static str,
    },
    /// A relative table path and no resources folder to resolve it in.
    #[error(
        "{name} = '{path}' is relative, but the importer gave no resource location to resolve it against"
    )]
    RelativeTable {
        /// The table parameter.
        name: &'static str,
        /// Its value.
        path: String,
    },
    /// A table file that does not load or breaks a rule.
    #[error("{name}: {source}")]
    Table {
        /// The table parameter.
        name: &'static str,
        /// What is wrong, with the file, row and column.
        source: TableError,
    },
    /// The `aero.*` arrays (FMI 3.0) do not make a valid table.
    #[error(transparent)]
    Arrays(TableError),
    /// An `aero.*` array value was not set after `aero.n` changed.
    #[error(
        "{array}[{index}] is not set: after aero.n = {n} each aero.* array needs all its values"
    )]
    ArrayValueUnset {
        /// The array.
        array: &'static str,
        /// The first value not set.
        index: usize,
        /// The arrays' length.
        n: u64,
    },
    /// A saved state's model bytes do not decode.
    #[error("the model state does not decode: {0}")]
    Decode(#[from] postcard::Error),
    /// A saved state's model bytes go on after the state.
    #[error("the model state has {0} unexpected bytes at its end")]
    TrailingBytes(usize),
    /// A saved table of the wrong width.
    #[error("a row of {0} has the wrong width")]
    SavedRowWidth(String),
    /// A saved table the table rules refuse.
    #[error("the saved {kind} table is invalid: {source}")]
    SavedTable {
        /// aerodynamic, mass or path.
        kind: &'static str,
        /// What is wrong.
        source: TableError,
    },
    /// A saved state whose parameters are invalid.
    #[error("the saved parameters are invalid: {0}")]
    SavedParameters(Box<RocketError>),
    /// A saved solver state that cannot be continued.
    #[error(transparent)]
    SavedState(GuidanceError),
}
