//! The inspection report of a state: every number the demo shows, as one JSON object.
//!
//! `hypercam inspect STATE` prints it and the page's `window.hypercam.state()` returns it, so
//! the numbers a test reads are the numbers the UI shows and the renderer used: the report
//! is computed from the same [`State`] methods the view builders call.

use crate::camera::{GL_TO_ZERO_ONE, Lens, rows3, rows4};
use crate::euler::EulerOrder;
use crate::hypersphere::{self, Stereo};
use crate::interp::{Circle, Method, Way};
use crate::json::Json;
use crate::lessons::arcball::report::ArcballReport;
use crate::lessons::slerp::report::Plot;
use crate::polar::Polar;
use crate::presentation::Presentation;
use crate::quat::{self, AxisAngle};
use crate::state::State;

pub use crate::state::shown::{euler_angles, polar_values};

/// The shared part of the report: every number the demo shows whatever the lesson. The
/// lessons' objects are typed in their own `lessons/NAME/report.rs` (each lesson's panel calls
/// the same function its [`crate::state::Lesson::report`] hook writes from), so this struct
/// does not know the lessons.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The canonical state string.
    pub state: String,
    /// The lesson's name (`lesson=`).
    pub lesson: Option<&'static str>,
    /// The rotation model's name (`model=`).
    pub model: &'static str,
    /// `[w, x, y, z]`.
    pub q: [f64; 4],
    pub norm: f64,
    pub axis_angle: AxisAngle,
    pub euler: EulerReport,
    pub polar: PolarReport,
    /// The lecture's rotation matrix, rows.
    pub rotation: [[f64; 3]; 3],
    pub view: [[f64; 4]; 4],
    pub projection: [[f64; 4]; 4],
    pub projection_zero_one: [[f64; 4]; 4],
    pub eye: [f64; 3],
    pub target: [f64; 3],
    pub distance: f64,
    pub lens: Lens,
    /// The stereographic point of q; `None` at infinity (q = −1).
    pub stereo: Option<[f64; 3]>,
    pub stereo_antipode: Option<[f64; 3]>,
    pub presentation: Presentation,
    pub interp: Option<InterpReport>,
    /// A drag held in the state (any quaternion state may hold one; its picture is the arcball
    /// lesson's).
    pub arcball: Option<ArcballReport>,
}

/// The `euler` object: the angles shown in the state's order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerReport {
    pub order: EulerOrder,
    pub deg: [f64; 3],
    pub gimbal_lock: bool,
    /// Degrees of freedom: 2 at gimbal lock.
    pub dof: usize,
    /// The axis the angles lost at gimbal lock.
    pub lost_axis: Option<[f64; 3]>,
}

/// The `polar` object: the polar camera's values, and the roll and twist it cannot hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolarReport {
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
    pub radius: f64,
    pub roll_deg: f64,
    pub twist_deg: f64,
}

/// The `interp` object: the keys, the three interpolants at t, the angles and the plot.
#[derive(Clone, Debug, PartialEq)]
pub struct InterpReport {
    pub a: [f64; 4],
    pub b: [f64; 4],
    pub t: f64,
    pub method: Method,
    pub way: Way,
    pub slerp: [f64; 4],
    pub nlerp: [f64; 4],
    pub lerp: [f64; 4],
    pub lerp_norm: f64,
    /// What slerp turns from a to b' the way asked (more than 180° the long way).
    pub angle_deg: f64,
    /// The smallest rotation between the two orientations.
    pub short_angle_deg: f64,
    pub circle: Circle,
    pub plot: Plot,
}

fn stereo(s: Stereo) -> Option<[f64; 3]> {
    match s {
        Stereo::Finite(v) => Some(v.to_array()),
        Stereo::Infinity => None,
    }
}

/// A vector, or `null`.
fn opt_nums(xs: Option<&[f64]>) -> Json {
    xs.map_or(Json::Null, Json::nums)
}

/// How the state is shown; `panel` is null when it depends on the page's size.
fn presentation(p: &Presentation) -> Json {
    Json::obj([
        ("views", Json::Arr(p.views.names().into_iter().map(|n| Json::Str(n.to_owned())).collect())),
        ("panel", p.panel.map_or(Json::Null, |m| Json::Str(m.name().to_owned()))),
        ("scale", Json::Num(p.scale)),
        ("theme", Json::Str(p.theme.name().to_owned())),
    ])
}

