//! Three nested gimbal rings around the camera, one per Euler angle, coloured by axis.
//!
//! Ring i turns about its own axis, carried by the rings outside it: the outer ring about the
//! first axis in the world, the middle one about the second axis as turned by the first
//! angle, the inner one about the third as turned by the first two (intrinsic angles). Each
//! ring lies in the plane perpendicular to its axis. When the middle angle reaches ±90° the
//! inner ring's axis lines up with the outer one's and the two rings lie in one plane: the
//! lecture's "two of the three angles line up", which is gimbal lock.

use glam::{DQuat, DVec3};

use super::shapes::{circle, plane_basis};
use crate::display::{DisplayList, Marker};
use crate::euler::Euler;
use crate::quat;
use crate::theme::Palette;

/// The rings of `euler` in palette `pal`, centred at `center`, the outer one of radius `radius`.
#[must_use]
pub fn gimbal_rings(pal: &Palette, euler: &Euler, center: DVec3, radius: f64) -> DisplayList {
    let mut list = DisplayList::new();
    let axes = euler.order.axes();
    let mut frame = DQuat::IDENTITY;
    for (i, axis) in axes.iter().enumerate() {
        // The frame this ring turns in: the rotations of the rings outside it, then its own.
        frame = quat::hamilton(frame, quat::from_axis_angle(axis.unit(), euler.angles[i]).unwrap_or(DQuat::IDENTITY));
        let (u, v) = plane_basis(axis.unit());
        let (u, v) = (quat::rotate(frame, u), quat::rotate(frame, v));
        let r = radius * [1.0, 0.84, 0.68][i];
        let color = pal.axis(*axis);
        circle(&mut list, center, (u, v), r, 72, 3.0, color);
        // A knob on the ring shows it turning about its own axis.
        list.point(center + u * r, 4.0, color, Marker::Disc);
    }
    list
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::euler::EulerOrder;

    /// The unit normal of the plane a ring lies in, from three of its points.
    fn ring_normals(list: &DisplayList) -> Vec<DVec3> {
        // 72 segments per ring, in order.
        list.segments.chunks(72).map(|ring| (ring[0].a - ring[24].a).cross(ring[12].a - ring[48].a).normalize()).collect()
    }

    #[test]
    fn at_lock_the_inner_and_outer_rings_lie_in_one_plane() {
        for order in EulerOrder::ALL {
            let lock = Euler { order, angles: [0.5, std::f64::consts::FRAC_PI_2, 0.3] };
            let n = ring_normals(&gimbal_rings(&crate::theme::LIGHT, &lock, DVec3::ZERO, 1.0));
            assert!(n[0].cross(n[2]).length() < 1e-9, "{order:?}: {n:?}");
            let free = Euler { order, angles: [0.5, 1.0, 0.3] };
            let n = ring_normals(&gimbal_rings(&crate::theme::LIGHT, &free, DVec3::ZERO, 1.0));
            assert!(n[0].cross(n[2]).length() > 0.4, "{order:?}: {n:?}");
        }
    }
}
