use super::*;
use crate::arcball::Constraint;
use crate::axis::Axis;
use crate::lessons::algebra::model::Pair;
use crate::lessons::matrices::params::Probe;
use crate::quat;
use crate::test_util::arb_unit_quat;
use proptest::prelude::*;

fn parse(s: &str) -> State {
    State::parse(s).unwrap_or_else(|e| panic!("{s}: {e}")).state
}

fn error(s: &str) -> StateError {
    State::parse(s).expect_err(s)
}

#[test]
fn the_default_state_is_the_empty_string() {
    assert_eq!(State::default().to_string(), "");
    assert_eq!(parse(""), State::default());
    assert_eq!(parse("#"), State::default());
}

#[test]
fn canonical_strings_round_trip() {
    for c in [
        "q=0,0,1,0",
        "q=-1,0,0,0",
        "model=euler&euler=30,90,0",
        "model=euler&euler=10,20,30&order=ZYX",
        "model=polar&polar=40,90,5",
        "model=polar&order=XYZ&polar=-120,12.5,3&target=0,1,0",
        "a=1,0,0,0&b=0,0,1,0&t=0.5",
        "a=1,0,0,0&b=0,0,1,0&t=0.25&interp=lerp&way=long",
        "lesson=euler&model=euler&euler=10,20,30",
        "target=1,2,3&dist=7",
        "fov=45&aspect=1.7777777777777777&near=0.5&far=20",
        "sphere=0,1,0,0",
        "trail=1,0,0,0;0,1,0,0;0,0,1,0",
        "arcball=screen&axis=body-y",
        "q=0.5,0.5,0.5,0.5&dist=1e-6",
        "lesson=matrices&probe=0,0,-3",
        "lesson=matrices&far=8&probe=-1000,0.25,1000",
        "lesson=algebra&q1=2,0,0,0&q2=0,-1,0.5,0.00001",
        "lesson=algebra&q2=1,0,0,0",
        "lesson=arcball&q=0.5,0.5,0.5,0.5&p0=0.25,-0.5&p1=1.5,0",
        "arcball=screen&axis=camera-y&p0=0,0&p1=-100,100",
        "lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=360",
        "lesson=euler&model=euler&euler=30,-90,0&replay=0.5",
        "views=world",
        "views=camera,hypersphere",
        "lesson=slerp&a=1,0,0,0&b=0,1,0,0&t=0.5&views=hypersphere&panel=none&scale=2.5&theme=contrast",
        "panel=open",
        "panel=closed&theme=dark",
        "scale=0.5",
    ] {
        assert_eq!(parse(c).to_string(), c, "canonical string changed");
    }
}

#[test]
fn input_is_normalized_and_sign_is_kept() {
    assert_eq!(parse("q=2,0,0,0").to_string(), "");
    assert_eq!(parse("q=-3,0,0,0").to_string(), "q=-1,0,0,0");
    let q = parse("q=1,1,0,0").orientation();
    assert!((quat::length(q) - 1.0).abs() < 1e-15);
    assert_eq!(quat::to_wxyz(q), [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]);
    // Huge and tiny components are fine: the scale comes out before the length is taken.
    assert_eq!(parse("q=1e300,0,0,0").to_string(), "");
    assert_eq!(parse("q=0,1e-320,0,0").to_string(), "q=0,1,0,0");
}

#[test]
fn the_algebra_pair_is_kept_as_typed() {
    let s = parse("lesson=algebra&q1=2,0,0,0&q2=0,3,4,0").params.get::<Pair>();
    assert_eq!(quat::to_wxyz(s.q1), [2.0, 0.0, 0.0, 0.0]);
    assert_eq!(quat::length(s.q2), 5.0);
    // The defaults (1 + i and 1 + j: 90° about X and about Y) are left out of the canonical string.
    assert_eq!(parse("lesson=algebra&q1=1,1,0,0&q2=1,0,1,0").to_string(), "lesson=algebra");
}

