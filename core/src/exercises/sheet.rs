//! A set of exercises for a lecturer (`hypercam exercise`): K exercises of one kind or a mix,
//! on consecutive seeds, as JSON or as a Markdown sheet to print with its answer key at the end.

use super::draw::seed_for;
use super::{Exercise, Kind, MAX_SEED};
use crate::json::Json;
use crate::state::State;

/// One exercise of a set.
#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    /// Its state (`ex=KIND&seed=N`): the link, the CLI's argument, the page's hash.
    pub state: String,
    pub kind: &'static str,
    pub question: String,
    /// The right answer in the ANSWER syntax.
    pub answer: String,
    /// The student it was made for (`--for NAME`, `--roster`).
    pub student: Option<String>,
}

/// `count` exercises of `kinds` in turn, from `first` on (a student's own seed when `student`
/// is named, the seed of [`seed_for`]).
#[must_use]
pub fn make(kinds: &[&'static dyn Kind], first: u64, count: u64, student: Option<&str>) -> Vec<Item> {
    let first = student.map_or(first, seed_for);
    (0..count)
        .zip(kinds.iter().cycle())
        .map(|(i, kind)| {
            let seed = (first.saturating_sub(1) + i) % MAX_SEED + 1;
            let state = state_of(*kind, seed);
            let posed = state.params.get::<Exercise>().posed().ok().flatten().expect("a kind's seed poses an exercise");
            Item {
                state: state.to_string(),
                kind: kind.name(),
                question: kind.question(&posed.givens),
                answer: posed.answer_text(),
                student: student.map(str::to_owned),
            }
        })
        .collect()
}

/// The state of `kind`'s exercise at `seed`, nothing else set: what a set hands out.
#[must_use]
pub fn state_of(kind: &dyn Kind, seed: u64) -> State {
    let mut state = State::default();
    state.params.set(Exercise { kind: Some(kind.name()), seed, ..Exercise::default() });
    state
}

/// `{"exercises": [{"state", "kind", "question", "answer", "student"}]}`; `answer` is null
/// unless `answers`.
#[must_use]
pub fn json(items: &[Item], answers: bool) -> Json {
    let item = |e: &Item| {
        Json::obj([
            ("state", Json::Str(e.state.clone())),
            ("kind", Json::Str(e.kind.to_owned())),
            ("question", Json::Str(e.question.clone())),
            ("answer", if answers { Json::Str(e.answer.clone()) } else { Json::Null }),
            ("student", e.student.clone().map_or(Json::Null, Json::Str)),
        ])
    };
    Json::obj([("exercises", Json::Arr(items.iter().map(item).collect()))])
}

/// A sheet to print: each student's exercises numbered, each with its question and its state
/// (to open in the page or check with `hypercam check`), and with `answers` the key at the end.
#[must_use]
pub fn markdown(items: &[Item], answers: bool) -> String {
    let mut out = String::from("# Exercises\n");
    let mut student: Option<&str> = None;
    for (n, e) in items.iter().enumerate() {
        if n == 0 || e.student.as_deref() != student {
            student = e.student.as_deref();
            if let Some(s) = student {
                out.push_str(&format!("\n## {s}\n"));
            }
            out.push('\n');
        }
        out.push_str(&format!("{}. {}\n   State: `{}`\n", n + 1, e.question, e.state));
    }
    if answers {
        out.push_str("\n## Answers\n\n");
        for (n, e) in items.iter().enumerate() {
            out.push_str(&format!("{}. `{}`\n", n + 1, e.answer));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercises::{KINDS, find};

    #[test]
    fn a_set_takes_consecutive_seeds_and_its_kinds_in_turn() {
        let set = make(&[find("quat").unwrap(), find("matrix").unwrap()], 5, 3, None);
        let states: Vec<&str> = set.iter().map(|e| e.state.as_str()).collect();
        assert_eq!(states, ["ex=quat&seed=5", "ex=matrix&seed=6", "ex=quat&seed=7"]);
        // Each item is its state's exercise.
        for e in &set {
            let p = State::parse(&e.state).unwrap().state.params.get::<Exercise>().posed().unwrap().unwrap();
            assert_eq!(p.answer_text(), e.answer);
        }
        let j = json(&set, false).to_text();
        assert!(j.starts_with(r#"{"exercises":[{"state":"ex=quat&seed=5","kind":"quat","question":"#), "{j}");
        assert!(j.contains(r#""answer":null,"student":null"#));
        assert!(json(&set, true).to_text().contains(&format!(r#""answer":"{}""#, set[0].answer)));
    }

    #[test]
    fn a_student_s_set_is_their_own_and_can_be_made_again() {
        let a = make(KINDS, 1, 7, Some("Ada Lovelace"));
        let states = |set: &[Item]| set.iter().map(|e| e.state.clone()).collect::<Vec<_>>();
        let again = make(KINDS, 99, 7, Some(" ada lovelace"));
        assert_eq!(states(&a), states(&again), "the name decides, not --seed, nor its case");
        assert_ne!(a[0].state, make(KINDS, 1, 7, Some("Alan Turing"))[0].state);
        assert_eq!(a[0].student.as_deref(), Some("Ada Lovelace"));
        // The seed wraps after the largest one rather than leaving the range.
        let last = make(KINDS, MAX_SEED, 2, None);
        assert_eq!(last[1].state, "ex=quat");
    }

    #[test]
    fn the_sheet_numbers_the_questions_and_keeps_the_key_for_the_end() {
        let set = make(&[find("axisangle").unwrap()], 1, 2, None);
        let md = markdown(&set, true);
        assert!(md.starts_with("# Exercises\n\n1. Find the unit quaternion"), "{md}");
        assert!(md.contains("\n2. ") && md.contains("   State: `ex=axisangle&seed=2`\n"));
        let key = md.find("## Answers").unwrap();
        assert!(md[key..].contains(&format!("1. `{}`", set[0].answer)));
        assert!(!markdown(&set, false).contains("Answers"));
    }
}
