//! A small test harness for the side panel: egui run headlessly (no window, no GPU) with its
//! AccessKit tree on, read with `kittest` (the query library under egui's own `egui_kittest`,
//! whose 0.38 release the registry here does not serve; 0.37 is built on egui 0.37, another
//! `egui` than the app's). It does what `egui_kittest::Harness` does for these tests: each
//! frame runs the app's [`Controls::show`] on the state and the state's report, exactly as the
//! app's side panel does; the tree it outputs is queried by label (what a user, or a screen
//! reader, sees); a node is clicked with pointer events at its rectangle, or given a value
//! with the AccessKit action a screen reader sends. Every event goes through the real widgets.

use std::cell::RefCell;
use std::fmt;

use eframe::egui;
use egui::accesskit;
use hypercam_core::state::State;
use hypercam_web::lessons::Panels;
use hypercam_web::panel::controls::Controls;
use kittest::{AccessKitNode, NodeT, Queryable};

/// Events queued by nodes, given to egui one frame each (as `egui_kittest` does).
type Queue = RefCell<Vec<egui::Event>>;

/// The side panel's width in the app (`Panel::left("controls-side")`'s default), and a height
/// that shows every section without scrolling.
const SIZE: egui::Vec2 = egui::vec2(310.0, 4000.0);
/// Seconds per frame, on egui's clock (the players advance by it).
const FRAME_S: f64 = 0.05;
/// Frames a change may take to settle (egui repaints once or twice after input).
const MAX_STEPS: usize = 12;

pub struct Harness {
    ctx: egui::Context,
    tree: kittest::State,
    queue: Queue,
    time: f64,
    controls: Controls,
    lessons: Panels,
    pub state: State,
}

impl Harness {
    /// The side panel showing `state`, settled (the first frames lay out the grids).
    pub fn new(state: State) -> Harness {
        let ctx = egui::Context::default();
        // The app's one font (the default fonts are not in this build): without it egui
        // would have no glyphs to lay out.
        ctx.set_fonts(hypercam_web::ui::fonts::definitions());
        ctx.enable_accesskit();
        ctx.all_styles_mut(|style| style.animation_time = 0.0);
        let (mut controls, mut lessons, mut state) = (Controls::default(), Panels::default(), state);
        let mut output = frame(&ctx, FRAME_S, &mut controls, &mut lessons, &mut state, None);
        let tree = kittest::State::new(output.platform_output.accesskit_update.take().expect("AccessKit is on"));
        let mut h = Harness { ctx, tree, queue: RefCell::default(), time: FRAME_S, controls, lessons, state };
        h.run();
        h
    }

    /// What the panel asked the page to do since the last call (the app hands these to the
    /// page after each frame).
    pub fn take_requested(&mut self) -> Vec<hypercam_web::host::shared::PageAction> {
        std::mem::take(&mut self.controls.requested)
    }

    /// One frame, its tree read.
    fn frame(&mut self, event: Option<egui::Event>) -> egui::FullOutput {
        self.time += FRAME_S;
        let mut output = frame(&self.ctx, self.time, &mut self.controls, &mut self.lessons, &mut self.state, event);
        self.tree.update(output.platform_output.accesskit_update.take().expect("AccessKit is on"));
        output
    }

    /// One frame per queued event (or one frame when none is queued).
    pub fn step(&mut self) {
        let events = self.queue.take();
        if events.is_empty() {
            self.frame(None);
        }
        for e in events {
            self.frame(Some(e));
        }
    }

    /// The queued events, then frames until egui asks for no more (at least two, so that a
    /// change shows in the numbers: a frame's panels show the report it began with).
    pub fn run(&mut self) {
        self.step();
        for _ in 0..MAX_STEPS {
            let out = self.frame(None);
            let again = out.viewport_output.get(&egui::ViewportId::ROOT).is_some_and(|v| v.repaint_delay.is_zero());
            if !again {
                return;
            }
        }
        panic!("the panel still repaints after {MAX_STEPS} frames (an animation playing? use step)");
    }

    /// `n` frames (an animation plays on while they run).
    pub fn steps(&mut self, n: usize) {
        self.step();
        for _ in 1..n {
            self.frame(None);
        }
    }

    pub fn root(&self) -> Node<'_> {
        Node { node: self.tree.root(), queue: &self.queue, pixels_per_point: self.ctx.pixels_per_point() }
    }

    /// Every text the panel shows (its labels, in the tree's order).
    pub fn texts(&self) -> Vec<String> {
        self.root()
            .children_recursive()
            // AccessKit keeps a label's text in its value (kittest's queries read it there too).
            .filter(|n| n.node.role() == accesskit::Role::Label)
            .filter_map(|n| n.node.value())
            .collect()
    }

    /// Whether the panel shows exactly `text` (a label's text).
    pub fn shows(&self, text: &str) -> bool {
        self.texts().iter().any(|t| t == text)
    }

    /// The text shown right after the label `label` (a grid's value beside its name).
    #[track_caller]
    pub fn after(&self, label: &str) -> String {
        let texts = self.texts();
        let i = texts.iter().position(|t| t == label).unwrap_or_else(|| panic!("no label {label:?} in {texts:#?}"));
        texts.get(i + 1).cloned().unwrap_or_default()
    }
}