impl Report {
    /// The shared report of `state`.
    #[must_use]
    pub fn new(state: &State) -> Report {
        let pose = state.pose();
        let q = pose.orientation;
        let (euler, deg, gimbal_lock) = euler_angles(state);
        let (polar, roll) = polar_values(state);
        let projection = state.lens.projection();
        let s = hypersphere::stereographic(q);
        Report {
            state: state.to_string(),
            lesson: state.lesson.map(|l| l.info().name),
            model: state.rotation.model(),
            q: quat::to_wxyz(q),
            norm: quat::length(q),
            axis_angle: AxisAngle::of(q),
            euler: EulerReport {
                order: euler.order,
                deg,
                gimbal_lock,
                dof: euler.dof(),
                lost_axis: crate::motion::lost_axis(&euler).map(|a| a.to_array()),
            },
            polar: PolarReport {
                azimuth_deg: polar.azimuth.to_degrees(),
                elevation_deg: polar.elevation.to_degrees(),
                radius: polar.radius,
                roll_deg: roll.to_degrees(),
                twist_deg: Polar::twist(q).to_degrees(),
            },
            rotation: rows3(quat::to_matrix(q)),
            view: rows4(pose.view()),
            projection: rows4(projection),
            projection_zero_one: rows4(GL_TO_ZERO_ONE * projection),
            eye: pose.eye.to_array(),
            target: state.target.to_array(),
            distance: state.distance(),
            lens: state.lens,
            stereo: stereo(s),
            stereo_antipode: stereo(hypersphere::antipode(s)),
            presentation: state.presentation,
            interp: state.interp.as_ref().map(InterpReport::new),
            arcball: state.ball_drag.as_ref().map(|d| crate::lessons::arcball::report::arcball(state, d)),
        }
    }

    /// The shared fields as JSON (without the lesson's objects, which [`report`] appends).
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj(self.fields())
    }

    /// The shared fields, in the report's order.
    fn fields(&self) -> Vec<(&'static str, Json)> {
        let e = &self.euler;
        let p = &self.polar;
        let stereo = |s: &Option<[f64; 3]>| opt_nums(s.as_ref().map(|v| &v[..]));
        let mut fields = vec![
            ("state", Json::Str(self.state.clone())),
            ("lesson", self.lesson.map_or(Json::Null, |l| Json::Str(l.to_owned()))),
            ("model", Json::Str(self.model.to_owned())),
            ("q", Json::nums(&self.q)),
            ("norm", Json::Num(self.norm)),
            ("axis_angle", self.axis_angle.to_json()),
            (
                "euler",
                Json::obj([
                    ("order", Json::Str(e.order.name().to_owned())),
                    ("axes", Json::Arr(e.order.axes().iter().map(|a| Json::Str(a.letter().to_string())).collect())),
                    ("deg", Json::nums(&e.deg)),
                    ("gimbal_lock", Json::Bool(e.gimbal_lock)),
                    ("dof", Json::Num(e.dof as f64)),
                    ("lost_axis", opt_nums(e.lost_axis.as_ref().map(|a| &a[..]))),
                ]),
            ),
            (
                "polar",
                Json::obj([
                    ("azimuth_deg", Json::Num(p.azimuth_deg)),
                    ("elevation_deg", Json::Num(p.elevation_deg)),
                    ("radius", Json::Num(p.radius)),
                    ("roll_deg", Json::Num(p.roll_deg)),
                    ("twist_deg", Json::Num(p.twist_deg)),
                ]),
            ),
            ("rotation", Json::rows(&self.rotation)),
            ("view", Json::rows(&self.view)),
            ("projection", Json::rows(&self.projection)),
            ("projection_zero_one", Json::rows(&self.projection_zero_one)),
            ("eye", Json::nums(&self.eye)),
            ("target", Json::nums(&self.target)),
            ("distance", Json::Num(self.distance)),
            (
                "lens",
                Json::obj([
                    ("fov_deg", Json::Num(self.lens.fov)),
                    ("aspect", Json::Num(self.lens.aspect)),
                    ("near", Json::Num(self.lens.near)),
                    ("far", Json::Num(self.lens.far)),
                ]),
            ),
            ("stereo", stereo(&self.stereo)),
            ("stereo_antipode", stereo(&self.stereo_antipode)),
            ("presentation", presentation(&self.presentation)),
        ];
        if let Some(i) = &self.interp {
            fields.push(("interp", i.to_json()));
        }
        if let Some(a) = &self.arcball {
            fields.push(("arcball", a.to_json()));
        }
        fields
    }
}

