//! Dependencies one way (issue 10, item 3): which module of `core/src` and `web/src` uses
//! which, checked against the layer table below. To see the whole report:
//! `cargo test -p hypercam-tests --test layers -- --include-ignored --nocapture`
//!
//! Plain std and a small tokenizer instead of `cargo modules` or syn: no new crates, and a path
//! is all the rule needs. A module is a file; its edges are its `crate::`, `super::`, `self::`
//! and `hypercam_core::` paths (in `use` trees and in code) and its `mod` declarations.
//! Comments, strings, `#[cfg(test)]` and `#[test]` items, `mod tests` and the files `tests.rs`
//! and `test_util.rs` are left out: a test may reach anywhere.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::fmt::Write;
use std::path::Path;

/// Layer -> module path prefixes. A module may use only its own layer or lower; the longest
/// matching prefix wins and `*` is any one name. A prefix must cover a whole node (see
/// [`node`]) or lie inside one, so that a new top-level module, or a new file in a lesson
/// folder, fails as missing instead of inheriting a layer by accident.
const LAYERS: &[(u8, &[&str])] = &[
    // Maths, and the plain types every layer draws and prints with.
    (0, &["arcball", "axis", "camera", "contrast", "display", "euler", "exact", "font", "hypersphere", "interp", "json"]),
    (0, &["numbers", "polar", "quat", "theme", "view", "viewport", "motion", "words"]),
    // The systems of conventions and their table (issue 22): plain data the state format names
    // (`conv=`); what a system writes for a state is `conventions`, on the report side.
    (0, &["systems", "systems::*"]),
    // A lesson's own maths and the type of its parameters, before there is a state to hold them.
    (1, &["lessons::*::model", "lessons::*::params", "lessons::matrices::clip"]),
    // The state and its text format (`presentation` is its `views=`, `panel=`, `scale=`, `theme=`;
    // `state::lesson` declares the `Lesson` trait every lesson implements).
    (2, &["state", "presentation", "lessons::*::keys"]),
    // An exercise is a state too (issue 21): its own family of keys, the kinds that pose and
    // mark it, and the sheets of a homework set; the report and the CLI read it.
    (2, &["exercises", "exercises::*", "exercises::kinds::*"]),
    // What a state shows: the numbers (the JSON report) and the pictures (display lists).
    (3, &["report", "conventions", "conventions::*", "lessons::*::report", "scene", "lessons::*::scene", "lessons::matrices::ndc"]),
    // The registry (a lesson folder's mod.rs is named after the folder, `lessons::NAME`), and
    // the renderers, which draw the scene's panels: `draw` walks a picture (what is drawn, in
    // which order), the raster (PNG) and `svg` paint it (the cycle check keeps `draw` from
    // using either); `animate` parses each frame's state with the registry, and the raster's
    // animation encoders draw the frames.
    (4, &["lessons", "lessons::*", "draw", "raster", "svg", "animate", "raster::animation", "raster::animated_gif", "raster::apng"]),
    // The apps: the browser's, its picture module and the CLI.
    (5, &["web::*", "picture::*", "bin"]),
];

/// Layer 3 has two sides that must not use each other (issue 10: "report, scene: neither
/// depends on the other"); a module's side is its matching prefix's.
const APART: [&[&str]; 2] =
    [&["report", "conventions", "conventions::*", "lessons::*::report"], &["scene", "lessons::*::scene", "lessons::matrices::ndc"]];

#[test]
fn modules_depend_one_way() {
    let start = std::time::Instant::now();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root");
    let mut files = Vec::new();
    for dir in ["core/src", "web/src", "web/picture/src"] {
        read_tree(root, &root.join(dir), &mut files);
    }
    let (ok, report) = check(&files, LAYERS, APART);
    println!("{report}checked in {:.0?}", start.elapsed());
    assert!(ok, "the modules do not depend one way: see the report above");
}

