//! The animations of `render --animate`: a golden per lesson (exact bytes of the APNG and the
//! GIF of its motion, in `snapshots/animations/`; `UPDATE_SNAPSHOTS=1` rewrites them and a
//! mismatch writes `NAME.new.png` / `NAME.new.gif` beside them), and the files decoded with the
//! png and gif crates: frame counts, sizes, delays, looping, and each frame against the still
//! picture of its state.

use std::io::Cursor;
use std::path::PathBuf;

use hypercam_core::animate::{self, Spec};
use hypercam_core::lessons::doublecover::params::Turn;
use hypercam_core::lessons::{LESSONS, Lesson};
use hypercam_core::raster::{self, animation};
use hypercam_core::state::{Animation, State};
use hypercam_tests::{ANIMATION_FPS, ANIMATION_FRAMES, ANIMATION_SIZE};

fn dir() -> PathBuf {
    hypercam_tests::snapshots_dir().join(hypercam_tests::ANIMATIONS)
}

/// Every lesson's animation (its `Info`'s), by the lesson's name.
fn animations() -> impl Iterator<Item = (&'static str, Animation)> {
    LESSONS.iter().map(|l: &&dyn Lesson| (l.info().name, l.info().animation))
}

/// The frames' states of an animation with `n` frames.
fn states(a: &Animation, n: usize) -> Vec<State> {
    let base = State::parse(a.state).unwrap_or_else(|e| panic!("{}: {e}", a.state)).state;
    let spec = Spec::parse(a.spec).unwrap_or_else(|e| panic!("{}: {e}", a.spec));
    let (frames, warnings) = animate::frames(&base, &spec, n).unwrap_or_else(|e| panic!("{}: {e}", a.spec));
    assert!(warnings.is_empty(), "{}: {warnings:?}", a.spec);
    frames.into_iter().map(|f| f.state).collect()
}

/// The double cover's animation (two full turns), for the tests of the encoders.
fn turn() -> Animation {
    hypercam_core::lessons::find(hypercam_core::lessons::doublecover::NAME).expect("the double cover").info().animation
}

/// The still picture of each state, RGBA.
fn stills(states: &[State], (w, h): (u32, u32)) -> Vec<Vec<u8>> {
    states
        .iter()
        .map(|s| raster::render_state(s, hypercam_core::exercises::card::of(s).expect("posed").as_ref(), w, h, None).expect("render").data().to_vec())
        .collect()
}

struct Apng {
    width: u32,
    height: u32,
    plays: u32,
    /// Each frame's delay as (numerator, denominator) seconds, and its RGB.
    frames: Vec<((u16, u16), Vec<u8>)>,
}

fn decode_apng(bytes: &[u8]) -> Apng {
    let mut reader = png::Decoder::new(Cursor::new(bytes)).read_info().expect("APNG header");
    let info = reader.info();
    let (width, height) = (info.width, info.height);
    let actl = info.animation_control.expect("an acTL chunk: animated");
    let mut frames = Vec::new();
    for _ in 0..actl.num_frames {
        let mut buf = vec![0; reader.output_buffer_size().expect("size")];
        let out = reader.next_frame(&mut buf).expect("frame");
        let fctl = reader.info().frame_control.expect("an fcTL chunk a frame");
        assert_eq!((fctl.width, fctl.height, fctl.x_offset, fctl.y_offset), (width, height, 0, 0), "whole frames");
        assert_eq!(out.color_type, png::ColorType::Rgb);
        buf.truncate(out.buffer_size());
        frames.push(((fctl.delay_num, fctl.delay_den), buf));
    }
    Apng { width, height, plays: actl.num_plays, frames }
}

struct Gif {
    width: u16,
    height: u16,
    repeat: gif::Repeat,
    /// Each frame's delay (hundredths of a second) and its RGBA, as shown: the frame over the
    /// ones before (disposal keep), its transparent pixels showing what was there.
    frames: Vec<(u16, Vec<u8>)>,
    /// How many pixels each frame writes (the others are transparent: unchanged).
    written: Vec<usize>,
}

fn decode_gif(bytes: &[u8]) -> Gif {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(Cursor::new(bytes)).expect("GIF header");
    let (width, height) = (decoder.width(), decoder.height());
    let (mut frames, mut written) = (Vec::new(), Vec::new());
    let mut canvas = vec![0u8; usize::from(width) * usize::from(height) * 4];
    while let Some(frame) = decoder.read_next_frame().expect("frame") {
        assert_eq!((frame.left, frame.top, frame.width, frame.height), (0, 0, width, height), "whole frames");
        assert_eq!(frame.dispose, gif::DisposalMethod::Keep);
        let mut count = 0;
        for (c, p) in canvas.chunks_exact_mut(4).zip(frame.buffer.chunks_exact(4)) {
            if p[3] != 0 {
                c.copy_from_slice(p);
                count += 1;
            }
        }
        frames.push((frame.delay, canvas.clone()));
        written.push(count);
    }
    Gif { width, height, repeat: decoder.repeat(), frames, written }
}

#[test]
fn every_lesson_s_animation_is_in_the_lesson_and_moves() {
    for (name, a) in animations() {
        let frames = states(&a, 3);
        assert!(frames.iter().all(|s| s.lesson.is_some_and(|l| l.info().name == name)), "{name}: the frames are in the lesson");
        assert_ne!(frames[0], frames[2], "{name}: something moves");
    }
}

