//! The NDC view of the camera-matrices lesson: the cube `[−1, 1]³` that the projection maps
//! the frustum to, with the scene as it lands there (`P·V`, clipped in clip space, divided by
//! `w`) and the probe, seen from a fixed observer.
//!
//! NDC has x right, y up and z growing away from the camera (near −1, far +1): a left-handed
//! frame. Drawn as it is in the right-handed world of the observers, it would come out
//! mirrored, so the view places NDC point `(x, y, z)` at `(x, y, −z)`: the near face is the
//! one towards the observer and the picture reads like the camera's own, squeezed into the
//! cube. The squeeze is the lesson: the camera's rays through the eye become lines parallel to
//! z, and depth is not linear (most of the frustum's depth range lands near z = 1).

use glam::{DMat4, DVec2, DVec3, DVec4};

use super::clip;
use super::model::{Trace, image_size, trace};
use super::scene::probe;
use crate::axis::Axis;
use crate::display::{Align, DisplayList, Marker};
use crate::numbers::{fixed, vector};
use crate::polar::Polar;
use crate::scene::observer::observer;
use crate::scene::shapes::{arrow, tip_label};
use crate::scene::subject::subject;
use crate::state::State;
use crate::theme::Palette;
use crate::view::{Corner, View, ViewKind};

/// Where an NDC point is drawn (see the module's comment).
#[must_use]
pub fn place(ndc: DVec3) -> DVec3 {
    DVec3::new(ndc.x, ndc.y, -ndc.z)
}

/// A clip-space point divided by its `w` and placed; `None` if `w` is not positive (clipping
/// leaves only `w ≥ 0`; exactly 0 is the eye itself, which has no NDC).
fn divide(c: DVec4) -> Option<DVec3> {
    let n = (c.w > 0.0).then(|| c.truncate() / c.w)?;
    n.is_finite().then(|| place(n))
}

/// The NDC view of a state; `size` is the view's size in CSS px.
#[must_use]
pub fn ndc_view(state: &State, size: DVec2) -> View {
    let t = trace(&state.pose(), &state.lens, state.params.get::<super::params::Probe>().0);
    let caption = caption(state, &t);
    let band = crate::scene::caption::band(caption.len(), size.y);
    let look = Polar { azimuth: 26f64.to_radians(), elevation: 18f64.to_radians(), radius: 1.0 }.orientation();
    let (observer, projection) = observer(look, DVec3::ZERO, 2.0, 0.92, size.x / size.y, band);
    let pal = state.presentation.theme.palette();
    let mut list = DisplayList::new();
    cube(&mut list, pal);
    let clip_from_world = state.lens.projection() * state.pose().view();
    list.extend(transformed(&subject(pal), clip_from_world));
    probe_in_ndc(&mut list, pal, &t);
    pal.adapt(&mut list, pal.background);
    View {
        kind: ViewKind::Ndc,
        list,
        view: observer.view(),
        projection,
        background: pal.background,
        palette: pal,
        caption,
        caption_corner: Corner::TopLeft,
    }
}

/// The cube's twelve edges, its near and far faces named with both depths, and x, y, z along
/// its edges from the corner (−1, −1, −1).
fn cube(list: &mut DisplayList, pal: &Palette) {
    let at = |x: f64, y: f64, z: f64| place(DVec3::new(x, y, z));
    for (s1, s2) in [(-1., -1.), (-1., 1.), (1., -1.), (1., 1.)] {
        list.segment(at(-1., s1, s2), at(1., s1, s2), 1.5, pal.frustum);
        list.segment(at(s1, -1., s2), at(s1, 1., s2), 1.5, pal.frustum);
        list.segment(at(s1, s2, -1.), at(s1, s2, 1.), 1.5, pal.frustum);
    }
    list.quad([at(-1., -1., -1.), at(1., -1., -1.), at(1., 1., -1.), at(-1., 1., -1.)], pal.frustum.with_alpha(12));
    list.label(at(0., -1., -1.), "near: z = −1, depth 0", 12.5, pal.text_muted, [0.0, 24.0], Align::Center);
    list.label(at(0., 1., 1.), "far: z = +1, depth 1", 12.5, pal.text_muted, [0.0, -12.0], Align::Center);
    let origin = at(-1., -1., -1.);
    for axis in Axis::ALL {
        let tip = origin + place(axis.unit()) * 2.45;
        arrow(list, origin, tip, 0.12, 2.0, pal.axis(axis));
        tip_label(list, tip + place(axis.unit()) * 0.14, &axis.letter().to_ascii_lowercase().to_string(), pal.axis(axis));
    }
}

/// `list` (world points) through `clip_from_world`, clipped to the frustum in clip space and
/// divided: what of it lies inside the cube, where it lies there.
#[must_use]
pub fn transformed(list: &DisplayList, clip_from_world: DMat4) -> DisplayList {
    let to_clip = |p: DVec3| clip_from_world * p.extend(1.0);
    let mut out = DisplayList::new();
    for s in &list.segments {
        if let Some([a, b]) = clip::segment(to_clip(s.a), to_clip(s.b))
            && let (Some(a), Some(b)) = (divide(a), divide(b))
        {
            out.segment(a, b, s.width, s.color);
        }
    }
    for t in &list.triangles {
        let poly: Option<Vec<DVec3>> = clip::polygon(&t.p.map(to_clip)).into_iter().map(divide).collect();
        if let Some(poly) = poly.filter(|p| p.len() >= 3) {
            for i in 1..poly.len() - 1 {
                out.triangle([poly[0], poly[i], poly[i + 1]], t.color);
            }
        }
    }
    let inside = |c: DVec4| c.w > 0.0 && c.truncate().abs().max_element() <= c.w;
    for p in &list.points {
        let c = to_clip(p.p);
        if let (true, Some(at)) = (inside(c), divide(c)) {
            out.point(at, p.radius, p.color, p.marker);
        }
    }
    for l in &list.labels {
        let c = to_clip(l.anchor);
        if let (true, Some(at)) = (inside(c), divide(c)) {
            out.label(at, l.text.clone(), l.size, l.color, l.offset, l.align);
        }
    }
    out
}