/// The checker on sources small enough to know the answer, so that a tokenizer or resolver
/// that finds nothing cannot make the real check pass.
#[test]
fn the_checker_finds_what_it_should() {
    let src = |files: &[(&str, &str)]| files.iter().map(|(p, t)| (p.to_string(), t.to_string())).collect::<Vec<_>>();
    let layers: &[(u8, &[&str])] = &[(0, &["a"]), (1, &["b"]), (2, &["lessons::*::keys"]), (5, &["web::*"])];

    // a -> b through a `use` tree, b -> a through `super::` in a mod.rs (whose parent is the root).
    let cyclic = src(&[("core/src/a.rs", "use crate::{b::{self, X}};"), ("core/src/b/mod.rs", "fn f() { super::a::g() }")]);
    let (ok, report) = check(&cyclic, layers, [&[], &[]]);
    assert!(!ok && report.contains("\n  a -> b -> a\n"), "{report}");
    assert!(report.contains("a -> b (core/src/a.rs:1: use crate::{b::{self, X}};)"), "{report}");

    // Seven edges are real; the other paths are in comments, strings, tests and test-only files.
    let a = "//! crate::b::X\n/// [`crate::b`]\nconst S: &str = \"crate::b::y\";\nconst R: &str = r#\"super::b\"#;\nconst C: char = '\"'; /* crate::b /* b */ crate::b */";
    let b = "mod inner;\n#[cfg(test)]\nmod demo;\n#[cfg(test)]\nmod tests;\nfn f<'a>(x: &'a str) { crate::a::g::<u8>(x) }\n#[cfg(test)]\nmod t { use crate::lessons::x::keys; }";
    let clean = src(&[
        ("core/src/a.rs", a),
        ("core/src/b/mod.rs", b),
        ("core/src/b/inner.rs", "use super::super::b;\n#[test]\nfn t() { crate::a::g() }\nmod tests { use crate::lessons::x::keys; }"),
        ("core/src/b/tests.rs", "use crate::b::X;"),
        ("core/src/b/demo.rs", "use crate::a::X;"),
        ("web/src/app.rs", "use hypercam_core::{a::A, b::inner as i};\nmod inline { fn f() { super::super::gpu::f() } }"),
        ("web/src/gpu/mod.rs", "mod frame;"),
        ("web/src/gpu/frame.rs", ""),
        ("core/src/lessons/x/keys.rs", ""),
    ]);
    let (ok, report) = check(&clean, layers, [&[], &[]]);
    // b -> a, b -> b::inner, b::inner -> b, web::app -> a, b::inner, web::gpu; web::gpu -> web::gpu::frame
    assert!(ok && report.contains("7 edges"), "{report}");

    // With the real table: a lesson model above its keys, scene and report using each other,
    // and a module the table does not know.
    let wrong = src(&[
        ("core/src/lessons/x/model.rs", "use super::keys::K;"),
        ("core/src/lessons/x/keys.rs", ""),
        ("core/src/scene/mod.rs", "use crate::report::R;"),
        ("core/src/report.rs", ""),
        ("core/src/c.rs", ""),
    ]);
    let (ok, report) = check(&wrong, LAYERS, APART);
    assert!(!ok && report.contains("lessons::x::model -> lessons::x::keys (core/src/lessons/x/model.rs:1: use"), "{report}");
    assert!(report.contains("  scene -> report (core/src/scene/mod.rs:1"), "{report}");
    assert!(report.contains("c (core/src/c.rs): add it to the table"), "{report}");
}

/// Every `.rs` file under `dir` as (path from the workspace root, text), in a stable order.
fn read_tree(root: &Path, dir: &Path, out: &mut Vec<(String, String)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir).expect("read_dir").map(|e| e.expect("entry").path()).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            read_tree(root, &path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let rel = path.strip_prefix(root).expect("inside root").to_string_lossy().replace('\\', "/");
            out.push((rel, std::fs::read_to_string(&path).expect("read")));
        }
    }
}