#[test]
fn non_canonical_input_is_accepted() {
    assert_eq!(parse("#q=0,0,1,0").to_string(), "q=0,0,1,0");
    assert_eq!(parse("?fov=45&&q=0,0,1,0&").to_string(), "q=0,0,1,0&fov=45");
    assert_eq!(parse("q=1%2C0%2C0%2C0").to_string(), "");
    assert_eq!(parse("euler=0,90,0").to_string(), "model=euler&euler=0,90,0", "model inferred");
    assert_eq!(parse("model=quat&q=1,0,0,0&order=YXZ").to_string(), "");
    assert_eq!(parse("fov=60.000").to_string(), "");
    assert_eq!(parse("views=hypersphere,world").to_string(), "views=world,hypersphere", "views in canonical order");
    assert_eq!(parse("views=camera,world,hypersphere&scale=1&theme=light").to_string(), "", "the defaults are left out");
    assert_eq!(parse("views=both").to_string(), "", "the CLI's old --view both is all three");
    // One rule for every word: any case.
    assert_eq!(parse("model=QUAT&order=xyz&lesson=Euler").to_string(), "lesson=euler&order=XYZ");
    assert_eq!(parse("model=Euler&euler=1,2,3&theme=DARK&views=World,Camera").to_string(), "model=euler&euler=1,2,3&views=world,camera&theme=dark");
    // A pasted URL is decoded as a whole, as the page does: the same state either way.
    assert_eq!(parse("%20%20q=0,1,0,0%20%20").to_string(), "q=0,1,0,0");
    assert_eq!(parse("q%3D0,1,0,0%26fov%3D45").to_string(), "q=0,1,0,0&fov=45");
}

#[test]
fn echoed_input_cannot_hide_or_reverse_text() {
    // A right-to-left override in a bad value, a zero-width space in a key: written as escapes.
    let e = error("q=1,\u{202e}x,0,0");
    assert_eq!(e.to_string(), "q: '\\u{202e}x' is not a finite number");
    let w = State::parse("q\u{200b}=0,1,0,0").unwrap().warnings;
    assert_eq!(w[0].to_string(), "q\\u{200b}: unknown key, ignored");
}

#[test]
fn many_unknown_keys_are_summarised() {
    let parsed = State::parse(&"x&".repeat(30_000)).unwrap();
    assert_eq!(parsed.warnings.len(), super::parse::MAX_UNKNOWN_WARNINGS + 1);
    assert_eq!(parsed.warnings.last().unwrap().to_string(), "…: and 29992 more unknown keys, ignored");
    let text: String = parsed.warnings.iter().map(ToString::to_string).collect::<Vec<_>>().join("; ");
    assert!(text.len() < 400, "{}", text.len());
}

