//! Exercises: a state that asks instead of showing (`ex=KIND&seed=N`), and the marking of a
//! student's answer, which names the mistake it matches.
//!
//! An exercise is a kind (one file each in `kinds/`, one line of [`KINDS`], as lessons are)
//! and its givens: drawn from the seed by [`draw::Draw`], a generator that stays the same from
//! release to release (the tests hold golden seed-to-givens pairs), unless a lecturer wrote
//! them out in the exercise's own keys (`ex_q=`, `ex_euler=`…, [`keys`]), which win. A kind
//! says what its givens are, its question, its right answer and, in order, the answers its
//! known mistakes give; [`mark`] compares a student's answer with all of them, the same way for
//! every kind of the same answer form. The marking is judged by oracles outside the demo in
//! the tests (scipy's rotations, our own first-principles products).

pub mod answer;
pub mod card;
pub mod class;
pub mod csv;
pub mod draw;
pub mod givens;
pub mod keys;
pub mod kinds;
pub mod mark;
pub mod sheet;

use std::any::Any;

pub use answer::{Answer, Form};
pub use givens::Givens;
pub use mark::{Verdict, check};

use crate::json::Json;
use crate::state::{State, StateError};

/// A mistake a student makes with this material, and the sentence that names it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mistake {
    /// Its name in the verdict (`diagnosis`): `conjugate`, `scalar_last`…
    pub name: &'static str,
    /// What the student did, in one sentence, for the verdict's message.
    pub sentence: &'static str,
}

/// What a kind is to the rest of the demo.
pub trait Kind: Sync + Any {
    /// The `ex=` value.
    fn name(&self) -> &'static str;
    /// One line: what the student finds.
    fn title(&self) -> &'static str;
    /// The form of its answer (`q=`, `euler=`, `m=`).
    fn form(&self) -> Form;
    /// Whether −q is right as well (the same rotation: the double cover). Where it is not (a
    /// product is one quaternion), −q is the `negated` mistake.
    fn sign_free(&self) -> bool {
        true
    }
    /// The givens: those `written` out, the rest drawn from `draw`. Every given the kind uses
    /// is `Some` in the result.
    fn givens(&self, draw: &mut draw::Draw, written: &Givens) -> Givens;
    /// The question, in words and numbers, for a student.
    fn question(&self, g: &Givens) -> String;
    /// The right answer.
    fn answer(&self, g: &Givens) -> Answer;
    /// The hints, in the order the page shows them (one at a time): each a step of the way,
    /// none the answer.
    fn hints(&self, g: &Givens) -> Vec<String>;
    /// The answers its mistakes give, in the order they are named when two give the same.
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)>;
    /// A sentence about these givens that the verdict adds (at gimbal lock, why any split of
    /// the coupled angles is right).
    fn note(&self, g: &Givens) -> Option<String> {
        let _ = g;
        None
    }
    /// What makes these givens no exercise (a camera whose far plane is not beyond its near
    /// one), naming the key to mend: one `written` out where it was. Each key's own range is
    /// checked when the state is read; this is what only the givens together can say.
    fn problem(&self, g: &Givens, written: &Givens) -> Option<StateError> {
        let _ = (g, written);
        None
    }
}

impl PartialEq for dyn Kind {
    fn eq(&self, other: &dyn Kind) -> bool {
        (self as &dyn Any).type_id() == (other as &dyn Any).type_id()
    }
}

impl std::fmt::Debug for dyn Kind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The kinds, in the lecture's order.
pub static KINDS: &[&dyn Kind] = &[
    &kinds::reach::Reach,
    &kinds::quat::QuatOfEuler,
    &kinds::euler::EulerOfQuat,
    &kinds::matrix::MatrixOfQuat,
    &kinds::axisangle::AxisAngle,
    &kinds::product::Product,
    &kinds::slerp::Slerp,
    &kinds::ndc::Ndc,
    &kinds::arcball::Arcball,
];

