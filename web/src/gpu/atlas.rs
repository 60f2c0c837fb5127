//! Where each view's picture lies in the one offscreen target that all views of a frame share.
//!
//! Why one target: on WebGL2 a render pass costs about 50 calls of the context (binding and
//! clearing every attachment, the resolve, the discard) and each command buffer another 20
//! (wgpu's GL queue resets its state for each): three views in three passes cost 150 calls
//! that one pass does not. The views cannot share the canvas's layout (the camera inset lies
//! on the world view, and each view needs its own depth), so their pictures are packed side
//! by side on shelves: left to right, and a new shelf below when the next picture would make a
//! row wider than the device allows.

/// A rectangle of the shared target, device px, top-left origin (wgpu's framebuffer
/// coordinates, which the blit's `textureLoad` uses too).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Region {
    pub origin: [u32; 2],
    pub size: [u32; 2],
}

/// The regions of pictures of `sizes` (each non-zero) and the size of the target that holds
/// them all, no side over `max`; `None` if they do not fit.
#[must_use]
pub fn pack(sizes: &[[u32; 2]], max: u32) -> Option<(Vec<Region>, [u32; 2])> {
    let mut regions = Vec::with_capacity(sizes.len());
    let (mut x, mut y, mut row_height, mut width) = (0u32, 0u32, 0u32, 0u32);
    for &[w, h] in sizes {
        if w > max || h > max {
            return None;
        }
        if x > 0 && x.checked_add(w)? > max {
            y = y.checked_add(row_height)?;
            (x, row_height) = (0, 0);
        }
        if y.checked_add(h)? > max {
            return None;
        }
        regions.push(Region { origin: [x, y], size: [w, h] });
        x += w;
        row_height = row_height.max(h);
        width = width.max(x);
    }
    Some((regions, [width.max(1), (y + row_height).max(1)]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn overlap(a: &Region, b: &Region) -> bool {
        (0..2).all(|i| a.origin[i] < b.origin[i] + b.size[i] && b.origin[i] < a.origin[i] + a.size[i])
    }

    #[test]
    fn pictures_lie_side_by_side_then_on_a_new_shelf() {
        let (r, size) = pack(&[[640, 720], [640, 720], [230, 150]], 2048).unwrap();
        assert_eq!(r.iter().map(|r| r.origin).collect::<Vec<_>>(), [[0, 0], [640, 0], [1280, 0]]);
        assert_eq!(size, [1510, 720]);
        let (r, size) = pack(&[[1920, 2160], [1920, 2160], [690, 460]], 4096).unwrap();
        assert_eq!(r[2].origin, [0, 2160], "the inset starts a shelf of its own");
        assert_eq!(size, [3840, 2620]);
    }

    #[test]
    fn regions_never_overlap_and_stay_inside() {
        for max in [1000u32, 1500, 4096] {
            let sizes: Vec<[u32; 2]> = (1..12).map(|i| [37 * i % 290 + 1, 53 * i % 170 + 1]).collect();
            let Some((r, size)) = pack(&sizes, max) else { panic!("{max}") };
            for (i, a) in r.iter().enumerate() {
                assert_eq!(a.size, sizes[i]);
                assert!(a.origin[0] + a.size[0] <= size[0] && a.origin[1] + a.size[1] <= size[1]);
                assert!(size[0] <= max && size[1] <= max);
                assert!(r[..i].iter().all(|b| !overlap(a, b)), "{a:?}");
            }
        }
    }

    #[test]
    fn what_does_not_fit_is_refused() {
        assert_eq!(pack(&[[5000, 10]], 4096), None);
        assert_eq!(pack(&[[10, 3000], [4090, 3000]], 4096), None, "two shelves of 3000 px");
        assert_eq!(pack(&[], 4096), Some((vec![], [1, 1])));
    }
}
