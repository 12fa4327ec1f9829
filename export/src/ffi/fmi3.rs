//! The 75 FMI 3.0 entry points, generic over the [`Model`]: each turns its
//! C arguments into what the shared code of [`crate::ffi`] (the guard, the
//! arrays, the snapshots) and the safe rules of [`crate::fmi3::cosim`] and
//! [`crate::fmi3::instance`] take. The functions the unit does not provide
//! (Model Exchange, Scheduled Execution, clocks, events, derivatives) are
//! exported too and answer `fmi3Error` with the reason
//! ([`crate::fmi3::state::not_provided`]).
//!
//! A unit exports them with [`export_fmi3!`](crate::export_fmi3), generated
//! from the one list of their prototypes, [`fmi3_functions!`](crate::fmi3_functions).
#![allow(
    non_snake_case,
    clippy::missing_safety_doc,
    clippy::too_many_arguments,
    missing_docs
)]

use super::{entry, tri};
use crate::fmi3::Fmi3;
use crate::fmi3::cosim::{Reentry, StepReport};
use crate::fmi3::instance::{Instance, Logger, Model, Type3};
use crate::fmi3::state::{self, MachineState, mask_of};
use crate::fmi3::types::*;
use std::ffi::{CStr, CString, c_char};
use std::panic::catch_unwind;
use std::sync::OnceLock;

/// [`super::guard`] for FMI 3.0, with the function's mask from the state
/// table at compile time.
macro_rules! guarded {
    ($c:expr, $func:literal, |$inst:ident| $body:expr) => {
        super::guard::<Fmi3, M>($c, $func, const { mask_of($func) }, |$inst| $body)
    };
}

/// The unit's FMI 3.0 modelDescription.xml, as a C string that lives for
/// the rest of the process (one unit per binary, as in the 2.0 layer).
pub fn text<M: Model>() -> *const c_char {
    static XML: OnceLock<CString> = OnceLock::new();
    super::text(&XML, || {
        crate::fmi3::description::model_description(M::info())
    })
}

