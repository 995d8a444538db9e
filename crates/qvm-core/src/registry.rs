//! A registry open at run time: the core's entries, then those a program adds (its own vehicle
//! model or road kind), found by name.

use crate::error::{QvmError, Result};
use std::sync::RwLock;

/// An entry of a registry: its name, unique within it.
pub trait Named: Sync + 'static {
    /// The name it is found by.
    fn name(&self) -> &'static str;
}

/// The core's entries of one kind and those added at run time.
pub struct Registry<T: Named> {
    kind: &'static str,
    core: &'static [&'static T],
    added: RwLock<Vec<&'static T>>,
}

impl<T: Named> Registry<T> {
    /// A registry of `kind` (`vehicle model`, for errors) holding the core's `core`.
    pub const fn new(kind: &'static str, core: &'static [&'static T]) -> Self {
        Registry {
            kind,
            core,
            added: RwLock::new(Vec::new()),
        }
    }

    /// Every entry: the core's, then those added.
    pub fn all(&self) -> Vec<&'static T> {
        let added = self.added.read().unwrap_or_else(|e| e.into_inner());
        self.core.iter().chain(added.iter()).copied().collect()
    }

    /// Adds `entry` after the others; a name already taken is refused.
    pub fn add(&self, entry: &'static T) -> Result<()> {
        let mut added = self.added.write().unwrap_or_else(|e| e.into_inner());
        if self
            .core
            .iter()
            .chain(added.iter())
            .any(|e| e.name() == entry.name())
        {
            return Err(QvmError::Inconsistent {
                field: self.kind.replace(' ', "_"),
                reason: format!("a {} is already called {}", self.kind, entry.name()),
            });
        }
        added.push(entry);
        Ok(())
    }

    /// The entry called `name`, or an error listing every name.
    pub fn named(&self, name: &str) -> Result<&'static T> {
        let all = self.all();
        all.iter()
            .copied()
            .find(|e| e.name() == name)
            .ok_or_else(|| QvmError::UnknownName {
                kind: self.kind.into(),
                name: name.into(),
                expected: all.iter().map(|e| e.name()).collect::<Vec<_>>().join(", "),
            })
    }
}
