//! `hypercam`: a state string to a PNG or an SVG (the same picture), or to the JSON of its
//! numbers.
//!
//! ```text
//! hypercam render STATE -o out.png|out.svg [--view VIEWS] [--size WxH] [--scale S]
//! hypercam render STATE --animate KEY=FROM..TO [--frames N] [--fps F] -o out.gif|out.png|DIR/
//! hypercam inspect STATE [--conv NAME]
//! hypercam conventions STATE | --which QUAT MATRIX|EULER|COLMAP_LINE | --table
//! hypercam lessons [--table]
//! hypercam keys [LESSON | exercise]
//! hypercam exercise KIND[,KIND...] [--seed N | --for NAME | --roster FILE] [--count K] [--format json|md] [--answers]
//! hypercam check STATE ANSWER
//! hypercam check --csv FILE [--for-roster]
//! ```
//! `--animate` sweeps one number of the state over the frames (see `hypercam_core::animate`):
//! an animated GIF, an APNG, or a folder of `frame-0001.png`…, each frame drawn as a still.
//!
//! Exit status: 0 on success, 2 for a bad STATE or bad arguments (one line on stderr naming
//! what is wrong), 1 when the picture cannot be written, or when `check`'s ANSWER is wrong.

use std::process::ExitCode;

use hypercam_core::animate::{self, Spec};
use hypercam_core::conventions;
use hypercam_core::exercises::{self, Exercise, class, sheet};
use hypercam_core::json::Json;
use hypercam_core::lessons::{LESSONS, find};
use hypercam_core::presentation::Views;
use hypercam_core::raster;
use hypercam_core::report::report;
use hypercam_core::state::State;
use hypercam_core::state::keys::table;
use hypercam_core::svg;

const USAGE: &str = "usage:
  hypercam render STATE -o out.png|out.svg [--view VIEWS] [--size WxH] [--scale S]
  hypercam render STATE --animate KEY=FROM..TO [--frames N] [--fps F] -o out.gif|out.png|DIR/
  hypercam inspect STATE [--conv NAME]
  hypercam conventions STATE | --which QUAT MATRIX|EULER|COLMAP_LINE | --table
  hypercam lessons [--table]
  hypercam keys [LESSON | exercise]
  hypercam exercise KIND[,KIND...] [--seed N | --for NAME | --roster FILE] [--count K] [--format json|md] [--answers]
  hypercam check STATE ANSWER
  hypercam check --csv FILE [--for-roster]
STATE is the demo's state string (the page's URL hash), e.g. 'model=euler&euler=30,90,0'.
Quote it: '&' means something to the shell. The empty string '' is the default state.
--view VIEWS overrides the state's views=: a comma list of world, camera, hypersphere (or both).
--scale S is device px per CSS px (default: 1 per 540 px of the shorter side), times scale=.
-o NAME.svg writes the same picture as vectors and text (the font embedded), for LaTeX and slides.
An exercise's state (ex=KIND) is drawn with its card below the views: its question, never its answer.
--animate sweeps one number of STATE: KEY=FROM..TO (turn=0..720, t=0..1, replay=0..1, fov=30..90),
  KEY.C=FROM..TO for the C-th number of a tuple (euler.3=0..90, polar.el=0..90, p1.x=-0.5..0.5)
  or KEY=F1,F2..T1,T2 for all of it (p1=0,0..0.5,0.3). FROM..TO includes TO; FROM..<TO stops a
  step short, for a seamless loop (turn=0..<720). --frames N: 2 to 1000 (60); --fps F: 1 to 50 (30).
  -o NAME.gif: a looping GIF; NAME.png: a looping APNG; DIR/: DIR/frame-0001.png, ... (no rate).
exercise prints K exercises (1) of the kinds in turn (reach, quat, euler, matrix, axisangle,
  product, slerp, ndc, arcball), on seeds N, N+1, ... (1); --for NAME takes a student's own seed
  from their name, --roster FILE does it for each name of a one-column CSV; --answers adds the answers.
