//! Whole-renderer tests: order, placement, text, robustness, determinism.

use glam::DVec3;
use tiny_skia::{Pixmap, PremultipliedColorU8};

use super::*;
use crate::display::{Align, DisplayList, Marker, Rgba};
use crate::scene::{Panel, View};
use crate::theme;

const RED: Rgba = Rgba::rgb(220, 30, 30);
const BLUE: Rgba = Rgba::rgb(30, 60, 220);
const BG: Rgba = Rgba::rgb(250, 248, 243);

fn view(list: DisplayList, aspect: f64) -> View {
    crate::test_util::view(list, aspect, BG)
}

fn render(list: DisplayList, w: u32, h: u32) -> (Pixmap, View) {
    let v = view(list, f64::from(w) / f64::from(h));
    let panel = Panel { view: v.clone(), rect: Rect::new(0.0, 0.0, f64::from(w), f64::from(h)) };
    (render_panels(&[panel], &theme::LIGHT, w, h, 1.0).unwrap(), v)
}

fn px(p: &Pixmap, x: f64, y: f64) -> PremultipliedColorU8 {
    p.pixel(x.floor() as u32, y.floor() as u32).unwrap()
}

fn is(c: PremultipliedColorU8, want: Rgba) -> bool {
    (c.red(), c.green(), c.blue(), c.alpha()) == (want.r, want.g, want.b, want.a)
}

#[test]
fn near_triangle_covers_far_one_in_either_list_order() {
    let near = [DVec3::new(-1.0, -1.0, 1.0), DVec3::new(1.0, -1.0, 1.0), DVec3::new(0.0, 1.0, 1.0)];
    let far = [DVec3::new(-1.5, -0.5, -1.0), DVec3::new(1.5, -0.5, -1.0), DVec3::new(0.0, 1.5, -1.0)];
    for near_first in [true, false] {
        let mut list = DisplayList::new();
        let mut add = |p, c| list.triangle(p, c);
        if near_first {
            add(near, RED);
            add(far, BLUE);
        } else {
            add(far, BLUE);
            add(near, RED);
        }
        let (p, v) = render(list, 200, 150);
        let at = v.viewport(Rect::new(0.0, 0.0, 200.0, 150.0)).project(DVec3::new(0.0, 0.0, 1.0)).unwrap().px;
        assert!(is(px(&p, at.x, at.y), RED), "near_first = {near_first}: {:?}", px(&p, at.x, at.y));
    }
}

#[test]
fn disc_centre_lands_where_the_viewport_projects_it() {
    let world = DVec3::new(0.7, 0.4, -0.5);
    let mut list = DisplayList::new();
    list.point(world, 6.0, RED, Marker::Disc);
    let (p, v) = render(list, 300, 200);
    let at = v.viewport(Rect::new(0.0, 0.0, 300.0, 200.0)).project(world).unwrap().px;
    assert!(is(px(&p, at.x, at.y), RED));
    // Well outside its radius: background.
    assert!(is(px(&p, at.x + 10.0, at.y), BG));
    // The outline is darker than the fill.
    let edge = px(&p, at.x + 5.6, at.y);
    assert!(edge.red() < RED.r, "{edge:?}");
}

#[test]
fn ring_is_hollow() {
    let mut list = DisplayList::new();
    list.point(DVec3::ZERO, 10.0, BLUE, Marker::Ring);
    let (p, v) = render(list, 100, 100);
    let at = v.viewport(Rect::new(0.0, 0.0, 100.0, 100.0)).project(DVec3::ZERO).unwrap().px;
    let centre = px(&p, at.x, at.y);
    assert!(centre.blue() > 240 && centre.red() > 240, "light inside: {centre:?}");
    assert!(is(px(&p, at.x + 8.5, at.y), BLUE), "coloured ring");
}

fn ink_columns(p: &Pixmap, y0: u32, y1: u32) -> Vec<u32> {
    (0..p.width())
        .filter(|&x| {
            (y0..y1).any(|y| {
                let c = p.pixel(x, y).unwrap();
                c.red() < 128
            })
        })
        .collect()
}

