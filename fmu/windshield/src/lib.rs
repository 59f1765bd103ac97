//! The windshield unit: the U-section rubber outer windshield between two car ends (seed 000) as an
//! FMI 2.0 co-simulation unit.

pub mod cfd_table;
pub mod csv_line;
mod exact;
mod forcing;
pub mod load;
pub mod mapping;
pub mod modal;
pub mod model;
pub mod noise_bank;
pub mod pressure;
pub mod probe_frame;
pub mod rk45;
pub mod starccm;
mod synthetic;
pub mod uff;
pub mod variables;

use fmi2_export::unit::{no_variable, not_settable};
use fmi2_export::variables::array_index;
use fmi2_export::{Environment, Log, ModelInfo, Unit, UnitError, UnitResult, ValueReference};
use serde::{Deserialize, Serialize};

use model::{Inputs, Model, Parameters};
use variables::{vr, MAX_MODES, MAX_POINTS, MEASURING_POINTS};

/// The unit: parameters, inputs, outputs and (after initialisation) the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Windshield {
    /// Parameters as set.
    pub params: Parameters,
    /// Inputs as last set.
    pub inputs: Inputs,
    model: Option<Box<Model>>,
}

impl Default for Windshield {
    fn default() -> Self {
        Self {
            params: Parameters::table_defaults(),
            inputs: Inputs {
                speed: 400.0 / 3.6,
                ..Inputs::default()
            },
            model: None,
        }
    }
}

/// (side, 1-based index) if `vr` lies in `base + 100·stride·side + 1 … + count`.
fn indexed(vr: ValueReference, base: u32, stride: u32, count: usize) -> Option<(usize, usize)> {
    (0..2u32).find_map(|side| array_index(vr, base + stride * side, count).map(|k| (side as usize, k)))
}

/// The Real parameter or input field behind a value reference (`mut` for a mutable borrow).
macro_rules! real_field {
    ($w:expr, $vr:expr $(, $m:ident)?) => {
        match $vr {
            vr::RTOL => Some(&$($m)? $w.params.rtol),
            vr::ATOL => Some(&$($m)? $w.params.atol),
            vr::RHO_AIR => Some(&$($m)? $w.params.rho_air),
            vr::SURFACE_WIDTH => Some(&$($m)? $w.params.surface_width),
            vr::SURFACE_HEIGHT => Some(&$($m)? $w.params.surface_height),
            vr::SURFACE_DENSITY => Some(&$($m)? $w.params.surface_density),
            vr::LOAD_DT => Some(&$($m)? $w.params.load_dt),
            vr::SYNTHETIC_SCALE => Some(&$($m)? $w.params.synthetic_scale),
            vr::STIFFNESS_Y => Some(&$($m)? $w.params.stiffness_y),
            vr::STIFFNESS_Z => Some(&$($m)? $w.params.stiffness_z),
            vr::DAMPING_Y => Some(&$($m)? $w.params.damping_y),
            vr::DAMPING_Z => Some(&$($m)? $w.params.damping_z),
            vr::SPEED => Some(&$($m)? $w.inputs.speed),
            vr::BASE_DY => Some(&$($m)? $w.inputs.dy),
            vr::BASE_DZ => Some(&$($m)? $w.inputs.dz),
            vr::BASE_VY => Some(&$($m)? $w.inputs.vy),
            vr::BASE_VZ => Some(&$($m)? $w.inputs.vz),
            _ => indexed($vr, vr::P_IN, 100, MAX_POINTS).map(|(s, k)| &$($m)? $w.inputs.p[s][k]),
        }
    };
}

impl Windshield {
    /// The initialised model, if `initialize` succeeded.
    pub fn model(&self) -> Option<&Model> {
        self.model.as_deref()
    }

    fn check_inputs(&self) -> UnitResult<()> {
        match self.model.as_deref().and_then(|m| m.unused_input(&self.inputs)) {
            Some(message) => Err(UnitError::new(message)),
            None => Ok(()),
        }
    }
}

impl Unit for Windshield {
    fn model_info() -> ModelInfo {
        variables::model_info()
    }

    fn new(_env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
        Ok(Self::default())
    }

    fn initialize(&mut self, env: &Environment, log: &dyn Log) -> UnitResult<()> {
        self.model = Some(Box::new(Model::new(&self.params, env, log)?));
        self.check_inputs()
    }

    fn do_step(&mut self, current_time: f64, step_size: f64, _log: &dyn Log) -> UnitResult<()> {
        let Some(m) = self.model.as_mut() else {
            return Err(UnitError::new("do_step before initialisation"));
        };
        let t_end = current_time + step_size;
        m.step(t_end, &self.inputs, &self.params)
    }

