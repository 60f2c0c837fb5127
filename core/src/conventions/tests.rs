use glam::{DMat3, DQuat, DVec3};
use proptest::prelude::*;

use super::*;
use crate::euler::Euler;
use crate::state::tests::arb_state;

fn close(a: DMat3, b: DMat3, tol: f64) -> bool {
    a.abs_diff_eq(b, tol)
}

fn is_rotation(m: DMat3) -> bool {
    close(m * m.transpose(), DMat3::IDENTITY, 1e-12) && (m.determinant() - 1.0).abs() < 1e-12
}

#[test]
fn every_system_follows_the_rules_of_its_kind() {
    let mut names: Vec<&str> = SYSTEMS.iter().map(|s| s.name).collect();
    assert_eq!(names.len(), 24, "the issue's 14 rotation systems and 10 camera systems");
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), 24, "names are unique");
    for s in SYSTEMS {
        let (b, c) = (s.b(), s.c());
        assert!(close(b * b.transpose(), DMat3::IDENTITY, 0.0) && b.determinant().abs() == 1.0, "{}: B is orthonormal", s.name);
        match s.kind {
            Kind::Rotation => assert_eq!(c, b.transpose(), "{}: a rotation is written in the system's world (C = Bᵀ)", s.name),
            Kind::Camera => assert_eq!(c.determinant(), b.determinant(), "{}: det C = det B (M is a rotation)", s.name),
        }
        assert!(close(c * c.transpose(), DMat3::IDENTITY, 0.0), "{}: C is orthonormal", s.name);
        assert_eq!(find(s.name), Some(s));
    }
    assert_eq!(find("nope"), None);
}

/// Each camera system's own forward and up (in its camera's coordinates) and its world's up,
/// from its documentation, for the lecture's default camera (at (0, 0, 5), looking at the
/// origin: down the lecture's −z, +y up).
#[test]
fn the_default_camera_looks_where_each_camera_system_s_documentation_says() {
    let state = State::default();
    let documented: [(&str, DVec3, DVec3, DVec3); 10] = [
        // OpenGL (the lecture): the camera looks down −z, +y up; the world is Y up.
        ("opengl", DVec3::NEG_Z, DVec3::Y, DVec3::Y),
        ("opengl_view", DVec3::NEG_Z, DVec3::Y, DVec3::Y),
        // OpenCV's pinhole model (calib3d docs): z forward, y down.
        ("opencv", DVec3::Z, DVec3::NEG_Y, DVec3::Y),
        // COLMAP's docs ("Output format"): the local camera looks down +z, y down (OpenCV's).
        ("colmap", DVec3::Z, DVec3::NEG_Y, DVec3::Y),
        // nerfstudio's docs ("Coordinate conventions"): OpenGL's camera axes.
        ("nerf", DVec3::NEG_Z, DVec3::Y, DVec3::Y),
        // Blender's manual: a camera looks down its local −Z, +Y up; the world is Z up.
        ("blender_camera", DVec3::NEG_Z, DVec3::Y, DVec3::Z),
        // PyTorch3D's docs ("Cameras"): +Z into the screen, +Y up, +X left.
        ("pytorch3d", DVec3::Z, DVec3::Y, DVec3::Y),
        // Unity's manual: a camera looks down its +Z (forward), +Y up.
        ("unity_camera", DVec3::Z, DVec3::Y, DVec3::Y),
        // Unreal's docs: +X forward, +Z up, also for a camera.
        ("unreal_camera", DVec3::X, DVec3::Z, DVec3::Z),
        // REP-103: the optical frame is z forward, y down, in a Z-up world.
        ("ros_optical", DVec3::Z, DVec3::NEG_Y, DVec3::Z),
    ];
    for (name, forward, up, world_up) in documented {
        let s = find(name).unwrap();
        assert_eq!(s.kind, Kind::Camera);
        let e = entry(s, &state);
        let m = match s.direction {
            Direction::CameraToWorld => e.matrix,
            Direction::WorldToCamera => e.matrix.transpose(),
        };
        let b = s.b();
        assert!((m * forward - b * DVec3::NEG_Z).length() < 1e-15, "{name}: forward is where the camera looks");
        assert!((m * up - b * DVec3::Y).length() < 1e-15, "{name}: up is the picture's up");
        assert_eq!(b * DVec3::Y, world_up, "{name}: the world's up");
    }
    // ROS puts its x forward where the default camera looks, its y to the left.
    let ros = find("ros").unwrap().b();
    assert_eq!((ros * DVec3::NEG_Z, ros * DVec3::NEG_X), (DVec3::X, DVec3::Y));
    // The mirrored worlds are left-handed, the others right-handed.
    for s in SYSTEMS {
        let left = s.world.starts_with("left-handed");
        assert_eq!(s.b().determinant() < 0.0, left, "{}: {}", s.name, s.world);
    }
}