impl InterpReport {
    /// The interpolation's numbers.
    #[must_use]
    pub fn new(i: &crate::state::Interp) -> InterpReport {
        let lerp = i.value(Method::Lerp);
        InterpReport {
            a: quat::to_wxyz(i.a),
            b: quat::to_wxyz(i.b),
            t: i.t,
            method: i.method,
            way: i.way,
            slerp: quat::to_wxyz(i.value(Method::Slerp)),
            nlerp: quat::to_wxyz(i.value(Method::Nlerp)),
            lerp: quat::to_wxyz(lerp),
            lerp_norm: quat::length(lerp),
            angle_deg: 2.0 * crate::interp::arc(i.a, i.b, i.way).to_degrees(),
            short_angle_deg: quat::angle_between(i.a, i.b).to_degrees(),
            circle: crate::interp::circle(i.a, i.b, i.way),
            plot: crate::lessons::slerp::report::plot(i),
        }
    }

    /// The `interp` object.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("a", Json::nums(&self.a)),
            ("b", Json::nums(&self.b)),
            ("t", Json::Num(self.t)),
            ("method", Json::Str(self.method.name().to_owned())),
            ("way", Json::Str(self.way.name().to_owned())),
            ("slerp", Json::nums(&self.slerp)),
            ("nlerp", Json::nums(&self.nlerp)),
            ("lerp", Json::nums(&self.lerp)),
            ("lerp_norm", Json::Num(self.lerp_norm)),
            ("angle_deg", Json::Num(self.angle_deg)),
            ("short_angle_deg", Json::Num(self.short_angle_deg)),
            ("circle", Json::Str(self.circle.describe().to_owned())),
            ("plot", self.plot.to_json()),
        ])
    }
}

/// The report as a JSON value (see the README for the fields): the shared [`Report`], then the
/// state's lesson's objects.
#[must_use]
pub fn report(state: &State) -> Json {
    let mut fields = Report::new(state).fields();
    if let Some(lesson) = state.lesson {
        lesson.report(state, &mut fields);
    }
    Json::obj(fields)
}

#[cfg(test)]
mod tests {
    use super::*;

    // The typed structs write exactly the text the writer before them wrote (`old`), for every
    // lesson's key states, the default state and any state.
    #[test]
    fn the_typed_report_writes_the_old_text() {
        let states = std::iter::once("").chain(crate::lessons::key_states().map(|(_, _, s)| s));
        for s in states {
            let state = State::parse(s).unwrap().state;
            assert_eq!(report(&state).to_text(), old::report::report(&state).to_text(), "{s}");
        }
    }

    proptest::proptest! {
        #[test]
        fn the_typed_report_writes_the_old_text_for_any_state(state in crate::state::tests::arb_state()) {
            proptest::prop_assert_eq!(report(&state).to_text(), old::report::report(&state).to_text());
        }
    }

    fn inspect(s: &str) -> Json {
        report(&State::parse(s).unwrap().state)
    }

    fn num(j: &Json) -> f64 {
        match j {
            Json::Num(x) => *x,
            other => panic!("not a number: {other:?}"),
        }
    }

    #[test]
    fn has_every_field() {
        let j = inspect("a=1,0,0,0&b=0,0,1,0&t=0.5");
        for key in ["state", "q", "norm", "axis_angle", "euler", "rotation", "view", "projection", "eye", "stereo", "stereo_antipode", "interp"] {
            assert!(j.get(key).is_some(), "missing {key}");
        }
        let interp = j.get("interp").unwrap();
        for key in ["slerp", "nlerp", "lerp", "lerp_norm"] {
            assert!(interp.get(key).is_some(), "missing interp.{key}");
        }
        // The naive lerp between 1 and j (90° apart on S³) at t = 0.5 has norm cos 45°.
        assert!((num(interp.get("lerp_norm").unwrap()) - 0.5f64.sqrt()).abs() < 1e-15);
        assert!(inspect("").get("interp").is_none());
    }

    #[test]
    fn identity_numbers() {
        let j = inspect("");
        assert_eq!(j.get("q"), Some(&Json::nums(&[1.0, 0.0, 0.0, 0.0])));
        assert_eq!(j.get("eye"), Some(&Json::nums(&[0.0, 0.0, 5.0])));
        assert_eq!(j.get("stereo"), Some(&Json::nums(&[0.0, 0.0, 0.0])));
        assert_eq!(j.get("stereo_antipode"), Some(&Json::Null), "-1 is at infinity");
        assert_eq!(j.get("state"), Some(&Json::Str(String::new())));
    }

