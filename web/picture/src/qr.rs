//! The QR code of the *Share* overlay: the link to the current state, for a hall of students
//! to scan from the projector (`site/app/share.js` draws it, with *Copy link* and *Copy embed code*).
//!
//! Encoded by the `qrcode` crate at error correction level M (15 % of the code may be lost:
//! a projector's glare, a head in the way), falling back to L for a link too long for M at
//! the largest version; the page draws each module as a square of whole pixels.

use qrcode::{Color, EcLevel, QrCode};

/// A QR code's modules, row by row from the top left, `true` for dark; without the quiet
/// zone (the page draws the four-module margin the standard asks for).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Modules {
    /// Modules per side (21 for version 1, 4 more per version).
    pub width: usize,
    pub dark: Vec<bool>,
}

/// The QR code of `text`, or why there is none (a text past what a QR code holds).
pub fn qr(text: &str) -> Result<Modules, String> {
    let code = QrCode::with_error_correction_level(text, EcLevel::M)
        .or_else(|_| QrCode::with_error_correction_level(text, EcLevel::L))
        .map_err(|e| format!("a QR code cannot hold this link ({} bytes): {e}", text.len()))?;
    let dark = code.to_colors().into_iter().map(|c| c == Color::Dark).collect();
    Ok(Modules { width: code.width(), dark })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The code as a greyscale picture with a quiet zone, `px` pixels per module, decoded by
    /// a reader that knows nothing of the encoder (rqrr).
    fn decode(m: &Modules, px: usize) -> String {
        let side = (m.width + 8) * px;
        let mut image = rqrr::PreparedImage::prepare_from_greyscale(side, side, |x, y| {
            let (mx, my) = ((x / px).wrapping_sub(4), (y / px).wrapping_sub(4));
            let dark = mx < m.width && my < m.width && m.dark[my * m.width + mx];
            if dark { 0 } else { 255 }
        });
        let grids = image.detect_grids();
        assert_eq!(grids.len(), 1, "one code found");
        grids[0].decode().expect("decodes").1
    }

    #[test]
    fn the_code_decodes_to_the_link() {
        let link = "http://127.0.0.1:8080/#lesson=euler&model=euler&euler=30,90,0&views=world,hypersphere";
        let m = qr(link).unwrap();
        assert_eq!(m.dark.len(), m.width * m.width);
        assert_eq!((m.width - 17) % 4, 0, "a QR version's side");
        assert_eq!(decode(&m, 4), link);
    }

    #[test]
    fn a_long_state_still_fits_and_a_huge_one_is_refused() {
        let long = format!("https://example.org/hypercam/#{}", "q=0.123456789,0.23456789,0.3456789,0.456789&".repeat(20));
        let m = qr(&long).unwrap();
        assert!(m.width <= 177);
        assert_eq!(decode(&m, 2), long);
        let huge = "x".repeat(8000);
        assert!(qr(&huge).unwrap_err().starts_with("a QR code cannot hold this link (8000 bytes)"));
    }
}
