//! FMU-state snapshots and the memo of the functions of time (irregularity, aerodynamic loads):
//! a step repeated from a restored snapshot with other inputs, or from a snapshot whose state was
//! changed, gives bit for bit the outputs of the same step on a model deserialised from that state
//! (which starts with an empty memo), with irregularity and buffeting on, in both contact models,
//! with one and several internal steps per communication step.
#![allow(clippy::unwrap_used)]

use fmi2_export::{Environment, NoLog};
use vehicle::car::Vf;
use vehicle::model::{Outputs, Parameters};
use vehicle::Vehicle;

fn two_cars(contact: &str, dt_max: f64) -> Vehicle {
    let mut v = Vehicle::with_params(Parameters {
        n_cars: 2,
        formation: "MT".into(),
        irregularity: "german_high".into(),
        wind_speed: 20.0,
        contact: contact.into(),
        dt_max,
        ..Parameters::default()
    });
    let env = Environment {
        stop_time: Some(1.0),
        ..Environment::default()
    };
    v.init(&env, &NoLog).unwrap();
    v
}

/// Track inputs under the eight wheelsets, scaled by `s`.
fn set_track(v: &mut Vehicle, s: f64) {
    for k in 0..8 {
        let t = &mut v.inputs.track[k];
        t[1] = -1e-3 * s * (1.0 + 0.1 * k as f64);
        t[4] = -2e-3 * s;
        t[0] = 2e-4 * s;
        t[3] = 1e-3 * s;
    }
}

/// The same unit through serde: what fmi2DeSerializeFMUstate hands another instance.
fn deserialised(v: &Vehicle) -> Vehicle {
    serde_json::from_str(&serde_json::to_string(v).unwrap()).unwrap()
}

fn step(v: &mut Vehicle, h: f64) -> Outputs {
    let t = v.model().unwrap().time;
    v.advance(t + h, &NoLog).unwrap();
    v.model().unwrap().outputs().clone()
}

#[test]
fn repeated_steps_from_a_snapshot_equal_fresh_steps_bit_for_bit() {
    for (contact, dt_max) in [("displacement", 1e-3), ("displacement", 2.5e-4), ("hertz", 5e-4)] {
        let mut v = two_cars(contact, dt_max);
        for n in 0..5 {
            set_track(&mut v, n as f64 * 0.1);
            step(&mut v, 1e-3);
        }
        let snapshot = v.clone();
        assert_eq!(
            deserialised(&snapshot),
            snapshot,
            "the state survives serde exactly"
        );
        // Sweeps of one macro step: restore, other inputs, step; the memo holds this step's times.
        for s in [1.0, 1.3, 0.7, 1.0] {
            let mut sweep = snapshot.clone();
            set_track(&mut sweep, s);
            let got = step(&mut sweep, 1e-3);
            let mut fresh = deserialised(&snapshot);
            set_track(&mut fresh, s);
            assert_eq!(
                got,
                step(&mut fresh, 1e-3),
                "{contact}, dt_max {dt_max}, inputs × {s}"
            );
            assert_eq!(sweep, fresh);
        }
        // A restored snapshot in another state at the same time.
        let mut other = snapshot.clone();
        other
            .model_mut()
            .unwrap()
            .set_free_displacement(1, Vf::from_element(1e-4));
        let mut fresh = deserialised(&other);
        set_track(&mut other, 1.0);
        set_track(&mut fresh, 1.0);
        let got = step(&mut other, 1e-3);
        assert_eq!(got, step(&mut fresh, 1e-3), "{contact}: changed state");
        // And on into times the memo has not seen, both alike.
        for _ in 0..3 {
            assert_eq!(
                step(&mut other, 1e-3),
                step(&mut fresh, 1e-3),
                "{contact}: later steps"
            );
        }
    }
}