/// A file's module: `core/src/state/parse.rs` is `state::parse` and `state/mod.rs` is `state`;
/// web's are `web::…` (web has a `numbers` and a `keys` too), the picture module's
/// `picture::…`, and the CLI is `bin::hypercam`.
/// The `lib.rs` files only list the crates' modules, so they are none themselves.
fn module_of(path: &str) -> Option<String> {
    if path.ends_with("/tests.rs") || path.ends_with("/test_util.rs") {
        return None;
    }
    let (prefix, rest) = match (path.strip_prefix("core/src/bin/"), path.strip_prefix("core/src/")) {
        (Some(rest), _) => ("bin::", rest),
        (None, Some(rest)) => ("", rest),
        (None, None) => match path.strip_prefix("web/picture/src/") {
            Some(rest) => ("picture::", rest),
            None => ("web::", path.strip_prefix("web/src/")?),
        },
    };
    let rest = rest.strip_suffix(".rs")?;
    (rest != "lib").then(|| format!("{prefix}{}", rest.trim_end_matches("/mod").replace('/', "::")))
}

/// The unit of the cycle check: a top-level module with all its submodules, except that every
/// file under `core/src/lessons/` is a node of its own, a lesson folder holding several layers.
fn node(module: &str) -> String {
    let names: Vec<&str> = module.split("::").collect();
    let len = match names[0] {
        "lessons" => names.len(),
        "web" | "picture" => names.len().min(2),
        _ => 1,
    };
    names[..len].join("::")
}

/// A module's matching prefix and layer (the rule is at [`LAYERS`]).
fn layer<'t>(layers: &[(u8, &[&'t str])], module: &str) -> Option<(&'t str, u8)> {
    let names: Vec<&str> = module.split("::").collect();
    let least = node(module).split("::").count();
    let fits = |p: &str| (least..=names.len()).contains(&p.split("::").count()) && p.split("::").zip(&names).all(|(a, b)| a == "*" || a == *b);
    layers.iter().flat_map(|(n, ps)| ps.iter().map(|p| (*p, *n))).filter(|(p, _)| fits(p)).max_by_key(|(p, _)| p.len())
}

/// Rust to tokens (a word, `::` or one punctuation character) and the line of each, without
/// comments, strings and char literals: a doc link or a message naming `crate::x` is no use.
fn tokens(src: &str) -> (Vec<String>, Vec<usize>) {
    let c: Vec<char> = src.chars().collect();
    let at = |i: usize| c.get(i).copied().unwrap_or('\0');
    let word = |i: usize| at(i).is_alphanumeric() || at(i) == '_';
    // Past the end of the string whose opening quote is at `k` (`Some(hashes)` if raw).
    let string_end = |mut k: usize, raw: Option<usize>| {
        while k + 1 < c.len() {
            k += 1;
            match (c[k], raw) {
                ('\\', None) => k += 1,
                ('"', None) => return k + 1,
                ('"', Some(h)) if (1..=h).all(|j| at(k + j) == '#') => return k + 1 + h,
                _ => {}
            }
        }
        c.len()
    };
    // Past the end of the block comment at `k`: they nest.
    let comment_end = |mut k: usize| {
        let mut depth = 0;
        while k < c.len() {
            (depth, k) = match (c[k], at(k + 1)) {
                ('/', '*') => (depth + 1, k + 2),
                ('*', '/') if depth == 1 => return k + 2,
                ('*', '/') => (depth - 1, k + 2),
                _ => (depth, k + 1),
            };
        }
        k
    };
    let (mut i, mut line, mut toks, mut lines) = (0, 1, Vec::new(), Vec::new());
    while i < c.len() {
        // The token's end, and whether it is kept. 'x' and '\n' are chars, 'a and 'static lifetimes.
        let (end, keep) = match (c[i], at(i + 1)) {
            ('/', '/') => ((i..c.len()).find(|&k| c[k] == '\n').unwrap_or(c.len()), false),
            ('/', '*') => (comment_end(i), false),
            ('"', _) => (string_end(i, None), false),
            ('\'', '\\') => ((i + 3..c.len()).find(|&k| c[k] == '\'').map_or(c.len(), |k| k + 1), false),
            ('\'', _) => (i + if at(i + 2) == '\'' { 3 } else { 1 }, false),
            (':', ':') => (i + 2, true),
            _ if word(i) => {
                let end = (i..c.len()).find(|&k| !word(k)).unwrap_or(c.len());
                let hashes = (end..c.len()).take_while(|&k| c[k] == '#').count();
                let raw = matches!(c[i..end], ['r'] | ['b', 'r'] | ['c', 'r']) && at(end + hashes) == '"';
                if raw { (string_end(end + hashes, Some(hashes)), false) } else { (end, true) }
            }
            (ch, _) => (i + 1, !ch.is_whitespace()),
        };
        if keep {
            toks.push(c[i..end].iter().collect());
            lines.push(line);
        }
        line += c[i..end].iter().filter(|&&ch| ch == '\n').count();
        i = end;
    }
    (toks, lines)
}

