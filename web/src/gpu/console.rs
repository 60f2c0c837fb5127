//! Reporting renderer problems without panicking: the browser console on wasm32, stderr
//! natively (tests).

/// Logs a warning.
pub fn warn(message: &str) {
    #[cfg(target_arch = "wasm32")]
    web_sys::console::warn_1(&format!("hypercam gpu: {message}").into());
    #[cfg(not(target_arch = "wasm32"))]
    eprintln!("hypercam gpu: {message}");
}

/// Logs an informational line (once per start-up, e.g. the chosen formats).
pub fn info(message: &str) {
    #[cfg(target_arch = "wasm32")]
    web_sys::console::info_1(&format!("hypercam gpu: {message}").into());
    #[cfg(not(target_arch = "wasm32"))]
    eprintln!("hypercam gpu: {message}");
}
