//! The 75 FMI 3.0 entry points, generic over the [`Model`], and the only
//! unsafe code of the layer. The shape is the FMI 2.0 layer's: every function
//! checks the instance pointer and its cookie, the state machine
//! ([`state::ALLOWED`], one mask per function), catches any panic, turns the
//! C arguments into Rust values (refusing NULL arrays with a logged reason)
//! and calls the safe rules of [`crate::cosim`] and [`crate::instance`].
//! The functions the unit does not provide (Model Exchange, Scheduled
//! Execution, clocks, events, derivatives) are exported too and answer
//! `fmi3Error` with the reason ([`state::not_provided`]).
//!
//! A unit exports them with [`export_fmi3!`](crate::export_fmi3), generated
//! from the one list of their prototypes, [`fmi3_functions!`](crate::fmi3_functions).
//!
//! Ownership: the instance is a `Box<Instance>` handed to the importer as
//! `fmi3Instance` and freed by `fmi3FreeInstance`; snapshots are boxes handed
//! out by `fmi3GetFMUState`/`fmi3DeserializeFMUState` and freed by
//! `fmi3FreeFMUState`. Strings returned by `fmi3GetString` live until the
//! next call on the same instance. A panic is caught, reported as
//! `fmi3Fatal`, and leaves only fmi3FreeInstance.
#![allow(
    non_snake_case,
    clippy::missing_safety_doc,
    clippy::too_many_arguments,
    missing_docs
)]

use crate::cosim::StepReport;
use crate::description::LOG_ERROR;
use crate::instance::{
    Data, Instance, Log, Logger, Model, StepOutcome, Type3, deserialize, serialize,
};
use crate::state::{self, MachineState};
use crate::types::*;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

const COOKIE: u64 = 0x464d_4933_494e_5354; // "FMI3INST"
const SNAP_COOKIE: u64 = 0x464d_4933_534e_4150; // "FMI3SNAP"

/// The box behind `fmi3Instance`.
pub struct Boxed<M: Model> {
    cookie: u64,
    inst: Instance<M>,
    /// The importer's intermediate-update callback and its environment.
    update: fmi3IntermediateUpdateCallback,
    environment: fmi3InstanceEnvironment,
}

/// The box behind `fmi3FMUState`.
pub struct Snapshot<M: Model> {
    cookie: u64,
    data: Data<M>,
    /// The serialized form, made on first request.
    bytes: Option<Vec<u8>>,
}

/// Calls the importer's logger, if it gave one (3.0's logger takes the
/// message as it is: no format string).
pub(crate) fn call_logger(
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: &CStr,
    message: &CStr,
) {
    let Some(f) = callback else {
        return;
    };
    // SAFETY: the importer's fmi3LogMessageCallback with its own environment
    // pointer and two C strings that outlive the call.
    unsafe { f(environment, status, category.as_ptr(), message.as_ptr()) }
}

unsafe fn get<'a, M: Model>(c: fmi3Instance) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: a non-null fmi3Instance is, by the standard, a pointer this
    // unit returned from fmi3InstantiateCoSimulation and has not freed; the
    // cookie catches some violations of that (a stale or foreign pointer).
    let b = unsafe { &mut *(c as *mut Boxed<M>) };
    (b.cookie == COOKIE).then_some(&mut b.inst)
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The common opening: instance, state machine, panic guard.
fn guard<M: Model>(
    c: fmi3Instance,
    func: &'static str,
    mask: u16,
    body: impl FnOnce(&mut Instance<M>) -> fmi3Status,
) -> fmi3Status {
    // SAFETY: see `get`.
    let Some(inst) = (unsafe { get::<M>(c) }) else {
        return fmi3Status::fmi3Error;
    };
    let s = inst.data.state;
    if s == MachineState::Fatal {
        inst.error(
            func,
            "the instance failed fatally before; only fmi3FreeInstance is allowed",
        );
        return fmi3Status::fmi3Error;
    }
    if mask == 0 {
        return inst.error(
            func,
            format!("not provided ({})", state::not_provided(func)),
        );
    }
    if mask & s as u16 == 0 {
        let states = state::allowed_states(func).join(", ");
        return inst.error(
            func,
            format!(
                "not allowed in state {} (allowed in: {states}); the call was ignored",
                s.name()
            ),
        );
    }
    match catch_unwind(AssertUnwindSafe(|| body(inst))) {
        Ok(status) => status,
        Err(p) => {
            // SAFETY: the same pointer, valid as above; the borrow inside the
            // closure ended with the unwind.
            if let Some(inst) = unsafe { get::<M>(c) } {
                inst.data.state = MachineState::Fatal;
                inst.log().log(
                    fmi_unit::Status::Fatal,
                    LOG_ERROR,
                    &format!(
                        "{func}: internal error (panic: {}); the instance is unusable",
                        panic_message(&*p)
                    ),
                );
            }
            fmi3Status::fmi3Fatal
        }
    }
}

