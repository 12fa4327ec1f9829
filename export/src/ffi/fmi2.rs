//! The 34 FMI 2.0 Co-Simulation entry points, generic over the [`Model`]:
//! each turns its C arguments into what the shared code of [`crate::ffi`]
//! (the guard, the arrays, the snapshots) and the safe rules of
//! [`crate::fmi2::cosim`] and [`crate::fmi2::instance`] take.
//!
//! A unit exports them with [`export_fmi2!`](crate::export_fmi2), which
//! generates the 34 `extern "C"` symbols from the one list of their
//! prototypes, [`fmi2_functions!`](crate::fmi2_functions) (the importer in
//! `import/` builds its function table from the same list).
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::{entry, tri};
use crate::fmi2::Fmi2;
use crate::fmi2::description::BaseType;
use crate::fmi2::instance::{Instance, Logger, Model, Out, Values};
use crate::fmi2::state::mask_of;
use crate::fmi2::types::*;
use std::ffi::{CStr, CString, c_char};
use std::panic::catch_unwind;
use std::sync::OnceLock;

/// [`super::guard`] for FMI 2.0, with the function's mask from the state
/// table at compile time.
macro_rules! guarded {
    ($c:expr, $func:literal, |$inst:ident| $body:expr) => {
        super::guard::<Fmi2, M>($c, $func, const { mask_of($func) }, |$inst| $body)
    };
}

/// The unit's modelDescription.xml (or its documentation), as a C string that
/// lives for the rest of the process. The cache is one per binary, which holds
/// one unit (`export_fmi2!` can be used once per binary: the symbol names are
/// the standard's).
pub fn text<M: Model>(documentation: bool) -> *const c_char {
    static XML: OnceLock<CString> = OnceLock::new();
    static DOC: OnceLock<CString> = OnceLock::new();
    if documentation {
        super::text(&DOC, || M::info().documentation())
    } else {
        super::text(&XML, || {
            crate::fmi2::description::model_description(M::info())
        })
    }
}

/// The importer's logger, called with `message` as the one argument of the
/// format `"%s"` (so a '%' in it is printed, not interpreted).
fn logger<M: Model>(callbacks: fmi2CallbackFunctions, name: &str, on: bool) -> Logger {
    let name = CString::new(name.replace('\0', " ")).unwrap_or_default();
    let emit = move |status: fmi_unit::Status, category: &CStr, message: &CStr| {
        let Some(f) = callbacks.logger else {
            return;
        };
        // SAFETY: the logger is the importer's fmi2CallbackLogger, a C
        // variadic function, called with the format "%s" and one C string;
        // every string outlives the call.
        unsafe {
            f(
                callbacks.componentEnvironment,
                name.as_ptr(),
                fmi2Status::from(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    };
    Logger::new(Box::new(emit), on, M::info())
}

pub unsafe fn fmi2GetTypesPlatform<M: Model>() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

pub unsafe fn fmi2GetVersion<M: Model>() -> *const c_char {
    VERSION.as_ptr()
}

pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = entry!(mask_of, "fmi2SetDebugLogging");
    // SAFETY: the importer's arguments, checked inside.
    unsafe { super::set_debug_logging::<Fmi2, M>(c, f, logging_on != FMI2_FALSE, n, categories) }
}

pub unsafe fn fmi2Instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    const F: &str = "fmi2Instantiate";
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let r = catch_unwind(|| {
        // SAFETY: non-null, points to the importer's callback struct; copied.
        let callbacks = unsafe { *functions };
        let read = |p: fmi2String| -> Option<String> {
            // SAFETY: a non-null fmi2String is a NUL-terminated C string.
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        };
        let name = read(instance_name).unwrap_or_default();
        let checked = crate::fmi2::cosim::check_instantiation::<M>(
            instance_name.is_null(),
            fmu_type,
            read(guid).as_deref(),
            read(resource_location).as_deref(),
        );
        match checked {
            Ok((resources, warnings)) => {
                let on = logging_on != FMI2_FALSE;
                let inst = Instance::<M>::new(logger::<M>(callbacks, &name, on), resources);
                for w in warnings {
                    inst.warning(F, &w);
                }
                super::into_handle(inst)
            }
            Err(message) => {
                // Errors reach the importer whatever loggingOn says.
                Instance::<M>::new(logger::<M>(callbacks, &name, false), None).error(F, &message);
                std::ptr::null_mut()
            }
        }
    });
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    // SAFETY: the importer's instance, checked inside.
    unsafe { super::free_instance::<Fmi2, M>(c, |_| None) }
}

pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    guarded!(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            start_time,
            (stop_time_defined != FMI2_FALSE).then_some(stop_time),
        )
    })
}

