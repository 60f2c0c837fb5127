//! The page's exercise module (issue 21, decision 84): what only a state with an exercise
//! (`ex=KIND`) needs, in a wasm module of its own that the page fetches when it first shows
//! one, so the first view carries none of it: the kinds (their givens, questions and right
//! answers) and the marking, which names the mistake an answer matches. The main module keeps
//! the exercise's keys (it reads and prints the state) and hides the camera's numbers while the
//! answer is not to be shown; the page's Exercise card (`site/app/exercise.js`) asks this one.
//!
//! Each function takes the canonical state string the app prints and returns JSON, or the
//! reason it cannot, naming the key or the field. The wasm/native split is on the `mod` line.

pub mod sitting;

#[cfg(target_arch = "wasm32")]
mod bindings;
