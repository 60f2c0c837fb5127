//! The code that builds an entry's rotation (and a camera's pose) in its system and prints it:
//! the matrix as three lines of three numbers (column-vector form, as `matrix`), then, for a
//! camera, the translation as a fourth line, each number with at least 9 significant digits,
//! in the library's double-precision types where it has them. The snippet gives the library
//! what it takes (the quaternion in its order, its vector, its line of a file), so running it
//! checks both our numbers and our reading of the library: CI runs those that install here
//! (`tests/oracles/snippets.py`).
//!
//! The numbers are written in Rust's shortest round-trip form (`{:?}`: `0.1`, `1e-16`), a
//! valid literal in each of these languages, so a snippet carries them exactly.

use super::{Entry, QuatOrder};

/// A snippet: its language (`python`, `javascript`, `cpp`, `rust`, `csharp`, `gdscript`,
/// `matlab`) and its code.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Snippet {
    pub language: &'static str,
    pub code: String,
}

/// A number as a literal (also COLMAP's `images.txt` line, `Entry::colmap_line`).
pub(super) fn n(v: f64) -> String {
    // −0 prints as `-0.0`, which every language reads; only the sign is not worth a line.
    format!("{:?}", if v == 0.0 { 0.0 } else { v })
}

/// Numbers as a comma list of literals.
fn list(vs: &[f64]) -> String {
    vs.iter().map(|v| n(*v)).collect::<Vec<_>>().join(", ")
}

/// three.js's matrices are column-major: the rows of its 3×3 part, printed.
const JS_ROWS: &str = "for (let i = 0; i < 3; i++) console.log([e[i], e[i + 4], e[i + 8]].map((v) => v.toPrecision(17)).join(' '));\n";
const PY_ROWS: &str = "for row in m:\n    print(*(f\"{v:.17g}\" for v in row))\n";
const PY_TRANSLATION: &str = "print(*(f\"{v:.17g}\" for v in t))\n";

