//! Where each view goes on a picture, shared by the CLI, the snapshots and (later) the page.
//!
//! Rectangles are computed in CSS pixels and scaled to device pixels at the end, so a 4K
//! render is the 1080p one with every line and letter twice as large.

use glam::DVec2;

use super::card::Card;
use super::sphere::hypersphere_view;
use super::world::{camera_view, world_view};
use super::{Panel, View, ViewKind};
use crate::state::State;
use crate::viewport::Rect;

/// The gap between a panel's edge and the camera inset, CSS px.
const INSET_MARGIN: f64 = 10.0;

/// The rectangles (CSS px) of the views of a `w` x `h` CSS px picture, in drawing order (an
/// inset or overlay comes after the view it sits on). The state's `views=` says which views;
/// the state decides their shape too: the camera has its lens' aspect, and a lesson may show
/// views of its own in a view's place.
///
/// The world and the hypersphere (or the lesson's view in its place) share the picture side by
/// side on a landscape picture and stacked on a portrait one; the camera is an inset of the
/// world when the world is shown, else it takes a share of its own, letterboxed to its lens.
#[must_use]
pub fn layout(w: f64, h: f64, state: &State) -> Vec<(ViewKind, Rect)> {
    let views = state.presentation.views;
    let aspect = state.lens.aspect;
    // The views that take a share of the picture, left to right (top to bottom).
    let mut shares = Vec::new();
    let world_shown = views.contains(ViewKind::World);
    if world_shown {
        shares.push(ViewKind::World);
    }
    if views.contains(ViewKind::Camera) && !world_shown {
        shares.push(ViewKind::Camera);
    }
    if views.contains(ViewKind::Hypersphere) {
        // The camera-matrices lesson shows where the scene lands in NDC instead of S³.
        shares.push(state.lesson.map_or(ViewKind::Hypersphere, |l| l.sphere_view()));
    }
    let cells = split(Rect::new(0.0, 0.0, w, h), shares.len());
    let mut out = Vec::new();
    let mut world = None;
    for (kind, cell) in shares.into_iter().zip(cells) {
        match kind {
            ViewKind::Camera => out.extend(cameras(cell, aspect, state, false)),
            ViewKind::World => {
                world = Some(cell);
                out.push((kind, cell));
            }
            _ => out.push((kind, cell)),
        }
    }
    if let Some(world) = world {
        if views.contains(ViewKind::Camera) {
            out.extend(cameras(world, aspect, state, true));
        }
        // The arcball lesson's ball lies on the world view, drawn last (over the inset too: the
        // drag uses the whole ball, wherever the inset is).
        if let Some(overlay) = state.lesson.and_then(|l| l.world_overlay()) {
            out.push((overlay, world));
        }
    }
    out
}

/// `n` equal shares of `frame`, side by side when it is landscape, else stacked (rounded to
/// whole CSS px, the last share taking the remainder).
#[must_use]
pub fn split(frame: Rect, n: usize) -> Vec<Rect> {
    let n = n.max(1);
    let landscape = frame.w >= frame.h;
    let side = if landscape { frame.w } else { frame.h };
    let step = (side / n as f64).round();
    (0..n)
        .map(|i| {
            let a = step * i as f64;
            let len = if i + 1 == n { side - a } else { step };
            if landscape { Rect::new(frame.x + a, frame.y, len, frame.h) } else { Rect::new(frame.x, frame.y + a, frame.w, len) }
        })
        .collect()
}

/// The camera's picture in `cell`: an inset at the bottom left of the world, or the whole cell
/// letterboxed; a lesson may show cameras of its own instead (the q and −q lesson's two), and a
/// `reach` exercise shows its target's picture beside the camera's.
fn cameras(cell: Rect, aspect: f64, state: &State, inset: bool) -> Vec<(ViewKind, Rect)> {
    if let Some(own) = state.lesson.and_then(|l| l.cameras(cell, aspect, inset)) {
        return own;
    }
    if super::exercise::has_target(state) {
        return two_cameras(cell, aspect, inset, ViewKind::Target);
    }
    if inset {
        let inset_w = (0.36 * cell.w).min(0.42 * cell.h * aspect);
        let inset_h = inset_w / aspect;
        vec![(ViewKind::Camera, Rect::new(cell.x + INSET_MARGIN, cell.y + cell.h - inset_h - INSET_MARGIN, inset_w, inset_h))]
    } else {
        vec![(ViewKind::Camera, cell.fit_aspect(aspect))]
    }
}

/// Two camera insets side by side at the bottom left of the world view (the same size, in the
/// lens' aspect, at most half the view's width each).
#[must_use]
pub fn two_insets(world: Rect, aspect: f64) -> (Rect, Rect) {
    let w = (0.5 * (world.w - 3.0 * INSET_MARGIN)).min(0.36 * world.h * aspect).max(1.0);
    let h = w / aspect;
    let y = world.y + world.h - h - INSET_MARGIN;
    (Rect::new(world.x + INSET_MARGIN, y, w, h), Rect::new(world.x + 2.0 * INSET_MARGIN + w, y, w, h))
}

