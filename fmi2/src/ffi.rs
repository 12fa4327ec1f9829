//! The 34 FMI 2.0 Co-Simulation entry points, generic over the [`Model`], and
//! the only unsafe code of the layer. Every function opens the same way (check
//! the instance pointer and its cookie, check the state machine, catch any
//! panic, turn the C arguments into Rust values, refusing NULL arrays with a
//! logged reason) and then calls the safe rules of [`crate::cosim`] and
//! [`crate::instance`].
//!
//! A unit exports them with [`export_fmi2!`](crate::export_fmi2), which
//! generates the 34 `extern "C"` symbols from the one list of their
//! prototypes, [`fmi2_functions!`](crate::fmi2_functions) (the importer in
//! `host/` builds its function table from the same list).
//!
//! Ownership: the instance is a `Box<Instance>` handed to the importer as
//! `fmi2Component` and freed by `fmi2FreeInstance`; snapshots are boxes handed
//! out by `fmi2GetFMUstate`/`fmi2DeSerializeFMUstate` and freed by
//! `fmi2FreeFMUstate`. Strings returned by `fmi2GetString` live until the next
//! call on the same instance. NULL instance pointers are refused with
//! `fmi2Error` (nothing can be logged without an instance). A panic is caught,
//! reported as `fmi2Fatal`, and leaves only fmi2FreeInstance.
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use crate::description::{BaseType, LOG_ERROR};
use crate::instance::{
    Data, Instance, Log, Logger, Model, Out, Values, c_str, deserialize, serialize,
};
use crate::state::{self, MachineState};
use crate::types::*;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

const COOKIE: u64 = 0x464d_4932_494e_5354; // "FMI2INST"
const SNAP_COOKIE: u64 = 0x464d_4932_534e_4150; // "FMI2SNAP"

/// The box behind `fmi2Component`.
pub struct Boxed<M: Model> {
    cookie: u64,
    inst: Instance<M>,
}

/// The box behind `fmi2FMUstate`.
pub struct Snapshot<M: Model> {
    cookie: u64,
    data: Data<M>,
    /// The serialized form, made on first request.
    bytes: Option<Vec<u8>>,
}

/// Calls the importer's logger, if it gave one, with `message` as the one
/// argument of the format `"%s"` (so a '%' in it is printed, not interpreted).
pub(crate) fn call_logger(
    callbacks: &fmi2CallbackFunctions,
    instance_name: &CStr,
    status: fmi2Status,
    category: &CStr,
    message: &CStr,
) {
    let Some(f) = callbacks.logger else {
        return;
    };
    // SAFETY: the logger is the importer's fmi2CallbackLogger, a C variadic
    // function, called with the format "%s" and one C string; every string
    // outlives the call.
    unsafe {
        f(
            callbacks.componentEnvironment,
            instance_name.as_ptr(),
            status,
            category.as_ptr(),
            c"%s".as_ptr(),
            message.as_ptr(),
        )
    }
}

unsafe fn get<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: a non-null fmi2Component is, by the standard, a pointer this
    // unit returned from fmi2Instantiate and has not freed; the cookie catches
    // some violations of that (a stale or foreign pointer), not all.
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
    c: fmi2Component,
    func: &'static str,
    mask: u16,
    body: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    // SAFETY: see `get`.
    let Some(inst) = (unsafe { get::<M>(c) }) else {
        return fmi2Status::fmi2Error;
    };
    let s = inst.data.state;
    if s == MachineState::Fatal {
        inst.error(
            func,
            "the instance failed fatally before; only fmi2FreeInstance is allowed",
        );
        return fmi2Status::fmi2Error;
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
            fmi2Status::fmi2Fatal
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
) -> Result<&'a [T], fmi2Status> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(inst.error(func, format!("{what} is NULL with nvr = {n}")));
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
) -> Result<&'a mut [T], fmi2Status> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(inst.error(func, format!("{what} is NULL with nvr = {n}")));
    }
    // SAFETY: as above, writable.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// C strings as UTF-8, or a logged refusal naming the bad element.
