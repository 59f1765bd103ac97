//! The bridge unit: a multi-span simply supported box-girder bridge on piers (seed 001) as a 3-D
//! beam finite-element model under moving wheelset loads and deck wind, an FMI 2.0 co-simulation unit.

pub mod external;
pub mod model;
pub mod structure;
pub mod variables;

use fmi2_export::unit::{no_variable, not_finite, not_settable};
use fmi2_export::variables::array_index as indexed;
use fmi2_export::{Environment, Log, ModelInfo, Unit, UnitError, UnitResult, ValueReference};
use serde::{Deserialize, Serialize};

use model::{Inputs, Model, Outputs, Parameters};
use variables::{vr, MAX_LOADS, MAX_SPANS};

/// The unit: parameters, inputs, outputs and (after initialisation) the model.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Bridge {
    /// Parameters as set.
    pub params: Parameters,
    /// Inputs as last set.
    pub inputs: Inputs,
    /// Outputs at the current time, as of the last step (a load moved since is in `moved`).
    pub outputs: Outputs,
    model: Option<Box<Model>>,
    /// Loads (bit k) whose position was set since their outputs were evaluated: `get_real`
    /// evaluates them at the new position, the next step refreshes all.
    #[serde(default)]
    moved: u64,
}

fmi2_export::clone_by_fields!(Bridge {
    params,
    inputs,
    outputs,
    model,
    moved
});

impl Bridge {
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

    /// Build the model from the parameters and the inputs as set (plain-Rust use).
    pub fn init(&mut self, env: &Environment) -> UnitResult<()> {
        let model = Model::new(&self.params, env, &self.inputs, env.start_time)?;
        self.model = Some(Box::new(model));
        self.refresh_outputs();
        Ok(())
    }

    /// Advance to `t_end`.
    pub fn advance(&mut self, t_end: f64) -> UnitResult<()> {
        let Some(m) = self.model.as_mut() else {
            return Err(UnitError::new("do_step before initialisation"));
        };
        m.step(t_end, &self.inputs, self.params.dt_max)?;
        self.refresh_outputs();
        Ok(())
    }

    fn refresh_outputs(&mut self) {
        if let Some(m) = &self.model {
            m.outputs(&self.inputs, &mut self.outputs);
            self.moved = 0;
        }
    }

    /// An array variable: value reference = base + k (k = 1 … count), the bases 100 apart
    /// (variables.rs); field = base/100.
    #[inline]
    fn array_real(&self, vr: ValueReference) -> Option<f64> {
        if let Some((field, i)) = load_output_field(vr) {
            return Some(self.load_output(i, field));
        }
        let (field, k) = ((vr / 100) as usize, (vr % 100) as usize);
        let i = k.checked_sub(1)?;
        const MID: usize = (vr::MID / 100) as usize;
        if (MID..MID + 4).contains(&field) {
            return (k <= MAX_SPANS).then(|| self.outputs.mid.get(i).map_or(0.0, |m| m[field - MID]));
        }
        if k > MAX_LOADS {
            return None;
        }
        let inputs = &self.inputs;
        const X: usize = (vr::LOAD_X / 100) as usize;
        let input = |a: &[f64]| a.get(i).copied();
        match field {
            f if f == X => input(&inputs.x),
            f if f == X + 1 => input(&inputs.fy),
            f if f == X + 2 => input(&inputs.fz),
            f if f == X + 3 => input(&inputs.mx),
            _ => None,
        }
    }

    /// Output `field` (variables.rs numbering) of load i; a load moved since the last step is
    /// evaluated at its new position.
    #[inline]
    fn load_output(&self, i: usize, field: usize) -> f64 {
        match &self.model {
            Some(m) if self.moved >> i & 1 == 1 => self.moved_load_output(m, i, field),
            _ => load_field(&self.outputs, i, field),
        }
    }

    /// [`Bridge::load_output`] of a load moved since the last step.
    #[cold]
    #[inline(never)]
    fn moved_load_output(&self, m: &Model, i: usize, field: usize) -> f64 {
        let mut out = self.outputs.clone();
        m.load_outputs(&self.inputs, i, &mut out);
        load_field(&out, i, field)
    }

    fn input_field(&mut self, vr: ValueReference) -> Option<&mut f64> {
        let i = &mut self.inputs;
        if let Some(k) = indexed(vr, vr::LOAD_X, MAX_LOADS) {
            Some(&mut i.x[k])
        } else if let Some(k) = indexed(vr, vr::LOAD_FY, MAX_LOADS) {
            Some(&mut i.fy[k])
        } else if let Some(k) = indexed(vr, vr::LOAD_FZ, MAX_LOADS) {
            Some(&mut i.fz[k])
        } else if let Some(k) = indexed(vr, vr::LOAD_MX, MAX_LOADS) {
            Some(&mut i.mx[k])
        } else {
            None
        }
    }
}