#[test]
fn labels_draw_text_around_their_anchor_and_align() {
    let mut spans = Vec::new();
    for align in [Align::Left, Align::Center, Align::Right] {
        let mut list = DisplayList::new();
        list.label(DVec3::ZERO, "Hxz", 16.0, Rgba::rgb(0, 0, 0), [0.0, 0.0], align);
        let (p, v) = render(list, 200, 100);
        let at = v.viewport(Rect::new(0.0, 0.0, 200.0, 100.0)).project(DVec3::ZERO).unwrap().px;
        let (y0, y1) = (at.y as u32 - 8, at.y as u32 + 8);
        let cols = ink_columns(&p, y0, y1);
        assert!(!cols.is_empty(), "{align:?} draws ink");
        let (first, last) = (*cols.first().unwrap() as f64, *cols.last().unwrap() as f64);
        assert!((first - at.x).abs() < 40.0 && (last - at.x).abs() < 40.0, "{align:?} near the anchor");
        // Nothing far above or below.
        assert!(ink_columns(&p, 0, y0 - 6).is_empty() && ink_columns(&p, y1 + 6, 100).is_empty());
        spans.push((first - at.x, last - at.x));
    }
    let [l, c, r] = [spans[0], spans[1], spans[2]];
    assert!(l.0 >= -1.0 && l.0 < 3.0, "left starts at the anchor: {l:?}");
    assert!(r.1 <= 1.0 && r.1 > -4.0, "right ends at the anchor: {r:?}");
    assert!(c.0 < 0.0 && c.1 > 0.0 && (c.0 + c.1).abs() < 4.0, "centred: {c:?}");
}

#[test]
fn labels_are_on_top_of_geometry() {
    let mut list = DisplayList::new();
    // The label is behind the triangle in depth, yet drawn over it.
    list.label(DVec3::new(0.0, 0.0, -2.0), "M", 30.0, Rgba::rgb(0, 0, 0), [0.0, 0.0], Align::Center);
    list.triangle([DVec3::new(-2.0, -2.0, 1.0), DVec3::new(2.0, -2.0, 1.0), DVec3::new(0.0, 2.0, 1.0)], RED);
    let (p, v) = render(list, 200, 200);
    let at = v.viewport(Rect::new(0.0, 0.0, 200.0, 200.0)).project(DVec3::new(0.0, 0.0, -2.0)).unwrap().px;
    let y = at.y as u32;
    let dark = (0..200).any(|x| {
        let c = p.pixel(x, y).unwrap();
        c.red() < 60 && c.green() < 60
    });
    assert!(dark, "the letter shows over the red face");
}

#[test]
fn quad_has_no_seam_on_its_diagonal() {
    let mut list = DisplayList::new();
    list.quad([DVec3::new(-1.0, -1.0, 0.0), DVec3::new(1.0, -1.0, 0.0), DVec3::new(1.0, 1.0, 0.0), DVec3::new(-1.0, 1.0, 0.0)], BLUE);
    let (p, v) = render(list, 200, 200);
    let vp = v.viewport(Rect::new(0.0, 0.0, 200.0, 200.0));
    for i in 1..20 {
        let t = f64::from(i) / 20.0;
        let at = vp.project(DVec3::new(-1.0, -1.0, 0.0).lerp(DVec3::new(1.0, 1.0, 0.0), t)).unwrap().px;
        assert!(is(px(&p, at.x, at.y), BLUE), "seam at t = {t}: {:?}", px(&p, at.x, at.y));
    }
}

#[test]
fn geometry_and_labels_stay_inside_their_panel() {
    let mut list = DisplayList::new();
    list.segment(DVec3::new(-50.0, 0.0, 0.0), DVec3::new(50.0, 0.0, 0.0), 8.0, RED);
    list.triangle([DVec3::new(-50.0, -50.0, 0.0), DVec3::new(50.0, -50.0, 0.0), DVec3::new(0.0, 50.0, 0.0)], BLUE.with_alpha(80));
    list.label(DVec3::ZERO, "a long label that overflows the panel", 20.0, Rgba::rgb(0, 0, 0), [0.0, 0.0], Align::Center);
    let v = view(list, 1.0);
    let rect = Rect::new(50.0, 50.0, 100.0, 100.0);
    let p = render_panels(&[Panel { view: v, rect }], &theme::LIGHT, 300, 200, 1.0).unwrap();
    for y in 0..200 {
        for x in 0..300 {
            if !(50..150).contains(&x) || !(50..150).contains(&y) {
                assert!(is(p.pixel(x, y).unwrap(), theme::LIGHT.background), "({x}, {y}) outside the panel");
            }
        }
    }
    // The border is drawn.
    assert!(is(p.pixel(50, 100).unwrap(), theme::LIGHT.panel_border));
}

