//! The SVG writer (`hypercam render -o out.svg`): every snapshot state makes well-formed XML
//! whose texts are the scene's, escaped; a few are compared as text with their committed
//! goldens `tests/snapshots/FOLDER/NAME.svg`. The writer's output is deterministic (2 decimals, the
//! shared walk's total order), so the comparison is exact: `UPDATE_SNAPSHOTS=1 cargo test -p
//! hypercam-tests` rewrites them, a mismatch writes `NAME.new.svg` beside the golden and fails.
//! That the SVG draws the PNG's picture is checked in Chromium (`tests/e2e/export/svg.test.mjs`).
//!
//! The goldens leave out the embedded font's base64 (56 KB, the same in every file): it is
//! checked once, decoded, against the font itself.

use std::path::PathBuf;

use hypercam_core::camera::{Pose, perspective_gl};
use hypercam_core::display::{Align, DisplayList, Rgba};
use hypercam_core::scene::{self, Corner, Panel, View, ViewKind};
use hypercam_core::state::State;
use hypercam_core::theme::{LIGHT, Theme};
use hypercam_core::viewport::Rect;
use hypercam_core::{font, svg};
use hypercam_tests::xml::{self, Element};
use hypercam_tests::{MAX_GOLDEN_BYTES, SIZE, SVG_GOLDENS, golden_files, snapshots, snapshots_dir};

const FONT_START: &str = "src:url(data:font/ttf;base64,";

fn dir() -> PathBuf {
    snapshots_dir()
}

fn parse(text: &str) -> State {
    State::parse(text).unwrap_or_else(|e| panic!("{text}: {e}")).state
}

fn render(state: &State) -> String {
    let (w, h) = SIZE;
    let card = hypercam_core::exercises::card::of(state).expect("an exercise that can be posed");
    svg::render_svg(state, card.as_ref(), w, h, None).expect("render")
}

/// `svg` without the embedded font's data, and that data.
fn split_font(svg: &str) -> (String, &str) {
    let start = svg.find(FONT_START).expect("an embedded font") + FONT_START.len();
    let len = svg[start..].find(')').expect("the end of the font's URL");
    (format!("{}{}", &svg[..start], &svg[start + len..]), &svg[start..start + len])
}

fn base64_decode(s: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let mut out = Vec::new();
    for chunk in s.as_bytes().chunks(4) {
        let n = chunk.iter().filter(|&&c| c != b'=').enumerate().fold(0u32, |n, (i, &c)| n | u32::from(value(c)) << (18 - 6 * i));
        let bytes = chunk.iter().filter(|&&c| c != b'=').count() - 1;
        out.extend_from_slice(&n.to_be_bytes()[1..=bytes]);
    }
    out
}

#[test]
fn svg_goldens_match() {
    let update = std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v == "1");
    let mut failures = Vec::new();
    for s in snapshots().iter().filter(|s| SVG_GOLDENS.contains(&s.name.as_str())) {
        let golden_path = dir().join(format!("{}.svg", s.name));
        let new_path = dir().join(format!("{}.new.svg", s.name));
        let _ = std::fs::remove_file(&new_path);
        let svg = render(&parse(s.state));
        let (text, font_data) = split_font(&svg);
        assert_eq!(base64_decode(font_data), font::SANS, "{}: the embedded font is the demo's", s.name);
        assert!(text.len() <= MAX_GOLDEN_BYTES, "{}.svg is {} bytes (budget {MAX_GOLDEN_BYTES})", s.name, text.len());
        if update {
            std::fs::write(&golden_path, &text).expect("write golden");
            continue;
        }
        let Ok(golden) = std::fs::read_to_string(&golden_path) else {
            std::fs::write(&new_path, &text).expect("write .new.svg");
            failures.push(format!("{}: no golden (run with UPDATE_SNAPSHOTS=1 to create it)", s.name));
            continue;
        };
        if golden != text {
            std::fs::write(&new_path, &text).expect("write .new.svg");
            let line = golden.lines().zip(text.lines()).position(|(a, b)| a != b).map_or(golden.lines().count().min(text.lines().count()), |i| i) + 1;
            failures.push(format!("{}: differs from line {line} (see {}; UPDATE_SNAPSHOTS=1 to accept)", s.name, new_path.display()));
        }
    }
    assert!(failures.is_empty(), "SVG golden mismatches:\n  {}", failures.join("\n  "));
}

