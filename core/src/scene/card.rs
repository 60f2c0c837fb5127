//! An exercise's card in a picture (`ex=KIND`): what the page's Exercise card asks, as text a
//! slide can carry (a picture pasted into a deck that takes only pictures, a printed sheet).
//! It is a band across the bottom of the picture: the exercise's title, its question wrapped
//! to the picture's width, and where to answer it (the exercise's own keys, for the page's
//! address). The views share what is left above it, so the card hides nothing of them and
//! every caption keeps its room.
//!
//! The card's words come from the exercise's kind (`exercises::card`), which the page's picture
//! module does not link (its size bound, decision 85): the page hands them over from the
//! exercise module, the CLI makes them itself, and both draw them here. So the page's picture
//! is still byte for byte `hypercam render` of the same state.

use glam::DMat4;

use super::caption::{self, EM, LINE, PAD};
use super::{Corner, Panel, View, ViewKind};
use crate::display::DisplayList;
pub use crate::exercises::card::Card;
use crate::theme::Palette;
use crate::viewport::Rect;

/// The largest share of a picture's height the card takes: lines past it are left out, the
/// last one shown ending in "…". A picture too small for one line of it has no card (a
/// thumbnail under about 90 CSS px high).
pub const MAX_SHARE: f64 = 0.4;

/// The lines of `card` for a band `room` CSS px wide inside its padding: the title (shortened
/// if it must be), the question wrapped, and where to answer it.
#[must_use]
pub fn lines(card: &Card, room: f64) -> Vec<String> {
    let mut lines = vec![caption::shorten(&card.title, room)];
    lines.extend(wrap(&card.question, room));
    lines.extend(wrap(&format!("Answer it in Hypercam: #{}", card.keys), room));
    lines
}

/// Splits a `w` x `h` CSS px picture between the views and `card`: the height left to the
/// views (from the top) and the card's panel below them, in `palette`; the whole height and no
/// panel when not one line of the card fits in its [`MAX_SHARE`].
#[must_use]
pub fn band(card: &Card, palette: &'static Palette, w: f64, h: f64) -> (f64, Option<Panel>) {
    let (pad, line) = (f64::from(PAD), f64::from(LINE));
    let fits = ((MAX_SHARE * h - 2.0 * pad) / line).floor();
    // Not one line (and NaN for a picture of no size): no card.
    if fits.is_nan() || fits < 1.0 {
        return (h, None);
    }
    let room = w - 2.0 * pad;
    let mut lines = lines(card, room);
    if lines.len() > fits as usize {
        lines.truncate(fits as usize);
        if let Some(last) = lines.last_mut() {
            *last = caption::shorten(&format!("{}…", last.trim_end_matches([' ', ',', '.', ':'])), room);
        }
    }
    let height = lines.len() as f64 * line + 2.0 * pad;
    let view = View {
        kind: ViewKind::Card,
        list: DisplayList::new(),
        view: DMat4::IDENTITY,
        projection: DMat4::IDENTITY,
        background: palette.camera_background,
        palette,
        caption: lines,
        caption_corner: Corner::TopLeft,
    };
    (h - height, Some(Panel { view, rect: Rect::new(0.0, h - height, w, height) }))
}

/// `text` in lines no wider than `room` CSS px at the caption's size, broken at its spaces and
/// before an `&` (a state string has no spaces); a piece wider than the room on its own is cut
/// between characters, at least one to a line. Every character but the spaces at the breaks
/// is kept, in order.
#[must_use]
pub fn wrap(text: &str, room: f64) -> Vec<String> {
    let width = |s: &str| crate::font::text_width(s, f64::from(EM));
    let mut lines = Vec::new();
    let mut line = String::new();
    for piece in pieces(text) {
        if line.is_empty() || width(&format!("{line}{piece}")) <= room {
            line.push_str(piece);
        } else {
            lines.push(line.trim_end().to_owned());
            line = piece.trim_start().to_owned();
        }
        // A piece too wide alone (a long list of numbers): what fits goes on this line.
        while width(&line) > room && line.chars().count() > 1 {
            let mut head = String::new();
            for c in line.chars() {
                if !head.is_empty() && width(&format!("{head}{c}")) > room {
                    break;
                }
                head.push(c);
            }
            line = line[head.len()..].to_owned();
            lines.push(head);
        }
    }
    if !line.trim().is_empty() || lines.is_empty() {
        lines.push(line.trim_end().to_owned());
    }
    lines
}

