//! The C types of the FMI 3.0 headers (`fmi3PlatformTypes.h`,
//! `fmi3FunctionTypes.h`), written by hand. What comes *from* the importer as
//! a C `bool` or enum (`fmi3Boolean` arguments and arrays, `fmi3DependencyKind`,
//! `fmi3IntervalQualifier`) is read as a plain integer, so that a value other
//! than the declared ones is a value to refuse, not undefined behaviour.
#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_void};

/// `fmi3Instance`: the instance pointer.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the importer's pointer handed back to its callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: a snapshot pointer.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`.
pub type fmi3ValueReference = u32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3Int64` (enumerations are read and written as it).
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean` as the FMU writes it (`bool`: 0 or 1).
pub type fmi3Boolean = bool;
/// `fmi3Boolean` as the importer passes it: one byte, any value not 0 is true.
pub type fmi3BooleanIn = u8;
/// `fmi3Char`.
pub type fmi3Char = c_char;
/// `fmi3String`.
pub type fmi3String = *const fmi3Char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Binary`.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock` (`bool`).
pub type fmi3Clock = bool;

/// `fmi3Status`, returned to the importer.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi3Status {
    /// All well.
    fmi3OK = 0,
    /// Done, with something to say.
    fmi3Warning = 1,
    /// This step could not be completed; the unit is as before the call.
    fmi3Discard = 2,
    /// The call failed.
    fmi3Error = 3,
    /// The instance is beyond use.
    fmi3Fatal = 4,
}

/// `fmi3LogMessageCallback`: no instance name and no format string in 3.0.
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

/// `fmi3IntermediateUpdateCallback`.
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3BooleanIn,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;

/// `fmi3ClockUpdateCallback` (Scheduled Execution only; never called here).
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;

/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback` (Scheduled
/// Execution only; never called here).
pub type fmi3PreemptionCallback = Option<unsafe extern "C" fn()>;

/// `fmi3DependencyKind` as received.
pub type fmi3DependencyKind = i32;
/// `fmi3IntervalQualifier` as received.
pub type fmi3IntervalQualifier = i32;

/// What fmi3GetVersion returns.
pub const VERSION: &std::ffi::CStr = c"3.0";

impl From<fmi_unit::Status> for fmi3Status {
    fn from(s: fmi_unit::Status) -> Self {
        use fmi_unit::Status::*;
        match s {
            Ok => fmi3Status::fmi3OK,
            Warning => fmi3Status::fmi3Warning,
            Discard => fmi3Status::fmi3Discard,
            Error => fmi3Status::fmi3Error,
            Fatal => fmi3Status::fmi3Fatal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::size_of;

    /// The widths the headers give (fmi3PlatformTypes.h): the ABI depends on
    /// them.
    #[test]
    fn widths_are_the_headers() {
        assert_eq!(size_of::<fmi3ValueReference>(), 4);
        assert_eq!(size_of::<fmi3Float64>(), 8);
        assert_eq!(size_of::<fmi3Int32>(), 4);
        assert_eq!(size_of::<fmi3Int64>(), 8);
        assert_eq!(size_of::<fmi3Boolean>(), 1);
        assert_eq!(size_of::<fmi3BooleanIn>(), 1);
        assert_eq!(size_of::<fmi3Byte>(), 1);
        assert_eq!(size_of::<fmi3Status>(), 4);
        assert_eq!(size_of::<fmi3LogMessageCallback>(), size_of::<usize>());
        assert_eq!(
            size_of::<fmi3IntermediateUpdateCallback>(),
            size_of::<usize>()
        );
        let header = include_str!("../../../third_party/fmi3-headers/fmi3PlatformTypes.h");
        for (c, ty) in [
            ("uint32_t fmi3ValueReference", "u32"),
            ("double fmi3Float64", "f64"),
            ("int32_t fmi3Int32", "i32"),
            ("int64_t fmi3Int64", "i64"),
            ("bool fmi3Boolean", "bool"),
            ("uint8_t fmi3Byte", "u8"),
        ] {
            let squeezed: String = header.split_whitespace().collect::<Vec<_>>().join(" ");
            assert!(squeezed.contains(c), "{c} ({ty}) not in the header");
        }
        let status = include_str!("../../../third_party/fmi3-headers/fmi3FunctionTypes.h");
        for s in [
            "fmi3OK",
            "fmi3Warning",
            "fmi3Discard",
            "fmi3Error",
            "fmi3Fatal",
        ] {
            assert!(status.contains(s), "{s}");
        }
    }
}
