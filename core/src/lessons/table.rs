//! The README's table of the lessons, written from the registry, so that a new lesson appears
//! there without anyone editing it by hand and the table cannot say other than the registry:
//! `hypercam lessons --table` prints it, and a test checks that `README.md` holds exactly it
//! between its markers (as `docs/state-format.md` holds the table of keys).

use crate::state::Lesson;

/// The lines around the table in `README.md`.
pub const BEGIN: &str = "<!-- lessons:begin -->";
pub const END: &str = "<!-- lessons:end -->";

/// The Markdown table of `lessons` (the registry, [`super::LESSONS`], given so that this file does
/// not depend on the registry that declares it) in their order: each one's picture and title
/// (linking its folder's README, which `README.md` at the root reaches as
/// `core/src/lessons/NAME/`), its menu line, and its opening state.
#[must_use]
pub fn readme(lessons: &[&dyn Lesson]) -> String {
    let mut out = String::from("| lesson | what it shows | state |\n|---|---|---|\n");
    for lesson in lessons {
        let l = lesson.info();
        let dir = format!("core/src/lessons/{}", l.name);
        out.push_str(&format!("| ![{t}]({dir}/picture.png)<br>**[{t}]({dir}/README.md)** | {} | `{}` |\n", l.summary, l.state, t = l.title));
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_lesson_has_its_row_with_its_picture_and_state() {
        use crate::lessons::LESSONS;
        let table = super::readme(LESSONS);
        assert_eq!(table.lines().count(), 2 + LESSONS.len());
        for l in LESSONS {
            let l = l.info();
            let row = table.lines().find(|r| r.contains(&format!("(core/src/lessons/{}/README.md)", l.name))).expect(l.name);
            assert!(row.contains(&format!("core/src/lessons/{}/picture.png", l.name)) && row.contains(l.state), "{row}");
        }
    }
}
