//! Helpers: the built cdylib, loaded as an importer would.
#![allow(dead_code)]
// The raw calls of an importer: each keeps the standard's contract (valid
// instance, arrays of the given length), which is what these tests check the
// unit against.
#![allow(clippy::undocumented_unsafe_blocks)]

use fmi2_import::{Fmu, Instance};
use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

/// The cdylib cargo built with this test binary: `cargo test` leaves it in
/// `target/<profile>/deps/`, beside the test executable (it is not copied up
/// to `target/<profile>/`, where a stale one from an earlier build may lie).
pub fn so_path() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let p = exe.parent().unwrap().join("librocket_guidance_fmu.so");
    assert!(p.exists(), "{} not built", p.display());
    p
}

/// A resources directory with the bundled tables (as an FMU unpacks them).
pub fn resources() -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("rg fmu test {}/resources", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        for (name, text) in rocket_guidance_fmu::bundled_tables() {
            std::fs::write(d.join(name), text).unwrap();
        }
        d
    })
    .clone()
}

pub fn fmu() -> Arc<Fmu> {
    static FMU: OnceLock<Arc<Fmu>> = OnceLock::new();
    FMU.get_or_init(|| Fmu::load(&so_path()).expect("the cdylib is built"))
        .clone()
}

pub fn guid() -> String {
    rocket_guidance_fmu::INFO.guid().to_string()
}

pub fn instance(name: &str) -> Instance {
    fmu()
        .instantiate(
            name,
            &guid(),
            Some(&fmi2_import::file_uri(&resources())),
            true,
        )
        .expect("instantiate")
}

/// An instance of `u` driven into `state` (messages drained).
pub fn in_state(u: &Arc<Fmu>, state: fmi_export::fmi2::state::MachineState) -> Instance {
    use fmi_export::fmi2::state::MachineState;
    use fmi_export::fmi2::types::fmi2Status::*;
    use rocket_guidance_fmu::vr;
    let i = u
        .instantiate(
            "misuse",
            &guid(),
            Some(&fmi2_import::file_uri(&resources())),
            true,
        )
        .unwrap();
    let a = i.api();
    unsafe {
        match state {
            MachineState::Instantiated => {}
            MachineState::InitializationMode => {
                (a.fmi2SetupExperiment)(i.c, 0, 0.0, 0.0, 1, 25.0);
                (a.fmi2EnterInitializationMode)(i.c);
            }
            MachineState::StepComplete => assert_eq!(i.initialize(0.0, Some(25.0)), fmi2OK),
            MachineState::StepFailed => {
                i.set_real(&[vr::V0, vr::H0], &[280.0, 12_000.0]);
                assert_eq!(i.initialize(0.0, None), fmi2OK);
                assert_eq!(i.do_step(0.0, 25.0), fmi2Discard);
            }
            MachineState::Terminated => {
                assert_eq!(i.initialize(0.0, None), fmi2OK);
                assert_eq!(i.terminate(), fmi2OK);
            }
            MachineState::Error => {
                i.set_real(&[vr::DT], &[-1.0]);
                assert_eq!(i.initialize(0.0, None), fmi2Error);
            }
            _ => unreachable!(),
        }
    }
    i.messages();
    i
}
