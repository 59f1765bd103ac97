//! The instantiated system the algorithms drive: one instance per component, the values exchanged
//! along the connections (batched per unit and base type), and the primitive moves
//! `gather → write → step → read`.

use std::collections::HashMap;

use crate::fmi2::{BaseType, Fmi2Error, Instance, StateId, Value};
use crate::system::Resolved;

use super::RunError;

/// Values of one unit's variables of the three numeric base types, read or written in one batch each.
#[derive(Debug, Default, Clone)]
pub struct Ports {
    real: Vec<u32>,
    reals: Vec<f64>,
    integer: Vec<u32>,
    integers: Vec<i32>,
    boolean: Vec<u32>,
    booleans: Vec<bool>,
    index: HashMap<(BaseType, u32), usize>,
}

impl Ports {
    /// Adds (once) the variable and returns its slot within its base type.
    pub fn add(&mut self, base: BaseType, vr: u32) -> usize {
        if let Some(&i) = self.index.get(&(base, vr)) {
            return i;
        }
        let i = match base {
            BaseType::Real => {
                self.real.push(vr);
                self.reals.push(0.0);
                self.real.len() - 1
            }
            BaseType::Integer => {
                self.integer.push(vr);
                self.integers.push(0);
                self.integer.len() - 1
            }
            BaseType::Boolean | BaseType::String => {
                self.boolean.push(vr);
                self.booleans.push(false);
                self.boolean.len() - 1
            }
        };
        self.index.insert((base, vr), i);
        i
    }

    /// The value in slot `i` of type `base`, as a number (Booleans 0/1).
    pub fn get(&self, base: BaseType, i: usize) -> f64 {
        match base {
            BaseType::Real => self.reals.get(i).copied().unwrap_or(f64::NAN),
            BaseType::Integer => self.integers.get(i).map_or(f64::NAN, |&v| f64::from(v)),
            BaseType::Boolean | BaseType::String => {
                self.booleans.get(i).map_or(f64::NAN, |&b| f64::from(u8::from(b)))
            }
        }
    }

    /// Stores a number into slot `i` of type `base` (rounded for Integer, ≠ 0 for Boolean).
    pub fn set(&mut self, base: BaseType, i: usize, value: f64) {
        match base {
            BaseType::Real => {
                if let Some(v) = self.reals.get_mut(i) {
                    *v = value;
                }
            }
            BaseType::Integer => {
                if let Some(v) = self.integers.get_mut(i) {
                    // Values came from an fmi2Integer or were relaxed between two of them.
                    #[allow(clippy::cast_possible_truncation)]
                    let rounded = value.round().clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32;
                    *v = rounded;
                }
            }
            BaseType::Boolean | BaseType::String => {
                if let Some(v) = self.booleans.get_mut(i) {
                    *v = value != 0.0;
                }
            }
        }
    }

    fn is_empty(&self) -> bool {
        self.real.is_empty() && self.integer.is_empty() && self.boolean.is_empty()
    }

    fn read(&mut self, inst: &mut Instance) -> Result<(), Fmi2Error> {
        if !self.real.is_empty() {
            inst.get_real(&self.real, &mut self.reals)?;
        }
        if !self.integer.is_empty() {
            inst.get_integer(&self.integer, &mut self.integers)?;
        }
        if !self.boolean.is_empty() {
            inst.get_boolean(&self.boolean, &mut self.booleans)?;
        }
        Ok(())
    }

    fn write(&self, inst: &mut Instance) -> Result<(), Fmi2Error> {
        if !self.real.is_empty() {
            inst.set_real(&self.real, &self.reals)?;
        }
        if !self.integer.is_empty() {
            inst.set_integer(&self.integer, &self.integers)?;
        }
        if !self.boolean.is_empty() {
            inst.set_boolean(&self.boolean, &self.booleans)?;
        }
        Ok(())
    }

    /// Whether every Real value is finite (a pass without branches, before [`Ports::non_finite`]).
    pub fn all_finite(&self) -> bool {
        self.reals.iter().fold(true, |all, v| all & v.is_finite())
    }