check marks ANSWER (q=w,x,y,z, euler=A,B,C, m= nine numbers row by row, or ndc=x,y,z) to the
  exercise of STATE and prints the verdict as JSON: exit 0 right, 1 wrong, 2 unreadable.
  --csv FILE marks a class: a CSV with the header student,state,answer goes to stdout with
  correct,error,diagnosis added, a summary to stderr; --for-roster marks a state that --for STUDENT
  does not make wrong_exercise. Exit 0 when the file was read.
conventions prints the camera of STATE as each system writes it (scipy, eigen, ..., opencv, colmap,
  ...): its quaternion in the system's order, the stored matrix and translation, its axes, its
  default Euler angles; inspect --conv NAME adds that one system's entry as `convention`.
  --which QUAT MATRIX (4 and 9 numbers, the matrix row by row, as your code printed them) lists
  the systems in which the two agree, and says what no such pair can tell apart; beside the
  quaternion, 3 numbers are Euler angles (degrees or radians, in the system's default sequence)
  and a line of COLMAP's images.txt is a camera (which systems read QUAT as that camera).
  --table prints the table of systems in Markdown (docs/conventions.md holds it).";

/// The largest picture side accepted (tiny-skia allocates width x height x 4 bytes).
const MAX_SIDE: u32 = 8192;

/// A failure, with the exit status it maps to.
enum Failure {
    Usage(String),
    State(String),
    Output(String),
    /// `check`: an ANSWER that cannot be read, or of another form than the exercise's.
    Answer(String),
    /// `check`: the answer was read and is wrong (the verdict is on stdout).
    Wrong,
}

fn main() -> ExitCode {
    // Arguments as the OS gives them: a byte that is not UTF-8 is refused by name, not a panic.
    let mut args = Vec::new();
    for (i, a) in std::env::args_os().skip(1).enumerate() {
        match a.into_string() {
            Ok(s) => args.push(s),
            Err(raw) => {
                eprintln!("hypercam: argument {} is not valid UTF-8: {}\n{USAGE}", i + 1, raw.to_string_lossy());
                return ExitCode::from(2);
            }
        }
    }
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(m)) => {
            eprintln!("hypercam: {m}\n{USAGE}");
            ExitCode::from(2)
        }
        Err(Failure::State(m)) => {
            eprintln!("hypercam: bad state: {m}");
            ExitCode::from(2)
        }
        Err(Failure::Output(m)) => {
            eprintln!("hypercam: {m}");
            ExitCode::from(1)
        }
        Err(Failure::Answer(m)) => {
            eprintln!("hypercam: bad answer: {m}");
            ExitCode::from(2)
        }
        Err(Failure::Wrong) => ExitCode::from(1),
    }
}

