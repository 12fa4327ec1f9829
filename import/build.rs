//! Builds the C logger the importer hands to the units.
fn main() {
    println!("cargo:rerun-if-changed=c/logger.c");
    cc::Build::new()
        .file("c/logger.c")
        .warnings(true)
        .compile("fmi2_host_logger");
}
