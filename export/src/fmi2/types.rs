//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`,
//! `fmi2FunctionTypes.h`), written by hand. C enums that come *from* the
//! importer (`fmi2Type`, `fmi2StatusKind`) are plain `c_int`s, so that an
//! out-of-range value is a value to refuse, not undefined behaviour.
#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance pointer.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's pointer handed back to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a snapshot pointer.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (an int: 0 false, anything else true).
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2Status`, returned to the importer.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// All well.
    fmi2OK = 0,
    /// Done, with something to say.
    fmi2Warning = 1,
    /// This step could not be completed; the state is the last good point.
    fmi2Discard = 2,
    /// The call failed.
    fmi2Error = 3,
    /// The instance is beyond use.
    fmi2Fatal = 4,
    /// Asynchronous step still running (never returned here).
    fmi2Pending = 5,
}

/// `fmi2Type` as received: 0 model exchange, 1 co-simulation.
pub type fmi2Type = c_int;
/// `fmi2CoSimulation`.
pub const FMI2_COSIMULATION: fmi2Type = 1;

/// `fmi2StatusKind` as received.
pub type fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: variadic; we always call it with the format `"%s"`.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// The logger (may be NULL: then nothing is logged).
    pub logger: fmi2CallbackLogger,
    /// Memory allocation (not used: the unit allocates with Rust's allocator,
    /// as `canNotUseMemoryManagementFunctions="true"` declares).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Memory release (not used).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Asynchronous step callback (not used: steps are synchronous).
    pub stepFinished: fmi2StepFinished,
    /// Handed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2TypesPlatform`.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version`.
pub const VERSION: &std::ffi::CStr = c"2.0";

impl From<fmi_unit::Status> for fmi2Status {
    fn from(s: fmi_unit::Status) -> Self {
        use fmi_unit::Status::*;
        match s {
            Ok => fmi2Status::fmi2OK,
            Warning => fmi2Status::fmi2Warning,
            Discard => fmi2Status::fmi2Discard,
            Error => fmi2Status::fmi2Error,
            Fatal => fmi2Status::fmi2Fatal,
        }
    }
}
