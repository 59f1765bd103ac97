//! Windshield unit.