/// `text` cut before each space and each `&`: the pieces a line may break between.
fn pieces(text: &str) -> impl Iterator<Item = &str> {
    let mut starts: Vec<usize> = text.char_indices().filter(|&(i, c)| i > 0 && (c == ' ' || c == '&')).map(|(i, _)| i).collect();
    starts.insert(0, 0);
    starts.push(text.len());
    starts.dedup();
    (0..starts.len() - 1).map(move |i| &text[starts[i]..starts[i + 1]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::font::text_width;
    use crate::theme::LIGHT;
    use proptest::prelude::*;

    fn card() -> Card {
        Card {
            title: "Exercise · the quaternion of Euler angles".to_owned(),
            question: "Find the unit quaternion q = (w, x, y, z) of the rotations by (90, 60, -165) degrees about Y, Z and X in that order (intrinsic: each about the axis turned by the ones before).".to_owned(),
            keys: "ex=quat&seed=1".to_owned(),
        }
    }

    #[test]
    fn the_band_holds_every_line_below_the_views() {
        let (views, panel) = band(&card(), &LIGHT, 800.0, 450.0);
        let panel = panel.expect("room for the card");
        assert_eq!(panel.rect.y, views, "the views end where the card starts");
        assert_eq!(panel.rect.y + panel.rect.h, 450.0);
        assert_eq!(panel.view.caption[0], card().title);
        assert_eq!(panel.view.caption.last().unwrap(), "Answer it in Hypercam: #ex=quat&seed=1");
        assert_eq!(panel.view.caption[1..panel.view.caption.len() - 1].join(" "), card().question, "the whole question, wrapped");
        assert!(panel.rect.h <= MAX_SHARE * 450.0);
    }

    #[test]
    fn a_small_picture_shows_what_fits_and_says_so_and_a_thumbnail_shows_none() {
        let (_, panel) = band(&card(), &LIGHT, 320.0, 180.0);
        let lines = panel.unwrap().view.caption;
        assert_eq!(lines.len(), 3, "{lines:?}");
        assert!(lines[2].ends_with('…'), "{lines:?}");
        assert_eq!(band(&card(), &LIGHT, 160.0, 80.0), (80.0, None));
    }

    #[test]
    fn a_state_string_breaks_before_its_ampersands_and_a_long_number_between_characters() {
        let lines = wrap("ex=quat&ex_euler=90,60,-165&ex_order=yzx", 130.0);
        assert!(lines.len() > 1 && lines[1].starts_with('&'), "{lines:?}");
        assert_eq!(lines.concat(), "ex=quat&ex_euler=90,60,-165&ex_order=yzx");
        let long = "0.1830,-0.6830,-0.1830,0.6830,0.1830,-0.6830";
        let cut = wrap(long, 60.0);
        assert_eq!(cut.concat(), long);
        assert!(cut.iter().all(|l| text_width(l, f64::from(EM)) <= 60.0));
    }

    proptest! {
        #[test]
        fn wrapped_lines_fit_and_keep_every_word(words in proptest::collection::vec("[a-z&=,.0-9·°−]{1,14}", 0..40), room in 1.0f64..900.0) {
            let text = words.join(" ");
            let lines = wrap(&text, room);
            prop_assert!(!lines.is_empty());
            for l in &lines {
                prop_assert!(text_width(l, f64::from(EM)) <= room || l.chars().count() == 1, "{l:?} at {room}");
            }
            let kept: String = lines.concat().chars().filter(|c| *c != ' ').collect();
            let all: String = text.chars().filter(|c| *c != ' ').collect();
            prop_assert_eq!(kept, all);
        }
    }
}
