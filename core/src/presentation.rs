//! How a state is shown, as opposed to what it is: which views are drawn, whether the controls
//! are shown, how large text and lines are, the palette, and which system's words the
//! conventions view and the numbers speak. These are state keys like any other (`views=`,
//! `panel=`, `scale=`, `theme=`, `conv=`), so a slide's iframe, a golden and a CLI picture say
//! how they look in the same string that says what they show.

use crate::systems::{NAMES as SYSTEM_NAMES, System, find};
use crate::theme::Theme;
use crate::view::ViewKind;

/// The views a picture shows (at least one): a set of [`ViewKind`]s, of which `views=` names
/// the three places of a picture ([`Views::KINDS`]). A lesson's own view counts as the view
/// whose place it takes ([`ViewKind::place`]): the matrices lesson's NDC cube is its
/// `hypersphere`, the q and −q pair of insets is its `camera`, the arcball lesson's ball lies
/// on its `world`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Views {
    /// One bit a place, by its index in [`Views::KINDS`] (a set that is `Copy` and `const`).
    bits: u8,
}

impl Default for Views {
    /// All three: the world with the camera's picture inset, beside the hypersphere.
    fn default() -> Views {
        Views::ALL
    }
}

impl Views {
    /// The views `views=` names, in canonical order: every view kind takes one of their places.
    pub const KINDS: [ViewKind; 3] = [ViewKind::World, ViewKind::Camera, ViewKind::Hypersphere];
    pub const ALL: Views = Views { bits: (1 << Views::KINDS.len()) - 1 };
    /// The words of `views=`, in canonical order (the kinds' names).
    pub const NAMES: &'static [&'static str] = &[Views::KINDS[0].name(), Views::KINDS[1].name(), Views::KINDS[2].name()];

    /// The set of `kinds` (each counted by the place it takes).
    #[must_use]
    pub fn of(kinds: &[ViewKind]) -> Views {
        kinds.iter().fold(Views { bits: 0 }, |v, k| Views { bits: v.bits | Views::bit(*k) })
    }

    /// The bit of the place `kind` takes.
    fn bit(kind: ViewKind) -> u8 {
        Views::KINDS.iter().position(|k| *k == kind.place()).map_or(0, |i| 1 << i)
    }

    /// Whether the views include `kind`'s place (`contains(ViewKind::Ndc)` is whether the
    /// hypersphere's place is shown).
    #[must_use]
    pub fn contains(self, kind: ViewKind) -> bool {
        self.bits & Views::bit(kind) != 0
    }

    /// A comma list of [`Views::NAMES`] in any order, each at most once, at least one. The
    /// CLI's `--view both` (before `views=` existed) is all three.
    pub fn parse(s: &str) -> Result<Views, ViewsError> {
        if s.trim() == "both" {
            return Ok(Views::ALL);
        }
        let mut v = Views { bits: 0 };
        for word in s.split(',').map(str::trim) {
            if word.is_empty() {
                return Err(ViewsError::Empty);
            }
            let kind = *Views::KINDS.iter().find(|k| k.name() == word).ok_or_else(|| ViewsError::Unknown(word.to_owned()))?;
            if v.contains(kind) {
                return Err(ViewsError::Twice(word.to_owned()));
            }
            v = Views { bits: v.bits | Views::bit(kind) };
        }
        Ok(v)
    }

    /// The canonical comma list.
    #[must_use]
    pub fn name(&self) -> String {
        self.names().join(",")
    }

    /// The views shown, in canonical order.
    #[must_use]
    pub fn names(&self) -> Vec<&'static str> {
        Views::KINDS.iter().filter(|k| self.contains(**k)).map(|k| k.name()).collect()
    }

    /// The set whose bit `i` says whether `KINDS[i]` is shown (the tests walk every set).
    #[cfg(test)]
    pub(crate) fn from_bits(bits: u8) -> Views {
        let kinds: Vec<ViewKind> = Views::KINDS.iter().enumerate().filter(|(i, _)| bits & 1 << i != 0).map(|(_, k)| *k).collect();
        Views::of(&kinds)
    }

    /// How many views are shown.
    #[must_use]
    pub fn count(&self) -> usize {
        self.bits.count_ones() as usize
    }
}

/// Why a `views=` list was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ViewsError {
    Empty,
    Unknown(String),
    Twice(String),
}

/// How the controls are shown beside the views.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PanelMode {
    /// The controls and numbers in a side (or bottom) panel.
    Open,
    /// The views full-frame, with a small button that opens the controls as a drawer over them.
    Closed,
    /// Chrome-less, for an embed: the views only (and a link to open the state in a tab).
    None,
}

impl PanelMode {
    /// Below this size (CSS px) the default is [`PanelMode::Closed`]: a slide's iframe
    /// (800×450, 640×360) is too small to share with the controls.
    pub const OPEN_MIN: (f64, f64) = (960.0, 600.0);

    /// The mode of a `width` × `height` CSS px page: the state's own, else open when the
    /// page is at least [`PanelMode::OPEN_MIN`], else closed. (A default that depends on the
    /// size is not printed: the same URL opens well in a tab and on a slide.)
    #[must_use]
    pub fn resolve(panel: Option<PanelMode>, width: f64, height: f64) -> PanelMode {
        panel.unwrap_or(if width >= PanelMode::OPEN_MIN.0 && height >= PanelMode::OPEN_MIN.1 { PanelMode::Open } else { PanelMode::Closed })
    }
}

