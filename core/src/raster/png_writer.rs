//! The PNG file of a pixmap, written here rather than by the `png` crate: the page's picture
//! module (web/picture) carries this encoder, and the `png` crate's (with `fdeflate` and
//! `crc32fast`'s 16 KB of CRC tables) was about 30 KB of that module's brotli (issue 20). The
//! CLI writes its PNGs with the same function, so a picture the page saves is byte for byte
//! `hypercam render`'s.
//!
//! What is written: the signature, `IHDR`, one `IDAT` and `IEND`. 8 bits per channel, RGB
//! when every pixel is opaque (the renderer's pictures are: a quarter less to compress) and
//! straight-alpha RGBA otherwise (tiny-skia stores premultiplied pixels). Each row takes the
//! filter whose bytes, read as signed, have the smallest sum of magnitudes (libpng's
//! heuristic, and the `png` crate's `Adaptive`), and the rows are deflated by miniz_oxide at
//! level 6 (zlib's default, and the `png` crate's `Balanced`).

use tiny_skia::Pixmap;

/// zlib's default level: past it, miniz_oxide spends much more time for a few percent.
const LEVEL: u8 = 6;

/// The PNG file of `pixmap` (see the module's docs).
#[must_use]
pub fn encode_png(pixmap: &Pixmap) -> Vec<u8> {
    let (width, height) = (pixmap.width(), pixmap.height());
    let opaque = pixmap.pixels().iter().all(|p| p.alpha() == 255);
    let channels: usize = if opaque { 3 } else { 4 };
    let row = width as usize * channels;
    // The rows in straight alpha, each after its filter byte (the filter is applied in place).
    let mut raw = Vec::with_capacity((row + 1) * height as usize);
    let mut previous = vec![0u8; row];
    let mut current = Vec::with_capacity(row);
    let mut candidate = vec![0u8; row];
    let mut best = vec![0u8; row];
    for y in 0..height as usize {
        current.clear();
        let pixels = &pixmap.pixels()[y * width as usize..(y + 1) * width as usize];
        if opaque {
            // Premultiplied and straight are the same when opaque.
            current.extend(pixels.iter().flat_map(|p| [p.red(), p.green(), p.blue()]));
        } else {
            current.extend(pixels.iter().flat_map(|p| {
                let c = p.demultiply();
                [c.red(), c.green(), c.blue(), c.alpha()]
            }));
        }
        let mut best_filter = 0u8;
        let mut best_cost = u64::MAX;
        for filter in 0..5u8 {
            apply_filter(filter, &current, &previous, channels, &mut candidate);
            let cost = candidate.iter().map(|&b| u64::from(b.cast_signed().unsigned_abs())).sum();
            if cost < best_cost {
                (best_cost, best_filter) = (cost, filter);
                best.copy_from_slice(&candidate);
            }
        }
        raw.push(best_filter);
        raw.extend_from_slice(&best);
        std::mem::swap(&mut previous, &mut current);
    }

    let mut header = Vec::with_capacity(13);
    header.extend_from_slice(&width.to_be_bytes());
    header.extend_from_slice(&height.to_be_bytes());
    // Bit depth 8; colour type 2 (RGB) or 6 (RGBA); deflate; adaptive filtering; no interlace.
    header.extend_from_slice(&[8, if opaque { 2 } else { 6 }, 0, 0, 0]);

    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    chunk(&mut out, b"IHDR", &header);
    chunk(&mut out, b"IDAT", &miniz_oxide::deflate::compress_to_vec_zlib(&raw, LEVEL));
    chunk(&mut out, b"IEND", &[]);
    out
}

/// Row `x` filtered by `filter` (0 none, 1 sub, 2 up, 3 average, 4 Paeth) into `out`: each
/// byte less its prediction from the byte `bpp` to the left (a), above (b) and above left (c),
/// wrapping mod 256 (PNG specification, section 9). The first pixel has no left: a = c = 0.
/// One loop per filter, not a match per byte: this is most of the encoder's time.
fn apply_filter(filter: u8, x: &[u8], above: &[u8], bpp: usize, out: &mut [u8]) {
    let n = x.len();
    let first = bpp.min(n);
    match filter {
        0 => out.copy_from_slice(x),
        1 => {
            out[..first].copy_from_slice(&x[..first]);
            for i in first..n {
                out[i] = x[i].wrapping_sub(x[i - bpp]);
            }
        }
        2 => {
            for ((o, &v), &b) in out.iter_mut().zip(x).zip(above) {
                *o = v.wrapping_sub(b);
            }
        }
        3 => {
            for i in 0..first {
                out[i] = x[i].wrapping_sub(above[i] / 2);
            }
            for i in first..n {
                out[i] = x[i].wrapping_sub(((u16::from(x[i - bpp]) + u16::from(above[i])) / 2) as u8);
            }
        }
        _ => {
            for i in 0..first {
                out[i] = x[i].wrapping_sub(paeth(0, above[i], 0));
            }
            for i in first..n {
                out[i] = x[i].wrapping_sub(paeth(x[i - bpp], above[i], above[i - bpp]));
            }
        }
    }
}