    /// Every Real value that is NaN or infinite: (value reference, value).
    pub fn non_finite(&self) -> impl Iterator<Item = (u32, f64)> + '_ {
        self.real
            .iter()
            .zip(&self.reals)
            .filter(|(_, v)| !v.is_finite())
            .map(|(&vr, &v)| (vr, v))
    }

    /// All values as numbers, in slot order (Real, then Integer, then Boolean).
    pub fn values(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&self.reals);
        out.extend(self.integers.iter().map(|&v| f64::from(v)));
        out.extend(self.booleans.iter().map(|&b| f64::from(u8::from(b))));
    }

    /// Sets all values from numbers in [`Ports::values`] order; returns how many were used.
    pub fn set_values(&mut self, values: &[f64]) -> usize {
        let (nr, ni, nb) = (self.reals.len(), self.integers.len(), self.booleans.len());
        for (i, v) in values.iter().take(nr).enumerate() {
            self.reals[i] = *v;
        }
        for i in 0..ni {
            if let Some(&v) = values.get(nr + i) {
                self.set(BaseType::Integer, i, v);
            }
        }
        for i in 0..nb {
            if let Some(&v) = values.get(nr + ni + i) {
                self.set(BaseType::Boolean, i, v);
            }
        }
        nr + ni + nb
    }
}

/// One connection seen from its destination.
#[derive(Debug, Clone, Copy)]
struct Incoming {
    base: BaseType,
    from_unit: usize,
    from_slot: usize,
    to_slot: usize,
    /// Unit conversion and linear transformation: `factor · value + offset`.
    linear: Option<(f64, f64)>,
}

impl Incoming {
    /// The value as it arrives at the input.
    #[inline]
    fn arrive(&self, value: f64) -> f64 {
        match self.linear {
            None => value,
            Some((factor, offset)) => factor * value + offset,
        }
    }
}

/// A connection resolved once for direct reads of its source and writes of its input buffer
/// ([`Coupled::route`]): what [`Coupled::incoming_value`] and [`Coupled::set_incoming`] look up per call.
#[derive(Debug, Clone, Copy)]
pub struct Route {
    to_unit: usize,
    incoming: Incoming,
}

/// One instantiated component: its instance, the variables read after each step (connection sources
/// and recorded variables) and the inputs written before each step.
#[derive(Debug)]
pub struct Slot {
    /// The instance.
    pub instance: Instance,
    /// Variables read after initialization and after every step.
    pub observed: Ports,
    /// Inputs fed by connections.
    pub inputs: Ports,
    incoming: Vec<Incoming>,
    saved: Option<StateId>,
}

impl Slot {
    /// Writes the inputs, steps, reads the observed variables.
    pub fn advance(&mut self, t: f64, h: f64, no_rollback: bool) -> Result<(), Fmi2Error> {
        self.inputs.write(&mut self.instance)?;
        self.instance.do_step(t, h, no_rollback)?;
        self.observed.read(&mut self.instance)
    }

    /// Writes the inputs and steps, without reading the observed variables ([`Slot::read_observed`]
    /// completes [`Slot::advance`]).
    pub fn write_and_step(&mut self, t: f64, h: f64, no_rollback: bool) -> Result<(), Fmi2Error> {
        self.inputs.write(&mut self.instance)?;
        self.instance.do_step(t, h, no_rollback)
    }

    /// Reads the observed variables now (e.g. after a step the unit discarded).
    pub fn read_observed(&mut self) -> Result<(), Fmi2Error> {
        self.observed.read(&mut self.instance)
    }

    /// Saves the instance's FMU state (reusing its slot).
    pub fn save(&mut self) -> Result<(), Fmi2Error> {
        self.saved = Some(self.instance.save_state(self.saved)?);
        Ok(())
    }

    /// Restores the state saved last.
    pub fn restore(&mut self) -> Result<(), Fmi2Error> {
        match self.saved {
            Some(id) => self.instance.restore_state(id),
            None => Ok(()),
        }
    }
}

/// The instantiated system.
#[derive(Debug)]
pub struct Coupled {
    /// One slot per component, in the system's order.
    pub slots: Vec<Slot>,
    /// Component names, in order.
    pub names: Vec<String>,
    /// Communication time the units are at.
    pub time: f64,
}

