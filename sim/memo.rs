//! A process-wide memo: each value made once per key and shared (a
//! `static`), for what is expensive to make and cheap to clone, e.g. a
//! loaded Verilated library (`Arc<verilated::Library>`) or a build lock.
use anyhow::Result;
use std::collections::HashMap;
use std::hash::Hash;
use std::sync::Mutex;

/// Values by key, made on first use. The lock is held while a value is
/// made, so parallel callers (tests) make each value once.
pub struct Memo<K, V>(Mutex<Option<HashMap<K, V>>>);

impl<K: Eq + Hash, V: Clone> Memo<K, V> {
    /// An empty memo (usable as a `static`).
    pub const fn new() -> Self {
        Memo(Mutex::new(None))
    }

    /// The value of `key`, made by `make` if there is none yet (an error
    /// from `make` is returned and nothing is kept).
    pub fn get_or(&self, key: K, make: impl FnOnce() -> Result<V>) -> Result<V> {
        let mut map = self.0.lock().unwrap_or_else(|e| e.into_inner());
        let map = map.get_or_insert_with(HashMap::new);
        if let Some(v) = map.get(&key) {
            return Ok(v.clone());
        }
        let v = make()?;
        map.insert(key, v.clone());
        Ok(v)
    }
}

impl<K: Eq + Hash, V: Clone> Default for Memo<K, V> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn makes_each_value_once_and_keeps_no_error() {
        let m: Memo<u32, u32> = Memo::new();
        let mut made = 0;
        for _ in 0..3 {
            assert_eq!(m.get_or(7, || { made += 1; Ok(49) }).unwrap(), 49);
        }
        assert_eq!(made, 1);
        assert!(m.get_or(8, || anyhow::bail!("no")).is_err());
        assert_eq!(m.get_or(8, || Ok(64)).unwrap(), 64);
    }
}
