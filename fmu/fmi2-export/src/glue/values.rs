//! fmi2Get*/fmi2Set* of Real, Integer, Boolean and String values: phase, range and type checks.

use super::*;

pub(super) unsafe fn set_values<U: Unit, T: Copy>(
    c: fmi2Component,
    fname: &'static str,
    t: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    values: *const T,
    convert: impl Fn(T) -> Result<Value, String>,
) -> fmi2Status {
    guarded::<U>(c, fname, |inst| {
        inst.require(SET_PHASES)?;
        let vrs = slice(vr, nvr, "vr")?;
        let values = slice(values, nvr, "value")?;
        let mut staged = Vec::with_capacity(nvr);
        for (&r, &raw) in vrs.iter().zip(values) {
            let v = inst.model.lookup(t, r)?;
            check_settable(v, inst.glue.phase)?;
            let value = convert(raw).map_err(|e| format!("{e} for {}", describe(v)))?;
            check_value(v, &value)?;
            staged.push((v, value));
        }
        for (v, value) in staged {
            set_value(&mut inst.unit, v, &value).map_err(|e| format!("setting '{}' failed: {e}", v.name))?;
        }
        Ok(fmi2OK)
    })
}

pub(super) unsafe fn get_values<U: Unit, T>(
    c: fmi2Component,
    fname: &'static str,
    t: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    values: *mut T,
    fetch: impl Fn(&U, u32) -> UnitResult<T>,
) -> fmi2Status {
    guarded::<U>(c, fname, |inst| {
        inst.require(GET_PHASES)?;
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(values, nvr, "value")?;
        for (&r, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = inst.model.lookup(t, r)?;
            *slot = fetch(&inst.unit, r).map_err(|e| format!("getting '{}' failed: {e}", v.name))?;
        }
        Ok(fmi2OK)
    })
}

/// `fmi2GetReal`: after initialisation a non-finite value is never handed out silently — the call
/// answers `fmi2Error` naming the variable and the time (a unit whose state has diverged).
pub unsafe fn fmi2_get_real<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetReal", |inst| {
        inst.require(GET_PHASES)?;
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        let checked = matches!(inst.glue.phase, Phase::StepComplete | Phase::Terminated);
        let Instance {
            model,
            unit,
            get_positions,
            ..
        } = &mut *inst;
        // Every variable known: the values alone; any failure is reported by the full loop below.
        if get_positions.of(model, vrs).is_some()
            && unit.get_reals(vrs, out).is_ok()
            && (!checked || out.iter().all(|x| x.is_finite()))
        {
            return Ok(fmi2OK);
        }
        for (&r, slot) in vrs.iter().zip(out.iter_mut()) {
            let i = inst.model.position(VarType::Real, r)?;
            let name = |inst: &Instance<U>| inst.model.info.variables[i].name.clone();
            let x = inst
                .unit
                .get_real(r)
                .map_err(|e| format!("getting '{}' failed: {e}", name(inst)))?;
            if checked && !x.is_finite() {
                return Err(format!(
                    "'{}' is {x} at t = {:?}: the unit's state is not finite",
                    name(inst),
                    inst.glue.time
                ));
            }
            *slot = x;
        }
        Ok(fmi2OK)
    })
}

/// `fmi2GetInteger`.
pub unsafe fn fmi2_get_integer<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values::<U, _>(c, "fmi2GetInteger", VarType::Integer, vr, nvr, value, |u, r| {
        u.get_integer(r)
    })
}

/// `fmi2GetBoolean`.
pub unsafe fn fmi2_get_boolean<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values::<U, _>(c, "fmi2GetBoolean", VarType::Boolean, vr, nvr, value, |u, r| {
        u.get_boolean(r).map(fmi2Boolean::from)
    })
}

/// `fmi2GetString`: the strings stay valid until the next `fmi2GetString` on this instance.
pub unsafe fn fmi2_get_string<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetString", |inst| {
        inst.require(GET_PHASES)?;
        inst.strings.clear();
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        let mut fetched = Vec::with_capacity(nvr);
        for &r in vrs {
            let v = inst.model.lookup(VarType::String, r)?;
            let s = inst
                .unit
                .get_string(r)
                .map_err(|e| format!("getting '{}' failed: {e}", v.name))?;
            let cs = CString::new(s).map_err(|_| format!("the value of '{}' contains a NUL byte", v.name))?;
            fetched.push(cs);
        }
        inst.strings = fetched;
        for (slot, s) in out.iter_mut().zip(&inst.strings) {
            *slot = s.as_ptr();
        }
        Ok(fmi2OK)
    })
}

/// `fmi2SetReal`: every value must be finite and within the declared range.
pub unsafe fn fmi2_set_real<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded::<U>(c, "fmi2SetReal", |inst| {
        inst.require(SET_PHASES)?;
        let vrs = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        let phase = inst.glue.phase;
        let Instance {
            model, set_positions, ..
        } = &mut *inst;
        let known = set_positions.of(model, vrs);
        let admitted = known.is_some_and(|at| {
            at.iter()
                .zip(values)
                .all(|(&i, &x)| model.limits[i].admits(phase, x))
        });
        // Every value is checked before any is set; the messages come from the full checks.
        for (&r, &x) in vrs.iter().zip(values).filter(|_| !admitted) {
            let i = inst.model.position(VarType::Real, r)?;
            if !inst.model.limits[i].admits(phase, x) {
                let v = &inst.model.info.variables[i];
                check_settable(v, phase)?;
                check_value(v, &Value::Real(x))?;
            }
        }
        if inst.unit.set_reals(vrs, values).is_ok() {
            return Ok(fmi2OK);
        }
        // Name the value that failed: set again one by one (the ones before it set as before).
        for (&r, &x) in vrs.iter().zip(values) {
            if let Err(e) = inst.unit.set_real(r, x) {
                let v = inst.model.lookup(VarType::Real, r)?;
                return Err(format!("setting '{}' failed: {e}", v.name));
            }
        }
        Err("setting the values failed, and then succeeded one by one".to_string())
    })
}

/// `fmi2SetInteger`: every value must be within the declared range.
pub unsafe fn fmi2_set_integer<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values::<U, _>(c, "fmi2SetInteger", VarType::Integer, vr, nvr, value, |i| {
        Ok(Value::Integer(i))
    })
}

/// `fmi2SetBoolean`: any nonzero value is true.
pub unsafe fn fmi2_set_boolean<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values::<U, _>(c, "fmi2SetBoolean", VarType::Boolean, vr, nvr, value, |b| {
        Ok(Value::Boolean(b != 0))
    })
}

/// `fmi2SetString`: every value must be non-NULL UTF-8.
pub unsafe fn fmi2_set_string<U: Unit>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set_values::<U, _>(c, "fmi2SetString", VarType::String, vr, nvr, value, |p| {
        // SAFETY: the importer passes NUL-terminated strings or NULL (checked).
        unsafe { c_str(p, "the string") }.map(|s| Value::String(s.to_string()))
    })
}