#[test]
fn errors_name_the_key() {
    let cases = [
        ("q=0,0,0,0", "q", "q: a zero quaternion has no orientation"),
        ("q=1,2,3", "q", "q: needs 4 comma-separated numbers, got 3"),
        ("q=1,x,0,0", "q", "q: 'x' is not a finite number"),
        ("q=nan,0,0,0", "q", "q: 'nan' is not a finite number"),
        ("q=inf,0,0,0", "q", "q: 'inf' is not a finite number"),
        ("q=1e999,0,0,0", "q", "q: '1e999' is not a finite number"),
        ("q", "q", "q: has no value (write q=...)"),
        ("q=1,0,0,0&q=1,0,0,0", "q", "q: is given twice"),
        ("fov=180", "fov", "fov: 180 is out of range (must be in [0.01, 179.99] degrees)"),
        ("fov=0", "fov", "fov: 0 is out of range (must be in [0.01, 179.99] degrees)"),
        ("fov=1e-300", "fov", "fov: 1e-300 is out of range (must be in [0.01, 179.99] degrees)"),
        ("fov=179.99999999999997", "fov", "fov: 179.99999999999997 is out of range (must be in [0.01, 179.99] degrees)"),
        ("near=0", "near", "near: 0 is out of range (must be in [0.000001, 1000000])"),
        ("near=1e-320", "near", "near: 1e-320 is out of range (must be in [0.000001, 1000000])"),
        ("far=1e308", "far", "far: 1e308 is out of range (must be in [0.000001, 1000000000])"),
        ("aspect=1e300", "aspect", "aspect: 1e300 is out of range (must be in [0.01, 100])"),
        ("dist=1e308", "dist", "dist: 1e308 is out of range (must be in [0.000001, 1000000])"),
        ("target=1.7e308,0,0", "target", "target: 1.7e308 is out of range (each coordinate must be within ±1000000)"),
        ("near=200", "near", "near: 200 is out of range (far must be greater than near)"),
        ("far=0.05", "far", "far: 0.05 is out of range (far must be greater than near)"),
        ("aspect=-1", "aspect", "aspect: -1 is out of range (must be in [0.01, 100])"),
        ("dist=0", "dist", "dist: 0 is out of range (must be in [0.000001, 1000000])"),
        ("polar=0,91,5", "polar", "polar: 91 is out of range (elevation must be in [-90, 90] degrees)"),
        ("polar=0,0,0", "polar", "polar: 0 is out of range (radius must be in [0.000001, 1000000])"),
        ("a=1,0,0,0&b=1,0,0,0", "t", "t: needs a, b and t (they come together) as well"),
        ("t=0.5", "a", "a: needs a, b and t (they come together) as well"),
        ("a=1,0,0,0&b=1,0,0,0&t=2", "t", "t: 2 is out of range (must be in [0, 1])"),
        ("model=cube", "model", "model: 'cube' is not one of quat, euler, polar"),
        ("order=XYX", "order", "order: 'XYX' is not one of XYZ, XZY, YXZ, YZX, ZXY, ZYX"),
        ("model=euler&a=1,0,0,0&b=1,0,0,0&t=0", "model", "model: a, b and t drive the orientation: they need model=quat"),
        ("euler=0,0,0&polar=0,0,5", "model", "model: euler= and polar= are both given: say model=euler or model=polar"),
        ("trail=1,0,0,0;0,0,0,0", "trail", "trail: a zero quaternion has no orientation"),
        ("arcball=trackball", "arcball", "arcball: 'trackball' is not one of shoemake, screen"),
        ("axis=w", "axis", "axis: 'w' is not one of free, camera-x, camera-y, camera-z, body-x, body-y, body-z"),
        ("a=1,0,0,0&b=1,0,0,0&t=0&way=longer", "way", "way: 'longer' is not one of short, long"),
        ("lesson=matrices&probe=1,2", "probe", "probe: needs 3 comma-separated numbers, got 2"),
        ("lesson=matrices&probe=1,nan,0", "probe", "probe: 'nan' is not a finite number"),
        ("lesson=matrices&probe=0,0,-1000.5", "probe", "probe: -1000.5 is out of range (each coordinate must be within ±1000)"),
        ("probe=1e9,0,0", "probe", "probe: 1000000000 is out of range (each coordinate must be within ±1000)"),
        ("lesson=algebra&q1=0,0,0,0", "q1", "q1: a zero quaternion has no orientation"),
        ("lesson=algebra&q2=1,2,3", "q2", "q2: needs 4 comma-separated numbers, got 3"),
        ("lesson=algebra&q2=1,2,3,1001", "q2", "q2: 1001 is out of range (each component must be in [-1000, 1000])"),
        ("lesson=algebra&q1=1e-7,0,0,0", "q1", "q1: 1e-7 is out of range (its length must be at least 1e-6, to normalize it)"),
        ("lesson=algebra&q1=inf,0,0,0", "q1", "q1: 'inf' is not a finite number"),
        ("p0=0,0", "p1", "p1: needs p0 and p1 (they come together) as well"),
        ("p1=0,0", "p0", "p0: needs p0 and p1 (they come together) as well"),
        ("p0=0&p1=0,0", "p0", "p0: needs 2 comma-separated numbers, got 1"),
        ("p0=0,0&p1=0,101", "p1", "p1: 101 is out of range (ball coordinates must be in [-100, 100])"),
        ("p0=nan,0&p1=0,0", "p0", "p0: 'nan' is not a finite number"),
        ("model=euler&p0=0,0&p1=0,0", "p0", "p0: p0 and p1 drag the quaternion model's q: they need model=quat without a, b, t"),
        ("a=1,0,0,0&b=1,0,0,0&t=0&p0=0,0&p1=0,0", "p0", "p0: p0 and p1 drag the quaternion model's q: they need model=quat without a, b, t"),
        ("lesson=doublecover&turn=721", "turn", "turn: 721 is out of range (must be in [0, 720] degrees)"),
        ("lesson=doublecover&turn=-1", "turn", "turn: -1 is out of range (must be in [0, 720] degrees)"),
        ("lesson=euler&model=euler&replay=1.5", "replay", "replay: 1.5 is out of range (must be in [0, 1])"),
        ("views=", "views", "views: needs at least one of world, camera, hypersphere, comma-separated"),
        ("views=world,,camera", "views", "views: needs at least one of world, camera, hypersphere, comma-separated"),
        ("views=ndc", "views", "views: 'ndc' is not one of world, camera, hypersphere"),
        ("views=camera,camera", "views", "views: 'camera' is listed twice"),
        ("panel=hidden", "panel", "panel: 'hidden' is not one of open, closed, none"),
        ("scale=0.25", "scale", "scale: 0.25 is out of range (must be in [0.5, 4])"),
        ("scale=5", "scale", "scale: 5 is out of range (must be in [0.5, 4])"),
        ("scale=big", "scale", "scale: 'big' is not a finite number"),
        ("theme=blue", "theme", "theme: 'blue' is not one of light, dark, contrast"),
        (
            "conv=numpy",
            "conv",
            "conv: 'numpy' is not one of all, scipy, eigen, glam, threejs, transforms3d, mathutils, matlab_point, matlab_frame, unity, unreal, godot, ros, gltf, jpl, opengl, opengl_view, opencv, colmap, nerf, blender_camera, pytorch3d, unity_camera, unreal_camera, ros_optical",
        ),
    ];
    for (input, key, message) in cases {
        let e = error(input);
        assert_eq!(e.key, key, "{input}");
        assert_eq!(e.to_string(), message, "{input}");
    }
    // `lesson=` lists the registry's names.
    let names: Vec<&str> = crate::lessons::LESSONS.iter().map(|l| l.info().name).collect();
    assert_eq!(error("lesson=foo").to_string(), format!("lesson: 'foo' is not one of {}", names.join(", ")));
}

