//! The C entry points of both versions, [`fmi2`] (34 functions) and
//! [`fmi3`] (75), and what they share, generic over the [`Version`]: the
//! instance box and its cookie, the panic guard with the state machine's
//! check, C arrays and strings into slices (NULL refused with a logged
//! reason), the snapshot boxes and the state functions. This folder is the
//! only unsafe code of the crate.
//!
//! Ownership: the instance is a `Box<Boxed>` handed to the importer as
//! `fmi2Component`/`fmi3Instance` and freed by FreeInstance; snapshots are
//! boxes handed out by GetFMUState/DeserializeFMUState and freed by
//! FreeFMUState. Strings returned by GetString live until the next call on
//! the same instance. NULL instance pointers are refused with the version's
//! error status (nothing can be logged without an instance). A panic is
//! caught, reported as fatal, and leaves only FreeInstance.

pub mod fmi2;
pub mod fmi3;

use crate::instance::{Data, Instance, Version, deserialize, serialize};
use fmi_unit::Model;
use fmi_unit::description::LOG_ERROR;
use fmi_unit::machine::Machine;
use fmi_unit::model::{Log, Status};
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// `fmi2Component` and `fmi3Instance`, `fmi2FMUstate` and `fmi3FMUState`.
type Handle = *mut c_void;

/// The cookie of a live instance box of version `V`: its snapshot magic
/// with `INST` for `SNAP` ("FMI2INST", "FMI3INST").
fn cookie<V: Version>() -> u64 {
    let m = V::MAGIC;
    u64::from_be_bytes([m[0], m[1], m[2], m[3], b'I', b'N', b'S', b'T'])
}

/// The cookie of a live snapshot box: the snapshot magic ("FMI2SNAP").
fn snap_cookie<V: Version>() -> u64 {
    u64::from_be_bytes(*V::MAGIC)
}

/// The box behind the instance pointer (the cookie first: it is what a
/// pointer of another kind is told by).
#[repr(C)]
struct Boxed<V: Version, M: Model> {
    cookie: u64,
    inst: Instance<V, M>,
}

/// The box behind a snapshot pointer (the cookie first, as above).
#[repr(C)]
struct Snapshot<V: Version, M: Model> {
    cookie: u64,
    data: Data<V::State, M>,
    /// The serialized form, made on first request.
    bytes: Option<Vec<u8>>,
}

/// Boxes a new instance for the importer.
fn into_handle<V: Version, M: Model>(inst: Instance<V, M>) -> Handle {
    Box::into_raw(Box::new(Boxed {
        cookie: cookie::<V>(),
        inst,
    })) as Handle
}

/// The instance behind `c`, if it is one of ours and not freed.
///
/// # Safety
/// `c` is NULL or a pointer this unit returned from instantiation (the
/// standard's contract); the cookie catches some violations of that (a
/// stale or foreign pointer), not all.
unsafe fn get<'a, V: Version, M: Model>(c: Handle) -> Option<&'a mut Instance<V, M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: see the function's contract.
    let b = unsafe { &mut *(c as *mut Boxed<V, M>) };
    (b.cookie == cookie::<V>()).then_some(&mut b.inst)
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The common opening of every function with an instance: the pointer, the
/// state machine (`mask`: the states `func` is allowed in; 0, not
/// provided), the panic guard.
fn guard<V: Version, M: Model>(
    c: Handle,
    func: &'static str,
    mask: u16,
    body: impl FnOnce(&mut Instance<V, M>) -> V::Status,
) -> V::Status {
    // SAFETY: `c` is the importer's instance argument (see `get`).
    let Some(inst) = (unsafe { get::<V, M>(c) }) else {
        return V::Status::from(Status::Error);
    };
    let s = inst.data.state;
    if s == <V::State as Machine>::FATAL {
        return inst.error(
            func,
            format!(
                "the instance failed fatally before; only {} is allowed",
                V::FREE_INSTANCE
            ),
        );
    }
    if mask == 0 {
        return inst.error(func, format!("not provided ({})", V::not_provided(func)));
    }
    if mask & s.bit() == 0 {
        let states = <V::State as Machine>::allowed_states(func).join(", ");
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
            if let Some(inst) = unsafe { get::<V, M>(c) } {
                inst.data.state = <V::State as Machine>::FATAL;
                inst.log().log(
                    Status::Fatal,
                    LOG_ERROR,
                    &format!(
                        "{func}: internal error (panic: {}); the instance is unusable",
                        panic_message(&*p)
                    ),
                );
            }
            V::Status::from(Status::Fatal)
        }
    }
}

