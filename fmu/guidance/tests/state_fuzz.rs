//! The serialized-state decoder against arbitrary and mutated bytes
//! (proptest): it never panics, refuses what it did not write, and decodes a
//! valid state whose payload was mutated either to an error or to a model.

use fmi2_slave::Model;
use fmi2_slave::instance::deserialize;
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
        impl fmi2_slave::Log for Quiet {
            fn enabled(&self, _: &str) -> bool {
                false
            }
            fn log(&self, _: fmi2_slave::Status, _: &str, _: &str) {}
        }
        m.exit_initialization(0.0, Some(&d), &Quiet).unwrap();
        m.do_step(0.0, 0.5, &Quiet);
        let payload = m.to_bytes();
        let data = fmi2_slave::instance::Data {
            state: fmi2_slave::state::MachineState::StepComplete,
            model: m,
            time: 0.5,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.5,
        };
        (fmi2_slave::instance::serialize(&data), payload)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 20_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_are_refused(b in proptest::collection::vec(any::<u8>(), 0..2000)) {
        prop_assert!(deserialize::<RocketGuidance>(&b).is_err());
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
        prop_assert!(deserialize::<RocketGuidance>(&w).is_err());
        // The payload decoder, reached directly (no checksum): error or a model.
        let mut m = payload.clone();
        for &(p, b) in &edits {
            let i = p % m.len();
            m[i] ^= b.max(1);
        }
        let _ = RocketGuidance::from_bytes(&m);
    }
}

#[test]
fn the_valid_state_decodes() {
    let (whole, _) = valid();
    assert!(deserialize::<RocketGuidance>(whole).is_ok());
}
