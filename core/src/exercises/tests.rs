//! The exercises against their oracles: every seed's answer checks right, −q is `negated`,
//! the answer each mistake gives is named as that mistake, the givens of a seed stay what they
//! were (goldens), and glam's own Euler conventions agree with ours.

use glam::{DQuat, EulerRot};
use proptest::prelude::*;

use super::*;
use crate::euler::EulerOrder;
use crate::quat;
use crate::state::State;

fn posed(state: &str) -> Posed {
    State::parse(state).unwrap().state.params.get::<Exercise>().posed().unwrap().expect("an exercise")
}

fn mark(p: &Posed, answer: &str) -> Verdict {
    check(p, &Answer::parse(answer).unwrap()).unwrap()
}

/// Seeds per kind in the sweeps (every seed of 1..=N).
const SEEDS: u64 = 400;

#[test]
fn the_registry_names_each_kind_once() {
    assert_eq!(KINDS.iter().map(|k| k.name()).collect::<Vec<_>>(), NAMES);
    for k in KINDS {
        assert!(find(k.name()).is_some_and(|f| f == *k));
        assert!(!k.title().is_empty());
    }
    assert!(find("nope").is_none());
}

#[test]
fn an_exercise_is_a_state_that_prints_and_reads_back() {
    let s = "ex=quat&seed=7&tol=0.5&answers=hidden&ex_euler=30,45,60&ex_order=XYZ&ex_frame=extrinsic";
    let parsed = State::parse(s).unwrap();
    assert!(parsed.warnings.is_empty(), "{:?}", parsed.warnings);
    assert_eq!(parsed.state.to_string(), s);
    let e = parsed.state.params.get::<Exercise>();
    assert_eq!((e.seed, e.tol, e.answers_hidden), (7, Some(0.5), true));
    // Written givens win over the seed's.
    let p = e.posed().unwrap().unwrap();
    assert_eq!((p.givens.euler, p.givens.order, p.givens.extrinsic), (Some([30.0, 45.0, 60.0]), Some(EulerOrder::XYZ), Some(true)));
    assert_eq!(p.tolerance, 0.5);
    // The seed 1 is left out; without ex= an exercise's keys are ignored with a warning.
    assert_eq!(State::parse("ex=matrix&seed=1").unwrap().state.to_string(), "ex=matrix");
    let lone = State::parse("seed=3&ex_q=0,1,0,0").unwrap();
    assert_eq!(lone.state.to_string(), "");
    assert_eq!(lone.warnings.len(), 2, "{:?}", lone.warnings);
    // The canonical string puts the exercise after the arcball's keys, before the presentation's.
    assert_eq!(State::parse("theme=dark&ex=slerp&q=0,1,0,0").unwrap().state.to_string(), "q=0,1,0,0&ex=slerp&theme=dark");
}