#[test]
fn every_svg_golden_belongs_to_a_snapshot() {
    assert!(SVG_GOLDENS.iter().all(|g| snapshots().iter().any(|s| s.name == *g)), "{SVG_GOLDENS:?}");
    for stem in golden_files("svg").into_iter().filter(|g| !g.ends_with(".new")) {
        assert!(SVG_GOLDENS.contains(&stem.as_str()), "tests/snapshots/{stem}.svg is not in SVG_GOLDENS: remove it");
    }
}

/// The texts an SVG shows, one string a `<text>` (its tspans' lines joined by newlines).
fn texts(elements: &[Element]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for e in elements {
        match e.name.as_str() {
            "text" => out.push(e.text.clone()),
            "tspan" => {
                let last = out.last_mut().expect("a tspan inside a text");
                if !last.is_empty() {
                    last.push('\n');
                }
                last.push_str(&e.text);
            }
            _ => {}
        }
    }
    out
}

#[test]
fn every_state_in_every_theme_is_well_formed_and_shows_its_scenes_texts() {
    let (w, h) = SIZE;
    for s in snapshots() {
        for theme in [Theme::Light, Theme::Dark, Theme::Contrast] {
            let mut state = parse(s.state);
            state.presentation.theme = theme;
            let svg = render(&state);
            let elements = xml::parse(&svg).unwrap_or_else(|e| panic!("{} in {}: {e}", s.name, theme.name()));
            assert_eq!(elements[0].name, "svg");
            // Every shape is inside a panel's clipped group, every tspan in a text.
            for e in &elements {
                if matches!(e.name.as_str(), "line" | "path" | "circle" | "text") {
                    assert_eq!(e.parents, ["svg", "g"], "{} {}", s.name, e.name);
                }
            }
            // Each text is one of the scene's labels or caption lines, not more texts than those.
            let card = hypercam_core::exercises::card::of(&state).expect("posed");
            let panels = scene::panels(&state, card.as_ref(), w, h, scene::pixel_scale(&state, scene::default_scale(w, h)));
            let mut wanted: Vec<String> =
                panels.iter().flat_map(|p| p.view.list.labels.iter().map(|l| l.text.clone()).chain(p.view.caption.iter().cloned())).collect();
            for t in texts(&elements) {
                let i = wanted.iter().position(|w| *w == t).unwrap_or_else(|| panic!("{}: '{t}' is no text of the scene", s.name));
                wanted.swap_remove(i);
            }
        }
    }
}

#[test]
fn labels_are_escaped_and_read_back_as_written() {
    let awkward = ["x < y && z > \"w\"", "θ ≤ 90°, ‖q‖ = 1, √2 ± ε", "a\nb < c", "  two  spaces  ", "<text>&amp;</text>"];
    let mut list = DisplayList::new();
    // All at the target (the default point: glam is not a dependency here), stacked by offsets.
    for (i, t) in awkward.iter().enumerate() {
        list.label(Default::default(), *t, 14.0, Rgba::rgb(0, 0, 0), [0.0, 30.0 * i as f32 - 60.0], Align::Center);
    }
    let view = View {
        kind: ViewKind::World,
        list,
        view: Pose::orbit(Default::default(), Default::default(), 5.0).view(),
        projection: perspective_gl(1.0, 2.0, 0.1, 100.0),
        background: LIGHT.background,
        palette: &LIGHT,
        caption: vec!["R&D <caption>".to_owned()],
        caption_corner: Corner::BottomLeft,
    };
    let svg = svg::render_panels(&[Panel { view, rect: Rect::new(0.0, 0.0, 400.0, 200.0) }], &LIGHT, 400, 200, 1.0).unwrap();
    let elements = xml::parse(&svg).unwrap_or_else(|e| panic!("{e}"));
    let mut want: Vec<String> = awkward.iter().map(|s| (*s).to_owned()).collect();
    want.push("R&D <caption>".to_owned());
    assert_eq!(texts(&elements), want);
    assert!(svg.contains("&lt;text&gt;&amp;amp;&lt;/text&gt;"), "escaped once, not interpreted");
}
