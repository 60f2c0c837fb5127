//! The live numbers: read straight from the frame's typed report (the structs the JSON that
//! `state()` returns is written from), so the panel, the page API and the picture cannot
//! disagree. Returns what it showed, as JSON `[[label, text], ...]`, for
//! `window.hypercam.numbers()`.

use eframe::egui;
use hypercam_core::json::Json;
use hypercam_core::numbers::{fixed, list};
use hypercam_core::report::Report;
use hypercam_core::state::State;
use hypercam_core::theme::Palette;

use crate::ui::rows::{DECIMALS, Rows};

/// The JSON `[[label, text], ...]` of `rows` (`window.hypercam.numbers()`).
#[must_use]
pub fn to_json(rows: &[(String, String)]) -> String {
    Json::Arr(rows.iter().map(|(l, v)| Json::Arr(vec![Json::Str(l.clone()), Json::Str(v.clone())])).collect()).to_text()
}

/// Shows `rows` (from [`rows`]) as the panel's grid of numbers, labels in `palette`'s muted text.
///
/// Only the values in view are laid out: a value scrolled out of the panel takes the height it
/// had when it was last laid out (its lines of text before that), and no text. Most rows are
/// out of view in a 720 px panel, and laying out their values (egui shapes each changed string
/// afresh) was the largest part of a drag frame's script time (issue 12).
pub fn show(ui: &mut egui::Ui, rows: &[(String, String)], palette: &Palette) {
    egui::CollapsingHeader::new("Numbers").default_open(true).show(ui, |ui| {
        // The height each row had when last laid out, by label (the rows differ by lesson).
        let heights_id = ui.scope_id().with("row heights");
        let last: Vec<(String, f32)> = ui.data(|d| d.get_temp(heights_id)).unwrap_or_default();
        let mut heights = Vec::with_capacity(rows.len());
        let grid = egui::Grid::new("numbers").num_columns(2).striped(true).spacing([12.0, 4.0]);
        grid.show(ui, |ui| {
            let min = crate::ui::rows::value_width(ui);
            // A row not laid out yet (the first frame, another lesson's rows) is taken to be as
            // many lines high as its value has (a matrix has one a row) until it comes into view.
            let line = ui.text_style_height(&egui::TextStyle::Body).max(ui.text_style_height(&egui::TextStyle::Monospace));
            for (i, (label, value)) in rows.iter().enumerate() {
                let lines = value.lines().count().max(1) as f32;
                let known = last.get(i).filter(|(l, _)| l == label).map_or(lines * line, |(_, h)| *h);
                let top = ui.next_widget_position().y;
                let hidden = !ui.is_rect_visible(egui::Rect::from_x_y_ranges(ui.max_rect().x_range(), top..=top + known));
                // The label always: it never changes, so egui lays it out once and keeps it, and
                // the label column keeps the width of the widest label, in view or not (the panel
                // and the views beside it do not move as the panel scrolls or zooms).
                let l = ui.label(egui::RichText::new(label).color(crate::ui::labels::color(palette.text_muted)));
                let height = if hidden {
                    // Out of view: the value's height and no text (it changes every drag frame).
                    ui.allocate_space(egui::vec2(min, known));
                    known
                } else {
                    crate::ui::rows::value(ui, min, value).rect.height()
                };
                let height = height.max(l.rect.height());
                heights.push((label.clone(), height));
                ui.end_row();
            }
        });
        ui.data_mut(|d| d.insert_temp(heights_id, heights));
    });
}