    #[test]
    fn euler_model_reports_its_own_angles_and_lock() {
        let j = inspect("model=euler&euler=30,90,0");
        let e = j.get("euler").unwrap();
        assert_eq!(e.get("gimbal_lock"), Some(&Json::Bool(true)));
        assert_eq!(e.get("dof"), Some(&Json::Num(2.0)));
        assert_eq!(e.get("deg"), Some(&Json::nums(&[30.0, 90.0, 0.0])));
        let j = inspect("model=euler&euler=30,60,0");
        assert_eq!(j.get("euler").unwrap().get("dof"), Some(&Json::Num(3.0)));
    }

    #[test]
    fn the_polar_model_reports_its_own_values() {
        // At the pole, q's extraction gives 39.99999999999999 and 89.99999999999999.
        let p = inspect("model=polar&polar=40,90,5");
        let p = p.get("polar").unwrap();
        assert_eq!(p.get("azimuth_deg"), Some(&Json::Num(40.0)));
        assert_eq!(p.get("elevation_deg"), Some(&Json::Num(90.0)));
        assert_eq!(p.get("radius"), Some(&Json::Num(5.0)));
        assert_eq!(p.get("roll_deg"), Some(&Json::Num(0.0)));
        // Other models read them off q, with the roll polar cannot hold.
        let q = inspect("q=0.9,0.1,0.3,0.2");
        assert!(num(q.get("polar").unwrap().get("roll_deg").unwrap()) != 0.0);
    }

    #[test]
    fn at_the_replays_ends_the_typed_angles_and_their_lost_axis_are_shown() {
        let typed = "lesson=euler&model=euler&order=XZY&euler=10,-90,20";
        let start = inspect(typed);
        let end = inspect(&format!("{typed}&replay=1"));
        assert_eq!(start.get("q"), end.get("q"), "q is exactly q0 at s = 1");
        for j in [&start, &end] {
            let e = j.get("euler").unwrap();
            assert_eq!(e.get("deg"), Some(&Json::nums(&[10.0, -90.0, 20.0])));
        }
        assert_eq!(start.get("euler").unwrap().get("lost_axis"), end.get("euler").unwrap().get("lost_axis"));
        assert_eq!(end.get("replay").unwrap().get("euler_deg"), Some(&Json::nums(&[10.0, -90.0, 20.0])));
        // In between, the angles are read off the turned camera.
        let mid = inspect(&format!("{typed}&replay=0.5"));
        assert_ne!(mid.get("euler").unwrap().get("deg"), Some(&Json::nums(&[10.0, -90.0, 20.0])));
    }

    #[test]
    fn the_algebra_lesson_reports_its_pair() {
        let j = inspect("lesson=algebra&q1=2,0,0,0");
        let a = j.get("algebra").unwrap();
        assert_eq!(a.get("q1").unwrap().get("length"), Some(&Json::Num(2.0)));
        // A real number commutes with everything; the default pair (90° about X and Y) does not.
        assert_eq!(a.get("commute"), Some(&Json::Bool(true)));
        assert_eq!(inspect("lesson=algebra").get("algebra").unwrap().get("commute"), Some(&Json::Bool(false)));
        assert!(inspect("").get("algebra").is_none());
    }

    #[test]
    fn json_text_has_no_nan() {
        let text = inspect("q=-1,0,0,0").to_text();
        assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
        assert!(text.contains("\"stereo\":null"), "{text}");
    }

    /// The writer before the typed structs (kept to prove the new one writes the same text).
    mod old {
        pub mod report {

            use crate::camera::{GL_TO_ZERO_ONE, rows3, rows4};
            use crate::hypersphere::{self, Stereo};
            use crate::interp::Method;
            use crate::json::Json;
            use crate::polar::Polar;
            use crate::quat;
            use crate::state::State;

            use crate::state::shown::{euler_angles, polar_values};

            fn stereo_json(s: Stereo) -> Json {
                match s {
                    Stereo::Finite(v) => Json::nums(&v.to_array()),
                    Stereo::Infinity => Json::Null,
                }
            }

            /// How the state is shown; `panel` is null when it depends on the page's size.
            fn presentation(p: &crate::presentation::Presentation) -> Json {
                Json::obj([
                    ("views", Json::Arr(p.views.names().into_iter().map(|n| Json::Str(n.to_owned())).collect())),
                    ("panel", p.panel.map_or(Json::Null, |m| Json::Str(m.name().to_owned()))),
                    ("scale", Json::Num(p.scale)),
                    ("theme", Json::Str(p.theme.name().to_owned())),
                ])
            }