#[test]
fn non_finite_primitives_do_not_panic() {
    let nan = DVec3::new(f64::NAN, 0.0, 0.0);
    let inf = DVec3::new(0.0, f64::INFINITY, 0.0);
    let mut list = DisplayList::new();
    list.segment(nan, DVec3::ZERO, 1.0, RED);
    list.segment(DVec3::ZERO, DVec3::X, f32::NAN, RED);
    list.segment(DVec3::ZERO, DVec3::new(0.0, 0.0, 4.95), 1.0, RED); // ends just at the eye
    list.segment(DVec3::ZERO, DVec3::new(1e300, 1e300, 1e300), 1.0, RED);
    list.triangle([nan, DVec3::X, DVec3::Y], RED);
    list.triangle([DVec3::ZERO, inf, DVec3::Y], RED);
    list.triangle([DVec3::ZERO, DVec3::X, DVec3::X], RED); // degenerate
    list.point(inf, 3.0, RED, Marker::Disc);
    list.point(DVec3::ZERO, f32::INFINITY, RED, Marker::Ring);
    list.point(DVec3::ZERO, -2.0, RED, Marker::Ring);
    list.label(nan, "x", 12.0, RED, [0.0, 0.0], Align::Left);
    list.label(DVec3::ZERO, "x", f32::NAN, RED, [0.0, 0.0], Align::Left);
    list.label(DVec3::ZERO, "x", 1e30, RED, [0.0, 0.0], Align::Left);
    list.label(DVec3::ZERO, "x", 12.0, RED, [f32::INFINITY, 0.0], Align::Left);
    list.label(DVec3::ZERO, "", 12.0, RED, [0.0, 0.0], Align::Left);
    let (p, _) = render(list, 64, 48);
    assert_eq!(p.width(), 64);
    // Bad rectangles and scales draw nothing.
    let v = view(DisplayList::new(), 1.0);
    let mut q = Pixmap::new(8, 8).unwrap();
    render_view(&mut q, &v, Rect::new(0.0, 0.0, 0.0, 0.0), 1.0);
    render_view(&mut q, &v, Rect::new(f64::NAN, 0.0, 4.0, 4.0), 1.0);
    render_view(&mut q, &v, Rect::new(0.0, 0.0, 4.0, 4.0), f32::NAN);
    assert!(q.pixels().iter().all(|c| c.alpha() == 0));
}

#[test]
fn invalid_sizes_and_scales_are_errors() {
    assert_eq!(render_panels(&[], &theme::LIGHT, 0, 0, 1.0).unwrap_err(), RenderError::InvalidSize { width: 0, height: 0 });
    assert!(matches!(render_panels(&[], &theme::LIGHT, 10, 0, 1.0), Err(RenderError::InvalidSize { .. })));
    assert!(matches!(render_panels(&[], &theme::LIGHT, u32::MAX, u32::MAX, 1.0), Err(RenderError::InvalidSize { .. })));
    assert_eq!(render_panels(&[], &theme::LIGHT, 4, 4, 0.0).unwrap_err(), RenderError::InvalidScale(0.0));
    assert!(!RenderError::InvalidSize { width: 0, height: 0 }.to_string().is_empty());
}

#[test]
fn renders_are_byte_identical() {
    let a = encode_png(&demo::render(480, 270, 1.0));
    let b = encode_png(&demo::render(480, 270, 1.0));
    assert_eq!(a, b);
    let (n, _) = diff_image(&decode_png(&a).unwrap(), &decode_png(&b).unwrap());
    assert_eq!(n, 0);
}

#[test]
fn a_floor_reaching_behind_the_camera_is_clipped_not_flipped() {
    // The camera (at distance 5, pitched down) stands on this floor, which goes behind it.
    let mut list = DisplayList::new();
    let e = 20.0;
    list.quad([DVec3::new(-e, -1.0, e), DVec3::new(e, -1.0, e), DVec3::new(e, -1.0, -e), DVec3::new(-e, -1.0, -e)], BLUE);
    let (p, _) = render(list, 160, 120);
    // The bottom rows are floor right up to the picture's edge, the top rows are sky.
    for x in [1, 40, 80, 120, 158] {
        assert!(is(p.pixel(x, 118).unwrap(), BLUE), "floor at ({x}, 118)");
        assert!(is(p.pixel(x, 2).unwrap(), BG), "sky at ({x}, 2)");
    }
}
