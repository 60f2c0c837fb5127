//! `ex=ndc`: the normalized device coordinates of a world point for a given camera, by the
//! lecture's pipeline: view space `V p` (`V = R(q)ᵀ T(−eye)`, the eye orbiting the target),
//! clip space `c = P V p` with the lecture's projection (OpenGL's: depth to [−1, 1]), and the
//! divide by w. The givens are numbers a student works by hand: the camera turned about the
//! world's Y by a multiple of 45°, a 60° or 90° field of view, the point a whole step from the
//! target, inside the view frustum.

use glam::{DQuat, DVec3, DVec4};

use super::{show, show_list};
use crate::camera::{Lens, Pose, perspective_gl};
use crate::exact::format;
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::{Givens, Kind, Mistake};
use crate::state::{Problem, StateError};

pub struct Ndc;

const CLIP_NOT_DIVIDED: Mistake =
    Mistake { name: "clip_not_divided", sentence: "Yours is the clip-space point, not divided by its w: NDC is (x/w, y/w, z/w)." };
const DEPTH_RANGE: Mistake = Mistake {
    name: "depth_range",
    sentence: "Yours has the depth in [0, 1], as WebGPU, Direct3D and Vulkan map it; the lecture's projection (OpenGL's) maps near to −1 and far to +1.",
};
const FOV_NOT_HALVED: Mistake =
    Mistake { name: "fov_not_halved", sentence: "Yours uses f = 1/tan(fov): the focal factor is f = 1/tan(fov/2), half the field of view." };
const ASPECT_INVERTED: Mistake = Mistake {
    name: "aspect_inverted",
    sentence: "Yours multiplies x by the aspect: the first row of the projection is f/aspect (a wide image squeezes x).",
};

/// The camera's lens, from the givens.
fn lens(g: &Givens) -> Lens {
    let d = Lens::default();
    Lens { fov: g.fov.unwrap_or(d.fov), aspect: g.aspect.unwrap_or(d.aspect), near: g.near.unwrap_or(d.near), far: g.far.unwrap_or(d.far) }
}

/// The probe in view space: `V p`.
fn view_point(g: &Givens) -> DVec4 {
    let pose = Pose::orbit(g.target.unwrap_or_default(), g.q.unwrap_or_default(), g.dist.unwrap_or(1.0));
    pose.view() * g.probe.unwrap_or_default().extend(1.0)
}

/// The probe in clip space by the projection of `fov`, `aspect` (as the student used them).
fn clip(g: &Givens, fov: f64, aspect: f64) -> DVec4 {
    let l = lens(g);
    perspective_gl(fov.to_radians(), aspect, l.near, l.far) * view_point(g)
}

fn divided(c: DVec4) -> Answer {
    Answer::Ndc((c.truncate() / c.w).to_array())
}

/// Whether the camera `g` sees the point inside its frustum, not on its faces' edge.
fn inside(g: &Givens) -> bool {
    let l = lens(g);
    let c = clip(g, l.fov, l.aspect);
    c.w > 0.0 && (c.truncate() / c.w).abs().max_element() < 0.95
}

/// The camera's orientations: a turn about the world's Y by a multiple of 45°.
fn turn(draw: &mut Draw) -> DQuat {
    DQuat::from_rotation_y(draw.degrees(-135, 180, 45).to_radians())
}

impl Kind for Ndc {
    fn name(&self) -> &'static str {
        "ndc"
    }
    fn title(&self) -> &'static str {
        "A point's normalized device coordinates"
    }
    fn form(&self) -> Form {
        Form::Ndc
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        let target = DVec3::new(draw.int(-1, 1) as f64, 0.0, draw.int(-1, 1) as f64);
        let mut g = Givens {
            q: Some(turn(draw)),
            target: Some(target),
            dist: Some(draw.int(3, 6) as f64),
            fov: Some(draw.pick(&[60.0, 90.0])),
            aspect: Some(draw.pick(&[1.25, 1.5, 2.0])),
            near: Some(draw.pick(&[0.5, 1.0])),
            far: Some(draw.pick(&[10.0, 20.0, 100.0])),
            ..Givens::default()
        }
        .or_written(written);
        // The point: a whole step from the target in each coordinate, drawn until the camera
        // sees it (the target itself, which it always sees, after 64 tries).
        g.probe = g.target;
        for _ in 0..64 {
            let step = DVec3::new(draw.int(-1, 1) as f64, draw.int(-1, 1) as f64, draw.int(-1, 1) as f64);
            let candidate = Givens { probe: Some(g.target.unwrap_or_default() + step), ..g };
            if step != DVec3::ZERO && inside(&candidate) {
                g.probe = candidate.probe;
                break;
            }
        }
        g.or_written(written)
    }
    fn problem(&self, g: &Givens, written: &Givens) -> Option<StateError> {
        let l = lens(g);
        if l.near >= l.far {
            let key = if written.far.is_some() { "ex_far" } else { "ex_near" };
            return Some(StateError::new(key, Problem::Conflict("the far plane must be farther than the near plane")));
        }
        if view_point(g).z.abs() < 1e-9 {
            let key = if written.probe.is_some() { "ex_probe" } else { "ex_target" };
            return Some(StateError::new(key, Problem::Conflict("the point is in the camera's eye plane (w = 0): it has no NDC")));
        }
        None
    }
    fn question(&self, g: &Givens) -> String {
        let l = lens(g);
        format!(
            "A camera orbits the target {} at distance {} with the orientation q = {} (camera-local to world; it looks down its −Z). Its lens: a vertical field of view of {}°, aspect {}, near {}, far {}, with the lecture's projection (depth to [−1, 1]). Find the NDC coordinates (x, y, z) of the world point p = {}.",
            show_list(&g.target.unwrap_or_default().to_array()),
            format(g.dist.unwrap_or(1.0)),
            show(g.q.unwrap_or_default()),
            format(l.fov),
            format(l.aspect),
            format(l.near),
            format(l.far),
            show_list(&g.probe.unwrap_or_default().to_array()),
        )
    }
    fn answer(&self, g: &Givens) -> Answer {
        let l = lens(g);
        divided(clip(g, l.fov, l.aspect))
    }
    fn hints(&self, _: &Givens) -> Vec<String> {
        vec![
            "Take p into the camera's frame first: subtract the camera's position (the target plus dist along the camera's +Z), then turn by q's conjugate.".to_owned(),
            "Then the projection matrix gives clip coordinates (x, y, z, w) with w = −z of the point in the camera's frame.".to_owned(),
            "NDC is clip divided by w; the lecture's depth lies in [−1, 1] (near −1, far 1).".to_owned(),
        ]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let l = lens(g);
        let c = clip(g, l.fov, l.aspect);
        let [x, y, z] = (c.truncate() / c.w).to_array();
        // 1/tan(fov) is the projection of twice the field of view (at 90°, f = 1/tan 90° ≈ 0).
        let full = 2.0 * l.fov;
        vec![
            (CLIP_NOT_DIVIDED, Answer::Ndc(c.truncate().to_array())),
            (DEPTH_RANGE, Answer::Ndc([x, y, 0.5 * (z + 1.0)])),
            (FOV_NOT_HALVED, divided(clip(g, full, l.aspect))),
            (ASPECT_INVERTED, divided(clip(g, l.fov, 1.0 / l.aspect))),
        ]
    }
}