            /// The report as a JSON value (see the README for the fields).
            #[must_use]
            pub fn report(state: &State) -> Json {
                let pose = state.pose();
                let q = pose.orientation;
                let (axis, angle) = quat::to_axis_angle(q);
                let (euler, euler_deg, gimbal_lock) = euler_angles(state);
                let (polar, roll) = polar_values(state);
                let projection = state.lens.projection();
                let stereo = hypersphere::stereographic(q);

                let mut fields = vec![
                    ("state", Json::Str(state.to_string())),
                    ("lesson", state.lesson.map_or(Json::Null, |l| Json::Str(l.info().name.to_owned()))),
                    ("model", Json::Str(state.rotation.model().to_owned())),
                    ("q", Json::nums(&quat::to_wxyz(q))),
                    ("norm", Json::Num(quat::length(q))),
                    ("axis_angle", Json::obj([("axis", Json::nums(&axis.to_array())), ("angle_deg", Json::Num(angle.to_degrees()))])),
                    (
                        "euler",
                        Json::obj([
                            ("order", Json::Str(euler.order.name().to_owned())),
                            ("axes", Json::Arr(euler.order.axes().iter().map(|a| Json::Str(a.letter().to_string())).collect())),
                            ("deg", Json::nums(&euler_deg)),
                            ("gimbal_lock", Json::Bool(gimbal_lock)),
                            ("dof", Json::Num(euler.dof() as f64)),
                            ("lost_axis", crate::motion::lost_axis(&euler).map_or(Json::Null, |a| Json::nums(&a.to_array()))),
                        ]),
                    ),
                    (
                        "polar",
                        Json::obj([
                            ("azimuth_deg", Json::Num(polar.azimuth.to_degrees())),
                            ("elevation_deg", Json::Num(polar.elevation.to_degrees())),
                            ("radius", Json::Num(polar.radius)),
                            ("roll_deg", Json::Num(roll.to_degrees())),
                            ("twist_deg", Json::Num(Polar::twist(q).to_degrees())),
                        ]),
                    ),
                    ("rotation", Json::rows(&rows3(quat::to_matrix(q)))),
                    ("view", Json::rows(&rows4(pose.view()))),
                    ("projection", Json::rows(&rows4(projection))),
                    ("projection_zero_one", Json::rows(&rows4(GL_TO_ZERO_ONE * projection))),
                    ("eye", Json::nums(&pose.eye.to_array())),
                    ("target", Json::nums(&state.target.to_array())),
                    ("distance", Json::Num(state.distance())),
                    (
                        "lens",
                        Json::obj([
                            ("fov_deg", Json::Num(state.lens.fov)),
                            ("aspect", Json::Num(state.lens.aspect)),
                            ("near", Json::Num(state.lens.near)),
                            ("far", Json::Num(state.lens.far)),
                        ]),
                    ),
                    ("stereo", stereo_json(stereo)),
                    ("stereo_antipode", stereo_json(hypersphere::antipode(stereo))),
                    ("presentation", presentation(&state.presentation)),
                ];
                if let Some(i) = &state.interp {
                    let lerp = i.value(Method::Lerp);
                    fields.push((
                        "interp",
                        Json::obj([
                            ("a", Json::nums(&quat::to_wxyz(i.a))),
                            ("b", Json::nums(&quat::to_wxyz(i.b))),
                            ("t", Json::Num(i.t)),
                            ("method", Json::Str(i.method.name().to_owned())),
                            ("way", Json::Str(i.way.name().to_owned())),
                            ("slerp", Json::nums(&quat::to_wxyz(i.value(Method::Slerp)))),
                            ("nlerp", Json::nums(&quat::to_wxyz(i.value(Method::Nlerp)))),
                            ("lerp", Json::nums(&quat::to_wxyz(lerp))),
                            ("lerp_norm", Json::Num(quat::length(lerp))),
                            // What slerp turns from a to b' the way asked (more than 180° the long way), and
                            // the smallest rotation between the two orientations.
                            ("angle_deg", Json::Num(2.0 * crate::interp::arc(i.a, i.b, i.way).to_degrees())),
                            ("short_angle_deg", Json::Num(quat::angle_between(i.a, i.b).to_degrees())),
                            ("circle", Json::Str(crate::interp::circle(i.a, i.b, i.way).describe().to_owned())),
                            ("plot", super::slerp::json(i)),
                        ]),
                    ));
                }
                // A drag is shared (any quaternion state may hold one); its picture is the arcball lesson's.
                if let Some(d) = &state.ball_drag {
                    fields.push(("arcball", super::arcball::arcball(state, d)));
                }
                if let Some(lesson) = state.lesson {
                    match lesson.info().name {
                        "matrices" => fields.push(("matrices", super::matrices::report(state))),
                        "euler" => {
                            if let Some(r) = super::euler::json(state) {
                                fields.push(("replay", r));
                            }
                        }
                        "algebra" => fields.push(("algebra", super::algebra::algebra(&state.algebra, state.orientation()))),
                        "doublecover" => fields.push(("doublecover", super::doublecover::json(&crate::lessons::doublecover::keys::numbers(state)))),
                        _ => {}
                    }
                }
                Json::obj(fields)
            }
        }
        pub mod algebra {

