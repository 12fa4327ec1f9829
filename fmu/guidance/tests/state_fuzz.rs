//! The serialized-state decoders of both layers (FMI 2.0 and 3.0) against
//! arbitrary and mutated bytes (proptest): they never panic, refuse what they
//! did not write (each the other's states too), and decode a valid state
//! whose payload was mutated either to an error or to a model.

use fmi_export::Model;
use fmi_export::fmi2::Fmi2;
use fmi_export::fmi3::Fmi3;
use fmi_export::instance::{deserialize, serialize};
use proptest::prelude::*;
use rocket_guidance_fmu::RocketGuidance;
use std::sync::OnceLock;

/// A serialized state of an initialized instance, and its model payload.
fn valid() -> &'static (Vec<u8>, Vec<u8>) {
    static V: OnceLock<(Vec<u8>, Vec<u8>)> = OnceLock::new();
    V.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("rg-state-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        for (n, t) in rocket_guidance_fmu::bundled_tables() {
            std::fs::write(d.join(n), t).unwrap();
        }
        let mut m = RocketGuidance::new();
        struct Quiet;
        impl fmi_export::Log for Quiet {
            fn enabled(&self, _: &str) -> bool {
                false
            }
            fn log(&self, _: fmi_export::Status, _: &str, _: &str) {}
        }
        m.exit_initialization(0.0, Some(&d), &Quiet).unwrap();
        m.do_step(0.0, 0.5, &Quiet);
        let payload = m.to_bytes();
        let data = fmi_export::fmi2::instance::Data {
            state: fmi_export::fmi2::state::MachineState::StepComplete,
            model: m,
            time: 0.5,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.5,
        };
        (serialize::<Fmi2, _>(&data), payload)
    })
}

/// The same instance's state through the FMI 3.0 layer.
fn valid3() -> &'static Vec<u8> {
    static V: OnceLock<Vec<u8>> = OnceLock::new();
    V.get_or_init(|| {
        let (whole, _) = valid();
        let d2 = deserialize::<Fmi2, RocketGuidance>(whole).unwrap();
        let data = fmi_export::fmi3::instance::Data {
            state: fmi_export::fmi3::state::MachineState::StepMode,
            model: d2.model,
            time: d2.time,
            start_time: d2.start_time,
            stop_time: d2.stop_time,
            last_successful_time: d2.last_successful_time,
        };
        serialize::<Fmi3, _>(&data)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 20_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_are_refused(b in proptest::collection::vec(any::<u8>(), 0..2000)) {
        prop_assert!(deserialize::<Fmi2, RocketGuidance>(&b).is_err());
        prop_assert!(deserialize::<Fmi3, RocketGuidance>(&b).is_err());
        let _ = RocketGuidance::from_bytes(&b);
    }

    #[test]
    fn mutated_states_never_panic(edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..6)) {
        let (whole, payload) = valid();
        let mut w = whole.clone();
        for &(p, b) in &edits {
            let i = p % w.len();
            w[i] ^= b.max(1);
        }
        // The envelope's checksum catches every mutation of the whole.
        prop_assert!(deserialize::<Fmi2, RocketGuidance>(&w).is_err());
        // The payload decoder, reached directly (no checksum): error or a model.
        let mut m = payload.clone();
        for &(p, b) in &edits {
            let i = p % m.len();
            m[i] ^= b.max(1);
        }
        let _ = RocketGuidance::from_bytes(&m);
    }

    #[test]
    fn mutated_fmi3_states_are_refused(edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..6)) {
        let mut w = valid3().clone();
        for &(p, b) in &edits {
            let i = p % w.len();
            w[i] ^= b.max(1);
        }
        prop_assert!(deserialize::<Fmi3, RocketGuidance>(&w).is_err());
    }
}

#[test]
fn each_layer_reads_its_own_states_only() {
    let (whole, _) = valid();
    let three = valid3();
    let d = deserialize::<Fmi3, RocketGuidance>(three).unwrap();
    assert_eq!(d.state, fmi_export::fmi3::state::MachineState::StepMode);
    assert_eq!(d.time, 0.5);
    let e = deserialize::<Fmi3, RocketGuidance>(whole)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad magic bytes") && e.contains("FMI2 layer"),
        "{e}"
    );
    let e = deserialize::<Fmi2, RocketGuidance>(three)
        .unwrap_err()
        .to_string();
    assert!(e.contains("FMI3 layer"), "{e}");
}

#[test]
fn the_valid_state_decodes() {
    let (whole, _) = valid();
    assert!(deserialize::<Fmi2, RocketGuidance>(whole).is_ok());
}
