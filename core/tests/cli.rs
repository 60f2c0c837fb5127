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
