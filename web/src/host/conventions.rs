//! The conventions module as the app sees it (issue 22): what the page's fourth wasm module
//! (web/conventions/, loaded the first time the conventions view needs it) computes for the
//! view, the snippets' code and the answer to "Which convention is this?", as two functions the
//! page hands over (`set_conventions`). The first view carries none of their text.

/// A snippet: its language and its code, or why there is none.
pub type Made = Result<(String, String), String>;

/// `snippet(state, name)`: the code that builds the camera of a canonical state in a system
/// (by name) and prints it.
pub type SnippetFn = Box<dyn Fn(&str, &str) -> Made>;

/// `which(q, beside)`: the answer to "Which convention is this?" for a pasted quaternion and
/// what was pasted beside it, in sentences.
pub type WhichFn = Box<dyn Fn(&str, &str) -> Vec<String>>;

/// The module's two functions.
pub struct Module {
    pub snippet: SnippetFn,
    pub which: WhichFn,
}
