//! PNG read back, and the picture of a difference, for the snapshot tests (the files are
//! written by `png_writer`).
//!
//! PNG stores straight alpha and tiny-skia premultiplied pixels. The renderer's panels are
//! opaque, so the round trip is exact for its pictures (for translucent pixels
//! premultiplication can lose low bits, which is why goldens are compared after decoding,
//! pixel to pixel, not as bytes of a file).

use tiny_skia::{Pixmap, PremultipliedColorU8};

#[cfg(feature = "png-decode")]
use super::RenderError;

/// A pixmap from PNG bytes (any colour type and depth the `png` crate reads: tiny-skia's
/// decoder, which knows nothing of our encoder).
#[cfg(feature = "png-decode")]
pub fn decode_png(bytes: &[u8]) -> Result<Pixmap, RenderError> {
    Pixmap::decode_png(bytes).map_err(|e| RenderError::Decode(e.to_string()))
}

/// The colour of a differing pixel in the diff picture: opaque magenta.
fn diff_color() -> PremultipliedColorU8 {
    // Opaque, so always a valid premultiplied colour; the fallback is never taken.
    PremultipliedColorU8::from_rgba(255, 0, 255, 255).unwrap_or(PremultipliedColorU8::TRANSPARENT)
}

/// Compares `golden` with `actual`: the number of differing pixels and a picture of it,
/// the golden in light grey with the differing pixels in magenta (for `name.diff.png`).
///
/// Pixels outside either picture count as differing, so pictures of different sizes never
/// compare equal; the diff picture has the golden's size.
#[must_use]
pub fn diff_image(golden: &Pixmap, actual: &Pixmap) -> (usize, Pixmap) {
    let (gw, gh, aw, ah) = (golden.width(), golden.height(), actual.width(), actual.height());
    let mut picture = golden.clone();
    let mut count = 0usize;
    let (a_pixels, g_pixels) = (actual.pixels(), golden.pixels());
    let diff = diff_color();
    let out = picture.pixels_mut();
    for y in 0..gh {
        for x in 0..gw {
            let i = (y * gw + x) as usize;
            let g = g_pixels[i];
            let same = x < aw && y < ah && actual_pixel(a_pixels, aw, x, y) == g;
            out[i] = if same {
                faded(g)
            } else {
                count += 1;
                diff
            };
        }
    }
    // What `actual` has beyond the golden.
    let overlap = u64::from(gw.min(aw)) * u64::from(gh.min(ah));
    let beyond = u64::from(aw) * u64::from(ah) - overlap;
    (count + beyond as usize, picture)
}

fn actual_pixel(pixels: &[PremultipliedColorU8], w: u32, x: u32, y: u32) -> PremultipliedColorU8 {
    pixels[(y * w + x) as usize]
}

/// A pixel as opaque light grey: its luma, three quarters of the way to white.
fn faded(p: PremultipliedColorU8) -> PremultipliedColorU8 {
    let c = p.demultiply();
    let luma = (299 * u32::from(c.red()) + 587 * u32::from(c.green()) + 114 * u32::from(c.blue())) / 1000;
    let luma = luma * u32::from(c.alpha()) / 255 + (255 - u32::from(c.alpha()));
    let v = (255 - (255 - luma) / 4) as u8;
    PremultipliedColorU8::from_rgba(v, v, v, 255).unwrap_or(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use tiny_skia::Color;

    #[test]
    #[cfg(feature = "png-decode")]
    fn png_round_trip_is_pixel_exact() {
        let mut p = Pixmap::new(7, 5).unwrap();
        p.fill(Color::from_rgba8(12, 200, 99, 255));
        p.pixels_mut()[3] = PremultipliedColorU8::from_rgba(1, 2, 3, 255).unwrap();
        let bytes = crate::raster::encode_png(&p);
        let back = decode_png(&bytes).unwrap();
        assert_eq!(back.data(), p.data());
        assert!(matches!(decode_png(b"not a png"), Err(RenderError::Decode(_))));
    }

    #[cfg(feature = "png-decode")]
    proptest::proptest! {
        /// Our encoder read back by the `png` crate's decoder: every pixel comes back, exactly
        /// when opaque and as its straight-alpha value premultiplied again when not.
        #[test]
        fn every_picture_is_read_back_by_an_independent_decoder(
            w in 1u32..40, h in 1u32..12, seed in proptest::prelude::any::<u64>(), opaque in proptest::prelude::any::<bool>()
        ) {
            let mut p = Pixmap::new(w, h).unwrap();
            let mut r = seed | 1;
            for px in p.pixels_mut() {
                // xorshift: smooth runs and noise, so that every filter gets chosen somewhere.
                r ^= r << 13; r ^= r >> 7; r ^= r << 17;
                let [a, b, c, d, ..] = r.to_le_bytes();
                let alpha = if opaque { 255 } else { d };
                *px = tiny_skia::ColorU8::from_rgba(a & 0xf0, b, c, alpha).premultiply();
            }
            let back = decode_png(&crate::raster::encode_png(&p)).unwrap();
            for (x, y) in back.pixels().iter().zip(p.pixels()) {
                proptest::prop_assert_eq!(*x, y.demultiply().premultiply());
            }
        }
    }

    #[test]
    fn diff_counts_and_marks_pixels() {
        let mut a = Pixmap::new(4, 3).unwrap();
        a.fill(Color::WHITE);
        let mut b = a.clone();
        assert_eq!(diff_image(&a, &b).0, 0);
        b.pixels_mut()[5] = PremultipliedColorU8::from_rgba(0, 0, 0, 255).unwrap();
        let (n, picture) = diff_image(&a, &b);
        assert_eq!(n, 1);
        assert_eq!(picture.pixels()[5], diff_color());
        assert_ne!(picture.pixels()[4], diff_color());
        let c = Pixmap::new(5, 3).unwrap();
        assert_eq!(diff_image(&a, &c).0, 12 + 3, "every pixel differs, plus the extra column");
    }
}