#[test]
fn bad_exercise_keys_are_named() {
    let err = |s: &str| State::parse(s).unwrap_err().to_string();
    assert!(err("ex=nope").starts_with("ex: 'nope' is not one of reach, quat,"), "{}", err("ex=nope"));
    assert!(err("ex=quat&seed=1.5").starts_with("seed: "));
    assert!(err("ex=quat&seed=-1").starts_with("seed: "));
    assert!(err("ex=quat&tol=0").starts_with("tol: "));
    assert!(err("ex=quat&ex_euler=1,2").starts_with("ex_euler: "));
    assert!(err("ex=quat&ex_euler=1,2,1000").starts_with("ex_euler: "));
    assert!(err("ex=axisangle&ex_axis=0,0,0").starts_with("ex_axis: the axis must not be"));
    assert!(err("ex=product&ex_q1=0,0,0,0").starts_with("ex_q1: "));
    assert!(err("ex=slerp&ex_t=2").starts_with("ex_t: "));
    assert!(err("ex=arcball&ex_p0=0,1e9").starts_with("ex_p0: "));
    assert!(err("ex=quat&ex_frame=sideways").starts_with("ex_frame: "));
    assert!(err("ex=ndc&ex_fov=180").starts_with("ex_fov: "));
    assert!(err("ex=ndc&ex_probe=1,2").starts_with("ex_probe: "));
    // What only the givens together can say is said when the exercise is posed.
    let problem = |s: &str| State::parse(s).unwrap().state.params.get::<Exercise>().posed().unwrap_err().to_string();
    assert!(problem("ex=ndc&ex_near=5&ex_far=2").starts_with("ex_far: the far plane must be farther"), "{}", problem("ex=ndc&ex_near=5&ex_far=2"));
    assert!(problem("ex=ndc&ex_near=500").starts_with("ex_near: the far plane must be farther"));
    // The eye of ex_q=1,0,0,0 at distance 4 from the origin is (0, 0, 4): z = 4 is its plane.
    let eye_plane = "ex=ndc&ex_q=1,0,0,0&ex_target=0,0,0&ex_dist=4&ex_probe=3,1,4";
    assert!(problem(eye_plane).starts_with("ex_probe: the point is in the camera's eye plane"), "{}", problem(eye_plane));
}

