use super::*;
use crate::lessons::algebra::keys::check;
use crate::state::Problem;
use crate::test_util::{arb_quat, arb_unit_quat, assert_close};
use proptest::prelude::*;

fn wxyz(c: [f64; 4]) -> DQuat {
    quat::from_wxyz(c)
}

#[test]
fn the_default_pair_does_not_commute() {
    let p = Pair::default();
    let a = product(p.q1, p.q2, "1", "2");
    let b = product(p.q2, p.q1, "2", "1");
    assert_eq!(quat::to_wxyz(a.value), [1.0, 1.0, 1.0, 1.0]);
    assert_eq!(quat::to_wxyz(b.value), [1.0, 1.0, 1.0, -1.0]);
    assert_eq!(quat::to_wxyz(a.value - b.value), [0.0, 0.0, 0.0, 2.0], "2 (0, i × j)");
    // As typed they are not unit, so the lecture's matrix of q1 is no rotation.
    assert_eq!(quat::length(p.q1), 2f64.sqrt());
    assert!(!matrix_check(p.q1).is_rotation);
    assert!(!commute(p.q1, p.q2));
    // Nor do they anti-commute: the slide's "q1q2 = −q2q1" is false here (ERRATA point 2).
    assert!(!anticommute(p.q1, p.q2));
}

#[test]
fn formulas_are_filled_in_with_the_numbers() {
    let a = product(wxyz([1.0, 2.0, 3.0, 4.0]), wxyz([5.0, -6.0, 7.0, 8.0]), "1", "2");
    assert_eq!(a.lines[0], "w = w1w2 − x1x2 − y1y2 − z1z2 = 1·5 − 2·(−6) − 3·7 − 4·8 = −36");
    assert_eq!(a.lines[1], "x = w1x2 + x1w2 + y1z2 − z1y2 = 1·(−6) + 2·5 + 3·8 − 4·7 = 0");
    assert_eq!(a.lines[2], "y = w1y2 − x1z2 + y1w2 + z1x2 = 1·7 − 2·8 + 3·5 + 4·(−6) = −18");
    assert_eq!(a.lines[3], "z = w1z2 + x1y2 − y1x2 + z1w2 = 1·8 + 2·7 − 3·(−6) + 4·5 = 60");
    let b = product(wxyz([5.0, -6.0, 7.0, 8.0]), wxyz([1.0, 2.0, 3.0, 4.0]), "2", "1");
    assert!(b.lines[0].starts_with("w = w2w1 − x2x1 − y2y1 − z2z1 = 5·1"), "{}", b.lines[0]);
}

#[test]
fn parallel_vector_parts_commute() {
    let a = wxyz([0.3, 1.0, 2.0, -1.0]);
    let b = wxyz([-2.0, -0.5, -1.0, 0.5]);
    assert!(commute(a, b));
    assert_eq!(product(a, b, "1", "2").value, product(b, a, "2", "1").value);
    // A real quaternion commutes with everything.
    assert!(commute(wxyz([2.0, 0.0, 0.0, 0.0]), wxyz([0.1, 0.2, 0.3, 0.4])));
    // i and j anti-commute: the one case where the slide's claim holds.
    let (i, j) = (wxyz([0.0, 1.0, 0.0, 0.0]), wxyz([0.0, 0.0, 1.0, 0.0]));
    assert!(anticommute(i, j) && !commute(i, j));
}

#[test]
fn the_table_corrects_kj_and_only_kj() {
    let t = table();
    let names: Vec<Vec<&str>> = t.iter().map(|r| r.iter().map(|c| c.value.as_str()).collect()).collect();
    assert_eq!(names, [["−1", "k", "−j"], ["−k", "−1", "i"], ["j", "−i", "−1"]]);
    let corrected: Vec<(&str, &str)> = t.iter().flatten().filter(|c| c.corrected).map(|c| (c.row, c.col)).collect();
    assert_eq!(corrected, [("k", "j")]);
    assert_eq!(t[2][1].slide, Some("−j"));
    assert_eq!(t[0][2].slide, None, "the slide does not list ik");
}

#[test]
fn only_a_unit_quaternion_gives_a_rotation() {
    let q = wxyz([1.0, 1.0, 0.0, 0.0]);
    let typed = matrix_check(q);
    assert!(!typed.is_rotation);
    assert!((typed.det - 8.0).abs() < 1e-12, "det = |q|⁶ = 8, got {}", typed.det);
    assert!((typed.orthogonality_error - 3.0).abs() < 1e-12, "RᵀR = |q|⁴ I = 4 I");
    let n = matrix_check(unit(q));
    assert!(n.is_rotation && (n.det - 1.0).abs() < 1e-14 && n.orthogonality_error < 1e-15);
}

