//! A hand-built demo scene for looking at the renderer and timing it (test-only).
//!
//! `cargo test --release -p hypercam-core raster::demo -- --ignored --nocapture` writes
//! `/tmp/raster-demo.png` (960x540) and `/tmp/raster-demo-4k.png` (3840x2160, scale 4) and
//! prints the render times.

use std::f64::consts::{PI, TAU};
use std::time::Instant;

use glam::{DQuat, DVec3};
use tiny_skia::Pixmap;

use super::{encode_png, render_panels};
use crate::camera::{Pose, perspective_gl};
use crate::display::{Align, DisplayList, Marker, Rgba};
use crate::scene::{Panel, View, ViewKind};
use crate::theme;
use crate::viewport::Rect;

/// The camera of the main panel.
fn pose() -> Pose {
    let q = DQuat::from_rotation_y(35f64.to_radians()) * DQuat::from_rotation_x(-25f64.to_radians());
    Pose::orbit(DVec3::new(0.5, 0.0, -0.5), q, 7.0)
}

/// A ground grid, a cube of coloured faces, axes with labels, a disc and a ring, a
/// translucent wireframe sphere (for a few thousand primitives), a segment that passes
/// behind the camera, and the labels of the lecture.
pub(super) fn list() -> DisplayList {
    let mut l = DisplayList::new();
    // Ground grid at y = -0.5, every 0.25, major lines every 1.
    let (n, step, y) = (16, 0.25, -0.5);
    for i in -n..=n {
        let v = f64::from(i) * step;
        let (w, c) = if i % 4 == 0 { (1.2, theme::LIGHT.grid_major) } else { (0.8, theme::LIGHT.grid) };
        let e = f64::from(n) * step;
        l.segment(DVec3::new(v, y, -e), DVec3::new(v, y, e), w, c);
        l.segment(DVec3::new(-e, y, v), DVec3::new(e, y, v), w, c);
    }
    // A unit cube around the origin, each face a quad (two triangles).
    let h = 0.5;
    let corner = |x: f64, y: f64, z: f64| DVec3::new(x * h, y * h, z * h);
    let faces = [
        ([corner(1., -1., -1.), corner(1., 1., -1.), corner(1., 1., 1.), corner(1., -1., 1.)], Rgba::rgb(0xe8, 0x8a, 0x8a)),
        ([corner(-1., -1., 1.), corner(-1., 1., 1.), corner(-1., 1., -1.), corner(-1., -1., -1.)], Rgba::rgb(0xc0, 0x60, 0x60)),
        ([corner(-1., 1., -1.), corner(-1., 1., 1.), corner(1., 1., 1.), corner(1., 1., -1.)], Rgba::rgb(0x8c, 0xd0, 0x8c)),
        ([corner(-1., -1., -1.), corner(1., -1., -1.), corner(1., -1., 1.), corner(-1., -1., 1.)], Rgba::rgb(0x5a, 0x9a, 0x5a)),
        ([corner(-1., -1., 1.), corner(1., -1., 1.), corner(1., 1., 1.), corner(-1., 1., 1.)], Rgba::rgb(0x8a, 0xb0, 0xe8)),
        ([corner(1., -1., -1.), corner(-1., -1., -1.), corner(-1., 1., -1.), corner(1., 1., -1.)], Rgba::rgb(0x50, 0x78, 0xb8)),
    ];
    for (quad, c) in faces {
        l.quad(quad, c);
    }
    // Axes from the cube's centre: inside the cube they are hidden, outside they show.
    for (dir, c, name) in [(DVec3::X, theme::LIGHT.x, "X"), (DVec3::Y, theme::LIGHT.y, "Y"), (DVec3::Z, theme::LIGHT.z, "Z")] {
        l.segment(DVec3::ZERO, dir * 2.0, 3.0, c);
        l.label(dir * 2.0, name, 18.0, c, [8.0, -8.0], Align::Left);
    }
    // A translucent sphere mesh with a wireframe, to the side.
    let centre = DVec3::new(2.2, 0.6, -1.8);
    let (rings, sectors) = (16, 32);
    let at = |i: usize, j: usize| {
        let (t, p) = (PI * i as f64 / rings as f64, TAU * j as f64 / sectors as f64);
        centre + 0.9 * DVec3::new(t.sin() * p.cos(), t.cos(), t.sin() * p.sin())
    };
    for i in 0..rings {
        for j in 0..sectors {
            l.quad([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)], theme::LIGHT.shell_90.with_alpha(70));
            l.segment(at(i, j), at(i + 1, j), 0.6, theme::LIGHT.shell_180.with_alpha(90));
            l.segment(at(i, j), at(i, j + 1), 0.6, theme::LIGHT.shell_180.with_alpha(90));
        }
    }
    // q on the sphere and its antipode.
    l.point(centre + 0.9 * DVec3::new(0.5, 0.6, 0.62).normalize(), 7.0, theme::LIGHT.q, Marker::Disc);
    l.point(centre - 0.9 * DVec3::new(0.5, 0.6, 0.62).normalize(), 7.0, theme::LIGHT.antipode, Marker::Ring);
    l.point(DVec3::new(-1.5, 1.2, 1.0), 6.0, theme::LIGHT.key_a, Marker::Disc);
    l.point(DVec3::new(-1.0, 1.2, 1.0), 6.0, theme::LIGHT.key_b, Marker::Ring);
    // A line from the scene to behind the camera: clipped at the near plane.
    let p = pose();
    l.segment(DVec3::new(-1.0, -0.5, 1.0), p.eye + p.axes()[2] * 2.0 + p.axes()[0] * 0.5, 2.0, theme::LIGHT.camera);
    // The lecture's labels.
    l.label(DVec3::new(0.0, 1.6, 0.0), "q = [0.7071, 0, 0.7071, 0]  θ = 90°", 16.0, theme::LIGHT.text, [0.0, 0.0], Align::Center);
    l.label(centre + DVec3::new(0.0, -1.0, 0.0), "|s| = tan(θ/4)\nshell of 90°", 13.0, theme::LIGHT.text_muted, [0.0, 12.0], Align::Center);
    l.label(DVec3::new(-1.5, 1.2, 1.0), "A ● / B ○", 13.0, theme::LIGHT.text, [-14.0, 0.0], Align::Right);
    l
}

