//! The side panel tested as a panel (issue 10, item 6): each lesson's panel is driven through
//! its widgets, natively, with the app's own `Controls` drawing them each frame (see `kit`), and
//! each test checks both what the state became and what the panel shows. The widgets are found
//! by their accessible labels, as a user (or a screen reader) finds them: a test fails when the
//! widget is gone, or is there and does nothing.
//!
//! Every lesson of the core's registry is covered by the first two tests, so an eighth lesson is
//! tested from its registry line. The polar and arcball lessons' own controls are drags in the
//! world view (`web/src/lessons/{polar,arcball}.rs`, tried by `web/src/lessons/drag.rs`): they
//! are tested in the browser (`tests/e2e/lessons/polar.test.mjs`, `arcball.test.mjs`);
//! here their panels show their title and text like every lesson's.

mod kit;

use eframe::egui;
use egui::accesskit::Role;
use glam::{DQuat, DVec3};
use hypercam_core::interp::{Method, Way};
use hypercam_core::json::Json;
use hypercam_core::lessons::algebra::model::Pair;
use hypercam_core::lessons::doublecover::params::Turn;
use hypercam_core::lessons::euler::params::Replay;
use hypercam_core::lessons::matrices::params::Probe;
use hypercam_core::lessons::{self, LESSONS, Lesson};
use hypercam_core::numbers::{fixed, list};
use hypercam_core::quat;
use hypercam_core::state::{Rotation, State};
use kit::Harness;
use kittest::{NodeT, Queryable};

fn opening(lesson: &dyn Lesson) -> State {
    State::parse(lesson.info().state).expect("the registry's tests parse every lesson state").state
}

fn lesson(name: &str) -> &'static dyn Lesson {
    lessons::find(name).unwrap_or_else(|| panic!("no lesson {name}"))
}

fn open(name: &str) -> Harness {
    Harness::new(opening(lesson(name)))
}

/// The report the app makes of the harness's state now (what its next frame shows).
fn report(h: &Harness) -> Json {
    hypercam_core::report::report(&h.state)
}

fn number(j: Option<&Json>) -> f64 {
    match j {
        Some(Json::Num(x)) => *x,
        other => panic!("not a number: {other:?}"),
    }
}

/// A number field (`DragValue`) by its accessible name.
#[track_caller]
fn field<'a>(h: &'a Harness, name: &'a str) -> kit::Node<'a> {
    h.get_by_role_and_label(Role::SpinButton, name)
}

/// Angle between two orientations, radians (0 when they are the same rotation).
fn apart(a: DQuat, b: DQuat) -> f64 {
    quat::angle_between(a, b)
}

#[test]
fn every_lesson_opens_from_the_menu_with_its_title_and_text() {
    for l in LESSONS {
        let info = l.info();
        let mut h = Harness::new(State::default());
        assert!(!h.shows(info.text), "{}: its text is shown before it is chosen", info.name);
        h.get_by_label(&format!("{} · {}", info.title, info.summary)).click();
        h.run();
        assert_eq!(h.state, opening(*l), "{}: the menu opens the lesson's opening state", info.name);
        assert!(h.shows(info.title), "{}: the panel shows the title", info.name);
        assert!(h.shows(info.text), "{}: the panel shows the text", info.name);
        assert!(h.get_by_label("Start the lesson").enabled(), "{}", info.name);
    }
}

#[test]
fn save_picture_and_share_buttons_ask_the_page_and_change_nothing() {
    use hypercam_web::host::shared::PageAction;
    let mut h = open("euler");
    let before = h.state.clone();
    h.get_by_label("Save picture").click();
    h.run();
    assert_eq!(h.take_requested(), [PageAction::SavePicture]);
    h.get_by_label("Share").click();
    h.run();
    assert_eq!(h.take_requested(), [PageAction::Share]);
    assert_eq!(h.state, before, "the state is the picture's, not changed by it");
    assert_eq!(PageAction::SavePicture.name(), "save-picture", "the name site/app.js listens for");
    assert_eq!(PageAction::Share.name(), "share");
}