fn run(args: &[String]) -> Result<(), Failure> {
    match args.first().map(String::as_str) {
        Some("render") => render(&args[1..]),
        Some("inspect") => inspect(&args[1..]),
        Some("conventions") => conventions_of(&args[1..]),
        Some("lessons") => lessons(&args[1..]),
        Some("keys") => keys(&args[1..]),
        Some("exercise") => exercise(&args[1..]),
        Some("check") => check(&args[1..]),
        Some("-h" | "--help" | "help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(Failure::Usage(format!("unknown command '{other}'"))),
        None => Err(Failure::Usage("no command given".to_owned())),
    }
}

/// Parses the state, printing its warnings (unknown or ignored keys) to stderr.
fn parse_state(text: &str) -> Result<State, Failure> {
    let parsed = State::parse(text).map_err(|e| Failure::State(e.to_string()))?;
    for w in &parsed.warnings {
        eprintln!("hypercam: warning: {w}");
    }
    Ok(parsed.state)
}

fn inspect(args: &[String]) -> Result<(), Failure> {
    let (text, conv) = match args {
        [text] => (text, None),
        [text, flag, name] if flag == "--conv" => (text, Some(name)),
        _ => return Err(Failure::Usage("inspect takes one STATE, and --conv NAME".to_owned())),
    };
    let system = conv.map(|name| system(name)).transpose()?;
    let mut state = parse_state(text)?;
    // `--conv NAME` is `conv=NAME` (the report then has the `convention` object).
    if let Some(system) = system {
        state.presentation.conv = Some(hypercam_core::presentation::Conv::One(system));
    }
    let mut json = report(&state);
    if let Json::Obj(fields) = &mut json {
        // An exercise's, answer included: inspect is the lecturer's tool.
        let posed = state.params.get::<Exercise>().posed().map_err(|e| Failure::State(e.to_string()))?;
        if let Some(posed) = posed {
            fields.push(("exercise".to_owned(), posed.to_json()));
        }
    }
    println!("{}", json.to_text());
    Ok(())
}

/// The system named `name` (`--conv NAME`), or a usage error listing them.
fn system(name: &str) -> Result<&'static conventions::System, Failure> {
    conventions::find(name).ok_or_else(|| {
        let names: Vec<&str> = conventions::SYSTEMS.iter().map(|s| s.name).collect();
        Failure::Usage(format!("--conv {name}: not a system ({})", names.join(", ")))
    })
}

/// `conventions STATE`: the camera of STATE as every system writes it (`conventions::all_json`).
fn conventions_of(args: &[String]) -> Result<(), Failure> {
    match args {
        [flag] if flag == "--table" => {
            print!("{}", conventions::markdown::table());
            Ok(())
        }
        [text] => {
            let state = parse_state(text)?;
            println!("{}", conventions::all_json(&state).to_text());
            Ok(())
        }
        [flag, q, beside] if flag == "--which" => {
            let found = conventions::identify::pasted(q, beside).map_err(|e| Failure::Usage(format!("--which: {e}")))?;
            println!("{}", found.to_json().to_text());
            Ok(())
        }
        _ => Err(Failure::Usage("conventions takes one STATE, --which QUAT MATRIX|EULER|COLMAP_LINE, or --table".to_owned())),
    }
}

/// The lesson registry as one JSON array: name, title, summary, text, opening state, its own
/// state keys and key states (the page's tests walk it); with `--table`, the README's Markdown
/// table of the lessons.
fn lessons(args: &[String]) -> Result<(), Failure> {
    match args {
        [] => {}
        [flag] if flag == "--table" => {
            print!("{}", hypercam_core::lessons::table::readme(LESSONS));
            return Ok(());
        }
        _ => return Err(Failure::Usage("lessons takes no arguments but --table".to_owned())),
    }
    let list = LESSONS.iter().map(|lesson| {
        let l = lesson.info();
        Json::obj([
            ("name", Json::Str(l.name.to_owned())),
            ("title", Json::Str(l.title.to_owned())),
            ("summary", Json::Str(l.summary.to_owned())),
            ("text", Json::Str(l.text.to_owned())),
            ("state", Json::Str(l.state.to_owned())),
            ("keys", Json::Arr(lesson.keys().keys.iter().map(|k| Json::Str(k.name.to_owned())).collect())),
            ("animation", Json::obj([("state", Json::Str(l.animation.state.to_owned())), ("spec", Json::Str(l.animation.spec.to_owned()))])),
            (
                "key_states",
                Json::Arr(
                    l.key_states
                        .iter()
                        .map(|(k, s)| Json::obj([("name", Json::Str((*k).to_owned())), ("state", Json::Str((*s).to_owned()))]))
                        .collect(),
                ),
            ),
        ])
    });
    println!("{}", Json::Arr(list.collect()).to_text());
    Ok(())
}

