//! The table of systems for people (`hypercam conventions --table`, `docs/conventions.md`,
//! and from it the site's `conventions.html`, which the page's conventions view links to):
//! written from the table the numbers are computed from, so the words cannot drift from them.

use super::{Direction, Kind, QuatOrder, SYSTEMS, Vectors};

/// The Markdown table: one row a system, in the table's order.
#[must_use]
pub fn table() -> String {
    let mut out = String::from(
        "| `conv=` | kind | q written | world | camera | stores | multiplies | default Euler angles |\n|---|---|---|---|---|---|---|---|\n",
    );
    for s in SYSTEMS {
        let q = match s.quat_order {
            QuatOrder::Wxyz => "w, x, y, z",
            QuatOrder::Xyzw => "x, y, z, w",
        };
        let stores = match (s.kind, s.direction) {
            (Kind::Rotation, _) => "a rotation",
            (Kind::Camera, Direction::CameraToWorld) => "camera to world",
            (Kind::Camera, Direction::WorldToCamera) => "world to camera",
        };
        let vectors = match s.vectors {
            Vectors::Column => "column vectors",
            Vectors::Row => "row vectors",
        };
        let euler = s.euler.map_or_else(
            || "none".to_owned(),
            |e| {
                let axes: Vec<String> = e.order.axes().iter().map(|a| a.letter().to_string()).collect();
                let about = if e.intrinsic { "the turned axes" } else { "the fixed axes" };
                let signs = if e.signs.iter().any(|s| *s < 0.0) { ", some against the right-hand rule" } else { "" };
                format!("{} about {about}{signs}", axes.join(", "))
            },
        );
        let reading = if s.reading == super::Reading::Transposed { " (read as Hamilton's transposed)" } else { "" };
        out.push_str(&format!("| `{}` | {} | {q}{reading} | {} | {} | {stores} | {vectors} | {euler} |\n", s.name, s.kind.name(), s.world, s.camera));
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_table_has_a_row_for_every_system() {
        let t = super::table();
        assert_eq!(t.lines().count(), 2 + super::SYSTEMS.len());
        for s in super::SYSTEMS {
            assert!(t.contains(&format!("| `{}` |", s.name)), "{}", s.name);
        }
        assert!(t.contains("| `jpl` | rotation | x, y, z, w (read as Hamilton's transposed) |"), "{t}");
    }
}
