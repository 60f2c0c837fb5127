//! A minimal JSON writer for the inspection report (the CLI's `inspect` and the page's
//! `window.hypercam.state()` print the same text). Hand-written to keep serde out of the
//! wasm bundle; object keys keep their insertion order, so the output is deterministic.

use crate::exact;

/// A JSON value.
#[derive(Clone, Debug, PartialEq)]
pub enum Json {
    Null,
    Bool(bool),
    /// Written in the state format's shortest exact form; a non-finite number becomes `null`.
    Num(f64),
    Str(String),
    Arr(Vec<Json>),
    Obj(Vec<(String, Json)>),
}

impl Json {
    /// An object from `(key, value)` pairs.
    #[must_use]
    pub fn obj<K: Into<String>>(pairs: impl IntoIterator<Item = (K, Json)>) -> Json {
        Json::Obj(pairs.into_iter().map(|(k, v)| (k.into(), v)).collect())
    }

    /// An array of numbers.
    #[must_use]
    pub fn nums(xs: &[f64]) -> Json {
        Json::Arr(xs.iter().map(|x| Json::Num(*x)).collect())
    }

    /// An array of strings.
    #[must_use]
    pub fn strs(xs: impl IntoIterator<Item = String>) -> Json {
        Json::Arr(xs.into_iter().map(Json::Str).collect())
    }

    /// A matrix as an array of rows.
    #[must_use]
    pub fn rows<const N: usize>(rows: &[[f64; N]]) -> Json {
        Json::Arr(rows.iter().map(|r| Json::nums(r)).collect())
    }

    /// The value under `key` of an object.
    #[must_use]
    pub fn get(&self, key: &str) -> Option<&Json> {
        match self {
            Json::Obj(pairs) => pairs.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }

    /// Compact JSON text.
    #[must_use]
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        self.write(&mut out);
        out
    }

    fn write(&self, out: &mut String) {
        match self {
            Json::Null => out.push_str("null"),
            Json::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
            Json::Num(x) if x.is_finite() => out.push_str(&exact::format(*x)),
            Json::Num(_) => out.push_str("null"),
            Json::Str(s) => write_str(s, out),
            Json::Arr(items) => {
                out.push('[');
                for (i, item) in items.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    item.write(out);
                }
                out.push(']');
            }
            Json::Obj(pairs) => {
                out.push('{');
                for (i, (k, v)) in pairs.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    write_str(k, out);
                    out.push(':');
                    v.write(out);
                }
                out.push('}');
            }
        }
    }
}

fn write_str(s: &str, out: &mut String) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 || c == '\u{2028}' || c == '\u{2029}' => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_compact_json() {
        let j = Json::obj([
            ("a", Json::nums(&[1.0, 0.5, -0.0])),
            ("b", Json::Str("q\"\n\u{1}".into())),
            ("c", Json::Num(f64::NAN)),
            ("d", Json::Bool(true)),
            ("e", Json::Null),
            ("f", Json::rows(&[[1.0, 2.0], [3.0, 4.0]])),
            ("g", Json::Num(1e-7)),
        ]);
        assert_eq!(j.to_text(), r#"{"a":[1,0.5,0],"b":"q\"\n\u0001","c":null,"d":true,"e":null,"f":[[1,2],[3,4]],"g":1e-7}"#);
        assert_eq!(j.get("d"), Some(&Json::Bool(true)));
    }
}
