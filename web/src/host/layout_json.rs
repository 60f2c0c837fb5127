//! `window.hypercam.layout()`: where things are on the page this frame, in CSS px relative
//! to the canvas (the page adds the canvas' offset).

use hypercam_core::arcball::Ball;
use hypercam_core::json::Json;
use hypercam_core::presentation::PanelMode;
use hypercam_core::scene::ViewKind;

use eframe::egui;

/// One frame's layout, in egui points (CSS px / `zoom`, the state's `scale=`).
pub struct Frame {
    /// CSS px per point.
    pub zoom: f32,
    /// How the controls are shown (the state's `panel=`, or the default for the page's size).
    pub panel: PanelMode,
    /// The user asked for reduced motion (animations wait for their Play button, which says so).
    pub reduced_motion: bool,
    pub views: Vec<(ViewKind, egui::Rect)>,
    /// The camera panel's ball.
    pub ball: Option<Ball>,
    /// Where q is drawn (None at infinity or without a hypersphere).
    pub q_point: Option<[f64; 2]>,
    /// The buttons of the frame by name (Play..., the controls button), for tests to click.
    pub buttons: Vec<(&'static str, egui::Rect)>,
    /// What the panel said this frame by name (an answer, a refusal), which the canvas only
    /// draws: for the tests, and for the page to read out.
    pub said: Vec<(&'static str, String)>,
}

impl Frame {
    /// `{ panel, zoom, reduced_motion, views: { name: {x, y, w, h} }, arcball: { center: [x, y], radius },
    /// q_point: [x, y], buttons: { name: {x, y, w, h} }, said: { name: text } }`, all in CSS px.
    #[must_use]
    pub fn to_json(&self) -> Json {
        let z = f64::from(self.zoom);
        let rect = |r: &egui::Rect| {
            Json::obj([
                ("x", Json::Num(f64::from(r.min.x) * z)),
                ("y", Json::Num(f64::from(r.min.y) * z)),
                ("w", Json::Num(f64::from(r.width()) * z)),
                ("h", Json::Num(f64::from(r.height()) * z)),
            ])
        };
        Json::obj([
            ("panel", Json::Str(self.panel.name().to_owned())),
            ("zoom", Json::Num(z)),
            ("reduced_motion", Json::Bool(self.reduced_motion)),
            ("views", Json::obj(self.views.iter().map(|(k, r)| (k.name(), rect(r))))),
            (
                "arcball",
                self.ball
                    .map_or(Json::Null, |b| Json::obj([("center", Json::nums(&(b.center * z).to_array())), ("radius", Json::Num(b.radius * z))])),
            ),
            ("q_point", self.q_point.map_or(Json::Null, |p| Json::nums(&[p[0] * z, p[1] * z]))),
            ("buttons", Json::obj(self.buttons.iter().map(|(k, r)| (*k, rect(r))))),
            ("said", Json::obj(self.said.iter().map(|(k, t)| (*k, Json::Str(t.clone()))))),
        ])
    }
}
