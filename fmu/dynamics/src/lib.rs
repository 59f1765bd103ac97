//! Numerics shared by the railcosim units.

pub mod dopri;
pub mod noise;
pub mod sdof;