    fn get_real(&self, vr: ValueReference) -> UnitResult<f64> {
        if let Some(v) = real_field!(self, vr) {
            return Ok(*v);
        }
        // Outputs are computed from the state on demand (0 before initialisation).
        let Some(m) = self.model.as_deref() else {
            return match vr {
                vr::FY | vr::FZ => Ok(0.0),
                _ if indexed(vr, vr::W, 200, MAX_POINTS).is_some()
                    || indexed(vr, vr::V, 200, MAX_POINTS).is_some()
                    || indexed(vr, vr::Q, 100, MAX_MODES).is_some()
                    || (vr::MP_W + 1..=vr::MP_V + MEASURING_POINTS as u32).contains(&vr) =>
                {
                    Ok(0.0)
                }
                _ => Err(no_variable("Real", vr)),
            };
        };
        let mp = |j: u32| {
            let j = (j - 1) as usize;
            m.response(j / 6, (self.params.mp_point[j] - 1) as usize)
        };
        Ok(match vr {
            vr::FY => m.forces(&self.inputs, &self.params).0,
            vr::FZ => Model::force_z(&self.inputs, &self.params),
            _ if (vr::MP_W + 1..=vr::MP_W + MEASURING_POINTS as u32).contains(&vr) => mp(vr - vr::MP_W).0,
            _ if (vr::MP_V + 1..=vr::MP_V + MEASURING_POINTS as u32).contains(&vr) => mp(vr - vr::MP_V).1,
            _ => {
                if let Some((s, k)) = indexed(vr, vr::W, 200, MAX_POINTS) {
                    m.response(s, k).0
                } else if let Some((s, k)) = indexed(vr, vr::V, 200, MAX_POINTS) {
                    m.response(s, k).1
                } else if let Some((s, i)) = indexed(vr, vr::Q, 100, MAX_MODES) {
                    m.q(s, i)
                } else {
                    return Err(no_variable("Real", vr));
                }
            }
        })
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> UnitResult<()> {
        let is_input =
            (vr::SPEED..=vr::BASE_VZ).contains(&vr) || indexed(vr, vr::P_IN, 100, MAX_POINTS).is_some();
        let Some(field) = real_field!(self, vr, mut) else {
            return Err(not_settable(vr));
        };
        *field = value;
        if is_input {
            self.check_inputs()?;
        }
        Ok(())
    }

    fn get_integer(&self, vr: ValueReference) -> UnitResult<i32> {
        let p = &self.params;
        match vr {
            vr::N_MODES => Ok(p.n_modes),
            vr::POSITION => Ok(p.position),
            vr::SEED => Ok(p.seed),
            vr::STEPS => Ok(self
                .model
                .as_ref()
                .map_or(0, |m| m.steps().min(i32::MAX as u64) as i32)),
            _ if (vr::MP_POINT + 1..=vr::MP_POINT + MEASURING_POINTS as u32).contains(&vr) => {
                Ok(p.mp_point[(vr - vr::MP_POINT - 1) as usize])
            }
            _ => Err(no_variable("Integer", vr)),
        }
    }

    fn set_integer(&mut self, vr: ValueReference, value: i32) -> UnitResult<()> {
        let p = &mut self.params;
        match vr {
            vr::N_MODES => p.n_modes = value,
            vr::POSITION => p.position = value,
            vr::SEED => p.seed = value,
            _ if (vr::MP_POINT + 1..=vr::MP_POINT + MEASURING_POINTS as u32).contains(&vr) => {
                p.mp_point[(vr - vr::MP_POINT - 1) as usize] = value;
            }
            _ => return Err(no_variable("Integer", vr)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: ValueReference) -> UnitResult<bool> {
        match vr {
            vr::PRESSURE_REPEAT => Ok(self.params.pressure_repeat),
            _ => Err(no_variable("Boolean", vr)),
        }
    }

    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> UnitResult<()> {
        match vr {
            vr::PRESSURE_REPEAT => self.params.pressure_repeat = value,
            _ => return Err(no_variable("Boolean", vr)),
        }
        Ok(())
    }

    fn get_string(&self, vr: ValueReference) -> UnitResult<String> {
        let p = &self.params;
        match vr {
            vr::MODAL_DATA => Ok(p.modal_data.clone()),
            vr::MODAL_NORMAL => Ok(p.modal_normal.clone()),
            vr::MODAL_POINTS => Ok(p.modal_points.clone()),
            vr::LOAD_SOURCE => Ok(p.load_source.clone()),
            vr::PRESSURE_FILE => Ok(p.pressure_file.clone()),
            vr::PROBE_FRAMES => Ok(p.probe_frames.clone()),
            vr::PROBE_COORDINATES => Ok(p.probe_coordinates.clone()),
            vr::INTEGRATOR => Ok(p.integrator.clone()),
            _ => Err(no_variable("String", vr)),
        }
    }

    fn set_string(&mut self, vr: ValueReference, value: &str) -> UnitResult<()> {
        let p = &mut self.params;
        let target = match vr {
            vr::MODAL_DATA => &mut p.modal_data,
            vr::MODAL_NORMAL => &mut p.modal_normal,
            vr::MODAL_POINTS => &mut p.modal_points,
            vr::LOAD_SOURCE => &mut p.load_source,
            vr::PRESSURE_FILE => &mut p.pressure_file,
            vr::PROBE_FRAMES => &mut p.probe_frames,
            vr::PROBE_COORDINATES => &mut p.probe_coordinates,
            vr::INTEGRATOR => &mut p.integrator,
            _ => return Err(no_variable("String", vr)),
        };
        *target = value.to_string();
        Ok(())
    }
}

fmi2_export::export_fmu!(Windshield);