/// Past the end of the item starting at `i` (attributes included): its `;` or its last `}`.
fn item_end(t: &[String], mut i: usize) -> usize {
    let mut depth = 0;
    while i < t.len() {
        match t[i].as_str() {
            "}" if depth == 1 => return i + 1,
            ";" if depth == 0 => return i + 1,
            "{" | "(" | "[" => depth += 1,
            "}" | ")" | "]" => depth -= 1,
            _ => {}
        }
        i += 1;
    }
    i
}

/// The paths of the path tree at `i` (`crate::a::{b, c::D}` is two), each with the index of
/// its last name; returns where the tree ends.
fn path_tree(t: &[String], mut i: usize, mut prefix: Vec<String>, out: &mut Vec<(Vec<String>, usize)>) -> usize {
    let is = |k: usize, s: &str| t.get(k).is_some_and(|x| x == s);
    loop {
        match t.get(i).map(String::as_str) {
            Some("{") => {
                i += 1;
                while !is(i, "}") && i < t.len() {
                    i = path_tree(t, i, prefix.clone(), out);
                    i += usize::from(is(i, ","));
                }
                return i + 1;
            }
            Some("*") => break,
            Some(w) if w.starts_with(|ch: char| ch.is_alphanumeric() || ch == '_') => prefix.push(w.to_owned()),
            _ => {
                out.push((prefix, i - 1)); // `::<` of a turbofish ends the path
                return i;
            }
        }
        if !is(i + 1, "::") {
            break;
        }
        i += 2;
    }
    out.push((prefix, i));
    i + if is(i + 1, "as") { 3 } else { 1 }
}