/// [`guard`] with the function's mask from the state table, at compile time.
macro_rules! guarded {
    ($c:expr, $func:literal, |$inst:ident| $body:expr) => {
        guard::<M>($c, $func, const { state::mask_of($func) }, |$inst| $body)
    };
}

/// A slice from a C array, or a logged refusal for NULL with n > 0.
unsafe fn slice<'a, T>(
    inst: &Instance<impl Model>,
    func: &str,
    what: &str,
    p: *const T,
    n: usize,
) -> Result<&'a [T], fmi3Status> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(inst.error(func, format!("{what} is NULL with n = {n}")));
    }
    // SAFETY: the importer passes an array of n elements (the standard's contract).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

unsafe fn slice_mut<'a, T>(
    inst: &Instance<impl Model>,
    func: &str,
    what: &str,
    p: *mut T,
    n: usize,
) -> Result<&'a mut [T], fmi3Status> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(inst.error(func, format!("{what} is NULL with n = {n}")));
    }
    // SAFETY: as above, writable.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// C strings as UTF-8, or a logged refusal naming the bad element.
unsafe fn strings<'a>(
    inst: &Instance<impl Model>,
    func: &str,
    what: &str,
    ptrs: &[fmi3String],
) -> Result<Vec<&'a str>, fmi3Status> {
    let mut out = Vec::with_capacity(ptrs.len());
    for (i, p) in ptrs.iter().enumerate() {
        if p.is_null() {
            return Err(inst.error(func, format!("{what}[{i}] is NULL")));
        }
        // SAFETY: a non-null fmi3String is a NUL-terminated C string that
        // outlives the call.
        match unsafe { CStr::from_ptr(*p) }.to_str() {
            Ok(s) => out.push(s),
            Err(_) => return Err(inst.error(func, format!("{what}[{i}] is not UTF-8"))),
        }
    }
    Ok(out)
}

/// Writes `v` through the importer's pointer, or refuses NULL.
unsafe fn write<T>(
    inst: &Instance<impl Model>,
    func: &str,
    what: &str,
    p: *mut T,
    v: T,
) -> fmi3Status {
    if p.is_null() {
        return inst.error(func, format!("{what} is NULL"));
    }
    // SAFETY: p points to the importer's variable of type T.
    unsafe { *p = v };
    fmi3Status::fmi3OK
}

macro_rules! tri {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(s) => return s,
        }
    };
}

/// The unit's FMI 3.0 modelDescription.xml, as a C string that lives for
/// the rest of the process (one unit per binary, as in the 2.0 layer).
pub fn text<M: Model>() -> *const c_char {
    use std::sync::OnceLock;
    static XML: OnceLock<CString> = OnceLock::new();
    XML.get_or_init(|| {
        CString::new(crate::description::model_description(M::info())).unwrap_or_default()
    })
    .as_ptr()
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
    const F: &str = "fmi3SetDebugLogging";
    guarded!(c, "fmi3SetDebugLogging", |inst| {
        // SAFETY: the importer's array of n C strings.
        let cats = tri!(unsafe { slice(inst, F, "categories[]", categories, n) });
        // SAFETY: as above.
        let names = tri!(unsafe { strings(inst, F, "categories", cats) });
        inst.set_debug_logging(logging_on != 0, &names)
    })
}