#[test]
fn every_lessons_start_button_brings_back_its_opening_state() {
    for l in LESSONS {
        let info = l.info();
        let mut h = Harness::new(opening(*l));
        // Move away from the opening state through a shared control (the lens's fov).
        let fov = if (h.state.lens.fov - 90.0).abs() < 1.0 { 40.0 } else { 90.0 };
        h.get_by_role_and_label(Role::Slider, "fov (vertical)").set_value(fov);
        h.run();
        assert_eq!(h.state.lens.fov, fov, "{}: the fov slider", info.name);
        assert_ne!(h.state, opening(*l), "{}", info.name);
        h.get_by_label("Start the lesson").click();
        h.run();
        assert_eq!(h.state, opening(*l), "{}: Start the lesson", info.name);
        assert!(h.shows(info.title) && h.shows(info.text), "{}", info.name);
    }
}

#[test]
fn matrices_probe_fields_move_the_probe_and_reset_restores_it() {
    let mut h = open(lessons::matrices::NAME);
    let probe = |h: &Harness| h.state.params.get::<Probe>().0;
    let start = probe(&h);
    assert_eq!(field(&h, "probe p x").number(), Some(start.x), "the field shows the probe");
    field(&h, "probe p x").set_value(1.25);
    h.run();
    field(&h, "probe p z").set_value(-3.5);
    h.run();
    assert_eq!(probe(&h), DVec3::new(1.25, start.y, -3.5));
    // A mouse drag to the right raises the value (0.02 per point).
    field(&h, "probe p y").drag(egui::vec2(40.0, 0.0));
    h.run();
    assert!(probe(&h).y > start.y + 0.3, "dragged y: {} from {}", probe(&h).y, start.y);
    let moved = probe(&h);
    // The numbers panel shows the probe where it is now (the report's `matrices.probe.world`).
    assert_eq!(h.after("probe p (world)"), list(&moved.to_array(), 4));
    assert_eq!(field(&h, "probe p y").number(), Some(moved.y));

    h.get_by_label("reset").click();
    h.run();
    assert_eq!(probe(&h), hypercam_core::lessons::matrices::model::DEFAULT_PROBE);
    assert_eq!(h.after("probe p (world)"), list(&probe(&h).to_array(), 4));
}

#[test]
fn algebra_q1_fields_change_q1_and_the_products_follow() {
    let mut h = open(lessons::algebra::NAME);
    let pair = |h: &Harness| h.state.params.get::<Pair>();
    let q2 = pair(&h).q2;
    let typed = [0.5, 1.0, -2.0, 0.25];
    for (name, v) in ["q₁ w", "q₁ x", "q₁ y", "q₁ z"].into_iter().zip(typed) {
        field(&h, name).set_value(v);
        h.run();
    }
    let q1 = quat::from_wxyz(typed);
    assert_eq!(pair(&h).q1, q1, "q1 is kept as typed");
    assert_eq!(pair(&h).q2, q2, "q2 is left alone");
    // The Products section shows the two Hamilton products of the new q1 (the lecture's
    // component formulas, in `quat::hamilton`).
    let r = report(&h);
    for (key, a, b) in [("q1q2", q1, q2), ("q2q1", q2, q1)] {
        let p = r.get("algebra").and_then(|x| x.get(key)).unwrap_or_else(|| panic!("no {key} in the report"));
        let Some(Json::Str(name)) = p.get("name") else { panic!("{key} has no name") };
        let product = quat::to_wxyz(quat::hamilton(a, b));
        assert!(h.shows(&format!("{name} = {}", list(&product, 4))), "{key}: {:#?}", h.texts());
        // The report's value is the same product.
        let value: Vec<f64> = match p.get("value") {
            Some(Json::Arr(v)) => v.iter().map(|x| number(Some(x))).collect(),
            other => panic!("no {key} value: {other:?}"),
        };
        assert_eq!(value, product, "{key}");
    }
    assert!(h.shows("q1 q2 = [2.5, 0.75, −1.5, 1.25]"), "as the lecture's formulas give it");
    assert!(h.shows(&format!("|q₁| = {}", fixed(quat::length(q1), 6))));

    // Normalize (q₁'s, the first of the two) makes it a unit quaternion.
    h.get_all_by_label("Normalize").next().expect("q₁'s Normalize").click();
    h.run();
    assert!((quat::length(pair(&h).q1) - 1.0).abs() < 1e-15);
    assert!(apart(pair(&h).q1, quat::normalize(q1).expect("not zero")) < 1e-12, "the same direction");
    assert!(h.shows(&format!("|q₁| = {}", fixed(1.0, 6))), "{:#?}", h.texts());
}

