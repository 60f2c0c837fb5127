//! Benchmarks that print figures: `npm run bench` (release build).
//!
//! Each figure is a median of repeated runs, and the render times are also given as a ratio
//! against a 960x540 baseline measured in the same run, so the numbers compare across
//! machines better than raw milliseconds.

use std::time::Instant;

use hypercam_core::animate::{self, Spec};
use hypercam_core::lessons::LESSONS;
use hypercam_core::raster;
use hypercam_core::report::report;
use hypercam_core::scene;
use hypercam_core::state::State;

const STATES: &[&str] = &[
    "",
    "q=1,1,0,0",
    "model=euler&euler=30,90,0",
    "model=polar&polar=40,90,5",
    "a=1,0,0,0&b=0.5,0.5,0.5,0.5&t=0.5",
    "q=-0.3,0.5,0.7,0.4&fov=45&near=0.5&far=20&sphere=0.9,0.1,0.3,0",
];

/// Median milliseconds of `runs` calls of `f`.
fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn render_ms(state: &State, w: u32, h: u32, runs: usize) -> (f64, usize) {
    let scale = scene::default_scale(w, h);
    let mut png_len = 0;
    let ms = median_ms(runs, || {
        let panels = scene::panels(state, None, w, h, scale);
        let pixmap = raster::render_panels(&panels, state.presentation.theme.palette(), w, h, scale as f32).expect("render");
        std::hint::black_box(&pixmap);
    });
    let panels = scene::panels(state, None, w, h, scale);
    if let Ok(p) = raster::render_panels(&panels, state.presentation.theme.palette(), w, h, scale as f32) {
        png_len = raster::encode_png(&p).len();
    }
    (ms, png_len)
}

/// The 10 s 1080p animation of the double cover's two turns, `turn=0..<720` over 300 frames at
/// 30 fps, as a GIF and as an APNG: render and encode ms a frame, the total and the file, against
/// a still 1080p render + PNG measured in the same run. The turn is steady, so every second of
/// it is alike: the first second (30 frames), times 10, stands for the whole (a GIF frame holds
/// what changed since the one before, so the frames measured must be consecutive); set
/// `HYPERCAM_BENCH_FULL=1` to encode all 300.
fn animation_figures() {
    let full = std::env::var_os("HYPERCAM_BENCH_FULL").is_some_and(|v| v == "1");
    let (w, h, n, fps) = (1920, 1080, 300, 30);
    let base = State::parse("lesson=doublecover&q=0.5,0.5,0.5,0.5").expect("bench state").state;
    let spec = Spec::parse("turn=0..<720").expect("bench spec");
    let (frames, _) = animate::frames(&base, &spec, n).expect("bench frames");
    let chosen: Vec<&State> = frames.iter().take(if full { n } else { n / 10 }).map(|f| &f.state).collect();
    let still = median_ms(5, || {
        let p = raster::render_state(chosen[1], None, w, h, None).expect("render");
        std::hint::black_box(raster::encode_png(&p));
    });
    let count = u32::try_from(chosen.len()).expect("frames");
    let mut gif = raster::animated_gif::GifWriter::new(Vec::new(), w, h, fps).expect("gif");
    let mut apng_bytes = Vec::new();
    let mut apng = raster::apng::ApngWriter::new(&mut apng_bytes, w, h, count, fps).expect("apng");
    let (mut render, mut gif_ms, mut apng_ms) = (0.0, 0.0, 0.0);
    let ms = |t: Instant| t.elapsed().as_secs_f64() * 1e3;
    for s in &chosen {
        let t = Instant::now();
        let p = raster::render_state(s, None, w, h, None).expect("render");
        render += ms(t);
        let t = Instant::now();
        gif.push(&p).expect("gif frame");
        gif_ms += ms(t);
        let t = Instant::now();
        apng.push(&p).expect("apng frame");
        apng_ms += ms(t);
    }
    let gif_len = gif.finish().expect("gif").len();
    apng.finish().expect("apng");
    let k = f64::from(count);
    let scale = n as f64 / k;
    let (r, g, a) = (render / k, gif_ms / k, apng_ms / k);
    let how = if full { "all 300 frames".to_owned() } else { format!("the first {count} frames, times {scale:.0}") };
    println!("animation {w}x{h}, {n} frames at {fps} fps (10 s) of turn=0..<720, measured on {how}:");
    println!("  still render + PNG (baseline): {still:.1} ms");
    println!(
        "  GIF:  render {r:.1} + encode {g:.1} = {:.1} ms a frame ({:.2}x the still); {:.1} s in all; {:.1} MB",
        r + g,
        (r + g) / still,
        (r + g) * n as f64 / 1e3,
        gif_len as f64 * scale / 1048576.0
    );
    println!(
        "  APNG: render {r:.1} + encode {a:.1} = {:.1} ms a frame ({:.2}x the still); {:.1} s in all; {:.1} MB",
        r + a,
        (r + a) / still,
        (r + a) * n as f64 / 1e3,
        apng_bytes.len() as f64 * scale / 1048576.0
    );
}