#[test]
fn a_rotation_in_the_lecture_s_world_is_the_lecture_s_q_in_each_order() {
    let state = State::parse("q=0.5,0.5,0.5,0.5").unwrap().state;
    let scipy = entry(find("scipy").unwrap(), &state);
    assert_eq!(QuatOrder::Xyzw.components(scipy.quat), [0.5, 0.5, 0.5, 0.5]);
    let q = State::parse("q=0.9,0.1,0.3,-0.2").unwrap().state;
    let lecture = quat::normalize(q.orientation()).unwrap();
    let t3d = entry(find("transforms3d").unwrap(), &q);
    assert_eq!(QuatOrder::Wxyz.components(t3d.quat), [lecture.w, lecture.x, lecture.y, lecture.z], "the sign is kept");
    let eigen = entry(find("eigen").unwrap(), &q);
    assert_eq!(QuatOrder::Xyzw.components(eigen.quat), [lecture.x, lecture.y, lecture.z, lecture.w]);
    // JPL: the conjugate's numbers, scalar last.
    let jpl = entry(find("jpl").unwrap(), &q);
    assert_eq!(jpl.quat, lecture.conjugate());
    assert!(close(jpl.matrix, quat::to_matrix(lecture), 1e-15), "the matrix is the same rotation");
}

#[test]
fn colmap_stores_the_world_to_camera_pose_and_the_camera_centre_comes_back() {
    let state = State::parse("q=0.9,0.1,0.3,-0.2&target=1,2,3&dist=4").unwrap().state;
    let e = entry(find("colmap").unwrap(), &state);
    let t = e.translation.unwrap();
    // COLMAP's projection centre is −Rᵀ t.
    assert!((-(e.matrix.transpose() * t) - state.pose().eye).length() < 1e-12);
    // The target is in front of the camera (+z) and on its axis.
    let p = e.matrix * state.target + t;
    assert!(p.z > 0.0 && p.x.abs() < 1e-12 && p.y.abs() < 1e-12, "{p}");
    assert!((p.z - state.distance()).abs() < 1e-12);
}

