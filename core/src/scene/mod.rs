//! Views of a state: what each shows (a display list) and through which camera.

pub mod camera_body;
pub mod caption;
pub mod card;
mod exercise;
mod gimbal;
pub mod layout;
pub mod observer;
pub mod shapes;
pub mod sphere;
pub mod subject;
mod world;

pub use camera_body::camera_body;
pub use card::Card;
pub use gimbal::gimbal_rings;
pub use layout::{build, default_scale, frame, layout, panels, pixel_scale};
pub use sphere::hypersphere_view;
pub use world::{camera_view, world_view};

pub use crate::view::{Corner, Panel, View, ViewKind};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contrast;
    use crate::display::Marker;
    use crate::display::Rgba;
    use crate::hypersphere::{self, Stereo};
    use crate::state::tests::arb_state;
    use crate::test_util::state;
    use crate::theme::Theme;
    use proptest::prelude::*;

    #[test]
    fn the_q_point_is_drawn_at_its_stereographic_image() {
        let s = state("q=0.5,0.5,0.5,0.5");
        let v = hypersphere_view(&s, glam::DVec2::new(500.0, 500.0));
        let Stereo::Finite(want) = hypersphere::stereographic(s.orientation()) else { panic!() };
        let q = v.list.points.iter().find(|p| p.marker == Marker::Disc && p.color == crate::theme::LIGHT.q).unwrap();
        assert!((q.p - want).length() < 1e-15);
        // And -q, as a ring, at -s/|s|².
        let anti = v.list.points.iter().find(|p| p.marker == Marker::Ring).unwrap();
        assert!((anti.p + want / want.length_squared()).length() < 1e-12);
    }

    #[test]
    fn minus_one_is_said_in_words_not_drawn() {
        let v = hypersphere_view(&state("q=-1,0,0,0"), glam::DVec2::new(500.0, 500.0));
        assert!(v.list.labels.iter().any(|l| l.text.contains("infinity")));
        assert!(v.list.is_finite());
    }

    #[test]
    fn the_camera_view_is_the_states_camera() {
        let s = state("q=1,2,3,4&fov=40&aspect=2");
        let v = camera_view(&s);
        assert_eq!(v.view, s.pose().view());
        assert_eq!(v.projection, s.lens.projection());
    }

    /// The states of the lessons' registry (openings and key states) and the default.
    fn lesson_states() -> Vec<&'static str> {
        std::iter::once("").chain(crate::lessons::key_states().map(|(_, _, s)| s)).collect()
    }

    fn themed(text: &str, theme: Theme) -> crate::state::State {
        let mut s = state(text);
        s.presentation.theme = theme;
        s
    }

    /// The labels and caption lines of `v` with less contrast than its palette asks for, against
    /// what lies under them: the view's background, or under an overlay the picture's.
    fn illegible(v: &View) -> Vec<String> {
        let pal = v.palette;
        let under = if v.background.a > 0 { v.background } else { pal.background };
        let low = |c: Rgba| contrast::ratio(contrast::over(c, under), under) < pal.label_contrast;
        let mut out: Vec<String> = v.list.labels.iter().filter(|l| low(l.color)).map(|l| format!("label '{}' {:?}", l.text, l.color)).collect();
        for (i, line) in v.caption.iter().enumerate() {
            if low(if i == 0 { pal.text } else { pal.text_muted }) {
                out.push(format!("caption '{line}'"));
            }
        }
        out
    }

    #[test]
    fn every_label_of_every_lesson_is_legible_in_the_dark_and_contrast_themes() {
        for text in lesson_states() {
            for theme in [Theme::Dark, Theme::Contrast] {
                for p in panels(&themed(text, theme), None, 800, 450, 1.0) {
                    assert!(std::ptr::eq(p.view.palette, theme.palette()));
                    let bad = illegible(&p.view);
                    assert!(bad.is_empty(), "'{text}' {} {:?}: {bad:?}", theme.name(), p.view.kind);
                }
            }
        }
    }

    #[test]
    fn an_exercise_s_card_is_legible_in_every_theme() {
        let card = card::Card {
            title: "Exercise · a title".to_owned(),
            question: "A question with numbers (0.5, −1).".to_owned(),
            keys: "ex=quat".to_owned(),
        };
        for theme in [Theme::Light, Theme::Dark, Theme::Contrast] {
            let all = panels(&themed("ex=quat", theme), Some(&card), 800, 450, 1.0);
            let shown = all.last().expect("the card is drawn last");
            assert_eq!(shown.view.kind, ViewKind::Card);
            let bad = illegible(&shown.view);
            assert!(bad.is_empty(), "{}: {bad:?}", theme.name());
        }
    }

    #[test]
    fn a_theme_changes_colours_and_weights_and_nothing_else() {
        for text in lesson_states() {
            let light = panels(&themed(text, Theme::Light), None, 800, 450, 1.0);
            for theme in [Theme::Dark, Theme::Contrast] {
                let pal = theme.palette();
                let other = panels(&themed(text, theme), None, 800, 450, 1.0);
                assert_eq!(light.len(), other.len());
                for (a, b) in light.iter().zip(&other) {
                    let (va, vb) = (&a.view, &b.view);
                    assert_eq!((a.rect, va.kind, va.view, va.projection, &va.caption), (b.rect, vb.kind, vb.view, vb.projection, &vb.caption));
                    // The palette is used (an overlay is transparent in every theme).
                    assert!(va.background.a == 0 || va.background != vb.background, "'{text}' {:?} in {}", va.kind, theme.name());
                    assert_eq!(va.background.a, vb.background.a);
                    let (la, lb) = (&va.list, &vb.list);
                    assert_eq!(
                        (la.segments.len(), la.triangles.len(), la.points.len(), la.labels.len()),
                        (lb.segments.len(), lb.triangles.len(), lb.points.len(), lb.labels.len())
                    );
                    // Every width and radius scaled exactly once (not missed, not twice by a nested builder).
                    for (x, y) in la.segments.iter().zip(&lb.segments) {
                        assert!(x.a == y.a && x.b == y.b && y.width == x.width * pal.line_scale, "'{text}' {:?}: {x:?} {y:?}", va.kind);
                    }
                    for (x, y) in la.points.iter().zip(&lb.points) {
                        assert!(x.p == y.p && x.marker == y.marker && y.radius == x.radius * pal.marker_scale, "'{text}' {:?}", va.kind);
                    }
                    assert!(la.triangles.iter().zip(&lb.triangles).all(|(x, y)| x.p == y.p));
                    for (x, y) in la.labels.iter().zip(&lb.labels) {
                        assert_eq!((x.anchor, &x.text, x.size, x.offset, x.align), (y.anchor, &y.text, y.size, y.offset, y.align));
                    }
                }
            }
        }
    }

    proptest! {
        #[test]
        fn every_view_of_every_state_is_finite(s in arb_state(), w in 64u32..2000, h in 64u32..2000) {
            // arb_state draws every theme too (its presentation), so this is every state in every theme.
            for views in ["", "views=camera", "views=world,camera", "views=camera,hypersphere"] {
                let mut s = s.clone();
                s.presentation.views = crate::state::State::parse(views).unwrap().state.presentation.views;
                let panels = panels(&s, None, w, h, 1.0);
                for p in &panels {
                    prop_assert!(p.view.list.is_finite(), "{} {:?}", s, p.view.kind);
                    prop_assert!(p.view.view.is_finite() && p.view.projection.is_finite());
                    prop_assert!(p.rect.w > 0.0 && p.rect.h > 0.0);
                    prop_assert!(std::ptr::eq(p.view.palette, s.presentation.theme.palette()));
                    let bad = illegible(&p.view);
                    prop_assert!(bad.is_empty(), "{} {:?}: {:?}", s, p.view.kind, bad);
                }
            }
        }
    }
}