/// The function's name and its mask from the version's state table, at
/// compile time (a name not in the table fails to compile).
macro_rules! entry {
    ($state:path, $func:expr) => {
        ($func, const { $state($func) })
    };
}
pub(crate) use entry;

/// The value of a `Result<_, Status>`, or return the status.
macro_rules! tri {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(s) => return s,
        }
    };
}
pub(crate) use tri;

/// A slice from a C array, or a logged refusal for NULL with n > 0.
///
/// # Safety
/// A non-NULL `p` points to `n` elements that outlive the call.
unsafe fn slice<'a, V: Version, T>(
    inst: &Instance<V, impl Model>,
    func: &str,
    what: &str,
    p: *const T,
    n: usize,
) -> Result<&'a [T], V::Status> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(inst.error(
            func,
            format!("{what} is NULL with {} = {n}", V::ARRAY_LENGTH),
        ));
    }
    // SAFETY: the importer passes an array of n elements (the standard's contract).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A writable slice from a C array, or a logged refusal for NULL with n > 0.
///
/// # Safety
/// A non-NULL `p` points to `n` writable elements that outlive the call.
unsafe fn slice_mut<'a, V: Version, T>(
    inst: &Instance<V, impl Model>,
    func: &str,
    what: &str,
    p: *mut T,
    n: usize,
) -> Result<&'a mut [T], V::Status> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(inst.error(
            func,
            format!("{what} is NULL with {} = {n}", V::ARRAY_LENGTH),
        ));
    }
    // SAFETY: as above, writable.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// C strings as UTF-8, or a logged refusal naming the bad element.
///
/// # Safety
/// Each non-NULL pointer is a NUL-terminated C string that outlives the call.
unsafe fn strings<'a, V: Version>(
    inst: &Instance<V, impl Model>,
    func: &str,
    what: &str,
    ptrs: &[*const c_char],
) -> Result<Vec<&'a str>, V::Status> {
    let mut out = Vec::with_capacity(ptrs.len());
    for (i, p) in ptrs.iter().enumerate() {
        if p.is_null() {
            return Err(inst.error(func, format!("{what}[{i}] is NULL")));
        }
        // SAFETY: see the function's contract.
        match unsafe { CStr::from_ptr(*p) }.to_str() {
            Ok(s) => out.push(s),
            Err(_) => return Err(inst.error(func, format!("{what}[{i}] is not UTF-8"))),
        }
    }
    Ok(out)
}

/// Writes `v` through the importer's pointer, or refuses NULL.
///
/// # Safety
/// A non-NULL `p` points to the importer's variable of type `T`.
unsafe fn write<V: Version, T>(
    inst: &Instance<V, impl Model>,
    func: &str,
    what: &str,
    p: *mut T,
    v: T,
) -> V::Status {
    if p.is_null() {
        return inst.error(func, format!("{what} is NULL"));
    }
    // SAFETY: see the function's contract.
    unsafe { *p = v };
    inst.ok()
}

/// SetDebugLogging: the importer's array of `n` category names.
///
/// # Safety
/// The standard's arguments.
unsafe fn set_debug_logging<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: the importer's array of n C strings.
        let cats = tri!(unsafe { slice(inst, func, "categories[]", categories, n) });
        // SAFETY: as above.
        let names = tri!(unsafe { strings(inst, func, "categories", cats) });
        inst.set_debug_logging(on, &names)
    })
}

/// FreeInstance (`refuse`: the version's reason not to, in this state).
///
/// # Safety
/// `c` is NULL or an instance of this unit.
unsafe fn free_instance<V: Version, M: Model>(
    c: Handle,
    refuse: impl FnOnce(&Instance<V, M>) -> Option<&'static str>,
) {
    // SAFETY: see `get`.
    let Some(inst) = (unsafe { get::<V, M>(c) }) else {
        return;
    };
    if let Some(why) = refuse(inst) {
        inst.error(V::FREE_INSTANCE, why);
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: checked above: our box, not yet freed; the cookie is cleared
        // so that a second free of the same pointer is refused.
        let mut b = unsafe { Box::from_raw(c as *mut Boxed<V, M>) };
        b.cookie = 0;
        drop(b);
    });
}