/// The snippet of `entry`.
#[must_use]
pub fn snippet(entry: &Entry) -> Snippet {
    let s = entry.system;
    let [w, x, y, z] = QuatOrder::Wxyz.components(entry.quat);
    let xyzw = list(&[x, y, z, w]);
    let wxyz = list(&[w, x, y, z]);
    let t = entry.translation.map(|t| list(&t.to_array())).unwrap_or_default();
    let py = |code: String| Snippet { language: "python", code };
    let js = |code: String| Snippet { language: "javascript", code };
    match s.name {
        "scipy" => py(format!(
            "from scipy.spatial.transform import Rotation\n\n# scipy's as_quat() order: x, y, z, w\nm = Rotation.from_quat([{xyzw}]).as_matrix()\n{PY_ROWS}"
        )),
        "transforms3d" => {
            py(format!("from transforms3d.quaternions import quat2mat\n\n# transforms3d: w, x, y, z\nm = quat2mat([{wxyz}])\n{PY_ROWS}"))
        }
        "mathutils" => py(format!(
            "from mathutils import Quaternion\n\n# Blender: w, x, y, z, in its Z-up world (its glTF importer's axes)\nm = Quaternion(({wxyz})).to_matrix()\n{PY_ROWS}"
        )),
        "jpl" => py(format!(
            "import numpy as np\n\n# JPL (Trawny and Roumeliotis 2005, eq. 78): vector first, scalar last, and\n# C(q) = (2 q4² − 1) I − 2 q4 [q×] + 2 q qᵀ\nx, y, z, q4 = {xyzw}\nq = np.array([x, y, z])\ncross = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])\nm = (2 * q4**2 - 1) * np.eye(3) - 2 * q4 * cross + 2 * np.outer(q, q)\n{PY_ROWS}"
        )),
        "ros" => py(format!(
            "from tf_transformations import quaternion_matrix\n\n# ROS 2 (geometry_msgs/Quaternion): x, y, z, w, in REP-103's Z-up world\nm = quaternion_matrix([{xyzw}])[:3, :3]\n{PY_ROWS}"
        )),
        "eigen" => Snippet {
            language: "cpp",
            code: format!(
                "#include <Eigen/Geometry>\n#include <cstdio>\n\nint main() {{\n  // Eigen's constructor takes w first; coeffs() stores x, y, z, w.\n  Eigen::Quaterniond q({wxyz});\n  Eigen::Matrix3d m = q.toRotationMatrix();\n  for (int i = 0; i < 3; ++i) std::printf(\"%.17g %.17g %.17g\\n\", m(i, 0), m(i, 1), m(i, 2));\n}}\n"
            ),
        },
        "glam" => Snippet {
            language: "rust",
            code: format!(
                "use glam::{{DMat3, DQuat}};\n\nfn main() {{\n    // glam: x, y, z, w\n    let m = DMat3::from_quat(DQuat::from_xyzw({xyzw}));\n    for i in 0..3 {{\n        let r = m.row(i);\n        println!(\"{{:.17e}} {{:.17e}} {{:.17e}}\", r.x, r.y, r.z);\n    }}\n}}\n"
            ),
        },
        "threejs" => js(format!(
            "import * as THREE from 'three';\n\n// three.js: x, y, z, w\nconst q = new THREE.Quaternion({xyzw});\nconst e = new THREE.Matrix4().makeRotationFromQuaternion(q).elements; // column-major\n{JS_ROWS}"
        )),
        "gltf" => js(format!(
            "import * as THREE from 'three';\n\n// A glTF node's rotation is x, y, z, w; three.js reads it as glTF's loader does.\nconst node = {{ rotation: [{xyzw}] }};\nconst q = new THREE.Quaternion().fromArray(node.rotation);\nconst e = new THREE.Matrix4().makeRotationFromQuaternion(q).elements; // column-major\n{JS_ROWS}"
        )),
        "matlab_point" => Snippet {
            language: "matlab",
            code: format!(
                "% MATLAB: w, x, y, z; 'point' rotates points (Hamilton's matrix)\nq = quaternion({wxyz});\nR = rotmat(q, 'point');\nfprintf('%.17g %.17g %.17g\\n', R.');\n"
            ),
        },
        "matlab_frame" => Snippet {
            language: "matlab",
            code: format!(
                "% MATLAB: w, x, y, z; 'frame' rotates the frame (the transposed matrix)\nq = quaternion({wxyz});\nR = rotmat(q, 'frame');\nfprintf('%.17g %.17g %.17g\\n', R.');\n"
            ),
        },
        "unity" => Snippet {
            language: "csharp",
            code: format!(
                "using UnityEngine;\n\npublic class PrintRotation : MonoBehaviour\n{{\n    void Start()\n    {{\n        // Unity: x, y, z, w (single precision only), in its left-handed world (UnityGLTF's axes)\n        var m = Matrix4x4.Rotate(new Quaternion({}));\n        for (int i = 0; i < 3; i++) Debug.Log($\"{{m[i, 0]:G9}} {{m[i, 1]:G9}} {{m[i, 2]:G9}}\");\n    }}\n}}\n",
                floats(&[x, y, z, w])
            ),
        },
        "unreal" => Snippet {
            language: "cpp",
            code: format!(
                "// Unreal: X, Y, Z, W, in its left-handed Z-up world (its glTF plugin's axes).\n// FMatrix multiplies row vectors: row i is the image of axis i, so the column form is its transpose.\nconst FMatrix M = FQuatRotationMatrix(FQuat({xyzw}));\nfor (int32 i = 0; i < 3; ++i)\n{{\n    UE_LOG(LogTemp, Display, TEXT(\"%.17g %.17g %.17g\"), M.M[0][i], M.M[1][i], M.M[2][i]);\n}}\n"
            ),
        },
        "godot" => Snippet {
            language: "gdscript",
            code: format!(
                "extends Node\n\nfunc _ready():\n\t# Godot: x, y, z, w; a Basis's x, y, z are its columns\n\tvar b := Basis(Quaternion({xyzw}))\n\tfor i in 3:\n\t\tprint(String.num(b.x[i], 17), \" \", String.num(b.y[i], 17), \" \", String.num(b.z[i], 17))\n"
            ),
        },
        "opengl" | "nerf" | "opengl_view" => camera_three(entry),
        "opencv" => {
            let r = entry.rodrigues();
            py(format!(
                "import cv2\nimport numpy as np\n\n# OpenCV: world to camera, x right, y down, looking down +z; R as its Rodrigues vector\nrvec = np.array([{}])\nt = np.array([{t}])\nm, _ = cv2.Rodrigues(rvec)\n{PY_ROWS}{PY_TRANSLATION}",
                list(&r.to_array())
            ))
        }
        "colmap" => {
            let line = entry.colmap_line();
            py(format!(
                "import numpy as np\nimport pycolmap\n\n# A line of COLMAP's images.txt: IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME (world to camera)\nline = \"{line}\"\nqw, qx, qy, qz, tx, ty, tz = map(float, line.split()[1:8])\npose = pycolmap.Rigid3d(pycolmap.Rotation3d(np.array([qx, qy, qz, qw])), np.array([tx, ty, tz]))\nm, t = pose.rotation.matrix(), pose.translation\n{PY_ROWS}{PY_TRANSLATION}"
            ))
        }
        "blender_camera" => py(format!(
            "from mathutils import Matrix, Quaternion, Vector\n\n# A Blender camera's matrix_world (camera to world; it looks down its local −Z), Z-up world\nworld = Matrix.LocRotScale(Vector(({t})), Quaternion(({wxyz})), None)\nm, t = world.to_3x3(), world.translation\n{PY_ROWS}{PY_TRANSLATION}"
        )),
        "pytorch3d" => py(format!(
            "import torch\nfrom pytorch3d.transforms import quaternion_to_matrix\n\n# PyTorch3D: w, x, y, z; its cameras take R and T with X_view = X_world @ R + T (row vectors),\n# so R is the transpose of this world-to-camera matrix.\nm = quaternion_to_matrix(torch.tensor([{wxyz}], dtype=torch.float64))\nt = torch.tensor([{t}], dtype=torch.float64)\nR, T = m.T, t  # PerspectiveCameras(R=R[None], T=T[None])\n{}{}",
            PY_ROWS.replace("in row))", "in row.tolist()))"),
            PY_TRANSLATION.replace("in t))", "in t.tolist()))")
        )),
        "unity_camera" => Snippet {
            language: "csharp",
            code: format!(
                "using UnityEngine;\n\npublic class PrintCamera : MonoBehaviour\n{{\n    void Start()\n    {{\n        // Unity: x, y, z, w; a camera looks down its +Z (single precision only)\n        transform.SetPositionAndRotation(new Vector3({}), new Quaternion({}));\n        Matrix4x4 m = transform.localToWorldMatrix;\n        for (int i = 0; i < 3; i++) Debug.Log($\"{{m[i, 0]:G9}} {{m[i, 1]:G9}} {{m[i, 2]:G9}}\");\n        Debug.Log($\"{{m[0, 3]:G9}} {{m[1, 3]:G9}} {{m[2, 3]:G9}}\");\n    }}\n}}\n",
                floats(&entry.translation.unwrap_or_default().to_array()),
                floats(&[x, y, z, w])
            ),
        },
        "unreal_camera" => Snippet {
            language: "cpp",
            code: format!(
                "// Unreal: X, Y, Z, W; a camera looks down its +X. FMatrix multiplies row vectors: row i is\n// the image of axis i, row 3 the translation; the column form is the transpose.\nconst FMatrix M = FTransform(FQuat({xyzw}), FVector({t})).ToMatrixNoScale();\nfor (int32 i = 0; i < 3; ++i)\n{{\n    UE_LOG(LogTemp, Display, TEXT(\"%.17g %.17g %.17g\"), M.M[0][i], M.M[1][i], M.M[2][i]);\n}}\nUE_LOG(LogTemp, Display, TEXT(\"%.17g %.17g %.17g\"), M.M[3][0], M.M[3][1], M.M[3][2]);\n"
            ),
        },
        "ros_optical" => py(format!(
            "from tf_transformations import quaternion_matrix\n\n# ROS 2: the camera's optical frame (z forward, x right, y down) in a REP-103 world,\n# as a transform's rotation (x, y, z, w) and translation\nm = quaternion_matrix([{xyzw}])[:3, :3]\nt = [{t}]\n{PY_ROWS}{PY_TRANSLATION}"
        )),
        other => unreachable!("no snippet for {other}"),
    }
}

