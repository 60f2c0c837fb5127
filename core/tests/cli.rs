//! The `hypercam` binary, run as a user would.

use std::process::Command;

fn hypercam(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hypercam")).args(args).output().expect("run hypercam")
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn inspect_prints_one_json_object() {
    let o = hypercam(&["inspect", "q=1,1,0,0"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(text.lines().count(), 1);
    assert!(text.starts_with("{\"state\":\"q=0.7071067811865475,0.7071067811865475,0,0\""), "{text}");
    for key in [
        "\"q\":",
        "\"norm\":",
        "\"axis_angle\":",
        "\"euler\":",
        "\"rotation\":",
        "\"view\":",
        "\"projection\":",
        "\"eye\":",
        "\"stereo\":",
        "\"stereo_antipode\":",
    ] {
        assert!(text.contains(key), "missing {key}");
    }
    assert!(text.contains("\"angle_deg\":90"), "{text}");
}

#[test]
fn a_bad_state_exits_2_with_one_line_naming_the_key() {
    for (state, key) in [("q=0,0,0,0", "q"), ("fov=200", "fov"), ("lesson=nope", "lesson"), ("a=1,0,0,0", "b")] {
        for cmd in [&["inspect", state][..], &["render", state, "-o", "/dev/null"][..]] {
            let o = hypercam(cmd);
            assert_eq!(o.status.code(), Some(2), "{cmd:?}");
            let err = stderr(&o);
            assert_eq!(err.lines().count(), 1, "{err}");
            assert!(err.starts_with(&format!("hypercam: bad state: {key}: ")), "{err}");
        }
    }
}

#[test]
fn unknown_keys_warn_but_work() {
    let o = hypercam(&["inspect", "colour=red"]);
    assert!(o.status.success());
    assert_eq!(stderr(&o).trim(), "hypercam: warning: colour: unknown key, ignored");
}

#[test]
fn bad_arguments_exit_2() {
    for args in [
        &[][..],
        &["draw"],
        &["render", ""],
        &["render", "", "-o"],
        &["render", "", "-o", "x.png", "--size", "10x10"],
        &["render", "", "-o", "x.png", "--view", "side"],
        &["inspect"],
    ] {
        let o = hypercam(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).starts_with("hypercam: "), "{args:?}");
    }
}

#[test]
fn render_writes_a_png_of_the_asked_size() {
    let dir = std::env::temp_dir().join(format!("hypercam-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for view in ["camera", "world", "hypersphere", "both"] {
        let out = dir.join(format!("{view}.png"));
        let o = hypercam(&["render", "model=euler&euler=30,90,0", "-o", out.to_str().unwrap(), "--view", view, "--size", "320x200"]);
        assert!(o.status.success(), "{}", stderr(&o));
        let png = std::fs::read(&out).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        // IHDR: width and height, big-endian, at bytes 16..24.
        assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 320);
        assert_eq!(u32::from_be_bytes(png[20..24].try_into().unwrap()), 200);
    }
    let o = hypercam(&["render", "", "-o", "/nonexistent-dir/x.png", "--size", "64x64"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot write /nonexistent-dir/x.png"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn lessons_lists_the_registry() {
    let o = hypercam(&["lessons"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    // Walked from the registry itself, so an eighth lesson is checked without an edit here.
    for lesson in hypercam_core::lessons::LESSONS {
        let name = lesson.info().name;
        assert!(text.contains(&format!("\"name\":\"{name}\"")), "missing {name}");
        let keys: Vec<String> = lesson.keys().keys.iter().map(|k| format!("\"{}\"", k.name)).collect();
        assert!(text.contains(&format!("\"keys\":[{}]", keys.join(","))), "{name}: its keys");
    }
    // Every opening state renders.
    assert!(text.contains("\"state\":\"lesson=euler&model=euler&euler=30,-90,0\""), "{text}");
    assert_eq!(hypercam(&["lessons", "x"]).status.code(), Some(2));
}

/// The table `hypercam ARGS` prints, checked to be what `file` holds between the lines `markers`.
fn holds_the_table(args: &[&str], file: &std::path::Path, markers: (&str, &str)) -> String {
    use hypercam_core::state::keys::table;
    let o = hypercam(args);
    assert!(o.status.success(), "{}", stderr(&o));
    let printed = String::from_utf8(o.stdout).unwrap();
    let doc = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    assert_eq!(
        table::between_markers(&doc, markers.0, markers.1),
        Some(printed.trim_end()),
        "{} does not hold the table between the lines {} and {}: put there the output of \
         `cargo run -p hypercam-core --bin hypercam -- {}`",
        file.display(),
        markers.0,
        markers.1,
        args.join(" "),
    );
    printed
}

#[test]
fn the_docs_hold_the_tables_of_keys_that_keys_prints() {
    use hypercam_core::lessons::LESSONS;
    use hypercam_core::state::keys::table;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let markers = (table::BEGIN, table::END);
    let shared = holds_the_table(&["keys"], &root.join("../docs/state-format.md"), markers);
    assert_eq!(shared, table::shared());
    assert!(shared.contains("| `q` | `w,x,y,z`") && shared.contains("| `theme` |") && !shared.contains("`probe`"), "{shared}");
    // A lesson's own keys, in its README.
    for l in LESSONS.iter().filter(|l| !l.keys().keys.is_empty()) {
        let name = l.info().name;
        let own = holds_the_table(&["keys", name], &root.join(format!("src/lessons/{name}/README.md")), markers);
        assert!(l.keys().keys.iter().all(|k| own.contains(&format!("| `{}` (after", k.name))), "{name}: {own}");
    }
    // The exercise's keys, in docs/exercises.md.
    let ex = holds_the_table(&["keys", "exercise"], &root.join("../docs/exercises.md"), markers);
    assert!(ex.contains("| `ex` (after") && ex.contains("| `ex_probe` (after"), "{ex}");
    assert_eq!(hypercam(&["keys", "nope"]).status.code(), Some(2));
}

#[test]
fn the_conventions_doc_holds_the_table_of_systems_that_conventions_table_prints() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let printed =
        holds_the_table(&["conventions", "--table"], &root.join("../docs/conventions.md"), ("<!-- systems:begin -->", "<!-- systems:end -->"));
    assert_eq!(printed.trim_end(), hypercam_core::conventions::markdown::table().trim_end());
}

#[test]
fn the_readme_holds_the_table_of_lessons_that_lessons_table_prints() {
    use hypercam_core::lessons::table;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let printed = holds_the_table(&["lessons", "--table"], &root.join("../README.md"), (table::BEGIN, table::END));
    assert_eq!(printed, table::readme(hypercam_core::lessons::LESSONS));
    // Every picture and README the table links to is there.
    for l in hypercam_core::lessons::LESSONS {
        for file in ["picture.png", "README.md"] {
            let path = root.join(format!("src/lessons/{}/{file}", l.info().name));
            assert!(path.is_file(), "{} is missing", path.display());
        }
    }
}

#[test]
fn render_writes_an_svg_of_the_asked_size() {
    let dir = std::env::temp_dir().join(format!("hypercam-cli-svg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The extension decides, in any case.
    for name in ["a.svg", "b.SVG"] {
        let out = dir.join(name);
        let o = hypercam(&["render", "model=euler&euler=30,90,0", "-o", out.to_str().unwrap(), "--size", "320x200"]);
        assert!(o.status.success(), "{}", stderr(&o));
        let svg = std::fs::read_to_string(&out).unwrap();
        assert!(svg.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "), "{name}");
        assert!(svg.contains(" width=\"320\" height=\"200\" viewBox=\"0 0 320 200\""), "{name}");
        assert!(svg.ends_with("</svg>\n"), "{name}");
    }
    let o = hypercam(&["render", "", "-o", "/nonexistent-dir/x.svg", "--size", "64x64"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot write /nonexistent-dir/x.svg"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn render_refuses_an_output_it_does_not_write() {
    for out in ["/tmp/hypercam-test-out.pdf", "/tmp/hypercam-test-out", "/tmp/hypercam-test-out.jpg"] {
        let o = hypercam(&["render", "", "-o", out]);
        assert_eq!(o.status.code(), Some(2), "{out}");
        let err = stderr(&o);
        assert!(err.starts_with(&format!("hypercam: -o {out}: cannot write ")), "{err}");
        assert!(err.contains("render writes PNG or SVG (-o NAME.png, -o NAME.svg)"), "{err}");
        assert!(!std::path::Path::new(out).exists(), "{out} was written");
    }
}

#[cfg(unix)]
#[test]
fn an_argument_that_is_not_utf8_exits_2_naming_it() {
    use std::os::unix::ffi::OsStrExt;
    let bad = std::ffi::OsStr::from_bytes(b"q=\xff,0,0,0");
    let o = Command::new(env!("CARGO_BIN_EXE_hypercam")).arg("inspect").arg(bad).output().expect("run hypercam");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with("hypercam: argument 2 is not valid UTF-8: q=\u{fffd},0,0,0"), "{}", stderr(&o));
}

#[test]
fn a_pasted_url_means_the_same_as_in_the_page() {
    let o = hypercam(&["inspect", "%20%20q%3D0,1,0,0%20%20"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("{\"state\":\"q=0,1,0,0\""));
}

/// A fresh folder for one test's files.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hypercam-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn animate_refuses_bad_specs_options_and_outputs_with_status_2() {
    let dir = scratch("animate-bad");
    let gif = dir.join("x.gif");
    let gif = gif.to_str().unwrap();
    let dc = "lesson=doublecover&q=0.5,0.5,0.5,0.5";
    for (args, first_line) in [
        (
            &[dc, "--animate", "turn=0..800"][..],
            "hypercam: bad state: frame 60 (lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=800): turn: 800 is out of range",
        ),
        (&[dc, "--animate", "turn=0..inf"], "hypercam: --animate 'turn=0..inf': TO 'inf' is not a finite number"),
        (&[dc, "--animate", "turn=0-720"], "hypercam: --animate 'turn=0-720': '0-720' is not FROM..TO"),
        (&[dc, "--animate", "theme=0..1"], "hypercam: --animate 'theme=0..1': theme is a word, not a number"),
        (&[dc, "--animate", "euler.9=0..1"], "hypercam: --animate 'euler.9=0..1': euler has no number '9'"),
        (&["lesson=euler&model=euler", "--animate", "turn=0..720"], "hypercam: bad state: --animate turn=0..720: the state ignores it"),
        (&[dc, "--animate", "turn=0..720", "--frames", "1"], "hypercam: --frames '1' is not a whole number from 2 to 1000"),
        (&[dc, "--animate", "turn=0..720", "--frames", "1001"], "hypercam: --frames '1001' is not"),
        (&[dc, "--animate", "turn=0..720", "--fps", "0"], "hypercam: --fps '0' is not a whole number of frames a second from 1 to 50"),
        (&[dc, "--animate", "turn=0..720", "--fps", "60"], "hypercam: --fps '60' is not"),
        (&[dc, "--frames", "10"], "hypercam: --frames needs --animate KEY=FROM..TO"),
        (&[dc, "--fps", "10"], "hypercam: --fps needs --animate KEY=FROM..TO"),
        (&["q=0,0,0,0", "--animate", "turn=0..720"], "hypercam: bad state: q: a zero quaternion"),
    ] {
        let mut all = vec!["render"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["-o", gif, "--size", "64x36"]);
        let o = hypercam(&all);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert!(err.lines().next().unwrap_or("").starts_with(first_line), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    let o = hypercam(&["render", dc, "-o", gif, "--animate"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with("hypercam: --animate needs a value"), "{}", stderr(&o));
    // An output that cannot hold an animation, named with its extension.
    for out in ["x.svg", "x.jpg", "x"] {
        let path = dir.join(out);
        let o = hypercam(&["render", dc, "--animate", "turn=0..720", "-o", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{out}");
        assert!(stderr(&o).contains("as an animation: write NAME.gif, NAME.png (APNG) or a folder DIR/"), "{}", stderr(&o));
        assert!(!path.exists());
    }
    assert!(!std::path::Path::new(gif).exists(), "nothing is written on a refusal");
    // A folder that cannot be made is an output failure.
    let o = hypercam(&["render", dc, "--animate", "turn=0..720", "--frames", "2", "--size", "64x36", "-o", "/proc/nope/"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).starts_with("hypercam: cannot write /proc/nope"), "{}", stderr(&o));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn each_frame_in_a_folder_is_the_still_of_its_state_byte_for_byte() {
    let dir = scratch("animate-frames");
    let frames = dir.join("frames/");
    let eu = "lesson=euler&model=euler&euler=30,-90,0";
    let o = hypercam(&[
        "render",
        eu,
        "--animate",
        "replay=0..1",
        "--frames",
        "5",
        "--size",
        "160x90",
        "--view",
        "world,camera",
        "-o",
        &format!("{}/", frames.display()),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let names: Vec<String> = {
        let mut n: Vec<String> = std::fs::read_dir(&frames).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        n.sort();
        n
    };
    assert_eq!(names, ["frame-0001.png", "frame-0002.png", "frame-0003.png", "frame-0004.png", "frame-0005.png"]);
    for (k, replay) in ["0", "0.25", "0.5", "0.75", "1"].iter().enumerate() {
        let still = dir.join(format!("still-{k}.png"));
        let state = if *replay == "0" { eu.to_owned() } else { format!("{eu}&replay={replay}") };
        let o = hypercam(&["render", &state, "--size", "160x90", "--view", "world,camera", "-o", still.to_str().unwrap()]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert_eq!(std::fs::read(frames.join(&names[k])).unwrap(), std::fs::read(&still).unwrap(), "frame {k}: replay={replay}");
    }
    // The GIF and the APNG are written too, and the same run twice gives the same bytes.
    for out in ["a.gif", "a.png"] {
        let path = dir.join(out);
        let run = || {
            let o = hypercam(&["render", eu, "--animate", "replay=0..<1", "--frames", "3", "--size", "160x90", "-o", path.to_str().unwrap()]);
            assert!(o.status.success(), "{}", stderr(&o));
            std::fs::read(&path).unwrap()
        };
        let first = run();
        assert_eq!(first, run(), "{out}: deterministic");
        // The file is what the library makes of the same frames.
        let base = hypercam_core::state::State::parse(eu).unwrap().state;
        let spec = hypercam_core::animate::Spec::parse("replay=0..<1").unwrap();
        let states: Vec<_> = hypercam_core::animate::frames(&base, &spec, 3).unwrap().0.into_iter().map(|f| f.state).collect();
        let made = if out.ends_with("gif") { hypercam_core::raster::animation::gif } else { hypercam_core::raster::animation::apng };
        assert_eq!(first, made(&states, 160, 90, None, 30).unwrap(), "{out}: the library's bytes");
        assert!(first.starts_with(if out.ends_with("gif") { b"GIF89a" } else { b"\x89PNG" }), "{out}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn exercise_makes_a_student_s_set_again_and_keeps_the_answers_for_the_key() {
    let once = hypercam(&["exercise", "quat,ndc", "--for", "Ada Lovelace", "--count", "3"]);
    assert!(once.status.success(), "{}", stderr(&once));
    let again = stdout(&hypercam(&["exercise", "quat,ndc", "--for", "ada lovelace ", "--count", "3"]));
    assert_eq!(stdout(&once), again.replace(r#""student":"ada lovelace ""#, r#""student":"Ada Lovelace""#), "the name decides, not its case");
    let text = stdout(&once);
    assert!(text.starts_with(r#"{"exercises":[{"state":"ex=quat&seed="#), "{text}");
    assert_eq!(text.matches(r#""answer":null"#).count(), 3, "no answers without --answers");
    assert_eq!(text.matches(r#""kind":"ndc""#).count(), 1);

    let roster = scratch("roster").join("roster.csv");
    std::fs::write(&roster, "student\nAda Lovelace\n\"Turing, Alan\"\n").unwrap();
    let md = hypercam(&["exercise", "axisangle", "--roster", roster.to_str().unwrap(), "--format", "md", "--answers"]);
    let md = stdout(&md);
    assert!(md.contains("\n## Ada Lovelace\n") && md.contains("\n## Turing, Alan\n") && md.contains("\n## Answers\n\n1. `q="), "{md}");

    for bad in [&["exercise"][..], &["exercise", "nope"], &["exercise", "quat", "--count", "0"], &["exercise", "quat", "--seed", "1", "--for", "x"]] {
        let o = hypercam(bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
        assert!(stderr(&o).lines().next().is_some_and(|l| l.starts_with("hypercam: ")), "{bad:?}: {}", stderr(&o));
    }
}

#[test]
fn inspect_of_an_exercise_reports_it_answer_included() {
    let o = hypercam(&["inspect", "ex=ndc&seed=2"]);
    let text = stdout(&o);
    assert!(text.contains(r#","exercise":{"kind":"ndc","question":"A camera orbits"#), "{text}");
    assert!(text.contains(r#""givens":{"q":[6.123233995736766e-17,0,1,0],"probe":[2,0,-1],"target":[1,0,-1],"dist":5,"fov":60"#));
    assert!(text.contains(r#""answer":"ndc=-0.17320508075688773,0,0.7777777777777779","tolerance":0.002}"#), "{text}");
    assert!(!stdout(&hypercam(&["inspect", ""])).contains("exercise"));
}

#[test]
fn check_exits_0_right_1_wrong_2_unreadable() {
    let right = hypercam(&["check", "ex=axisangle&ex_axis=0,0,1&ex_angle=90", "q=0.7071,0,0,0.7071"]);
    assert_eq!(right.status.code(), Some(0), "{}", stderr(&right));
    assert!(stdout(&right).starts_with(r#"{"correct":true,"error":"#), "{}", stdout(&right));
    let negated = hypercam(&["check", "ex=axisangle&ex_axis=0,0,1&ex_angle=90", "q=-0.7071,0,0,-0.7071"]);
    assert_eq!(negated.status.code(), Some(0));
    assert!(stdout(&negated).contains(r#""diagnosis":"negated""#));
    let wrong = hypercam(&["check", "ex=axisangle&ex_axis=0,0,1&ex_angle=90", "q=0,0,0,1"]);
    assert_eq!(wrong.status.code(), Some(1));
    assert!(stdout(&wrong).contains(r#""diagnosis":"full_angle""#), "{}", stdout(&wrong));
    for (args, named) in [
        (["check", "ex=quat", "q=1,0,0"], "q: "),
        (["check", "ex=quat", "q=1,0,NaN,0"], "'NaN' is not a finite number"),
        (["check", "ex=quat", "euler=1,2,3"], "answer: "),
        (["check", "q=1,0,0,0", "q=1,0,0,0"], "ex: "),
        (["check", "ex=ndc&ex_fov=500", "ndc=0,0,0"], "ex_fov: "),
    ] {
        let o = hypercam(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(named), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn check_csv_marks_a_class_and_goes_on_past_a_bad_row() {
    let file = scratch("class").join("class.csv");
    std::fs::write(&file, "student,state,answer\nAda,ex=axisangle&ex_axis=0,0,1&ex_angle=90,\"q=0.7071,0,0,0.7071\"\nBob,ex=quat,q=1\n").unwrap();
    // The state's own commas must be quoted too: a row that is not is unreadable, not fatal.
    let o = hypercam(&["check", "--csv", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.starts_with("student,state,answer,correct,error,diagnosis\r\n"), "{out}");
    assert_eq!(out.lines().count(), 3);
    assert!(out.lines().all(|l| l.ends_with(",unreadable") || l.ends_with("diagnosis")), "{out}");
    std::fs::write(&file, "student,state,answer\nAda,\"ex=axisangle&ex_axis=0,0,1&ex_angle=90\",\"q=0,0,0,1\"\n").unwrap();
    let o = hypercam(&["check", "--csv", file.to_str().unwrap()]);
    let row = stdout(&o).lines().nth(1).unwrap().to_owned();
    assert!(row.starts_with("Ada,\"ex=axisangle&ex_axis=0,0,1&ex_angle=90\",\"q=0,0,0,1\",false,90.") && row.ends_with(",full_angle"), "{row}");
    assert_eq!(stderr(&o).trim(), "hypercam: 1 rows: 0 right; full_angle 1");
    std::fs::write(&file, "name,answer\n").unwrap();
    let o = hypercam(&["check", "--csv", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no 'student' column"), "{}", stderr(&o));
}