proptest! {
    #[test]
    fn every_entry_is_a_rotation_its_quaternion_reads_back_and_its_euler_angles_rebuild_it(state in arb_state()) {
        let q = quat::normalize(state.orientation()).unwrap_or(DQuat::IDENTITY);
        let r = quat::to_matrix(q);
        for s in SYSTEMS {
            let e = entry(s, &state);
            prop_assert!(is_rotation(e.matrix), "{}: {:?}", s.name, e.matrix);
            let m = s.b() * r * s.c();
            let stored = match s.direction { Direction::CameraToWorld => m, Direction::WorldToCamera => m.transpose() };
            prop_assert!(close(e.matrix, stored, 1e-12), "{}", s.name);
            let read = match s.reading { Reading::Hamilton => quat::to_matrix(e.quat), Reading::Transposed => quat::to_matrix(e.quat).transpose() };
            prop_assert!(close(read, e.matrix, 1e-12), "{}: the quaternion reads back as the matrix", s.name);
            prop_assert!((quat::length(e.quat) - 1.0).abs() < 1e-12);
            match (s.kind, e.translation) {
                (Kind::Rotation, None) => {}
                (Kind::Camera, Some(t)) => {
                    let eye = s.b() * state.pose().eye;
                    let centre = match s.direction { Direction::CameraToWorld => t, Direction::WorldToCamera => -(e.matrix.transpose() * t) };
                    prop_assert!((centre - eye).length() < 1e-9 * (1.0 + eye.length()), "{}", s.name);
                }
                other => prop_assert!(false, "{}: {other:?}", s.name),
            }
            if let (Some(c), Some(deg)) = (s.euler, e.euler) {
                prop_assert!(deg.iter().all(|d| d.is_finite()));
                let rad = [0, 1, 2].map(|i| (c.signs[i] * deg[i]).to_radians());
                let rebuilt = if c.intrinsic {
                    Euler { order: c.order, angles: rad }.to_quat()
                } else {
                    Euler { order: c.order.reversed(), angles: [rad[2], rad[1], rad[0]] }.to_quat()
                };
                prop_assert!(close(quat::to_matrix(rebuilt), m, 1e-9), "{}: {deg:?}", s.name);
            }
        }
    }
}

#[test]
fn every_system_has_a_snippet_that_carries_its_numbers_exactly() {
    let state = State::parse("q=0.9,0.1,0.3,-0.2&target=1,2,3&dist=4").unwrap().state;
    for s in SYSTEMS {
        let e = entry(s, &state);
        let snippet = snippets::snippet(&e);
        assert!(["python", "javascript", "cpp", "rust", "csharp", "gdscript", "matlab"].contains(&snippet.language), "{}", s.name);
        // The library is given numbers it reads exactly: every component of a quaternion the
        // snippet builds from, in Rust's round-trip form (three's cameras take M's quaternion).
        let q = if ["opengl", "opengl_view", "nerf"].contains(&s.name) { e.camera_to_world_quat() } else { e.quat };
        let written = snippets::n;
        let numbers: Vec<String> = match s.name {
            // OpenCV takes the Rodrigues vector.
            "opencv" => e.rodrigues().to_array().map(written).to_vec(),
            _ => [q.w, q.x, q.y, q.z].map(written).to_vec(),
        };
        for n in &numbers {
            assert!(snippet.code.contains(n.as_str()), "{}: {n} is not in\n{}", s.name, snippet.code);
        }
        if let Some(t) = e.translation {
            let centre = if ["opengl", "opengl_view", "nerf"].contains(&s.name) { e.centre() } else { t };
            for v in centre.to_array() {
                assert!(snippet.code.contains(written(v).as_str()), "{}: the translation {v} is not in\n{}", s.name, snippet.code);
            }
        }
    }
}

#[test]
fn unreal_s_rotator_is_its_documented_matrix() {
    // FRotationTranslationMatrix's entries (RotationTranslationMatrix.h), row i the image of
    // axis i, for an FRotator of pitch P, yaw Y, roll R, against the entry's angles.
    let state = State::parse("q=0.9,0.1,0.3,-0.2").unwrap().state;
    let e = entry(find("unreal").unwrap(), &state);
    let [roll, pitch, yaw] = e.euler.unwrap().map(f64::to_radians);
    let (sp, cp, sy, cy, sr, cr) = (pitch.sin(), pitch.cos(), yaw.sin(), yaw.cos(), roll.sin(), roll.cos());
    let rows = [
        [cp * cy, cp * sy, sp],
        [sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, -sr * cp],
        [-(cr * sp * cy + sr * sy), cy * sr - cr * sp * sy, cr * cp],
    ];
    // Unreal's rows are the column form's columns.
    assert!(close(from_rows(rows).transpose(), e.matrix, 1e-12), "{rows:?} against {:?}", e.matrix);
}
