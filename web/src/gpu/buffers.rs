//! A vertex buffer that is reused from frame to frame and only reallocated when the data
//! outgrows it (to the next power of two, so a slowly growing trail does not reallocate
//! every frame), and that uploads only the bytes that changed since the last frame: in a drag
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
        if let Some(range) = changed(&self.last, bytes) {
            queue.write_buffer(buffer, range.start as u64, &bytes[range]);
        }
        self.last.clear();
        self.last.extend_from_slice(bytes);
        Some(buffer)
    }
}

/// The bytes of `new` that differ from `old` (which the buffer holds), as one range whose
/// ends are multiples of 4 (write_buffer's alignment; `new.len()` is one): from the first
/// difference to the last, or to the end of `new` where it is longer. `None` when nothing
/// changed.
fn changed(old: &[u8], new: &[u8]) -> Option<std::ops::Range<usize>> {
    let shared = old.len().min(new.len());
    let first = old.iter().zip(new).position(|(a, b)| a != b).unwrap_or(shared);
    if first == new.len() {
        return None;
    }
    let end = if new.len() > shared {
        new.len()
    } else {
        // The last difference, counted from the end of the shared part.
        shared - old[..shared].iter().rev().zip(new[..shared].iter().rev()).position(|(a, b)| a != b).unwrap_or(0)
    };
    let start = first / 4 * 4;
    let end = end.div_ceil(4) * 4;
    Some(start..end.min(new.len()))
}

#[cfg(test)]
mod tests {
    use super::changed;

    #[test]
    fn only_the_changed_words_are_sent() {
        let old: Vec<u8> = (0..64).collect();
        assert_eq!(changed(&old, &old), None, "nothing changed");
        let mut new = old.clone();
        new[21] = 0;
        new[30] = 0;
        assert_eq!(changed(&old, &new), Some(20..32), "from the word of the first change to the end of the last's");
        // Longer: the new tail too; shorter: only what changed before the end.
        let mut longer = old.clone();
        longer.extend_from_slice(&[1, 2, 3, 4]);
        assert_eq!(changed(&old, &longer), Some(64..68));
        assert_eq!(changed(&old, &old[..32]), None, "a shorter buffer is the old one's start");
        let mut shorter = old[..32].to_vec();
        shorter[0] = 9;
        assert_eq!(changed(&old, &shorter), Some(0..4));
        // Nothing held yet: all of it.
        assert_eq!(changed(&[], &old), Some(0..64));
    }

    #[test]
    fn after_the_range_is_written_the_buffer_holds_the_new_bytes() {
        // Each case as the GPU buffer would see it: the old bytes, the range overwritten.
        let cases: [(&[u8], &[u8]); 4] = [
            (&[1, 2, 3, 4, 5, 6, 7, 8], &[1, 2, 3, 4, 9, 6, 7, 8]),
            (&[], &[1, 2, 3, 4]),
            (&[0; 8], &[0; 12]),
            (&[5; 12], &[5, 5, 5, 5, 6, 6, 6, 6]),
        ];
        for (old, new) in cases {
            let mut gpu = old.to_vec();
            gpu.resize(gpu.len().max(new.len()), 0);
            if let Some(r) = changed(old, new) {
                assert!(r.start % 4 == 0 && r.end % 4 == 0, "{r:?} aligned");
                gpu[r.clone()].copy_from_slice(&new[r]);
            }
            assert_eq!(&gpu[..new.len()], new);
        }
    }
}