crate::words::words!(PanelMode { PanelMode::Open => "open", PanelMode::Closed => "closed", PanelMode::None => "none" });

/// What the conventions view shows (`conv=`): every system, or one, whose words the numbers
/// then speak too (its quaternion's order, its Euler angles, its matrix). It never changes
/// how a state is read: `q=` is always the lecture's w, x, y, z.
#[derive(Clone, Copy)]
pub enum Conv {
    All,
    One(&'static System),
}

/// By name: a system is one of the table's statics (and its fields' `Debug` would be code the
/// page's modules carry for nothing).
impl PartialEq for Conv {
    fn eq(&self, other: &Conv) -> bool {
        self.name() == other.name()
    }
}

impl std::fmt::Debug for Conv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Conv({})", self.name())
    }
}

impl Conv {
    /// `conv=`'s words: `all`, then the systems' names in the table's order.
    pub const NAMES: [&'static str; SYSTEM_NAMES.len() + 1] = {
        let mut names = ["all"; SYSTEM_NAMES.len() + 1];
        let mut i = 0;
        while i < SYSTEM_NAMES.len() {
            names[i + 1] = SYSTEM_NAMES[i];
            i += 1;
        }
        names
    };

    /// `all` or a system's name.
    #[must_use]
    pub fn parse(word: &str) -> Option<Conv> {
        if word == "all" { Some(Conv::All) } else { find(word).map(Conv::One) }
    }

    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Conv::All => "all",
            Conv::One(s) => s.name,
        }
    }

    /// The one system the numbers speak, if one is named.
    #[must_use]
    pub fn system(self) -> Option<&'static System> {
        match self {
            Conv::All => None,
            Conv::One(s) => Some(s),
        }
    }
}

/// Everything about how the state is shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Presentation {
    pub views: Views,
    /// `None`: it depends on the page's size ([`PanelMode::resolve`]).
    pub panel: Option<PanelMode>,
    /// Text, line widths and markers of the views and the UI, times this (in `state::limits::SCALE`).
    pub scale: f64,
    pub theme: Theme,
    /// The conventions view: closed (`None`), or open on every system or one.
    pub conv: Option<Conv>,
}

impl Default for Presentation {
    fn default() -> Presentation {
        Presentation { views: Views::ALL, panel: None, scale: 1.0, theme: Theme::default(), conv: None }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn views_parse_in_any_order_and_print_canonically() {
        let v = Views::parse("hypersphere,world").unwrap();
        assert_eq!(v, Views::of(&[ViewKind::World, ViewKind::Hypersphere]));
        assert!(v.contains(ViewKind::Ndc) && v.contains(ViewKind::Ball) && !v.contains(ViewKind::CameraMinus), "a lesson's view by its place");
        assert_eq!(v.name(), "world,hypersphere");
        assert_eq!(Views::parse(&Views::ALL.name()).unwrap(), Views::ALL);
        assert_eq!(Views::parse("both").unwrap(), Views::ALL);
        assert_eq!(Views::parse("camera,camera"), Err(ViewsError::Twice("camera".into())));
        assert_eq!(Views::parse(""), Err(ViewsError::Empty));
        assert_eq!(Views::parse("world,"), Err(ViewsError::Empty));
        assert_eq!(Views::parse("ndc"), Err(ViewsError::Unknown("ndc".into())));
    }

    #[test]
    fn every_nonempty_set_of_views_round_trips() {
        for bits in 1..8u8 {
            let v = Views::from_bits(bits);
            assert_eq!(Views::parse(&v.name()).unwrap(), v);
            assert_eq!(v.count(), bits.count_ones() as usize);
        }
    }

    #[test]
    fn the_panel_opens_by_default_on_a_page_and_closes_on_a_slide() {
        assert_eq!(PanelMode::resolve(None, 1280.0, 720.0), PanelMode::Open);
        assert_eq!(PanelMode::resolve(None, 960.0, 600.0), PanelMode::Open);
        assert_eq!(PanelMode::resolve(None, 959.0, 720.0), PanelMode::Closed);
        assert_eq!(PanelMode::resolve(None, 800.0, 450.0), PanelMode::Closed);
        assert_eq!(PanelMode::resolve(Some(PanelMode::None), 1920.0, 1080.0), PanelMode::None);
        assert_eq!(PanelMode::resolve(Some(PanelMode::Open), 640.0, 360.0), PanelMode::Open);
        for m in [PanelMode::Open, PanelMode::Closed, PanelMode::None] {
            assert_eq!(PanelMode::parse(m.name()), Some(m));
        }
    }

    #[test]
    fn conv_names_all_and_every_system_and_reads_back_each() {
        assert_eq!(Conv::NAMES.len(), crate::conventions::SYSTEMS.len() + 1);
        assert_eq!(Conv::NAMES[0], "all");
        for name in Conv::NAMES {
            let c = Conv::parse(name).expect(name);
            assert_eq!(c.name(), name);
            assert_eq!(c.system().map(|s| s.name), (name != "all").then_some(name));
        }
        assert_eq!(Conv::parse("Scipy"), None, "the parser lower-cases first (any_case)");
        assert_eq!(Conv::parse("numpy"), None);
    }
}