#[test]
fn doublecover_slider_and_play_turn_the_camera_and_the_panel_shows_the_angles() {
    let mut h = open(lessons::doublecover::NAME);
    h.get_by_role_and_label(Role::Slider, "turn about Y").set_value(200.0);
    h.run();
    let turn = |h: &Harness| h.state.params.get::<Turn>().0;
    assert_eq!(turn(&h), 200.0);
    let r = report(&h);
    let d = r.get("doublecover").expect("the report's doublecover object");
    for (label, key) in [
        ("turned the camera", "turn_deg"),
        ("walked on S³ (turn / 2)", "s3_travelled_deg"),
        ("q₀ to q on S³, acos(q₀·q)", "s3_arc_deg"),
        ("rotation q₀ → q, 2 acos|q₀·q|", "rotation_deg"),
    ] {
        assert_eq!(h.after(label), format!("{}°", fixed(number(d.get(key)), 2)), "{label}");
    }
    assert_eq!(h.after("turned the camera"), "200°");
    assert_eq!(h.after("walked on S³ (turn / 2)"), "100°");

    // Play turns on by itself, frame after frame; Pause stops it.
    h.get_by_label("▶ Play the turn").click();
    h.steps(6);
    let played = turn(&h);
    assert!(played > 200.0, "the turn plays: {played}");
    h.get_by_label("▮▮ Pause").click();
    h.run();
    let paused = turn(&h);
    h.steps(4);
    assert_eq!(turn(&h), paused, "paused");
    assert!(h.query_by_label("▶ Play the turn").is_some());
    assert_eq!(h.after("turned the camera"), format!("{}°", fixed(paused, 2)));
}

#[test]
fn euler_replay_slider_and_button_move_the_replay() {
    let mut h = open(lessons::euler::NAME);
    let s = |h: &Harness| h.state.params.get::<Replay>().0;
    assert_eq!(s(&h), 0.0);
    h.get_by_role_and_label(Role::Slider, "replay s").set_value(0.5);
    h.run();
    assert_eq!(s(&h), 0.5);
    let r = report(&h);
    let replay = r.get("replay").expect("the report's replay object");
    // The panel says the report's turn and the Euler angles that orientation needs.
    let angle = fixed(number(replay.get("angle_deg")), 1);
    let needed: Vec<String> = match replay.get("euler_deg") {
        Some(Json::Arr(v)) => v.iter().map(|d| format!("{}°", fixed(number(Some(d)), 1))).collect(),
        other => panic!("no euler_deg: {other:?}"),
    };
    let says = format!("turned {angle}° about that axis by q·q₀; the angles it needs: {}", needed.join(", "));
    assert!(h.shows(&says), "{says} in {:#?}", h.texts());
    assert_ne!(angle, fixed(0.0, 1), "half-way, the camera has turned");

    // The button replays it from where it is, on by itself.
    h.get_by_label("▶ Replay with quaternions").click();
    h.steps(6);
    assert!(s(&h) > 0.5 && s(&h) < 1.0, "replaying: {}", s(&h));
    h.get_by_label("▮▮ Pause").click();
    h.run();
    assert!(h.query_by_label("▶ Replay with quaternions").is_some());
}