super::instance_functions! {
    Fmi2, mask_of, fmi2Component, fmi2Status:
    fmi2EnterInitializationMode => enter_initialization;
    fmi2ExitInitializationMode => exit_initialization;
    fmi2Terminate => terminate;
    fmi2Reset => reset;
}

/// The typed getters: `fmi2GetReal(c, vr, n, value)` and the like, each
/// reading `n` values of its base type through [`Instance::get_numbers`].
macro_rules! get_numbers {
    ($($name:ident($ty:ty, $base:ident, $out:ident);)*) => {
        $(
            pub unsafe fn $name<M: Model>(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut $ty,
            ) -> fmi2Status {
                let f = entry!(mask_of, stringify!($name));
                // SAFETY: the importer's arguments, checked inside.
                unsafe {
                    super::getter::<Fmi2, M, $ty>(c, f, vr, n, value, n, |inst, f, vrs, out| {
                        inst.get_numbers(f, BaseType::$base, vrs, Out::$out(out))
                    })
                }
            }
        )*
    };
}

get_numbers! {
    fmi2GetReal(fmi2Real, Real, Real);
    fmi2GetInteger(fmi2Integer, Integer, Integer);
    fmi2GetBoolean(fmi2Boolean, Boolean, Boolean);
}

/// The typed setters, each setting `n` values of its base type through
/// [`Instance::set`].
macro_rules! set_numbers {
    ($($name:ident($ty:ty, $base:ident, $values:ident);)*) => {
        $(
            pub unsafe fn $name<M: Model>(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const $ty,
            ) -> fmi2Status {
                let f = entry!(mask_of, stringify!($name));
                // SAFETY: the importer's arguments, checked inside.
                unsafe {
                    super::setter::<Fmi2, M, $ty>(c, f, vr, n, value, n, |inst, f, vrs, values| {
                        inst.set(f, BaseType::$base, vrs, Values::$values(values))
                    })
                }
            }
        )*
    };
}

set_numbers! {
    fmi2SetReal(fmi2Real, Real, Real);
    fmi2SetInteger(fmi2Integer, Integer, Integer);
    fmi2SetBoolean(fmi2Boolean, Boolean, Boolean);
}

pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let f = entry!(mask_of, "fmi2GetString");
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        super::string_getter::<Fmi2, M>(c, f, vr, n, value, n, |inst, f, vrs| {
            inst.get_strings(f, vrs)
        })
    }
}

pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let f = entry!(mask_of, "fmi2SetString");
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        super::string_setter::<Fmi2, M>(c, f, vr, n, value, n, |inst, f, vrs, strs| {
            inst.set(f, BaseType::String, vrs, Values::String(strs))
        })
    }
}

super::state_functions! {
    Fmi2, mask_of, fmi2Component, fmi2FMUstate, fmi2Byte, fmi2Status:
    fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize, fmi2SerializeFMUstate, fmi2DeSerializeFMUstate
}

pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _unknowns: *const fmi2ValueReference,
    _n_unknowns: usize,
    _knowns: *const fmi2ValueReference,
    _n_knowns: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guarded!(c, "fmi2GetDirectionalDerivative", |inst| inst.not_provided(
        "fmi2GetDirectionalDerivative",
        "providesDirectionalDerivative=\"false\""
    ))
}

pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    guarded!(c, "fmi2SetRealInputDerivatives", |inst| {
        // SAFETY: the importer's arrays of n elements.
        let vrs = tri!(unsafe { super::slice(inst, F, "vr[]", vr, n) });
        // SAFETY: as above.
        let orders = tri!(unsafe { super::slice(inst, F, "order[]", order, n) });
        // SAFETY: as above.
        let values = tri!(unsafe { super::slice(inst, F, "value[]", value, n) });
        inst.set_input_derivatives(F, vrs, orders, values)
    })
}

pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = entry!(mask_of, "fmi2GetRealOutputDerivatives");
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        super::output_derivatives::<Fmi2, M>(c, f, vr, n, order, value, n, |inst, vrs, o, out| {
            inst.output_derivatives(f.0, vrs, o, out, |vr| inst.lookup(BaseType::Real, vr))
        })
    }
}

pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_prior: fmi2Boolean,
) -> fmi2Status {
    guarded!(c, "fmi2DoStep", |inst| inst.do_step(t, h))
}

pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    // Allowed only in stepInProgress, which a synchronous unit never enters:
    // the state machine refuses every call.
    guarded!(c, "fmi2CancelStep", |inst| inst
        .error("fmi2CancelStep", "no asynchronous step to cancel"))
}

pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    guarded!(c, "fmi2GetStatus", |inst| {
        if value.is_null() {
            return inst.error("fmi2GetStatus", "value is NULL");
        }
        inst.status(kind)
    })
}

pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    guarded!(c, "fmi2GetRealStatus", |inst| {
        if value.is_null() {
            return inst.error(F, "value is NULL");
        }
        let v = tri!(inst.real_status(kind));
        // SAFETY: value points to the importer's fmi2Real.
        unsafe { super::write(inst, F, "value", value, v) }
    })
}

pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded!(c, "fmi2GetIntegerStatus", |inst| {
        if value.is_null() {
            return inst.error("fmi2GetIntegerStatus", "value is NULL");
        }
        inst.integer_status(kind)
    })
}

pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    guarded!(c, "fmi2GetBooleanStatus", |inst| {
        if value.is_null() {
            return inst.error(F, "value is NULL");
        }
        let v = tri!(inst.boolean_status(kind));
        // SAFETY: value points to the importer's fmi2Boolean.
        unsafe {
            super::write(
                inst,
                F,
                "value",
                value,
                if v { FMI2_TRUE } else { FMI2_FALSE },
            )
        }
    })
}

pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded!(c, "fmi2GetStringStatus", |inst| {
        if value.is_null() {
            return inst.error("fmi2GetStringStatus", "value is NULL");
        }
        inst.string_status(kind)
    })
}