#[test]
fn limits_keep_hostile_input_harmless() {
    let long = "q=1,0,0,0&".repeat(10_000);
    assert_eq!(error(&long).key, "state");
    let trail = vec!["1,0,0,0"; keys::MAX_TRAIL + 1].join(";");
    assert_eq!(error(&format!("trail={trail}")).key, "trail");
    // An echoed value is cut short in the message.
    let e = error(&format!("lesson={}", "x".repeat(500)));
    assert!(e.to_string().len() < 200, "{e}");
}

#[test]
fn unknown_and_ignored_keys_are_warnings() {
    let p = State::parse("foo=1&q=0,1,0,0&bar").unwrap();
    assert_eq!(p.state.to_string(), "q=0,1,0,0");
    assert_eq!(p.warnings.len(), 2);
    assert_eq!(p.warnings[0].to_string(), "foo: unknown key, ignored");
    assert_eq!(p.warnings[1].key, "bar");
    let p = State::parse("model=euler&q=0,1,0,0").unwrap();
    assert_eq!(p.warnings[0].to_string(), "q: ignored: model=euler takes its orientation from euler=");
    let p = State::parse("a=1,0,0,0&b=0,1,0,0&t=0&q=0,1,0,0").unwrap();
    assert_eq!(p.warnings[0].key, "q");
    assert_eq!(p.state.to_string(), "a=1,0,0,0&b=0,1,0,0&t=0");
    let p = State::parse("interp=lerp").unwrap();
    assert_eq!(p.warnings[0].key, "interp");
    // The probe belongs to the matrices lesson: elsewhere it is ignored, and not kept.
    let p = State::parse("lesson=polar&probe=1,2,3").unwrap();
    assert_eq!(p.warnings[0].to_string(), "probe: ignored: only lesson=matrices has a probe");
    assert_eq!(p.state.params, Params::default(), "nothing is kept");
    assert_eq!(p.state.to_string(), "lesson=polar");
    let p = State::parse("lesson=matrices&probe=1,2,3").unwrap();
    assert!(p.warnings.is_empty());
    assert_eq!(p.state.params.get::<Probe>(), Probe(DVec3::new(1.0, 2.0, 3.0)));
    assert_eq!(State::parse("lesson=matrices&probe=1.2,1,0.6").unwrap().state.to_string(), "lesson=matrices", "the default is left out");
    let p = State::parse("lesson=slerp&q1=1,0,0,0").unwrap();
    assert_eq!(p.warnings[0].to_string(), "q1: ignored: it needs lesson=algebra");
    assert_eq!(p.state.params.get::<Pair>(), Pair::default());
    // The motions belong to their lesson and model.
    for s in ["turn=90", "lesson=doublecover&model=euler&turn=90", "lesson=doublecover&a=1,0,0,0&b=0,1,0,0&t=0&turn=90"] {
        let p = State::parse(s).unwrap();
        assert_eq!(p.warnings[0].to_string(), "turn: ignored: it needs lesson=doublecover and model=quat without a, b, t", "{s}");
        assert_eq!(p.state.params, Params::default());
    }
    let p = State::parse("lesson=euler&replay=0.5").unwrap();
    assert_eq!(p.warnings[0].to_string(), "replay: ignored: it needs lesson=euler and model=euler");
}