/// The table of the shared keys of the state format in Markdown, or of a lesson's own keys,
/// written from the keys' records (`docs/state-format.md` and the lesson's README hold them;
/// tests check that they are these).
fn keys(args: &[String]) -> Result<(), Failure> {
    match args {
        [] => print!("{}", table::shared()),
        // The family that no lesson owns (docs/exercises.md holds its table).
        [name] if name == "exercise" => print!("{}", table::family(&exercises::keys::KEYS)),
        [name] => {
            let lesson = find(name).ok_or_else(|| Failure::Usage(format!("keys: '{name}' is not a lesson (hypercam lessons lists them)")))?;
            print!("{}", table::family(lesson.keys()));
        }
        _ => return Err(Failure::Usage("keys takes at most one LESSON".to_owned())),
    }
    Ok(())
}

fn render(args: &[String]) -> Result<(), Failure> {
    let mut state_text: Option<&str> = None;
    let mut out: Option<&str> = None;
    let mut views: Option<Views> = None;
    let (mut width, mut height) = (1920u32, 1080u32);
    let mut scale: Option<f64> = None;
    let (mut animation, mut frames, mut fps): (Option<&str>, Option<&str>, Option<&str>) = (None, None, None);
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let mut value = |flag: &str| it.next().map(String::as_str).ok_or_else(|| Failure::Usage(format!("{flag} needs a value")));
        match arg.as_str() {
            "-o" | "--output" => out = Some(value("-o")?),
            "--view" => {
                let v = value("--view")?;
                views = Some(
                    Views::parse(v)
                        .map_err(|_| Failure::Usage(format!("--view '{v}' is not a comma list of {} (or both)", Views::NAMES.join(", "))))?,
                );
            }
            "--size" => (width, height) = parse_size(value("--size")?)?,
            "--scale" => {
                let v = value("--scale")?;
                let s: f64 = v.parse().ok().filter(|s: &f64| raster::SCALES.contains(s)).ok_or_else(|| {
                    Failure::Usage(format!("--scale '{v}' is not a number from {} to {}", raster::SCALES.start(), raster::SCALES.end()))
                })?;
                scale = Some(s);
            }
            "--animate" => animation = Some(value("--animate")?),
            "--frames" => frames = Some(value("--frames")?),
            "--fps" => fps = Some(value("--fps")?),
            flag if flag.starts_with('-') && flag.len() > 1 => {
                return Err(Failure::Usage(format!("unknown option '{flag}'")));
            }
            positional => {
                if state_text.replace(positional).is_some() {
                    return Err(Failure::Usage("render takes one STATE (quote it)".to_owned()));
                }
            }
        }
    }
    let state_text = state_text.ok_or_else(|| Failure::Usage("render needs a STATE ('' for the default)".to_owned()))?;
    let out = out.ok_or_else(|| Failure::Usage("render needs -o out.png (or out.svg)".to_owned()))?;
    if let Some(spec) = animation {
        return animated(state_text, out, spec, (frames, fps), views, (width, height), scale);
    }
    if let Some(flag) = [("--frames", frames), ("--fps", fps)].iter().find_map(|(f, v)| v.map(|_| f)) {
        return Err(Failure::Usage(format!("{flag} needs --animate KEY=FROM..TO")));
    }
    let mut state = parse_state(state_text)?;
    // The format is the extension's, and only what it writes: a PNG in a file called .jpg
    // would open as an error in every program.
    let extension = std::path::Path::new(out).extension().and_then(|e| e.to_str()).unwrap_or("");
    let svg = match extension.to_ascii_lowercase().as_str() {
        "png" => false,
        "svg" => true,
        _ => {
            let named = if extension.is_empty() { "no extension".to_owned() } else { format!("'.{extension}'") };
            return Err(Failure::Usage(format!("-o {out}: cannot write {named}: render writes PNG or SVG (-o NAME.png, -o NAME.svg)")));
        }
    };
    if let Some(views) = views {
        state.presentation.views = views;
    }
    // An exercise's picture carries its card (its question), as the page's saved picture does.
    let card = exercises::card::of(&state).map_err(Failure::State)?;
    let bytes = if svg {
        svg::render_svg(&state, card.as_ref(), width, height, scale).map_err(|e| Failure::Output(e.to_string()))?.into_bytes()
    } else {
        let pixmap = raster::render_state(&state, card.as_ref(), width, height, scale).map_err(|e| Failure::Output(e.to_string()))?;
        raster::encode_png(&pixmap)
    };
    std::fs::write(out, bytes).map_err(|e| Failure::Output(format!("cannot write {out}: {e}")))?;
    Ok(())
}

