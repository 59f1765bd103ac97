//! Builds the C half of the master's FMI logger callback (the variadic `fmi2CallbackLogger`).

fn main() {
    println!("cargo:rerun-if-changed=src/fmi2/logger.c");
    cc::Build::new()
        .file("src/fmi2/logger.c")
        .warnings(true)
        .compile("railcosim_fmi2_logger");
}
