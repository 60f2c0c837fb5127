//! The systems, each with its source. The lecture's world: x right, y up, z toward the viewer
//! (right-handed); its camera looks down its −z with +y up.
//!
//! Where a system's world has no fixed relation to the lecture's (a Z-up world, a left-handed
//! one), B is the one its own glTF importer uses, glTF's axes being the lecture's (glTF 2.0,
//! "Coordinate System and Units": right-handed, +Y up); ROS, which imports no glTF, puts its
//! x forward where the default camera looks.

use super::{Direction, EulerConvention, Kind, QuatOrder, Reading, System, Vectors};
use crate::euler::EulerOrder;

const I: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Blender's Z-up world, as its glTF importer makes it: (x, y, z) of glTF is (x, −z, y) of
/// Blender (io_scene_gltf2, `blender/com/conversion.py`, `loc_gltf_to_blender`).
const BLENDER: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
/// Unity's left-handed Y-up world, as UnityGLTF makes it: x negated
/// (`SchemaExtensions.CoordinateSpaceConversionScale = (-1, 1, 1)`).
const UNITY: [[f64; 3]; 3] = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// Unreal's left-handed Z-up world, as its glTF plugin writes it: glTF's (x, y, z) is Unreal's
/// (x, z, y) (`FGLTFCoreUtilities::ConvertVector`, which returns `{X, Z, Y}`; the map is its own
/// inverse).
const UNREAL: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]];
/// ROS's Z-up world (REP-103: x forward, y left, z up), its x where the lecture's default
/// camera looks (the lecture's −z): x = −z, y = −x, z = y.
const ROS: [[f64; 3]; 3] = [[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];

/// OpenCV's camera (and COLMAP's, ROS's optical frame): x right, y down, z forward.
const CV_CAMERA: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
/// PyTorch3D's camera: +X left, +Y up, +Z forward ("Cameras" in its docs).
const P3D_CAMERA: [[f64; 3]; 3] = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
/// Unity's camera: it looks down its +Z, +Y up, +X right (left-handed).
const UNITY_CAMERA: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
/// Unreal's camera: it looks down its +X, +Y right, +Z up (columns: forward, right, up in the
/// lecture's camera frame).
const UNREAL_CAMERA: [[f64; 3]; 3] = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]];

const fn euler(order: EulerOrder, intrinsic: bool) -> Option<EulerConvention> {
    Some(EulerConvention { order, intrinsic, signs: [1.0; 3] })
}

/// Unreal's FRotator (pitch, yaw, roll), written here as roll, pitch, yaw about the fixed X, Y,
/// Z. FRotationTranslationMatrix (RotationTranslationMatrix.h) gives the image of X as
/// (cos P cos Y, cos P sin Y, sin P) and of Y as (sin R sin P cos Y − cos R sin Y,
/// sin R sin P sin Y + cos R cos Y, −sin R cos P): that is Rz(Y)·Ry(−P)·Rx(−R), so its roll and
/// pitch turn against the right-hand rule.
const UNREAL_ROTATOR: Option<EulerConvention> = Some(EulerConvention { order: EulerOrder::XYZ, intrinsic: false, signs: [-1.0, -1.0, 1.0] });

/// A rotation system: C = Bᵀ, the matrix camera-to-world, column vectors, Hamilton's reading
/// unless said.
const fn rotation(name: &'static str, basis: [[f64; 3]; 3], quat_order: QuatOrder, world: &'static str) -> System {
    System {
        name,
        kind: Kind::Rotation,
        basis,
        camera_axes: None,
        direction: Direction::CameraToWorld,
        vectors: Vectors::Column,
        quat_order,
        reading: Reading::Hamilton,
        euler: None,
        world,
        camera: "none: the rotation alone (the lecture's camera turned by it)",
    }
}

/// A camera system: its world, its camera's axes, which way it stores the pose.
const fn camera(
    name: &'static str,
    basis: [[f64; 3]; 3],
    axes: [[f64; 3]; 3],
    direction: Direction,
    world: &'static str,
    camera: &'static str,
) -> System {
    System {
        name,
        kind: Kind::Camera,
        basis,
        camera_axes: Some(axes),
        direction,
        vectors: Vectors::Column,
        quat_order: QuatOrder::Wxyz,
        reading: Reading::Hamilton,
        euler: None,
        world,
        camera,
    }
}

