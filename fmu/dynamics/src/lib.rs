//! Numerics shared by the railcosim units.
