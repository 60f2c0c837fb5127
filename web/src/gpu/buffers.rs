//! A vertex buffer that is reused from frame to frame and only reallocated when the data
//! outgrows it (to the next power of two, so a slowly growing trail does not reallocate
//! every frame), and that uploads only the runs of bytes that changed since the last frame: in a drag
//! the grid, the cube and the spheres' shells keep their bytes, and the GL queue would
//! otherwise send the whole view again (`bufferSubData` of every byte).

use eframe::wgpu;

pub struct GrowBuffer {
    label: &'static str,
    buffer: Option<wgpu::Buffer>,
    /// What the buffer holds (its first `last.len()` bytes), to find what changed.
    last: Vec<u8>,
}

impl GrowBuffer {
    #[must_use]
    pub const fn new(label: &'static str) -> GrowBuffer {
        GrowBuffer { label, buffer: None, last: Vec::new() }
    }

    /// Uploads what changed of `bytes` (queued; it reaches the GPU before the frame's
    /// commands) and returns the buffer, or `None` when there is nothing to draw.
    pub fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) -> Option<&wgpu::Buffer> {
        if bytes.is_empty() {
            return None;
        }
        // write_buffer wants a multiple of 4 bytes; every vertex type here is.
        let len = bytes.len() as u64;
        if self.buffer.as_ref().is_none_or(|b| b.size() < len) {
            let size = len.next_power_of_two().max(256);
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(self.label),
                size,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
            self.last.clear();
        }
        let buffer = self.buffer.as_ref()?;
        for range in changed(&self.last, bytes) {
            queue.write_buffer(buffer, range.start as u64, &bytes[range]);
        }
        self.last.clear();
        self.last.extend_from_slice(bytes);
        Some(buffer)
    }
}

/// Unchanged bytes between two changed runs below which the runs are sent as one: a
/// `write_buffer` costs about four calls of the WebGL2 context, 4 KiB of upload more than that.
const MERGE_GAP: usize = 4096;

/// The bytes of `new` that differ from `old` (which the buffer holds), as runs whose ends are
/// multiples of 4 (write_buffer's alignment; `new.len()` is one), in order: the changed words,
/// runs less than [`MERGE_GAP`] apart sent as one, and the tail where `new` is longer. In a
/// drag of the free camera the world view's grid and cube and the hypersphere's shells lie
/// between what moved: one run from the first change to the last would send them too. Empty
/// when nothing changed.
fn changed(old: &[u8], new: &[u8]) -> Vec<std::ops::Range<usize>> {
    let shared = old.len().min(new.len()) / 4 * 4;
    let mut runs: Vec<std::ops::Range<usize>> = Vec::new();
    let mut push = |run: std::ops::Range<usize>| match runs.last_mut() {
        Some(last) if run.start - last.end < MERGE_GAP => last.end = run.end,
        _ => runs.push(run),
    };
    let mut at = 0;
    while at < shared {
        // The next word that differs, then the end of its run of differing words.
        let Some(first) = (at..shared).step_by(4).find(|&w| old[w..w + 4] != new[w..w + 4]) else { break };
        let end = (first..shared).step_by(4).find(|&w| old[w..w + 4] == new[w..w + 4]).unwrap_or(shared);
        push(first..end);
        at = end;
    }
    if new.len() > shared {
        push(shared..new.len());
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::{MERGE_GAP, changed};

    /// One run, as `changed` returns it.
    fn one(start: usize, end: usize) -> Vec<std::ops::Range<usize>> {
        std::iter::once(start..end).collect()
    }

    #[test]
    fn only_the_changed_words_are_sent() {
        let old: Vec<u8> = (0..64).collect();
        assert!(changed(&old, &old).is_empty(), "nothing changed");
        let mut new = old.clone();
        new[21] = 0;
        new[30] = 0;
        assert_eq!(changed(&old, &new), one(20, 32), "from the word of the first change to the end of the last's");
        // Longer: the new tail too; shorter: only what changed before the end.
        let mut longer = old.clone();
        longer.extend_from_slice(&[1, 2, 3, 4]);
        assert_eq!(changed(&old, &longer), one(64, 68));
        assert!(changed(&old, &old[..32]).is_empty(), "a shorter buffer is the old one's start");
        let mut shorter = old[..32].to_vec();
        shorter[0] = 9;
        assert_eq!(changed(&old, &shorter), one(0, 4));
        // Nothing held yet: all of it.
        assert_eq!(changed(&[], &old), one(0, 64));
    }

    #[test]
    fn changes_far_apart_are_sent_apart_and_near_ones_together() {
        let old = vec![0u8; 4 * MERGE_GAP];
        let mut new = old.clone();
        new[8] = 1;
        // MERGE_GAP unchanged bytes after the first run: apart; 96 after the second: together.
        new[12 + MERGE_GAP] = 1;
        new[12 + MERGE_GAP + 100] = 1;
        assert_eq!(changed(&old, &new), [8..12, 12 + MERGE_GAP..12 + MERGE_GAP + 104]);
        new.extend_from_slice(&[7; 8]);
        new[4 * MERGE_GAP - 4] = 1;
        assert_eq!(changed(&old, &new).last(), Some(&(4 * MERGE_GAP - 4..4 * MERGE_GAP + 8)), "a change next to the tail goes with it");
    }

    #[test]
    fn after_the_runs_are_written_the_buffer_holds_the_new_bytes() {
        // Each case as the GPU buffer would see it: the old bytes, the runs overwritten.
        let far = |at: usize| {
            let mut v = vec![3u8; 3 * MERGE_GAP];
            v[at] = 4;
            v
        };
        let cases: [(Vec<u8>, Vec<u8>); 5] = [
            (vec![1, 2, 3, 4, 5, 6, 7, 8], vec![1, 2, 3, 4, 9, 6, 7, 8]),
            (vec![], vec![1, 2, 3, 4]),
            (vec![0; 8], vec![0; 12]),
            (vec![5; 12], vec![5, 5, 5, 5, 6, 6, 6, 6]),
            (far(0), {
                let mut v = far(2 * MERGE_GAP + 5);
                v[1] = 9;
                v
            }),
        ];
        for (old, new) in cases {
            let mut gpu = old.clone();
            gpu.resize(gpu.len().max(new.len()), 0);
            for r in changed(&old, &new) {
                assert!(r.start % 4 == 0 && r.end % 4 == 0, "{r:?} aligned");
                gpu[r.clone()].copy_from_slice(&new[r]);
            }
            assert_eq!(&gpu[..new.len()], &new[..]);
        }
    }
}
