//! The values of the state's families of keys, as one field of [`super::State`]: a lesson's
//! parameters (the matrices lesson's probe, the algebra lesson's q₁ and q₂, the double cover's
//! turn, the Euler replay) and, later, those of a family that belongs to no lesson (an
//! exercise's). Each family's values are one plain value of a type of its own, declared in its
//! folder.
//!
//! Why a set of `dyn` values, and not a field per lesson or an enum of the lessons: either would
//! make the state's file a shared file to edit for every new lesson, which a lesson owning all
//! of itself rules out. A value is found by its type (`Any`), so a lesson reads its own and no
//! other's, and the set still gives the state its `Clone`, `PartialEq` and `Debug`: each value
//! clones itself into a new box, compares itself with a value of its own type and prints
//! itself. A family the set does not hold has its defaults, and a value equal to its defaults
//! counts as absent, so two states that say the same thing are equal however they were made
//! (one state, one canonical string). Each value also knows its [`Keys`], so the printer writes
//! every family the state holds without a registry of them.

use std::any::{Any, TypeId};
use std::fmt::Debug;

use super::key::Keys;

/// The values of one family of keys: a plain value (cloned, compared, printed for debugging,
/// with defaults) that names the record of its keys.
pub trait Family: Clone + PartialEq + Default + Debug + Send + Sync + 'static {
    /// The keys that read and write it.
    const KEYS: &'static Keys;
}

/// A family's value behind a `dyn`: what [`Params`] needs of it (implemented for every
/// [`Family`]).
trait Value: Debug + Send + Sync {
    fn clone_box(&self) -> Box<dyn Value>;
    fn same(&self, other: &dyn Value) -> bool;
    fn keys(&self) -> &'static Keys;
    fn as_any(&self) -> &dyn Any;
}

impl<T: Family> Value for T {
    fn clone_box(&self) -> Box<dyn Value> {
        Box::new(self.clone())
    }
    fn same(&self, other: &dyn Value) -> bool {
        other.as_any().downcast_ref::<T>() == Some(self)
    }
    fn keys(&self) -> &'static Keys {
        T::KEYS
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}

/// The families' values a state holds: at most one of each type, and none that is its type's
/// defaults.
#[derive(Debug, Default)]
pub struct Params {
    values: Vec<Box<dyn Value>>,
}

impl Params {
    /// The values of family `T`: the state's, else its defaults.
    #[must_use]
    pub fn get<T: Family>(&self) -> T {
        self.find(TypeId::of::<T>()).and_then(|v| v.as_any().downcast_ref::<T>()).cloned().unwrap_or_default()
    }

    /// Sets the values of family `T` (its defaults are not kept: they are what an absent family has).
    pub fn set<T: Family>(&mut self, value: T) {
        self.values.retain(|v| v.as_any().type_id() != TypeId::of::<T>());
        if value != T::default() {
            self.values.push(Box::new(value));
        }
    }

    /// The key records of the families it holds (the printer writes their keys).
    pub fn families(&self) -> impl Iterator<Item = &'static Keys> + '_ {
        self.values.iter().map(|v| v.keys())
    }

    fn find(&self, id: TypeId) -> Option<&dyn Value> {
        self.values.iter().map(|v| &**v).find(|v| v.as_any().type_id() == id)
    }

    /// Whether every value of `self` is in `other`, the same.
    fn within(&self, other: &Params) -> bool {
        self.values.iter().all(|v| other.find(v.as_any().type_id()).is_some_and(|o| o.same(&**v)))
    }
}

impl Clone for Params {
    fn clone(&self) -> Params {
        Params { values: self.values.iter().map(|v| v.clone_box()).collect() }
    }
}

impl PartialEq for Params {
    /// The same values of the same families, a family's defaults being the same as its absence.
    fn eq(&self, other: &Params) -> bool {
        self.within(other) && other.within(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    struct A(f64);
    #[derive(Clone, Debug, Default, PartialEq)]
    struct B(Vec<u8>);
    impl Family for A {
        const KEYS: &'static Keys = &Keys::NONE;
    }
    impl Family for B {
        const KEYS: &'static Keys = &Keys::NONE;
    }

    #[test]
    fn values_are_found_by_their_type_and_defaults_are_absence() {
        let mut p = Params::default();
        assert_eq!(p.get::<A>(), A(0.0), "an absent family has its defaults");
        p.set(A(2.0));
        p.set(B(vec![1, 2]));
        assert_eq!((p.get::<A>(), p.get::<B>()), (A(2.0), B(vec![1, 2])));
        p.set(A(3.0));
        assert_eq!(p.get::<A>(), A(3.0), "one value a family");
        assert_eq!(p.families().count(), 2);
        let q = p.clone();
        assert_eq!(q, p);
        let mut r = p.clone();
        r.set(B(vec![1]));
        assert_ne!(r, p, "another value of one family");
        r.set(B::default());
        let mut only_a = Params::default();
        only_a.set(A(3.0));
        assert_eq!(r, only_a, "a family set to its defaults is the same as one never set");
        assert_eq!(r.families().count(), 1);
        assert_eq!(format!("{only_a:?}"), "Params { values: [A(3.0)] }");
    }
}
