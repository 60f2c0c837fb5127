//! The report of one frame, made once from the state the numbers, the views and `state()`
//! show (decision: every number the UI shows is the number the renderer used).

use hypercam_core::report::{self, Report};
use hypercam_core::state::State;

use crate::lessons::RowsFn;
use crate::panel::numbers;

/// The report of one frame: of the state the frame began with (the lesson panels among the
/// controls show it), made again if the controls changed the state, with the state it is of
/// (the lessons' numbers and the JSON are of that state), and the numbers' rows of the latest,
/// made once if the panel shows them, or when the page reads them.
pub(super) struct FrameReport {
    pub(super) state: State,
    pub(super) report: Report,
    /// The rows the state's lesson adds to the numbers.
    lesson_rows: Option<RowsFn>,
    /// Whether an exercise keeps the camera's numbers back (its answer not to be shown yet).
    hidden: bool,
    rows: Option<Vec<(String, String)>>,
}

impl FrameReport {
    /// The report of `state`; `hidden` when its exercise keeps the camera's numbers back
    /// ([`crate::panel::exercise::ExerciseGate::hides`]): its rows replace them.
    pub(super) fn new(state: &State, lesson_rows: Option<RowsFn>, hidden: bool) -> FrameReport {
        FrameReport { state: state.clone(), report: Report::new(state), lesson_rows, hidden, rows: None }
    }

    /// The controls changed the state: its report again (and its rows, when asked for).
    pub(super) fn remake(&mut self, state: &State, lesson_rows: Option<RowsFn>, hidden: bool) {
        *self = FrameReport::new(state, lesson_rows, hidden);
    }

    pub(super) fn rows(&mut self) -> &[(String, String)] {
        if self.rows.is_none() {
            self.rows = Some(self.make_rows());
        }
        self.rows.as_deref().unwrap_or_default()
    }

    /// The numbers' rows, made now if the panel did not ask for them (`numbers()`).
    pub(super) fn rows_or_make(&self) -> std::borrow::Cow<'_, [(String, String)]> {
        match &self.rows {
            Some(rows) => std::borrow::Cow::Borrowed(rows),
            None => std::borrow::Cow::Owned(self.make_rows()),
        }
    }

    fn make_rows(&self) -> Vec<(String, String)> {
        if self.hidden {
            return crate::panel::exercise::ExerciseGate::rows(&self.state);
        }
        numbers::rows(&self.report, &self.state, self.lesson_rows)
    }

    /// The report's JSON text (`state()`).
    pub(super) fn json(&self) -> String {
        report::json(&self.state, &self.report).to_text()
    }
}