            use glam::DQuat;

            use crate::camera::rows3;
            use crate::json::Json;
            use crate::lessons::algebra::model::{Pair, Product, anticommute, axis_angle, commute, compositions, matrix_check, product, table, unit};
            use crate::quat;

            fn q(q: DQuat) -> Json {
                Json::nums(&quat::to_wxyz(q))
            }

            /// One quaternion of the pair: as typed, its length, normalized, conjugate, axis-angle.
            fn one(x: DQuat) -> Json {
                let (axis, angle) = axis_angle(x);
                Json::obj([
                    ("typed", q(x)),
                    ("length", Json::Num(quat::length(x))),
                    ("normalized", q(unit(x))),
                    ("conjugate", q(quat::conjugate(x))),
                    ("axis", Json::nums(&axis.to_array())),
                    ("angle_deg", Json::Num(angle.to_degrees())),
                ])
            }

            fn product_json(name: &str, p: &Product) -> Json {
                Json::obj([
                    ("name", Json::Str(name.to_owned())),
                    ("value", q(p.value)),
                    ("length", Json::Num(quat::length(p.value))),
                    ("formulas", Json::Arr(p.lines.iter().map(|l| Json::Str(l.clone())).collect())),
                ])
            }

            fn matrix_json(x: DQuat) -> Json {
                let m = matrix_check(x);
                Json::obj([
                    ("of", q(x)),
                    ("length", Json::Num(quat::length(x))),
                    ("matrix", Json::rows(&rows3(m.matrix))),
                    ("det", Json::Num(m.det)),
                    ("orthogonality_error", Json::Num(m.orthogonality_error)),
                    ("is_rotation", Json::Bool(m.is_rotation)),
                ])
            }

            /// The report's `algebra` object for the pair and the camera's orientation `camera`.
            #[must_use]
            pub fn algebra(pair: &Pair, camera: DQuat) -> Json {
                let (q1, q2) = (pair.q1, pair.q2);
                let p12 = product(q1, q2, "1", "2");
                let p21 = product(q2, q1, "2", "1");
                let cross = q1.xyz().cross(q2.xyz());
                let cells: Vec<Json> = table()
                    .iter()
                    .flatten()
                    .map(|c| {
                        Json::obj([
                            ("row", Json::Str(c.row.to_owned())),
                            ("col", Json::Str(c.col.to_owned())),
                            ("value", Json::Str(c.value.clone())),
                            ("slide", c.slide.map_or(Json::Null, |s| Json::Str(s.to_owned()))),
                            ("corrected", Json::Bool(c.corrected)),
                        ])
                    })
                    .collect();
                let (world, local) = compositions(camera, q1);
                Json::obj([
                    ("q1", one(q1)),
                    ("q2", one(q2)),
                    ("dot", Json::Num(quat::dot(q1, q2))),
                    ("dot_normalized", Json::Num(quat::dot(unit(q1), unit(q2)))),
                    ("q1q2", product_json("q1 q2", &p12)),
                    ("q2q1", product_json("q2 q1", &p21)),
                    ("vector_form", Json::Arr(vec![Json::Str("w = w1w2 − v1·v2".to_owned()), Json::Str("v = w1v2 + w2v1 + v1 × v2".to_owned())])),
                    ("difference", q(p12.value - p21.value)),
                    ("twice_cross", Json::nums(&[0.0, 2.0 * cross.x, 2.0 * cross.y, 2.0 * cross.z])),
                    ("commute", Json::Bool(commute(q1, q2))),
                    ("anticommute", Json::Bool(anticommute(q1, q2))),
                    ("table", Json::Arr(cells)),
                    (
                        "matrix",
                        Json::obj([
                            ("formula", Json::Str("the lecture's formula is a rotation only for |q| = 1: otherwise it is |q|² times one".to_owned())),
                            ("typed", matrix_json(q1)),
                            ("normalized", matrix_json(unit(q1))),
                        ]),
                    ),
                    (
                        "composition",
                        Json::obj([
                            ("q", q(camera)),
                            ("q_new", q(unit(q1))),
                            ("world", q(world)),
                            ("local", q(local)),
                            ("world_formula", Json::Str("q_new * q: q1 turns the camera about the world's axes".to_owned())),
                            ("local_formula", Json::Str("q * q_new: q1 turns the camera about its own axes".to_owned())),
                            ("angle_deg", Json::Num(quat::angle_between(world, local).to_degrees())),
                        ]),
                    ),
                ])
            }
        }
        pub mod arcball {

