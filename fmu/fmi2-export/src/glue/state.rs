//! FMU states: snapshots (get, set, free) and their serialisation, tagged so foreign pointers are refused.

use super::*;

pub(super) unsafe fn snapshot_ref<'a, U: Unit>(
    model: &Model,
    state: fmi2FMUstate,
) -> Result<&'a mut Snapshot<U>, String> {
    if state.is_null() {
        return Err("the FMU state is NULL".to_string());
    }
    let header = &*state.cast::<SnapshotHeader>();
    if header.magic != SNAPSHOT_MAGIC {
        return Err(format!(
            "{state:p} is not an FMU state of this FMU (or was freed)"
        ));
    }
    if header.type_id != TypeId::of::<U>() || header.guid != model.guid {
        return Err(format!("{state:p} is an FMU state of another FMU"));
    }
    Ok(&mut *state.cast::<Snapshot<U>>())
}

/// `fmi2GetFMUstate`: a new snapshot, or overwrite the one `*state` points to.
pub unsafe fn fmi2_get_fmu_state<U: Unit>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guarded::<U>(c, "fmi2GetFMUstate", |inst| {
        inst.require(&[
            Phase::Instantiated,
            Phase::InitializationMode,
            Phase::StepComplete,
            Phase::Terminated,
        ])?;
        if state.is_null() {
            return Err("the FMUstate pointer is NULL".to_string());
        }
        if (*state).is_null() {
            let snap = Box::new(Snapshot {
                header: SnapshotHeader {
                    magic: SNAPSHOT_MAGIC,
                    type_id: TypeId::of::<U>(),
                    guid: inst.model.guid.clone(),
                },
                glue: inst.glue.clone(),
                unit: inst.unit.clone(),
            });
            *state = Box::into_raw(snap).cast();
        } else {
            // Overwritten in place: a unit's `clone_from` may reuse the snapshot's buffers.
            let snap = snapshot_ref::<U>(&inst.model, *state)?;
            snap.glue.clone_from(&inst.glue);
            snap.unit.clone_from(&inst.unit);
        }
        Ok(fmi2OK)
    })
}

/// `fmi2SetFMUstate`: restore a snapshot of this FMU (also out of the error state).
pub unsafe fn fmi2_set_fmu_state<U: Unit>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    guarded::<U>(c, "fmi2SetFMUstate", |inst| {
        inst.require(ANY_PHASE)?;
        let snap = snapshot_ref::<U>(&inst.model, state)?;
        inst.unit.clone_from(&snap.unit);
        inst.glue.clone_from(&snap.glue);
        Ok(fmi2OK)
    })
}

/// `fmi2FreeFMUstate`: release a snapshot and set `*state` to NULL; NULL is a no-op.
pub unsafe fn fmi2_free_fmu_state<U: Unit>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guarded::<U>(c, "fmi2FreeFMUstate", |inst| {
        if state.is_null() || (*state).is_null() {
            return Ok(fmi2OK);
        }
        let snap = snapshot_ref::<U>(&inst.model, *state)?;
        snap.header.magic = 0;
        drop(Box::from_raw(snap as *mut Snapshot<U>));
        *state = std::ptr::null_mut();
        Ok(fmi2OK)
    })
}

pub(super) fn serialize<U: Unit>(snap: &Snapshot<U>) -> Result<Vec<u8>, String> {
    postcard::to_stdvec(&(SERIAL_MAGIC, &snap.header.guid, &snap.glue, &snap.unit))
        .map_err(|e| format!("serializing the FMU state failed: {e}"))
}

pub(super) fn deserialize<U: Unit>(model: &Model, bytes: &[u8]) -> Result<Snapshot<U>, String> {
    let ((magic, guid), _): ((u64, String), _) =
        postcard::take_from_bytes(bytes).map_err(|e| format!("not a serialized FMU state: {e}"))?;
    if magic != SERIAL_MAGIC {
        return Err("not a serialized FMU state of this FMU (wrong magic number)".to_string());
    }
    if guid != model.guid {
        return Err(format!(
            "the serialized FMU state belongs to the FMU with GUID {guid}, not {}",
            model.guid
        ));
    }
    let ((_, _, glue, unit), rest): ((u64, String, GlueState, U), _) =
        postcard::take_from_bytes(bytes).map_err(|e| format!("the serialized FMU state is corrupt: {e}"))?;
    if rest.iter().any(|&b| b != 0) {
        return Err(format!(
            "the serialized FMU state has {} unexpected trailing bytes",
            rest.len()
        ));
    }
    let times_ok = glue.time.is_finite()
        && glue.start_time.is_finite()
        && glue.stop_time.iter().all(|x| x.is_finite())
        && glue.tolerance.iter().all(|x| x.is_finite());
    if !times_ok {
        return Err("the serialized FMU state is corrupt: non-finite times".to_string());
    }
    Ok(Snapshot {
        header: SnapshotHeader {
            magic: SNAPSHOT_MAGIC,
            type_id: TypeId::of::<U>(),
            guid: model.guid.clone(),
        },
        glue,
        unit,
    })
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn fmi2_serialized_fmu_state_size<U: Unit>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded::<U>(c, "fmi2SerializedFMUstateSize", |inst| {
        if size.is_null() {
            return Err("size is NULL".to_string());
        }
        let snap = snapshot_ref::<U>(&inst.model, state)?;
        *size = serialize(snap)?.len();
        Ok(fmi2OK)
    })
}

/// `fmi2SerializeFMUstate`: `size` must be at least the serialized size (the rest is zeroed).
pub unsafe fn fmi2_serialize_fmu_state<U: Unit>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded::<U>(c, "fmi2SerializeFMUstate", |inst| {
        let snap = snapshot_ref::<U>(&inst.model, state)?;
        let bytes = serialize(snap)?;
        if size < bytes.len() {
            return Err(format!(
                "the buffer of {size} bytes is smaller than the {} needed",
                bytes.len()
            ));
        }
        let out = slice_mut(serialized_state.cast::<u8>(), size, "serializedState")?;
        let (head, tail) = out.split_at_mut(bytes.len());
        head.copy_from_slice(&bytes);
        tail.fill(0);
        Ok(fmi2OK)
    })
}

/// `fmi2DeSerializeFMUstate`: a new snapshot in `*state`; garbage answers `fmi2Error`.
pub unsafe fn fmi2_de_serialize_fmu_state<U: Unit>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<U>(c, "fmi2DeSerializeFMUstate", |inst| {
        if state.is_null() {
            return Err("the FMUstate pointer is NULL".to_string());
        }
        let bytes = slice(serialized_state.cast::<u8>(), size, "serializedState")?;
        let snap = deserialize::<U>(&inst.model, bytes)?;
        *state = Box::into_raw(Box::new(snap)).cast();
        Ok(fmi2OK)
    })
}