/// The numbers of `report`, the report of `state`, as the panel shows them: the shared ones,
/// and those of the state's lesson (`lesson`, its panel's [`crate::lessons::LessonPanel::rows`]).
#[must_use]
pub fn rows(report: &Report, state: &State, lesson: Option<crate::lessons::RowsFn>) -> Vec<(String, String)> {
    let mut rows = Rows::default();
    rows.row("q [w x y z]", list(&report.q, DECIMALS));
    rows.row("|q|", fixed(report.norm, 6));
    rows.row("axis", list(&report.axis_angle.axis, DECIMALS));
    rows.row("angle", format!("{}°", fixed(report.axis_angle.angle_deg, 2)));
    let e = &report.euler;
    let labelled: Vec<String> = e.order.axes().iter().zip(&e.deg).map(|(a, d)| format!("{} {}°", a.letter(), fixed(*d, 2))).collect();
    rows.row(&format!("Euler {}", e.order.name()), labelled.join("  "));
    rows.row("degrees of freedom", format!("{}{}", e.dof, if e.gimbal_lock { " (gimbal lock)" } else { "" }));
    rows.matrix("rotation (lecture)", &report.rotation);
    if let Some(c) = &report.convention {
        convention(&mut rows, c);
    }
    rows.matrix("view", &report.view);
    rows.matrix("projection", &report.projection);
    rows.row("eye", list(&report.eye, DECIMALS));
    let point = |s: Option<[f64; 3]>| s.map_or_else(|| "∞".to_owned(), |s| list(&s, DECIMALS));
    rows.row("s of q", point(report.stereo));
    rows.row("s of −q", point(report.stereo_antipode));
    if let Some(a) = &report.arcball {
        // Short rows: a wider one would widen the panel and move the views mid-drag.
        rows.row("drag p₀", list(&a.p0, DECIMALS));
        rows.row("drag p₁", list(&a.p1, DECIMALS));
        rows.row("drag arc α", format!("{}°", fixed(a.arc_deg, 2)));
        rows.row("turn", format!("{}°", fixed(a.rotation.angle_deg, 2)));
        rows.row("turn axis (view)", list(&a.rotation.axis, DECIMALS));
    }
    if let Some(i) = &report.interp {
        rows.row("slerp", list(&i.slerp, DECIMALS));
        rows.row("nlerp", list(&i.nlerp, DECIMALS));
        rows.row("lerp", list(&i.lerp, DECIMALS));
        rows.row("|lerp|", fixed(i.lerp_norm, 6));
    }
    if let Some(lesson) = lesson {
        lesson(&mut rows, report, state);
    }
    rows.shown
}