unsafe fn strings<'a>(
    inst: &Instance<impl Model>,
    func: &str,
    what: &str,
    ptrs: &[fmi2String],
) -> Result<Vec<&'a str>, fmi2Status> {
    let mut out = Vec::with_capacity(ptrs.len());
    for (i, p) in ptrs.iter().enumerate() {
        if p.is_null() {
            return Err(inst.error(func, format!("{what}[{i}] is NULL")));
        }
        // SAFETY: a non-null fmi2String is a NUL-terminated C string that
        // outlives the call.
        match c_str(unsafe { CStr::from_ptr(*p) }, &format!("{what}[{i}]")) {
            Ok(s) => out.push(s),
            Err(e) => return Err(inst.error(func, &e)),
        }
    }
    Ok(out)
}

/// Writes `v` through the importer's pointer, or refuses NULL.
unsafe fn write<T>(inst: &Instance<impl Model>, func: &str, p: *mut T, v: T) -> fmi2Status {
    if p.is_null() {
        return inst.error(func, "value is NULL");
    }
    // SAFETY: p points to the importer's variable of type T.
    unsafe { *p = v };
    fmi2Status::fmi2OK
}

macro_rules! tri {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(s) => return s,
        }
    };
}

/// The unit's modelDescription.xml (or its documentation), as a C string that
/// lives for the rest of the process. The cache is one per binary, which holds
/// one unit (`export_fmi2!` can be used once per binary: the symbol names are
/// the standard's).
pub fn text<M: Model>(documentation: bool) -> *const c_char {
    use std::sync::OnceLock;
    static XML: OnceLock<CString> = OnceLock::new();
    static DOC: OnceLock<CString> = OnceLock::new();
    let (cell, make): (_, fn(&crate::ModelInfo) -> String) = if documentation {
        (&DOC, crate::ModelInfo::documentation)
    } else {
        (&XML, crate::description::model_description)
    };
    cell.get_or_init(|| CString::new(make(M::info())).unwrap_or_default())
        .as_ptr()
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
    const F: &str = "fmi2SetDebugLogging";
    guarded!(c, "fmi2SetDebugLogging", |inst| {
        // SAFETY: the importer's array of n C strings.
        let cats = tri!(unsafe { slice(inst, F, "categories[]", categories, n) });
        // SAFETY: as above.
        let names = tri!(unsafe { strings(inst, F, "categories", cats) });
        inst.set_debug_logging(logging_on != FMI2_FALSE, &names)
    })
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
        let logger = |on| Logger::new(callbacks, &name, on, M::info());
        let checked = crate::cosim::check_instantiation::<M>(
            instance_name.is_null(),
            fmu_type,
            read(guid).as_deref(),
            read(resource_location).as_deref(),
        );
        match checked {
            Ok((resources, warnings)) => {
                let inst = Instance::<M>::new(logger(logging_on != FMI2_FALSE), resources);
                for w in warnings {
                    inst.warning("fmi2Instantiate", &w);
                }
                let b = Box::new(Boxed {
                    cookie: COOKIE,
                    inst,
                });
                Box::into_raw(b) as fmi2Component
            }
            Err(message) => {
                // Errors reach the importer whatever loggingOn says.
                Instance::<M>::new(logger(false), None).error("fmi2Instantiate", &message);
                std::ptr::null_mut()
            }
        }
    });
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    // SAFETY: see `get`.
    if unsafe { get::<M>(c) }.is_none() {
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

pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded!(c, "fmi2EnterInitializationMode", |inst| inst
        .enter_initialization())
}

pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded!(c, "fmi2ExitInitializationMode", |inst| inst
        .exit_initialization())
}

pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded!(c, "fmi2Terminate", |inst| inst.terminate())
}

pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded!(c, "fmi2Reset", |inst| inst.reset())
}

/// fmi2GetReal/Integer/Boolean: the arrays, then the safe get.
unsafe fn get_numbers<M: Model, T>(
    c: fmi2Component,
    (func, mask): (&'static str, u16),
    ty: BaseType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    wrap: impl FnOnce(&mut [T]) -> Out<'_>,
) -> fmi2Status {
    guard::<M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays of n elements.
        let vrs = tri!(unsafe { slice(inst, func, "vr[]", vr, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, func, "value[]", value, n) });
        inst.get_numbers(func, ty, vrs, wrap(out))
    })
}

pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        get_numbers::<M, f64>(
            c,
            (F, const { state::mask_of(F) }),
            BaseType::Real,
            vr,
            n,
            value,
            |s| Out::Real(s),
        )
    }
}

pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetInteger";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        get_numbers::<M, i32>(
            c,
            (F, const { state::mask_of(F) }),
            BaseType::Integer,
            vr,
            n,
            value,
            |s| Out::Integer(s),
        )
    }
}

pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBoolean";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        get_numbers::<M, i32>(
            c,
            (F, const { state::mask_of(F) }),
            BaseType::Boolean,
            vr,
            n,
            value,
            |s| Out::Boolean(s),
        )
    }
}

pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetString";
    guarded!(c, "fmi2GetString", |inst| {
        // SAFETY: the importer's arrays of n elements.
        let vrs = tri!(unsafe { slice(inst, F, "vr[]", vr, n) }).to_vec();
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, F, "value[]", value, n) });
        let ptrs = tri!(inst.get_strings(F, &vrs));
        out.copy_from_slice(&ptrs);
        fmi2Status::fmi2OK
    })
}

/// fmi2SetReal/Integer/Boolean: the arrays, then the safe set.
unsafe fn set_numbers<M: Model, T>(
    c: fmi2Component,
    (func, mask): (&'static str, u16),
    ty: BaseType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    wrap: impl FnOnce(&[T]) -> Values<'_>,
) -> fmi2Status {
    guard::<M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays of n elements.
        let vrs = tri!(unsafe { slice(inst, func, "vr[]", vr, n) });
        // SAFETY: as above.
        let vals = tri!(unsafe { slice(inst, func, "value[]", value, n) });
        inst.set(func, ty, vrs, wrap(vals))
    })
}

pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetReal";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        set_numbers::<M, f64>(
            c,
            (F, const { state::mask_of(F) }),
            BaseType::Real,
            vr,
            n,
            value,
            |s| Values::Real(s),
        )
    }
}

pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2SetInteger";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        set_numbers::<M, i32>(
            c,
            (F, const { state::mask_of(F) }),
            BaseType::Integer,
            vr,
            n,
            value,
            |s| Values::Integer(s),
        )
    }
}

pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2SetBoolean";
    // SAFETY: the importer's arguments, checked inside.
    unsafe {
        set_numbers::<M, i32>(
            c,
            (F, const { state::mask_of(F) }),
            BaseType::Boolean,
            vr,
            n,
            value,
            |s| Values::Boolean(s),
        )
    }
}

pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    guarded!(c, "fmi2SetString", |inst| {
        // SAFETY: the importer's arrays of n elements.
        let vrs = tri!(unsafe { slice(inst, F, "vr[]", vr, n) });
        // SAFETY: as above.
        let ptrs = tri!(unsafe { slice(inst, F, "value[]", value, n) });
        // SAFETY: as above.
        let strs = tri!(unsafe { strings(inst, F, "value", ptrs) });
        inst.set(F, BaseType::String, vrs, Values::String(&strs))
    })
}

unsafe fn snapshot<'a, M: Model>(
    inst: &Instance<M>,
    func: &str,
    s: fmi2FMUstate,
) -> Result<&'a mut Snapshot<M>, fmi2Status> {
    if s.is_null() {
        return Err(inst.error(func, "FMUstate is NULL"));
    }
    // SAFETY: a non-null fmi2FMUstate is one this unit handed out and has not
    // freed (the standard's contract); the cookie catches some violations.
    let snap = unsafe { &mut *(s as *mut Snapshot<M>) };
    if snap.cookie != SNAP_COOKIE {
        return Err(inst.error(func, "FMUstate is not a state of this unit (or was freed)"));
    }
    Ok(snap)
}

/// Stores `data` in the importer's slot: a new box if it is NULL, else the
/// snapshot it holds, replaced.
unsafe fn store<M: Model>(
    inst: &Instance<M>,
    func: &str,
    slot: *mut fmi2FMUstate,
    data: Data<M>,
    bytes: Option<Vec<u8>>,
) -> fmi2Status {
    if slot.is_null() {
        return inst.error(func, "FMUstate is NULL");
    }
    // SAFETY: slot points to the importer's fmi2FMUstate variable.
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(Snapshot {
            cookie: SNAP_COOKIE,
            data,
            bytes,
        })) as fmi2FMUstate;
    } else {
        // SAFETY: a state the importer got from this unit.
        let snap = tri!(unsafe { snapshot::<M>(inst, func, *slot) });
        snap.data = data;
        snap.bytes = bytes;
    }
    fmi2Status::fmi2OK
}

