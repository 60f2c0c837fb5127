//! A vertex buffer that is reused from frame to frame and only reallocated when the data
//! outgrows it (to the next power of two, so a slowly growing trail does not reallocate
//! every frame).

use eframe::wgpu;

pub struct GrowBuffer {
    label: &'static str,
    buffer: Option<wgpu::Buffer>,
}

impl GrowBuffer {
    #[must_use]
    pub const fn new(label: &'static str) -> GrowBuffer {
        GrowBuffer { label, buffer: None }
    }

    /// Uploads `bytes` (queued; it reaches the GPU before the frame's commands) and returns
    /// the buffer, or `None` when there is nothing to upload.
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
        }
        let buffer = self.buffer.as_ref()?;
        queue.write_buffer(buffer, 0, bytes);
        Some(buffer)
    }
}