#[test]
fn the_models_give_their_orientations() {
    let half = 0.5f64.sqrt();
    // Euler YXZ with pitch 90 looks straight down... at yaw 0 and roll 0 it is Rx(90°).
    let q = parse("model=euler&euler=0,90,0").orientation();
    assert!(quat::angle_between(q, quat::from_wxyz([half, half, 0.0, 0.0])) < 1e-12);
    // Polar at azimuth 90 puts the eye on +X.
    let s = parse("model=polar&polar=90,0,2");
    assert!((s.pose().eye - glam::DVec3::new(2.0, 0.0, 0.0)).length() < 1e-12);
    // Interpolation drives the camera.
    let s = parse("a=1,0,0,0&b=0,0,1,0&t=0.5");
    assert!(quat::angle_between(s.orientation(), quat::from_wxyz([half, 0.0, half, 0.0])) < 1e-12);
}

#[test]
fn settings_parse() {
    let s = parse("arcball=screen&axis=body-y");
    assert_eq!(s.arcball.mapping, crate::arcball::Mapping::Screen);
    assert_eq!(s.arcball.constraint, Constraint::Body(Axis::Y));
    assert_eq!(parse("axis=camera-z").arcball.constraint, Constraint::Camera(Axis::Z));
    for (c, name) in Constraint::WORDS {
        assert_eq!(Constraint::parse(name), Some(*c));
        assert_eq!(c.name(), *name);
    }
    for l in crate::lessons::LESSONS {
        assert_eq!(parse(&format!("lesson={}", l.info().name)).lesson, Some(*l));
    }
}

#[test]
fn the_word_lists_agree_with_the_types() {
    // Each enum's one table holds every value once (its `ALL`), so no value goes without a word.
    assert_eq!(EulerOrder::WORDS.iter().map(|(o, _)| *o).collect::<Vec<_>>(), EulerOrder::ALL);
    assert_eq!(Method::WORDS.iter().map(|(m, _)| *m).collect::<Vec<_>>(), Method::ALL);
    assert_eq!(Way::WORDS.iter().map(|(w, _)| *w).collect::<Vec<_>>(), Way::ALL);
    assert_eq!(crate::theme::Theme::WORDS.iter().map(|(t, _)| *t).collect::<Vec<_>>(), crate::theme::Theme::ALL);
    assert_eq!(crate::arcball::Mapping::NAMES, ["shoemake", "screen"]);
    assert_eq!(crate::presentation::PanelMode::NAMES, ["open", "closed", "none"]);
    assert_eq!(Constraint::NAMES.len(), 7, "free, and three axes in each of two frames");
    assert_eq!(
        keys::MODELS,
        [Rotation::Quat(DQuat::IDENTITY), Rotation::Euler { deg: [0.0; 3] }, Rotation::Polar { azimuth: 0.0, elevation: 0.0, radius: 1.0 }]
            .map(|r| r.model())
    );
}

