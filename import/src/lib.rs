//! A minimal FMI 2.0 Co-Simulation importer: loads a unit's shared library with
//! `dlopen` and calls its 34 functions as any importer would. For tests,
//! benchmarks and the workspace's tools; all its unsafe code is here.
//!
//! Messages the unit logs are collected per instance ([`Instance::messages`]).
#![allow(non_snake_case)]

use fmi_export::fmi2::types::*;
use libloading::Library;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// Why a unit's library cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The library does not load.
    #[error("cannot load {}: {source}", path.display())]
    Library {
        /// Its file.
        path: std::path::PathBuf,
        /// The loader's reason.
        source: libloading::Error,
    },
    /// A function of the standard is missing.
    #[error("missing symbol {name}: {source}")]
    Symbol {
        /// The function.
        name: &'static str,
        /// The loader's reason.
        source: libloading::Error,
    },
}

macro_rules! api {
    ([] $($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        /// The unit's functions, resolved once.
        #[allow(missing_docs)]
        pub struct Api { $(pub $name: unsafe extern "C" fn($($ty),*) -> $ret,)* pub _lib: Option<Library> }
        impl Api {
            fn load(lib: Library) -> Result<Self, LoadError> {
                // SAFETY: each symbol is looked up by its standard name and
                // given the standard's prototype.
                unsafe {
                    Ok(Api {
                        $($name: *lib.get::<unsafe extern "C" fn($($ty),*) -> $ret>(concat!(stringify!($name), "\0").as_bytes())
                            .map_err(|source| LoadError::Symbol { name: stringify!($name), source })?,)*
                        _lib: Some(lib),
                    })
                }
            }
        }
        /// The names of the functions an FMI 2.0 Co-Simulation unit must export.
        pub const FUNCTIONS: &[&str] = &[$(stringify!($name)),*];
    };
}

// The table of the 34 functions, from the layer's one list of prototypes.
fmi_export::fmi2_functions!(api);

#[doc(hidden)]
pub use fmi_export::fmi2_functions;

/// The [`Api`] of a unit crate linked into this process (its rlib), by path:
/// `fmi2_import::in_process!(rocket_guidance_fmu)`. The field types check the
/// crate's exports against this importer's prototypes at compile time.
#[macro_export]
macro_rules! in_process {
    ($k:ident) => {{
        mod __in_process {
            $crate::fmi2_functions!($crate::__in_process, $k);
        }
        __in_process::api()
    }};
}

#[doc(hidden)]
#[macro_export]
macro_rules! __in_process {
    ([$k:ident] $($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        pub fn api() -> $crate::Api {
            $crate::Api { $($name: $k::$name,)* _lib: None }
        }
    };
}

/// A loaded unit.
pub struct Fmu {
    /// The raw functions.
    pub api: Api,
}

// SAFETY: the unit's functions are reentrant across instances
// (canBeInstantiatedOnlyOncePerProcess="false"); the table is read-only.
unsafe impl Send for Fmu {}
// SAFETY: as above.
unsafe impl Sync for Fmu {}

/// One logged message: (status, category, text).
pub type Message = (fmi2Status, String, String);

/// What the logger callback collects into.
struct Sink {
    messages: Mutex<Vec<Message>>,
}

unsafe extern "C" {
    /// The C logger (import/c/logger.c): formats with vsnprintf, then calls
    /// [`fmi2_host_sink`].
    fn fmi2_host_logger(
        env: fmi2ComponentEnvironment,
        name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// Receives each formatted message from the C logger.
#[unsafe(no_mangle)]
extern "C" fn fmi2_host_sink(
    env: *mut c_void,
    _name: *const c_char,
    status: i32,
    category: *const c_char,
    text: *const c_char,
) {
    if env.is_null() || text.is_null() {
        return;
    }
    // SAFETY: env is the Sink this importer registered; the strings are C strings.
    let (sink, text, cat) = unsafe {
        (
            &*(env as *const Sink),
            CStr::from_ptr(text).to_string_lossy().into_owned(),
            if category.is_null() {
                String::new()
            } else {
                CStr::from_ptr(category).to_string_lossy().into_owned()
            },
        )
    };
    let status = match status {
        0 => fmi2Status::fmi2OK,
        1 => fmi2Status::fmi2Warning,
        2 => fmi2Status::fmi2Discard,
        3 => fmi2Status::fmi2Error,
        4 => fmi2Status::fmi2Fatal,
        _ => fmi2Status::fmi2Pending,
    };
    if let Ok(mut m) = sink.messages.lock() {
        m.push((status, cat, text));
    }
}

/// A snapshot handed out by the unit (fmi2FMUstate); give it back with
/// [`Instance::free_state`].
#[derive(Debug)]
pub struct FmuState(pub fmi2FMUstate);

/// An instance of a loaded unit.
pub struct Instance {
    fmu: Arc<Fmu>,
    /// The raw component pointer (for misuse tests).
    pub c: fmi2Component,
    sink: Box<Sink>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

// SAFETY: the standard lets an instance be used from one thread at a time,
// any thread; `&mut`-free sharing is not offered (no Sync).
unsafe impl Send for Instance {}

impl Fmu {
    /// Loads the shared library at `path`.
    pub fn load(path: &Path) -> Result<Arc<Fmu>, LoadError> {
        // SAFETY: loading a unit's library runs its initializers; ours has none.
        let lib = unsafe { Library::new(path) }.map_err(|source| LoadError::Library {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(Arc::new(Fmu {
            api: Api::load(lib)?,
        }))
    }

    /// A unit linked into this process: `api` holds its functions (see
    /// [`in_process!`]), no library is loaded.
    pub fn from_api(api: Api) -> Arc<Fmu> {
        Arc::new(Fmu { api })
    }

    /// fmi2Instantiate as a Co-Simulation slave, with a collecting logger.
    pub fn instantiate(
        self: &Arc<Self>,
        name: &str,
        guid: &str,
        resources_uri: Option<&str>,
        logging_on: bool,
    ) -> Result<Instance, Vec<Message>> {
        let sink = Box::new(Sink {
            messages: Mutex::new(Vec::new()),
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi2_host_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*sink as *const Sink as *mut c_void,
        });
        let name_c = CString::new(name).unwrap();
        let guid_c = CString::new(guid).unwrap();
        let res_c = resources_uri.map(|r| CString::new(r).unwrap());
        // SAFETY: all pointers are valid for the call; the callbacks and the
        // sink live as long as the instance.
        let c = unsafe {
            (self.api.fmi2Instantiate)(
                name_c.as_ptr(),
                FMI2_COSIMULATION,
                guid_c.as_ptr(),
                res_c.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                FMI2_FALSE,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            return Err(sink.messages.lock().unwrap().clone());
        }
        Ok(Instance {
            fmu: self.clone(),
            c,
            sink,
            _callbacks: callbacks,
        })
    }
}

/// A file URI for a directory, percent-encoding what needs it.
pub fn file_uri(dir: &Path) -> String {
    let mut s = String::from("file://");
    for b in dir.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

impl Instance {
    /// The functions.
    pub fn api(&self) -> &Api {
        &self.fmu.api
    }

    /// Messages logged so far (drained).
    pub fn messages(&self) -> Vec<Message> {
        std::mem::take(&mut *self.sink.messages.lock().unwrap())
    }

    /// setupExperiment + enter + exit initialization.
    pub fn initialize(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        let a = self.api();
        // SAFETY: c is a live instance of this unit.
        unsafe {
            let s1 = (a.fmi2SetupExperiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            );
            if s1 != fmi2Status::fmi2OK {
                return s1;
            }
            let s2 = (a.fmi2EnterInitializationMode)(self.c);
            if s2 != fmi2Status::fmi2OK {
                return s2;
            }
            (a.fmi2ExitInitializationMode)(self.c)
        }
    }

    /// fmi2GetReal.
    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut v = vec![0.0; vrs.len()];
        // SAFETY: arrays of the given length.
        let s =
            unsafe { (self.api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        if s == fmi2Status::fmi2OK {
            Ok(v)
        } else {
            Err(s)
        }
    }

    /// fmi2GetInteger.
    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi2Status> {
        let mut v = vec![0; vrs.len()];
        // SAFETY: arrays of the given length.
        let s =
            unsafe { (self.api().fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        if s == fmi2Status::fmi2OK {
            Ok(v)
        } else {
            Err(s)
        }
    }

    /// fmi2GetString.
    pub fn get_string(&self, vrs: &[u32]) -> Result<Vec<String>, fmi2Status> {
        let mut v = vec![std::ptr::null(); vrs.len()];
        // SAFETY: arrays of the given length; the returned strings are read at once.
        let s =
            unsafe { (self.api().fmi2GetString)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        if s != fmi2Status::fmi2OK {
            return Err(s);
        }
        Ok(v.iter()
            // SAFETY: the unit returned NUL-terminated strings, valid until its next call.
            .map(|p| unsafe { CStr::from_ptr(*p) }.to_string_lossy().into_owned())
            .collect())
    }

    /// fmi2SetReal.
    pub fn set_real(&self, vrs: &[u32], v: &[f64]) -> fmi2Status {
        // SAFETY: arrays of the given length.
        unsafe {
            (self.api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len().min(v.len()), v.as_ptr())
        }
    }

    /// fmi2SetInteger.
    pub fn set_integer(&self, vrs: &[u32], v: &[i32]) -> fmi2Status {
        // SAFETY: arrays of the given length.
        unsafe {
            (self.api().fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len().min(v.len()), v.as_ptr())
        }
    }

    /// fmi2SetString.
    pub fn set_string(&self, vrs: &[u32], v: &[&str]) -> fmi2Status {
        let cs: Vec<CString> = v.iter().map(|s| CString::new(*s).unwrap()).collect();
        let ps: Vec<fmi2String> = cs.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: arrays of the given length, strings alive for the call.
        unsafe {
            (self.api().fmi2SetString)(self.c, vrs.as_ptr(), vrs.len().min(ps.len()), ps.as_ptr())
        }
    }

    /// fmi2GetRealOutputDerivatives of (vr, order) pairs.
    pub fn get_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
    ) -> Result<Vec<f64>, fmi2Status> {
        let n = vrs.len().min(orders.len());
        let mut v = vec![0.0; n];
        // SAFETY: arrays of (at least) n elements.
        let s = unsafe {
            (self.api().fmi2GetRealOutputDerivatives)(
                self.c,
                vrs.as_ptr(),
                n,
                orders.as_ptr(),
                v.as_mut_ptr(),
            )
        };
        if s == fmi2Status::fmi2OK {
            Ok(v)
        } else {
            Err(s)
        }
    }

    /// fmi2SetRealInputDerivatives of (vr, order, value) triples.
    pub fn set_input_derivatives(&self, vrs: &[u32], orders: &[i32], v: &[f64]) -> fmi2Status {
        let n = vrs.len().min(orders.len()).min(v.len());
        // SAFETY: arrays of (at least) n elements.
        unsafe {
            (self.api().fmi2SetRealInputDerivatives)(
                self.c,
                vrs.as_ptr(),
                n,
                orders.as_ptr(),
                v.as_ptr(),
            )
        }
    }

    /// fmi2DoStep.
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: c is a live instance.
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, FMI2_TRUE) }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> Result<f64, fmi2Status> {
        let mut v = f64::NAN;
        // SAFETY: c is a live instance; v is writable.
        let s =
            unsafe { (self.api().fmi2GetRealStatus)(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut v) };
        if s == fmi2Status::fmi2OK {
            Ok(v)
        } else {
            Err(s)
        }
    }

    /// fmi2GetFMUstate into a new snapshot.
    pub fn get_state(&self) -> Result<FmuState, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: c is live; s is writable.
        let st = unsafe { (self.api().fmi2GetFMUstate)(self.c, &mut s) };
        if st == fmi2Status::fmi2OK {
            Ok(FmuState(s))
        } else {
            Err(st)
        }
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&self, s: &FmuState) -> fmi2Status {
        // SAFETY: s came from this unit.
        unsafe { (self.api().fmi2SetFMUstate)(self.c, s.0) }
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&self, mut s: FmuState) -> fmi2Status {
        // SAFETY: s came from this unit.
        unsafe { (self.api().fmi2FreeFMUstate)(self.c, &mut s.0) }
    }

    /// Serializes a snapshot.
    pub fn serialize(&self, s: &FmuState) -> Result<Vec<u8>, fmi2Status> {
        let s = s.0;
        let mut n = 0usize;
        // SAFETY: s came from this unit; buffers sized as the unit says.
        unsafe {
            let st = (self.api().fmi2SerializedFMUstateSize)(self.c, s, &mut n);
            if st != fmi2Status::fmi2OK {
                return Err(st);
            }
            let mut b = vec![0u8; n];
            let st =
                (self.api().fmi2SerializeFMUstate)(self.c, s, b.as_mut_ptr() as *mut fmi2Byte, n);
            if st != fmi2Status::fmi2OK {
                return Err(st);
            }
            Ok(b)
        }
    }

    /// Deserializes bytes into a new snapshot.
    pub fn deserialize(&self, b: &[u8]) -> Result<FmuState, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: b is readable; s writable.
        let st = unsafe {
            (self.api().fmi2DeSerializeFMUstate)(
                self.c,
                b.as_ptr() as *const fmi2Byte,
                b.len(),
                &mut s,
            )
        };
        if st == fmi2Status::fmi2OK {
            Ok(FmuState(s))
        } else {
            Err(st)
        }
    }

    /// fmi2Terminate.
    pub fn terminate(&self) -> fmi2Status {
        // SAFETY: c is live.
        unsafe { (self.api().fmi2Terminate)(self.c) }
    }

    /// fmi2Reset.
    pub fn reset(&self) -> fmi2Status {
        // SAFETY: c is live.
        unsafe { (self.api().fmi2Reset)(self.c) }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: c is live and freed once.
        unsafe { (self.fmu.api.fmi2FreeInstance)(self.c) }
    }
}
