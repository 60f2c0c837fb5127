//! The `matrices` object of the inspection report (present when `lesson=matrices`): the
//! probe's trace and the product `V·M`, so the page, the CLI and the tests read the numbers
//! the NDC view draws.

use super::model::{image_size, inverse_check, trace};
use crate::camera::rows4;
use crate::json::Json;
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

#[cfg(test)]
mod tests {
    use super::*;

    fn matrices(s: &str) -> Json {
        crate::report::report(&State::parse(s).unwrap().state).get("matrices").cloned().unwrap_or(Json::Null)
    }

    fn nums(j: &Json) -> Vec<f64> {
        match j {
            Json::Arr(xs) => xs.iter().map(|x| if let Json::Num(v) = x { *v } else { panic!("{x:?}") }).collect(),
            other => panic!("not an array: {other:?}"),
        }
    }

    #[test]
    fn only_the_matrices_lesson_has_it() {
        assert_eq!(matrices("lesson=polar"), Json::Null);
        assert_eq!(matrices(""), Json::Null);
        assert!(matrices("lesson=matrices").get("probe").is_some());
    }

    #[test]
    fn the_probe_numbers_are_the_trace() {
        let j = matrices("lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8&probe=0,0,0");
        let p = j.get("probe").unwrap();
        assert_eq!(nums(p.get("world").unwrap()), [0.0, 0.0, 0.0]);
        let ndc = nums(p.get("ndc").unwrap());
        assert!(ndc[0].abs() < 1e-12 && ndc[1].abs() < 1e-12, "{ndc:?}");
        let d01 = match p.get("depth_zero_one") {
            Some(Json::Num(d)) => *d,
            other => panic!("{other:?}"),
        };
        assert!((d01 - (ndc[2] + 1.0) / 2.0).abs() < 1e-12);
        assert_eq!(p.get("inside"), Some(&Json::Bool(true)));
        assert_eq!(p.get("outside"), Some(&Json::Null));
        let Some(Json::Arr(rows)) = j.get("view_times_world") else { panic!() };
        for (r, row) in rows.iter().enumerate() {
            for (c, x) in nums(row).into_iter().enumerate() {
                let want = if r == c { 1.0 } else { 0.0 };
                assert!((x - want).abs() < 1e-15, "({r}, {c}): {x}");
            }
        }
    }

    #[test]
    fn behind_the_eye_the_ndc_is_null_not_nan() {
        // The default camera is at (0, 0, 5) looking down −Z: z = 7 is behind it.
        let j = matrices("lesson=matrices&probe=0,0,7");
        let p = j.get("probe").unwrap();
        assert_eq!(p.get("ndc"), Some(&Json::Null));
        assert_eq!(p.get("pixel"), Some(&Json::Null));
        assert_eq!(p.get("inside"), Some(&Json::Bool(false)));
        assert_eq!(p.get("outside"), Some(&Json::Str("behind the eye (w ≤ 0)".into())));
        assert_eq!(p.get("w"), Some(&Json::Num(-2.0)), "w is the distance in front of the eye");
    }
}
