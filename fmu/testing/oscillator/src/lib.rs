//! Test fixture: one mass on a spring and damper to ground, optionally with a coupling spring and
//! damper to an external point whose motion is an input (Dirichlet side), and an external force input
//! (Neumann side):
//!
//! m·ẍ = −c·ẋ − k·x − kc·(x − x_in) − dc·(ẋ − v_in) + F_in,  F_out = kc·(x − x_in) + dc·(ẋ − v_in)
//!
//! (F_out is the force the coupling element exerts on the other body, positive along x). Integrated
//! with the trapezoidal rule (Newmark average acceleration) over each communication step; the forcing
//! is either held at the current inputs or, with `linear_inputs`, interpolated linearly from the inputs
//! of the previous step to the current ones — then an iterated co-simulation converges to the
//! monolithic trapezoidal solution. `fail_at` ≥ 0 makes `do_step` fail from that time on (for tests
//! of the master's error handling).

use fmi2_export::{
    unit::no_variable, DefaultExperiment, Environment, Log, ModelInfo, Unit, UnitDefinition, UnitError,
    UnitResult, Value, Variable,
};
use serde::{Deserialize, Serialize};

/// Value references.
pub mod vr {
    /// Mass, kg.
    pub const M: u32 = 0;
    /// Damping to ground, N·s/m.
    pub const C: u32 = 1;
    /// Stiffness to ground, N/m.
    pub const K: u32 = 2;
    /// Coupling stiffness, N/m.
    pub const KC: u32 = 3;
    /// Coupling damping, N·s/m.
    pub const DC: u32 = 4;
    /// Initial displacement, m.
    pub const X0: u32 = 5;
    /// Initial velocity, m/s.
    pub const V0: u32 = 6;
    /// Interpolate the inputs linearly over a step.
    pub const LINEAR_INPUTS: u32 = 7;
    /// Fail from this time on (negative: never).
    pub const FAIL_AT: u32 = 8;
    /// External force input.
    pub const F_IN: u32 = 10;
    /// Displacement of the coupling point.
    pub const X_IN: u32 = 11;
    /// Velocity of the coupling point.
    pub const V_IN: u32 = 12;
    /// Displacement output.
    pub const X: u32 = 20;
    /// Velocity output.
    pub const V: u32 = 21;
    /// Acceleration output.
    pub const A: u32 = 22;
    /// Coupling force output.
    pub const F_OUT: u32 = 23;
}

/// The inputs that force the mass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Inputs {
    f: f64,
    x: f64,
    v: f64,
}

/// The fixture unit.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Oscillator {
    m: f64,
    c: f64,
    k: f64,
    kc: f64,
    dc: f64,
    x0: f64,
    v0: f64,
    linear_inputs: bool,
    fail_at: f64,
    input: Inputs,
    previous: Inputs,
    x: f64,
    v: f64,
    initialized: bool,
}

impl Default for Oscillator {
    fn default() -> Self {
        Oscillator {
            m: 1.0,
            c: 0.0,
            k: 1.0,
            kc: 0.0,
            dc: 0.0,
            x0: 0.0,
            v0: 0.0,
            linear_inputs: false,
            fail_at: -1.0,
            input: Inputs::default(),
            previous: Inputs::default(),
            x: 0.0,
            v: 0.0,
            initialized: false,
        }
    }
}

impl Oscillator {
    fn state(&self) -> (f64, f64) {
        if self.initialized {
            (self.x, self.v)
        } else {
            (self.x0, self.v0)
        }
    }

    /// The forcing acceleration of inputs `u`.
    fn forcing(&self, u: Inputs) -> f64 {
        (u.f + self.kc * u.x + self.dc * u.v) / self.m
    }

    fn acceleration(&self) -> f64 {
        let (x, v) = self.state();
        (-(self.k + self.kc) * x - (self.c + self.dc) * v) / self.m + self.forcing(self.input)
    }

    fn coupling_force(&self) -> f64 {
        let (x, v) = self.state();
        self.kc * (x - self.input.x) + self.dc * (v - self.input.v)
    }
}

fn real(name: &str, vr: u32, start: f64, unit: &str, description: &str) -> Variable {
    Variable::parameter(name, vr, Value::Real(start), description).with_unit(unit)
}