/// Logs a refusal of an instantiation through the importer's logger
/// (whatever loggingOn says: errors always reach it).
fn refuse<M: Model>(
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    func: &str,
    message: impl std::fmt::Display,
) -> fmi3Instance {
    Instance::<M>::new(Logger::new(environment, log, false, M::info()), None).error(func, message);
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
        let checked = crate::cosim::check_instantiation::<M>(
            name.is_null(),
            read(token).as_deref(),
            read(resource_path).as_deref(),
            event_mode_used != 0,
        );
        match checked {
            Ok((resources, warnings)) => {
                let logger = Logger::new(environment, log, logging_on != 0, M::info());
                let mut inst = Instance::<M>::new(logger, resources);
                for w in warnings {
                    inst.warning(F, &w);
                }
                if intermediate_update.is_some() {
                    inst.want_intermediate_update();
                }
                Box::into_raw(Box::new(Boxed {
                    cookie: COOKIE,
                    inst,
                    update: intermediate_update,
                    environment,
                })) as fmi3Instance
            }
            Err(message) => refuse::<M>(environment, log, F, &message),
        }
    });
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi3FreeInstance<M: Model>(c: fmi3Instance) {
    // SAFETY: see `get`.
    let Some(inst) = (unsafe { get::<M>(c) }) else {
        return;
    };
    if inst.data.state == MachineState::IntermediateUpdateMode {
        // Inside its own fmi3DoStep: freeing it would pull the step's
        // instance from under it.
        inst.error(
            "fmi3FreeInstance",
            "not allowed during an intermediate update (from the callback of fmi3DoStep); the call was ignored",
        );
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: checked above: our box, not yet freed; the cookie is cleared
        // so that a second free of the same pointer is refused.
        let mut b = unsafe { Box::from_raw(c as *mut Boxed<M>) };
        b.cookie = 0;
        drop(b);
    });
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

pub unsafe fn fmi3ExitInitializationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded!(c, "fmi3ExitInitializationMode", |inst| inst
        .exit_initialization())
}

pub unsafe fn fmi3EnterConfigurationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded!(c, "fmi3EnterConfigurationMode", |inst| inst
        .enter_configuration())
}

pub unsafe fn fmi3ExitConfigurationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded!(c, "fmi3ExitConfigurationMode", |inst| inst
        .exit_configuration())
}

pub unsafe fn fmi3Terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded!(c, "fmi3Terminate", |inst| inst.terminate())
}

pub unsafe fn fmi3Reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded!(c, "fmi3Reset", |inst| inst.reset())
}

pub unsafe fn fmi3GetFloat64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut f64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetFloat64";
    guarded!(c, "fmi3GetFloat64", |inst| {
        // SAFETY: the importer's arrays of n and n_values elements.
        let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, F, "values[]", values, n_values) });
        inst.get_float64(F, vrs, out)
    })
}

/// fmi3GetInt32 and fmi3GetInt64: integers and enumerations.
unsafe fn get_integers<M: Model, T: From<i32> + Copy>(
    c: fmi3Instance,
    (func, mask): (&'static str, u16),
    ty: Type3,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut T,
    n_values: usize,
) -> fmi3Status {
    guard::<M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays of n and n_values elements.
        let vrs = tri!(unsafe { slice(inst, func, "valueReferences[]", vr, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, func, "values[]", values, n_values) });
        inst.get_integers(func, ty, vrs, out)
    })
}

pub unsafe fn fmi3GetInt32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut i32,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetInt32";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        get_integers::<M, i32>(
            c,
            (F, const { state::mask_of(F) }),
            Type3::Int32,
            vr,
            n,
            values,
            n_values,
        )
    }
}

pub unsafe fn fmi3GetInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut i64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetInt64";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        get_integers::<M, i64>(
            c,
            (F, const { state::mask_of(F) }),
            Type3::Int64,
            vr,
            n,
            values,
            n_values,
        )
    }
}

pub unsafe fn fmi3GetString<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    guarded!(c, "fmi3GetString", |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
        let ptrs = tri!(inst.get_strings(F, vrs, n_values));
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, F, "values[]", values, n_values) });
        out.copy_from_slice(&ptrs);
        fmi3Status::fmi3OK
    })
}

pub unsafe fn fmi3SetFloat64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const f64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetFloat64";
    guarded!(c, "fmi3SetFloat64", |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
        // SAFETY: as above.
        let v = tri!(unsafe { slice(inst, F, "values[]", values, n_values) });
        inst.set_float64(F, vrs, v)
    })
}

