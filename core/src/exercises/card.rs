//! What an exercise's card says in a picture (`scene::card` lays it out): the kind's title, the
//! question with its givens, and the exercise's own keys, which open it in the page. Never the
//! answer: a picture of an exercise is for a slide or a sheet the students work from.
//!
//! The words travel as text ([`Card::to_text`]) from the exercise module, which has the kinds,
//! to the page's picture module, which has not (decision 85); the CLI makes them itself.

use super::{Exercise, Posed};
use crate::state::State;

/// What the card says: each part one line of text (no line break in it).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Card {
    /// `Exercise · ` and the kind's title.
    pub title: String,
    /// The question, givens included: what a student works from.
    pub question: String,
    /// The exercise's own keys (`ex=quat&seed=3`): the address that opens it in the page.
    pub keys: String,
}

impl Card {
    /// The card as one string, its parts on lines of their own: what the page hands the
    /// picture module ([`Card::from_text`] reads it back).
    #[must_use]
    pub fn to_text(&self) -> String {
        format!("{}\n{}\n{}", self.title, self.question, self.keys)
    }

    /// The card of [`Card::to_text`]; `None` for an empty string (no exercise), an error for
    /// anything but three lines.
    pub fn from_text(text: &str) -> Result<Option<Card>, String> {
        if text.is_empty() {
            return Ok(None);
        }
        let parts: Vec<&str> = text.split('\n').collect();
        let [title, question, keys] = parts[..] else {
            return Err(format!("an exercise card is three lines (title, question, keys), not {}", parts.len()));
        };
        Ok(Some(Card { title: title.to_owned(), question: question.to_owned(), keys: keys.to_owned() }))
    }
}

/// The card of `state`'s exercise; `None` without one, an error naming the key when its givens
/// together are no exercise (the CLI's `render` says it, as `check` does).
pub fn of(state: &State) -> Result<Option<Card>, String> {
    let exercise = state.params.get::<Exercise>();
    Ok(exercise.posed().map_err(|e| e.to_string())?.map(|posed| card(&exercise, &posed)))
}

/// The card of `exercise`, already `posed`.
#[must_use]
pub fn card(exercise: &Exercise, posed: &Posed) -> Card {
    Card { title: format!("Exercise · {}", posed.kind.title()), question: posed.kind.question(&posed.givens), keys: exercise.keys_alone() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercises::{KINDS, sheet};

    #[test]
    fn every_kind_s_card_asks_its_question_and_never_gives_its_answer() {
        for kind in KINDS {
            for seed in 1..=20 {
                let state = sheet::state_of(*kind, seed);
                let card = of(&state).unwrap().expect("an exercise has a card");
                let posed = state.params.get::<Exercise>().posed().unwrap().unwrap();
                assert_eq!(card.question, kind.question(&posed.givens));
                assert_eq!(card.keys, format!("ex={}{}", kind.name(), if seed == 1 { String::new() } else { format!("&seed={seed}") }));
                let text = card.to_text();
                assert_eq!(Card::from_text(&text), Ok(Some(card.clone())), "one line a part");
                if let Some(numbers) = posed.answer_text().split('=').nth(1) {
                    assert!(!text.contains(numbers), "{}: the card holds the answer {numbers}", kind.name());
                }
            }
        }
        assert_eq!(of(&State::default()), Ok(None));
    }

    #[test]
    fn the_text_the_page_hands_over_reads_back_as_the_card() {
        let c = Card { title: "Exercise · t".to_owned(), question: "q?".to_owned(), keys: "ex=quat".to_owned() };
        assert_eq!(Card::from_text(&c.to_text()), Ok(Some(c)));
        assert_eq!(Card::from_text(""), Ok(None), "no exercise, no card");
        assert!(Card::from_text("a\nb").unwrap_err().contains("three lines"));
        assert!(Card::from_text("a\nb\nc\nd").unwrap_err().contains("not 4"));
    }

    #[test]
    fn givens_that_are_no_exercise_are_named() {
        let state = State::parse("ex=ndc&ex_near=5&ex_far=2").unwrap().state;
        let e = of(&state).unwrap_err();
        assert!(e.contains("ex_far"), "{e}");
    }
}
