//! One student at one exercise: posing it, marking an answer, the next one. Plain functions
//! of the canonical state string, so the tests call what the page calls.

use hypercam_core::exercises::{self, Exercise, Givens, MAX_SEED};
use hypercam_core::json::Json;
use hypercam_core::state::{Rotation, State};

fn parse(state: &str) -> Result<State, String> {
    State::parse(state).map(|p| p.state).map_err(|e| e.to_string())
}

/// The exercise of `state` as the page's card shows it: `kind`, `title`, `question`, `fields`
/// (the answer's numbers' names, for the labels), `form` (`q`, `euler`, `m` or `ndc`), `hints`
/// (shown one at a time), `answers_hidden`, `answer` (the right one, in the ANSWER syntax, shown only when asked
/// for) and `card`, what a picture of it says below its views (`scene::Card::to_text`: the
/// page hands it to the picture module, which draws it as `hypercam render` does).
pub fn pose(state: &str) -> Result<Json, String> {
    let state = parse(state)?;
    let posed = exercises::posed_of(&state)?;
    let exercise = state.params.get::<Exercise>();
    Ok(Json::obj([
        ("kind", Json::Str(posed.kind.name().to_owned())),
        ("title", Json::Str(posed.kind.title().to_owned())),
        ("question", Json::Str(posed.kind.question(&posed.givens))),
        ("form", Json::Str(posed.kind.form().name().to_owned())),
        ("fields", Json::strs(posed.fields())),
        ("hints", Json::strs(posed.kind.hints(&posed.givens))),
        ("answers_hidden", Json::Bool(exercise.answers_hidden)),
        ("answer", Json::Str(posed.answer_text())),
        ("card", Json::Str(exercises::card::card(&exercise, &posed).to_text())),
    ]))
}

/// Marks `answer` to the exercise of `state`: `verdict` (the JSON `hypercam check` prints),
/// `said` (its message without the sentence that gives the right answer, for the page while
/// the answer is not to be shown) and `state`, the state with the camera turned to the answer's
/// rotation (the views draw the student's answer; a point leaves the camera as it was).
pub fn check(state: &str, answer: &str) -> Result<Json, String> {
    let mut state = parse(state)?;
    let posed = exercises::posed_of(&state)?;
    let (typed, verdict) = posed.mark(answer)?;
    if let Some(q) = posed.rotation_of(&typed) {
        state.rotation = Rotation::Quat(q);
        state.interp = None;
    }
    Ok(Json::obj([
        ("verdict", verdict.to_json()),
        ("said", Json::Str(verdict.message_without_answer.clone())),
        ("state", Json::Str(state.to_string())),
    ]))
}

/// The state of the next exercise of the same kind: the next seed (1 after the last), its
/// givens drawn again (those written out are dropped, or it would be the same exercise), the
/// camera back at the start.
pub fn next(state: &str) -> Result<String, String> {
    let mut state = parse(state)?;
    exercises::posed_of(&state)?;
    let e = state.params.get::<Exercise>();
    state.params.set(Exercise { seed: e.seed % MAX_SEED + 1, written: Givens::default(), ..e });
    state.rotation = State::default().rotation;
    state.interp = None;
    Ok(state.to_string())
}

#[cfg(test)]
mod tests {
    use super::{check, next, pose};
    use hypercam_core::exercises::{KINDS, sheet};
    use hypercam_core::json::Json;

