//! The vehicle unit: a CRH2-type high-speed train of up to 16 cars (27 DOF each) with linear
//! primary/secondary suspensions, displacement-compatible wheel–rail interaction, German track
//! irregularity, crosswind (steady + buffeting, seed 001 eq. 6) and the running safety indices of
//! seed 001 eqs. 7–10, as an FMI 2.0 co-simulation unit.

pub mod aero;
pub mod car;
pub mod data;
pub mod hertz;
pub mod model;
pub mod variables;

use fmi2_export::unit::{no_variable, not_finite, not_settable};
use fmi2_export::{Environment, Log, ModelInfo, Unit, UnitError, UnitResult, ValueReference};
use serde::{Deserialize, Serialize};

use model::{Inputs, Model, Outputs, Parameters};
use variables::{real_slot, vr, RealSlot, MAX_WHEELSETS};

/// The unit: parameters, inputs and (after initialisation) the model.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    /// Parameters as set.
    pub params: Parameters,
    /// Inputs as last set.
    pub inputs: Inputs,
    model: Option<Box<Model>>,
}

fmi2_export::clone_by_fields!(Vehicle {
    params,
    inputs,
    model
});

impl Vehicle {
    /// A unit with the given parameters and default inputs (plain-Rust use).
    pub fn with_params(params: Parameters) -> Self {
        Self {
            params,
            ..Self::default()
        }
    }

    /// The initialised model, if `initialize` succeeded.
    pub fn model(&self) -> Option<&Model> {
        self.model.as_deref()
    }

    /// The initialised model, mutable.
    pub fn model_mut(&mut self) -> Option<&mut Model> {
        self.model.as_deref_mut()
    }

    /// Build the model from the parameters (plain-Rust use).
    pub fn init(&mut self, env: &Environment, log: &dyn Log) -> UnitResult<()> {
        self.model = Some(Box::new(Model::new(&self.params, &self.inputs, env, log)?));
        Ok(())
    }

    /// Advance to `t_end`, logging wheel-unloading warnings.
    pub fn advance(&mut self, t_end: f64, log: &dyn Log) -> UnitResult<()> {
        let Some(m) = self.model.as_mut() else {
            return Err(UnitError::new("do_step before initialisation"));
        };
        m.step(t_end, &self.inputs, self.params.dt_max)?;
        m.check_state()?;
        let events = m.take_events();
        if self.params.stop_on_lift_off {
            if let Some(first) = events.first() {
                return Err(UnitError::new(format!(
                    "vehicle: {first} (stop_on_lift_off = true; {} such events in this step)",
                    events.len()
                )));
            }
        }
        for e in events {
            log.warning(&format!("vehicle: {e}"));
        }
        Ok(())
    }

    fn outputs(&self) -> Option<&Outputs> {
        self.model.as_ref().map(|m| m.outputs())
    }

    /// An array variable or train.speed (the value references from vr::TRACK on).
    #[inline]
    fn array_real(&self, vr: ValueReference) -> Option<f64> {
        let o = self.outputs();
        match real_slot(vr) {
            Some(RealSlot::Track(k, c)) => self.inputs.track.get(k).and_then(|t| t.get(c)).copied(),
            Some(RealSlot::GangwayForce(j, c)) => self.inputs.gangway.get(j).and_then(|g| g.get(c)).copied(),
            Some(RealSlot::TrainSpeed) => Some(self.params.speed),
            Some(RealSlot::Wheel(k, c)) => Some(match (o.and_then(|o| o.wheel.get(k)), c) {
                (None, 0) => model::PARKED_X,
                (None, _) => 0.0,
                (Some(w), 0) => w.x,
                (Some(w), 1..=3) => w.on_track[c - 1],
                (Some(w), 4 | 5) => w.q[c - 4],
                (Some(w), _) => w.p[c - 6],
            }),
            Some(RealSlot::Gangway(j, c)) => Some(o.and_then(|o| o.gangway.get(j)).map_or(0.0, |g| g[c])),
            Some(RealSlot::Car(i, c)) => Some(match c {
                0 | 1 => o.and_then(|o| o.accel.get(i)).map_or(0.0, |a| a[c]),
                _ => o.and_then(|o| o.safety.get(i)).map_or(0.0, |s| match c {
                    2 => s.q_max,
                    3 => s.derailment_max,
                    4 => s.offload_max,
                    _ => s.overturning_max,
                }),
            }),
            None => None,
        }
    }