/// Single-precision literals (C#'s `0.5f`).
fn floats(vs: &[f64]) -> String {
    vs.iter().map(|v| format!("{}f", n(*v))).collect::<Vec<_>>().join(", ")
}

/// OpenGL's camera (and the view matrix, and NeRF's transforms.json) through three.js, whose
/// camera is OpenGL's: its matrixWorld is camera-to-world, matrixWorldInverse the view matrix.
fn camera_three(entry: &Entry) -> Snippet {
    let (what, matrix) = match entry.system.name {
        "opengl_view" => ("the view matrix (world to camera)", "camera.matrixWorldInverse"),
        "nerf" => ("a transforms.json frame's transform_matrix (camera to world)", "camera.matrixWorld"),
        _ => ("the camera's model matrix (camera to world)", "camera.matrixWorld"),
    };
    // These three systems' world and camera are the lecture's (B = C = I).
    let (eye, q) = (entry.centre(), entry.camera_to_world_quat());
    Snippet {
        language: "javascript",
        code: format!(
            "import * as THREE from 'three';\n\n// An OpenGL camera (three.js's): x right, y up, looking down −z; {what}\nconst camera = new THREE.PerspectiveCamera();\ncamera.position.set({});\ncamera.quaternion.set({}); // x, y, z, w\ncamera.updateMatrixWorld();\nconst e = {matrix}.elements; // column-major\n{JS_ROWS}console.log([e[12], e[13], e[14]].map((v) => v.toPrecision(17)).join(' '));\n",
            list(&eye.to_array()),
            list(&[q.x, q.y, q.z, q.w])
        ),
    }
}
