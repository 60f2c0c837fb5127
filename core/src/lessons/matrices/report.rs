//! The `matrices` object of the inspection report (present when `lesson=matrices`): the
//! probe's trace and the product `V·M`, so the page, the CLI and the tests read the numbers
//! the NDC view draws.

use super::model::{image_size, inverse_check, trace};
use crate::camera::rows4;
use crate::json::Json;
use crate::state::State;

/// A vector, or `null` when there is none (no NDC behind the eye).
fn opt_nums(xs: Option<&[f64]>) -> Json {
    xs.map_or(Json::Null, Json::nums)
}

/// The report's `matrices` object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatricesReport {
    pub probe: Probe,
    /// `M = T(eye)·R`, rows.
    pub camera_to_world: [[f64; 4]; 4],
    /// `V·M`, the identity up to rounding.
    pub view_times_world: [[f64; 4]; 4],
    pub max_deviation: f64,
    /// `P·V`.
    pub clip_from_world: [[f64; 4]; 4],
}

/// The probe followed through the pipeline (see [`super::model::Trace`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probe {
    pub world: [f64; 3],
    pub view: [f64; 3],
    pub clip: [f64; 4],
    pub clip_zero_one: [f64; 4],
    /// The distance in front of the eye.
    pub w: f64,
    /// `None` at or behind the eye (no perspective divide).
    pub ndc: Option<[f64; 3]>,
    /// The NDC depth, GL's [−1, 1].
    pub depth: Option<f64>,
    /// WebGPU's [0, 1].
    pub depth_zero_one: Option<f64>,
    pub pixel: Option<[f64; 2]>,
    pub image_size: [f64; 2],
    pub inside: bool,
    /// Why it is not on the picture.
    pub outside: Option<&'static str>,
}

/// The lesson's numbers for `state`.
#[must_use]
pub fn report(state: &State) -> MatricesReport {
    let t = trace(&state.pose(), &state.lens, state.params.get::<super::params::Probe>().0);
    let i = inverse_check(&state.pose());
    let ndc = t.ndc.map(|n| n.to_array());
    MatricesReport {
        probe: Probe {
            world: t.world.to_array(),
            view: t.view.to_array(),
            clip: t.clip.to_array(),
            clip_zero_one: t.clip_zero_one.to_array(),
            w: t.clip.w,
            ndc,
            depth: ndc.map(|n| n[2]),
            depth_zero_one: t.depth_zero_one,
            pixel: t.pixel.map(|p| p.to_array()),
            image_size: image_size(&state.lens).to_array(),
            inside: t.inside,
            outside: t.outside_reason(),
        },
        camera_to_world: rows4(i.camera_to_world),
        view_times_world: rows4(i.product),
        max_deviation: i.max_deviation,
        clip_from_world: rows4(state.lens.projection() * i.view),
    }
}

impl MatricesReport {
    /// `{ probe: {...}, camera_to_world, view_times_world, max_deviation, clip_from_world }`; a
    /// value the probe does not have (no NDC behind the eye) is `null`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        let p = &self.probe;
        Json::obj([
            (
                "probe",
                Json::obj([
                    ("world", Json::nums(&p.world)),
                    ("view", Json::nums(&p.view)),
                    ("clip", Json::nums(&p.clip)),
                    ("clip_zero_one", Json::nums(&p.clip_zero_one)),
                    ("w", Json::Num(p.w)),
                    ("ndc", opt_nums(p.ndc.as_ref().map(|n| &n[..]))),
                    ("depth", p.depth.map_or(Json::Null, Json::Num)),
                    ("depth_zero_one", p.depth_zero_one.map_or(Json::Null, Json::Num)),
                    ("pixel", opt_nums(p.pixel.as_ref().map(|x| &x[..]))),
                    ("image_size", Json::nums(&p.image_size)),
                    ("inside", Json::Bool(p.inside)),
                    ("outside", p.outside.map_or(Json::Null, |r| Json::Str(r.to_owned()))),
                ]),
            ),
            ("camera_to_world", Json::rows(&self.camera_to_world)),
            ("view_times_world", Json::rows(&self.view_times_world)),
            ("max_deviation", Json::Num(self.max_deviation)),
            ("clip_from_world", Json::rows(&self.clip_from_world)),
        ])
    }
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