    fn input_field(&mut self, vr: ValueReference) -> Option<&mut f64> {
        match real_slot(vr)? {
            RealSlot::Track(k, c) => self.inputs.track.get_mut(k)?.get_mut(c),
            RealSlot::GangwayForce(j, c) => self.inputs.gangway.get_mut(j)?.get_mut(c),
            _ => None,
        }
    }
}

/// (wheelset k, component c) of a track input `wheelset[k+1].track.<c>` with c < 8 (dy … sz).
#[inline]
fn track_input(vr: ValueReference) -> Option<(usize, usize)> {
    let j = vr.wrapping_sub(vr::TRACK + 1);
    let (c, k) = ((j / 100) as usize, (j % 100) as usize);
    (c < 8 && k < MAX_WHEELSETS).then_some((k, c))
}

/// Most internal steps one communication step may take.
const MAX_INTERNAL_STEPS: f64 = 1e6;

impl Unit for Vehicle {
    fn model_info() -> ModelInfo {
        variables::model_info()
    }

    fn new(_env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
        Ok(Self::default())
    }

    fn initialize(&mut self, env: &Environment, log: &dyn Log) -> UnitResult<()> {
        self.init(env, log)?;
        if let Some(m) = &self.model {
            log.info(&format!(
                "vehicle: {} cars '{}', {} free DOF, irregularity {}, wind {} m/s",
                self.params.n_cars,
                self.params.formation,
                m.n_dof(),
                self.params.irregularity,
                self.params.wind_speed
            ));
        }
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step_size: f64, log: &dyn Log) -> UnitResult<()> {
        // A step that needs millions of internal steps would hold the host for minutes or forever.
        let internal = step_size / self.params.dt_max;
        if internal > MAX_INTERNAL_STEPS {
            return Err(UnitError::new(format!(
                "a communication step of {step_size} s needs {internal:.3e} internal steps of dt_max = {} s \
                 (at most {MAX_INTERNAL_STEPS:e}): use shorter communication steps or a larger dt_max",
                self.params.dt_max
            )));
        }
        self.advance(current_time + step_size, log)
    }

    #[inline]
    fn get_real(&self, vr: ValueReference) -> UnitResult<f64> {
        let value = if vr < vr::TRACK {
            self.params.real(vr)
        } else {
            self.array_real(vr)
        };
        value.ok_or_else(|| no_variable("Real", vr))
    }

    #[inline]
    fn set_real(&mut self, vr: ValueReference, value: f64) -> UnitResult<()> {
        if vr < vr::TRACK {
            if let Some(f) = self.params.real_mut(vr) {
                *f = value;
                return Ok(());
            }
        }
        if !value.is_finite() {
            return Err(not_finite(vr, value));
        }
        match self.input_field(vr) {
            Some(f) => {
                *f = value;
                Ok(())
            }
            None => Err(not_settable(vr)),
        }
    }

