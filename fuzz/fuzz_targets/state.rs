//! The serialized-state decoders on arbitrary bytes, both layers'
//! checksummed envelopes (FMI 2.0 and 3.0) and the model payload behind
//! them: no panic.
//! `RUSTC_BOOTSTRAP=1 cargo fuzz run state -- -max_total_time=60`
#![no_main]
use fmi2_slave::Model;
use libfuzzer_sys::fuzz_target;
use rocket_guidance_fmu::RocketGuidance;

fuzz_target!(|data: &[u8]| {
    let _ = fmi2_slave::instance::deserialize::<RocketGuidance>(data);
    let _ = fmi3_slave::instance::deserialize::<RocketGuidance>(data);
    let _ = RocketGuidance::from_bytes(data);
});