/// The modules a file uses, as (module, line), and its test-only children (`#[cfg(test)] mod x;`).
fn uses(module: &str, src: &str, known: &BTreeSet<String>) -> (Vec<(String, usize)>, Vec<String>) {
    let (t, lines) = tokens(src);
    let is = |k: usize, s: &str| t.get(k).is_some_and(|x| x == s);
    let seq = |k: usize, p: &[&str]| p.iter().enumerate().all(|(j, s)| is(k + j, s));
    let here: Vec<String> = module.split("::").map(String::from).collect();
    let root = match here[0].as_str() {
        "web" | "picture" => 1, // `crate::` in web is `web::`, in the CLI `bin::hypercam::`
        "bin" => 2,
        _ => 0,
    };
    // A path's module is its longest prefix that is a file: `crate::state::State` is `state`.
    // `self::` and `super::` count from the inline `mod x { … }` blocks the path is in.
    let resolve = |p: &[String], inline: &[(String, i32)]| {
        let (mut abs, rest): (Vec<String>, _) = match p[0].as_str() {
            "crate" => (here[..root].to_vec(), &p[1..]),
            "hypercam_core" => (Vec::new(), &p[1..]),
            _ => (here.iter().cloned().chain(inline.iter().map(|m| m.0.clone())).collect(), p),
        };
        for name in rest {
            match name.as_str() {
                "super" => drop(abs.pop()),
                "self" => {}
                _ => abs.push(name.clone()),
            }
        }
        (1..=abs.len()).rev().map(|n| abs[..n].join("::")).find(|m| known.contains(m))
    };
    let (mut i, mut depth, mut inline) = (0, 0, Vec::new());
    let (mut out, mut test_only) = (Vec::new(), Vec::new());
    while i < t.len() {
        let name = t.get(i + 1).cloned().unwrap_or_default();
        if seq(i, &["#", "[", "test", "]"]) || seq(i, &["#", "[", "cfg", "(", "test", ")", "]"]) {
            let end = item_end(&t, i);
            if let Some(k) = (i..end).find(|&k| is(k, "mod") && is(k + 2, ";")) {
                test_only.push(format!("{module}::{}", t[k + 1]));
            }
            i = end;
        } else if is(i, "mod") && is(i + 2, "{") {
            if name == "tests" {
                i = item_end(&t, i);
            } else {
                inline.push((name, depth));
                (depth, i) = (depth + 1, i + 3);
            }
        } else if is(i, "mod") {
            out.extend(resolve(&["self".into(), name], &inline).map(|m| (m, lines[i])));
            i += 2;
        } else if ["crate", "super", "self", "hypercam_core"].iter().any(|s| is(i, s)) && is(i + 1, "::") {
            let mut paths = Vec::new();
            i = path_tree(&t, i, Vec::new(), &mut paths);
            out.extend(paths.iter().filter_map(|(p, k)| Some((resolve(p, &inline)?, lines[*k]))));
        } else {
            depth += i32::from(is(i, "{")) - i32::from(is(i, "}"));
            if is(i, "}") && inline.last().is_some_and(|m| m.1 == depth) {
                inline.pop();
            }
            i += 1;
        }
    }
    (out, test_only)
}

/// Cycles through every edge that lies on one: for each edge u -> v not yet shown, the
/// shortest way back from v to u. Not every elementary cycle (there can be very many), but
/// every edge to cut is in one of them.
fn cycles(edges: &BTreeSet<(String, String)>) -> Vec<Vec<String>> {
    let (mut shown, mut found) = (BTreeSet::new(), Vec::new());
    for (u, v) in edges.iter().filter(|(a, b)| a != b) {
        let mut back = BTreeMap::from([(v, v)]);
        let mut queue = VecDeque::from([v]);
        while let Some(x) = queue.pop_front() {
            for (_, y) in edges.iter().filter(|e| &e.0 == x) {
                if !back.contains_key(y) {
                    back.insert(y, x);
                    queue.push_back(y);
                }
            }
        }
        if shown.contains(&(u, v)) || !back.contains_key(u) {
            continue;
        }
        let mut cycle = vec![u];
        while cycle.last() != Some(&v) {
            cycle.push(back[cycle.last().expect("not empty")]);
        }
        cycle.reverse(); // v, …, u: the way back
        cycle.insert(0, u);
        shown.extend(cycle.windows(2).map(|w| (w[0], w[1])));
        found.push(cycle.into_iter().cloned().collect());
    }
    found
}

