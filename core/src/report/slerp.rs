//! The `plot` of the interpolation report: samples over t of |q(t)| and of the angular speed for
//! each method, computed here so that the page's plots draw exactly the report's numbers.

use crate::interp::{self, Method};
use crate::json::Json;
use crate::quat;
use crate::state::Interp;

/// Samples over [0, 1], both ends included (32 steps of 1/32, exact in binary).
pub const SAMPLES: usize = 33;
/// The step of the central difference for the angular speed.
const H: f64 = 1e-4;

/// One method's curves over t.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub method: Method,
    /// |q(t)|: 1 for slerp and nlerp, below 1 inside the chord for lerp.
    pub norm: Vec<f64>,
    /// Degrees of 3D rotation per unit t ([`interp::angular_speed`]).
    pub speed_deg: Vec<f64>,
}

/// The samples of `i`: the values of t, and a curve per method (slerp, nlerp, lerp).
#[must_use]
pub fn samples(i: &Interp) -> (Vec<f64>, Vec<Curve>) {
    let ts: Vec<f64> = (0..SAMPLES).map(|k| k as f64 / (SAMPLES - 1) as f64).collect();
    let curves = Method::ALL
        .into_iter()
        .map(|method| Curve {
            method,
            norm: ts.iter().map(|&t| quat::length(interp::interpolate(method, i.a, i.b, t, i.way))).collect(),
            speed_deg: ts.iter().map(|&t| interp::angular_speed(method, i.a, i.b, t, i.way, H).to_degrees()).collect(),
        })
        .collect();
    (ts, curves)
}

/// `{ t: [...], slerp: { norm: [...], speed_deg: [...] }, nlerp: {...}, lerp: {...} }`.
#[must_use]
pub fn json(i: &Interp) -> Json {
    let (ts, curves) = samples(i);
    let mut fields = vec![("t".to_owned(), Json::nums(&ts))];
    for c in curves {
        fields.push((c.method.name().to_owned(), Json::obj([("norm", Json::nums(&c.norm)), ("speed_deg", Json::nums(&c.speed_deg))])));
    }
    Json::Obj(fields)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interp::Way;
    use crate::test_util::arb_unit_quat;
    use glam::DQuat;
    use proptest::prelude::*;

    fn keys(a: [f64; 4], b: [f64; 4], way: Way) -> Interp {
        let n = |c| quat::normalize(quat::from_wxyz(c)).unwrap();
        Interp { a: n(a), b: n(b), t: 0.5, method: Method::Slerp, way }
    }

    #[test]
    fn the_lerp_norm_dips_to_cos_half_theta_and_slerp_speed_is_constant() {
        // The lesson's keys: 1 and 0.6j + 0.8k, 90° apart on S³ (a rotation of 180°).
        let i = keys([1.0, 0.0, 0.0, 0.0], [0.0, 0.6, 0.8, 0.0], Way::Short);
        let (ts, curves) = samples(&i);
        assert_eq!((ts[16], ts.len()), (0.5, SAMPLES));
        let [slerp, nlerp, lerp] = [&curves[0], &curves[1], &curves[2]];
        assert!((lerp.norm[16] - 45f64.to_radians().cos()).abs() < 1e-15);
        assert!(slerp.norm.iter().chain(&nlerp.norm).all(|n| (n - 1.0).abs() < 1e-15));
        for s in &slerp.speed_deg {
            assert!((s - 180.0).abs() < 1e-6, "slerp turns 180° per unit t: {s}");
        }
        // nlerp is faster in the middle than at the ends, by 1 / cos²(θ/2) = 2.
        assert!((nlerp.speed_deg[16] / nlerp.speed_deg[0] - 2.0).abs() < 1e-6);
    }

    proptest! {
        #[test]
        fn samples_are_finite_even_for_nearly_equal_or_opposite_keys(
            a in arb_unit_quat(), tiny in -1e-9..1e-9f64, sign in prop::bool::ANY, long in prop::bool::ANY
        ) {
            let b = DQuat::from_xyzw(a.x + tiny, a.y - tiny, a.z, a.w) * if sign { 1.0 } else { -1.0 };
            let i = Interp { a, b, t: 0.5, method: Method::Lerp, way: if long { Way::Long } else { Way::Short } };
            let (_, curves) = samples(&i);
            for c in curves {
                prop_assert!(c.norm.iter().chain(&c.speed_deg).all(|x| x.is_finite()), "{:?}", c);
            }
        }
    }
}
