//! Post-processing of recorded results: tables, plots and the railway-specific summaries.

pub mod plot;
pub mod table;
pub mod windshield;