#[test]
fn slerp_t_slider_and_the_method_and_way_selectors_change_the_interpolation() {
    let mut h = open(lessons::slerp::NAME);
    let start = h.state.interp.expect("the slerp lesson interpolates");
    h.get_by_role_and_label(Role::Slider, "t").set_value(0.25);
    h.run();
    assert_eq!(h.state.interp.map(|i| i.t), Some(0.25));

    for m in Method::ALL {
        // A button: the numbers panel has rows of the same names.
        h.get_by_role_and_label(Role::Button, m.name()).click();
        h.run();
        assert_eq!(h.state.interp.map(|i| i.method), Some(m));
        assert!(h.get_by_role_and_label(Role::Button, m.name()).selected(), "{} shows as chosen", m.name());
    }
    for w in Way::ALL {
        let label = format!("{} way", w.name());
        h.get_by_label(&label).click();
        h.run();
        assert_eq!(h.state.interp.map(|i| i.way), Some(w));
        assert!(h.get_by_label(&label).selected(), "{label} shows as chosen");
    }
    let i = h.state.interp.expect("still interpolating");
    assert_eq!((i.a, i.b, i.t), (start.a, start.b, 0.25), "the keys are left alone");
    // The camera is the interpolant; "Set b from camera" makes it the key b, at t = 1.
    let camera = h.state.orientation();
    h.get_by_label("Set b from camera").click();
    h.run();
    let i = h.state.interp.expect("still interpolating");
    assert_eq!((i.b, i.t), (camera, 1.0));
    assert!(apart(h.state.orientation(), camera) < 1e-12, "the camera stays where it is");

    // Play t moves t on by itself (looping), from the key b at t = 1 back round.
    h.get_by_label("▶ Play t").click();
    h.steps(6);
    let t = h.state.interp.map_or(f64::NAN, |i| i.t);
    assert!(t > 0.0 && t < 0.5, "t plays on, past 1 to the start: {t}");
    h.get_by_label("▮▮ Pause").click();
    h.run();
    assert!(h.query_by_label("▶ Play t").is_some());
}

#[test]
fn polar_and_arcball_panels_show_their_text() {
    // Their controls are drags in the world view: tested in the browser (see the top).
    for name in [lessons::polar::NAME, lessons::arcball::NAME] {
        let info = lesson(name).info();
        let h = open(name);
        assert!(h.shows(info.title) && h.shows(info.text), "{name}");
        assert!(h.query_by_label("Start the lesson").is_some(), "{name}");
    }
    // The polar lesson opens in the polar model, whose sliders are the controls' own.
    let mut h = open(lessons::polar::NAME);
    h.get_by_role_and_label(Role::Slider, "azimuth (about Y)").set_value(-120.0);
    h.run();
    assert!(matches!(h.state.rotation, Rotation::Polar { azimuth, .. } if azimuth == -120.0));
}

#[test]
fn free_camera_quaternion_fields_set_the_orientation_normalized() {
    let mut h = Harness::new(State::default());
    for (name, v) in [("w", 1.0), ("x", 1.0), ("y", 0.0), ("z", 0.0)] {
        field(&h, name).set_value(v);
        h.run();
    }
    let expected = quat::normalize(quat::from_wxyz([1.0, 1.0, 0.0, 0.0])).expect("not zero");
    assert!(matches!(h.state.rotation, Rotation::Quat(q) if q == expected), "{:?}", h.state.rotation);
    assert!(h.shows("typed |q| = 1.4142, normalized to 1"), "{:#?}", h.texts());
    assert_eq!(h.after("q [w x y z]"), list(&quat::to_wxyz(expected), 4), "the numbers show the unit q");
    // The fields keep what was typed.
    assert_eq!(field(&h, "w").number(), Some(1.0));

    // A zero quaternion is refused with a message.
    field(&h, "w").set_value(0.0);
    h.run();
    assert!(matches!(h.state.rotation, Rotation::Quat(q) if q == DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0)), "half a turn about x");
    let before = h.state.rotation;
    field(&h, "x").set_value(0.0);
    h.run();
    assert_eq!(h.state.rotation, before, "no orientation from zero");
    assert!(h.shows("q: a zero quaternion has no orientation"));
}