/// `render --animate`: the frames' states (`hypercam_core::animate`), each drawn as a still and
/// written as `-o` names (`raster::animation`). Options are checked before anything is drawn.
fn animated(
    state_text: &str,
    out: &str,
    spec: &str,
    (frames, fps): (Option<&str>, Option<&str>),
    views: Option<Views>,
    (width, height): (u32, u32),
    scale: Option<f64>,
) -> Result<(), Failure> {
    let usage = |e: animate::AnimateError| Failure::Usage(e.to_string());
    let spec = Spec::parse(spec).map_err(usage)?;
    let frames = frames.map_or(Ok(animate::DEFAULT_FRAMES), animate::parse_frames).map_err(usage)?;
    let fps = fps.map_or(Ok(animate::DEFAULT_FPS), animate::parse_fps).map_err(usage)?;
    let kind = raster::animation::Kind::of(out).map_err(Failure::Usage)?;
    let base = parse_state(state_text)?;
    exercises::card::of(&base).map_err(Failure::State)?;
    let (frames, warnings) = animate::frames(&base, &spec, frames).map_err(|e| match e {
        animate::AnimateError::Spec(m) => Failure::Usage(m),
        other => Failure::State(other.to_string()),
    })?;
    for w in &warnings {
        eprintln!("hypercam: warning: {w}");
    }
    // --view overrides every frame's views=, as it does the still's.
    let states: Vec<State> = frames
        .into_iter()
        .map(|f| {
            let mut state = f.state;
            if let Some(views) = views {
                state.presentation.views = views;
            }
            state
        })
        .collect();
    raster::animation::write(&states, kind, out, width, height, scale, fps).map_err(|e| Failure::Output(e.to_string()))
}

fn parse_size(s: &str) -> Result<(u32, u32), Failure> {
    let bad = || Failure::Usage(format!("--size '{s}' is not WxH with sides from 16 to {MAX_SIDE}"));
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |t: &str| t.trim().parse::<u32>().ok().filter(|v| (16..=MAX_SIDE).contains(v)).ok_or_else(bad);
    Ok((side(w)?, side(h)?))
}

