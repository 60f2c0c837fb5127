//! `window.hypercam.layout()`: where things are on the page this frame, in CSS px relative
//! to the canvas (the page adds the canvas' offset).

use hypercam_core::arcball::Ball;
use hypercam_core::json::Json;
use hypercam_core::scene::ViewKind;

use eframe::egui;

/// `{ views: { name: {x, y, w, h} }, arcball: { center: [x, y], radius }, q_point: [x, y],
/// buttons: { name: {x, y, w, h} } }`; `arcball` is the camera panel's ball, `q_point` where q
/// is drawn (null at infinity) and `buttons` the lesson buttons of the frame (Play...).
#[must_use]
pub fn layout(rects: &[(ViewKind, egui::Rect)], ball: Option<Ball>, q_point: Option<[f64; 2]>, buttons: &[(&str, egui::Rect)]) -> Json {
    let rect = |r: &egui::Rect| {
        Json::obj([
            ("x", Json::Num(f64::from(r.min.x))),
            ("y", Json::Num(f64::from(r.min.y))),
            ("w", Json::Num(f64::from(r.width()))),
            ("h", Json::Num(f64::from(r.height()))),
        ])
    };
    Json::obj([
        ("views", Json::obj(rects.iter().map(|(k, r)| (k.name(), rect(r))))),
        ("arcball", ball.map_or(Json::Null, |b| Json::obj([("center", Json::nums(&b.center.to_array())), ("radius", Json::Num(b.radius))]))),
        ("q_point", q_point.map_or(Json::Null, |p| Json::nums(&p))),
        ("buttons", Json::obj(buttons.iter().map(|(k, r)| (*k, rect(r))))),
    ])
}