pub unsafe fn fmi2GetFMUstate<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    guarded!(c, "fmi2GetFMUstate", |inst| {
        // SAFETY: the importer's slot, checked inside.
        unsafe { store(inst, "fmi2GetFMUstate", s, inst.snapshot(), None) }
    })
}

pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    guarded!(c, "fmi2SetFMUstate", |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, "fmi2SetFMUstate", s) });
        inst.restore(&snap.data)
    })
}

pub unsafe fn fmi2FreeFMUstate<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    guarded!(c, "fmi2FreeFMUstate", |inst| {
        if s.is_null() {
            return inst.error(F, "FMUstate is NULL");
        }
        // SAFETY: s points to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *s };
        if slot.is_null() {
            return fmi2Status::fmi2OK;
        }
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, F, *slot) });
        snap.cookie = 0;
        // SAFETY: our box, checked above, freed once: the slot is cleared.
        drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
        *slot = std::ptr::null_mut();
        fmi2Status::fmi2OK
    })
}

pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    guarded!(c, "fmi2SerializedFMUstateSize", |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, F, s) });
        let n = snap
            .bytes
            .get_or_insert_with(|| serialize(&snap.data))
            .len();
        // SAFETY: size points to the importer's size_t, checked inside.
        unsafe { write(inst, F, size, n) }
    })
}

pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    guarded!(c, "fmi2SerializeFMUstate", |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<M>(inst, F, s) });
        let bytes = snap.bytes.get_or_insert_with(|| serialize(&snap.data));
        if size != bytes.len() {
            let n = bytes.len();
            return inst.error(
                F,
                format!(
                    "size = {size}, but the state takes {n} bytes (see fmi2SerializedFMUstateSize)"
                ),
            );
        }
        // SAFETY: the importer's buffer of `size` bytes.
        let dst = tri!(unsafe { slice_mut(inst, F, "serializedState[]", out as *mut u8, size) });
        dst.copy_from_slice(bytes);
        fmi2Status::fmi2OK
    })
}

pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    guarded!(c, "fmi2DeSerializeFMUstate", |inst| {
        if s.is_null() {
            return inst.error(F, "FMUstate is NULL");
        }
        if bytes.is_null() {
            return inst.error(F, "serializedState is NULL");
        }
        // SAFETY: the importer passes `size` readable bytes.
        let b = unsafe { std::slice::from_raw_parts(bytes as *const u8, size) };
        let data = match deserialize::<M>(b) {
            Ok(d) => d,
            Err(e) => return inst.error(F, format!("refused: {e}")),
        };
        // SAFETY: the importer's slot, checked inside.
        unsafe { store(inst, F, s, data, Some(b.to_vec())) }
    })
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
        let vrs = tri!(unsafe { slice(inst, F, "vr[]", vr, n) });
        // SAFETY: as above.
        let orders = tri!(unsafe { slice(inst, F, "order[]", order, n) });
        // SAFETY: as above.
        let values = tri!(unsafe { slice(inst, F, "value[]", value, n) });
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
    const F: &str = "fmi2GetRealOutputDerivatives";
    guarded!(c, "fmi2GetRealOutputDerivatives", |inst| {
        // SAFETY: the importer's arrays of n elements.
        let vrs = tri!(unsafe { slice(inst, F, "vr[]", vr, n) });
        // SAFETY: as above.
        let orders = tri!(unsafe { slice(inst, F, "order[]", order, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, F, "value[]", value, n) });
        inst.get_output_derivatives(F, vrs, orders, out)
    })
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
        unsafe { write(inst, F, value, v) }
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
        unsafe { write(inst, F, value, if v { FMI2_TRUE } else { FMI2_FALSE }) }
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
/// (`fmi2-host`) are generated from it.
#[macro_export]
macro_rules! fmi2_functions {
    ($callback:path $(, $($extra:tt)*)?) => {
        $callback! {
            [$($($extra)*)?]
            fmi2GetTypesPlatform() -> *const ::std::ffi::c_char;
            fmi2GetVersion() -> *const ::std::ffi::c_char;
            fmi2SetDebugLogging(c: $crate::types::fmi2Component, on: $crate::types::fmi2Boolean, n: usize, categories: *const $crate::types::fmi2String) -> $crate::types::fmi2Status;
            fmi2Instantiate(name: $crate::types::fmi2String, ty: $crate::types::fmi2Type, guid: $crate::types::fmi2String, resources: $crate::types::fmi2String, callbacks: *const $crate::types::fmi2CallbackFunctions, visible: $crate::types::fmi2Boolean, logging_on: $crate::types::fmi2Boolean) -> $crate::types::fmi2Component;
            fmi2FreeInstance(c: $crate::types::fmi2Component) -> ();
            fmi2SetupExperiment(c: $crate::types::fmi2Component, tolerance_defined: $crate::types::fmi2Boolean, tolerance: f64, start: f64, stop_defined: $crate::types::fmi2Boolean, stop: f64) -> $crate::types::fmi2Status;
            fmi2EnterInitializationMode(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status;
            fmi2ExitInitializationMode(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status;
            fmi2Terminate(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status;
            fmi2Reset(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status;
            fmi2GetReal(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *mut f64) -> $crate::types::fmi2Status;
            fmi2GetInteger(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *mut i32) -> $crate::types::fmi2Status;
            fmi2GetBoolean(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *mut i32) -> $crate::types::fmi2Status;
            fmi2GetString(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *mut $crate::types::fmi2String) -> $crate::types::fmi2Status;
            fmi2SetReal(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *const f64) -> $crate::types::fmi2Status;
            fmi2SetInteger(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *const i32) -> $crate::types::fmi2Status;
            fmi2SetBoolean(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *const i32) -> $crate::types::fmi2Status;
            fmi2SetString(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, value: *const $crate::types::fmi2String) -> $crate::types::fmi2Status;
            fmi2GetFMUstate(c: $crate::types::fmi2Component, state: *mut $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status;
            fmi2SetFMUstate(c: $crate::types::fmi2Component, state: $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status;
            fmi2FreeFMUstate(c: $crate::types::fmi2Component, state: *mut $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status;
            fmi2SerializedFMUstateSize(c: $crate::types::fmi2Component, state: $crate::types::fmi2FMUstate, size: *mut usize) -> $crate::types::fmi2Status;
            fmi2SerializeFMUstate(c: $crate::types::fmi2Component, state: $crate::types::fmi2FMUstate, bytes: *mut $crate::types::fmi2Byte, size: usize) -> $crate::types::fmi2Status;
            fmi2DeSerializeFMUstate(c: $crate::types::fmi2Component, bytes: *const $crate::types::fmi2Byte, size: usize, state: *mut $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status;
            fmi2GetDirectionalDerivative(c: $crate::types::fmi2Component, unknowns: *const $crate::types::fmi2ValueReference, n_unknowns: usize, knowns: *const $crate::types::fmi2ValueReference, n_knowns: usize, dv_known: *const f64, dv_unknown: *mut f64) -> $crate::types::fmi2Status;
            fmi2SetRealInputDerivatives(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, order: *const i32, value: *const f64) -> $crate::types::fmi2Status;
            fmi2GetRealOutputDerivatives(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, n: usize, order: *const i32, value: *mut f64) -> $crate::types::fmi2Status;
            fmi2DoStep(c: $crate::types::fmi2Component, t: f64, h: f64, no_set_prior: $crate::types::fmi2Boolean) -> $crate::types::fmi2Status;
            fmi2CancelStep(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status;
            fmi2GetStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Status) -> $crate::types::fmi2Status;
            fmi2GetRealStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut f64) -> $crate::types::fmi2Status;
            fmi2GetIntegerStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut i32) -> $crate::types::fmi2Status;
            fmi2GetBooleanStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Boolean) -> $crate::types::fmi2Status;
            fmi2GetStringStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2String) -> $crate::types::fmi2Status;
        }
    };
}

/// The exports of one model type, from [`fmi2_functions!`](crate::fmi2_functions)
/// (used by [`export_fmi2!`](crate::export_fmi2)).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_exports {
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
            $crate::fmi2_functions!($crate::__fmi2_exports, $m);

            /// Not part of FMI: the unit's modelDescription.xml, as the
            /// packager writes it (so that XML and binary cannot disagree).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2slaveModelDescription() -> *const ::std::ffi::c_char {
                $crate::ffi::text::<$m>(false)
            }
            /// Not part of FMI: the unit's documentation/index.html.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2slaveDocumentation() -> *const ::std::ffi::c_char {
                $crate::ffi::text::<$m>(true)
            }
        }
        pub use __fmi2_exports::*;
    };
}