/// The importer's logger (3.0's takes the message as it is: no format
/// string).
fn logger<M: Model>(
    environment: fmi3InstanceEnvironment,
    callback: fmi3LogMessageCallback,
    on: bool,
) -> Logger {
    let emit = move |status: fmi_unit::Status, category: &CStr, message: &CStr| {
        let Some(f) = callback else {
            return;
        };
        // SAFETY: the importer's fmi3LogMessageCallback with its own
        // environment pointer and two C strings that outlive the call.
        unsafe {
            f(
                environment,
                fmi3Status::from(status),
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    };
    Logger::new(Box::new(emit), on, M::info())
}

pub unsafe fn fmi3GetVersion<M: Model>() -> *const c_char {
    VERSION.as_ptr()
}

pub unsafe fn fmi3SetDebugLogging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3BooleanIn,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let f = entry!(mask_of, "fmi3SetDebugLogging");
    // SAFETY: the importer's arguments, checked inside.
    unsafe { super::set_debug_logging::<Fmi3, M>(c, f, logging_on != 0, n, categories) }
}

/// Logs a refusal of an instantiation through the importer's logger
/// (whatever loggingOn says: errors always reach it).
fn refuse<M: Model>(
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    func: &str,
    message: impl std::fmt::Display,
) -> fmi3Instance {
    Instance::<M>::new(logger::<M>(environment, log, false), None).error(func, message);
    std::ptr::null_mut()
}

pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    _name: fmi3String,
    _token: fmi3String,
    _resources: fmi3String,
    _visible: fmi3BooleanIn,
    _logging_on: fmi3BooleanIn,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateModelExchange";
    catch_unwind(|| refuse::<M>(environment, log, F, state::not_provided(F)))
        .unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi3InstantiateScheduledExecution<M: Model>(
    _name: fmi3String,
    _token: fmi3String,
    _resources: fmi3String,
    _visible: fmi3BooleanIn,
    _logging_on: fmi3BooleanIn,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock: fmi3PreemptionCallback,
    _unlock: fmi3PreemptionCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateScheduledExecution";
    catch_unwind(|| refuse::<M>(environment, log, F, state::not_provided(F)))
        .unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3BooleanIn,
    logging_on: fmi3BooleanIn,
    event_mode_used: fmi3BooleanIn,
    _early_return_allowed: fmi3BooleanIn,
    _required_intermediate: *const fmi3ValueReference,
    _n_required_intermediate: usize,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let r = catch_unwind(|| {
        let read = |p: fmi3String| -> Option<String> {
            // SAFETY: a non-null fmi3String is a NUL-terminated C string.
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        };
        let checked = crate::fmi3::cosim::check_instantiation::<M>(
            name.is_null(),
            read(token).as_deref(),
            read(resource_path).as_deref(),
            event_mode_used != 0,
        );
        match checked {
            Ok((resources, warnings)) => {
                let logger = logger::<M>(environment, log, logging_on != 0);
                let mut inst = Instance::<M>::new(logger, resources);
                for w in warnings {
                    inst.warning(F, &w);
                }
                inst.want_intermediate_update(intermediate_update, environment);
                super::into_handle(inst)
            }
            Err(message) => refuse::<M>(environment, log, F, &message),
        }
    });
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi3FreeInstance<M: Model>(c: fmi3Instance) {
    // SAFETY: the importer's instance, checked inside.
    unsafe {
        super::free_instance::<Fmi3, M>(c, |inst| {
            // Inside its own fmi3DoStep: freeing it would pull the step's
            // instance from under it.
            (inst.data.state == MachineState::IntermediateUpdateMode).then_some(
                "not allowed during an intermediate update (from the callback of fmi3DoStep); the call was ignored",
            )
        })
    }
}

pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    c: fmi3Instance,
    _tolerance_defined: fmi3BooleanIn,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi3BooleanIn,
    stop_time: f64,
) -> fmi3Status {
    guarded!(c, "fmi3EnterInitializationMode", |inst| inst
        .enter_initialization(
            start_time,
            (stop_time_defined != 0).then_some(stop_time)
        ))
}

super::instance_functions! {
    Fmi3, mask_of, fmi3Instance, fmi3Status:
    fmi3ExitInitializationMode => exit_initialization;
    fmi3EnterConfigurationMode => enter_configuration;
    fmi3ExitConfigurationMode => exit_configuration;
    fmi3Terminate => terminate;
    fmi3Reset => reset;
}

/// The typed getters of the types the unit has variables of: each reads
/// `n` value references into `n_values` values through the instance method
/// named (Float64 with `time` and the arrays, Int32 integers, Int64
/// enumerations, UInt64 the array lengths).
macro_rules! getters {
    ($($name:ident($ty:ty) => |$inst:ident, $f:ident, $vrs:ident, $out:ident| $body:expr;)*) => {
        $(
            pub unsafe fn $name<M: Model>(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut $ty,
                n_values: usize,
            ) -> fmi3Status {
                let f = entry!(mask_of, stringify!($name));
                // SAFETY: the importer's arguments, checked inside.
                unsafe {
                    super::getter::<Fmi3, M, $ty>(c, f, vr, n, values, n_values, |$inst, $f, $vrs, $out| $body)
                }
            }
        )*
    };
}

getters! {
    fmi3GetFloat64(f64) => |inst, f, vrs, out| inst.get_float64(f, vrs, out);
    fmi3GetInt32(i32) => |inst, f, vrs, out| inst.get_integers(f, Type3::Int32, vrs, out);
    fmi3GetInt64(i64) => |inst, f, vrs, out| inst.get_integers(f, Type3::Int64, vrs, out);
    fmi3GetUInt64(u64) => |inst, f, vrs, out| inst.get_uint64(f, vrs, out);
    fmi3GetBoolean(bool) => |inst, f, vrs, out| inst.get_booleans(f, vrs, out);
}

/// The typed setters, as the getters (integers widened to `i64` for the
/// checks).
macro_rules! setters {
    ($($name:ident($ty:ty) => |$inst:ident, $f:ident, $vrs:ident, $v:ident| $body:expr;)*) => {
        $(
            pub unsafe fn $name<M: Model>(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const $ty,
                n_values: usize,
            ) -> fmi3Status {
                let f = entry!(mask_of, stringify!($name));
                // SAFETY: the importer's arguments, checked inside.
                unsafe {
                    super::setter::<Fmi3, M, $ty>(c, f, vr, n, values, n_values, |$inst, $f, $vrs, $v| $body)
                }
            }
        )*
    };
}

/// `i64`s of the importer's integers, for the checks of a set.
fn wide<T: Copy + Into<i64>>(v: &[T]) -> Vec<i64> {
    v.iter().map(|x| (*x).into()).collect()
}

setters! {
    fmi3SetFloat64(f64) => |inst, f, vrs, v| inst.set_float64(f, vrs, v);
    fmi3SetInt32(i32) => |inst, f, vrs, v| inst.set_integers(f, Type3::Int32, vrs, &wide(v));
    fmi3SetInt64(i64) => |inst, f, vrs, v| inst.set_integers(f, Type3::Int64, vrs, &wide(v));
    fmi3SetUInt64(u64) => |inst, f, vrs, v| inst.set_uint64(f, vrs, v);
    fmi3SetBoolean(fmi3BooleanIn) => |inst, f, vrs, v| inst.set_booleans(f, vrs, v.len());
}

pub unsafe fn fmi3GetString<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    let f = entry!(mask_of, "fmi3GetString");
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        super::string_getter::<Fmi3, M>(c, f, vr, n, values, n_values, |inst, f, vrs| {
            inst.get_strings(f, vrs, n_values)
        })
    }
}