/// The kind named `name` (its `ex=` value).
#[must_use]
pub fn find(name: &str) -> Option<&'static dyn Kind> {
    KINDS.iter().copied().find(|k| k.name() == name)
}

/// The names of the kinds, for the messages and `ex=`'s table. A state holds its kind by name:
/// reading and printing a state needs only these, not the kinds' code, which the page's first
/// view does without (decision 83).
pub static NAMES: &[&str] = &["reach", "quat", "euler", "matrix", "axisangle", "product", "slerp", "ndc", "arcball"];

/// The tolerance of a kind when the exercise names none (`tol=` left out): degrees of rotation,
/// but a drag's `reach` (matched by eye; the keys reach it exactly) and `ndc`'s distance.
#[must_use]
pub fn default_tolerance(kind: &str) -> f64 {
    match kind {
        "reach" => kinds::reach::TOLERANCE_DEG,
        "ndc" => mark::DEFAULT_TOLERANCE_NDC,
        _ => mark::DEFAULT_TOLERANCE_DEG,
    }
}

/// The default seed (`seed=` left out).
pub const DEFAULT_SEED: u64 = 1;

/// The largest seed (`seed=`'s range, 2³²−1): a set's seeds wrap around to 1 after it, and a
/// name's seed (`--for`) is reduced to 1…MAX_SEED.
pub const MAX_SEED: u64 = 0xffff_ffff;

/// The exercise of a state: its kind, its seed, the tolerance asked for, whether the page may
/// show the answer, and the givens written out. The state's family of keys that belongs to no
/// lesson ([`keys`]); a state without `ex=` has the default, no exercise.
#[derive(Clone, Debug, PartialEq)]
pub struct Exercise {
    /// The kind's name, one of [`NAMES`].
    pub kind: Option<&'static str>,
    pub seed: u64,
    /// `tol=`: degrees for a rotation, a distance for a point; `None` is the kind's default
    /// ([`default_tolerance`]).
    pub tol: Option<f64>,
    /// `answers=hidden`: the page offers no *Show the answer*.
    pub answers_hidden: bool,
    /// The givens written out (`ex_…=`): they win over the seed's.
    pub written: Givens,
}

impl Default for Exercise {
    fn default() -> Exercise {
        Exercise { kind: None, seed: DEFAULT_SEED, tol: None, answers_hidden: false, written: Givens::default() }
    }
}

/// An exercise with a kind: what the report, the marking and the CLI read.
#[derive(Clone, Debug, PartialEq)]
pub struct Posed {
    pub kind: &'static dyn Kind,
    pub givens: Givens,
    pub tolerance: f64,
}

impl Exercise {
    /// Its own keys printed canonically (`ex=quat&seed=3`, givens written out included), as a
    /// state of nothing else would print them: what its card and its question depend on, and
    /// the address that opens it.
    #[must_use]
    pub fn keys_alone(&self) -> String {
        let mut alone = State::default();
        alone.params.set(self.clone());
        alone.to_string()
    }

    /// The exercise posed: its complete givens and tolerance; `None` without a kind, an error
    /// naming the key when the givens together are no exercise ([`Kind::problem`]). Posing is
    /// not part of reading a state, so the page's first view carries no kind (decision 83).
    pub fn posed(&self) -> Result<Option<Posed>, StateError> {
        let Some(kind) = self.kind.and_then(find) else { return Ok(None) };
        let mut draw = draw::Draw::new(kind.name(), self.seed);
        let givens = kind.givens(&mut draw, &self.written);
        if let Some(e) = kind.problem(&givens, &self.written) {
            return Err(e);
        }
        Ok(Some(Posed { kind, givens, tolerance: self.tol.unwrap_or_else(|| default_tolerance(kind.name())) }))
    }
}

impl Posed {
    /// The right answer, in the ANSWER syntax (`q=w,x,y,z`…).
    #[must_use]
    pub fn answer_text(&self) -> String {
        self.kind.answer(&self.givens).to_string()
    }

