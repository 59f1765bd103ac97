//! Numerics shared by the railcosim units.

pub mod banded;
pub mod beam;
pub mod dopri;
pub mod eigen;
pub mod envelope;
pub mod harwell_boeing;
pub mod irregularity;
pub mod matrix_market;
pub mod newmark;
pub mod noise;
pub mod sdof;
pub mod wind;
