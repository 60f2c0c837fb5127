// Copies a view's resolved picture (its region of the shared target) into egui's render pass,
// pixel for pixel.
//
// egui has already set the viewport to the callback's rectangle in device px, and the
// picture was rendered at exactly that size, so texel (i, j) of the region lands on viewport
// pixel (i, j): textureLoad, no filtering. One triangle covers the viewport: uv runs 0..2 over it, so the
// visible part is uv in [0, 1] with (0, 0) at the top-left.
//
// The picture holds premultiplied, sRGB-ENCODED colour (see scene.wgsl). Into a non-sRGB
// target (what egui prefers, Rgba8Unorm / Bgra8Unorm) it is copied as is. Into an sRGB
// target the hardware encodes whatever we output, so we output linear values: un-premultiply,
// decode, premultiply again (egui's own shader does the same for such targets).

@group(0) @binding(0) var picture: texture_2d<f32>;

// The view's region of `picture`, texels (`Region` in atlas.rs).
struct Region {
    origin: vec2<u32>,
    size: vec2<u32>,
};
@group(0) @binding(1) var<uniform> region: Region;

struct BlitOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_blit(@builtin(vertex_index) vertex: u32) -> BlitOut {
    let uv = vec2<f32>(f32((vertex << 1u) & 2u), f32(vertex & 2u));
    var out: BlitOut;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

fn fetch(uv: vec2<f32>) -> vec4<f32> {
    let size = vec2<i32>(region.size);
    let texel = clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - vec2<i32>(1));
    return textureLoad(picture, texel + vec2<i32>(region.origin), 0);
}

// 0-1 linear from 0-1 sRGB gamma.
fn linear_from_gamma(srgb: vec3<f32>) -> vec3<f32> {
    let cutoff = srgb < vec3<f32>(0.04045);
    let lower = srgb / vec3<f32>(12.92);
    let higher = pow((srgb + vec3<f32>(0.055)) / vec3<f32>(1.055), vec3<f32>(2.4));
    return select(higher, lower, cutoff);
}

@fragment
fn fs_blit_gamma(in: BlitOut) -> @location(0) vec4<f32> {
    return fetch(in.uv);
}

@fragment
fn fs_blit_linear(in: BlitOut) -> @location(0) vec4<f32> {
    let c = fetch(in.uv);
    if c.a <= 0.0 {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(linear_from_gamma(c.rgb / c.a) * c.a, c.a);
}
