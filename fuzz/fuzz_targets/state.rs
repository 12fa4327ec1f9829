//! The serialized-state decoders on arbitrary bytes, both layers'
//! checksummed envelopes (FMI 2.0 and 3.0) and the model payload behind
//! them: no panic.
//! `RUSTC_BOOTSTRAP=1 cargo fuzz run state -- -max_total_time=60`
#![no_main]
use fmi_export::Model;
use fmi_export::fmi2::Fmi2;
use fmi_export::fmi3::Fmi3;
use fmi_export::instance::deserialize;
use libfuzzer_sys::fuzz_target;
use rocket_guidance_fmu::RocketGuidance;

fuzz_target!(|data: &[u8]| {
    let _ = deserialize::<Fmi2, RocketGuidance>(data);
    let _ = deserialize::<Fmi3, RocketGuidance>(data);
    let _ = RocketGuidance::from_bytes(data);
});