/// The givens of a few seeds, as they must stay: a change to the generator or to a kind's
/// drawing would give every student other numbers for the same homework.
#[test]
fn seeds_give_the_same_givens_in_every_release() {
    let givens = |s: &str| posed(s).givens.to_json().to_text();
    let golden = [
        ("ex=quat", r#"{"euler":[90,60,-165],"order":"YZX"}"#),
        ("ex=reach", r#"{"q":[0.9159756150367534,-0.37940952255126037,-0.1205904774487396,-0.049950211252314816]}"#),
        ("ex=ndc&seed=2", r#"{"q":[6.123233995736766e-17,0,1,0],"probe":[2,0,-1],"target":[1,0,-1],"dist":5,"fov":60,"aspect":2,"near":1,"far":10}"#),
        ("ex=quat&seed=2", r#"{"euler":[-120,75,-60],"order":"YXZ","extrinsic":true}"#),
        ("ex=axisangle&seed=3", r#"{"axis":[1,0,0],"angle":225}"#),
        ("ex=arcball&seed=4", r#"{"p0":[0.4,-0.4],"p1":[0.1,-0.7]}"#),
        ("ex=euler&seed=5", r#"{"order":"YXZ","q":[0.44957445286627673,0.2852655962149631,-0.0191151182893972,-0.8462511230118941]}"#),
        ("ex=matrix&seed=5", r#"{"q":[0.28526559621496317,-0.019115118289397076,0.4495744528662767,-0.8462511230118941]}"#),
        ("ex=product&seed=5", r#"{"q1":[0.5000000000000001,0,0,-0.8660254037844386],"q2":[0.9659258262890683,0,0.25881904510252074,0]}"#),
        (
            "ex=slerp&seed=5",
            r#"{"a":[0.7071067811865476,0.7071067811865475,0,0],"b":[0.25881904510252074,-0.9659258262890683,0,0],"t":0.5,"way":"short"}"#,
        ),
    ];
    let got: Vec<(&str, String)> = golden.iter().map(|(state, _)| (*state, givens(state))).collect();
    assert_eq!(got, golden.map(|(s, g)| (s, g.to_owned())));
}

/// Every kind, every seed: the right answer is right, and −q is right as well (`negated`)
/// where the double cover makes it so, wrong (`negated`) where the sign matters.
#[test]
fn every_seed_s_answer_checks_right() {
    for kind in KINDS {
        for seed in 1..=SEEDS {
            let p = posed(&format!("ex={}&seed={seed}", kind.name()));
            let answer = kind.answer(&p.givens);
            let v = check(&p, &answer).unwrap();
            assert!(v.correct && v.diagnosis.is_none() && v.error < 1e-9, "{} seed {seed}: {v:?}", kind.name());
            if let Answer::Quat(c) = answer {
                let v = check(&p, &Answer::Quat(c.map(|x| -x))).unwrap();
                assert_eq!(v.diagnosis, Some("negated"), "{} seed {seed}", kind.name());
                assert_eq!(v.correct, kind.sign_free(), "{} seed {seed}: {v:?}", kind.name());
            }
            // Typed to 3 decimals, it is still right.
            let rounded = match answer {
                Answer::Quat(c) => Answer::Quat(c.map(|x| (x * 1000.0).round() / 1000.0)),
                Answer::Euler(c) => Answer::Euler(c.map(|x| (x * 1000.0).round() / 1000.0)),
                Answer::Matrix(c) => Answer::Matrix(c.map(|x| (x * 1000.0).round() / 1000.0)),
                Answer::Ndc(c) => Answer::Ndc(c.map(|x| (x * 1000.0).round() / 1000.0)),
            };
            let v = check(&p, &rounded).unwrap();
            assert!(v.correct, "{} seed {seed}: {rounded} is {v:?}", kind.name());
        }
    }
}

/// The answer each mistake gives is named as that mistake for at least 99% of the seeds where
/// it can be told apart. Two kinds of seed are counted apart, and bounded: those where the
/// mistake gives the right answer itself (the conjugate of a half turn is −q), and those where
/// an earlier mistake of the list gives the same answer (then that one is named, as it must be).
#[test]
fn each_mistake_is_named_for_nearly_every_seed() {
    for kind in KINDS {
        let names: Vec<&str> = kind.mistakes(&posed(&format!("ex={}", kind.name())).givens).iter().map(|(m, _)| m.name).collect();
        for (i, name) in names.iter().enumerate() {
            let (mut named, mut right, mut earlier, mut other) = (0u64, 0u64, 0u64, Vec::new());
            for seed in 1..=SEEDS {
                let p = posed(&format!("ex={}&seed={seed}", kind.name()));
                let mistakes = kind.mistakes(&p.givens);
                let wrong = mistakes[i].1;
                if mark::indistinct(*kind, &p.givens, name, p.tolerance) {
                    right += 1;
                    continue;
                }
                let v = check(&p, &wrong).unwrap();
                assert!(!v.correct, "{} seed {seed}: the {name} answer {wrong} is marked right", kind.name());
                // What the page says while the answer is hidden names the mistake, not the answer.
                let right_text = p.answer_text();
                assert_eq!(v.message.replacen(&format!(" The right answer is {right_text}."), "", 1), v.message_without_answer);
                assert!(!v.message_without_answer.contains(&right_text), "{} seed {seed}: {v:?}", kind.name());
                if v.diagnosis == Some(name) {
                    named += 1;
                } else if v.diagnosis.is_some_and(|d| names[..i].contains(&d)) {
                    earlier += 1;
                } else {
                    other.push((seed, v.diagnosis));
                }
            }
            let told_apart = SEEDS - right - earlier;
            // `cargo test -p hypercam-core each_mistake -- --nocapture` prints the counts.
            println!("{} {name}: named {named} of {told_apart}; right itself for {right}, an earlier mistake's for {earlier}", kind.name());
            assert!(named * 100 >= told_apart * 99, "{} {name}: named {named} of {told_apart} (others: {other:?})", kind.name());
            assert!(
                right * 3 <= SEEDS && earlier * 10 <= SEEDS,
                "{} {name}: right for {right} seeds, an earlier mistake's for {earlier}",
                kind.name()
            );
        }
    }
}

/// The keys of a slerp exercise are different rotations, and not a half turn apart, where "the
/// short way" would name neither way (scipy's Slerp once took the other: tests/oracles/).
#[test]
fn slerp_keys_have_one_short_way() {
    for seed in 1..=SEEDS {
        let g = posed(&format!("ex=slerp&seed={seed}")).givens;
        let d = quat::dot(g.a.unwrap(), g.b.unwrap()).abs();
        assert!(d > 0.01 && d < 0.999, "seed {seed}: a · b = {d}");
    }
}

#[test]
fn a_quaternion_off_unit_length_is_not_a_rotation() {
    let p = posed("ex=axisangle&ex_axis=0,0,1&ex_angle=90");
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!(mark(&p, &format!("q={h},0,0,{h}")).correct);
    let v = mark(&p, "q=1,0,0,1");
    assert_eq!((v.correct, v.diagnosis), (false, Some("not_unit")));
    assert!(v.message.contains("points the right way"), "{}", v.message);
    let v = mark(&p, "q=0,0,0,0");
    assert_eq!((v.correct, v.diagnosis), (false, Some("not_unit")));
    // The axis as written, not normalized: its own mistake, before not_unit.
    let p = posed("ex=axisangle&ex_axis=1,1,0&ex_angle=90");
    let v = mark(&p, &format!("q={h},{h},{h},0"));
    assert_eq!(v.diagnosis, Some("axis_not_normalized"), "{v:?}");
}

#[test]
fn a_matrix_that_is_no_rotation_is_named() {
    let p = posed("ex=matrix&ex_q=1,0,0,0");
    assert!(mark(&p, "m=1,0,0,0,1,0,0,0,1").correct);
    assert_eq!(mark(&p, "m=-1,0,0,0,1,0,0,0,1").diagnosis, Some("not_rotation"));
    assert_eq!(mark(&p, "m=2,0,0,0,2,0,0,0,2").diagnosis, Some("not_rotation"));
    assert_eq!(mark(&p, "m=0,0,0,0,0,0,0,0,0").diagnosis, Some("not_rotation"));
}

#[test]
fn an_answer_of_another_form_is_refused_by_name() {
    let p = posed("ex=matrix");
    let e = check(&p, &Answer::parse("q=1,0,0,0").unwrap()).unwrap_err().to_string();
    assert_eq!(e, "answer: 'q' is not one of m= nine numbers, row by row");
}

#[test]
fn at_gimbal_lock_any_split_is_right_and_the_verdict_says_why() {
    // q = a 90° pitch about X: in YXZ the middle angle is 90°, and yaw and roll couple.
    let p = posed("ex=euler&ex_q=0.7071067811865476,0.7071067811865476,0,0&ex_order=YXZ&ex_frame=intrinsic");
    assert!(mark(&p, "euler=0,90,0").correct);
    // Only a combination of yaw and roll is fixed: their sum or their difference, by the order.
    let (same, opposite) = (mark(&p, "euler=30,90,30"), mark(&p, "euler=30,90,-30"));
    assert!(same.correct != opposite.correct, "{same:?} {opposite:?}");
    let free = if same.correct { ["euler=30,90,30", "euler=-45,90,-45"] } else { ["euler=30,90,-30", "euler=-45,90,45"] };
    for split in free {
        let v = mark(&p, split);
        assert!(v.correct, "{split}: {v:?}");
        assert!(v.message.contains("gimbal lock"), "{}", v.message);
    }
}

#[test]
fn ours_agree_with_glam_s_euler_conventions() {
    // glam's intrinsic XYZ is ours; glam's extrinsic (`…Ex`) rotations are ours with extrinsic.
    let deg = [30.0, -45.0, 60.0];
    let r = deg.map(f64::to_radians);
    let pairs = [
        (EulerOrder::XYZ, EulerRot::XYZ, EulerRot::XYZEx),
        (EulerOrder::YXZ, EulerRot::YXZ, EulerRot::YXZEx),
        (EulerOrder::ZYX, EulerRot::ZYX, EulerRot::ZYXEx),
        (EulerOrder::XZY, EulerRot::XZY, EulerRot::XZYEx),
        (EulerOrder::YZX, EulerRot::YZX, EulerRot::YZXEx),
        (EulerOrder::ZXY, EulerRot::ZXY, EulerRot::ZXYEx),
    ];
    for (ours, intrinsic, extrinsic) in pairs {
        let i = DQuat::from_euler(intrinsic, r[0], r[1], r[2]);
        let e = DQuat::from_euler(extrinsic, r[0], r[1], r[2]);
        assert!(quat::angle_between(mark::euler_rotation(deg, ours, false), i) < 1e-12, "{ours:?} intrinsic");
        assert!(quat::angle_between(mark::euler_rotation(deg, ours, true), e) < 1e-12, "{ours:?} extrinsic");
    }
}

#[test]
fn the_product_is_hamilton_s_from_first_principles() {
    // i·j = k, j·k = i, k·i = j, k·j = −i, from the multiplication table written out.
    let table =
        |a: &str, b: &str| posed(&format!("ex=product&ex_q1={a}&ex_q2={b}")).kind.answer(&posed(&format!("ex=product&ex_q1={a}&ex_q2={b}")).givens);
    let (i, j, k) = ("0,1,0,0", "0,0,1,0", "0,0,0,1");
    assert_eq!(table(i, j), Answer::Quat([0.0, 0.0, 0.0, 1.0]), "ij = k");
    assert_eq!(table(j, k), Answer::Quat([0.0, 1.0, 0.0, 0.0]), "jk = i");
    assert_eq!(table(k, i), Answer::Quat([0.0, 0.0, 1.0, 0.0]), "ki = j");
    assert_eq!(table(k, j), Answer::Quat([0.0, -1.0, 0.0, 0.0]), "kj = −i");
    assert_eq!(table(i, i), Answer::Quat([-1.0, 0.0, 0.0, 0.0]), "i² = −1");
    let p = posed(&format!("ex=product&ex_q1={k}&ex_q2={j}"));
    assert!(mark(&p, "q=0,-1,0,0").correct);
    assert_eq!(mark(&p, "q=0,1,0,0").diagnosis, Some("negated"), "+i is −(k·j): the same rotation, the wrong product");
}

/// The NDC exercise against a computation of our own from first principles, not the camera
/// module's: the eye on the orbit, the camera's axes as the columns of R(q), the view point's
/// coordinates as dot products with them, then the lecture's projection written out by row.
#[test]
fn ndc_answers_are_the_pipeline_by_hand() {
    for seed in 1..=SEEDS {
        let p = posed(&format!("ex=ndc&seed={seed}"));
        let g = p.givens;
        let (q, t, d) = (g.q.unwrap(), g.target.unwrap(), g.dist.unwrap());
        let (right, up, back) = (q * glam::DVec3::X, q * glam::DVec3::Y, q * glam::DVec3::Z);
        let rel = g.probe.unwrap() - (t + back * d);
        let v = glam::DVec3::new(rel.dot(right), rel.dot(up), rel.dot(back));
        let (n, fa) = (g.near.unwrap(), g.far.unwrap());
        let f = 1.0 / (g.fov.unwrap().to_radians() / 2.0).tan();
        let w = -v.z;
        let by_hand = [f / g.aspect.unwrap() * v.x / w, f * v.y / w, ((fa + n) / (n - fa) * v.z + 2.0 * fa * n / (n - fa)) / w];
        let Answer::Ndc(ours) = p.kind.answer(&g) else { panic!("ndc answers a point") };
        for (a, b) in ours.iter().zip(by_hand) {
            assert!((a - b).abs() < 1e-12, "seed {seed}: {ours:?} against {by_hand:?}");
        }
        // The point is inside the frustum, and the clip-space point is not the NDC one.
        assert!(ours.iter().all(|x| x.abs() < 1.0), "seed {seed}: {ours:?}");
    }
    // A depth in [0, 1] is named, and a point off by a little says which coordinate.
    let p = posed("ex=ndc&seed=2");
    let v = mark(&p, "ndc=-0.1732,0,0.8889");
    assert_eq!(v.diagnosis, Some("depth_range"), "{v:?}");
    assert!(mark(&p, "ndc=-0.173,0,0.778").correct);
    let v = mark(&p, "ndc=-0.1732,0.1,0.7778");
    assert!(!v.correct && v.diagnosis.is_none() && v.message.contains("its y differs"), "{v:?}");
    assert!(check(&p, &Answer::Quat([1.0, 0.0, 0.0, 0.0])).unwrap_err().to_string().starts_with("answer: "));
}

/// A target view is reached by the keys' turns (about the camera's own up, then right axis, in
/// 15° steps, as the page's Shift + arrows turn it); a view a step short is wrong and says how far.
#[test]
fn a_reach_target_is_reached_by_the_keys_steps() {
    for seed in 1..=SEEDS {
        let p = posed(&format!("ex=reach&seed={seed}"));
        let target = p.givens.q.unwrap();
        let found = (-12..=12).flat_map(|yaw| (-6..=6).map(move |pitch| (yaw, pitch))).find_map(|(yaw, pitch)| {
            let step = |n: i32| f64::from(n) * 15f64.to_radians();
            let q = quat::compose_local(quat::compose_local(DQuat::IDENTITY, DQuat::from_rotation_y(step(yaw))), DQuat::from_rotation_x(step(pitch)));
            (quat::angle_between(q, target) < 1e-9).then_some(q)
        });
        let q = found.unwrap_or_else(|| panic!("seed {seed}: the keys do not reach {target:?}"));
        assert!(mark(&p, &Answer::quat(q).to_string()).correct);
        let short = quat::compose_local(q, DQuat::from_rotation_y(15f64.to_radians()));
        let v = check(&p, &Answer::quat(short)).unwrap();
        assert!(!v.correct && v.diagnosis.is_none() && v.message.contains("15.0°"), "seed {seed}: {v:?}");
    }
}

#[test]
fn the_inspect_object_holds_the_exercise() {
    let e = posed("ex=axisangle&ex_axis=0,0,1&ex_angle=180").to_json();
    assert_eq!(e.get("kind"), Some(&crate::json::Json::Str("axisangle".into())));
    assert_eq!(e.get("answer").unwrap().to_text(), r#""q=6.123233995736766e-17,0,0,1""#);
    assert_eq!(e.get("tolerance"), Some(&crate::json::Json::Num(0.25)));
    // The page's report (its numbers) holds no answer: the CLI's inspect adds the object.
    let state = State::parse("ex=axisangle").unwrap().state;
    assert!(crate::report::report(&state).get("exercise").is_none());
}

/// Each kind's default tolerance is of its answer's form: a point's distance, or degrees.
#[test]
fn each_kind_s_tolerance_is_of_its_form() {
    for k in KINDS {
        let t = default_tolerance(k.name());
        assert_eq!(k.form() == Form::Ndc, t == mark::DEFAULT_TOLERANCE_NDC, "{}", k.name());
        assert!(t > 0.0 && t <= 3.0);
    }
}

proptest! {
    /// Written-out givens of any value give an exercise that marks its own answer right and
    /// never a NaN or an infinity.
    #[test]
    fn written_givens_mark_their_own_answer(
        w in -1.0..1.0f64, x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64,
        e in proptest::array::uniform3(-720.0..720.0f64), k in 0usize..KINDS.len(), seed in 0u64..u32::MAX as u64
    ) {
        prop_assume!(w.abs() + x.abs() + y.abs() + z.abs() > 1e-3);
        let kind = KINDS[k];
        let q = crate::state::print::quaternion(DQuat::from_xyzw(x, y, z, w));
        let state = format!(
            "ex={}&seed={seed}&ex_euler={}&ex_q={q}&ex_q1={q}&ex_a={q}&ex_axis={},{},{}",
            kind.name(), crate::state::print::list(&e), x, y, z + 2.0
        );
        let p = posed(&state);
        let answer = kind.answer(&p.givens);
        let v = check(&p, &answer).unwrap();
        prop_assert!(v.correct, "{state}: {v:?}");
        prop_assert!(v.error.is_finite());
        for (_, wrong) in kind.mistakes(&p.givens) {
            let v = check(&p, &wrong).unwrap();
            prop_assert!(v.error.is_finite() && !v.message.is_empty());
        }
    }
}

#[test]
fn one_way_from_a_state_and_a_typed_answer_to_a_verdict() {
    let state = |s: &str| State::parse(s).unwrap().state;
    let v = super::mark_answer(&state("ex=quat&seed=2"), &posed("ex=quat&seed=2").answer_text()).unwrap();
    assert!(v.correct);
    assert_eq!(v.message, v.message_without_answer, "a right verdict gives nothing away: it says right");
    let e = |s: &str, a: &str| super::mark_answer(&state(s), a).unwrap_err();
    assert!(matches!(e("", "q=1,0,0,0"), super::Unmarkable::State(m) if m.starts_with("ex: the state has no exercise")));
    assert!(matches!(e("ex=quat", "q=1,0"), super::Unmarkable::Answer(m) if m.starts_with("q: ")));
    assert!(matches!(e("ex=quat", "m=1,0,0,0,1,0,0,0,1"), super::Unmarkable::Answer(m) if m.starts_with("answer: ")));
    assert!(matches!(e("ex=ndc&ex_near=5&ex_far=2", "ndc=0,0,0"), super::Unmarkable::State(_)));
}

#[test]
fn an_answer_s_fields_are_named_in_the_order_typed_and_its_rotation_is_the_marked_one() {
    let p = posed("ex=euler&ex_order=zyx");
    assert_eq!(p.fields(), ["about Z (°)", "about Y (°)", "about X (°)"]);
    assert_eq!(posed("ex=quat").fields(), ["w", "x", "y", "z"]);
    assert_eq!(posed("ex=matrix").fields().len(), 9);
    assert_eq!(posed("ex=ndc").fields(), ["x", "y", "z"]);
    for kind in KINDS {
        for seed in 1..=SEEDS {
            let p = posed(&format!("ex={}&seed={seed}", kind.name()));
            let right = kind.answer(&p.givens);
            assert_eq!(right.numbers().len(), p.fields().len(), "{} seed {seed}", kind.name());
            assert_eq!(Answer::parse(&right.to_string()), Ok(right));
            match p.rotation_of(&right) {
                // The rotation the marking measures from: the right one is 0° from itself.
                Some(q) => {
                    assert!((q.length() - 1.0).abs() < 1e-12, "{} seed {seed}: unit", kind.name());
                    if kind.form() == Form::Quat {
                        assert!(check(&p, &Answer::quat(q)).unwrap().error < 1e-9, "{} seed {seed}", kind.name());
                    }
                }
                None => assert_eq!(kind.form(), Form::Ndc),
            }
        }
    }
}

#[test]
fn every_kind_has_hints_and_none_gives_the_answer() {
    for kind in KINDS {
        for seed in 1..=SEEDS {
            let p = posed(&format!("ex={}&seed={seed}", kind.name()));
            let hints = kind.hints(&p.givens);
            assert!(!hints.is_empty(), "{} has no hint", kind.name());
            let right = kind.answer(&p.givens);
            for h in &hints {
                assert!(!h.contains(&right.to_string()), "{} seed {seed}: {h}", kind.name());
                // No number of the answer, as the CLI prints it (the plain 0, ±1 and ½ aside).
                for v in right.numbers().iter().map(|v| crate::exact::format(*v)).filter(|v| v.len() > 4) {
                    assert!(!h.contains(&v), "{} seed {seed}: the hint {h} holds {v} of the answer", kind.name());
                }
            }
        }
    }
}
