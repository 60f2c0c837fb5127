//! An enum's words in the state format (`interp=slerp`, `axis=body-y`, `theme=dark`), in one
//! table per enum: its `name`, its `parse` and the list of words an error names all read that
//! table, so a word is written once. Each enum's test checks the table against its `ALL`.

/// `words!(Type { Type::A => "a", Type::B => "b" })` gives `Type::WORDS`, `Type::NAMES`,
/// `Type::name` and `Type::parse` (ASCII case ignored).
macro_rules! words {
    ($ty:ident { $($value:expr => $word:literal),+ $(,)? }) => {
        impl $ty {
            /// Every value with its word, in the order the docs and the errors list them.
            pub const WORDS: &'static [($ty, &'static str)] = &[$(($value, $word)),+];
            /// The words alone, in the same order.
            pub const NAMES: &'static [&'static str] = &[$($word),+];

            /// Its word in the state format.
            #[must_use]
            pub fn name(self) -> &'static str {
                $ty::WORDS.iter().find(|(v, _)| *v == self).map_or("", |(_, w)| *w)
            }

            /// The value a word names, if any (in any ASCII case; the state parser has trimmed
            /// the value already).
            #[must_use]
            pub fn parse(s: &str) -> Option<$ty> {
                $ty::WORDS.iter().find(|(_, w)| w.eq_ignore_ascii_case(s)).map(|(v, _)| *v)
            }
        }
    };
}

pub(crate) use words;