/// One frame of the side panel at `time` (seconds), as the app's controls step draws it (`app/controls.rs`) (without its scroll
/// area: the screen is tall enough): the controls, given the report of the state as the frame
/// begins, then the numbers of the state after them.
fn frame(
    ctx: &egui::Context,
    time: f64,
    controls: &mut Controls,
    lessons: &mut Panels,
    state: &mut State,
    event: Option<egui::Event>,
) -> egui::FullOutput {
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, SIZE)),
        time: Some(time),
        predicted_dt: FRAME_S as f32,
        events: event.into_iter().collect(),
        ..Default::default()
    };
    let start = hypercam_core::report::Report::new(state);
    let mut output = ctx.run_ui(input, |ui| {
        let before = state.clone();
        // Its return value (the state was replaced as a whole) clears the app's trail only.
        let _ = controls.show(ui, state, &start, lessons);
        if *state != before {
            // As the app: the lesson panels showed the state the frame began with; they catch
            // up at the next frame.
            ui.ctx().request_repaint();
        }
        let rows = hypercam_web::panel::numbers::rows(&hypercam_core::report::Report::new(state), state, lessons.rows(state));
        hypercam_web::panel::numbers::show(ui, &rows, state.presentation.theme.palette());
    });
    // Nothing is painted: the font atlas's updates are dropped (egui insists it be said).
    output.textures_delta.clear();
    output
}

impl<'tree, 'node> Queryable<'tree, 'node, Node<'tree>> for Harness
where
    'node: 'tree,
{
    fn queryable_node(&'node self) -> Node<'tree> {
        self.root()
    }
}

/// A node of the panel's AccessKit tree, able to queue the events a user's actions make.
#[derive(Clone, Copy)]
pub struct Node<'tree> {
    node: AccessKitNode<'tree>,
    queue: &'tree Queue,
    pixels_per_point: f32,
}

impl fmt::Debug for Node<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        kittest::debug_fmt_node(self, f)
    }
}

impl<'tree> NodeT<'tree> for Node<'tree> {
    fn accesskit_node(&self) -> AccessKitNode<'tree> {
        self.node
    }

    fn new_related(&self, node: AccessKitNode<'tree>) -> Self {
        Node { node, ..*self }
    }
}

impl Node<'_> {
    fn push(&self, e: egui::Event) {
        self.queue.borrow_mut().push(e);
    }

    /// The node's rectangle in points (AccessKit has it in pixels).
    #[must_use]
    pub fn rect(&self) -> egui::Rect {
        let r = self.node.bounding_box().expect("an egui node has a rectangle");
        let s = f64::from(self.pixels_per_point);
        egui::Rect::from_min_max(egui::pos2((r.x0 / s) as f32, (r.y0 / s) as f32), egui::pos2((r.x1 / s) as f32, (r.y1 / s) as f32))
    }

    /// A mouse click at the node's centre: move there, press, release.
    pub fn click(&self) {
        let pos = self.rect().center();
        self.push(egui::Event::PointerMoved(pos));
        for pressed in [true, false] {
            self.push(egui::Event::PointerButton { pos, button: egui::PointerButton::Primary, pressed, modifiers: egui::Modifiers::NONE });
        }
    }

    /// A mouse drag from the node's centre by `by` points (press, move in steps, release).
    pub fn drag(&self, by: egui::Vec2) {
        let from = self.rect().center();
        self.push(egui::Event::PointerMoved(from));
        self.push(egui::Event::PointerButton { pos: from, button: egui::PointerButton::Primary, pressed: true, modifiers: egui::Modifiers::NONE });
        for k in 1..=4 {
            self.push(egui::Event::PointerMoved(from + by * (k as f32 / 4.0)));
        }
        self.push(egui::Event::PointerButton {
            pos: from + by,
            button: egui::PointerButton::Primary,
            pressed: false,
            modifiers: egui::Modifiers::NONE,
        });
    }

    /// Sets a slider's or a number field's value, as a screen reader does (AccessKit's SetValue).
    pub fn set_value(&self, value: f64) {
        let (target_node, target_tree) = self.node.locate();
        self.push(egui::Event::AccessKitActionRequest(accesskit::ActionRequest {
            action: accesskit::Action::SetValue,
            target_node,
            target_tree,
            data: Some(accesskit::ActionData::NumericValue(value)),
        }));
    }

    /// The node's numeric value (a slider's, a number field's).
    #[must_use]
    pub fn number(&self) -> Option<f64> {
        self.node.numeric_value()
    }

    /// Whether a selectable (a toggle) is on.
    #[must_use]
    pub fn selected(&self) -> bool {
        self.node.toggled() == Some(accesskit::Toggled::True) || self.node.is_selected() == Some(true)
    }

    #[must_use]
    pub fn enabled(&self) -> bool {
        !self.node.is_disabled()
    }
}