fn arb_rotation() -> impl Strategy<Value = Rotation> {
    prop_oneof![
        arb_unit_quat().prop_map(Rotation::Quat),
        [-720.0..720.0f64, -720.0..720.0f64, -720.0..720.0f64].prop_map(|deg| Rotation::Euler { deg }),
        (-360.0..360.0f64, -90.0..=90.0f64, 0.01..100.0f64).prop_map(|(azimuth, elevation, radius)| Rotation::Polar { azimuth, elevation, radius }),
    ]
}

/// Any presentation: every non-empty set of views, each panel mode or none, a scale in range
/// (the ends included), each theme, the conventions view closed or on any of its words.
pub(crate) fn arb_presentation() -> impl Strategy<Value = crate::presentation::Presentation> {
    use crate::presentation::{Conv, PanelMode, Presentation, Views};
    let scale = prop_oneof![Just(0.5), Just(4.0), Just(1.0), 0.5..=4.0f64];
    let conv = proptest::option::of(0..Conv::NAMES.len());
    (1..8u8, proptest::option::of(0..3usize), scale, 0..3usize, conv).prop_map(|(bits, panel, scale, theme, conv)| Presentation {
        views: Views::from_bits(bits),
        panel: panel.map(|i| [PanelMode::Open, PanelMode::Closed, PanelMode::None][i]),
        scale,
        theme: crate::theme::Theme::ALL[theme],
        conv: conv.and_then(|i| Conv::parse(Conv::NAMES[i])),
    })
}

/// The keys of every lesson, in the registry's order.
fn lesson_keys() -> impl Iterator<Item = &'static Key> {
    crate::lessons::LESSONS.iter().flat_map(|l| l.keys().keys)
}

/// For every lesson's key, whether it is given and a fraction of each of its numbers' ranges
/// (drawn to reach the ends and the middle, where a symmetric range's small numbers are): the
/// lessons' parameters, drawn from their keys' records, so a new lesson's are drawn too.
fn arb_lesson_keys() -> impl Strategy<Value = (Vec<bool>, Vec<f64>)> {
    let numbers: usize = lesson_keys().map(|k| k.numbers().map_or(0, <[_]>::len)).sum();
    let fraction = prop_oneof![4 => 0.0..=1.0f64, 1 => 0.4999..=0.5001f64, 1 => Just(0.0), 1 => Just(1.0)];
    (proptest::collection::vec(any::<bool>(), lesson_keys().count()), proptest::collection::vec(fraction, numbers))
}

/// `state` with its lesson's keys given as `given` and `fractions` say, read as the parser reads
/// them (a key its lesson ignores in this state, a motion outside its model, is ignored here too,
/// and a value a key refuses, a q1 too short to normalize, is left out).
fn with_lesson_keys(mut state: State, given: &[bool], fractions: &[f64]) -> State {
    let mut fractions = fractions.iter();
    let mut values = Vec::new();
    for (k, on) in lesson_keys().zip(given) {
        let numbers = k.numbers().unwrap_or_default();
        let xs: Vec<f64> = numbers
            .iter()
            .map(|n| {
                let t = fractions.next().copied().unwrap_or(0.5);
                let r = n.range.unwrap_or(crate::state::limits::closed(-1000.0, 1000.0, ""));
                (r.min + t * (r.max - r.min)).clamp(r.min, r.max)
            })
            .collect();
        if *on && !xs.is_empty() {
            values.push((k.name, super::print::list(&xs)));
        }
    }
    let pairs = super::parse::Pairs::of(values);
    let mut warnings = Vec::new();
    let own = state.lesson.map_or(&[][..], |l| l.keys().keys);
    for key in own {
        let mut reader = super::parse::Reader::for_key(&pairs, &mut state, &mut warnings, crate::lessons::LESSONS, key);
        let _ = (key.read)(&mut reader, pairs.get(key.name));
    }
    state
}

