//! The serialized-state decoder on arbitrary bytes, both the checksummed
//! envelope and the model payload behind it: no panic.
//! `RUSTC_BOOTSTRAP=1 cargo fuzz run state -- -max_total_time=60`
#![no_main]
use fmi2_slave::Model;
use libfuzzer_sys::fuzz_target;
use rocket_guidance_fmu::RocketGuidance;

fuzz_target!(|data: &[u8]| {
    let _ = fmi2_slave::instance::deserialize::<RocketGuidance>(data);
    let _ = RocketGuidance::from_bytes(data);
});
