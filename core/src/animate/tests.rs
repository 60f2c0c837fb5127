use proptest::prelude::*;

use super::*;

fn spec(s: &str) -> Spec {
    Spec::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"))
}

fn error(s: &str) -> String {
    Spec::parse(s).err().unwrap_or_else(|| panic!("{s} parsed")).to_string()
}

fn base(s: &str) -> State {
    State::parse(s).unwrap().state
}

/// The texts of the frames of `spec` over `state`.
fn texts(state: &str, spec_text: &str, n: usize) -> Vec<String> {
    frames(&base(state), &spec(spec_text), n).unwrap().0.into_iter().map(|f| f.text).collect()
}

#[test]
fn a_single_number_a_component_and_a_tuple_parse() {
    let s = spec("turn=0..720");
    assert_eq!((s.key, s.component, s.from.clone(), s.to.clone(), s.end), ("turn", None, vec![0.0], vec![720.0], End::Inclusive));
    assert_eq!(spec("turn=0..=720").end, End::Inclusive);
    assert_eq!(spec("turn=0..<720").end, End::Exclusive);
    assert_eq!(spec("euler.3=0..90").component, Some(2), "counted from 1 as written");
    assert_eq!(spec("polar.el=-90..90").component, Some(1));
    assert_eq!(spec("polar.Elevation=-90..90").component, Some(1));
    assert_eq!(spec("p1.y=0..0.5").component, Some(1));
    let t = spec(" p1 = 0,0..0.5,-0.3 ");
    assert_eq!((t.from, t.to), (vec![0.0, 0.0], vec![0.5, -0.3]));
    assert_eq!(spec("t=1..0").from, vec![1.0], "a range may run down");
    assert_eq!(spec("t=.5..1e-1").from, vec![0.5]);
}

#[test]
fn bad_specs_name_the_key_and_the_fault() {
    for (s, says) in [
        ("turn", "is not KEY=FROM..TO"),
        ("turn=0-720", "'0-720' is not FROM..TO"),
        ("turn=0..", "TO '' is not a finite number"),
        ("turn=..720", "FROM '' is not a finite number"),
        ("turn=0..inf", "TO 'inf' is not a finite number"),
        ("turn=NaN..1", "FROM 'NaN' is not a finite number"),
        ("t=0..1e999", "TO '1e999' is not a finite number"),
        ("colour=0..1", "'colour' is not a number of the state; the keys that animate are q, euler, polar"),
        ("theme=0..1", "theme is a word, not a number: it cannot be animated"),
        ("trail=0..1", "trail is a list of orientations"),
        ("turn.1=0..1", "turn holds one number: write turn=FROM..TO"),
        ("euler.4=0..1", "euler has no number '4': its numbers are 1, 2, 3"),
        ("euler.0=0..1", "euler has no number '0'"),
        ("polar.height=0..1", "its numbers are 1 or azimuth, 2 or elevation, 3 or radius"),
        ("p1=0..1", "FROM '0' must be 2 comma-separated numbers (or animate one: p1.1=FROM..TO)"),
        ("p1.x=0,1..1", "FROM '0,1' must be one number"),
    ] {
        let e = error(s);
        assert!(e.starts_with(&format!("--animate '{s}': ")), "{s}: {e}");
        assert!(e.contains(says), "{s}: {e}");
    }
}

#[test]
fn frames_and_rates_are_checked() {
    assert_eq!(parse_frames("2").unwrap(), 2);
    assert_eq!(parse_frames("1000").unwrap(), 1000);
    assert_eq!(parse_fps("50").unwrap(), 50);
    for bad in ["1", "0", "1001", "-3", "2.5", "x", ""] {
        let e = parse_frames(bad).unwrap_err().to_string();
        assert!(e.starts_with(&format!("--frames '{bad}' is not a whole number from 2 to 1000")), "{e}");
    }
    for bad in ["0", "51", "29.97", "fast"] {
        assert!(parse_fps(bad).unwrap_err().to_string().starts_with(&format!("--fps '{bad}' ")), "{bad}");
    }
}