pub(crate) fn arb_state() -> impl Strategy<Value = State> {
    let interp = proptest::option::of((arb_unit_quat(), arb_unit_quat(), 0.0..=1.0f64, 0..3usize, any::<bool>()).prop_map(|(a, b, t, m, long)| {
        Interp { a, b, t, method: [Method::Slerp, Method::Nlerp, Method::Lerp][m], way: if long { Way::Long } else { Way::Short } }
    }));
    (
        arb_rotation(),
        0..6usize,
        [-50.0..50.0f64, -50.0..50.0f64, -50.0..50.0f64],
        0.01..100.0f64,
        interp,
        (0.1..179.9f64, 0.1..10.0f64, 0.001..10.0f64, 0.001..1000.0f64),
        (
            arb_unit_quat(),
            proptest::collection::vec(arb_unit_quat(), 0..5),
            0..Constraint::WORDS.len(),
            any::<bool>(),
            proptest::option::of(0..crate::lessons::LESSONS.len()),
        ),
        // An arcball drag, and the lessons' own keys.
        (proptest::option::of(proptest::array::uniform4(-100.0..=100.0f64)), arb_lesson_keys()),
        arb_presentation(),
    )
        .prop_map(
            |(
                rotation,
                order,
                target,
                dist,
                interp,
                (fov, aspect, near, extra),
                (sphere, trail, c, screen, lesson),
                (drag, (given, fractions)),
                presentation,
            )| {
                let rotation = if interp.is_some() { Rotation::Quat(DQuat::IDENTITY) } else { rotation };
                let polar = matches!(rotation, Rotation::Polar { .. });
                let state = State {
                    lesson: lesson.map(|i| crate::lessons::LESSONS[i]),
                    rotation,
                    order: EulerOrder::ALL[order],
                    target: DVec3::from_array(target),
                    dist: if polar { 5.0 } else { dist },
                    interp,
                    lens: Lens { fov, aspect, near, far: near + extra },
                    sphere,
                    trail,
                    arcball: ArcballSettings {
                        mapping: if screen { crate::arcball::Mapping::Screen } else { Default::default() },
                        constraint: Constraint::WORDS[c].0,
                    },
                    // A drag turns the quaternion model's q only.
                    ball_drag: drag
                        .filter(|_| matches!(rotation, Rotation::Quat(_)) && interp.is_none())
                        .map(|[a, b, c, d]| crate::lessons::arcball::model::BallDrag { p0: glam::DVec2::new(a, b), p1: glam::DVec2::new(c, d) }),
                    params: Params::default(),
                    presentation,
                };
                with_lesson_keys(state, &given, &fractions)
            },
        )
}