#[test]
fn animations_match_their_goldens() {
    let update = std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v == "1");
    std::fs::create_dir_all(dir()).expect("animations dir");
    let (w, h) = ANIMATION_SIZE;
    let mut failures = Vec::new();
    for (lesson, a) in animations() {
        let frames = states(&a, ANIMATION_FRAMES);
        let apng = animation::apng(&frames, w, h, None, ANIMATION_FPS).expect("APNG");
        let gif = animation::gif(&frames, w, h, None, ANIMATION_FPS).expect("GIF");
        for (ext, bytes) in [("png", &apng), ("gif", &gif)] {
            let golden = dir().join(format!("{lesson}.{ext}"));
            let new = dir().join(format!("{lesson}.new.{ext}"));
            let _ = std::fs::remove_file(&new);
            if update {
                std::fs::write(&golden, bytes).expect("write golden");
                continue;
            }
            match std::fs::read(&golden) {
                Ok(g) if &g == bytes => {}
                Ok(_) => {
                    std::fs::write(&new, bytes).expect("write .new");
                    failures.push(format!("{lesson}.{ext}: the bytes differ from the golden (see {})", new.display()));
                }
                Err(_) => {
                    std::fs::write(&new, bytes).expect("write .new");
                    failures.push(format!("{lesson}.{ext}: no golden (run with UPDATE_SNAPSHOTS=1 to create it)"));
                }
            }
        }
    }
    assert!(failures.is_empty(), "animation golden mismatches:\n  {}", failures.join("\n  "));
}

#[test]
fn the_goldens_are_small_and_each_belongs_to_a_lesson() {
    for entry in std::fs::read_dir(dir()).expect("animations dir") {
        let entry = entry.expect("entry");
        let name = entry.file_name().into_string().expect("utf-8 name");
        if name.contains(".new.") {
            continue;
        }
        let stem = name.strip_suffix(".png").or_else(|| name.strip_suffix(".gif")).unwrap_or_else(|| panic!("{name}: not an animation golden"));
        assert!(animations().any(|(lesson, _)| lesson == stem), "{name} is no lesson's animation: remove it");
        let len = entry.metadata().expect("metadata").len();
        assert!(len <= 120 * 1024, "{name} is {len} bytes");
    }
}

#[test]
fn an_apng_holds_every_frame_exactly_at_its_rate_looping() {
    let (w, h) = (200, 120);
    for (lesson, a) in animations() {
        let frames = states(&a, 4);
        let decoded = decode_apng(&animation::apng(&frames, w, h, None, 25).expect("APNG"));
        assert_eq!((decoded.width, decoded.height, decoded.plays), (w, h, 0), "{lesson}: size, forever");
        assert_eq!(decoded.frames.len(), 4, "{lesson}");
        for (k, ((delay, picture), still)) in decoded.frames.iter().zip(stills(&frames, (w, h))).enumerate() {
            assert_eq!(*delay, (1, 25), "{lesson} frame {k}: 1/25 s");
            let rgb: Vec<u8> = still.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
            assert!(still.chunks_exact(4).all(|p| p[3] == 255), "{lesson} frame {k}: the still is opaque");
            assert!(picture == &rgb, "{lesson} frame {k}: the APNG frame is the still of its state, pixel for pixel");
        }
    }
}

#[test]
fn a_gif_holds_every_frame_at_its_rate_looping_close_to_the_still() {
    let (w, h) = (320, 180);
    let frames = states(&turn(), 7);
    let bytes = animation::gif(&frames, w, h, None, 30).expect("GIF");
    let decoded = decode_gif(&bytes);
    assert_eq!((decoded.width, decoded.height), (320, 180));
    assert_eq!(decoded.repeat, gif::Repeat::Infinite);
    assert_eq!(decoded.frames.len(), 7);
    assert_eq!(decoded.written[0], (w * h) as usize, "the first frame is whole");
    assert!(decoded.written[1..].iter().all(|n| *n < (w * h) as usize / 2), "then only what changed: {:?}", decoded.written);
    let delays: Vec<u16> = decoded.frames.iter().map(|f| f.0).collect();
    assert_eq!(delays, [3, 4, 3, 3, 4, 3, 3], "30 fps in hundredths: 7 frames in 0.23 s");
    // The palette: how far each frame is from the still, per channel.
    for (k, ((_, picture), still)) in decoded.frames.iter().zip(stills(&frames, (w, h))).enumerate() {
        let (mut exact, mut sum, mut worst) = (0usize, 0u64, 0u8);
        for (p, s) in picture.chunks_exact(4).zip(still.chunks_exact(4)) {
            let d = (0..3).map(|c| p[c].abs_diff(s[c])).max().unwrap_or(0);
            exact += usize::from(d == 0);
            sum += u64::from(d);
            worst = worst.max(d);
        }
        let n = (w * h) as usize;
        let (share, mean) = (exact as f64 / n as f64, sum as f64 / n as f64);
        println!("GIF frame {k}: {:.1}% of pixels exact, mean error {mean:.2}, worst {worst} levels", 100.0 * share);
        assert!(share > 0.8 && mean < 2.0, "frame {k}: {:.1}% exact, mean error {mean:.2}", 100.0 * share);
    }
    assert_eq!(bytes, animation::gif(&frames, w, h, None, 30).expect("GIF"), "the same frames, the same bytes");
}

#[test]
fn a_turn_over_the_open_range_loops_without_a_repeated_frame() {
    let a = turn();
    let open = Animation { spec: "turn=0..<720", ..a };
    let closed = states(&a, 4);
    let looped = states(&open, 4);
    let turns = |states: &[State]| states.iter().map(|s| s.params.get::<Turn>().0).collect::<Vec<_>>();
    assert_eq!(closed[3].orientation(), closed[0].orientation(), "720° is where it started: a closed range shows it twice");
    assert_eq!(turns(&looped), [0.0, 180.0, 360.0, 540.0]);
    assert_eq!(turns(&closed), [0.0, 240.0, 480.0, 720.0]);
}
