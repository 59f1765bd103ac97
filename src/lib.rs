//! railcosim: wind–train–bridge co-simulation with FMI 2.0 units and a master.

pub mod algorithm;
pub mod decimal;
pub mod fmi2;
pub mod logging;
pub mod package;
pub mod record;
pub mod report;
pub mod scenario;
pub mod ssp;
pub mod sweep;
pub mod system;
