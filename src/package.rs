//! Packaging the workspace units as FMI 2.0 co-simulation archives (`.fmu`).