/// fmi3SetInt32 and fmi3SetInt64.
unsafe fn set_integers<M: Model, T: Into<i64> + Copy>(
    c: fmi3Instance,
    (func, mask): (&'static str, u16),
    ty: Type3,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const T,
    n_values: usize,
) -> fmi3Status {
    guard::<M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, func, "valueReferences[]", vr, n) });
        // SAFETY: as above.
        let v = tri!(unsafe { slice(inst, func, "values[]", values, n_values) });
        let wide: Vec<i64> = v.iter().map(|x| (*x).into()).collect();
        inst.set_integers(func, ty, vrs, &wide)
    })
}

pub unsafe fn fmi3SetInt32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const i32,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetInt32";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        set_integers::<M, i32>(
            c,
            (F, const { state::mask_of(F) }),
            Type3::Int32,
            vr,
            n,
            values,
            n_values,
        )
    }
}

pub unsafe fn fmi3SetInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const i64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetInt64";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        set_integers::<M, i64>(
            c,
            (F, const { state::mask_of(F) }),
            Type3::Int64,
            vr,
            n,
            values,
            n_values,
        )
    }
}

pub unsafe fn fmi3GetUInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut u64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetUInt64";
    guarded!(c, "fmi3GetUInt64", |inst| {
        // SAFETY: the importer's arrays of n and n_values elements.
        let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, F, "values[]", values, n_values) });
        inst.get_uint64(F, vrs, out)
    })
}

pub unsafe fn fmi3SetUInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const u64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetUInt64";
    guarded!(c, "fmi3SetUInt64", |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
        // SAFETY: as above.
        let v = tri!(unsafe { slice(inst, F, "values[]", values, n_values) });
        inst.set_uint64(F, vrs, v)
    })
}

pub unsafe fn fmi3SetString<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    guarded!(c, "fmi3SetString", |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
        // SAFETY: as above.
        let ptrs = tri!(unsafe { slice(inst, F, "values[]", values, n_values) });
        // SAFETY: as above.
        let v = tri!(unsafe { strings(inst, F, "values", ptrs) });
        inst.set_strings(F, vrs, &v)
    })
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
                guard::<M>(c, F, const { state::mask_of(F) }, |inst| {
                    // SAFETY: the importer's array of n value references.
                    let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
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
    fmi3GetBoolean("Boolean", *mut bool);
    fmi3GetBinary("Binary", *mut fmi3Binary, _sizes: *mut usize);
    fmi3SetFloat32("Float32", *const f32);
    fmi3SetInt8("Int8", *const i8);
    fmi3SetUInt8("UInt8", *const u8);
    fmi3SetInt16("Int16", *const i16);
    fmi3SetUInt16("UInt16", *const u16);
    fmi3SetUInt32("UInt32", *const u32);
    fmi3SetBoolean("Boolean", *const fmi3BooleanIn);
    fmi3SetBinary("Binary", *const fmi3Binary, _sizes: *const usize);
}

/// The functions the unit does not provide: a valid instance gets
/// `fmi3Error` and the reason in its log ([`state::not_provided`]); the
/// other arguments are not read.
macro_rules! not_provided {
    ($($name:ident($($arg:ident: $ty:ty),*);)*) => {
        $(
            pub unsafe fn $name<M: Model>(c: fmi3Instance $(, $arg: $ty)*) -> fmi3Status {
                $(let _ = $arg;)*
                const F: &str = stringify!($name);
                guard::<M>(c, F, const { state::mask_of(F) }, |_| fmi3Status::fmi3Error)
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

/// The snapshot behind `s`, or a logged refusal.
unsafe fn snapshot<'a, M: Model>(
    inst: &Instance<M>,
    func: &str,
    s: fmi3FMUState,
) -> Result<&'a mut Snapshot<M>, fmi3Status> {
    if s.is_null() {
        return Err(inst.error(func, "FMUState is NULL"));
    }
    // SAFETY: a non-null fmi3FMUState is one this unit handed out and has
    // not freed (the standard's contract); the cookie checks what it can.
    let snap = unsafe { &mut *(s as *mut Snapshot<M>) };
    if snap.cookie != SNAP_COOKIE {
        return Err(inst.error(func, "FMUState is not a state of this unit"));
    }
    Ok(snap)
}

/// Stores `data` into the importer's slot: a new box if it is NULL, the
/// same box overwritten if it holds one of ours.
unsafe fn store<M: Model>(
    inst: &Instance<M>,
    func: &str,
    slot: *mut fmi3FMUState,
    data: Data<M>,
    bytes: Option<Vec<u8>>,
) -> fmi3Status {
    if slot.is_null() {
        return inst.error(func, "FMUState is NULL");
    }
    // SAFETY: slot points to the importer's fmi3FMUState variable.
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(Snapshot {
            cookie: SNAP_COOKIE,
            data,
            bytes,
        })) as fmi3FMUState;
    } else {
        // SAFETY: a state the importer got from this unit.
        let snap = tri!(unsafe { snapshot::<M>(inst, func, *slot) });
        snap.data = data;
        snap.bytes = bytes;
    }
    fmi3Status::fmi3OK
}

pub unsafe fn fmi3GetFMUState<M: Model>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    guarded!(c, "fmi3GetFMUState", |inst| {
        // SAFETY: the importer's slot, checked inside.
        unsafe { store(inst, "fmi3GetFMUState", s, inst.snapshot(), None) }
    })
}