#[test]
fn limits_are_checked() {
    assert_eq!(check([0.0; 4]), Err(Problem::ZeroQuaternion));
    assert!(matches!(check([1001.0, 0.0, 0.0, 0.0]), Err(Problem::OutOfRange { value, .. }) if value == 1001.0));
    assert!(matches!(check([1e-7, 0.0, 0.0, 0.0]), Err(Problem::OutOfRange { .. })));
    assert_eq!(check([2.0, 0.0, 0.0, 0.0]), Ok(wxyz([2.0, 0.0, 0.0, 0.0])), "kept as typed");
    assert!(check([1000.0, -1000.0, 1000.0, -1000.0]).is_ok());
}

#[test]
fn world_and_local_composition_on_the_camera() {
    // The camera yawed 35° about Y; q1 = 90° about X (typed twice as long: normalized first).
    let q = quat::from_axis_angle(DVec3::Y, 35f64.to_radians()).unwrap();
    let q1 = wxyz([2.0, 2.0, 0.0, 0.0]);
    let (world, local) = compositions(q, q1);
    let x90 = unit(q1);
    // World frame: q1 turns about the world's X, so the camera's own X axis turns as world
    // vectors do; local frame: about the camera's X, which therefore stays where it was.
    assert_close(quat::rotate(local, DVec3::X).to_array(), quat::rotate(q, DVec3::X).to_array(), 1e-15);
    assert_close(quat::rotate(world, DVec3::X).to_array(), quat::rotate(x90, quat::rotate(q, DVec3::X)).to_array(), 1e-15);
    assert!(quat::angle_between(world, local) > 0.1);
}

proptest! {
    #[test]
    fn product_is_hamilton_exactly_and_glam_closely(a in arb_quat(), b in arb_quat()) {
        let p = product(a, b, "1", "2");
        prop_assert_eq!(p.value, quat::hamilton(a, b));
        let scale = 1.0 + quat::length(a) * quat::length(b);
        assert_close(quat::to_wxyz(p.value), quat::to_wxyz(a * b), 1e-12 * scale);
        prop_assert!(p.lines.iter().all(|l| l.matches('=').count() == 3));
    }

    #[test]
    fn difference_is_twice_the_cross_product(a in arb_quat(), b in arb_quat()) {
        let d = product(a, b, "1", "2").value - product(b, a, "2", "1").value;
        let c = 2.0 * a.xyz().cross(b.xyz());
        let scale = 1.0 + quat::length(a) * quat::length(b);
        assert_close(quat::to_wxyz(d), [0.0, c.x, c.y, c.z], 1e-12 * scale);
        // And glam agrees on the commutator.
        assert_close(quat::to_wxyz(d), quat::to_wxyz(a * b - b * a), 1e-12 * scale);
    }

    #[test]
    fn scaled_vector_parts_commute(a in arb_quat(), k in -10.0..10.0f64, w in -10.0..10.0f64) {
        let b = DQuat::from_xyzw(k * a.x, k * a.y, k * a.z, w);
        prop_assert!(commute(a, b));
        let d = quat::length(quat::hamilton(a, b) - quat::hamilton(b, a));
        prop_assert!(d <= 1e-12 * (1.0 + quat::length(a) * quat::length(b)));
    }

    #[test]
    fn matrix_of_the_normalized_is_a_rotation(q in arb_quat()) {
        let n = matrix_check(unit(q));
        prop_assert!(n.is_rotation, "{:?}", n);
        assert_close(n.matrix.to_cols_array(), DMat3::from_quat(unit(q)).to_cols_array(), 1e-14);
        // The typed one is |q|² times it: det |q|⁶.
        let t = matrix_check(q);
        let n2 = quat::dot(q, q);
        prop_assert!((t.det - n2 * n2 * n2).abs() <= 1e-9 * (1.0 + n2 * n2 * n2));
        if (n2 - 1.0).abs() > 1e-6 {
            prop_assert!(!t.is_rotation, "|q|² = {}", n2);
        }
    }

    #[test]
    fn compositions_match_glam(q in arb_unit_quat(), q1 in arb_quat()) {
        let (world, local) = compositions(q, q1);
        let n = q1.normalize();
        assert_close(quat::to_wxyz(world), quat::to_wxyz(n * q), 1e-12);
        assert_close(quat::to_wxyz(local), quat::to_wxyz(q * n), 1e-12);
        prop_assert!((quat::length(world) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn accepted_quaternions_give_finite_reports(c in [-1000.0..1000.0f64, -1000.0..1000.0f64, -1000.0..1000.0f64, -1000.0..1000.0f64], d in [-1000.0..1000.0f64, -1000.0..1000.0f64, -1000.0..1000.0f64, -1000.0..1000.0f64], cam in arb_unit_quat()) {
        if let (Ok(q1), Ok(q2)) = (check(c), check(d)) {
            let j = crate::lessons::algebra::report::algebra(&Pair { q1, q2 }, cam).to_json().to_text();
            prop_assert!(!j.contains("null") || j.matches("null").count() == j.matches("\"slide\":null").count(), "{}", j);
            let (axis, angle) = axis_angle(q1);
            prop_assert!(axis.is_finite() && angle.is_finite());
        }
    }
}