impl Coupled {
    /// Instantiates every component and prepares the connection tables.
    pub fn instantiate(resolved: &Resolved, logging: bool) -> Result<Coupled, RunError> {
        Coupled::instantiate_with(resolved, logging, false)
    }

    /// [`Coupled::instantiate`]; with `isolate` every instance runs in a child process of its own
    /// ([`crate::fmi2::isolate`]).
    pub fn instantiate_with(resolved: &Resolved, logging: bool, isolate: bool) -> Result<Coupled, RunError> {
        let mut slots = Vec::new();
        for c in &resolved.components {
            let instance = if isolate {
                c.fmu.instantiate_isolated(&c.name, logging)
            } else {
                c.fmu.instantiate(&c.name, logging)
            }
            .map_err(|e| RunError::unit(f64::NAN, e))?;
            slots.push(Slot {
                instance,
                observed: Ports::default(),
                inputs: Ports::default(),
                incoming: Vec::new(),
                saved: None,
            });
        }
        for link in &resolved.links {
            let from_slot = slots[link.from_unit].observed.add(link.base, link.from_vr);
            let to_slot = slots[link.to_unit].inputs.add(link.base, link.to_vr);
            slots[link.to_unit].incoming.push(Incoming {
                base: link.base,
                from_unit: link.from_unit,
                from_slot,
                to_slot,
                linear: link.linear,
            });
        }
        Ok(Coupled {
            slots,
            names: resolved.components.iter().map(|c| c.name.clone()).collect(),
            time: f64::NAN,
        })
    }

    /// Every observed Real value that is NaN or infinite: (unit, variable name, value).
    pub fn non_finite(&self) -> Vec<(usize, String, f64)> {
        let mut found = Vec::new();
        for (u, slot) in self.slots.iter().enumerate() {
            if slot.observed.all_finite() {
                continue;
            }
            for (vr, v) in slot.observed.non_finite() {
                let name = slot
                    .instance
                    .description()
                    .by_vr(BaseType::Real, vr)
                    .map_or_else(|| format!("Real #{vr}"), |var| var.name.clone());
                found.push((u, name, v));
            }
        }
        found
    }

    /// Observes a variable (read after every step); returns its slot.
    pub fn observe(&mut self, unit: usize, base: BaseType, vr: u32) -> usize {
        self.slots[unit].observed.add(base, vr)
    }

    /// The last value read of an observed variable.
    pub fn value(&self, unit: usize, base: BaseType, slot: usize) -> f64 {
        self.slots[unit].observed.get(base, slot)
    }

    /// Copies the newest values of the connected outputs into unit `u`'s input buffer.
    pub fn gather(&mut self, u: usize) {
        for k in 0..self.slots[u].incoming.len() {
            self.gather_one(u, k);
        }
    }

    /// As [`Coupled::gather`] for the connections `ks` into unit `u` only.
    pub fn gather_some(&mut self, u: usize, ks: &[usize]) {
        for &k in ks {
            self.gather_one(u, k);
        }
    }

    /// The newest value at the source of the `k`-th connection into unit `u`, into its input buffer.
    #[inline]
    fn gather_one(&mut self, u: usize, k: usize) {
        let i = self.slots[u].incoming[k];
        let value = i.arrive(self.slots[i.from_unit].observed.get(i.base, i.from_slot));
        self.slots[u].inputs.set(i.base, i.to_slot, value);
    }

    /// The number of connections feeding unit `u`.
    pub fn incoming(&self, u: usize) -> usize {
        self.slots[u].incoming.len()
    }

    /// The unit the `k`-th connection into unit `u` comes from.
    pub fn incoming_from(&self, u: usize, k: usize) -> usize {
        self.slots[u].incoming[k].from_unit
    }

    /// The newest value at the source of the `k`-th connection into unit `u`, as it arrives at the
    /// input (unit conversion and linear transformation applied).
    pub fn incoming_value(&self, u: usize, k: usize) -> f64 {
        let i = self.slots[u].incoming[k];
        i.arrive(self.slots[i.from_unit].observed.get(i.base, i.from_slot))
    }

