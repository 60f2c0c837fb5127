//! How the state is shown (see [`crate::presentation`]): `views=`, `panel=`, `scale=`, `theme=`,
//! `conv=`.

use super::super::Problem;
use super::super::key::{Form, Key, Number};
use super::super::limits::SCALE;
use crate::exact::format;
use crate::presentation::{Conv, PanelMode, Views, ViewsError};
use crate::theme::Theme;

pub const VIEWS: Key = Key {
    read: |r, v| {
        if let Some(v) = v {
            r.state.presentation.views = Views::parse(v).map_err(|e| {
                r.error(match e {
                    ViewsError::Empty => Problem::Conflict("needs at least one of world, camera, hypersphere, comma-separated"),
                    ViewsError::Twice(word) => Problem::ListedTwice(word),
                    ViewsError::Unknown(word) => Problem::UnknownValue { value: word, allowed: Views::NAMES.to_vec() },
                })
            })?;
        }
        Ok(())
    },
    print: |s| (s.presentation.views != Views::ALL).then(|| s.presentation.views.name()),
    ..Key::new("views", "the views drawn (a lesson's own view counts as the one whose place it takes)", "all three").words(Views::NAMES, true)
};

pub const PANEL: Key = Key {
    read: |r, v| {
        if let Some(v) = v {
            r.state.presentation.panel = Some(r.word(v, PanelMode::parse, PanelMode::NAMES)?);
        }
        Ok(())
    },
    print: |s| s.presentation.panel.map(|p| p.name().to_owned()),
    ..Key::new("panel", "the controls beside the views, behind a button, or none", "by the page's size").words(PanelMode::NAMES, false)
};

pub const SCALE_KEY: Key = Key {
    form: Form::Numbers { numbers: &[Number::within(SCALE)], now: |s| Some(vec![s.presentation.scale]) },
    read: |r, v| r.single_into(v, |s| &mut s.presentation.scale),
    print: |s| (s.presentation.scale != 1.0).then(|| format(s.presentation.scale)),
    ..Key::new("scale", "text, line widths and markers of the views and the UI, times this", "`1`")
};

pub const THEME: Key = word_key!("theme", Theme, presentation.theme, "the palette", "`light`");

pub const CONV: Key = Key {
    read: |r, v| {
        if let Some(v) = v {
            r.state.presentation.conv = Some(r.word(v, Conv::parse, &Conv::NAMES)?);
        }
        Ok(())
    },
    print: |s| s.presentation.conv.map(|c| c.name().to_owned()),
    ..Key::new("conv", "the conventions view: open on one system (scipy, opencv…: the numbers then speak it) or on all", "closed")
        .words(&Conv::NAMES, false)
};