/// The camera and a second camera view (`second`: the q and −q lesson's −q, a `reach`
/// exercise's target): insets of the world side by side, or halves of `cell` each letterboxed
/// to the lens.
#[must_use]
pub fn two_cameras(cell: Rect, aspect: f64, inset: bool, second: ViewKind) -> Vec<(ViewKind, Rect)> {
    let (first, other) = if inset {
        two_insets(cell, aspect)
    } else {
        let halves = split(cell, 2);
        (halves[0].fit_aspect(aspect), halves[1].fit_aspect(aspect))
    };
    vec![(ViewKind::Camera, first), (second, other)]
}

/// The view of `kind` for a rectangle of `size` CSS px.
#[must_use]
pub fn build(state: &State, kind: ViewKind, size: DVec2) -> View {
    if let Some(view) = state.lesson.and_then(|l| l.view(state, kind, size)) {
        return view;
    }
    match kind {
        ViewKind::World => world_view(state, size),
        ViewKind::Hypersphere => hypersphere_view(state, size),
        // The views only a lesson builds (its hook above), were one asked for outside it.
        ViewKind::Target => super::exercise::target_view(state),
        // A card is made from its words, not the state (`card::band`); no layout asks for one.
        ViewKind::Camera | ViewKind::CameraMinus | ViewKind::Ndc | ViewKind::Ball | ViewKind::Card => camera_view(state),
    }
}

/// The views of `state` on a `w` x `h` CSS px frame, in drawing order: laid out, built, and each
/// caption fitted to the room the views drawn over it and the `reserved` rectangles (the page's
/// own buttons, CSS px) leave it. Both renderers draw exactly these.
#[must_use]
pub fn frame(state: &State, w: f64, h: f64, reserved: &[Rect]) -> Vec<Panel> {
    let placed = layout(w, h, state);
    let mut panels: Vec<Panel> = placed.iter().map(|&(kind, rect)| Panel { view: build(state, kind, DVec2::new(rect.w, rect.h)), rect }).collect();
    for i in 0..panels.len() {
        // What is drawn over this view: the opaque views after it (a transparent overlay such as
        // the arcball lesson's ball hides nothing) and the page's buttons.
        let over: Vec<Rect> = panels[i + 1..]
            .iter()
            .filter(|p| p.view.background.a > 0 && p.rect.intersects(&panels[i].rect))
            .map(|p| p.rect)
            .chain(reserved.iter().copied())
            .collect();
        let view = &mut panels[i].view;
        view.caption = super::caption::fit(&view.caption, view.caption_corner, placed[i].1, &over);
    }
    panels
}

/// Every panel of a `width` x `height` device-pixel picture at `scale` device px per CSS px
/// (the CLI's, the page's saved and the snapshots' pictures: nothing reserved): the views, and
/// below them the exercise's `card` when the state has one (`exercises::card` says it).
#[must_use]
pub fn panels(state: &State, card: Option<&Card>, width: u32, height: u32, scale: f64) -> Vec<Panel> {
    let (w, h) = (f64::from(width) / scale, f64::from(height) / scale);
    let (views_h, card) = card.map_or((h, None), |c| super::card::band(c, state.presentation.theme.palette(), w, h));
    frame(state, w, views_h, &[]).into_iter().chain(card).map(|p| Panel { rect: p.rect.scaled(scale), ..p }).collect()
}

/// The device px per CSS px the CLI and the snapshots use for a picture: 1 per 540 px of its
/// shorter side (at least 1), so 1920x1080 draws like a 960x540 CSS px page on a 2x screen.
#[must_use]
pub fn default_scale(width: u32, height: u32) -> f64 {
    (f64::from(width.min(height)) / 540.0).max(1.0)
}