    fn field<'a>(json: &'a Json, name: &str) -> &'a Json {
        json.get(name).unwrap_or_else(|| panic!("no {name}"))
    }
    fn text(json: &Json, name: &str) -> String {
        match field(json, name) {
            Json::Str(s) => s.clone(),
            other => panic!("{name} is not a string: {other:?}"),
        }
    }

    #[test]
    fn every_kind_poses_its_seeds_and_its_own_answer_checks_right_with_the_camera_turned_to_it() {
        for kind in KINDS {
            for seed in 1..=40 {
                let state = sheet::state_of(*kind, seed).to_string();
                let posed = pose(&state).unwrap();
                assert_eq!(text(&posed, "kind"), kind.name());
                // The card the page hands the picture module is the one `hypercam render` draws.
                let parsed = hypercam_core::state::State::parse(&state).unwrap().state;
                assert_eq!(text(&posed, "card"), hypercam_core::exercises::card::of(&parsed).unwrap().unwrap().to_text());
                let answer = text(&posed, "answer");
                let marked = check(&state, &answer).unwrap();
                assert_eq!(field(field(&marked, "verdict"), "correct"), &Json::Bool(true), "{state} {answer}");
                let after = text(&marked, "state");
                let exercise = |s: &str| hypercam_core::state::State::parse(s).unwrap().state.params.get::<hypercam_core::exercises::Exercise>();
                assert_eq!(exercise(&after), exercise(&state), "the exercise is kept: {after}");
                // The camera is the answer's rotation now (a point leaves it where it was).
                let posed = hypercam_core::exercises::posed_of(&hypercam_core::state::State::parse(&state).unwrap().state).unwrap();
                let camera = hypercam_core::state::State::parse(&after).unwrap().state.orientation();
                match posed.rotation_of(&hypercam_core::exercises::Answer::parse(&answer).unwrap()) {
                    Some(q) => assert!(hypercam_core::quat::angle_between(camera, q) < 1e-9, "{after}: the camera is not {answer}"),
                    None => assert_eq!(kind.name(), "ndc"),
                }
            }
        }
    }

    #[test]
    fn a_mistake_is_named_but_the_page_is_not_told_the_answer() {
        // ex=product&seed=2: q2·q1 is the product_order mistake.
        let state = "ex=product&seed=2";
        let posed = hypercam_core::exercises::posed_of(&hypercam_core::state::State::parse(state).unwrap().state).unwrap();
        let (q1, q2) = (posed.givens.q1.unwrap(), posed.givens.q2.unwrap());
        let wrong = hypercam_core::exercises::Answer::quat(hypercam_core::quat::hamilton(q2, q1)).to_string();
        let marked = check(state, &wrong).unwrap();
        let verdict = field(&marked, "verdict");
        assert_eq!(field(verdict, "diagnosis"), &Json::Str("product_order".into()));
        let right = posed.answer_text();
        assert!(text(verdict, "message").contains(&right), "the CLI's message names the right answer");
        let said = text(&marked, "said");
        assert!(!said.contains(&right) && !said.contains("right answer is"), "{said}");
        assert!(text(verdict, "message").starts_with(&said));
    }

    #[test]
    fn bad_input_is_refused_naming_what_is_wrong() {
        assert!(pose("").unwrap_err().starts_with("ex: the state has no exercise"));
        assert!(pose("ex=nope").unwrap_err().starts_with("ex: "));
        assert!(check("ex=quat", "q=1,0,0").unwrap_err().starts_with("q: "));
        assert!(check("ex=quat", "q=1,x,0,0").unwrap_err().contains("'x' is not a finite number"));
        assert!(check("ex=quat", "euler=1,2,3").unwrap_err().starts_with("answer: "));
        assert!(check("q=1,0,0,0", "q=1,0,0,0").unwrap_err().starts_with("ex: "));
        assert!(next("lesson=euler").unwrap_err().starts_with("ex: "));
    }

    #[test]
    fn the_next_exercise_is_the_next_seed_of_the_same_kind_with_its_own_givens() {
        assert_eq!(next("ex=quat&seed=3&tol=1&answers=hidden&q=0,1,0,0").unwrap(), "ex=quat&seed=4&tol=1&answers=hidden");
        assert_eq!(next("ex=quat").unwrap(), "ex=quat&seed=2");
        assert_eq!(next(&format!("ex=matrix&seed={}", hypercam_core::exercises::MAX_SEED)).unwrap(), "ex=matrix");
        assert_eq!(next("ex=quat&seed=3&ex_q=1,0,0,0").unwrap(), "ex=quat&seed=4");
    }
}
