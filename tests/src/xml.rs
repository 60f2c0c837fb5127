//! A small well-formedness check of XML, enough for the SVG writer's output: one root, tags
//! balanced and properly nested, attributes quoted and unique, `<` never raw in text or in an
//! attribute, `&` only as an entity. It keeps the elements (name, attributes, text) so that the
//! tests can count and read them; no crate, since this is all the tests need.

use std::collections::BTreeMap;

/// An element: its name, attributes and its own character data (entities decoded).
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    pub name: String,
    pub attributes: BTreeMap<String, String>,
    pub text: String,
    /// The names of the enclosing elements, outermost first.
    pub parents: Vec<String>,
}

/// The elements of `doc` in document order, or what makes it malformed (with the byte offset).
pub fn parse(doc: &str) -> Result<Vec<Element>, String> {
    let mut rest = doc.strip_prefix("<?xml ").map_or(Ok(doc), |r| r.split_once("?>").map(|(_, r)| r).ok_or("unterminated prolog"))?;
    let mut out: Vec<Element> = Vec::new();
    // Indices into `out` of the open elements.
    let mut open: Vec<usize> = Vec::new();
    let mut roots = 0;
    let at = |rest: &str| doc.len() - rest.len();
    while !rest.is_empty() {
        let Some(lt) = rest.find('<') else {
            let text = decode(rest).map_err(|e| format!("{e} at {}", at(rest)))?;
            if !open.is_empty() || !text.trim().is_empty() {
                return Err(format!("text outside the root at {}", at(rest)));
            }
            break;
        };
        let text = decode(&rest[..lt]).map_err(|e| format!("{e} at {}", at(rest)))?;
        match open.last() {
            Some(&i) => out[i].text.push_str(&text),
            None if text.trim().is_empty() => {}
            None => return Err(format!("text outside the root at {}", at(rest))),
        }
        rest = &rest[lt..];
        let end = tag_end(rest).ok_or_else(|| format!("unterminated tag at {}", at(rest)))?;
        let tag = &rest[1..end];
        let pos = at(rest);
        rest = &rest[end + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            let i = open.pop().ok_or_else(|| format!("</{name}> closes nothing at {pos}"))?;
            if out[i].name != name.trim_end() {
                return Err(format!("</{name}> closes <{}> at {pos}", out[i].name));
            }
            continue;
        }
        let (tag, empty) = match tag.strip_suffix('/') {
            Some(t) => (t, true),
            None => (tag, false),
        };
        let (name, attributes) = element(tag).map_err(|e| format!("{e} at {pos}"))?;
        if open.is_empty() {
            roots += 1;
            if roots > 1 {
                return Err(format!("a second root <{name}> at {pos}"));
            }
        }
        let parents = open.iter().map(|&i| out[i].name.clone()).collect();
        out.push(Element { name, attributes, text: String::new(), parents });
        if !empty {
            open.push(out.len() - 1);
        }
    }
    if let Some(&i) = open.last() {
        return Err(format!("<{}> is never closed", out[i].name));
    }
    if roots == 0 {
        return Err("no root element".to_owned());
    }
    Ok(out)
}

/// The index of the `>` that ends the tag `s` starts with (quoted `>` skipped).
fn tag_end(s: &str) -> Option<usize> {
    let mut quote = None;
    for (i, c) in s.char_indices().skip(1) {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '>') => return Some(i),
            (None, '<') => return None,
            _ => {}
        }
    }
    None
}

fn is_name(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_') && chars.all(|c| c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | ':'))
}

/// A start tag's name and attributes.
fn element(tag: &str) -> Result<(String, BTreeMap<String, String>), String> {
    let name_end = tag.find(char::is_whitespace).unwrap_or(tag.len());
    let name = &tag[..name_end];
    if !is_name(name) {
        return Err(format!("bad element name '{name}'"));
    }
    let mut attributes = BTreeMap::new();
    let mut rest = tag[name_end..].trim_start();
    while !rest.is_empty() {
        let (key, after) = rest.split_once('=').ok_or_else(|| format!("<{name}>: attribute without a value: {rest}"))?;
        let key = key.trim_end();
        if !is_name(key) {
            return Err(format!("<{name}>: bad attribute name '{key}'"));
        }
        let after = after.trim_start();
        let quote = after.chars().next().filter(|c| matches!(c, '"' | '\'')).ok_or_else(|| format!("<{name}>: {key} is not quoted"))?;
        let close = after[1..].find(quote).ok_or_else(|| format!("<{name}>: {key} is not closed"))?;
        let raw = &after[1..1 + close];
        if raw.contains('<') {
            return Err(format!("<{name}>: raw < in {key}"));
        }
        if attributes.insert(key.to_owned(), decode(raw)?).is_some() {
            return Err(format!("<{name}>: {key} twice"));
        }
        rest = &after[close + 2..];
        if !(rest.is_empty() || rest.starts_with(char::is_whitespace)) {
            return Err(format!("<{name}>: no space after {key}"));
        }
        rest = rest.trim_start();
    }
    Ok((name.to_owned(), attributes))
}

/// Character data with its entities decoded; a raw `&` or `>` (after `]]`) is an error.
fn decode(s: &str) -> Result<String, String> {
    if s.contains("]]>") {
        return Err("]]> in character data".to_owned());
    }
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(amp) = rest.find('&') {
        out.push_str(&rest[..amp]);
        let (entity, after) = rest[amp + 1..].split_once(';').ok_or("a raw &")?;
        let c = match entity {
            "amp" => '&',
            "lt" => '<',
            "gt" => '>',
            "quot" => '"',
            "apos" => '\'',
            _ => {
                let code = entity.strip_prefix("#x").map(|h| u32::from_str_radix(h, 16)).or_else(|| entity.strip_prefix('#').map(str::parse));
                code.and_then(Result::ok).and_then(char::from_u32).ok_or_else(|| format!("unknown entity &{entity};"))?
            }
        };
        out.push(c);
        rest = after;
    }
    out.push_str(rest);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::parse;

    #[test]
    fn well_formed_documents_parse() {
        let doc = "<?xml version=\"1.0\"?>\n<a x=\"1\" y='&lt;2&gt;'><b/><c>t &amp; u<d>v</d></c></a>\n";
        let e = parse(doc).unwrap();
        assert_eq!(e.iter().map(|e| e.name.as_str()).collect::<Vec<_>>(), ["a", "b", "c", "d"]);
        assert_eq!(e[0].attributes["y"], "<2>");
        assert_eq!((e[2].text.as_str(), e[3].parents.clone()), ("t & u", vec!["a".to_owned(), "c".to_owned()]));
    }

    #[test]
    fn malformed_documents_do_not() {
        for bad in [
            "",
            "<a>",
            "<a></b>",
            "<a><b></a></b>",
            "<a/><b/>",
            "<a>x & y</a>",
            "<a>x < y</a>",
            "<a x=1/>",
            "<a x=\"1\" x=\"2\"/>",
            "<a x=\"1\"y=\"2\"/>",
            "<a x=\"<\"/>",
            "<a>&bogus;</a>",
            "text<a/>",
            "<a/>text",
            "</a>",
        ] {
            assert!(parse(bad).is_err(), "{bad:?} passed");
        }
    }
}