pub unsafe fn fmi3SetString<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    let f = entry!(mask_of, "fmi3SetString");
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        super::string_setter::<Fmi3, M>(c, f, vr, n, values, n_values, |inst, f, vrs, v| {
            inst.set_strings(f, vrs, v)
        })
    }
}

/// The getters and setters of the types the unit has no variable of: the
/// value references are read (so that the refusal names the first), the
/// values never touched.
macro_rules! no_variables {
    ($($name:ident($ty:literal, $values:ty $(, $extra:ident: $extra_ty:ty)*);)*) => {
        $(
            pub unsafe fn $name<M: Model>(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                $($extra: $extra_ty,)*
                _values: $values,
                _n_values: usize,
            ) -> fmi3Status {
                const F: &str = stringify!($name);
                super::guard::<Fmi3, M>(c, F, const { mask_of(F) }, |inst| {
                    // SAFETY: the importer's array of n value references.
                    let vrs = tri!(unsafe { super::slice(inst, F, "valueReferences[]", vr, n) });
                    inst.no_variables(F, $ty, vrs)
                })
            }
        )*
    };
}

no_variables! {
    fmi3GetFloat32("Float32", *mut f32);
    fmi3GetInt8("Int8", *mut i8);
    fmi3GetUInt8("UInt8", *mut u8);
    fmi3GetInt16("Int16", *mut i16);
    fmi3GetUInt16("UInt16", *mut u16);
    fmi3GetUInt32("UInt32", *mut u32);
    fmi3GetBinary("Binary", *mut fmi3Binary, _sizes: *mut usize);
    fmi3SetFloat32("Float32", *const f32);
    fmi3SetInt8("Int8", *const i8);
    fmi3SetUInt8("UInt8", *const u8);
    fmi3SetInt16("Int16", *const i16);
    fmi3SetUInt16("UInt16", *const u16);
    fmi3SetUInt32("UInt32", *const u32);
    fmi3SetBinary("Binary", *const fmi3Binary, _sizes: *const usize);
}