impl Unit for Oscillator {
    fn model_info() -> ModelInfo {
        ModelInfo {
            model_name: "oscillator".into(),
            model_identifier: "oscillator".into(),
            description: "Mass-spring-damper with force/displacement coupling ports (test fixture)".into(),
            version: "1".into(),
            units: vec![
                UnitDefinition::new("1", 0, 0, 0, 0),
                UnitDefinition::new("kg", 1, 0, 0, 0),
                UnitDefinition::new("m", 0, 1, 0, 0),
                UnitDefinition::new("m/s", 0, 1, -1, 0),
                UnitDefinition::new("m/s2", 0, 1, -2, 0),
                UnitDefinition::new("N", 1, 1, -2, 0),
                UnitDefinition::new("N/m", 1, 0, -2, 0),
                UnitDefinition::new("N.s/m", 1, 0, -1, 0),
                UnitDefinition::new("s", 0, 0, 1, 0),
            ],
            log_categories: vec![],
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 1e-3,
            }),
            variables: vec![
                real("m", vr::M, 1.0, "kg", "Mass").with_range(Some(1e-12), None),
                real("c", vr::C, 0.0, "N.s/m", "Damping to ground"),
                real("k", vr::K, 1.0, "N/m", "Stiffness to ground"),
                real(
                    "kc",
                    vr::KC,
                    0.0,
                    "N/m",
                    "Stiffness of the coupling spring to the point x_in",
                ),
                real(
                    "dc",
                    vr::DC,
                    0.0,
                    "N.s/m",
                    "Damping of the coupling damper to the point x_in",
                ),
                real("x0", vr::X0, 0.0, "m", "Initial displacement"),
                real("v0", vr::V0, 0.0, "m/s", "Initial velocity"),
                Variable::parameter(
                    "linear_inputs",
                    vr::LINEAR_INPUTS,
                    Value::Boolean(false),
                    "Interpolate the inputs linearly from the previous step's values (else hold them)",
                ),
                real(
                    "fail_at",
                    vr::FAIL_AT,
                    -1.0,
                    "s",
                    "do_step fails from this time on (negative: never)",
                ),
                Variable::input("F_in", vr::F_IN, 0.0, "N", "External force on the mass, along x"),
                Variable::input("x_in", vr::X_IN, 0.0, "m", "Displacement of the coupling point"),
                Variable::input("v_in", vr::V_IN, 0.0, "m/s", "Velocity of the coupling point"),
                Variable::output("x", vr::X, "m", "Displacement of the mass"),
                Variable::output("v", vr::V, "m/s", "Velocity of the mass"),
                Variable::output("a", vr::A, "m/s2", "Acceleration of the mass"),
                Variable::output(
                    "F_out",
                    vr::F_OUT,
                    "N",
                    "Force of the coupling element on the body at x_in, along x: kc(x-x_in)+dc(v-v_in)",
                ),
            ],
        }
    }

    fn new(_env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
        Ok(Self::default())
    }

    fn initialize(&mut self, _env: &Environment, _log: &dyn Log) -> UnitResult<()> {
        self.x = self.x0;
        self.v = self.v0;
        self.previous = self.input;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &dyn Log) -> UnitResult<()> {
        if self.fail_at >= 0.0 && t + h > self.fail_at {
            return Err(UnitError::new(format!(
                "fixture failure requested at t = {} (step from t = {t})",
                self.fail_at
            )));
        }
        let w = (self.k + self.kc) / self.m;
        let z = (self.c + self.dc) / self.m;
        let f1 = self.forcing(self.input);
        let f0 = if self.linear_inputs {
            self.forcing(self.previous)
        } else {
            f1
        };
        // (I − h/2·A)·s₁ = (I + h/2·A)·s₀ + h/2·(b₀ + b₁), A = [[0, 1], [−w, −z]], b = [0, f].
        let r = h / 2.0;
        let rhs_x = self.x + r * self.v;
        let rhs_v = self.v + r * (-w * self.x - z * self.v) + r * (f0 + f1);
        // [[1, −r], [r·w, 1 + r·z]]·[x, v] = [rhs_x, rhs_v]
        let det = 1.0 + r * z + r * r * w;
        self.x = ((1.0 + r * z) * rhs_x + r * rhs_v) / det;
        self.v = (rhs_v - r * w * rhs_x) / det;
        self.previous = self.input;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> UnitResult<f64> {
        Ok(match vr {
            vr::M => self.m,
            vr::C => self.c,
            vr::K => self.k,
            vr::KC => self.kc,
            vr::DC => self.dc,
            vr::X0 => self.x0,
            vr::V0 => self.v0,
            vr::FAIL_AT => self.fail_at,
            vr::F_IN => self.input.f,
            vr::X_IN => self.input.x,
            vr::V_IN => self.input.v,
            vr::X => self.state().0,
            vr::V => self.state().1,
            vr::A => self.acceleration(),
            vr::F_OUT => self.coupling_force(),
            _ => return Err(no_variable("Real", vr)),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> UnitResult<()> {
        match vr {
            vr::M => self.m = value,
            vr::C => self.c = value,
            vr::K => self.k = value,
            vr::KC => self.kc = value,
            vr::DC => self.dc = value,
            vr::X0 => self.x0 = value,
            vr::V0 => self.v0 = value,
            vr::FAIL_AT => self.fail_at = value,
            vr::F_IN => self.input.f = value,
            vr::X_IN => self.input.x = value,
            vr::V_IN => self.input.v = value,
            _ => return Err(no_variable("Real", vr)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: u32) -> UnitResult<bool> {
        match vr {
            vr::LINEAR_INPUTS => Ok(self.linear_inputs),
            _ => Err(no_variable("Boolean", vr)),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> UnitResult<()> {
        match vr {
            vr::LINEAR_INPUTS => self.linear_inputs = value,
            _ => return Err(no_variable("Boolean", vr)),
        }
        Ok(())
    }
}

fmi2_export::export_fmu!(Oscillator);
