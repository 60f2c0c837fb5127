//! The named states of the snapshot tests: each is rendered by the tiny-skia renderer and
//! compared pixel for pixel with `tests/snapshots/FOLDER/NAME.png` (and a few as SVG, compared
//! as text with `FOLDER/NAME.svg`: [`SVG_GOLDENS`]). A folder is what the goldens show: the
//! core's conventions, the presentation (views, scale), the themes, the exercises' cards
//! (`exercises/`), a lesson's key states (`lesson-NAME/`), the lessons' animations
//! (`animations/`).
//!
//! The state string is exactly what a lecturer would put in the URL hash or give the CLI
//! (`hypercam render 'STATE' -o NAME.png --size 800x450` makes the same picture); which views
//! it shows, at which `scale=` and in which `theme=`, is part of the state.

use hypercam_core::lessons::key_states;

pub mod xml;

/// One snapshot: its golden's path in `tests/snapshots/` without the extension
/// (`FOLDER/NAME`), and a state string.
#[derive(Clone, Debug)]
pub struct Snapshot {
    pub name: String,
    pub state: &'static str,
}

/// The size of every snapshot, in pixels (at scale 1: widths and text at their CSS size).
pub const SIZE: (u32, u32) = (800, 450);

/// A golden may take at most this many bytes, so the repository stays small.
pub const MAX_GOLDEN_BYTES: usize = 160 * 1024;

/// The snapshots whose SVG is a golden too (`tests/tests/svg.rs`): the default, one view alone,
/// the hypersphere alone, and a lesson in the dark theme. Few, since each is some 20 to 100 KB
/// of text (without the embedded font, which is the same in every file and checked apart).
pub const SVG_GOLDENS: &[&str] = &["conventions/identity", "presentation/camera-only", "presentation/hypersphere-only", "themes/theme-dark-algebra"];

/// A named state, and the folder of `tests/snapshots/` its golden is in (what it shows).
#[derive(Clone, Copy, Debug)]
pub struct Named {
    pub folder: &'static str,
    pub name: &'static str,
    pub state: &'static str,
}

const fn named(folder: &'static str, name: &'static str, state: &'static str) -> Named {
    Named { folder, name, state }
}

