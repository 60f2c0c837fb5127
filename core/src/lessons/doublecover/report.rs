//! The `doublecover` object of the report: how far the turn has taken q on S³, against how far
//! it has turned the camera.
//!
//! Two different angles between q₀ (turn 0) and q (now), both reported and named:
//! - `s3_arc_deg`, the angle between the two points of S³, `acos(q₀·q)` in [0°, 180°]: the
//!   shorter great-circle arc. For a turn about one axis the point walks `turn / 2` along its
//!   great circle (`s3_travelled_deg`), so the arc is `turn / 2` up to 360° of turn and comes
//!   back to 0 at 720°;
//! - `rotation_deg`, the angle of the rotation from q₀ to q, `2 acos(|q₀·q|)` in [0°, 180°]
//!   (ERRATA point 5): 0° at turn 360, where q = −q₀ is the same orientation, although the
//!   points are 180° apart on S³ (ERRATA point 10).

use super::model::DoubleCover;
use crate::json::Json;
use crate::quat;
use crate::state::State;

/// The lesson's numbers for `state` (the hook writes them, the panel shows them).
#[must_use]
pub fn report(state: &State) -> DoubleCover {
    super::keys::numbers(state)
}

impl DoubleCover {
    /// `−q`, the other point of S³ with the same orientation.
    #[must_use]
    pub fn minus_q(&self) -> glam::DQuat {
        -self.q
    }

    /// `q₀·q`, the cosine of the arc on S³.
    #[must_use]
    pub fn dot_q0_q(&self) -> f64 {
        quat::dot(self.q0, self.q)
    }

    /// The report's `doublecover` object.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("turn_deg", Json::Num(self.turn_deg)),
            ("q0", Json::nums(&quat::to_wxyz(self.q0))),
            ("q", Json::nums(&quat::to_wxyz(self.q))),
            ("minus_q", Json::nums(&quat::to_wxyz(self.minus_q()))),
            ("dot_q0_q", Json::Num(self.dot_q0_q())),
            ("s3_travelled_deg", Json::Num(self.s3_travelled_deg)),
            ("s3_arc_deg", Json::Num(self.s3_arc_deg)),
            ("rotation_deg", Json::Num(self.rotation_deg)),
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::doublecover::keys::numbers;
    use crate::state::State;

    fn at(turn: f64) -> DoubleCover {
        numbers(&State::parse(&format!("lesson=doublecover&q=0.5,0.5,0.5,0.5&turn={turn}")).unwrap().state)
    }

    #[test]
    fn a_full_turn_is_half_a_great_circle_and_no_rotation() {
        let half = at(360.0);
        assert_eq!(half.q, -half.q0);
        assert_eq!((half.s3_travelled_deg, half.s3_arc_deg, half.rotation_deg), (180.0, 180.0, 0.0));
        let back = at(720.0);
        assert_eq!(back.q, back.q0);
        assert_eq!((back.s3_travelled_deg, back.s3_arc_deg, back.rotation_deg), (360.0, 0.0, 0.0));
        // Only the lesson reports them.
        assert!(crate::report::report(&State::default()).get("doublecover").is_none());
    }

    #[test]
    fn the_arc_on_s3_is_half_the_turn_and_the_rotation_is_the_turn_folded() {
        for turn in [10.0, 90.0, 200.0, 359.0, 361.0, 500.0, 719.0] {
            let d = at(turn);
            let arc = if turn <= 360.0 { turn / 2.0 } else { 360.0 - turn / 2.0 };
            let rotation = if turn <= 360.0 { turn.min(360.0 - turn) } else { (turn - 360.0).min(720.0 - turn) };
            assert!((d.s3_arc_deg - arc).abs() < 1e-10, "{turn}: arc {}", d.s3_arc_deg);
            assert!((d.rotation_deg - rotation).abs() < 1e-10, "{turn}: rotation {}", d.rotation_deg);
        }
    }
}
