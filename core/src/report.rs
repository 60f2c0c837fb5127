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
use crate::state::shown::{euler_angles, polar_values};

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
    /// The camera in the words of the system `conv=` names (none for `conv=all` or no `conv=`).
    pub convention: Option<crate::conventions::Entry>,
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
        ("conv", p.conv.map_or(Json::Null, |c| Json::Str(c.name().to_owned()))),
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
            convention: state.presentation.conv.and_then(|c| c.system()).map(|s| crate::conventions::entry(s, state)),
        }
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
        if let Some(c) = &self.convention {
            fields.push(("convention", c.to_json()));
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

/// The report as a JSON value (docs/cli.md, "The numbers", lists the fields): the shared [`Report`], then the
/// state's lesson's objects.
#[must_use]
pub fn report(state: &State) -> Json {
    json(state, &Report::new(state))
}

/// The report's JSON from `shared`, the [`Report`] already made of `state`, and the lesson's
/// objects of `state` (the app writes the report its panels showed).
#[must_use]
pub fn json(state: &State, shared: &Report) -> Json {
    let mut fields = shared.fields();
    if let Some(lesson) = state.lesson {
        lesson.report(state, &mut fields);
    }
    Json::obj(fields)
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