/// `exercise`: a set of exercises as JSON or a Markdown sheet (`exercises::sheet`).
fn exercise(args: &[String]) -> Result<(), Failure> {
    let (mut kinds, mut seed, mut count, mut student, mut roster) = (None, None, 1u64, None, None);
    let (mut markdown, mut answers) = (false, false);
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let mut value = |flag: &str| it.next().map(String::as_str).ok_or_else(|| Failure::Usage(format!("{flag} needs a value")));
        match arg.as_str() {
            "--seed" => {
                let v = value("--seed")?;
                seed = Some(
                    v.parse::<u64>()
                        .ok()
                        .filter(|s| *s <= exercises::MAX_SEED)
                        .ok_or_else(|| Failure::Usage(format!("--seed '{v}' is not a whole number from 0 to 4294967295")))?,
                );
            }
            "--count" => {
                let v = value("--count")?;
                count = v
                    .parse::<u64>()
                    .ok()
                    .filter(|c| (1..=1000).contains(c))
                    .ok_or_else(|| Failure::Usage(format!("--count '{v}' is not a whole number from 1 to 1000")))?;
            }
            "--for" => student = Some(value("--for")?.to_owned()),
            "--roster" => roster = Some(value("--roster")?.to_owned()),
            "--format" => {
                markdown = match value("--format")? {
                    "json" => false,
                    "md" => true,
                    other => return Err(Failure::Usage(format!("--format '{other}' is not json or md"))),
                }
            }
            "--answers" => answers = true,
            flag if flag.starts_with('-') && flag.len() > 1 => return Err(Failure::Usage(format!("unknown option '{flag}'"))),
            positional => {
                let list = positional
                    .split(',')
                    .map(|k| {
                        exercises::find(k.trim())
                            .ok_or_else(|| Failure::Usage(format!("'{k}' is not a kind of exercise ({})", exercises::NAMES.join(", "))))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                if kinds.replace(list).is_some() {
                    return Err(Failure::Usage("exercise takes one KIND list (KIND,KIND,...)".to_owned()));
                }
            }
        }
    }
    let kinds = kinds.ok_or_else(|| Failure::Usage(format!("exercise needs a KIND ({})", exercises::NAMES.join(", "))))?;
    if [seed.is_some(), student.is_some(), roster.is_some()].iter().filter(|&&x| x).count() > 1 {
        return Err(Failure::Usage("--seed, --for and --roster exclude each other".to_owned()));
    }
    let names = match roster {
        Some(path) => roster_names(&path)?.into_iter().map(Some).collect(),
        None => vec![student],
    };
    let items: Vec<sheet::Item> =
        names.iter().flat_map(|name| sheet::make(&kinds, seed.unwrap_or(exercises::DEFAULT_SEED), count, name.as_deref())).collect();
    if markdown {
        print!("{}", sheet::markdown(&items, answers));
    } else {
        println!("{}", sheet::json(&items, answers).to_text());
    }
    Ok(())
}

/// The names of a one-column CSV (`exercises::class::roster`).
fn roster_names(path: &str) -> Result<Vec<String>, Failure> {
    let text = std::fs::read_to_string(path).map_err(|e| Failure::Usage(format!("--roster {path}: {e}")))?;
    class::roster(&text).map_err(|e| Failure::Usage(format!("--roster {path}: {e}")))
}

/// `check STATE ANSWER`: the verdict as JSON; exit 0 right, 1 wrong, 2 unreadable. `check --csv
/// FILE [--for-roster]`: a class marked (`exercises::class`), exit 0 once the file was read.
fn check(args: &[String]) -> Result<(), Failure> {
    if args.first().map(String::as_str) == Some("--csv") {
        let (path, for_roster) = match &args[1..] {
            [path] => (path, false),
            [path, flag] if flag == "--for-roster" => (path, true),
            _ => return Err(Failure::Usage("check --csv takes a FILE and, after it, --for-roster".to_owned())),
        };
        let text = std::fs::read_to_string(path).map_err(|e| Failure::Usage(format!("--csv {path}: {e}")))?;
        let marked = class::mark(&text, for_roster).map_err(|e| Failure::Usage(format!("--csv {path}: {e}")))?;
        print!("{}", marked.csv);
        eprintln!("hypercam: {}", marked.summary());
        return Ok(());
    }
    let [state, answer] = args else {
        return Err(Failure::Usage("check takes a STATE and an ANSWER (q=w,x,y,z, euler=A,B,C, m=... or ndc=x,y,z), or --csv FILE".to_owned()));
    };
    let state = parse_state(state)?;
    let verdict = exercises::mark_answer(&state, answer).map_err(|e| match e {
        exercises::Unmarkable::State(m) => Failure::State(m),
        exercises::Unmarkable::Answer(m) => Failure::Answer(m),
    })?;
    println!("{}", verdict.to_json().to_text());
    if verdict.correct { Ok(()) } else { Err(Failure::Wrong) }
}