proptest! {
    #[test]
    fn print_then_parse_is_the_identity(s in arb_state()) {
        let text = s.to_string();
        let back = State::parse(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
        prop_assert!(back.warnings.is_empty(), "{:?}", back.warnings);
        prop_assert_eq!(&back.state, &s);
        prop_assert_eq!(back.state.to_string(), text);
    }

    #[test]
    fn parse_never_panics(s in "\\PC{0,80}") {
        let _ = State::parse(&s);
    }

    #[test]
    fn parse_never_panics_on_near_misses(
        parts in proptest::collection::vec(
            (proptest::sample::select(crate::lessons::keys().iter().map(|k| k.name).collect::<Vec<_>>()), "[-0-9.,;eE%a-z]{0,24}"), 0..6)
    ) {
        let s = parts.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join("&");
        if let Ok(p) = State::parse(&s) {
            // Whatever parses is a valid state: finite pose, unit orientation.
            let pose = p.state.pose();
            prop_assert!(pose.eye.is_finite());
            prop_assert!((quat::length(pose.orientation) - 1.0).abs() < 1e-9);
            prop_assert!(p.state.lens.projection().is_finite());
        }
    }

    #[test]
    fn converting_between_models_keeps_the_orientation(s in arb_state()) {
        let q = s.orientation();
        let eye = s.pose().eye;
        for model in ["quat", "euler"] {
            let (next, _) = s.with_model(model);
            prop_assert!(quat::angle_between(next.orientation(), q) < 1e-9, "{} -> {}", s, model);
            prop_assert!((next.pose().eye - eye).length() < 1e-9 * (1.0 + eye.length()));
            prop_assert_eq!(State::parse(&next.to_string()).unwrap().state, next.clone());
        }
        // Polar keeps the eye and the view direction; only the roll is dropped (and reported).
        let (polar, roll) = s.with_model("polar");
        prop_assert!((polar.pose().eye - eye).length() < 1e-9 * (1.0 + eye.length()));
        let twist = quat::from_axis_angle(glam::DVec3::Z, roll).unwrap();
        prop_assert!(quat::angle_between(quat::compose_local(polar.orientation(), twist), q) < 1e-9);
        // And back from polar to quat is exact in orientation.
        let (back, _) = polar.with_model("quat");
        prop_assert!(quat::angle_between(back.orientation(), polar.orientation()) < 1e-12);
    }
}

/// A family of keys that belongs to no lesson, as an exercise's will: its record, and its value
/// in the state beside a lesson's parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Score(f64);

const SCORE: Keys = Keys {
    keys: &[Key {
        name: "score",
        after: Some("theme"),
        doc: "a test family's number",
        default: "`0`",
        form: Form::Numbers { numbers: &[Number::within(limits::UNIT)], now: |s| Some(vec![s.params.get::<Score>().0]) },
        read: |r, v| {
            if let Some(v) = v {
                let x = r.single(v)?;
                r.state.params.set(Score(x));
            }
            Ok(())
        },
        print: |s| Some(s.params.get::<Score>().0).filter(|x| *x != 0.0).map(crate::exact::format),
        ..Key::BLANK
    }],
};

impl Family for Score {
    const KEYS: &'static Keys = &SCORE;
}

#[test]
fn a_family_of_keys_of_no_lesson_is_read_held_and_printed_beside_a_lesson_s() {
    let with = |s: &str| parse::parse(s, crate::lessons::LESSONS, &[&SCORE]);
    let text = "lesson=matrices&far=8&probe=1,2,3&theme=dark&score=0.25";
    let p = with("score=0.25&theme=dark&probe=1,2,3&far=8&lesson=matrices").unwrap();
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    assert_eq!(p.state.params.get::<Score>(), Score(0.25));
    assert_eq!(p.state.params.get::<Probe>(), Probe(DVec3::new(1.0, 2.0, 3.0)), "and the lesson's, in the same field");
    assert_eq!(p.state.to_string(), text, "each key in its place");
    assert_eq!(with(text).unwrap().state, p.state);
    assert_eq!(with("score=2").unwrap_err().to_string(), "score: 2 is out of range (must be in [0, 1])");
    assert_eq!(with("score=0").unwrap().state, State::default(), "its default is its absence");
    // The registry's parser does not know it: an unknown key.
    assert_eq!(State::parse("score=0.25").unwrap().warnings[0].to_string(), "score: unknown key, ignored");
}

proptest! {
    #[test]
    fn with_orientation_turns_the_camera_in_its_own_model(s in arb_state(), q in arb_unit_quat()) {
        let next = s.with_orientation(q);
        let got = next.orientation();
        prop_assert!(got.is_finite() && (quat::length(got) - 1.0).abs() < 1e-12, "unit: {got:?}");
        prop_assert!(next.pose().eye.is_finite());
        prop_assert_eq!(next.rotation.model(), if s.interp.is_some() { "quat" } else { s.rotation.model() }, "its own model");
        prop_assert!(next.interp.is_none() && next.ball_drag.is_none() && !next.moving());
        prop_assert!((next.distance() - s.distance()).abs() <= 1e-12 * s.distance(), "the same distance");
        match next.rotation {
            // Polar holds no roll: the eye goes where q puts it, and q's direction of view.
            Rotation::Polar { .. } => {
                let eye = Pose::orbit(s.target, q, s.distance()).eye;
                prop_assert!((next.pose().eye - eye).length() < 1e-9 * (1.0 + eye.length()), "{} -> {}", s, next);
                // A polar orientation round trips.
                prop_assert!(quat::angle_between(next.with_orientation(got).orientation(), got) < 1e-9);
            }
            _ => prop_assert!(quat::angle_between(got, q) < 1e-9, "{} turned to {:?} is {:?}", s, q, got),
        }
        // The orientation it has changes nothing, and the result is a state of the format.
        prop_assert_eq!(&s.with_orientation(s.orientation()), &s);
        prop_assert_eq!(State::parse(&next.to_string()).unwrap().state, next);
    }
}