/// The one list of the 34 FMI 2.0 Co-Simulation functions, with their C
/// prototypes: `fmi2_functions!(callback, extra…)` expands to
/// `callback! { [extra…] name(arg: Type, …) -> Return; … }`. The exports
/// ([`export_fmi2!`](crate::export_fmi2)) and the importer's function table
/// (`fmi2-import`) are generated from it.
#[macro_export]
macro_rules! fmi2_functions {
    ($callback:path $(, $($extra:tt)*)?) => {
        $callback! {
            [$($($extra)*)?]
            fmi2GetTypesPlatform() -> *const ::std::ffi::c_char;
            fmi2GetVersion() -> *const ::std::ffi::c_char;
            fmi2SetDebugLogging(c: $crate::fmi2::types::fmi2Component, on: $crate::fmi2::types::fmi2Boolean, n: usize, categories: *const $crate::fmi2::types::fmi2String) -> $crate::fmi2::types::fmi2Status;
            fmi2Instantiate(name: $crate::fmi2::types::fmi2String, ty: $crate::fmi2::types::fmi2Type, guid: $crate::fmi2::types::fmi2String, resources: $crate::fmi2::types::fmi2String, callbacks: *const $crate::fmi2::types::fmi2CallbackFunctions, visible: $crate::fmi2::types::fmi2Boolean, logging_on: $crate::fmi2::types::fmi2Boolean) -> $crate::fmi2::types::fmi2Component;
            fmi2FreeInstance(c: $crate::fmi2::types::fmi2Component) -> ();
            fmi2SetupExperiment(c: $crate::fmi2::types::fmi2Component, tolerance_defined: $crate::fmi2::types::fmi2Boolean, tolerance: f64, start: f64, stop_defined: $crate::fmi2::types::fmi2Boolean, stop: f64) -> $crate::fmi2::types::fmi2Status;
            fmi2EnterInitializationMode(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status;
            fmi2ExitInitializationMode(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status;
            fmi2Terminate(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status;
            fmi2Reset(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status;
            fmi2GetReal(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *mut f64) -> $crate::fmi2::types::fmi2Status;
            fmi2GetInteger(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *mut i32) -> $crate::fmi2::types::fmi2Status;
            fmi2GetBoolean(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *mut i32) -> $crate::fmi2::types::fmi2Status;
            fmi2GetString(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *mut $crate::fmi2::types::fmi2String) -> $crate::fmi2::types::fmi2Status;
            fmi2SetReal(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *const f64) -> $crate::fmi2::types::fmi2Status;
            fmi2SetInteger(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *const i32) -> $crate::fmi2::types::fmi2Status;
            fmi2SetBoolean(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *const i32) -> $crate::fmi2::types::fmi2Status;
            fmi2SetString(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, value: *const $crate::fmi2::types::fmi2String) -> $crate::fmi2::types::fmi2Status;
            fmi2GetFMUstate(c: $crate::fmi2::types::fmi2Component, state: *mut $crate::fmi2::types::fmi2FMUstate) -> $crate::fmi2::types::fmi2Status;
            fmi2SetFMUstate(c: $crate::fmi2::types::fmi2Component, state: $crate::fmi2::types::fmi2FMUstate) -> $crate::fmi2::types::fmi2Status;
            fmi2FreeFMUstate(c: $crate::fmi2::types::fmi2Component, state: *mut $crate::fmi2::types::fmi2FMUstate) -> $crate::fmi2::types::fmi2Status;
            fmi2SerializedFMUstateSize(c: $crate::fmi2::types::fmi2Component, state: $crate::fmi2::types::fmi2FMUstate, size: *mut usize) -> $crate::fmi2::types::fmi2Status;
            fmi2SerializeFMUstate(c: $crate::fmi2::types::fmi2Component, state: $crate::fmi2::types::fmi2FMUstate, bytes: *mut $crate::fmi2::types::fmi2Byte, size: usize) -> $crate::fmi2::types::fmi2Status;
            fmi2DeSerializeFMUstate(c: $crate::fmi2::types::fmi2Component, bytes: *const $crate::fmi2::types::fmi2Byte, size: usize, state: *mut $crate::fmi2::types::fmi2FMUstate) -> $crate::fmi2::types::fmi2Status;
            fmi2GetDirectionalDerivative(c: $crate::fmi2::types::fmi2Component, unknowns: *const $crate::fmi2::types::fmi2ValueReference, n_unknowns: usize, knowns: *const $crate::fmi2::types::fmi2ValueReference, n_knowns: usize, dv_known: *const f64, dv_unknown: *mut f64) -> $crate::fmi2::types::fmi2Status;
            fmi2SetRealInputDerivatives(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, order: *const i32, value: *const f64) -> $crate::fmi2::types::fmi2Status;
            fmi2GetRealOutputDerivatives(c: $crate::fmi2::types::fmi2Component, vr: *const $crate::fmi2::types::fmi2ValueReference, n: usize, order: *const i32, value: *mut f64) -> $crate::fmi2::types::fmi2Status;
            fmi2DoStep(c: $crate::fmi2::types::fmi2Component, t: f64, h: f64, no_set_prior: $crate::fmi2::types::fmi2Boolean) -> $crate::fmi2::types::fmi2Status;
            fmi2CancelStep(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status;
            fmi2GetStatus(c: $crate::fmi2::types::fmi2Component, kind: $crate::fmi2::types::fmi2StatusKind, value: *mut $crate::fmi2::types::fmi2Status) -> $crate::fmi2::types::fmi2Status;
            fmi2GetRealStatus(c: $crate::fmi2::types::fmi2Component, kind: $crate::fmi2::types::fmi2StatusKind, value: *mut f64) -> $crate::fmi2::types::fmi2Status;
            fmi2GetIntegerStatus(c: $crate::fmi2::types::fmi2Component, kind: $crate::fmi2::types::fmi2StatusKind, value: *mut i32) -> $crate::fmi2::types::fmi2Status;
            fmi2GetBooleanStatus(c: $crate::fmi2::types::fmi2Component, kind: $crate::fmi2::types::fmi2StatusKind, value: *mut $crate::fmi2::types::fmi2Boolean) -> $crate::fmi2::types::fmi2Status;
            fmi2GetStringStatus(c: $crate::fmi2::types::fmi2Component, kind: $crate::fmi2::types::fmi2StatusKind, value: *mut $crate::fmi2::types::fmi2String) -> $crate::fmi2::types::fmi2Status;
        }
    };
}

/// Exports the 34 FMI 2.0 Co-Simulation functions for the model type `$m`
/// (each a one-line call into this module, generated from
/// [`fmi2_functions!`](crate::fmi2_functions)), and two functions outside
/// the standard that give the packager the unit's `modelDescription.xml` and
/// documentation. Use it once, in the unit's cdylib crate: the exported
/// symbols are the only unsafe code of a unit.
#[macro_export]
macro_rules! export_fmi2 {
    ($m:ty) => {
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc, missing_docs)]
        mod __fmi2_exports {
            use super::*;
            $crate::fmi2_functions!($crate::__exports, fmi2, $m);

            /// Not part of FMI: the unit's modelDescription.xml, as the
            /// packager writes it (so that XML and binary cannot disagree).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2slaveModelDescription() -> *const ::std::ffi::c_char {
                $crate::ffi::fmi2::text::<$m>(false)
            }
            /// Not part of FMI: the unit's documentation/index.html.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2slaveDocumentation() -> *const ::std::ffi::c_char {
                $crate::ffi::fmi2::text::<$m>(true)
            }
        }
        pub use __fmi2_exports::*;
    };
}