/// The device px per CSS px a picture of `state` is drawn at: the picture's own `base` times
/// the state's `scale=` (which makes text, lines and markers larger, like a zoom of a page).
#[must_use]
pub fn pixel_scale(state: &State, base: f64) -> f64 {
    base * state.presentation.scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_puts_world_and_sphere_side_by_side_with_the_inset_inside_the_world() {
        let s = State::default();
        let l = layout(960.0, 540.0, &s);
        assert_eq!(l[0], (ViewKind::World, Rect::new(0.0, 0.0, 480.0, 540.0)));
        assert_eq!(l[1], (ViewKind::Hypersphere, Rect::new(480.0, 0.0, 480.0, 540.0)));
        let (kind, inset) = l[2];
        assert_eq!(kind, ViewKind::Camera);
        assert!((inset.aspect() - 1.5).abs() < 1e-12);
        assert!(inset.x >= 0.0 && inset.x + inset.w <= 480.0 && inset.y + inset.h <= 540.0);
        let tall = layout(400.0, 800.0, &s);
        assert_eq!(tall[1].1, Rect::new(0.0, 400.0, 400.0, 400.0));
        let matrices = State::parse("lesson=matrices").unwrap().state;
        assert_eq!(layout(960.0, 540.0, &matrices)[1], (ViewKind::Ndc, l[1].1));
    }

    #[test]
    fn camera_is_letterboxed_to_the_lens() {
        let l = layout(1000.0, 500.0, &State::parse("views=camera").unwrap().state);
        assert_eq!(l, [(ViewKind::Camera, Rect::new(125.0, 0.0, 750.0, 500.0))]);
    }

    fn with_views(s: &str, views: &str) -> State {
        let mut st = State::parse(s).unwrap().state;
        st.presentation.views = crate::presentation::Views::parse(views).unwrap();
        st
    }

    const SIZES: [(f64, f64); 5] = [(800.0, 450.0), (640.0, 360.0), (480.0, 270.0), (960.0, 540.0), (400.0, 800.0)];

    #[test]
    fn every_set_of_views_fills_the_frame() {
        for bits in 1..8u8 {
            let v = crate::presentation::Views::from_bits(bits);
            for lesson in ["", "lesson=doublecover", "lesson=matrices", "lesson=arcball"] {
                let s = with_views(lesson, &v.name());
                for (w, h) in SIZES {
                    let frame = Rect::new(0.0, 0.0, w, h);
                    let l = layout(w, h, &s);
                    for (kind, r) in &l {
                        assert!(r.x >= 0.0 && r.y >= 0.0 && r.x + r.w <= w + 1e-9 && r.y + r.h <= h + 1e-9, "{kind:?} {r:?} outside {w}x{h}");
                        assert!(r.w > 0.0 && r.h > 0.0);
                    }
                    // Each place of the set is drawn (by a view of its own or a lesson's in it), no other.
                    for place in crate::presentation::Views::KINDS {
                        assert_eq!(l.iter().any(|(kind, _)| kind.place() == place), v.contains(place), "{} {place:?}", v.name());
                    }
                    // The shares (the world and the hypersphere) tile the frame, unless the camera
                    // takes a share of its own, letterboxed to its lens.
                    let shares: f64 =
                        l.iter().filter(|(k, _)| matches!(k, ViewKind::World | ViewKind::Hypersphere | ViewKind::Ndc)).map(|(_, r)| r.area()).sum();
                    if v.contains(ViewKind::World) || !v.contains(ViewKind::Camera) {
                        assert!((shares - frame.area()).abs() < 1e-6, "{} at {w}x{h}: {shares}", v.name());
                    }
                    for (k, r) in &l {
                        if matches!(k, ViewKind::Camera | ViewKind::CameraMinus) {
                            assert!((r.aspect() - s.lens.aspect).abs() < 1e-9, "{k:?} keeps the lens' aspect");
                        }
                    }
                }
            }
        }
    }

    /// The box a caption line takes on its view (CSS px).
    fn line_box(p: &Panel, i: usize) -> Rect {
        let n = p.view.caption.len();
        let at = super::super::caption::line_anchor(p.view.caption_corner, p.rect, n, i, 1.0);
        let half = 0.5 * f64::from(super::super::caption::LINE);
        let w = crate::font::text_width(&p.view.caption[i], f64::from(super::super::caption::EM));
        Rect::new(at.x, at.y - half, w, 2.0 * half)
    }

    #[test]
    fn captions_fit_their_views_and_clear_each_other_and_the_insets_at_every_size() {
        let states: Vec<String> = std::iter::once("").chain(crate::lessons::key_states().map(|(_, _, s)| s)).map(str::to_owned).collect();
        let corner = Rect::new(800.0 - 150.0, 0.0, 150.0, 32.0);
        for text in &states {
            let s = State::parse(text).unwrap().state;
            for (w, h) in SIZES {
                let reserved = [Rect::new(w - corner.w, 0.0, corner.w, corner.h)];
                let panels = frame(&s, w, h, &reserved);
                let mut boxes: Vec<(usize, Rect)> = Vec::new();
                for (i, p) in panels.iter().enumerate() {
                    for line in 0..p.view.caption.len() {
                        let b = line_box(p, line);
                        assert!(
                            b.x + b.w <= p.rect.x + p.rect.w && b.y >= p.rect.y && b.y + b.h <= p.rect.y + p.rect.h,
                            "'{text}' at {w}x{h}: {:?} line '{}' leaves its view",
                            p.view.kind,
                            p.view.caption[line]
                        );
                        for later in &panels[i + 1..] {
                            if later.view.background.a > 0 && later.rect.intersects(&p.rect) {
                                assert!(!b.intersects(&later.rect), "'{text}' at {w}x{h}: '{}' under {:?}", p.view.caption[line], later.view.kind);
                            }
                        }
                        assert!(!b.intersects(&reserved[0]), "'{text}' at {w}x{h}: '{}' under the corner button", p.view.caption[line]);
                        boxes.push((i, b));
                    }
                }
                for (i, a) in &boxes {
                    for (j, b) in &boxes {
                        assert!(i == j || !a.intersects(b), "'{text}' at {w}x{h}: captions overlap");
                    }
                }
                // The titles stay (a view that shows anything says what it is) where there is room.
                if w >= 640.0 {
                    for p in panels.iter().filter(|p| p.view.kind != ViewKind::Ball) {
                        assert!(!p.view.caption.is_empty(), "'{text}' at {w}x{h}: {:?} lost its title", p.view.kind);
                    }
                }
            }
        }
    }
}
