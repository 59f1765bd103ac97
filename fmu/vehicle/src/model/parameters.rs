//! The vehicle's parameters and inputs as the variable table sets them.

use serde::{Deserialize, Serialize};

use dynamics::wind::WindSite;

use crate::variables::{MAX_GANGWAYS, MAX_WHEELSETS, TRACK_INPUTS};

/// x reported for wheelsets beyond `n_cars` (parked far behind the train, with zero forces), m.
pub const PARKED_X: f64 = -1.0e4;

/// Largest accepted train speed, m/s (720 km/h).
pub const MAX_SPEED: f64 = 200.0;
/// Largest accepted mean crosswind, m/s.
pub const MAX_WIND: f64 = 100.0;
/// Largest accepted |x0|, m.
pub const MAX_X0: f64 = 1.0e6;

/// Parameters as set through the variable table (defaults = the table's start values).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// Number of cars, 1 … 16.
    pub n_cars: i32,
    /// Car-type letters, head first.
    pub formation: String,
    /// Constant train speed V, m/s.
    pub speed: f64,
    /// x of the leading wheelset at t = 0, m.
    pub x0: f64,
    /// Vehicle data file (empty = bundled CRH2).
    pub vehicle_data: String,
    /// `german_low`, `german_high` or `none`.
    pub irregularity: String,
    /// Seed of the irregularity.
    pub irregularity_seed: i32,
    /// Shortest irregularity wavelength, m.
    pub lambda_min: f64,
    /// Longest irregularity wavelength, m.
    pub lambda_max: f64,
    /// Mean crosswind U (towards +y), m/s; 0 = no wind.
    pub wind_speed: f64,
    /// Wind barrier on the bridge (selects the coefficient set).
    pub wind_barrier: bool,
    /// Seed of the fluctuating wind (the bridge's wind_seed).
    pub wind_seed: i32,
    /// Buffeting on.
    pub buffeting: bool,
    /// The wind field's site and discretisation (the bridge takes the same set).
    pub wind: WindSite,
    /// Wheel–rail model: `displacement` (displacement compatibility) or `hertz`.
    pub contact: String,
    /// Track acceleration under the wheelsets: `input` (from the bridge) or `difference`.
    pub track_acceleration: String,
    /// Largest internal step, s.
    pub dt_max: f64,
    /// A wheel lift-off (or unloading to P ≤ 0) is an error instead of a warning.
    pub stop_on_lift_off: bool,
}

impl Default for Parameters {
    fn default() -> Self {
        Self {
            n_cars: 16,
            formation: "MTMTTMTMMTMTTMTM".into(),
            speed: 200.0 / 3.6,
            x0: 0.0,
            vehicle_data: String::new(),
            irregularity: "german_low".into(),
            irregularity_seed: 1,
            // EN 13848-1 wavelength range D1 starts at 3 m (docs/validation.md §2).
            lambda_min: 3.0,
            lambda_max: 120.0,
            wind_speed: 0.0,
            wind_barrier: true,
            wind_seed: 1,
            buffeting: true,
            wind: WindSite::default(),
            contact: "displacement".into(),
            track_acceleration: "difference".into(),
            dt_max: 1e-3,
            stop_on_lift_off: false,
        }
    }
}

/// Inputs held over a communication step.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Per wheelset: track dy, dz, rx, vy, vz, wx, sy, sz, ay, az, ax.
    pub track: Vec<[f64; TRACK_INPUTS]>,
    /// Per gangway: Fy, Fz on car j+1's front end, N.
    pub gangway: Vec<[f64; 2]>,
}

fmi2_export::clone_by_fields!(Inputs { track, gangway });

impl Default for Inputs {
    fn default() -> Self {
        Self {
            track: vec![[0.0; TRACK_INPUTS]; MAX_WHEELSETS],
            gangway: vec![[0.0; 2]; MAX_GANGWAYS],
        }
    }
}