/// The functions the unit does not provide: a valid instance gets
/// `fmi3Error` and the reason in its log ([`crate::fmi3::state::not_provided`]); the
/// other arguments are not read.
macro_rules! not_provided {
    ($($name:ident($($arg:ident: $ty:ty),*);)*) => {
        $(
            pub unsafe fn $name<M: Model>(c: fmi3Instance $(, $arg: $ty)*) -> fmi3Status {
                $(let _ = $arg;)*
                const F: &str = stringify!($name);
                super::guard::<Fmi3, M>(c, F, const { mask_of(F) }, |_| fmi3Status::fmi3Error)
            }
        )*
    };
}

not_provided! {
    fmi3EnterEventMode();
    fmi3GetClock(vr: *const fmi3ValueReference, n: usize, values: *mut fmi3Clock);
    fmi3SetClock(vr: *const fmi3ValueReference, n: usize, values: *const fmi3BooleanIn);
    fmi3GetNumberOfVariableDependencies(vr: fmi3ValueReference, n: *mut usize);
    fmi3GetVariableDependencies(dependent: fmi3ValueReference, element_dependent: *mut usize, independents: *mut fmi3ValueReference, element_independents: *mut usize, kinds: *mut fmi3DependencyKind, n: usize);
    fmi3GetDirectionalDerivative(unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize);
    fmi3GetAdjointDerivative(unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize);
    fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, n: usize, intervals: *mut f64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction(vr: *const fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal(vr: *const fmi3ValueReference, n: usize, shifts: *mut f64);
    fmi3GetShiftFraction(vr: *const fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64);
    fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, n: usize, intervals: *const f64);
    fmi3SetIntervalFraction(vr: *const fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64);
    fmi3SetShiftDecimal(vr: *const fmi3ValueReference, n: usize, shifts: *const f64);
    fmi3SetShiftFraction(vr: *const fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64);
    fmi3EvaluateDiscreteStates();
    fmi3UpdateDiscreteStates(need_update: *mut bool, terminate: *mut bool, nominals_changed: *mut bool, values_changed: *mut bool, next_defined: *mut bool, next: *mut f64);
    fmi3EnterContinuousTimeMode();
    fmi3CompletedIntegratorStep(no_set_prior: fmi3BooleanIn, enter_event_mode: *mut bool, terminate: *mut bool);
    fmi3SetTime(time: f64);
    fmi3SetContinuousStates(x: *const f64, n: usize);
    fmi3GetContinuousStateDerivatives(dx: *mut f64, n: usize);
    fmi3GetEventIndicators(z: *mut f64, n: usize);
    fmi3GetContinuousStates(x: *mut f64, n: usize);
    fmi3GetNominalsOfContinuousStates(nominals: *mut f64, n: usize);
    fmi3GetNumberOfEventIndicators(n: *mut usize);
    fmi3GetNumberOfContinuousStates(n: *mut usize);
    fmi3EnterStepMode();
    fmi3ActivateModelPartition(clock: fmi3ValueReference, time: f64);
}

super::state_functions! {
    Fmi3, mask_of, fmi3Instance, fmi3FMUState, fmi3Byte, fmi3Status:
    fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState,
    fmi3SerializedFMUStateSize, fmi3SerializeFMUState, fmi3DeserializeFMUState
}

pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    orders: *const i32,
    values: *mut f64,
    n_values: usize,
) -> fmi3Status {
    let f = entry!(mask_of, "fmi3GetOutputDerivatives");
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        super::output_derivatives::<Fmi3, M>(
            c,
            f,
            vr,
            n,
            orders,
            values,
            n_values,
            |inst, vrs, o, out| inst.get_output_derivatives(f.0, vrs, o, out),
        )
    }
}

/// The instance of an fmi3DoStep under way, reached through its pointer
/// each time ([`Reentry`]): the importer's intermediate-update callback may
/// call this unit's functions with the same pointer.
struct Step<M> {
    c: fmi3Instance,
    model: std::marker::PhantomData<M>,
}