fn main() {
    let states: Vec<State> = STATES.iter().map(|s| State::parse(s).expect("bench state").state).collect();

    let n = 2000;
    let ms = median_ms(9, || {
        for _ in 0..n {
            for s in STATES {
                let st = State::parse(s).expect("parse");
                std::hint::black_box(st.state.to_string());
            }
        }
    });
    println!("state parse+print: {:.2} µs per state", ms * 1e3 / (n * STATES.len()) as f64);

    let ms = median_ms(9, || {
        for s in &states {
            std::hint::black_box(report(s).to_text());
        }
    });
    println!("inspect report: {:.1} µs per state", ms * 1e3 / states.len() as f64);

    let ms = median_ms(21, || {
        for s in &states {
            std::hint::black_box(scene::panels(s, None, 1920, 1080, 2.0));
        }
    });
    let prims: usize = scene::panels(&states[0], None, 1920, 1080, 2.0).iter().map(|p| p.view.list.len()).sum();
    println!("display lists (3 views): {:.3} ms per state, {prims} primitives for the default state", ms / states.len() as f64);

    // Each lesson's opening state against the free camera's default state, in the same run:
    // the lessons' extra views, overlays and report objects, as ratios.
    let free = &states[0];
    let lists = |s: &State| {
        median_ms(41, || {
            std::hint::black_box(scene::panels(s, None, 1920, 1080, 2.0));
        })
    };
    let reports = |s: &State| {
        median_ms(41, || {
            std::hint::black_box(report(s).to_text());
        })
    };
    let (free_lists, free_report, (free_render, _)) = (lists(free), reports(free), render_ms(free, 960, 540, 9));
    println!("free camera: display lists {free_lists:.3} ms, report {:.1} µs, render 960x540 {free_render:.1} ms", free_report * 1e3);
    for l in LESSONS {
        let s = State::parse(l.info().state).expect("lesson state").state;
        let (d, r, (p, _)) = (lists(&s), reports(&s), render_ms(&s, 960, 540, 9));
        println!(
            "lesson {:<12} display lists {d:.3} ms ({:.2}x), report {:.1} µs ({:.2}x), render {p:.1} ms ({:.2}x)",
            l.info().name,
            d / free_lists,
            r * 1e3,
            r / free_report,
            p / free_render
        );
    }

    let state = &states[5];
    let (base, _) = render_ms(state, 960, 540, 15);
    println!("render 960x540 (baseline): {base:.1} ms");
    for (w, h) in [(1920, 1080), (3840, 2160)] {
        let (ms, png) = render_ms(state, w, h, 7);
        let pixels = f64::from(w * h) / f64::from(960 * 540);
        println!("render {w}x{h}: {ms:.1} ms = {:.2}x the baseline for {pixels:.0}x its pixels; PNG {:.0} KB", ms / base, png as f64 / 1024.0);
    }

    png_figures(state);
    animation_figures();
}

/// The PNG writer (`raster::encode_png`, our own) against the `png` crate's encoder as
/// tiny-skia called it until issue 20 (straight RGBA, `Balanced`, adaptive filters), on the
/// same pictures in the same run: ms and bytes, and their ratios.
fn png_figures(state: &State) {
    for (w, h) in [(1280, 720), (1920, 1080), (3840, 2160)] {
        let p = raster::render_state(state, None, w, h, None).expect("render");
        let ours_len = raster::encode_png(&p).len();
        let ours = median_ms(7, || {
            std::hint::black_box(raster::encode_png(&p));
        });
        let crate_png = || {
            let rgba: Vec<u8> = p
                .pixels()
                .iter()
                .flat_map(|c| {
                    let c = c.demultiply();
                    [c.red(), c.green(), c.blue(), c.alpha()]
                })
                .collect();
            let mut out = Vec::new();
            let mut e = png::Encoder::new(&mut out, w, h);
            e.set_color(png::ColorType::Rgba);
            e.set_depth(png::BitDepth::Eight);
            e.set_compression(png::Compression::Balanced);
            e.write_header().and_then(|mut wr| wr.write_image_data(&rgba)).expect("png crate");
            out
        };
        let base_len = crate_png().len();
        let base = median_ms(7, || {
            std::hint::black_box(crate_png());
        });
        println!(
            "PNG {w}x{h}: ours {ours:.1} ms, {:.0} KB; the png crate (baseline) {base:.1} ms, {:.0} KB: {:.2}x the time, {:.2}x the bytes",
            ours_len as f64 / 1024.0,
            base_len as f64 / 1024.0,
            ours / base,
            ours_len as f64 / base_len as f64
        );
    }
}