/// Of a, b and c, the one nearest to a + b − c (ties to a, then b).
fn paeth(a: u8, b: u8, c: u8) -> u8 {
    let p = i16::from(a) + i16::from(b) - i16::from(c);
    let (pa, pb, pc) = ((p - i16::from(a)).abs(), (p - i16::from(b)).abs(), (p - i16::from(c)).abs());
    if pa <= pb && pa <= pc {
        a
    } else if pb <= pc {
        b
    } else {
        c
    }
}

/// Appends the chunk `kind` with `data`: its length, its type, the data and the CRC of the
/// type and data.
fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    // A pixmap's side is at most i32::MAX / 4 and its compressed rows fit in memory; a chunk of
    // 2³¹ bytes or more cannot be written in PNG, which the sizes tiny-skia allows never reach.
    out.extend_from_slice(&u32::try_from(data.len()).unwrap_or(u32::MAX).to_be_bytes());
    let start = out.len();
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    let crc = crc32(&out[start..]);
    out.extend_from_slice(&crc.to_be_bytes());
}

/// CRC-32 (ISO 3309, the polynomial 0xEDB88320 reflected), as PNG checks its chunks with.
fn crc32(bytes: &[u8]) -> u32 {
    !bytes.iter().fold(!0u32, |crc, &b| CRC_TABLE[((crc ^ u32::from(b)) & 0xff) as usize] ^ (crc >> 8))
}

/// The CRC of each byte value, computed when compiling (1 KB, against crc32fast's 16).
const CRC_TABLE: [u32; 256] = {
    let mut table = [0u32; 256];
    let mut n = 0;
    while n < 256 {
        let mut c = n as u32;
        let mut k = 0;
        while k < 8 {
            c = if c & 1 == 1 { 0xedb8_8320 ^ (c >> 1) } else { c >> 1 };
            k += 1;
        }
        table[n] = c;
        n += 1;
    }
    table
};

#[cfg(test)]
mod tests {
    use super::*;
    use tiny_skia::{Color, PremultipliedColorU8};

    #[test]
    fn the_crc_is_png_s() {
        // The CRC of "IEND" with no data: every PNG ends with these bytes.
        assert_eq!(crc32(b"IEND"), 0xae42_6082);
        assert_eq!(crc32(b"123456789"), 0xcbf4_3926, "the CRC-32 check value");
    }

    #[test]
    fn paeth_picks_the_nearest_with_png_s_ties() {
        assert_eq!(paeth(10, 20, 10), 20); // p = 20: b exactly
        assert_eq!(paeth(20, 10, 10), 20); // p = 20: a exactly
        assert_eq!(paeth(10, 10, 10), 10); // all tie: a
        assert_eq!(paeth(0, 255, 255), 0); // p = 0
        assert_eq!(paeth(200, 100, 250), 100); // p = 50: b is nearest
    }

    #[test]
    fn every_filter_is_undone_by_its_inverse() {
        let above: Vec<u8> = (0..24u8).map(|i| i.wrapping_mul(37)).collect();
        let x: Vec<u8> = (0..24u8).map(|i| i.wrapping_mul(91).wrapping_add(5)).collect();
        for filter in 0..5 {
            let mut f = vec![0; x.len()];
            apply_filter(filter, &x, &above, 3, &mut f);
            // Reconstruction, left to right, as a decoder does it.
            let mut back = vec![0u8; x.len()];
            for i in 0..x.len() {
                let a = if i >= 3 { back[i - 3] } else { 0 };
                let (b, c) = (above[i], if i >= 3 { above[i - 3] } else { 0 });
                let p = match filter {
                    0 => 0,
                    1 => a,
                    2 => b,
                    3 => ((u16::from(a) + u16::from(b)) / 2) as u8,
                    _ => paeth(a, b, c),
                };
                back[i] = f[i].wrapping_add(p);
            }
            assert_eq!(back, x, "filter {filter}");
        }
    }

    #[test]
    fn an_opaque_picture_is_rgb_and_a_translucent_one_rgba() {
        let mut p = Pixmap::new(3, 2).unwrap();
        p.fill(Color::from_rgba8(10, 20, 30, 255));
        let png = encode_png(&p);
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(&png[12..16], b"IHDR");
        assert_eq!(&png[16..24], &[0, 0, 0, 3, 0, 0, 0, 2]);
        assert_eq!(png[25], 2, "RGB");
        assert_eq!(&png[png.len() - 12..], b"\0\0\0\0IEND\xae\x42\x60\x82");
        p.pixels_mut()[4] = PremultipliedColorU8::from_rgba(5, 5, 5, 128).unwrap();
        assert_eq!(encode_png(&p)[25], 6, "RGBA");
    }
}
