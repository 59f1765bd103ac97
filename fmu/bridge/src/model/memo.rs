//! The last value computed for a key, shared by a model and its FMU-state snapshots: the sweeps of
//! one macro step ask again for what the first one computed. Not serialised, not compared.

use std::sync::{Arc, Mutex};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The value of the last key asked.
#[derive(Debug)]
pub(super) struct LastValue<K, V>(Mutex<Option<(K, Arc<V>)>>);

impl<K, V> Default for LastValue<K, V> {
    fn default() -> Self {
        Self(Mutex::new(None))
    }
}

impl<K: PartialEq, V> LastValue<K, V> {
    /// The value for `key`, from the memo if it is the last key asked, else from `make`.
    pub(super) fn get(&self, key: K, make: impl FnOnce() -> V) -> Arc<V> {
        let Ok(mut last) = self.0.lock() else {
            return Arc::new(make());
        };
        if let Some((k, v)) = last.as_ref() {
            if *k == key {
                return Arc::clone(v);
            }
        }
        let v = Arc::new(make());
        *last = Some((key, Arc::clone(&v)));
        v
    }
}

impl<K, V> PartialEq for LastValue<K, V> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl<K, V> Serialize for LastValue<K, V> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_unit()
    }
}

impl<'de, K, V> Deserialize<'de> for LastValue<K, V> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        <()>::deserialize(deserializer)?;
        Ok(Self::default())
    }
}
