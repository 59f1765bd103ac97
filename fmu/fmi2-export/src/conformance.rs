//! Checks every unit crate runs in its tests: the committed modelDescription.xml is what the
//! variable table generates, and the Rust-side defaults equal the table's start values.

use std::path::Path;

use crate::description::{model_description_xml, validate};
use crate::unit::Unit;
use crate::variables::Value;

/// Compare `<workspace>/modelDescription/<modelIdentifier>.xml` with the generated description
/// (rewriting it first when the environment variable `RAILCOSIM_BLESS` is set).
pub fn committed_description_matches<U: Unit>(workspace: &Path) -> Result<(), String> {
    let info = U::model_info();
    validate(&info)?;
    let xml = model_description_xml(&info);
    let id = &info.model_identifier;
    let path = workspace.join("modelDescription").join(format!("{id}.xml"));
    if std::env::var_os("RAILCOSIM_BLESS").is_some() {
        std::fs::write(&path, &xml).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let committed = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if committed != xml {
        return Err(format!(
            "{} drifted from the variable table: regenerate it with \
             RAILCOSIM_BLESS=1 cargo test -p {id} --test model_description",
            path.display()
        ));
    }
    Ok(())
}

/// Check that `unit` (freshly constructed) holds every start value of the variable table.
pub fn defaults_match_start_values<U: Unit>(unit: &U) -> Result<(), String> {
    for v in U::model_info().variables {
        let Some(start) = v.start else { continue };
        let got = match start {
            Value::Real(_) => unit.get_real(v.vr).map(Value::Real),
            Value::Integer(_) => unit.get_integer(v.vr).map(Value::Integer),
            Value::Boolean(_) => unit.get_boolean(v.vr).map(Value::Boolean),
            Value::String(_) => unit.get_string(v.vr).map(Value::String),
        }
        .map_err(|e| format!("{}: {e}", v.name))?;
        if got != start {
            return Err(format!(
                "{}: the unit holds {got:?}, the table says {start:?}",
                v.name
            ));
        }
    }
    Ok(())
}
