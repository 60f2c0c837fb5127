//! What the panel keeps back while a state's exercise (`ex=KIND`) is not answered: the other
//! controls (a rotation model would convert the givens into the answer) and the camera's
//! numbers, until the page says the answer may be shown (*Show the answer*, or a right check).
//! The exercise itself (its question, fields and marking) is the page's Exercise card and the
//! exercise module, which the first view does not load (decision 84): this module holds no
//! kind, only the state's keys.

use hypercam_core::exercises::Exercise;
use hypercam_core::state::State;

/// Whether the answer of the state's exercise may be shown, for the exercise it was told of.
#[derive(Default)]
pub struct ExerciseGate {
    /// The exercise `revealed` belongs to: another one (a new seed, other givens) starts hidden.
    of: Option<Exercise>,
    revealed: bool,
}

impl ExerciseGate {
    /// Forgets the reveal when `state` holds another exercise (the camera turning is not one).
    fn follow(&mut self, state: &State) {
        let e = state.params.get::<Exercise>();
        if self.of.as_ref() != Some(&e) {
            *self = ExerciseGate { of: Some(e), revealed: false };
        }
    }

    /// The page showed the answer of the exercise of `state` (or marked it right).
    pub fn reveal(&mut self, state: &State) {
        self.follow(state);
        self.revealed = true;
    }

    /// Whether `state` has an exercise whose answer is not to be shown yet.
    pub fn hides(&mut self, state: &State) -> bool {
        self.follow(state);
        self.of.as_ref().is_some_and(|e| e.kind.is_some()) && !self.revealed
    }

    /// The numbers' rows in place of the camera's while [`ExerciseGate::hides`]: which
    /// exercise, and where it is asked (`numbers()` and the screen-reader mirror read them).
    #[must_use]
    pub fn rows(state: &State) -> Vec<(String, String)> {
        let e = state.params.get::<Exercise>();
        let kind = e.kind.unwrap_or_default();
        vec![("exercise".to_owned(), format!("{kind}, seed {}: see its card", e.seed))]
    }
}
