//! `ex=product`: q1·q2 in the lecture's convention (Hamilton's, ij = k, kj = −i). The sign
//! matters here: −(q1·q2) is the same rotation but not the product, and is marked wrong.

use super::{CONJUGATE, SCALAR_LAST, axis_turn, conjugate, other_turn, scalar_last, show};
use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::{Givens, Kind, Mistake};
use crate::quat;

pub struct Product;

const PRODUCT_ORDER: Mistake =
    Mistake { name: "product_order", sentence: "Yours is q2·q1: the product does not commute (ij = k but ji = −k), and the order matters." };

impl Kind for Product {
    fn name(&self) -> &'static str {
        "product"
    }
    fn title(&self) -> &'static str {
        "The product of two quaternions"
    }
    fn form(&self) -> Form {
        Form::Quat
    }
    fn sign_free(&self) -> bool {
        false
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        // Two turns about different axes (about one axis they commute, and the order could
        // not be marked).
        let q1 = axis_turn(draw);
        let q2 = other_turn(draw, q1, 8, |a, b| quat::commutator(a, b).length() > 1e-9);
        Givens { q1: Some(q1), q2: Some(q2), ..Givens::default() }.or_written(written)
    }
    fn question(&self, g: &Givens) -> String {
        format!(
            "Find the product q1·q2 = (w, x, y, z) of q1 = {} and q2 = {} (Hamilton's product: i² = j² = k² = ijk = −1).",
            show(g.q1.unwrap_or_default()),
            show(g.q2.unwrap_or_default())
        )
    }
    fn answer(&self, g: &Givens) -> Answer {
        Answer::quat(quat::hamilton(g.q1.unwrap_or_default(), g.q2.unwrap_or_default()))
    }
    fn hints(&self, _: &Givens) -> Vec<String> {
        vec![
            "With q = (w, v): q₁·q₂ = (w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂).".to_owned(),
            "The order matters: ij = k but ji = −k, and kj = −i. And the sign of the product matters too.".to_owned(),
        ]
    }
    fn mistakes(&self, g: &Givens) -> Vec<(Mistake, Answer)> {
        let (q1, q2) = (g.q1.unwrap_or_default(), g.q2.unwrap_or_default());
        let right = quat::hamilton(q1, q2);
        vec![(PRODUCT_ORDER, Answer::quat(quat::hamilton(q2, q1))), (CONJUGATE, conjugate(right)), (SCALAR_LAST, scalar_last(right))]
    }
}
