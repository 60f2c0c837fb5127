//! A class's homework: the roster a set is made for (`hypercam exercise --roster`), and the
//! marking of everyone's answers at once (`hypercam check --csv`).
//!
//! The answers arrive as RFC 4180 CSV with the header `student,state,answer` (more columns are
//! kept as they are); the same rows go out with `correct,error,diagnosis` added. A row that
//! cannot be read is `false`, `unreadable`, and the marking goes on: one student's typo must
//! not stop a class's marking. With `for_roster`, a row's state must be one that
//! `--for STUDENT` makes (their own kind and seed, nothing written out, no tolerance of their
//! choosing); any other is `wrong_exercise`, so that a student cannot hand in an easier one.

use std::collections::BTreeMap;

use super::draw::seed_for;
use super::{Exercise, MAX_SEED, csv, sheet};
use crate::exact::format;
use crate::state::State;

/// The most exercises a set gives a student (`--count`): the seeds a roster's row may carry
/// are the student's own seed and the ones after it, this many.
pub const MAX_COUNT: u64 = 1000;

/// The names of a roster: a one-column CSV (a header `student` or `name` is left out, as are
/// empty lines); the error names what is wrong.
pub fn roster(text: &str) -> Result<Vec<String>, String> {
    let rows = csv::parse(text)?;
    let mut names = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let name = row.first().map_or("", |s| s.trim());
        if row.len() > 1 {
            return Err(format!("line {}: a roster has one column (a name or an ID), this line has {}", i + 1, row.len()));
        }
        if name.is_empty() || (i == 0 && ["student", "name"].contains(&name.to_lowercase().as_str())) {
            continue;
        }
        names.push(name.to_owned());
    }
    if names.is_empty() {
        return Err("no names in it".to_owned());
    }
    Ok(names)
}

/// A marked class: the CSV out, and how many rows had each outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct Marked {
    pub csv: String,
    pub rows: usize,
    pub right: usize,
    /// Diagnoses of the wrong rows (`conjugate`, `unreadable`, `wrong_exercise`, `none` for a
    /// wrong answer that matches no known mistake), with their counts.
    pub mistakes: BTreeMap<String, usize>,
}

impl Marked {
    /// One line per outcome, for stderr: `12 rows: 9 right; conjugate 2, unreadable 1`.
    #[must_use]
    pub fn summary(&self) -> String {
        let wrong: Vec<String> = self.mistakes.iter().map(|(d, n)| format!("{d} {n}")).collect();
        let tail = if wrong.is_empty() { String::new() } else { format!("; {}", wrong.join(", ")) };
        format!("{} rows: {} right{tail}", self.rows, self.right)
    }
}

/// Whether `state` is one that `--for student` makes (with any kinds and any `--count`).
fn own_exercise(student: &str, state: &State) -> bool {
    let e = state.params.get::<Exercise>();
    let Some(kind) = e.kind.and_then(super::find) else { return false };
    let first = seed_for(student);
    let offset = (e.seed + MAX_SEED - first) % MAX_SEED;
    // A set's seeds are 1…MAX_SEED (seed=0 is a state, but no set's).
    (1..=MAX_SEED).contains(&e.seed) && offset < MAX_COUNT && sheet::state_of(kind, e.seed).to_string() == state.to_string()
}

/// The verdict's columns of one row: `correct`, `error`, `diagnosis`.
fn mark_row(student: &str, state: &str, answer: &str, for_roster: bool) -> [String; 3] {
    let unreadable = || ["false".to_owned(), String::new(), "unreadable".to_owned()];
    let Ok(parsed) = State::parse(state) else { return unreadable() };
    let Ok(posed) = super::posed_of(&parsed.state) else { return unreadable() };
    if for_roster && !own_exercise(student, &parsed.state) {
        return ["false".to_owned(), String::new(), "wrong_exercise".to_owned()];
    }
    let Ok((_, v)) = posed.mark(answer) else { return unreadable() };
    let diagnosis = v.diagnosis.unwrap_or(if v.correct { "" } else { "none" });
    [v.correct.to_string(), format(v.error), diagnosis.to_owned()]
}

