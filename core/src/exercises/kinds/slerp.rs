//! `ex=slerp`: q at t between the keys a and b, the short way unless the exercise says
//! otherwise (`ex_way=long`).

use super::{CONJUGATE, SCALAR_LAST, axis_turn, conjugate, other_turn, scalar_last, show};
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::{Givens, Kind, Mistake};
use crate::interp::{self, Way};
use crate::quat;

pub struct Slerp;

const LONG_WAY: Mistake = Mistake {
    name: "long_way",
    sentence: "Yours goes the other way round: when a·b < 0 the short way runs to −b (the same orientation as b), when a·b > 0 to b itself.",
};
const NLERP: Mistake = Mistake {
    name: "nlerp",
    sentence: "Yours is the normalized linear interpolation (nlerp): on the same arc, but not at constant speed, so not at the same point for this t.",
};

/// The interpolation parameters a student can work with.
const TS: [f64; 7] = [0.2, 0.25, 0.4, 0.5, 0.6, 0.75, 0.8];

impl Kind for Slerp {
    fn name(&self) -> &'static str {
        "slerp"
    }
    fn title(&self) -> &'static str {
        "A point of the slerp between two orientations"
    }
    fn form(&self) -> Form {
        Form::Quat
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        // Keys that are different orientations (a slerp between q and ±q stands still), and
        // not a half turn apart: at a · b = 0 both ways round are 90° of S³, and "the short
        // way" names neither (scipy's Slerp and ours would each be right).
        let a = axis_turn(draw);
        let b = other_turn(draw, a, 64, |a, b| {
            let d = quat::dot(a, b).abs();
            d > 0.01 && d < 0.999
        });
        Givens { a: Some(a), b: Some(b), t: Some(draw.pick(&TS)), way: Some(Way::Short), ..Givens::default() }.or_written(written)
    }
    fn question(&self, g: &Givens) -> String {
        let way = if g.way == Some(Way::Long) { "the long way round" } else { "the short way" };
        format!(
            "Find q = slerp(a, b, t) = (w, x, y, z) at t = {} between a = {} and b = {}, {way}.",
            crate::exact::format(g.t.unwrap_or_default()),
            show(g.a.unwrap_or_default()),
            show(g.b.unwrap_or_default())
        )
    }
    fn answer(&self, g: &Givens) -> Answer {
        let (a, b, t, way) = (g.a.unwrap_or_default(), g.b.unwrap_or_default(), g.t.unwrap_or_default(), g.way.unwrap_or_default());
        Answer::quat(interp::slerp(a, b, t, way))
    }
    fn hints(&self, g: &Givens) -> Vec<String> {
        let way = if g.way == Some(Way::Long) {
            "The long way: if a·b > 0, use −b instead of b (it is the same rotation), so the arc is the longer one."
        } else {
            "The short way: if a·b < 0, use −b instead of b (it is the same rotation), so the arc is the shorter one."
        };
        vec![way.to_owned(), "With cos Ω = a·b: slerp(a, b, t) = (sin((1 − t)Ω) a + sin(tΩ) b) / sin Ω.".to_owned()]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let (a, b, t, way) = (g.a.unwrap_or_default(), g.b.unwrap_or_default(), g.t.unwrap_or_default(), g.way.unwrap_or_default());
        let right = interp::slerp(a, b, t, way);
        let other = if way == Way::Long { Way::Short } else { Way::Long };
        vec![
            (LONG_WAY, Answer::quat(interp::slerp(a, b, t, other))),
            (CONJUGATE, conjugate(right)),
            (SCALAR_LAST, scalar_last(right)),
            (NLERP, Answer::quat(interp::nlerp(a, b, t, way))),
        ]
    }
}