/// The snapshot behind `s`, or a logged refusal.
///
/// # Safety
/// A non-NULL `s` is a state this unit handed out and has not freed (the
/// standard's contract); the cookie checks what it can.
unsafe fn snapshot<'a, V: Version, M: Model>(
    inst: &Instance<V, M>,
    func: &str,
    s: Handle,
) -> Result<&'a mut Snapshot<V, M>, V::Status> {
    if s.is_null() {
        return Err(inst.error(func, format!("{} is NULL", V::FMU_STATE)));
    }
    // SAFETY: see the function's contract.
    let snap = unsafe { &mut *(s as *mut Snapshot<V, M>) };
    if snap.cookie != snap_cookie::<V>() {
        return Err(inst.error(
            func,
            format!(
                "{} is not a state of this unit (or was freed)",
                V::FMU_STATE
            ),
        ));
    }
    Ok(snap)
}

/// Stores `data` into the importer's slot: a new box if it is NULL, the
/// same box overwritten if it holds one of ours.
///
/// # Safety
/// A non-NULL `slot` points to the importer's state variable, which is NULL
/// or a state of this unit.
unsafe fn store<V: Version, M: Model>(
    inst: &Instance<V, M>,
    func: &str,
    slot: *mut Handle,
    data: Data<V::State, M>,
    bytes: Option<Vec<u8>>,
) -> V::Status {
    if slot.is_null() {
        return inst.error(func, format!("{} is NULL", V::FMU_STATE));
    }
    // SAFETY: see the function's contract.
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(Snapshot::<V, M> {
            cookie: snap_cookie::<V>(),
            data,
            bytes,
        })) as Handle;
    } else {
        // SAFETY: a state the importer got from this unit.
        let snap = tri!(unsafe { snapshot::<V, M>(inst, func, *slot) });
        snap.data = data;
        snap.bytes = bytes;
    }
    inst.ok()
}

/// The exports of one model type in one version, from the version's list
/// of prototypes (`fmi2_functions!`, `fmi3_functions!`; used by
/// `export_fmi2!` and `export_fmi3!`): each symbol a one-line call into
/// `ffi::<version>`.
#[doc(hidden)]
#[macro_export]
macro_rules! __exports {
    ([$version:ident, $m:ty] $($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                // SAFETY: the importer's arguments, as the standard defines
                // them; the layer checks what can be checked.
                unsafe { $crate::ffi::$version::$name::<$m>($($arg),*) }
            }
        )*
    };
}

/// The functions of a version that take only the instance, each a call
/// of one method of it under the guard: `name => method;`.
macro_rules! instance_functions {
    ($v:ty, $mask_of:path, $inst:ty, $status:ty: $($name:ident => $method:ident;)*) => {
        $(
            pub unsafe fn $name<M: Model>(c: $inst) -> $status {
                let (f, mask) = super::entry!($mask_of, stringify!($name));
                super::guard::<$v, M>(c, f, mask, |inst| inst.$method())
            }
        )*
    };
}
pub(crate) use instance_functions;

/// The six state functions of a version, under its names and with its C
/// types: GetFMUState, SetFMUState, FreeFMUState, SerializedFMUStateSize,
/// SerializeFMUState, DeserializeFMUState (used in `ffi::fmi2` and
/// `ffi::fmi3`).
macro_rules! state_functions {
    (
        $v:ty, $mask_of:path, $inst:ty, $state:ty, $byte:ty, $status:ty:
        $get:ident, $set:ident, $free:ident, $size:ident, $ser:ident, $de:ident
    ) => {
        pub unsafe fn $get<M: Model>(c: $inst, s: *mut $state) -> $status {
            let f = super::entry!($mask_of, stringify!($get));
            // SAFETY: the importer's arguments, checked inside.
            unsafe { super::get_state::<$v, M>(c, f, s) }
        }

        pub unsafe fn $set<M: Model>(c: $inst, s: $state) -> $status {
            let f = super::entry!($mask_of, stringify!($set));
            // SAFETY: the importer's arguments, checked inside.
            unsafe { super::set_state::<$v, M>(c, f, s) }
        }

        pub unsafe fn $free<M: Model>(c: $inst, s: *mut $state) -> $status {
            let f = super::entry!($mask_of, stringify!($free));
            // SAFETY: the importer's arguments, checked inside.
            unsafe { super::free_state::<$v, M>(c, f, s) }
        }

        pub unsafe fn $size<M: Model>(c: $inst, s: $state, size: *mut usize) -> $status {
            let f = super::entry!($mask_of, stringify!($size));
            // SAFETY: the importer's arguments, checked inside.
            unsafe { super::serialized_size::<$v, M>(c, f, s, size) }
        }

        pub unsafe fn $ser<M: Model>(c: $inst, s: $state, out: *mut $byte, size: usize) -> $status {
            let f = super::entry!($mask_of, stringify!($ser));
            // SAFETY: the importer's arguments, checked inside (the bytes
            // are the standard's char or uint8: one byte each).
            unsafe { super::serialize_state::<$v, M>(c, f, s, out as *mut u8, size) }
        }

        pub unsafe fn $de<M: Model>(
            c: $inst,
            bytes: *const $byte,
            size: usize,
            s: *mut $state,
        ) -> $status {
            let f = super::entry!($mask_of, stringify!($de));
            // SAFETY: as above.
            unsafe { super::deserialize_state::<$v, M>(c, f, bytes as *const u8, size, s) }
        }
    };
}
pub(crate) use state_functions;