/// Marks the class's CSV `text`. An error only when the file as a whole cannot be read (a
/// quote left open, no header of `student`, `state` and `answer`).
pub fn mark(text: &str, for_roster: bool) -> Result<Marked, String> {
    let rows = csv::parse(text)?;
    let Some((header, rows)) = rows.split_first() else { return Err("it is empty: the first line must be student,state,answer".to_owned()) };
    let column = |name: &str| {
        header
            .iter()
            .position(|h| h.trim().eq_ignore_ascii_case(name))
            .ok_or_else(|| format!("the header has no '{name}' column (it must name student, state and answer)"))
    };
    let (student, state, answer) = (column("student")?, column("state")?, column("answer")?);
    let mut out = csv::record(&[header.clone(), vec!["correct".into(), "error".into(), "diagnosis".into()]].concat());
    let mut marked = Marked { csv: String::new(), rows: 0, right: 0, mistakes: BTreeMap::new() };
    for row in rows {
        let field = |i: usize| row.get(i).map_or("", |s| s.trim());
        let verdict = mark_row(field(student), field(state), field(answer), for_roster);
        marked.rows += 1;
        if verdict[0] == "true" {
            marked.right += 1;
        } else {
            *marked.mistakes.entry(verdict[2].clone()).or_default() += 1;
        }
        out.push_str(&csv::record(&[row.clone(), verdict.to_vec()].concat()));
    }
    marked.csv = out;
    Ok(marked)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercises::find;

    fn answer_of(state: &str) -> String {
        State::parse(state).unwrap().state.params.get::<Exercise>().posed().unwrap().unwrap().answer_text()
    }

    #[test]
    fn a_class_is_marked_row_by_row_and_goes_on_past_a_bad_row() {
        let own = sheet::make(&[find("quat").unwrap()], 1, 2, Some("Ada"));
        let right = answer_of(&own[0].state);
        let crate::exercises::Answer::Quat([w, x, y, z]) = crate::exercises::Answer::parse(&right).unwrap() else { panic!() };
        let text = format!(
            "student,state,answer,seat\nAda,{},\"{right}\",A1\nAda,{},\"q={x},{y},{z},{w}\",A1\nBob,ex=quat,q=1,B2\nCy,ex=nope,q=1,0,0,0,C3\n",
            own[0].state, own[0].state
        );
        let m = mark(&text, false).unwrap();
        let rows = csv::parse(&m.csv).unwrap();
        assert_eq!(rows[0], ["student", "state", "answer", "seat", "correct", "error", "diagnosis"]);
        assert_eq!(rows[1][3..], ["A1".to_owned(), "true".into(), "0".into(), String::new()]);
        assert_eq!(rows[2][6], "scalar_last");
        assert_eq!(rows[3][4..], ["false".to_owned(), String::new(), "unreadable".into()]);
        assert_eq!(rows[4].last().map(String::as_str), Some("unreadable"), "an unquoted answer's commas split it: unreadable, kept");
        assert_eq!((m.rows, m.right), (4, 1));
        assert_eq!(m.summary(), "4 rows: 1 right; scalar_last 1, unreadable 2");
        assert!(mark("name,answer\n", false).unwrap_err().contains("no 'student' column"));
        assert!(mark("", false).unwrap_err().contains("empty"));
    }

    #[test]
    fn with_a_roster_a_student_s_row_must_be_their_own_exercise() {
        let ada = sheet::make(&[find("matrix").unwrap(), find("slerp").unwrap()], 1, 3, Some("Ada"));
        let bob = sheet::make(&[find("matrix").unwrap()], 1, 1, Some("Bob"));
        let rows = [
            ("Ada", ada[2].state.clone()),
            ("Ada", bob[0].state.clone()),
            ("Ada", format!("{}&tol=90", ada[0].state)),
            ("Ada", format!("{}&ex_q=1,0,0,0", ada[0].state)),
        ];
        let text: String = std::iter::once("student,state,answer\r\n".to_owned())
            .chain(rows.iter().map(|(s, st)| csv::record(&[(*s).to_owned(), st.clone(), answer_of(st)])))
            .collect();
        let marked = csv::parse(&mark(&text, true).unwrap().csv).unwrap();
        let diagnoses: Vec<&str> = marked[1..].iter().map(|r| r[5].as_str()).collect();
        assert_eq!(diagnoses, ["", "wrong_exercise", "wrong_exercise", "wrong_exercise"]);
        // Without the roster check, each is marked on its own terms.
        assert_eq!(mark(&text, false).unwrap().right, 4);
    }

    #[test]
    fn a_roster_is_one_column_of_names() {
        assert_eq!(roster("student\nAda Lovelace\n\n\"Turing, Alan\"\r\n").unwrap(), ["Ada Lovelace", "Turing, Alan"]);
        assert_eq!(roster("Ada\nBob").unwrap(), ["Ada", "Bob"]);
        assert!(roster("student\n").unwrap_err().contains("no names"));
        assert!(roster("Ada,12\n").unwrap_err().starts_with("line 1: a roster has one column"));
    }
}