    /// Overrides the input buffer of the `k`-th connection into unit `u`.
    pub fn set_incoming(&mut self, u: usize, k: usize, value: f64) {
        let i = self.slots[u].incoming[k];
        self.slots[u].inputs.set(i.base, i.to_slot, value);
    }

    /// The `k`-th connection into unit `u`, resolved for [`Coupled::route_values`] and
    /// [`Coupled::set_routes`].
    pub fn route(&self, u: usize, k: usize) -> Route {
        Route {
            to_unit: u,
            incoming: self.slots[u].incoming[k],
        }
    }

    /// Replaces `out` by [`Coupled::incoming_value`] of every route, in order.
    pub fn route_values(&self, routes: &[Route], out: &mut Vec<f64>) {
        out.clear();
        out.extend(routes.iter().map(|r| {
            let i = &r.incoming;
            i.arrive(self.slots[i.from_unit].observed.get(i.base, i.from_slot))
        }));
    }

    /// [`Coupled::gather`] along the given routes only.
    pub fn gather_routes(&mut self, routes: &[Route]) {
        for r in routes {
            let i = &r.incoming;
            let value = i.arrive(self.slots[i.from_unit].observed.get(i.base, i.from_slot));
            self.slots[r.to_unit].inputs.set(i.base, i.to_slot, value);
        }
    }

    /// [`Coupled::set_incoming`] of every route to the value at the same position.
    pub fn set_routes(&mut self, routes: &[Route], values: &[f64]) {
        for (r, &value) in routes.iter().zip(values) {
            let i = &r.incoming;
            self.slots[r.to_unit].inputs.set(i.base, i.to_slot, value);
        }
    }

    /// Setup, parameters, initialization with a few sweeps of exchanging values along the connections
    /// (so that initial outputs that depend on inputs are consistent), and the first read.
    pub fn initialize(
        &mut self,
        resolved: &Resolved,
        start: f64,
        stop: Option<f64>,
        tolerance: Option<f64>,
    ) -> Result<(), RunError> {
        let fail = |e| RunError::unit(start, e);
        for (slot, c) in self.slots.iter_mut().zip(&resolved.components) {
            let inst = &mut slot.instance;
            inst.setup_experiment(tolerance, start, stop).map_err(fail)?;
            for (_, vr, value) in &c.parameters {
                inst.set(*vr, value).map_err(fail)?;
            }
            inst.enter_initialization_mode().map_err(fail)?;
        }
        let connected = self.slots.iter().any(|s| !s.inputs.is_empty());
        if connected {
            // Values settle after as many sweeps as the longest chain of direct feedthrough; the
            // number of units bounds it for acyclic systems.
            let sweeps = self.slots.len().min(8);
            for _ in 0..sweeps {
                for slot in &mut self.slots {
                    slot.observed.read(&mut slot.instance).map_err(fail)?;
                }
                for u in 0..self.slots.len() {
                    self.gather(u);
                    let slot = &mut self.slots[u];
                    slot.inputs.write(&mut slot.instance).map_err(fail)?;
                }
            }
        }
        for slot in &mut self.slots {
            slot.instance.exit_initialization_mode().map_err(fail)?;
        }
        for slot in &mut self.slots {
            slot.observed.read(&mut slot.instance).map_err(fail)?;
        }
        self.time = start;
        Ok(())
    }

    /// Sets one variable now (e.g. a tunable parameter between steps).
    pub fn set(&mut self, unit: usize, vr: u32, value: &Value) -> Result<(), RunError> {
        let t = self.time;
        self.slots[unit]
            .instance
            .set(vr, value)
            .map_err(|e| RunError::unit(t, e))
    }

    /// All connected inputs of all units as one vector (for convergence tests).
    pub fn inputs(&self, out: &mut Vec<f64>) {
        out.clear();
        for s in &self.slots {
            s.inputs.values(out);
        }
    }

    /// Terminates every instance that can be terminated.
    pub fn terminate(&mut self) -> Result<(), RunError> {
        let t = self.time;
        for slot in &mut self.slots {
            slot.instance.terminate().map_err(|e| RunError::unit(t, e))?;
        }
        Ok(())
    }
}