    /// The track inputs dy … sz directly (the bulk of a coupling's values), the rest by
    /// [`Vehicle::set_real`].
    fn set_reals(&mut self, vrs: &[ValueReference], values: &[f64]) -> UnitResult<()> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let slot = track_input(vr)
                .filter(|_| value.is_finite())
                .and_then(|(k, c)| self.inputs.track.get_mut(k).map(|t| &mut t[c]));
            match slot {
                Some(x) => *x = value,
                None => self.set_real(vr, value)?,
            }
        }
        Ok(())
    }

    fn get_integer(&self, vr: ValueReference) -> UnitResult<i32> {
        let p = &self.params;
        Ok(match vr {
            vr::N_CARS => p.n_cars,
            vr::IRREGULARITY_SEED => p.irregularity_seed,
            vr::WIND_SEED => p.wind_seed,
            vr::WIND_FREQUENCIES => p.wind.frequencies,
            vr::N_DOF => self
                .model
                .as_ref()
                .map_or(0, |m| m.n_dof().min(i32::MAX as usize) as i32),
            vr::STEPS => self
                .model
                .as_ref()
                .map_or(0, |m| m.steps.min(i32::MAX as u64) as i32),
            _ => return Err(no_variable("Integer", vr)),
        })
    }

    fn set_integer(&mut self, vr: ValueReference, value: i32) -> UnitResult<()> {
        let p = &mut self.params;
        let f = match vr {
            vr::N_CARS => &mut p.n_cars,
            vr::IRREGULARITY_SEED => &mut p.irregularity_seed,
            vr::WIND_SEED => &mut p.wind_seed,
            vr::WIND_FREQUENCIES => &mut p.wind.frequencies,
            _ => return Err(no_variable("Integer", vr)),
        };
        *f = value;
        Ok(())
    }

    fn get_boolean(&self, vr: ValueReference) -> UnitResult<bool> {
        Ok(match vr {
            vr::WIND_BARRIER => self.params.wind_barrier,
            vr::BUFFETING => self.params.buffeting,
            vr::STOP_ON_LIFT_OFF => self.params.stop_on_lift_off,
            _ => return Err(no_variable("Boolean", vr)),
        })
    }

    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> UnitResult<()> {
        let f = match vr {
            vr::WIND_BARRIER => &mut self.params.wind_barrier,
            vr::BUFFETING => &mut self.params.buffeting,
            vr::STOP_ON_LIFT_OFF => &mut self.params.stop_on_lift_off,
            _ => return Err(no_variable("Boolean", vr)),
        };
        *f = value;
        Ok(())
    }

    fn get_string(&self, vr: ValueReference) -> UnitResult<String> {
        let p = &self.params;
        Ok(match vr {
            vr::FORMATION => p.formation.clone(),
            vr::VEHICLE_DATA => p.vehicle_data.clone(),
            vr::IRREGULARITY => p.irregularity.clone(),
            vr::CONTACT => p.contact.clone(),
            vr::TRACK_ACCELERATION => p.track_acceleration.clone(),
            _ => return Err(no_variable("String", vr)),
        })
    }

    fn set_string(&mut self, vr: ValueReference, value: &str) -> UnitResult<()> {
        let p = &mut self.params;
        let f = match vr {
            vr::FORMATION => &mut p.formation,
            vr::VEHICLE_DATA => &mut p.vehicle_data,
            vr::IRREGULARITY => &mut p.irregularity,
            vr::CONTACT => &mut p.contact,
            vr::TRACK_ACCELERATION => &mut p.track_acceleration,
            _ => return Err(no_variable("String", vr)),
        };
        *f = value.to_string();
        Ok(())
    }
}

fmi2_export::export_fmu!(Vehicle);

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// Every track input, the gangway forces, the speed and a parameter, with distinct values.
    fn settable() -> (Vec<ValueReference>, Vec<f64>) {
        let mut vrs = vec![20, vr::GANGWAY_F + 1, vr::GANGWAY_F + 3, vr::GANGWAY_F + 100 + 15];
        for c in 0..variables::TRACK_INPUTS {
            for k in [1, 2, 40, 64] {
                vrs.push(vr::track(c) + k);
            }
        }
        let values = (0..vrs.len()).map(|i| 0.5 + i as f64).collect();
        (vrs, values)
    }

    /// `set_reals` leaves the unit as `set_real` value by value does, and stops at the first
    /// refused value (not finite, or no settable variable) with the ones before it set.
    #[test]
    fn reals_set_in_one_call_equal_the_single_calls() {
        let (vrs, values) = settable();
        let (mut one_call, mut single) = (Vehicle::default(), Vehicle::default());
        one_call.set_reals(&vrs, &values).unwrap();
        for (&r, &x) in vrs.iter().zip(&values) {
            single.set_real(r, x).unwrap();
        }
        assert_eq!(one_call, single);
        assert_eq!(one_call.inputs.track[63][7], single.inputs.track[63][7]);
        assert_ne!(
            one_call.inputs.track[63][7],
            Vehicle::default().inputs.track[63][7]
        );
        let bad = [
            (vr::track(2) + 5, f64::NAN),
            (vr::track(2) + 65, 1.0),
            (vr::track(7) + 65, 1.0),
            (vr::WHEEL + 1, 1.0),
        ];
        for (r, value) in bad {
            let mut v = Vehicle::default();
            let result = v.set_reals(&[vr::track(0) + 1, r, vr::track(0) + 2], &[9.0, value, 8.0]);
            assert!(result.is_err(), "vr {r}");
            assert_eq!(v.inputs.track[0][0], 9.0);
            assert_eq!(v.inputs.track[1][0], Vehicle::default().inputs.track[1][0]);
        }
    }
}