impl<M: Model> Reentry<M> for Step<M> {
    fn enter(
        &mut self,
        func: &'static str,
        mask: u16,
        body: impl FnOnce(&mut Instance<M>) -> fmi3Status,
    ) -> fmi3Status {
        super::guard::<Fmi3, M>(self.c, func, mask, body)
    }

    fn intermediate_update(
        &mut self,
        (callback, environment): (fmi3IntermediateUpdateCallback, fmi3InstanceEnvironment),
        tau: f64,
    ) {
        let Some(f) = callback else {
            return;
        };
        let (mut early, mut early_time) = (0u8, tau);
        // SAFETY: the importer's callback with its environment and two
        // writable out-arguments; it may call back into this unit, which
        // finds the instance through its pointer (no reference to it is
        // held here).
        unsafe {
            f(
                environment,
                tau,
                true,
                true,
                true,
                false,
                &mut early,
                &mut early_time,
            )
        };
    }
}

pub unsafe fn fmi3DoStep<M: Model>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    _no_set_prior: fmi3BooleanIn,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> fmi3Status {
    let outs = [
        ("eventHandlingNeeded", event_handling_needed.is_null()),
        ("terminateSimulation", terminate_simulation.is_null()),
        ("earlyReturn", early_return.is_null()),
        ("lastSuccessfulTime", last_successful_time.is_null()),
    ];
    let null_out = outs.iter().find(|(_, null)| *null).map(|(what, _)| *what);
    let mut step = Step::<M> {
        c,
        model: std::marker::PhantomData,
    };
    let (status, report) = crate::fmi3::cosim::do_step(&mut step, t, h, null_out);
    if let Some(r) = report {
        write_report(
            r,
            event_handling_needed,
            terminate_simulation,
            early_return,
            last_successful_time,
        );
    }
    status
}

/// Writes fmi3DoStep's out-arguments. A report exists only from inside the
/// guard of fmi3DoStep, after it refused any NULL out-argument.
fn write_report(
    r: StepReport,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) {
    // SAFETY: the four out-arguments are the importer's variables, checked
    // non-NULL before any report was made.
    unsafe {
        *event_handling_needed = r.event_handling_needed;
        *terminate_simulation = r.terminate_simulation;
        *early_return = r.early_return;
        *last_successful_time = r.last_successful_time;
    }
}