/// The demo as the app lays it out: the world view, and an inset from another camera.
pub(super) fn render(width: u32, height: u32, scale: f32) -> Pixmap {
    let (w, h) = (f64::from(width), f64::from(height));
    let aspect = w / h;
    let main = View {
        kind: ViewKind::World,
        list: list(),
        view: pose().view(),
        projection: perspective_gl(45f64.to_radians(), aspect, 0.1, 100.0),
        background: theme::LIGHT.background,
        palette: &theme::LIGHT,
        caption: Vec::new(),
        caption_corner: crate::scene::Corner::TopLeft,
    };
    let inset_rect = Rect::new((w * 0.68).round(), (h * 0.62).round(), (w * 0.3).round(), (h * 0.34).round());
    let inset_pose = Pose::orbit(DVec3::ZERO, DQuat::from_rotation_y(-0.6) * DQuat::from_rotation_x(-0.5), 4.0);
    let inset = View {
        kind: ViewKind::Camera,
        list: list(),
        view: inset_pose.view(),
        projection: perspective_gl(60f64.to_radians(), inset_rect.aspect(), 0.1, 100.0),
        background: theme::LIGHT.camera_background,
        palette: &theme::LIGHT,
        caption: Vec::new(),
        caption_corner: crate::scene::Corner::TopLeft,
    };
    let panels = [Panel { view: main, rect: Rect::new(0.0, 0.0, w, h) }, Panel { view: inset, rect: inset_rect }];
    render_panels(&panels, &theme::LIGHT, width, height, scale).expect("a valid size")
}

/// `p` scaled up `k` times with nearest-neighbour sampling, to look at single pixels.
fn magnified(p: &Pixmap, k: u32) -> Pixmap {
    let mut out = Pixmap::new(p.width() * k, p.height() * k).unwrap();
    let w = out.width();
    for (i, c) in out.pixels_mut().iter_mut().enumerate() {
        let (x, y) = (i as u32 % w / k, i as u32 / w / k);
        *c = p.pixel(x, y).unwrap();
    }
    out
}

#[test]
#[ignore = "writes PNGs to /tmp and prints timings; run with --ignored --nocapture"]
fn demo_pictures() {
    println!("primitives per view: {}", list().len());
    for (name, w, h, scale) in [("/tmp/raster-demo.png", 960, 540, 1.0), ("/tmp/raster-demo-4k.png", 3840, 2160, 4.0)] {
        let t = Instant::now();
        let p = render(w, h, scale);
        let render_ms = t.elapsed().as_secs_f64() * 1e3;
        let t = Instant::now();
        let png = encode_png(&p);
        let encode_ms = t.elapsed().as_secs_f64() * 1e3;
        std::fs::write(name, &png).unwrap();
        if scale == 1.0 {
            for (i, (x, y, cw, ch)) in [(40, 330, 200, 110), (380, 260, 160, 110)].into_iter().enumerate() {
                let crop = p.clone_rect(tiny_skia::IntRect::from_xywh(x, y, cw, ch).unwrap()).unwrap();
                std::fs::write(format!("/tmp/raster-demo-crop{i}.png"), encode_png(&magnified(&crop, 6))).unwrap();
            }
        }
        if scale > 1.0 {
            // Crops at full resolution, to look at anti-aliasing, seams and text closely.
            for (i, (x, y, cw, ch)) in [
                (2300, 350, 1200, 900),
                (900, 300, 1400, 700),
                (2600, 1330, 1240, 800),
                (1200, 700, 1000, 800),
                (1590, 1330, 200, 120),
                (1620, 1040, 120, 90),
            ]
            .into_iter()
            .enumerate()
            {
                let mut crop = p.clone_rect(tiny_skia::IntRect::from_xywh(x, y, cw, ch).unwrap()).unwrap();
                if cw < 400 {
                    crop = magnified(&crop, 6);
                }
                std::fs::write(format!("/tmp/raster-demo-4k-crop{i}.png"), encode_png(&crop)).unwrap();
            }
        }
        println!("{name}: {w}x{h} render {render_ms:.1} ms (2 panels), PNG encode {encode_ms:.1} ms, {} bytes", png.len());
    }
}
