//! The inspection report of a state: every number the demo shows, as one JSON object.
//!
//! `hypercam inspect STATE` prints it and the page's `window.hypercam.state()` returns it, so
//! the numbers a test reads are the numbers the UI shows and the renderer used: the report
//! is computed from the same [`State`] methods the view builders call.

use crate::camera::{GL_TO_ZERO_ONE, rows3, rows4};
use crate::hypersphere::{self, Stereo};
use crate::interp::Method;
use crate::json::Json;
use crate::polar::Polar;
use crate::quat;
use crate::state::State;

pub use crate::state::shown::{euler_angles, polar_values};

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
                ("plot", crate::lessons::slerp::report::json(i)),
            ]),
        ));
    }
    // A drag is shared (any quaternion state may hold one); its picture is the arcball lesson's.
    if let Some(d) = &state.ball_drag {
        fields.push(("arcball", crate::lessons::arcball::report::arcball(state, d)));
    }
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
