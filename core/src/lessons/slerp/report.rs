//! The `plot` of the interpolation report: samples over t of |q(t)| and of the angular speed for
//! each method, computed here so that the page's plots draw exactly the report's numbers.

use crate::interp::{self, Method};
use crate::json::Json;
use crate::quat;
use crate::state::Interp;

/// Samples over [0, 1], both ends included (32 steps of 1/32, exact in binary).
pub const SAMPLES: usize = 33;

/// One method's curves over t.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub method: Method,
    /// |q(t)|: 1 for slerp and nlerp, below 1 inside the chord for lerp.
    pub norm: Vec<f64>,
    /// Degrees of 3D rotation per unit t ([`interp::angular_speed`], from the derivative);
    /// `None` where the speed is not defined (the chord through the origin).
    pub speed_deg: Vec<Option<f64>>,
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
            speed_deg: ts.iter().map(|&t| interp::angular_speed(method, i.a, i.b, t, i.way).map(f64::to_degrees)).collect(),
        })
        .collect();
    (ts, curves)
}

/// The plot's samples: the values of t and a curve per method (slerp, nlerp, lerp).
#[derive(Clone, Debug, PartialEq)]
pub struct Plot {
    pub t: Vec<f64>,
    pub curves: Vec<Curve>,
}

/// The plot of `i`.
#[must_use]
pub fn plot(i: &Interp) -> Plot {
    let (t, curves) = samples(i);
    Plot { t, curves }
}

impl Plot {
    /// `{ t: [...], slerp: { norm: [...], speed_deg: [...] }, nlerp: {...}, lerp: {...} }`; a
    /// speed that is not defined is `null`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        let mut fields = vec![("t".to_owned(), Json::nums(&self.t))];
        for c in &self.curves {
            let speed = Json::Arr(c.speed_deg.iter().map(|s| s.map_or(Json::Null, Json::Num)).collect());
            fields.push((c.method.name().to_owned(), Json::obj([("norm", Json::nums(&c.norm)), ("speed_deg", speed)])));
        }
        Json::Obj(fields)
    }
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
            assert!((s.unwrap() - 180.0).abs() < 1e-9, "slerp turns 180° per unit t: {s:?}");
        }
        // nlerp is faster in the middle than at the ends, by 1 / cos²(θ/2) = 2.
        assert!((nlerp.speed_deg[16].unwrap() / nlerp.speed_deg[0].unwrap() - 2.0).abs() < 1e-12);
    }

    #[test]
    fn the_lerp_spike_of_nearly_opposite_keys_is_plotted_with_its_true_value() {
        // The registry's "nearly opposite" state: lerp spins at 8/ε rad per unit t at t = 1/2.
        let i = keys([-0.6, 0.0, 0.8, 0.0], [0.6, 0.000001, -0.8, 0.0], Way::Short);
        let (_, curves) = samples(&i);
        let peak = curves[2].speed_deg[16].unwrap();
        assert!((peak / (8e6f64).to_degrees() - 1.0).abs() < 1e-6, "{peak}");
        // Opposite keys the long way: nlerp does not move, and is undefined only at t = 1/2.
        let i = keys([1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], Way::Long);
        let nlerp = &samples(&i).1[1].speed_deg;
        assert_eq!(nlerp[16], None);
        assert!(nlerp.iter().enumerate().all(|(k, s)| k == 16 || s.is_some_and(|s| s < 1e-9)), "{nlerp:?}");
        assert!(plot(&i).to_json().to_text().contains("null"));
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
                prop_assert!(c.norm.iter().chain(c.speed_deg.iter().flatten()).all(|x| x.is_finite()), "{:?}", c);
            }
        }
    }
}