/// The whole check on (path, text) pairs: whether it passes, and the report.
fn check(files: &[(String, String)], layers: &[(u8, &[&str])], apart: [&[&str]; 2]) -> (bool, String) {
    let modules: Vec<(String, &String, &String)> = files.iter().filter_map(|(path, text)| Some((module_of(path)?, path, text))).collect();
    let known: BTreeSet<String> = modules.iter().map(|m| m.0.clone()).collect();
    let found: Vec<_> = modules.iter().map(|(module, _, text)| uses(module, text, &known)).collect();
    // A test-only file (`#[cfg(test)] mod demo;`) and its submodules are tests too.
    let test_only: BTreeSet<&String> = found.iter().flat_map(|f| &f.1).collect();
    let is_test = |m: &str| test_only.iter().any(|t| m == *t || m.starts_with(&format!("{t}::")));
    let (modules, found): (Vec<_>, Vec<_>) = modules.iter().zip(&found).filter(|(m, _)| !is_test(&m.0)).unzip();
    let mut edges: BTreeMap<(String, String), (String, usize, String)> = BTreeMap::new(); // first file, line, text
    for ((module, path, text), (used, _)) in modules.iter().zip(found) {
        for (to, line) in used.iter().filter(|(to, _)| to != module) {
            let site = || (path.to_string(), *line, text.lines().nth(line - 1).unwrap_or("").trim().to_owned());
            edges.entry((module.clone(), to.clone())).or_insert_with(site);
        }
    }

    let (mut r, mut ok) = (String::new(), true);
    let mut by_layer: BTreeMap<u8, BTreeMap<&str, usize>> = BTreeMap::new();
    for (module, path, _) in &modules {
        match layer(layers, module) {
            Some((p, n)) => *by_layer.entry(n).or_default().entry(p).or_default() += 1,
            None => {
                ok = false;
                writeln!(r, "missing: {module} ({path}): add it to the table").unwrap();
            }
        }
    }
    writeln!(r, "layers (a module may use its own layer or lower; report and scene not each other):").unwrap();
    for (n, prefixes) in &by_layer {
        let names: Vec<String> = prefixes.iter().map(|(p, k)| if *k > 1 { format!("{p} ({k} files)") } else { p.to_string() }).collect();
        writeln!(r, "  {n}: {}", names.join(", ")).unwrap();
    }
    writeln!(r, "{} modules, {} edges", modules.len(), edges.len()).unwrap();

    let side = |m: &str| layer(layers, m).and_then(|(p, _)| apart.iter().position(|s| s.contains(&p)));
    let bad: Vec<_> = edges
        .iter()
        .filter(|((a, b), _)| match (layer(layers, a), layer(layers, b)) {
            (Some((_, la)), Some((_, lb))) => la < lb || side(a).zip(side(b)).is_some_and(|(x, y)| x != y),
            _ => false,
        })
        .collect();
    writeln!(r, "violations: {}", bad.len()).unwrap();
    for ((a, b), (file, line, text)) in &bad {
        writeln!(r, "  {a} -> {b} ({file}:{line}: {text})").unwrap();
    }

    let between: BTreeSet<(String, String)> = edges.keys().map(|(a, b)| (node(a), node(b))).collect();
    let found = cycles(&between);
    writeln!(r, "cycles between nodes: {}", found.len()).unwrap();
    for cycle in &found {
        writeln!(r, "  {}", cycle.join(" -> ")).unwrap();
        for w in cycle.windows(2) {
            let ((a, b), (file, line, text)) = edges.iter().find(|((a, b), _)| node(a) == w[0] && node(b) == w[1]).expect("edge");
            writeln!(r, "      {a} -> {b}  {file}:{line}: {text}").unwrap();
        }
    }
    // Files of one node going round are allowed (the rule is between nodes), but listed: they
    // become cycles between nodes as a lesson's files move to its folder. A parent and its
    // children are left out: `mod x;` one way and `super::` the other is how Rust is written.
    let related = |a: &str, b: &str| a.starts_with(&format!("{b}::")) || b.starts_with(&format!("{a}::"));
    let inside: BTreeSet<(String, String)> = edges.keys().filter(|(a, b)| node(a) == node(b) && !related(a, b)).cloned().collect();
    let inside = cycles(&inside);
    writeln!(r, "cycles inside one node (allowed: a module and its own files): {}", inside.len()).unwrap();
    for cycle in inside {
        writeln!(r, "  {}", cycle.join(" -> ")).unwrap();
    }
    ok &= bad.is_empty() && found.is_empty();
    writeln!(r, "{}", if ok { "OK: the modules depend one way" } else { "FAILED" }).unwrap();
    (ok, r)
}
