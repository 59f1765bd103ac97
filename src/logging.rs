//! A small stderr logger for the `log` crate: `level: message`, filtered by a maximum level.

use log::{Level, LevelFilter, Log, Metadata, Record};

struct Stderr;

impl Log for Stderr {
    fn enabled(&self, metadata: &Metadata) -> bool {
        metadata.level() <= log::max_level()
    }

    fn log(&self, record: &Record) {
        if self.enabled(record.metadata()) {
            let level = match record.level() {
                Level::Error => "error",
                Level::Warn => "warning",
                Level::Info => "info",
                Level::Debug => "debug",
                Level::Trace => "trace",
            };
            eprintln!("{level}: {}", record.args());
        }
    }

    fn flush(&self) {}
}

static LOGGER: Stderr = Stderr;

/// Installs the stderr logger (once; later calls only change the level).
pub fn init(level: LevelFilter) {
    // A second installation fails harmlessly; the level is set either way.
    let _ = log::set_logger(&LOGGER);
    log::set_max_level(level);
}
