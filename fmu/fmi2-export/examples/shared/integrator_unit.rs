// An integrator y' = gain·u, shared by the example FMU and the C-ABI test (which needs its GUID).

use fmi2_export::{
    unit::no_variable, Environment, Log, ModelInfo, Unit, UnitDefinition, UnitResult, Value, Variable,
};
use serde::{Deserialize, Serialize};

/// The example unit.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Integrator {
    gain: f64,
    u: f64,
    y: f64,
}

impl Unit for Integrator {
    fn model_info() -> ModelInfo {
        ModelInfo {
            model_name: "Integrator".into(),
            model_identifier: "integrator_fmu".into(),
            description: "y' = gain·u".into(),
            version: "1".into(),
            units: vec![UnitDefinition::new("1", 0, 0, 0, 0)],
            log_categories: vec![],
            default_experiment: None,
            variables: vec![
                Variable::parameter("gain", 0, Value::Real(2.0), "gain").with_unit("1"),
                Variable::input("u", 1, 1.0, "1", "input"),
                Variable::output("y", 2, "1", "integral"),
            ],
        }
    }
    fn new(_env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
        Ok(Self::default())
    }
    fn initialize(&mut self, _env: &Environment, _log: &dyn Log) -> UnitResult<()> {
        self.y = 0.0;
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64, log: &dyn Log) -> UnitResult<()> {
        self.y += self.gain * self.u * h;
        log.info("stepped");
        Ok(())
    }
    fn get_real(&self, vr: u32) -> UnitResult<f64> {
        match vr {
            0 => Ok(self.gain),
            1 => Ok(self.u),
            2 => Ok(self.y),
            _ => Err(no_variable("Real", vr)),
        }
    }
    fn set_real(&mut self, vr: u32, value: f64) -> UnitResult<()> {
        match vr {
            0 => self.gain = value,
            1 => self.u = value,
            _ => return Err(no_variable("Real", vr)),
        }
        Ok(())
    }
}