            use crate::arcball::Mapping;
            use crate::json::Json;
            use crate::lessons::arcball::model::{BallDrag, arc_angle};
            use crate::quat;
            use crate::state::{State, keys};

            /// `{ p0, p1, v0, v1, arc_deg, rotation: { axis, angle_deg }, scene_rotation, q0, q, mapping,
            /// constraint, constraint_axis }`: the two points in ball coordinates and lifted onto the ball
            /// (view space, as the rotation uses them), the arc between the lifted points, the scene's
            /// rotation in view space (Shoemake's: about `v0 × v1` by twice the arc) as axis-angle and as
            /// a quaternion, the orientation before the drag and after it (the state's), the mapping, the
            /// constraint and its axis in view space (null when free).
            #[must_use]
            pub fn arcball(state: &State, drag: &BallDrag) -> Json {
                let q0 = state.rotation.orientation(state.order);
                let settings = state.arcball;
                let (v0, v1) = drag.arc_points(q0, settings);
                let d = drag.scene_rotation(q0, settings);
                let (axis, angle) = quat::to_axis_angle(d);
                let axis_of_constraint = drag.drag(q0, settings).constraint_axis();
                Json::obj([
                    ("p0", Json::nums(&drag.p0.to_array())),
                    ("p1", Json::nums(&drag.p1.to_array())),
                    ("v0", Json::nums(&v0.to_array())),
                    ("v1", Json::nums(&v1.to_array())),
                    ("arc_deg", Json::Num(arc_angle(v0, v1).to_degrees())),
                    ("rotation", Json::obj([("axis", Json::nums(&axis.to_array())), ("angle_deg", Json::Num(angle.to_degrees()))])),
                    ("scene_rotation", Json::nums(&quat::to_wxyz(d))),
                    ("q0", Json::nums(&quat::to_wxyz(q0))),
                    ("q", Json::nums(&quat::to_wxyz(state.orientation()))),
                    (
                        "mapping",
                        Json::Str(
                            match settings.mapping {
                                Mapping::Shoemake => "shoemake",
                                Mapping::Screen => "screen",
                            }
                            .to_owned(),
                        ),
                    ),
                    ("constraint", Json::Str(keys::constraint_name(settings.constraint).to_owned())),
                    ("constraint_axis", axis_of_constraint.map_or(Json::Null, |a| Json::nums(&a.to_array()))),
                ])
            }
        }
        pub mod doublecover {

            use crate::json::Json;
            use crate::lessons::doublecover::model::DoubleCover;
            use crate::quat;

            /// The report's `doublecover` object.
            #[must_use]
            pub fn json(d: &DoubleCover) -> Json {
                Json::obj([
                    ("turn_deg", Json::Num(d.turn_deg)),
                    ("q0", Json::nums(&quat::to_wxyz(d.q0))),
                    ("q", Json::nums(&quat::to_wxyz(d.q))),
                    ("minus_q", Json::nums(&quat::to_wxyz(-d.q))),
                    ("dot_q0_q", Json::Num(quat::dot(d.q0, d.q))),
                    ("s3_travelled_deg", Json::Num(d.s3_travelled_deg)),
                    ("s3_arc_deg", Json::Num(d.s3_arc_deg)),
                    ("rotation_deg", Json::Num(d.rotation_deg)),
                ])
            }
        }
        pub mod euler {

            use crate::euler::Euler;
            use crate::json::Json;
            use crate::motion;
            use crate::quat;
            use crate::state::{Rotation, State};

            /// The replay's numbers, `None` outside the Euler lesson's Euler model.
            #[must_use]
            pub fn json(state: &State) -> Option<Json> {
                let (Rotation::Euler { deg }, None) = (state.rotation, &state.interp) else {
                    return None;
                };
                let e = Euler { order: state.order, angles: deg.map(f64::to_radians) };
                let q = state.orientation();
                // The angles the turned camera needs (at the replay's ends, where q is exactly q₀, the
                // typed ones: the same as `euler.deg`, see `report::euler_angles`).
                let (_, needed, _) = crate::state::shown::euler_angles(state);
                Some(Json::obj([
                    ("s", Json::Num(state.replay)),
                    ("angle_deg", Json::Num(motion::replay_angle(state.replay))),
                    ("axis", Json::nums(&motion::replay_axis(&e).to_array())),
                    ("axis_is_lost", Json::Bool(e.dof() < 3)),
                    ("q0", Json::nums(&quat::to_wxyz(e.to_quat()))),
                    ("q", Json::nums(&quat::to_wxyz(q))),
                    ("euler_deg", Json::nums(&needed)),
                ]))
            }
        }
        pub mod matrices {