/// GetFMUState.
///
/// # Safety
/// The standard's arguments.
unsafe fn get_state<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    s: *mut Handle,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: the importer's slot, checked inside.
        unsafe { store(inst, func, s, inst.snapshot(), None) }
    })
}

/// SetFMUState.
///
/// # Safety
/// The standard's arguments.
unsafe fn set_state<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    s: Handle,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<V, M>(inst, func, s) });
        inst.restore(&snap.data)
    })
}

/// FreeFMUState: frees the state and clears the importer's slot.
///
/// # Safety
/// The standard's arguments.
unsafe fn free_state<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    s: *mut Handle,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        if s.is_null() {
            return inst.error(func, format!("{} is NULL", V::FMU_STATE));
        }
        // SAFETY: s points to the importer's state variable.
        let slot = unsafe { &mut *s };
        if slot.is_null() {
            return inst.ok();
        }
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<V, M>(inst, func, *slot) });
        snap.cookie = 0;
        // SAFETY: our box, checked above, freed once: the slot is cleared.
        drop(unsafe { Box::from_raw(*slot as *mut Snapshot<V, M>) });
        *slot = std::ptr::null_mut();
        inst.ok()
    })
}

/// SerializedFMUStateSize.
///
/// # Safety
/// The standard's arguments.
unsafe fn serialized_size<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    s: Handle,
    size: *mut usize,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<V, M>(inst, func, s) });
        let n = snap
            .bytes
            .get_or_insert_with(|| serialize::<V, M>(&snap.data))
            .len();
        // SAFETY: size points to the importer's size_t, checked inside.
        unsafe { write(inst, func, "size", size, n) }
    })
}

/// SerializeFMUState into the importer's buffer of `size` bytes.
///
/// # Safety
/// The standard's arguments.
unsafe fn serialize_state<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    s: Handle,
    out: *mut u8,
    size: usize,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: a state the importer got from this unit, checked inside.
        let snap = tri!(unsafe { snapshot::<V, M>(inst, func, s) });
        let bytes = snap
            .bytes
            .get_or_insert_with(|| serialize::<V, M>(&snap.data));
        if size != bytes.len() {
            let n = bytes.len();
            return inst.error(
                func,
                format!(
                    "size = {size}, but the state takes {n} bytes (see {})",
                    V::SERIALIZED_SIZE
                ),
            );
        }
        // SAFETY: the importer's buffer of `size` bytes.
        let dst = tri!(unsafe { slice_mut(inst, func, "serializedState[]", out, size) });
        dst.copy_from_slice(bytes);
        inst.ok()
    })
}

/// DeserializeFMUState from the importer's `size` bytes into its slot.
///
/// # Safety
/// The standard's arguments.
unsafe fn deserialize_state<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    bytes: *const u8,
    size: usize,
    s: *mut Handle,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        if s.is_null() {
            return inst.error(func, format!("{} is NULL", V::FMU_STATE));
        }
        // SAFETY: the importer passes `size` readable bytes.
        let b = tri!(unsafe { slice(inst, func, "serializedState[]", bytes, size) });
        let data = match deserialize::<V, M>(b) {
            Ok(d) => d,
            Err(e) => return inst.error(func, format!("refused: {e}")),
        };
        // SAFETY: the importer's slot, checked inside.
        unsafe { store(inst, func, s, data, Some(b.to_vec())) }
    })
}