/// (field in variables.rs numbering, load index) of a load output's value reference.
#[inline]
fn load_output_field(vr: ValueReference) -> Option<(usize, usize)> {
    const DY: usize = (vr::LOAD_DY / 100) as usize;
    const AY: usize = (vr::LOAD_AY / 100) as usize;
    let field = (vr / 100) as usize;
    let i = ((vr % 100) as usize).wrapping_sub(1);
    let known = (DY..DY + 8).contains(&field) || (AY..AY + 3).contains(&field);
    (known && i < MAX_LOADS).then_some((field, i))
}

/// Output `field` (variables.rs numbering) of load i in `o` (0 for a load without outputs).
#[inline]
fn load_field(o: &Outputs, i: usize, field: usize) -> f64 {
    const DY: usize = (vr::LOAD_DY / 100) as usize;
    const AY: usize = (vr::LOAD_AY / 100) as usize;
    let at = |a: &[[f64; 3]], c: usize| a.get(i).map_or(0.0, |x| x[c]);
    match field - DY {
        c @ 0..=2 => at(&o.d, c),
        c @ 3..=5 => at(&o.v, c - 3),
        c @ 6..=7 => o.slope.get(i).map_or(0.0, |x| x[c - 6]),
        _ => at(&o.a, field - AY),
    }
}

/// Most internal steps one communication step may take.
const MAX_INTERNAL_STEPS: f64 = 1e6;

impl Unit for Bridge {
    fn model_info() -> ModelInfo {
        variables::model_info()
    }

    fn new(_env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
        Ok(Self::default())
    }

    fn initialize(&mut self, env: &Environment, log: &dyn Log) -> UnitResult<()> {
        self.init(env)?;
        if let Some(m) = &self.model {
            log.info(&format!(
                "bridge: {} DOF, {} solution",
                m.n_dof(),
                if self.params.n_modes > 0 {
                    "modal"
                } else {
                    "full FE"
                }
            ));
        }
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step_size: f64, _log: &dyn Log) -> UnitResult<()> {
        // A step that needs millions of internal steps would hold the host for minutes or forever.
        let internal = step_size / self.params.dt_max;
        if internal > MAX_INTERNAL_STEPS {
            return Err(UnitError::new(format!(
                "a communication step of {step_size} s needs {internal:.3e} internal steps of dt_max = {} s \
                 (at most {MAX_INTERNAL_STEPS:e}): use shorter communication steps or a larger dt_max",
                self.params.dt_max
            )));
        }
        self.advance(current_time + step_size)
    }

    #[inline]
    fn get_real(&self, vr: ValueReference) -> UnitResult<f64> {
        let value = if vr >= vr::LOAD_X {
            self.array_real(vr)
        } else {
            self.params.real(vr)
        };
        value.ok_or_else(|| no_variable("Real", vr))
    }

    #[inline]
    fn set_real(&mut self, vr: ValueReference, value: f64) -> UnitResult<()> {
        if vr < vr::LOAD_X {
            if let Some(f) = self.params.real_mut(vr) {
                *f = value;
                return Ok(());
            }
        }
        if !value.is_finite() {
            return Err(not_finite(vr, value));
        }
        let Some(f) = self.input_field(vr) else {
            return Err(not_settable(vr));
        };
        *f = value;
        // A new load position changes that load's outputs only, evaluated when read (a master sets
        // the positions before each step and reads after it, when all are refreshed anyway).
        if let Some(k) = indexed(vr, vr::LOAD_X, MAX_LOADS) {
            match &self.model {
                Some(_) if self.outputs.d.len() == MAX_LOADS => self.moved |= 1 << k,
                _ => self.refresh_outputs(),
            }
        }
        Ok(())
    }

    /// The track outputs of unmoved loads directly, the rest by [`Bridge::get_real`].
    fn get_reals(&self, vrs: &[ValueReference], out: &mut [f64]) -> UnitResult<()> {
        for (&vr, slot) in vrs.iter().zip(out) {
            *slot = match load_output_field(vr) {
                Some((field, i)) if self.moved == 0 => load_field(&self.outputs, i, field),
                _ => self.get_real(vr)?,
            };
        }
        Ok(())
    }

