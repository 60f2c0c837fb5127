//! The tables of keys for people, written from the keys' records, so they cannot say other than
//! what the parser does: `hypercam keys` prints the shared keys' (a test checks that
//! `docs/state-format.md` holds exactly it between its markers), `hypercam keys LESSON` a
//! lesson's own (its README holds it the same way).

use super::super::key::{Form, Key, Keys};

/// The lines around the table in a Markdown file.
pub const BEGIN: &str = "<!-- keys:begin -->";
pub const END: &str = "<!-- keys:end -->";

/// The Markdown table of the shared keys, in canonical order: the key, what its value is (its
/// words, its numbers' ranges), its default, and whether `--animate` can sweep it. A lesson's
/// own keys have theirs in its README ([`family`]).
#[must_use]
pub fn shared() -> String {
    table(super::SHARED.iter())
}

/// The table of a family's keys (a lesson's, in its README), each after the shared key it follows.
#[must_use]
pub fn family(keys: &Keys) -> String {
    table(keys.keys.iter())
}

fn table<'k>(keys: impl Iterator<Item = &'k Key>) -> String {
    let mut out = String::from("| key | value | default | `--animate` |\n|---|---|---|---|\n");
    for k in keys {
        let after = k.after.map(|a| format!(" (after `{a}`)")).unwrap_or_default();
        out.push_str(&format!("| `{}`{after} | {}{}{} | {} | {} |\n", k.name, k.doc, words(k), ranges(k), k.default, animate(k)));
    }
    out
}

/// `: one of `a`, `b`` (or `: a comma list of ...`) for a key whose value is words.
fn words(k: &Key) -> String {
    match k.form {
        Form::Words { words: [], .. } => String::new(),
        Form::Words { words, list } => {
            let each = words.iter().map(|w| format!("`{w}`")).collect::<Vec<_>>().join(", ");
            format!(": {} {each}", if list { "a comma list of" } else { "one of" })
        }
        _ => String::new(),
    }
}

/// `; RANGE` for each distinct range of the key's numbers.
fn ranges(k: &Key) -> String {
    let mut texts: Vec<&str> = Vec::new();
    for t in k.numbers().unwrap_or_default().iter().filter_map(|n| n.range.map(|r| r.text)) {
        if !texts.contains(&t) {
            texts.push(t);
        }
    }
    texts.iter().map(|t| format!("; {t}")).collect()
}

/// How `--animate` names its numbers: `KEY`, or `KEY.NAME` (`KEY.N`) each; or why not.
fn animate(k: &Key) -> String {
    match k.form {
        Form::Numbers { numbers: [_], .. } => format!("`{}`", k.name),
        Form::Numbers { numbers, .. } => {
            let each =
                numbers.iter().enumerate().map(|(i, n)| format!("`{}.{}`", k.name, n.names.first().map_or((i + 1).to_string(), |n| (*n).to_owned())));
            each.collect::<Vec<_>>().join(" ")
        }
        _ => format!("no: {}", k.form.what()),
    }
}

/// The part of `text` between the lines `begin` and `end` ([`BEGIN`] and [`END`] for a table of
/// keys), if it has them: where a generated table sits in a Markdown file.
#[must_use]
pub fn between_markers<'t>(text: &'t str, begin: &str, end: &str) -> Option<&'t str> {
    let start = text.find(begin)? + begin.len();
    let len = text[start..].find(end)?;
    Some(text[start..start + len].trim_matches('\n'))
}