    /// The rotation `answer` stands for, unit length, its Euler angles read in the exercise's
    /// order (the page turns the camera to a checked answer); `None` for a point (`ndc=`) and
    /// for numbers that are no rotation (a zero quaternion).
    #[must_use]
    pub fn rotation_of(&self, answer: &Answer) -> Option<glam::DQuat> {
        if answer.form() == Form::Ndc {
            return None;
        }
        mark::rotation(answer, &self.givens).map(|(q, _)| q)
    }

    /// The names of the answer's numbers, in the order the ANSWER syntax takes them: `w x y z`,
    /// the exercise's three axes in its order (`about Z (°)` first for ZYX), the matrix's `m11`…`m33`,
    /// or the point's `x y z`. The page labels its answer fields with them.
    #[must_use]
    pub fn fields(&self) -> Vec<String> {
        match self.kind.form() {
            Form::Quat => ["w", "x", "y", "z"].map(str::to_owned).to_vec(),
            Form::Euler => {
                let axes = self.givens.order.unwrap_or_default().axes();
                axes.iter().map(|a| format!("about {} (°)", a.letter())).collect()
            }
            Form::Matrix => (1..=3).flat_map(|r| (1..=3).map(move |c| format!("m{r}{c}"))).collect(),
            Form::Ndc => ["x", "y", "z"].map(str::to_owned).to_vec(),
        }
    }

    /// Marks `answer` as typed (the ANSWER syntax): the answer read, and its verdict; an error
    /// naming the field when it cannot be read or is of another form than the exercise's.
    pub fn mark(&self, answer: &str) -> Result<(Answer, Verdict), String> {
        let answer = Answer::parse(answer).map_err(|e| e.to_string())?;
        let verdict = check(self, &answer).map_err(|e| e.to_string())?;
        Ok((answer, verdict))
    }

    /// `hypercam inspect`'s `exercise` object: `kind`, `question`, `givens`, `hints`, `answer`
    /// (ANSWER syntax), `tolerance`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("kind", Json::Str(self.kind.name().to_owned())),
            ("question", Json::Str(self.kind.question(&self.givens))),
            ("givens", self.givens.to_json()),
            ("hints", Json::strs(self.kind.hints(&self.givens))),
            ("answer", Json::Str(self.answer_text())),
            ("tolerance", Json::Num(self.tolerance)),
        ])
    }
}

/// Why an answer to a state's exercise cannot be marked: the CLI's exit 2, the page's error.
#[derive(Clone, Debug, PartialEq)]
pub enum Unmarkable {
    /// The state has no exercise, or givens that together are none (the message names the key).
    State(String),
    /// The answer cannot be read, or is of another form than the exercise's (the message names
    /// the field).
    Answer(String),
}

impl std::fmt::Display for Unmarkable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Unmarkable::State(m) | Unmarkable::Answer(m) => f.write_str(m),
        }
    }
}

/// The exercise of `state`, posed; an error naming the key when it has none or it is no
/// exercise.
pub fn posed_of(state: &State) -> Result<Posed, String> {
    state
        .params
        .get::<Exercise>()
        .posed()
        .map_err(|e| e.to_string())?
        .ok_or_else(|| format!("ex: the state has no exercise (ex=KIND: {})", NAMES.join(", ")))
}

/// Marks `answer` (the ANSWER syntax: `q=w,x,y,z`, `euler=A,B,C`, `m=` nine numbers, `ndc=x,y,z`)
/// to the exercise of `state`: one way for the CLI's `check`, a class's CSV and the page.
pub fn mark_answer(state: &State, answer: &str) -> Result<Verdict, Unmarkable> {
    let posed = posed_of(state).map_err(Unmarkable::State)?;
    posed.mark(answer).map(|(_, verdict)| verdict).map_err(Unmarkable::Answer)
}

#[cfg(test)]
mod tests;