    fn get_integer(&self, vr: ValueReference) -> UnitResult<i32> {
        let p = &self.params;
        Ok(match vr {
            vr::N_SPANS => p.n_spans,
            vr::ELEMENTS_PER_SPAN => p.elements_per_span,
            vr::PIER_ELEMENTS => p.pier_elements,
            vr::N_MODES => p.n_modes,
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
            vr::N_SPANS => &mut p.n_spans,
            vr::ELEMENTS_PER_SPAN => &mut p.elements_per_span,
            vr::PIER_ELEMENTS => &mut p.pier_elements,
            vr::N_MODES => &mut p.n_modes,
            vr::WIND_SEED => &mut p.wind_seed,
            vr::WIND_FREQUENCIES => &mut p.wind.frequencies,
            _ => return Err(no_variable("Integer", vr)),
        };
        *f = value;
        Ok(())
    }

    fn get_boolean(&self, vr: ValueReference) -> UnitResult<bool> {
        let p = &self.params;
        Ok(match vr {
            vr::RIGID_SUPPORTS => p.rigid_supports,
            vr::WIND_BARRIER => p.wind_barrier,
            vr::BUFFETING => p.buffeting,
            _ => return Err(no_variable("Boolean", vr)),
        })
    }

    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> UnitResult<()> {
        let p = &mut self.params;
        let f = match vr {
            vr::RIGID_SUPPORTS => &mut p.rigid_supports,
            vr::WIND_BARRIER => &mut p.wind_barrier,
            vr::BUFFETING => &mut p.buffeting,
            _ => return Err(no_variable("Boolean", vr)),
        };
        *f = value;
        Ok(())
    }

    fn get_string(&self, vr: ValueReference) -> UnitResult<String> {
        let p = &self.params;
        Ok(match vr {
            vr::MASS_MATRIX => p.mass_matrix.clone(),
            vr::STIFFNESS_MATRIX => p.stiffness_matrix.clone(),
            vr::DOF_MAP => p.dof_map.clone(),
            _ => return Err(no_variable("String", vr)),
        })
    }

    fn set_string(&mut self, vr: ValueReference, value: &str) -> UnitResult<()> {
        let p = &mut self.params;
        let f = match vr {
            vr::MASS_MATRIX => &mut p.mass_matrix,
            vr::STIFFNESS_MATRIX => &mut p.stiffness_matrix,
            vr::DOF_MAP => &mut p.dof_map,
            _ => return Err(no_variable("String", vr)),
        };
        *f = value.to_string();
        Ok(())
    }
}

fmi2_export::export_fmu!(Bridge);

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// Setting a load position refreshes that load's outputs only; the result is bit-identical to
    /// recomputing all outputs.
    #[test]
    fn a_new_load_position_reads_as_after_a_full_refresh() {
        for n_modes in [0, 20] {
            let mut b = Bridge::with_params(Parameters {
                n_modes,
                n_spans: 3,
                ..Parameters::default()
            });
            for k in 0..MAX_LOADS {
                b.inputs.x[k] = -2.5 * k as f64;
                b.inputs.fz[k] = -130e3;
            }
            b.init(&Environment::default()).unwrap();
            for n in 1..=50 {
                let t = n as f64 * 1e-3;
                for k in 0..MAX_LOADS {
                    b.set_real(vr::LOAD_X + 1 + k as u32, 55.0 * t + 20.0 - 2.5 * k as f64)
                        .unwrap();
                }
                let mut full = b.clone();
                full.refresh_outputs();
                for v in variables::model_info().variables {
                    if v.name.starts_with("load[") {
                        let fresh = full.get_real(v.vr).unwrap();
                        assert_eq!(
                            b.get_real(v.vr).unwrap(),
                            fresh,
                            "n_modes {n_modes}, step {n}: {}",
                            v.name
                        );
                    }
                }
                b.advance(t).unwrap();
            }
            assert!(b.outputs.d.iter().any(|d| d[1] != 0.0));
        }
    }

    /// A 3-span bridge under 64 loads, stepped to 5 ms, with `load[4]` and `load[41]` moved since.
    fn stepped_bridge() -> Bridge {
        let mut b = Bridge::with_params(Parameters {
            n_spans: 3,
            ..Parameters::default()
        });
        for k in 0..MAX_LOADS {
            b.inputs.x[k] = 30.0 - 1.5 * k as f64;
            b.inputs.fz[k] = -120e3 - 1e3 * k as f64;
            b.inputs.fy[k] = 5e3;
        }
        b.init(&Environment::default()).unwrap();
        b.advance(5e-3).unwrap();
        b.set_real(vr::LOAD_X + 4, 31.0).unwrap();
        b.set_real(vr::LOAD_X + 41, -7.0).unwrap();
        b
    }

    fn real_vrs() -> Vec<ValueReference> {
        let info = variables::model_info();
        info.variables
            .iter()
            .filter(|v| v.var_type == fmi2_export::VarType::Real)
            .map(|v| v.vr)
            .collect()
    }

    /// `get_reals` answers every Real variable as `get_real` does, for moved and unmoved loads, and
    /// refuses a value reference that is no variable (also one inside the load fields' range).
    #[test]
    fn all_reals_in_one_call_equal_the_single_calls() {
        let moved = stepped_bridge();
        let mut unmoved = stepped_bridge();
        unmoved.refresh_outputs();
        for b in [&moved, &unmoved] {
            let vrs = real_vrs();
            let mut out = vec![f64::NAN; vrs.len()];
            b.get_reals(&vrs, &mut out).unwrap();
            for (&r, &x) in vrs.iter().zip(&out) {
                assert_eq!(x.to_bits(), b.get_real(r).unwrap().to_bits(), "vr {r}");
            }
        }
        for bad in [
            vr::LOAD_DY + 65,
            vr::LOAD_DY + 800 + 1,
            vr::LOAD_AY + 300 + 1,
            vr::LOAD_DY,
        ] {
            let mut out = [0.0; 2];
            assert!(
                unmoved.get_reals(&[vr::LOAD_DY + 1, bad], &mut out).is_err(),
                "vr {bad}"
            );
        }
    }
}