/// The states of the core's conventions; [`snapshots`] adds every lesson's key states.
pub const NAMED: &[Named] = &[
    named("conventions", "identity", ""),
    named("conventions", "x-90", "q=1,1,0,0"),
    named("conventions", "y-90", "q=1,0,1,0"),
    named("conventions", "z-90", "q=1,0,0,1"),
    named("conventions", "y-180", "q=0,0,1,0"),
    named("conventions", "gimbal-lock-yxz", "model=euler&euler=30,-90,0"),
    named("conventions", "polar-pole", "model=polar&polar=40,90,5"),
    named("conventions", "q", "q=0.5,0.5,0.5,0.5"),
    named("conventions", "minus-q", "q=-0.5,-0.5,-0.5,-0.5"),
    named("conventions", "slerp-midpoint", "a=1,1,0,0&b=0,0,0,1&t=0.5"),
    // A turn about world Y of a camera pitched by 50°: a curve on S³ that passes through no axis.
    named(
        "conventions",
        "trail",
        "q=0.3686,0.1719,0.828,-0.3861&trail=0.9063,0.4226,0,0;0.9013,0.4203,0.0947,-0.0442;\
0.8865,0.4134,0.1884,-0.0879;0.8619,0.4019,0.2801,-0.1306;0.828,0.3861,0.3686,-0.1719;0.7849,0.366,0.4532,-0.2113;\
0.7332,0.3419,0.5327,-0.2484;0.6735,0.3141,0.6064,-0.2828;0.6064,0.2828,0.6735,-0.3141;0.5327,0.2484,0.7332,-0.3419;\
0.4532,0.2113,0.7849,-0.366;0.3686,0.1719,0.828,-0.3861",
    ),
    named("presentation", "camera-only", "q=0.9,0.2,0.35,0.1&fov=45&views=camera"),
    named("presentation", "hypersphere-only", "q=-0.3,0.5,0.7,0.4&views=hypersphere"),
    // Presentation: which views (laid out to fill the frame), and text and lines twice as large
    // (an 800x450 picture at scale=2 is laid out like a 400x225 embed: the captions shorten).
    named("presentation", "views-world-camera", "q=0.9,0.2,0.35,0.1&views=world,camera"),
    named("presentation", "views-camera-hypersphere", "lesson=doublecover&q=0.5,0.5,0.5,0.5&views=camera,hypersphere"),
    named("presentation", "scale-2", "lesson=euler&model=euler&euler=30,-90,0&scale=2"),
    // The three themes on one picture with most of the colour roles (axes, shells, q and −q, the
    // keys a and b, slerp, nlerp and lerp), then the Euler lock on a washed-out projector
    // (rings, the lost axis), the algebra lesson in a dark hall (q1, q2, the products, the two
    // ghosts) and the arcball lesson's overlay in contrast (no veil, thick arcs).
    named("themes", "theme-light", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=light"),
    named("themes", "theme-dark", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=dark"),
    named("themes", "theme-contrast", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=contrast"),
    named("themes", "theme-contrast-euler-lock", "lesson=euler&model=euler&euler=30,-90,0&theme=contrast"),
    named("themes", "theme-dark-algebra", "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0&theme=dark"),
    named("themes", "theme-contrast-arcball", "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4&theme=contrast"),
    // An exercise of each kind (its first seed), its card below the views: what a picture of it
    // on a slide or a sheet shows. Then givens written out (in the keys line too), a card in the
    // dark theme, and one too long for its share of the picture (scale=2: it ends in "…").
    named("exercises", "reach", "ex=reach"),
    named("exercises", "quat", "ex=quat"),
    named("exercises", "euler", "ex=euler"),
    named("exercises", "matrix", "ex=matrix"),
    named("exercises", "axisangle", "ex=axisangle"),
    named("exercises", "product", "ex=product"),
    named("exercises", "slerp", "ex=slerp"),
    named("exercises", "ndc", "ex=ndc"),
    named("exercises", "arcball", "ex=arcball"),
    named("exercises", "quat-written", "ex=quat&ex_euler=90,0,45&ex_order=ZYX&ex_frame=extrinsic"),
    named("exercises", "arcball-dark", "ex=arcball&seed=2&theme=dark"),
    named("exercises", "ndc-scale-2", "ex=ndc&seed=3&scale=2"),
];

/// Every snapshot: the named states (in their folders), then each lesson's key states
/// (`lesson-NAME/KEY`, a folder a lesson), walked from the lesson registry so that no lesson can
/// go without its goldens.
#[must_use]
pub fn snapshots() -> Vec<Snapshot> {
    let named = NAMED.iter().map(|n| Snapshot { name: format!("{}/{}", n.folder, n.name), state: n.state });
    let lessons = key_states().map(|(l, key, state)| Snapshot { name: format!("lesson-{}/{key}", l.info().name), state });
    named.chain(lessons).collect()
}

/// The folder of the animation goldens (`NAME.png` and `NAME.gif`, a lesson's each).
pub const ANIMATIONS: &str = "animations";

/// `tests/snapshots/`.
#[must_use]
pub fn snapshots_dir() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("snapshots")
}

/// The still goldens of extension `ext` in the snapshot folders (not the animations'), as
/// `FOLDER/NAME` without the extension, and the loose files beside the folders (there should be
/// none: every golden is in the folder of what it shows).
#[must_use]
pub fn golden_files(ext: &str) -> Vec<String> {
    let mut out = Vec::new();
    let names = |dir: &std::path::Path| -> Vec<(String, bool)> {
        let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        entries.map(|e| e.expect("entry")).map(|e| (e.file_name().into_string().expect("utf-8 name"), e.path().is_dir())).collect()
    };
    for (folder, is_dir) in names(&snapshots_dir()) {
        if !is_dir {
            out.extend(folder.strip_suffix(&format!(".{ext}")).map(str::to_owned));
            continue;
        }
        if folder == ANIMATIONS {
            continue;
        }
        for (name, _) in names(&snapshots_dir().join(&folder)) {
            out.extend(name.strip_suffix(&format!(".{ext}")).map(|stem| format!("{folder}/{stem}")));
        }
    }
    out.sort();
    out
}

/// The size of the animation goldens (small: each golden holds several frames).
pub const ANIMATION_SIZE: (u32, u32) = (320, 180);
/// The frames of each animation golden, and their rate.
pub const ANIMATION_FRAMES: usize = 3;
pub const ANIMATION_FPS: u32 = 10;
