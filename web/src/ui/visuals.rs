//! egui's look for the state's theme (`theme=`), so that the controls around the views are in
//! the views' palette: egui's light visuals for light (what the app had before themes), its
//! dark visuals on the dark palette's background for dark, and for contrast light visuals with
//! black text and strokes heavy enough for a washed-out projector.

use eframe::egui;
use hypercam_core::theme::Theme;

use crate::ui::labels::color;

/// The egui theme (which of its two styles is used) and the visuals of `theme`.
#[must_use]
pub fn visuals(theme: Theme) -> (egui::Theme, egui::Visuals) {
    let p = theme.palette();
    match theme {
        Theme::Light => (egui::Theme::Light, egui::Visuals::light()),
        Theme::Dark => {
            let mut v = egui::Visuals::dark();
            // The page, the panel and the views one colour; egui's body text at the palette's
            // muted text: 7.4:1 on the background, where egui's own grey 140 has 5.0:1.
            v.panel_fill = color(p.background);
            v.window_fill = color(p.camera_background);
            v.widgets.noninteractive.fg_stroke.color = color(p.text_muted);
            (egui::Theme::Dark, v)
        }
        Theme::Contrast => {
            let mut v = egui::Visuals::light();
            let (text, border) = (color(p.text), color(p.panel_border));
            v.override_text_color = Some(text);
            v.panel_fill = color(p.background);
            v.window_fill = color(p.background);
            v.window_stroke = egui::Stroke::new(2.0, border);
            let w = &mut v.widgets;
            // Separators and frames, then buttons and fields at rest: outlined, not only shaded.
            w.noninteractive.bg_stroke = egui::Stroke::new(1.5, border);
            w.noninteractive.fg_stroke = egui::Stroke::new(1.5, text);
            w.inactive.bg_stroke = egui::Stroke::new(1.5, border);
            w.inactive.fg_stroke = egui::Stroke::new(1.5, text);
            w.hovered.bg_stroke = egui::Stroke::new(2.5, border);
            w.hovered.fg_stroke = egui::Stroke::new(2.0, text);
            w.active.bg_stroke = egui::Stroke::new(2.5, border);
            w.active.fg_stroke = egui::Stroke::new(2.5, text);
            v.selection.stroke = egui::Stroke::new(2.0, text);
            (egui::Theme::Light, v)
        }
    }
}

/// Sets `ctx` to the look of `theme`: fixes egui's theme (the system's dark mode must not pick
/// the other style) and its visuals. Does nothing when they are already set, so calling it every
/// frame is cheap.
pub fn apply(ctx: &egui::Context, theme: Theme) {
    let (which, visuals) = visuals(theme);
    if ctx.options(|o| o.theme_preference) != which.into() {
        ctx.set_theme(which);
    }
    if ctx.style_of(which).visuals != visuals {
        ctx.set_visuals_of(which, visuals);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_is_egui_light_and_each_theme_is_applied() {
        assert_eq!(visuals(Theme::Light), (egui::Theme::Light, egui::Visuals::light()));
        let ctx = egui::Context::default();
        for theme in Theme::ALL {
            apply(&ctx, theme);
            let (which, want) = visuals(theme);
            assert_eq!(ctx.theme(), which, "{}", theme.name());
            assert_eq!(ctx.global_style().visuals, want, "{}", theme.name());
        }
        let (which, dark) = visuals(Theme::Dark);
        assert!(which == egui::Theme::Dark && dark.dark_mode);
        assert_eq!(dark.panel_fill, color(Theme::Dark.palette().background));
        let (_, contrast) = visuals(Theme::Contrast);
        assert_eq!(contrast.override_text_color, Some(egui::Color32::BLACK));
        assert!(contrast.widgets.inactive.bg_stroke.width >= 1.5 && contrast.widgets.inactive.bg_stroke.color == egui::Color32::BLACK);
    }
}
