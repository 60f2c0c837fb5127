//! The SVG against the walk: one element a shape or text, escaped text, errors, determinism.

use glam::DVec3;
use proptest::prelude::*;

use super::*;
use crate::display::{Align, DisplayList, Marker, Rgba};
use crate::draw::Shape;
use crate::draw::items::sorted_items;
use crate::draw::text;
use crate::scene::View;
use crate::test_util::state;
use crate::theme::{self, Theme};
use crate::viewport::Rect;

/// How many elements `svg` has of each kind: lines, paths, circles, texts, panels.
fn counts(svg: &str) -> [usize; 5] {
    ["<line ", "<path ", "<circle ", "<text", "<clipPath "].map(|tag| svg.matches(tag).count())
}

/// The same counts from the walk itself: the shapes `items` sorts and the texts `text` lays out.
fn walked(panels: &[Panel], width: u32, height: u32, scale: f32) -> [usize; 5] {
    let mut n = [0; 5];
    for p in panels {
        if crate::draw::PixelRect::of(p.rect, width, height).is_none() {
            continue;
        }
        n[4] += 1;
        let vp = p.view.viewport(p.rect);
        for item in sorted_items(&p.view.list, &vp, p.view.palette, f64::from(scale)) {
            n[match item.shape {
                Shape::Line { .. } => 0,
                Shape::Fill { .. } => 1,
                Shape::Circle { .. } => 2,
            }] += 1;
        }
        let labels = p.view.list.labels.iter().filter_map(|l| text::label(l, &vp, scale, p.view.background));
        let caption = text::caption(&p.view.caption, p.view.caption_corner, p.rect, scale, p.view.palette, p.view.background);
        n[3] += labels.chain(caption).filter(|t| t.lines.iter().any(|l| !l.text.is_empty())).count();
    }
    n
}

fn themed(text: &str, theme: Theme) -> State {
    let mut s = state(text);
    s.presentation.theme = theme;
    s
}

#[test]
fn every_shape_and_text_of_the_walk_is_one_element() {
    let states = std::iter::once("").chain(crate::lessons::key_states().map(|(_, _, s)| s));
    for text in states {
        for theme in [Theme::Light, Theme::Dark, Theme::Contrast] {
            let s = themed(text, theme);
            let (panels, _, scale) = draw::state_panels(&s, None, 800, 450, None);
            let svg = render_svg(&s, None, 800, 450, None).unwrap();
            assert_eq!(counts(&svg), walked(&panels, 800, 450, scale), "'{text}' in {}", theme.name());
        }
    }
}

fn plain_view(list: DisplayList, caption: Vec<String>) -> View {
    View { caption, ..crate::test_util::view(list, 2.0, theme::LIGHT.background) }
}

#[test]
fn a_plain_list_is_one_element_a_primitive_and_its_text_is_escaped() {
    let red = Rgba::rgb(200, 20, 20);
    let mut list = DisplayList::new();
    // Thin lines (never split), triangles without a common edge, a disc and a ring.
    list.segment(DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0), 1.0, red);
    list.segment(DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.0, 1.0, 0.0), 1.0, red.with_alpha(128));
    list.segment(DVec3::ZERO, DVec3::ZERO, 2.0, red);
    list.triangle([DVec3::new(-1.0, 0.0, 0.0), DVec3::new(-0.5, 0.0, 0.0), DVec3::new(-0.7, 0.5, 0.0)], red);
    list.triangle([DVec3::new(1.0, 0.0, 0.0), DVec3::new(0.5, 0.0, 0.0), DVec3::new(0.7, 0.5, 0.0)], red);
    list.point(DVec3::new(0.3, 0.3, 0.0), 5.0, red, Marker::Disc);
    list.point(DVec3::new(-0.3, 0.3, 0.0), 5.0, red, Marker::Ring);
    list.label(DVec3::ZERO, "a < b && c > \"d\"", 14.0, red, [0.0, 0.0], Align::Center);
    list.label(DVec3::Y, "θ ≤ 90°\n|s| = tan(θ/4)", 14.0, red, [4.0, 0.0], Align::Left);
    list.label(DVec3::Y, "", 14.0, red, [0.0, 0.0], Align::Left);
    let view = plain_view(list, vec!["Title".to_owned(), "q = [1, 0, 0, 0]".to_owned()]);
    let panels = [Panel { view, rect: Rect::new(0.0, 0.0, 400.0, 200.0) }];
    let svg = render_panels(&panels, &theme::LIGHT, 400, 200, 1.0).unwrap();
    // The zero-length segment is the dot it stands for: a circle.
    assert_eq!(counts(&svg), [2, 2, 3, 4, 1], "{svg}");
    assert_eq!(svg.matches("<tspan ").count(), 2, "a line a tspan");
    assert!(svg.contains(">a &lt; b &amp;&amp; c &gt; &quot;d&quot;</text>"), "{svg}");
    assert!(svg.contains(">θ ≤ 90°</tspan><tspan ") && svg.contains(">|s| = tan(θ/4)</tspan></text>"), "{svg}");
    assert!(svg.contains(" stroke-opacity=\"0.502\""), "a translucent line: {svg}");
    assert_eq!(svg.matches("font-size=\"13.5\"").count(), 2, "the caption lines");
}

#[test]
fn the_file_is_deterministic_and_self_contained() {
    let s = state("lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=dark");
    let a = render_svg(&s, None, 960, 540, None).unwrap();
    assert_eq!(a, render_svg(&s, None, 960, 540, None).unwrap());
    assert!(a.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"960\" height=\"540\""));
    assert!(a.contains("@font-face{font-family:HypercamSans;src:url(data:font/ttf;base64,AAEAAA"), "the TTF, embedded");
    assert!(a.contains(&format!("fill=\"{}\"", xml::Hex(theme::DARK.background))), "the theme's background");
    // No number in an exponent form or not finite (outside the font's base64).
    let start = a.find("base64,").unwrap();
    let rest = &a[start + a[start..].find(')').unwrap()..];
    assert!(!rest.contains("NaN") && !rest.contains("inf"));
    let mut values = rest.split("=\"").skip(1).filter_map(|v| v.split('"').next()).filter(|v| !v.starts_with('#'));
    let exponent = values.any(|v| v.as_bytes().windows(2).any(|w| w[0].is_ascii_digit() && w[1] == b'e'));
    assert!(!exponent, "a number in exponent form");
}

#[test]
fn impossible_sizes_and_scales_are_errors() {
    let s = state("");
    assert_eq!(render_svg(&s, None, 0, 10, None).unwrap_err(), RenderError::InvalidSize { width: 0, height: 10 });
    assert_eq!(render_panels(&[], &theme::LIGHT, 10, 10, f32::NAN).unwrap_err().to_string(), RenderError::InvalidScale(f32::NAN).to_string());
    assert!(render_panels(&[], &theme::LIGHT, 10, 10, 1.0).unwrap().ends_with("</svg>\n"));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn any_state_is_an_svg(s in crate::state::tests::arb_state(), w in 16u32..1200, h in 16u32..1200) {
        let svg = render_svg(&s, None, w, h, None).unwrap();
        prop_assert!(svg.ends_with("</svg>\n"));
        prop_assert!(!svg.contains("NaN") && !svg.contains("inf"));
    }
}
