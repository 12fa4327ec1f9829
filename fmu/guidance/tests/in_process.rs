//! The C API called in-process (the rlib's exported functions, no dlopen):
//! the same unit as the dlopened one. (The full function × state × argument
//! matrix, in-process too, is tests/misuse.rs.)

mod common;

use fmi_export::fmi2::types::fmi2Status::*;
use fmi2_import::{Fmu, Instance, in_process};
use rocket_guidance_fmu::vr;
use std::sync::Arc;

fn unit() -> Arc<Fmu> {
    Fmu::from_api(in_process!(rocket_guidance_fmu))
}

fn new_instance(u: &Arc<Fmu>) -> Instance {
    u.instantiate(
        "matrix",
        &common::guid(),
        Some(&fmi2_import::file_uri(&common::resources())),
        true,
    )
    .unwrap()
}

#[test]
fn in_process_run_matches_the_dlopened_unit() {
    let a = new_instance(&unit());
    let b = common::instance("dlopen");
    for i in [&a, &b] {
        assert_eq!(i.initialize(0.0, None), fmi2OK);
        for k in 0..300 {
            assert_eq!(i.do_step(k as f64 * 0.01, 0.01), fmi2OK);
        }
    }
    assert_eq!(
        a.get_real(&[vr::ALPHA, vr::BETA, vr::V]).unwrap(),
        b.get_real(&[vr::ALPHA, vr::BETA, vr::V]).unwrap()
    );
}
