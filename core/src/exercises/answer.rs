//! A student's answer as typed: `q=w,x,y,z` (the lecture's order, whatever else is shown),
//! `euler=A,B,C` (degrees, the exercise's order), `m=` nine numbers row by row, `ndc=x,y,z`
//! (a point's normalized device coordinates). The numbers are kept as typed (a quaternion is
//! not normalized: its length is marked).

use glam::DQuat;

use crate::quat;
use crate::state::print::list;
use crate::state::{Problem, StateError};

/// What an exercise's answer is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    Quat,
    Euler,
    Matrix,
    /// A point, not a rotation: marked by its distance.
    Ndc,
}

impl Form {
    /// The field's name before `=` (`q`, `euler`, `m`, `ndc`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Form::Quat => "q",
            Form::Euler => "euler",
            Form::Matrix => "m",
            Form::Ndc => "ndc",
        }
    }

    /// The ANSWER syntax of the form, for the messages.
    #[must_use]
    pub fn syntax(self) -> &'static str {
        match self {
            Form::Quat => "q=w,x,y,z",
            Form::Euler => "euler=A,B,C (degrees)",
            Form::Matrix => "m= nine numbers, row by row",
            Form::Ndc => "ndc=x,y,z",
        }
    }
}

/// An answer, its numbers as typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Answer {
    /// `[w, x, y, z]`.
    Quat([f64; 4]),
    /// Degrees.
    Euler([f64; 3]),
    /// Row by row.
    Matrix([f64; 9]),
    /// Normalized device coordinates.
    Ndc([f64; 3]),
}

impl Answer {
    /// The answer that is the unit quaternion `q`.
    #[must_use]
    pub fn quat(q: DQuat) -> Answer {
        Answer::Quat(quat::to_wxyz(q))
    }

    #[must_use]
    pub fn form(&self) -> Form {
        match self {
            Answer::Quat(_) => Form::Quat,
            Answer::Euler(_) => Form::Euler,
            Answer::Matrix(_) => Form::Matrix,
            Answer::Ndc(_) => Form::Ndc,
        }
    }

    /// Its numbers as typed, in the ANSWER syntax's order.
    #[must_use]
    pub fn numbers(&self) -> &[f64] {
        match self {
            Answer::Quat(c) => c,
            Answer::Euler(c) | Answer::Ndc(c) => c,
            Answer::Matrix(c) => c,
        }
    }

    /// Parses `q=…`, `euler=…`, `m=…` or `ndc=…`; the error names the field (a missing or extra
    /// number, a non-number, NaN, infinity).
    pub fn parse(text: &str) -> Result<Answer, StateError> {
        let text = text.trim();
        let Some((field, value)) = text.split_once('=') else {
            return Err(StateError::new("answer", Problem::Conflict("give the field first: q=w,x,y,z, euler=A,B,C, m= nine numbers or ndc=x,y,z")));
        };
        use crate::state::parse::numbers;
        match field.trim() {
            "q" => numbers::<4>("q", value).map(Answer::Quat),
            "euler" => numbers::<3>("euler", value).map(Answer::Euler),
            "m" => numbers::<9>("m", value).map(Answer::Matrix),
            "ndc" => numbers::<3>("ndc", value).map(Answer::Ndc),
            other => Err(StateError::new("answer", Problem::UnknownValue { value: other.to_owned(), allowed: vec!["q", "euler", "m", "ndc"] })),
        }
    }
}

impl std::fmt::Display for Answer {
    /// The ANSWER syntax, numbers in their shortest exact form.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}={}", self.form().name(), list(self.numbers()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn answers_read_back_and_bad_ones_are_named() {
        for a in [
            Answer::Quat([0.5, -0.5, 0.5, 0.5]),
            Answer::Euler([30.0, -90.0, 0.0]),
            Answer::Matrix([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]),
            Answer::Ndc([0.25, -1.0, 0.5]),
        ] {
            assert_eq!(Answer::parse(&a.to_string()), Ok(a));
        }
        assert_eq!(Answer::parse(" q = 1, 0,0,0 ").unwrap(), Answer::Quat([1.0, 0.0, 0.0, 0.0]));
        let err = |s: &str| Answer::parse(s).unwrap_err().to_string();
        assert!(err("q=1,0,0").starts_with("q: "), "{}", err("q=1,0,0"));
        assert!(err("q=1,0,0,0,0").contains('5'));
        assert!(err("euler=1,x,3").contains("'x' is not a finite number"));
        assert!(err("euler=1,NaN,3").contains("'NaN' is not a finite number"));
        assert!(err("m=1,0,0,0,1,0,0,0,inf").contains("'inf' is not a finite number"));
        assert!(err("ndc=1,2").starts_with("ndc: "));
        assert!(err("w=1").starts_with("answer: "));
        assert!(err("1,0,0,0").starts_with("answer: "));
    }
}