#[test]
fn the_inclusive_range_ends_on_to_and_the_exclusive_one_a_step_short() {
    let s = spec("turn=0..720");
    assert_eq!(s.values(0, 5), [0.0]);
    assert_eq!(s.values(4, 5), [720.0]);
    assert_eq!(s.values(2, 5), [360.0]);
    let l = spec("turn=0..<720");
    assert_eq!((0..4).map(|k| l.values(k, 4)[0]).collect::<Vec<_>>(), [0.0, 180.0, 360.0, 540.0]);
    // Rounding cannot step outside the ends: 0.1 + 0.6 is not 0.7 in binary.
    let r = spec("t=0.1..0.7");
    assert_eq!(r.values(2, 3), [0.7]);
    assert_eq!(spec("polar.el=90..90").values(1, 3), [90.0]);
    assert_eq!(spec("t=1..0").values(1, 3), [0.5]);
}

#[test]
fn frames_set_the_key_in_the_state_text() {
    let dc = "lesson=doublecover&q=0.5,0.5,0.5,0.5";
    assert_eq!(texts(dc, "turn=0..720", 3), [dc.to_owned(), format!("{dc}&turn=360"), format!("{dc}&turn=720")]);
    // One number of three, the others as the state has them.
    let eu = "lesson=euler&model=euler&euler=30,-90,0";
    assert_eq!(texts(eu, "euler.3=0..90", 2), [eu.to_owned(), "lesson=euler&model=euler&euler=30,-90,90".to_owned()]);
    // The polar model's default numbers when the state does not write them.
    assert_eq!(texts("model=polar", "polar.el=0..30", 2)[1], "model=polar&polar=0,30,5");
    // A tuple and a drag.
    let ab = "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4";
    let t = texts(ab, "p1=0,0..0.5,0.3", 3);
    assert!(t[2].ends_with("p0=-0.45,0.25&p1=0.5,0.3"), "{}", t[2]);
    assert!(t[1].ends_with("p1=0.25,0.15"), "{}", t[1]);
    // Each frame's text is canonical and parses to the frame's state.
    let (fs, warnings) = frames(&base(ab), &spec("p1.x=0.25..-0.5"), 4).unwrap();
    assert!(warnings.is_empty());
    for f in fs {
        assert_eq!(State::parse(&f.text).unwrap().state, f.state);
        assert_eq!(f.state.to_string(), f.text);
    }
}

#[test]
fn a_frame_the_parser_refuses_names_the_frame_and_the_key() {
    let dc = base("lesson=doublecover&q=0.5,0.5,0.5,0.5");
    let e = frames(&dc, &spec("turn=0..800"), 3).unwrap_err().to_string();
    assert_eq!(e, "frame 3 (lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=800): turn: 800 is out of range (must be in [0, 720] degrees)");
    let e = frames(&base(""), &spec("t=0..1"), 2).unwrap_err().to_string();
    assert!(e.starts_with("frame 1 (t=0): a: needs a, b and t"), "{e}");
    let e = frames(&base("model=polar"), &spec("polar.el=0..91"), 2).unwrap_err().to_string();
    assert!(e.contains("polar: 91 is out of range (elevation must be in [-90, 90] degrees)"), "{e}");
    // A quaternion that passes through zero has no orientation there.
    let e = frames(&base(""), &spec("q=1,0,0,0..-1,0,0,0"), 3).unwrap_err().to_string();
    assert!(e.starts_with("frame 2 (q=0,0,0,0): q: a zero quaternion"), "{e}");
}

#[test]
fn a_key_the_state_ignores_is_refused_not_a_still() {
    // turn needs the doublecover lesson: in another state nothing would move.
    let e = frames(&base("lesson=euler&model=euler"), &spec("turn=0..720"), 3).unwrap_err().to_string();
    assert!(e.starts_with("--animate turn=0..720: the state ignores it, so nothing would move (turn: ignored: it needs lesson=doublecover"), "{e}");
    let e = frames(&base("model=polar"), &spec("euler.1=0..90"), 2).unwrap_err().to_string();
    assert!(e.contains("the state ignores it") && e.contains("euler: ignored"), "{e}");
    // p1 alone without a drag in the state has no p0: the component form cannot be completed.
    let e = frames(&base(""), &spec("p1.x=0..0.5"), 2).unwrap_err().to_string();
    assert!(e.contains("the state has no p1 to take the other numbers from"), "{e}");
}

