//! The page's conventions module (issue 22): what only the conventions view needs and the first
//! view does without, in a wasm module of its own that the page fetches the first time the view
//! shows code or is asked "Which convention is this?": the code that builds the camera in each
//! system's library and prints it (the CLI's `snippet`), and the answer to a pasted pair. The
//! main module keeps the systems' table, the numbers in each system's words and the fields that
//! read a system's numbers (they are needed at once, and small).
//!
//! The wasm/native split is on the `mod` line: these functions are the module's, and the app's
//! tests call them natively.

use hypercam_core::conventions::{entry, find, identify, snippets};
use hypercam_core::state::State;

#[cfg(target_arch = "wasm32")]
mod bindings;

/// The code that builds the camera of `state` (a state string) in the system `name` and prints
/// it: `(language, code)`, or why not (a bad state, naming its key; an unknown system).
pub fn snippet(state: &str, name: &str) -> Result<(String, String), String> {
    let state = State::parse(state).map_err(|e| e.to_string())?.state;
    let system = find(name).ok_or_else(|| format!("{name:?} is not a system"))?;
    let s = snippets::snippet(&entry(system, &state));
    Ok((s.language.to_owned(), s.code))
}

/// The answer to "Which convention is this?" for the quaternion `q` and what was pasted beside
/// it (a matrix, Euler angles or a COLMAP line), in sentences.
#[must_use]
pub fn which(q: &str, beside: &str) -> Vec<String> {
    identify::sentences(q, beside)
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_snippet_is_the_cli_s_and_a_bad_request_says_why() {
        let (language, code) = super::snippet("q=0.9,0.1,0.3,-0.2", "scipy").unwrap();
        assert_eq!(language, "python");
        assert!(code.contains("Rotation.from_quat([0.10259783520851541, 0.3077935056255462, -0.20519567041703082, 0.9233805168766387])"), "{code}");
        assert_eq!(super::snippet("q=0,0,0,0", "scipy").unwrap_err(), "q: a zero quaternion has no orientation");
        assert_eq!(super::snippet("", "numpy").unwrap_err(), "\"numpy\" is not a system");
        assert!(super::which("1 0 0 0", "1 0 0 0 1 0 0 0 1")[0].starts_with("They agree in: "));
    }
}