const LECTURE_WORLD: &str = "right-handed, Y up (the lecture's)";

/// Every system, rotations first, in the order.
pub static SYSTEMS: &[System] = &TABLE;

/// Their names, in the table's order (`conv=`'s words, with `all`).
pub const NAMES: [&str; TABLE.len()] = {
    let mut names = [""; TABLE.len()];
    let mut i = 0;
    while i < TABLE.len() {
        names[i] = TABLE[i].name;
        i += 1;
    }
    names
};

/// The system named `name`.
#[must_use]
pub fn find(name: &str) -> Option<&'static System> {
    SYSTEMS.iter().find(|s| s.name == name)
}

const TABLE: [System; 24] = [
    // scipy.spatial.transform.Rotation: as_quat() is x, y, z, w (scalar_first=True since 1.14);
    // as_euler needs its sequence named.
    rotation("scipy", I, QuatOrder::Xyzw, "none (a rotation of vectors)"),
    // Eigen::Quaterniond(w, x, y, z) builds it; coeffs() stores and prints x, y, z, w.
    rotation("eigen", I, QuatOrder::Xyzw, "none (a rotation of vectors)"),
    // glam's DQuat is x, y, z, w (DQuat::from_xyzw).
    rotation("glam", I, QuatOrder::Xyzw, "none: glam fixes no axes (a rotation of vectors)"),
    // three.js: Quaternion(x, y, z, w); Euler's default order 'XYZ' is R = Rx·Ry·Rz (about the
    // turned axes). Its world is glTF's.
    System { euler: euler(EulerOrder::XYZ, true), ..rotation("threejs", I, QuatOrder::Xyzw, LECTURE_WORLD) },
    // transforms3d.quaternions is w, x, y, z; euler's default axes 'sxyz' are static (fixed) x, y, z.
    System { euler: euler(EulerOrder::XYZ, false), ..rotation("transforms3d", I, QuatOrder::Wxyz, "none (a rotation of vectors)") },
    // Blender's mathutils.Quaternion is w, x, y, z; Euler's default order 'XYZ' turns about the
    // fixed X, then Y, then Z (R = Rz·Ry·Rx).
    System { euler: euler(EulerOrder::XYZ, false), ..rotation("mathutils", BLENDER, QuatOrder::Wxyz, "right-handed, Z up (Blender's)") },
    // MATLAB's quaternion is w, x, y, z; rotmat(q, 'point') is Hamilton's matrix; rotm2eul's
    // default sequence is 'ZYX' (R = Rz·Ry·Rx, about the turned axes).
    System { euler: euler(EulerOrder::ZYX, true), ..rotation("matlab_point", I, QuatOrder::Wxyz, "none (a rotation of points)") },
    // rotmat(q, 'frame') is the transpose: the quaternion that turns the frame.
    System {
        euler: euler(EulerOrder::ZYX, true),
        reading: Reading::Transposed,
        ..rotation("matlab_frame", I, QuatOrder::Wxyz, "none (a rotation of the frame)")
    },
    // Unity's Quaternion is x, y, z, w; its Euler angles turn about z, then x, then y, all fixed
    // ("Transform.eulerAngles").
    System { euler: euler(EulerOrder::ZXY, false), ..rotation("unity", UNITY, QuatOrder::Xyzw, "left-handed, Y up (Unity's)") },
    // Unreal's FQuat is X, Y, Z, W; its FRotator as roll, pitch, yaw (`UNREAL_ROTATOR`); its
    // FMatrix multiplies row vectors (FVector * FMatrix: row i is the image of axis i).
    System { euler: UNREAL_ROTATOR, vectors: Vectors::Row, ..rotation("unreal", UNREAL, QuatOrder::Xyzw, "left-handed, Z up (Unreal's)") },
    // Godot's Quaternion(x, y, z, w); Basis.get_euler's default order YXZ (about the turned
    // axes: R = Ry·Rx·Rz). Its world is glTF's.
    System { euler: euler(EulerOrder::YXZ, true), ..rotation("godot", I, QuatOrder::Xyzw, LECTURE_WORLD) },
    // ROS geometry_msgs/Quaternion is x, y, z, w; tf2's roll, pitch, yaw turn about the fixed
    // X, Y, Z (R = Rz·Ry·Rx).
    System { euler: euler(EulerOrder::XYZ, false), ..rotation("ros", ROS, QuatOrder::Xyzw, "right-handed, Z up, x forward (REP-103)") },
    // glTF 2.0: a node's rotation is [x, y, z, w].
    rotation("gltf", I, QuatOrder::Xyzw, LECTURE_WORLD),
    // JPL (Trawny and Roumeliotis 2005): the vector part first, the scalar last, and the
    // product flipped, so the same numbers give the transposed matrix.
    System { reading: Reading::Transposed, ..rotation("jpl", I, QuatOrder::Xyzw, "none (a rotation of the frame)") },
    // Cameras.
    // OpenGL: the lecture's own; camera-to-world (the camera's model matrix).
    camera("opengl", I, I, Direction::CameraToWorld, LECTURE_WORLD, "x right, y up, looking down −z"),
    // The view matrix: world-to-camera.
    camera("opengl_view", I, I, Direction::WorldToCamera, LECTURE_WORLD, "x right, y up, looking down −z"),
    // OpenCV (the pinhole model of calib3d): world-to-camera R, t; the camera x right, y down,
    // looking down +z.
    camera("opencv", I, CV_CAMERA, Direction::WorldToCamera, LECTURE_WORLD, "x right, y down, looking down +z"),
    // COLMAP's images.txt: QW QX QY QZ TX TY TZ, world-to-camera, OpenCV's camera.
    camera("colmap", I, CV_CAMERA, Direction::WorldToCamera, LECTURE_WORLD, "x right, y down, looking down +z"),
    // NeRF's transforms.json (nerfstudio, instant-ngp): transform_matrix is camera-to-world with
    // OpenGL's camera axes.
    camera("nerf", I, I, Direction::CameraToWorld, LECTURE_WORLD, "x right, y up, looking down −z"),
    // Blender's camera object: matrix_world is camera-to-world; the camera looks down its local
    // −Z with +Y up; Euler 'XYZ' as in mathutils.
    System {
        euler: euler(EulerOrder::XYZ, false),
        ..camera("blender_camera", BLENDER, I, Direction::CameraToWorld, "right-handed, Z up (Blender's)", "x right, y up, looking down −z")
    },
    // PyTorch3D: X_view = X_world·R + T (row vectors), so R is the column form's camera-to-world
    // and the world-to-camera matrix its transpose; the camera +X left, +Y up, +Z forward.
    System { vectors: Vectors::Row, ..camera("pytorch3d", I, P3D_CAMERA, Direction::WorldToCamera, LECTURE_WORLD, "x left, y up, looking down +z") },
    // Unity's camera: its Transform, camera-to-world, in Unity's world; Euler as Unity's.
    System {
        quat_order: QuatOrder::Xyzw,
        euler: euler(EulerOrder::ZXY, false),
        ..camera("unity_camera", UNITY, UNITY_CAMERA, Direction::CameraToWorld, "left-handed, Y up (Unity's)", "x right, y up, looking down +z")
    },
    // Unreal's camera actor: camera-to-world, looking down its +X.
    System {
        quat_order: QuatOrder::Xyzw,
        euler: UNREAL_ROTATOR,
        vectors: Vectors::Row,
        ..camera("unreal_camera", UNREAL, UNREAL_CAMERA, Direction::CameraToWorld, "left-handed, Z up (Unreal's)", "x forward, y right, z up")
    },
    // ROS's camera optical frame (REP-103: z forward, x right, y down), its pose in the world
    // (tf: camera-to-world).
    System {
        quat_order: QuatOrder::Xyzw,
        euler: euler(EulerOrder::XYZ, false),
        ..camera(
            "ros_optical",
            ROS,
            CV_CAMERA,
            Direction::CameraToWorld,
            "right-handed, Z up, x forward (REP-103)",
            "x right, y down, looking down +z",
        )
    },
];
