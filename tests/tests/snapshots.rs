//! Snapshot tests: every named state rendered with tiny-skia and compared exactly with its
//! committed golden. `UPDATE_SNAPSHOTS=1 cargo test -p hypercam-tests` rewrites the goldens;
//! a mismatch writes `NAME.new.png` and `NAME.diff.png` beside the golden and fails.
//! Exact comparison is sound because tiny-skia is deterministic (identical bytes across runs,
//! optimisation levels and CPUs; see shared notes), and so is the maths feeding it.

use std::path::PathBuf;

use hypercam_core::exercises;
use hypercam_core::raster;
use hypercam_core::state::State;
use hypercam_tests::{MAX_GOLDEN_BYTES, SIZE, Snapshot, golden_files, snapshots, snapshots_dir};

fn dir() -> PathBuf {
    snapshots_dir()
}

fn render(s: &Snapshot) -> tiny_skia::Pixmap {
    let parsed = State::parse(s.state).unwrap_or_else(|e| panic!("{}: {e}", s.name));
    assert!(parsed.warnings.is_empty(), "{}: {:?}", s.name, parsed.warnings);
    let (w, h) = SIZE;
    // An exercise's card is drawn below the views, as `hypercam render` draws it.
    let card = exercises::card::of(&parsed.state).unwrap_or_else(|e| panic!("{}: {e}", s.name));
    raster::render_state(&parsed.state, card.as_ref(), w, h, None).expect("render")
}

#[test]
fn snapshots_match_their_goldens() {
    let update = std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v == "1");
    let mut failures = Vec::new();
    for s in &snapshots() {
        let golden_path = dir().join(format!("{}.png", s.name));
        let new_path = dir().join(format!("{}.new.png", s.name));
        let diff_path = dir().join(format!("{}.diff.png", s.name));
        let _ = std::fs::remove_file(&new_path);
        let _ = std::fs::remove_file(&diff_path);
        // A new lesson's folder (`lesson-NAME/`) is made with its first golden.
        std::fs::create_dir_all(golden_path.parent().expect("a folder")).expect("the golden's folder");
        let image = render(s);
        let png = raster::encode_png(&image);
        if update {
            std::fs::write(&golden_path, &png).expect("write golden");
            continue;
        }
        let Ok(golden_bytes) = std::fs::read(&golden_path) else {
            std::fs::write(&new_path, &png).expect("write .new.png");
            failures.push(format!("{}: no golden (run with UPDATE_SNAPSHOTS=1 to create it)", s.name));
            continue;
        };
        let golden = raster::decode_png(&golden_bytes).expect("decode golden");
        let (differing, diff) = raster::diff_image(&golden, &image);
        if differing > 0 {
            std::fs::write(&new_path, &png).expect("write .new.png");
            std::fs::write(&diff_path, raster::encode_png(&diff)).expect("write .diff.png");
            failures.push(format!("{}: {differing} pixels differ (see {})", s.name, diff_path.display()));
        }
    }
    assert!(failures.is_empty(), "snapshot mismatches:\n  {}", failures.join("\n  "));
}

#[test]
fn snapshot_names_are_unique_and_goldens_are_small() {
    let all = snapshots();
    let mut names: Vec<&str> = all.iter().map(|s| s.name.as_str()).collect();
    names.sort_unstable();
    let count = names.len();
    names.dedup();
    assert_eq!(names.len(), count, "duplicate snapshot names");
    for s in &all {
        if let Ok(meta) = std::fs::metadata(dir().join(format!("{}.png", s.name))) {
            assert!(meta.len() as usize <= MAX_GOLDEN_BYTES, "{}.png is {} bytes (budget {MAX_GOLDEN_BYTES})", s.name, meta.len());
        }
    }
}

#[test]
fn every_golden_belongs_to_a_snapshot() {
    let goldens: Vec<String> = golden_files("png").into_iter().filter(|g| !g.ends_with(".new") && !g.ends_with(".diff")).collect();
    for g in &goldens {
        assert!(snapshots().iter().any(|s| s.name == *g), "tests/snapshots/{g}.png has no entry in snapshots(): remove it");
    }
}