pub unsafe fn fmi3SetFMUState<M: Model>(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
    guarded!(c, "fmi3SetFMUState", |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, "fmi3SetFMUState", s) });
        inst.restore(&snap.data)
    })
}

pub unsafe fn fmi3FreeFMUState<M: Model>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    guarded!(c, "fmi3FreeFMUState", |inst| {
        if s.is_null() {
            return inst.error(F, "FMUState is NULL");
        }
        // SAFETY: s points to the importer's fmi3FMUState variable.
        let slot = unsafe { &mut *s };
        if slot.is_null() {
            return fmi3Status::fmi3OK;
        }
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, F, *slot) });
        snap.cookie = 0;
        // SAFETY: our box, checked above, freed once: the slot is cleared.
        drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
        *slot = std::ptr::null_mut();
        fmi3Status::fmi3OK
    })
}

pub unsafe fn fmi3SerializedFMUStateSize<M: Model>(
    c: fmi3Instance,
    s: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    guarded!(c, "fmi3SerializedFMUStateSize", |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, F, s) });
        let n = snap
            .bytes
            .get_or_insert_with(|| serialize(&snap.data))
            .len();
        // SAFETY: size points to the importer's size_t, checked inside.
        unsafe { write(inst, F, "size", size, n) }
    })
}

pub unsafe fn fmi3SerializeFMUState<M: Model>(
    c: fmi3Instance,
    s: fmi3FMUState,
    out: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    guarded!(c, "fmi3SerializeFMUState", |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, F, s) });
        let bytes = snap.bytes.get_or_insert_with(|| serialize(&snap.data));
        if size != bytes.len() {
            let n = bytes.len();
            return inst.error(
                F,
                format!(
                    "size = {size}, but the state takes {n} bytes (see fmi3SerializedFMUStateSize)"
                ),
            );
        }
        // SAFETY: the importer's buffer of `size` bytes.
        let dst = tri!(unsafe { slice_mut(inst, F, "serializedState[]", out, size) });
        dst.copy_from_slice(bytes);
        fmi3Status::fmi3OK
    })
}

pub unsafe fn fmi3DeserializeFMUState<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    s: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    guarded!(c, "fmi3DeserializeFMUState", |inst| {
        if s.is_null() {
            return inst.error(F, "FMUState is NULL");
        }
        // SAFETY: the importer passes `size` readable bytes.
        let b = tri!(unsafe { slice(inst, F, "serializedState[]", bytes, size) });
        let data = match deserialize::<M>(b) {
            Ok(d) => d,
            Err(e) => return inst.error(F, format!("refused: {e}")),
        };
        // SAFETY: the importer's slot, checked inside.
        unsafe { store(inst, F, s, data, Some(b.to_vec())) }
    })
}

pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    orders: *const i32,
    values: *mut f64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetOutputDerivatives";
    guarded!(c, "fmi3GetOutputDerivatives", |inst| {
        // SAFETY: the importer's arrays of n elements (n_values for values).
        let vrs = tri!(unsafe { slice(inst, F, "valueReferences[]", vr, n) });
        // SAFETY: as above.
        let ord = tri!(unsafe { slice(inst, F, "orders[]", orders, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, F, "values[]", values, n_values) });
        inst.get_output_derivatives(F, vrs, ord, out)
    })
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
    const F: &str = "fmi3DoStep";
    const STEP: u16 = MachineState::StepMode as u16;
    // The checks, and the step in one piece unless the importer takes
    // intermediate updates.
    let mut report = None;
    let mut plan = None;
    let status = guarded!(c, "fmi3DoStep", |inst| {
        let outs = [
            ("eventHandlingNeeded", event_handling_needed.is_null()),
            ("terminateSimulation", terminate_simulation.is_null()),
            ("earlyReturn", early_return.is_null()),
            ("lastSuccessfulTime", last_successful_time.is_null()),
        ];
        if let Some((what, _)) = outs.iter().find(|(_, null)| *null) {
            return inst.error(F, format!("{what} is NULL"));
        }
        let end = match inst.begin_step(t, h) {
            Ok(end) => end,
            Err((s, r)) => {
                report = Some(r);
                return s;
            }
        };
        match inst.intermediate_plan(end) {
            Some(points) => {
                plan = Some((points, end));
                fmi3Status::fmi3OK
            }
            None => {
                let outcome = inst.advance(end);
                let (s, r) = inst.finish_step(t, end, outcome);
                report = Some(r);
                s
            }
        }
    });
    if let Some((points, end)) = plan {
        // Piece by piece, the importer's callback at each inner point. No
        // reference to the instance is held across the callback: the
        // importer gets and sets through this unit's functions from inside
        // it (in intermediateUpdateMode, where only the inputs of
        // intermediate_update can be set and no step, reset, state
        // restore or free is allowed).
        for tau in points.iter().copied().chain([end]) {
            let mut piece = None;
            let s = guard::<M>(c, F, STEP, |inst| {
                let outcome = inst.advance(tau);
                if outcome == StepOutcome::Done && tau < end {
                    inst.data.state = MachineState::IntermediateUpdateMode;
                    return fmi3Status::fmi3OK;
                }
                let (s, r) = inst.finish_step(t, end, outcome);
                piece = Some(r);
                s
            });
            if piece.is_some() || s != fmi3Status::fmi3OK {
                report = piece;
                return finish_do_step(
                    s,
                    report,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                );
            }
            // SAFETY: a valid instance (the guard above found it); the box's
            // callback fields are read by value, and no reference into the
            // box lives on.
            let (update, environment) = unsafe {
                let b = &*(c as *const Boxed<M>);
                (b.update, b.environment)
            };
            if let Some(f) = update {
                let (mut early, mut early_time) = (0u8, tau);
                // SAFETY: the importer's callback with its environment and
                // two writable out-arguments; it may call back into this
                // unit, which finds the instance through its pointer.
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
            const UPDATE: u16 = MachineState::IntermediateUpdateMode as u16;
            guard::<M>(c, F, UPDATE, |inst| {
                inst.data.state = MachineState::StepMode;
                fmi3Status::fmi3OK
            });
        }
    }
    finish_do_step(
        status,
        report,
        event_handling_needed,
        terminate_simulation,
        early_return,
        last_successful_time,
    )
}