#[test]
fn free_camera_model_selector_converts_the_orientation() {
    let mut h = Harness::new(State::default());
    field(&h, "x").set_value(0.3);
    h.run();
    let q = h.state.orientation();
    assert!(apart(q, DQuat::IDENTITY) > 0.1, "the field turned the camera");
    assert!(h.get_by_label("Quaternion").selected());

    h.get_by_label("Euler").click();
    h.run();
    assert!(matches!(h.state.rotation, Rotation::Euler { .. }), "{:?}", h.state.rotation);
    assert!(h.get_by_label("Euler").selected());
    assert!(apart(h.state.orientation(), q) < 1e-9, "the same orientation in Euler angles");
    assert!(h.query_by_label("order (intrinsic)").is_some(), "the Euler controls are shown");
    assert!(h.query_all_by_role(Role::SpinButton).all(|n| n.accesskit_node().label().as_deref() != Some("w")), "no quaternion fields");

    h.get_by_label("Quaternion").click();
    h.run();
    assert!(matches!(h.state.rotation, Rotation::Quat(_)));
    assert!(apart(h.state.orientation(), q) < 1e-9, "and back");
    assert!(field(&h, "w").number().is_some_and(|w| (w - quat::to_wxyz(h.state.orientation())[0]).abs() < 1e-12));
}

#[test]
fn conventions_header_opens_the_view_and_scipy_s_fields_take_scipy_s_quaternion() {
    let mut h = Harness::new(State::default());
    h.get_by_label("Conventions: scipy, Eigen, OpenCV, COLMAP…").click();
    h.run();
    assert_eq!(h.state.to_string(), "conv=all", "opening the view writes conv=all");
    assert!(h.shows("Which convention is this?"), "{:#?}", h.texts());
    // Speaking scipy: the quaternion fields are scipy's, x, y, z, w.
    h.state = State::parse("conv=scipy").unwrap().state;
    h.run();
    for (name, v) in [("x", 0.1), ("y", 0.3), ("z", -0.2), ("w", 0.9)] {
        field(&h, &format!("q as scipy {name}")).set_value(v);
        h.run();
    }
    let expected = quat::normalize(DQuat::from_xyzw(0.1, 0.3, -0.2, 0.9)).expect("not zero");
    let Rotation::Quat(q) = h.state.rotation else { panic!("{:?}", h.state.rotation) };
    assert!(q.abs_diff_eq(expected, 1e-15), "{q:?}");
    assert!(h.state.to_string().starts_with("q=0.923"), "the state keeps the lecture's w first: {}", h.state);
    assert_eq!(h.after("scipy\nq [x y z w]"), list(&[expected.x, expected.y, expected.z, expected.w], 4), "the numbers speak scipy");
    assert_eq!(h.after("q [w x y z]"), list(&quat::to_wxyz(expected), 4), "beside the lecture's");
    // A camera system's fields are its own quaternion (OpenCV's world-to-camera, w first).
    h.state = State::parse("q=0.9,0.1,0.3,-0.2&conv=opencv").unwrap().state;
    h.run();
    let e = hypercam_core::conventions::entry(hypercam_core::conventions::find("opencv").unwrap(), &h.state);
    assert_eq!(field(&h, "q as opencv w").number().map(|v| fixed(v, 4)), Some(fixed(e.quat.w, 4)));
}