/// The rows of `conv=NAME`: the camera in that system's words, each label the system's name over
/// what it is (two short lines: the panel keeps its width), after the lecture's rows, which stay
/// (the state string is the lecture's). The conventions view shows the same rows.
pub fn convention(rows: &mut Rows, c: &hypercam_core::conventions::Entry) {
    use hypercam_core::conventions::{Direction, Kind};
    let s = c.system;
    let label = |what: &str| format!("{}\n{what}", s.name);
    let order = format!("q [{}]", s.quat_order.letters().join(" "));
    rows.row(&label(&order), list(&s.quat_order.components(c.quat), DECIMALS));
    if let (Some(e), Some(deg)) = (s.euler, c.euler) {
        let labelled: Vec<String> = e.order.axes().iter().zip(deg).map(|(a, d)| format!("{} {}°", a.letter(), fixed(d, 2))).collect();
        let about = if e.intrinsic { "turned" } else { "fixed" };
        rows.row(&label(&format!("Euler, {about} axes")), labelled.join("  "));
    }
    let stored = match (s.kind, s.direction) {
        (Kind::Rotation, _) => "rotation",
        (Kind::Camera, Direction::CameraToWorld) => "camera to world",
        (Kind::Camera, Direction::WorldToCamera) => "world to camera",
    };
    rows.matrix(&label(stored), &hypercam_core::conventions::rows(c.matrix));
    if let Some(t) = c.translation {
        rows.row(&label("t"), list(&t.to_array(), DECIMALS));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The texts painted by one pass of the numbers panel in a scroll area `height` points
    /// tall, scrolled by `offset`, and the height of the content (what the scroll bar spans).
    fn painted(ctx: &egui::Context, rows: &[(String, String)], height: f32, offset: f32) -> (Vec<String>, f32) {
        let mut content = 0.0;
        let raw = egui::RawInput { screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, height))), ..Default::default() };
        let out = ctx.run_ui(raw, |ui| {
            let shown = egui::ScrollArea::vertical().vertical_scroll_offset(offset).show(ui, |ui| {
                show(ui, rows, hypercam_core::theme::Theme::default().palette());
            });
            content = shown.content_size.y;
        });
        (crate::test_util::painted(out), content)
    }

    #[test]
    fn a_lesson_s_rows_stand_after_the_shared_row_they_name_and_the_shared_rows_stay() {
        let panels = crate::lessons::Panels::default();
        let mut placed = 0;
        for l in hypercam_core::lessons::LESSONS {
            let state = State::parse(l.info().state).expect("a lesson state").state;
            let report = Report::new(&state);
            let shared = rows(&report, &state, None);
            let hook = panels.rows(&state);
            let all = rows(&report, &state, hook);
            // Every shared row, in its order, and the lesson's in one run among them.
            let kept: Vec<&(String, String)> = all.iter().filter(|r| shared.contains(r)).collect();
            assert_eq!(kept, shared.iter().collect::<Vec<_>>(), "{}", l.info().name);
            let own: Vec<usize> = (0..all.len()).filter(|i| !shared.contains(&all[*i])).collect();
            if let (Some(first), Some(last)) = (own.first(), own.last()) {
                assert_eq!(last - first + 1, own.len(), "{}: its rows in one run", l.info().name);
                assert!(*first > 0, "{}: after a shared row", l.info().name);
                placed += 1;
            }
        }
        assert!(placed >= 2, "the matrices and polar lessons add rows");
        // A row placed after a label that is not there goes at the end.
        let mut r = Rows::default();
        r.row("a", "1".into());
        r.row("b", "2".into());
        r.after("a");
        r.row("a1", "3".into());
        r.row("a2", "4".into());
        r.after("none");
        r.row("z", "5".into());
        let labels: Vec<&str> = r.shown.iter().map(|(l, _)| l.as_str()).collect();
        assert_eq!(labels, ["a", "a1", "a2", "b", "z"]);
    }

    #[test]
    fn only_the_values_in_view_are_laid_out_and_the_rest_keep_their_height() {
        let state = State::default();
        let rows = rows(&Report::new(&state), &state, None);
        let last = rows.last().expect("rows").1.clone();
        let ctx = egui::Context::default();
        ctx.set_fonts(crate::ui::fonts::definitions());
        // Tall enough for everything: every row is painted, and this is the content's height.
        let (all, full) = (0..3).fold((Vec::new(), 0.0), |_, _| painted(&ctx, &rows, 3000.0, 0.0));
        assert!(rows.iter().all(|(_, v)| all.contains(v)), "every value painted in a tall panel");
        // A short panel: the first rows are painted, the last is not, and the content is as
        // tall as before (the scroll bar does not change).
        let short = egui::Context::default();
        short.set_fonts(crate::ui::fonts::definitions());
        let (top, height) = (0..3).fold((Vec::new(), 0.0), |_, _| painted(&short, &rows, 150.0, 0.0));
        assert!(top.contains(&rows[0].1) && !top.contains(&last), "{top:?}");
        assert!((height - full).abs() < 0.5, "content height {height} in a short panel, {full} in a tall one");
        // Not laid out either (egui would lay out a label it then does not paint): the short
        // panel made far fewer galleys than the tall one.
        let galleys = |ctx: &egui::Context| ctx.fonts(|f| f.num_galleys_in_cache());
        assert!(galleys(&short) + 10 <= galleys(&ctx), "{} galleys in the short panel, {} in the tall one", galleys(&short), galleys(&ctx));
        // Scrolled to the end: the last row is painted, the first is not.
        let (bottom, height) = (0..3).fold((Vec::new(), 0.0), |_, _| painted(&short, &rows, 150.0, full - 150.0));
        assert!(bottom.contains(&last) && !bottom.contains(&rows[0].1), "{bottom:?}");
        assert!((height - full).abs() < 0.5);
    }

    #[test]
    fn conv_names_a_system_and_the_numbers_speak_it_beside_the_lecture_s() {
        let labels = |text: &str| {
            let state = State::parse(text).unwrap().state;
            rows(&Report::new(&state), &state, None).into_iter().map(|(l, _)| l).collect::<Vec<_>>()
        };
        let lecture = labels("q=0.9,0.1,0.3,-0.2");
        assert_eq!(labels("q=0.9,0.1,0.3,-0.2&conv=all"), lecture, "all: the view only");
        let opencv = labels("q=0.9,0.1,0.3,-0.2&conv=opencv");
        let added: Vec<&String> = opencv.iter().filter(|l| !lecture.contains(l)).collect();
        assert_eq!(added, ["opencv\nq [w x y z]", "opencv\nworld to camera", "opencv\nt"]);
        assert!(opencv.iter().position(|l| l == "opencv\nq [w x y z]") > opencv.iter().position(|l| l == "rotation (lecture)"));
        let three = labels("conv=threejs");
        assert!(three.contains(&"threejs\nq [x y z w]".to_owned()) && three.contains(&"threejs\nEuler, turned axes".to_owned()), "{three:?}");
        // No label line is wider than the shared rows' widest: the panel keeps its width.
        let widest = |labels: &[String]| labels.iter().flat_map(|l| l.lines()).map(|l| l.chars().count()).max().unwrap_or(0);
        for name in hypercam_core::conventions::NAMES {
            let all = labels(&format!("conv={name}"));
            assert!(widest(&all) <= widest(&lecture), "{name}: {all:?}");
        }
        // The values are the report's entry's.
        let state = State::parse("q=0.9,0.1,0.3,-0.2&conv=scipy").unwrap().state;
        let report = Report::new(&state);
        let c = report.convention.as_ref().unwrap();
        let shown = rows(&report, &state, None);
        let q = shown.iter().find(|(l, _)| l == "scipy\nq [x y z w]").unwrap();
        assert_eq!(q.1, list(&c.system.quat_order.components(c.quat), DECIMALS));
    }
}