/// How far outside the cube the probe is still drawn (NDC units); further out, only the
/// caption gives its numbers.
const PROBE_EXTENT: f64 = 2.5;

/// The probe in NDC, with its ray: a line parallel to z (all of the ray from the eye lands on
/// one x, y), and the ring where it meets the near face, the probe's spot on the picture.
fn probe_in_ndc(list: &mut DisplayList, pal: &Palette, t: &Trace) {
    let Some(n) = t.ndc.filter(|n| n.abs().max_element() <= PROBE_EXTENT) else {
        return;
    };
    if n.x.abs() <= 1.0 && n.y.abs() <= 1.0 {
        let front = place(DVec3::new(n.x, n.y, -1.0));
        list.dashed(front, place(DVec3::new(n.x, n.y, 1.0)), 10, 1.5, pal.probe.with_alpha(200));
        list.point(front, 5.0, pal.probe, Marker::Ring);
    }
    probe(list, pal, place(n), if t.inside { "p" } else { "p (outside)" });
}

/// The probe's numbers at each step, and the two depths side by side.
fn caption(state: &State, t: &Trace) -> Vec<String> {
    let c = t.clip;
    let mut lines = vec![
        "NDC cube [−1, 1]³ · NDC = clip ÷ w".to_owned(),
        format!("p = {} → view {}", vector(t.world, 3), vector(t.view, 3)),
        format!("clip (x, y, z, w) = ({}, {}, {}, {})", fixed(c.x, 3), fixed(c.y, 3), fixed(c.z, 3), fixed(c.w, 3)),
    ];
    match (t.ndc, t.depth_zero_one, t.pixel) {
        (Some(n), Some(d), Some(px)) => {
            lines.push(format!("NDC {}", vector(n, 3)));
            lines.push(format!("depth {} (GL, [−1, 1]) · {} (WebGPU, [0, 1])", fixed(n.z, 3), fixed(d, 3)));
            let size = image_size(&state.lens);
            lines.push(format!("pixel ({}, {}) of {} × {}", fixed(px.x, 1), fixed(px.y, 1), fixed(size.x, 0), fixed(size.y, 0)));
            lines.push(t.outside_reason().unwrap_or("inside the frustum").to_owned());
        }
        _ => lines.push(format!("no NDC: {}", t.outside_reason().unwrap_or("w too small"))),
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::tests::arb_state;
    use crate::test_util::state;
    use proptest::prelude::*;

    #[test]
    fn the_probe_is_drawn_at_its_ndc() {
        let s = state("lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8");
        let v = ndc_view(&s, DVec2::new(480.0, 540.0));
        let n = trace(&s.pose(), &s.lens, s.params.get::<super::super::params::Probe>().0).ndc.unwrap();
        let p = v.list.points.iter().find(|p| p.color == crate::theme::LIGHT.probe && p.marker == Marker::Disc).unwrap();
        assert_eq!(p.p, place(n));
        assert!(v.caption.iter().any(|l| l.contains("WebGPU")));
    }

    #[test]
    fn behind_the_eye_the_probe_is_not_drawn_and_the_caption_says_why() {
        let s = state("lesson=matrices&probe=0,0,7");
        let v = ndc_view(&s, DVec2::new(480.0, 540.0));
        assert!(!v.list.points.iter().any(|p| p.color == crate::theme::LIGHT.probe));
        assert_eq!(v.caption.last().unwrap(), "no NDC: behind the eye (w ≤ 0)");
    }

    #[test]
    fn the_subjects_target_lands_at_the_cube_centre_line() {
        // The target is on the line of sight: x = y = 0 in NDC, at the depth of distance 5.
        let s = state("lesson=matrices&fov=50&near=1&far=8");
        let mut one = DisplayList::new();
        one.point(s.target, 3.0, crate::theme::LIGHT.text, Marker::Disc);
        let out = transformed(&one, s.lens.projection() * s.pose().view());
        let z = 9.0 / 7.0 - 16.0 / 35.0;
        assert!((out.points[0].p - place(DVec3::new(0.0, 0.0, z))).length() < 1e-12);
    }

    proptest! {
        #[test]
        fn everything_drawn_from_the_scene_is_inside_the_cube(s in arb_state()) {
            let out = transformed(&subject(&crate::theme::LIGHT), s.lens.projection() * s.pose().view());
            prop_assert!(out.is_finite());
            let ok = |p: DVec3| p.abs().max_element() <= 1.0 + 1e-9;
            prop_assert!(out.segments.iter().all(|g| ok(g.a) && ok(g.b)));
            prop_assert!(out.triangles.iter().all(|t| t.p.iter().all(|p| ok(*p))));
            prop_assert!(out.points.iter().all(|p| ok(p.p)));
            let v = ndc_view(&s, DVec2::new(400.0, 450.0));
            prop_assert!(v.list.is_finite());
        }
    }
}