/// GetOutputDerivatives: the arrays, then the version's checks and writes.
///
/// # Safety
/// The standard's arguments: `n` value references and orders, `n_values`
/// values.
#[allow(clippy::too_many_arguments)]
unsafe fn output_derivatives<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    vr: *const u32,
    n: usize,
    order: *const i32,
    value: *mut f64,
    n_values: usize,
    get: impl FnOnce(&Instance<V, M>, &[u32], &[i32], &mut [f64]) -> V::Status,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays of n elements (n_values for values).
        let vrs = tri!(unsafe { slice(inst, func, V::VR_ARRAY, vr, n) });
        // SAFETY: as above.
        let orders = tri!(unsafe { slice(inst, func, V::ORDER_ARRAY, order, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, func, V::VALUE_ARRAY, value, n_values) });
        get(inst, vrs, orders, out)
    })
}

/// A getter: the value references and the output buffer, then `get`.
///
/// # Safety
/// The standard's arguments: `n` value references, `n_values` values.
unsafe fn getter<V: Version, M: Model, T>(
    c: Handle,
    (func, mask): (&'static str, u16),
    vr: *const u32,
    n: usize,
    value: *mut T,
    n_values: usize,
    get: impl FnOnce(&mut Instance<V, M>, &'static str, &[u32], &mut [T]) -> V::Status,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, func, V::VR_ARRAY, vr, n) });
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, func, V::VALUE_ARRAY, value, n_values) });
        get(inst, func, vrs, out)
    })
}

/// A setter: the value references and the values, then `set`.
///
/// # Safety
/// The standard's arguments: `n` value references, `n_values` values.
unsafe fn setter<V: Version, M: Model, T>(
    c: Handle,
    (func, mask): (&'static str, u16),
    vr: *const u32,
    n: usize,
    value: *const T,
    n_values: usize,
    set: impl FnOnce(&mut Instance<V, M>, &'static str, &[u32], &[T]) -> V::Status,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, func, V::VR_ARRAY, vr, n) });
        // SAFETY: as above.
        let values = tri!(unsafe { slice(inst, func, V::VALUE_ARRAY, value, n_values) });
        set(inst, func, vrs, values)
    })
}

/// A string setter: the value references and the strings, then `set`.
///
/// # Safety
/// The standard's arguments: `n` value references, `n_values` C strings.
unsafe fn string_setter<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    vr: *const u32,
    n: usize,
    value: *const *const c_char,
    n_values: usize,
    set: impl FnOnce(&mut Instance<V, M>, &'static str, &[u32], &[&str]) -> V::Status,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, func, V::VR_ARRAY, vr, n) });
        // SAFETY: as above.
        let ptrs = tri!(unsafe { slice(inst, func, V::VALUE_ARRAY, value, n_values) });
        // SAFETY: as above.
        let strs = tri!(unsafe { strings(inst, func, V::VALUES, ptrs) });
        set(inst, func, vrs, &strs)
    })
}

/// A string getter: the pointers the instance keeps until the next call,
/// into the importer's array.
///
/// # Safety
/// The standard's arguments: `n` value references, `n_values` pointers.
unsafe fn string_getter<V: Version, M: Model>(
    c: Handle,
    (func, mask): (&'static str, u16),
    vr: *const u32,
    n: usize,
    value: *mut *const c_char,
    n_values: usize,
    get: impl FnOnce(&mut Instance<V, M>, &'static str, &[u32]) -> Result<Vec<*const c_char>, V::Status>,
) -> V::Status {
    guard::<V, M>(c, func, mask, |inst| {
        // SAFETY: the importer's arrays.
        let vrs = tri!(unsafe { slice(inst, func, V::VR_ARRAY, vr, n) });
        let ptrs = tri!(get(inst, func, vrs));
        // SAFETY: as above, writable.
        let out = tri!(unsafe { slice_mut(inst, func, V::VALUE_ARRAY, value, n_values) });
        out.copy_from_slice(&ptrs);
        inst.ok()
    })
}

/// The unit's texts for the packager (modelDescription.xml and the
/// documentation), each a C string made once per binary.
fn text(
    cell: &'static std::sync::OnceLock<std::ffi::CString>,
    make: impl FnOnce() -> String,
) -> *const c_char {
    cell.get_or_init(|| std::ffi::CString::new(make()).unwrap_or_default())
        .as_ptr()
}