#[test]
fn every_key_that_holds_numbers_animates_from_the_numbers_a_state_holds() {
    let all = crate::lessons::keys();
    // The order of the canonical string, so the message lists them as the format does.
    let positions: Vec<usize> = keys().iter().map(|k| all.iter().position(|a| a.name == *k).unwrap()).collect();
    assert!(positions.is_sorted(), "{:?}", keys());
    // The states where a key without a default has a value.
    let uses = [
        ("euler", "model=euler"),
        ("polar", "model=polar"),
        ("a", "a=1,0,0,0&b=0,1,0,0&t=0"),
        ("b", "a=1,0,0,0&b=0,1,0,0&t=0"),
        ("t", "a=1,0,0,0&b=0,1,0,0&t=0"),
        ("p0", "p0=0,0&p1=0,0"),
        ("p1", "p0=0,0&p1=0,0"),
    ];
    for k in all {
        let Some(numbers) = k.numbers() else {
            assert!(!keys().contains(&k.name), "{}", k.name);
            assert!(Spec::parse(&format!("{}=0..1", k.name)).unwrap_err().to_string().contains("cannot be animated"), "{}", k.name);
            continue;
        };
        assert!(!k.any_case, "{}: words are not numbers", k.name);
        let s = uses.iter().find(|(key, _)| *key == k.name).map_or("", |(_, s)| s);
        let now = current(&base(s), k.name).unwrap_or_else(|| panic!("{}", k.name));
        assert_eq!(now.len(), numbers.len(), "{}", k.name);
    }
}

/// A key, the range of its first number its lesson allows, and the state it is at home in.
const HOMES: &[(&str, f64, f64, &str)] = &[
    ("turn", 0.0, 720.0, "lesson=doublecover&q=0.5,0.5,0.5,0.5"),
    ("t", 0.0, 1.0, "lesson=slerp&a=1,0,0,0&b=0,1,0,0&t=0"),
    ("replay", 0.0, 1.0, "lesson=euler&model=euler&euler=30,-90,0"),
    ("euler.2", -1e6, 1e6, "lesson=euler&model=euler&euler=30,-90,0"),
    ("polar.az", -1e6, 1e6, "lesson=polar&model=polar&polar=40,90,5"),
    ("polar.el", -90.0, 90.0, "lesson=polar&model=polar&polar=40,90,5"),
    ("p1.x", -100.0, 100.0, "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4"),
    ("probe.z", -1000.0, 1000.0, "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8"),
    ("fov", 0.01, 179.99, ""),
    ("scale", 0.5, 4.0, ""),
    ("q1.x", -1000.0, 1000.0, "lesson=algebra&q1=1,1,0,0"),
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Any finite range inside a key's allowed range gives frames whose states all parse, the
    /// first at FROM and (inclusive) the last at TO.
    #[test]
    fn finite_ranges_give_frames_that_all_parse(home in 0..HOMES.len(), a in 0.0f64..=1.0, b in 0.0f64..=1.0, n in 2usize..=24, exclusive: bool) {
        let (key, lo, hi, state) = HOMES[home];
        let (from, to) = (lo + a * (hi - lo), lo + b * (hi - lo));
        let op = if exclusive { "..<" } else { ".." };
        let s = spec(&format!("{key}={}{op}{}", exact::format(from), exact::format(to)));
        let (fs, _) = frames(&base(state), &s, n).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(fs.len(), n);
        for f in &fs {
            prop_assert_eq!(&State::parse(&f.text).map_err(|e| TestCaseError::fail(e.to_string()))?.state, &f.state);
        }
        prop_assert_eq!(s.values(0, n), vec![from]);
        if !exclusive {
            prop_assert_eq!(s.values(n - 1, n), vec![to]);
        }
    }
}