/// Writes fmi3DoStep's out-arguments (if the step got as far as a report)
/// and gives its status. A report exists only from inside the guard of
/// fmi3DoStep, after it refused any NULL out-argument.
fn finish_do_step(
    status: fmi3Status,
    report: Option<StepReport>,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> fmi3Status {
    if let Some(r) = report {
        // SAFETY: the four out-arguments are the importer's variables,
        // checked non-NULL before any report was made.
        unsafe {
            *event_handling_needed = r.event_handling_needed;
            *terminate_simulation = r.terminate_simulation;
            *early_return = r.early_return;
            *last_successful_time = r.last_successful_time;
        }
    }
    status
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
            fmi3SetDebugLogging(c: $crate::types::fmi3Instance, on: u8, n: usize, categories: *const $crate::types::fmi3String) -> $crate::types::fmi3Status;
            fmi3InstantiateModelExchange(name: $crate::types::fmi3String, token: $crate::types::fmi3String, resources: $crate::types::fmi3String, visible: u8, logging_on: u8, env: $crate::types::fmi3InstanceEnvironment, log: $crate::types::fmi3LogMessageCallback) -> $crate::types::fmi3Instance;
            fmi3InstantiateCoSimulation(name: $crate::types::fmi3String, token: $crate::types::fmi3String, resources: $crate::types::fmi3String, visible: u8, logging_on: u8, event_mode_used: u8, early_return_allowed: u8, required: *const u32, n_required: usize, env: $crate::types::fmi3InstanceEnvironment, log: $crate::types::fmi3LogMessageCallback, update: $crate::types::fmi3IntermediateUpdateCallback) -> $crate::types::fmi3Instance;
            fmi3InstantiateScheduledExecution(name: $crate::types::fmi3String, token: $crate::types::fmi3String, resources: $crate::types::fmi3String, visible: u8, logging_on: u8, env: $crate::types::fmi3InstanceEnvironment, log: $crate::types::fmi3LogMessageCallback, clock: $crate::types::fmi3ClockUpdateCallback, lock: $crate::types::fmi3PreemptionCallback, unlock: $crate::types::fmi3PreemptionCallback) -> $crate::types::fmi3Instance;
            fmi3FreeInstance(c: $crate::types::fmi3Instance) -> ();
            fmi3EnterInitializationMode(c: $crate::types::fmi3Instance, tolerance_defined: u8, tolerance: f64, start: f64, stop_defined: u8, stop: f64) -> $crate::types::fmi3Status;
            fmi3ExitInitializationMode(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3EnterEventMode(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3Terminate(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3Reset(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3GetFloat32(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut f32, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetFloat64(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut f64, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetInt8(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i8, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetUInt8(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u8, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetInt16(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i16, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetUInt16(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u16, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetInt32(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i32, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetUInt32(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u32, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetInt64(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut i64, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetUInt64(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut u64, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetBoolean(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut bool, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetString(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut $crate::types::fmi3String, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetBinary(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, sizes: *mut usize, values: *mut $crate::types::fmi3Binary, n_values: usize) -> $crate::types::fmi3Status;
            fmi3GetClock(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *mut bool) -> $crate::types::fmi3Status;
            fmi3SetFloat32(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const f32, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetFloat64(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const f64, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetInt8(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const i8, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetUInt8(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const u8, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetInt16(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const i16, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetUInt16(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const u16, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetInt32(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const i32, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetUInt32(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const u32, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetInt64(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const i64, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetUInt64(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const u64, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetBoolean(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const u8, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetString(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const $crate::types::fmi3String, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetBinary(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, sizes: *const usize, values: *const $crate::types::fmi3Binary, n_values: usize) -> $crate::types::fmi3Status;
            fmi3SetClock(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, values: *const u8) -> $crate::types::fmi3Status;
            fmi3GetNumberOfVariableDependencies(c: $crate::types::fmi3Instance, vr: u32, n: *mut usize) -> $crate::types::fmi3Status;
            fmi3GetVariableDependencies(c: $crate::types::fmi3Instance, dependent: u32, element_dependent: *mut usize, independents: *mut u32, element_independents: *mut usize, kinds: *mut i32, n: usize) -> $crate::types::fmi3Status;
            fmi3GetFMUState(c: $crate::types::fmi3Instance, state: *mut $crate::types::fmi3FMUState) -> $crate::types::fmi3Status;
            fmi3SetFMUState(c: $crate::types::fmi3Instance, state: $crate::types::fmi3FMUState) -> $crate::types::fmi3Status;
            fmi3FreeFMUState(c: $crate::types::fmi3Instance, state: *mut $crate::types::fmi3FMUState) -> $crate::types::fmi3Status;
            fmi3SerializedFMUStateSize(c: $crate::types::fmi3Instance, state: $crate::types::fmi3FMUState, size: *mut usize) -> $crate::types::fmi3Status;
            fmi3SerializeFMUState(c: $crate::types::fmi3Instance, state: $crate::types::fmi3FMUState, bytes: *mut u8, size: usize) -> $crate::types::fmi3Status;
            fmi3DeserializeFMUState(c: $crate::types::fmi3Instance, bytes: *const u8, size: usize, state: *mut $crate::types::fmi3FMUState) -> $crate::types::fmi3Status;
            fmi3GetDirectionalDerivative(c: $crate::types::fmi3Instance, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> $crate::types::fmi3Status;
            fmi3GetAdjointDerivative(c: $crate::types::fmi3Instance, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> $crate::types::fmi3Status;
            fmi3EnterConfigurationMode(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3ExitConfigurationMode(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3GetIntervalDecimal(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, intervals: *mut f64, qualifiers: *mut i32) -> $crate::types::fmi3Status;
            fmi3GetIntervalFraction(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32) -> $crate::types::fmi3Status;
            fmi3GetShiftDecimal(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, shifts: *mut f64) -> $crate::types::fmi3Status;
            fmi3GetShiftFraction(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64) -> $crate::types::fmi3Status;
            fmi3SetIntervalDecimal(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, intervals: *const f64) -> $crate::types::fmi3Status;
            fmi3SetIntervalFraction(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, counters: *const u64, resolutions: *const u64) -> $crate::types::fmi3Status;
            fmi3SetShiftDecimal(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, shifts: *const f64) -> $crate::types::fmi3Status;
            fmi3SetShiftFraction(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, counters: *const u64, resolutions: *const u64) -> $crate::types::fmi3Status;
            fmi3EvaluateDiscreteStates(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3UpdateDiscreteStates(c: $crate::types::fmi3Instance, need_update: *mut bool, terminate: *mut bool, nominals_changed: *mut bool, values_changed: *mut bool, next_defined: *mut bool, next: *mut f64) -> $crate::types::fmi3Status;
            fmi3EnterContinuousTimeMode(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3CompletedIntegratorStep(c: $crate::types::fmi3Instance, no_set_prior: u8, enter_event_mode: *mut bool, terminate: *mut bool) -> $crate::types::fmi3Status;
            fmi3SetTime(c: $crate::types::fmi3Instance, time: f64) -> $crate::types::fmi3Status;
            fmi3SetContinuousStates(c: $crate::types::fmi3Instance, x: *const f64, n: usize) -> $crate::types::fmi3Status;
            fmi3GetContinuousStateDerivatives(c: $crate::types::fmi3Instance, dx: *mut f64, n: usize) -> $crate::types::fmi3Status;
            fmi3GetEventIndicators(c: $crate::types::fmi3Instance, z: *mut f64, n: usize) -> $crate::types::fmi3Status;
            fmi3GetContinuousStates(c: $crate::types::fmi3Instance, x: *mut f64, n: usize) -> $crate::types::fmi3Status;
            fmi3GetNominalsOfContinuousStates(c: $crate::types::fmi3Instance, nominals: *mut f64, n: usize) -> $crate::types::fmi3Status;
            fmi3GetNumberOfEventIndicators(c: $crate::types::fmi3Instance, n: *mut usize) -> $crate::types::fmi3Status;
            fmi3GetNumberOfContinuousStates(c: $crate::types::fmi3Instance, n: *mut usize) -> $crate::types::fmi3Status;
            fmi3EnterStepMode(c: $crate::types::fmi3Instance) -> $crate::types::fmi3Status;
            fmi3GetOutputDerivatives(c: $crate::types::fmi3Instance, vr: *const u32, n: usize, orders: *const i32, values: *mut f64, n_values: usize) -> $crate::types::fmi3Status;
            fmi3DoStep(c: $crate::types::fmi3Instance, t: f64, h: f64, no_set_prior: u8, event_handling_needed: *mut bool, terminate: *mut bool, early_return: *mut bool, last_successful_time: *mut f64) -> $crate::types::fmi3Status;
            fmi3ActivateModelPartition(c: $crate::types::fmi3Instance, clock: u32, time: f64) -> $crate::types::fmi3Status;
        }
    };
}

/// The exports of one model type, from [`fmi3_functions!`](crate::fmi3_functions)
/// (used by [`export_fmi3!`](crate::export_fmi3)).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_exports {
    ([$m:ty] $($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                // SAFETY: the importer's arguments, as the standard defines
                // them; the layer checks what can be checked.
                unsafe { $crate::ffi::$name::<$m>($($arg),*) }
            }
        )*
    };
}

/// Exports the 75 FMI 3.0 functions for the model type `$m` (each a one-line
/// call into this module, generated from [`fmi3_functions!`](crate::fmi3_functions)),
/// and one function outside the standard that gives the packager the unit's
/// 3.0 `modelDescription.xml`. Use it once, in the unit's cdylib crate,
/// beside `fmi2_slave::export_fmi2!`: the 2.0 and 3.0 symbol names differ,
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
            $crate::fmi3_functions!($crate::__fmi3_exports, $m);

            /// Not part of FMI: the unit's FMI 3.0 modelDescription.xml, as
            /// the packager writes it.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3slaveModelDescription() -> *const ::std::ffi::c_char {
                $crate::ffi::text::<$m>()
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
        let h = include_str!("../c/fmi3FunctionTypes.h");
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