/// The one list of the 75 FMI 3.0 functions, with their C prototypes:
/// `fmi3_functions!(callback, extra…)` expands to
/// `callback! { [extra…] name(arg: Type, …) -> Return; … }`. The exports
/// ([`export_fmi3!`](crate::export_fmi3)) are generated from it, and a test
/// checks it against the official header.
#[macro_export]
macro_rules! fmi3_functions {
    ($callback:path $(, $($extra:tt)*)?) => {
        $callback! {
            [$($($extra)*)?]
            fmi3GetVersion() -> *const ::std::ffi::c_char;
            fmi3SetDebugLogging(c: $crate::fmi3::types::fmi3Instance, on: u8, n: usize, categories: *const $crate::fmi3::types::fmi3String) -> $crate::fmi3::types::fmi3Status;
            fmi3InstantiateModelExchange(name: $crate::fmi3::types::fmi3String, token: $crate::fmi3::types::fmi3String, resources: $crate::fmi3::types::fmi3String, visible: u8, logging_on: u8, env: $crate::fmi3::types::fmi3InstanceEnvironment, log: $crate::fmi3::types::fmi3LogMessageCallback) -> $crate::fmi3::types::fmi3Instance;
            fmi3InstantiateCoSimulation(name: $crate::fmi3::types::fmi3String, token: $crate::fmi3::types::fmi3String, resources: $crate::fmi3::types::fmi3String, visible: u8, logging_on: u8, event_mode_used: u8, early_return_allowed: u8, required: *const u32, n_required: usize, env: $crate::fmi3::types::fmi3InstanceEnvironment, log: $crate::fmi3::types::fmi3LogMessageCallback, update: $crate::fmi3::types::fmi3IntermediateUpdateCallback) -> $crate::fmi3::types::fmi3Instance;
            fmi3InstantiateScheduledExecution(name: $crate::fmi3::types::fmi3String, token: $crate::fmi3::types::fmi3String, resources: $crate::fmi3::types::fmi3String, visible: u8, logging_on: u8, env: $crate::fmi3::types::fmi3InstanceEnvironment, log: $crate::fmi3::types::fmi3LogMessageCallback, clock: $crate::fmi3::types::fmi3ClockUpdateCallback, lock: $crate::fmi3::types::fmi3PreemptionCallback, unlock: $crate::fmi3::types::fmi3PreemptionCallback) -> $crate::fmi3::types::fmi3Instance;
            fmi3FreeInstance(c: $crate::fmi3::types::fmi3Instance) -> ();
            fmi3EnterInitializationMode(c: $crate::fmi3::types::fmi3Instance, tolerance_defined: u8, tolerance: f64, start: f64, stop_defined: u8, stop: f64) -> $crate::fmi3::types::fmi3Status;
            fmi3ExitInitializationMode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterEventMode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3Terminate(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3Reset(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3GetFloat32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut f32, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetFloat64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut f64, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i8, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u8, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i16, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u16, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i32, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u32, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i64, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u64, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetBoolean(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut bool, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetString(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut $crate::fmi3::types::fmi3String, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetBinary(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, sizes: *mut usize, values: *mut $crate::fmi3::types::fmi3Binary, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetClock(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *mut bool) -> $crate::fmi3::types::fmi3Status;
            fmi3SetFloat32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const f32, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetFloat64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const f64, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const i8, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const u8, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const i16, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const u16, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const i32, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const u32, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const i64, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const u64, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetBoolean(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const u8, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetString(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const $crate::fmi3::types::fmi3String, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetBinary(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, sizes: *const usize, values: *const $crate::fmi3::types::fmi3Binary, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetClock(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, values: *const u8) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNumberOfVariableDependencies(c: $crate::fmi3::types::fmi3Instance, vr: u32, n: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetVariableDependencies(c: $crate::fmi3::types::fmi3Instance, dependent: u32, element_dependent: *mut usize, independents: *mut u32, element_independents: *mut usize, kinds: *mut i32, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetFMUState(c: $crate::fmi3::types::fmi3Instance, state: *mut $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3SetFMUState(c: $crate::fmi3::types::fmi3Instance, state: $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3FreeFMUState(c: $crate::fmi3::types::fmi3Instance, state: *mut $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3SerializedFMUStateSize(c: $crate::fmi3::types::fmi3Instance, state: $crate::fmi3::types::fmi3FMUState, size: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SerializeFMUState(c: $crate::fmi3::types::fmi3Instance, state: $crate::fmi3::types::fmi3FMUState, bytes: *mut u8, size: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3DeserializeFMUState(c: $crate::fmi3::types::fmi3Instance, bytes: *const u8, size: usize, state: *mut $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3GetDirectionalDerivative(c: $crate::fmi3::types::fmi3Instance, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetAdjointDerivative(c: $crate::fmi3::types::fmi3Instance, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterConfigurationMode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3ExitConfigurationMode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3GetIntervalDecimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, intervals: *mut f64, qualifiers: *mut i32) -> $crate::fmi3::types::fmi3Status;
            fmi3GetIntervalFraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32) -> $crate::fmi3::types::fmi3Status;
            fmi3GetShiftDecimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, shifts: *mut f64) -> $crate::fmi3::types::fmi3Status;
            fmi3GetShiftFraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetIntervalDecimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, intervals: *const f64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetIntervalFraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, counters: *const u64, resolutions: *const u64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetShiftDecimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, shifts: *const f64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetShiftFraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, counters: *const u64, resolutions: *const u64) -> $crate::fmi3::types::fmi3Status;
            fmi3EvaluateDiscreteStates(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3UpdateDiscreteStates(c: $crate::fmi3::types::fmi3Instance, need_update: *mut bool, terminate: *mut bool, nominals_changed: *mut bool, values_changed: *mut bool, next_defined: *mut bool, next: *mut f64) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterContinuousTimeMode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3CompletedIntegratorStep(c: $crate::fmi3::types::fmi3Instance, no_set_prior: u8, enter_event_mode: *mut bool, terminate: *mut bool) -> $crate::fmi3::types::fmi3Status;
            fmi3SetTime(c: $crate::fmi3::types::fmi3Instance, time: f64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetContinuousStates(c: $crate::fmi3::types::fmi3Instance, x: *const f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetContinuousStateDerivatives(c: $crate::fmi3::types::fmi3Instance, dx: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetEventIndicators(c: $crate::fmi3::types::fmi3Instance, z: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetContinuousStates(c: $crate::fmi3::types::fmi3Instance, x: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNominalsOfContinuousStates(c: $crate::fmi3::types::fmi3Instance, nominals: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNumberOfEventIndicators(c: $crate::fmi3::types::fmi3Instance, n: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNumberOfContinuousStates(c: $crate::fmi3::types::fmi3Instance, n: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterStepMode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3GetOutputDerivatives(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, n: usize, orders: *const i32, values: *mut f64, n_values: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3DoStep(c: $crate::fmi3::types::fmi3Instance, t: f64, h: f64, no_set_prior: u8, event_handling_needed: *mut bool, terminate: *mut bool, early_return: *mut bool, last_successful_time: *mut f64) -> $crate::fmi3::types::fmi3Status;
            fmi3ActivateModelPartition(c: $crate::fmi3::types::fmi3Instance, clock: u32, time: f64) -> $crate::fmi3::types::fmi3Status;
        }
    };
}

/// Exports the 75 FMI 3.0 functions for the model type `$m` (each a one-line
/// call into this module, generated from [`fmi3_functions!`](crate::fmi3_functions)),
/// and one function outside the standard that gives the packager the unit's
/// 3.0 `modelDescription.xml`. Use it once, in the unit's cdylib crate,
/// beside `fmi_export::export_fmi2!`: the 2.0 and 3.0 symbol names differ,
/// so one binary serves both versions.
#[macro_export]
macro_rules! export_fmi3 {
    ($m:ty) => {
        #[allow(
            unsafe_code,
            non_snake_case,
            clippy::missing_safety_doc,
            clippy::too_many_arguments,
            missing_docs
        )]
        mod __fmi3_exports {
            use super::*;
            $crate::fmi3_functions!($crate::__exports, fmi3, $m);

            /// Not part of FMI: the unit's FMI 3.0 modelDescription.xml, as
            /// the packager writes it.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3slaveModelDescription() -> *const ::std::ffi::c_char {
                $crate::ffi::fmi3::text::<$m>()
            }
        }
        pub use __fmi3_exports::*;
    };
}

#[cfg(test)]
mod tests {
    /// Collects (name, number of arguments) from the prototype list.
    macro_rules! names {
        ([] $($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
            fn list() -> Vec<(&'static str, usize)> {
                vec![$((stringify!($name), 0usize $(+ { let _ = stringify!($arg); 1 })*)),*]
            }
        };
    }

    /// The prototype list against the official header: the same 75 names,
    /// each with the header's number of parameters.
    #[test]
    fn the_list_is_the_headers() {
        crate::fmi3_functions!(names);
        let ours = list();
        assert_eq!(ours.len(), 75);
        let h = include_str!("../../../third_party/fmi3-headers/fmi3FunctionTypes.h");
        for (name, n) in &ours {
            let at = h
                .find(&format!("{name}TYPE"))
                .unwrap_or_else(|| panic!("{name} not in the header"));
            let rest = &h[at..];
            let params = &rest[rest.find('(').unwrap() + 1..rest.find(");").unwrap()];
            let count = if params.trim() == "void" {
                0
            } else {
                params.split(',').count()
            };
            assert_eq!(*n, count, "{name}: {n} arguments, the header has {count}");
        }
    }
}