            use crate::camera::rows4;
            use crate::json::Json;
            use crate::lessons::matrices::model::{image_size, inverse_check, trace};
            use crate::state::State;

            /// A vector, or `null` when there is none (no NDC behind the eye).
            fn opt(xs: Option<&[f64]>) -> Json {
                xs.map_or(Json::Null, Json::nums)
            }

            /// The report's `matrices` object.
            #[must_use]
            pub fn report(state: &State) -> Json {
                let t = trace(&state.pose(), &state.lens, state.probe);
                let i = inverse_check(&state.pose());
                let ndc = t.ndc.map(|n| n.to_array());
                let pixel = t.pixel.map(|p| p.to_array());
                Json::obj([
                    (
                        "probe",
                        Json::obj([
                            ("world", Json::nums(&t.world.to_array())),
                            ("view", Json::nums(&t.view.to_array())),
                            ("clip", Json::nums(&t.clip.to_array())),
                            ("clip_zero_one", Json::nums(&t.clip_zero_one.to_array())),
                            ("w", Json::Num(t.clip.w)),
                            ("ndc", opt(ndc.as_ref().map(|n| &n[..]))),
                            ("depth", ndc.map_or(Json::Null, |n| Json::Num(n[2]))),
                            ("depth_zero_one", t.depth_zero_one.map_or(Json::Null, Json::Num)),
                            ("pixel", opt(pixel.as_ref().map(|p| &p[..]))),
                            ("image_size", Json::nums(&image_size(&state.lens).to_array())),
                            ("inside", Json::Bool(t.inside)),
                            ("outside", t.outside_reason().map_or(Json::Null, |r| Json::Str(r.to_owned()))),
                        ]),
                    ),
                    ("camera_to_world", Json::rows(&rows4(i.camera_to_world))),
                    ("view_times_world", Json::rows(&rows4(i.product))),
                    ("max_deviation", Json::Num(i.max_deviation)),
                    ("clip_from_world", Json::rows(&rows4(state.lens.projection() * i.view))),
                ])
            }
        }
        pub mod slerp {

            use crate::interp::{self, Method};
            use crate::json::Json;
            use crate::quat;
            use crate::state::Interp;

            /// Samples over [0, 1], both ends included (32 steps of 1/32, exact in binary).
            pub const SAMPLES: usize = 33;

            /// One method's curves over t.
            #[derive(Clone, Debug, PartialEq)]
            pub struct Curve {
                pub method: Method,
                /// |q(t)|: 1 for slerp and nlerp, below 1 inside the chord for lerp.
                pub norm: Vec<f64>,
                /// Degrees of 3D rotation per unit t ([`interp::angular_speed`], from the derivative);
                /// `None` where the speed is not defined (the chord through the origin).
                pub speed_deg: Vec<Option<f64>>,
            }

            /// The samples of `i`: the values of t, and a curve per method (slerp, nlerp, lerp).
            #[must_use]
            pub fn samples(i: &Interp) -> (Vec<f64>, Vec<Curve>) {
                let ts: Vec<f64> = (0..SAMPLES).map(|k| k as f64 / (SAMPLES - 1) as f64).collect();
                let curves = Method::ALL
                    .into_iter()
                    .map(|method| Curve {
                        method,
                        norm: ts.iter().map(|&t| quat::length(interp::interpolate(method, i.a, i.b, t, i.way))).collect(),
                        speed_deg: ts.iter().map(|&t| interp::angular_speed(method, i.a, i.b, t, i.way).map(f64::to_degrees)).collect(),
                    })
                    .collect();
                (ts, curves)
            }

            /// `{ t: [...], slerp: { norm: [...], speed_deg: [...] }, nlerp: {...}, lerp: {...} }`; a speed
            /// that is not defined is `null`.
            #[must_use]
            pub fn json(i: &Interp) -> Json {
                let (ts, curves) = samples(i);
                let mut fields = vec![("t".to_owned(), Json::nums(&ts))];
                for c in curves {
                    let speed = Json::Arr(c.speed_deg.iter().map(|s| s.map_or(Json::Null, Json::Num)).collect());
                    fields.push((c.method.name().to_owned(), Json::obj([("norm", Json::nums(&c.norm)), ("speed_deg", speed)])));
                }
                Json::Obj(fields)
            }
        }
    }
}
