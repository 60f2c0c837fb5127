// The 3D scenes of a frame's views, each drawn into its region of the offscreen target that
// they share (MSAA colour + depth; the viewport is the whole target).
//
// One vertex format for every primitive (`Prim` in mesh.rs): a triangle, a segment or a point
// marker is one instance of six vertices, and `vs_prim` / `fs_prim` branch on its kind. Each
// primitive names its view (bits 16-23 of info.z), whose uniform is an entry of `views`, so
// ALL the views of a frame are two draws (opaque, translucent): on WebGL2 each draw costs
// some 25 calls of the context, as wgpu's GL queue sets the program, the depth and stencil
// state and each vertex attribute again. A view's primitives are worked out in its own clip
// space and pixels, as if its viewport were its region, then moved to the region
// (`to_target`); the fragment shader discards what falls outside it, as a scissor did.
//
// Colours arrive as sRGB bytes with straight alpha and are written premultiplied into an
// Rgba8Unorm (NOT sRGB) target, blended with (One, OneMinusSrcAlpha): blending happens on
// the encoded sRGB values, as tiny-skia and the browser's 2D canvas do, so a translucent
// colour looks the same in the snapshots and in the browser.
//
// Depth is wgpu's [0, 1] (the uniform matrix already contains GL_TO_ZERO_ONE). Lines and
// points are expanded into quads here, in pixels of the target, and emitted with w = 1:
// their NDC z is affine in screen position along a projected straight line, so linear
// interpolation in screen space gives the exact depth of the 3D segment under each pixel.

struct Frame {
    // clip_from_world: pixel-rect adjust * GL_TO_ZERO_ONE * projection * view.
    clip_from_world: mat4x4<f32>,
    // The view's size in device px (its region's).
    viewport: vec2<f32>,
    // Device px per CSS px (widths and radii in the lists are CSS px).
    scale: f32,
    _pad: f32,
    // The eye (camera position) in the same clip space, for the depth bias.
    eye_clip: vec4<f32>,
    // The view's clip space to the target's: x' = x * sx + w * tx, y' = y * sy + w * ty
    // (sx, sy, tx, ty; FrameUniform::placed in frame.rs).
    to_target: vec4<f32>,
    // The view's region of the target in framebuffer px (x, y, width, height; top-left origin).
    region: vec4<f32>,
};

// MAX_VIEWS in mesh.rs.
@group(0) @binding(0) var<uniform> views: array<Frame, 8>;
// The view of the primitive at hand (every function below reads it).
var<private> frame: Frame;
const VIEW_SHIFT: u32 = 16u;

// Below this w a clip-space point is treated as at (or behind) the eye.
const W_EPSILON: f32 = 1e-6;
// Depth bias towards the viewer, as a fraction of the distance to the eye: the point P is
// replaced by P + k (eye - P) for its depth only. Clip coordinates are linear in the world
// point, so that is mix(c, eye_clip, k) in clip space, exact for any projection and any near
// and far planes (a constant in NDC z would vanish near the far plane of a tight frustum).
// It moves along the ray through the eye, so the pixel does not change. Lines drawn on a face
// (the cube's edges, which the core pushes 0.4% out of the faces: seen from inside the cube
// they are behind them) win against it, and points win against lines. 1% of the distance is
// invisible where a line really goes behind a face (it hides 1% later).
const LINE_BIAS: f32 = 0.01;
const POINT_BIAS: f32 = 0.015;
// The anti-aliasing margin around lines and markers, device px.
const AA_MARGIN: f32 = 1.0;

// The NDC depth of clip-space point c moved the fraction k towards the eye.
fn biased_depth(c: vec4<f32>, k: f32) -> f32 {
    let m = mix(c, frame.eye_clip, k);
    if m.w <= W_EPSILON {
        return max(c.z / c.w, 0.0);
    }
    return max(m.z / m.w, 0.0);
}

// A vertex that produces nothing (all vertices of the quad collapse onto it).
fn nowhere() -> vec4<f32> {
    return vec4<f32>(0.0, 0.0, -2.0, 1.0);
}

// The view's pixels (x right, y UP, origin bottom-left) to its clip space with w = 1.
fn px_to_clip(px: vec2<f32>, z: f32) -> vec4<f32> {
    return vec4<f32>(px / frame.viewport * 2.0 - 1.0, z, 1.0);
}

fn clip_to_px(c: vec4<f32>) -> vec2<f32> {
    return (c.xy / c.w * 0.5 + 0.5) * frame.viewport;
}

fn premultiply(c: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(c.rgb * c.a, c.a);
}

// One instance as the vertex shader gets it (see `Prim` in mesh.rs for what each lane holds).
struct Prim {
    p0: vec4<f32>,
    p1: vec4<f32>,
    info: vec4<u32>,
};

// The kinds (`Kind` in mesh.rs) and a segment's caps.
const KIND_TRIANGLE: u32 = 0u;
const KIND_SEGMENT: u32 = 1u;
const KIND_POINT: u32 = 2u;
const KIND_BACKGROUND: u32 = 3u;
const CAP_A: u32 = 256u;
const CAP_B: u32 = 512u;

// sRGB bytes packed little-endian, r lowest, to 0-1 values (straight alpha).
fn unpack_color(c: u32) -> vec4<f32> {
    return vec4<f32>(f32(c & 255u), f32((c >> 8u) & 255u), f32((c >> 16u) & 255u), f32(c >> 24u)) / 255.0;
}

// What every kind hands the fragment shader; each uses the fields it needs.
struct PrimOut {
    @builtin(position) position: vec4<f32>,
    // A triangle's and a marker's fill (premultiplied), a line's colour (straight).
    @location(0) color: vec4<f32>,
    // A marker's edge colour (premultiplied).
    @location(1) edge: vec4<f32>,
    // Lines: (u, v) px along from a, px across. Markers: px from the centre.
    @location(2) local: vec2<f32>,
    // Lines: (length L, half width w/2) px. Markers: (radius r, edge band width) px.
    @location(3) shape: vec2<f32>,
    @location(4) @interpolate(flat) kind: u32,
    // The view's region (Frame.region).
    @location(5) @interpolate(flat) region: vec4<f32>,
};

fn empty_out(kind: u32) -> PrimOut {
    var out: PrimOut;
    out.position = nowhere();
    out.color = vec4<f32>(0.0);
    out.edge = vec4<f32>(0.0);
    out.local = vec2<f32>(0.0);
    out.shape = vec2<f32>(0.0);
    out.kind = kind;
    out.region = vec4<f32>(0.0);
    return out;
}

@vertex
fn vs_prim(
    @builtin(vertex_index) vertex: u32,
    @location(0) p0: vec4<f32>,
    @location(1) p1: vec4<f32>,
    @location(2) info: vec4<u32>,
) -> PrimOut {
    frame = views[min((info.z >> VIEW_SHIFT) & 255u, 7u)];
    let kind = info.z & 255u;
    var out: PrimOut;
    if kind == KIND_TRIANGLE {
        out = triangle_vertex(vertex, p0, p1, info);
    } else if kind == KIND_SEGMENT {
        out = line_vertex(vertex, p0, p1, info);
    } else if kind == KIND_BACKGROUND {
        out = background_vertex(vertex, info);
    } else {
        out = point_vertex(vertex, p0, p1, info);
    }
    let c = out.position;
    let m = frame.to_target;
    out.position = vec4<f32>(c.x * m.x + c.w * m.z, c.y * m.y + c.w * m.w, c.z, c.w);
    out.region = frame.region;
    return out;
}

@fragment
fn fs_prim(in: PrimOut) -> @location(0) vec4<f32> {
    // The view's scissor: nothing of it outside its region (pixel centres, so whole pixels).
    let p = in.position.xy;
    if any(p < in.region.xy) || any(p >= in.region.xy + in.region.zw) {
        discard;
    }
    if in.kind == KIND_TRIANGLE {
        return in.color;
    }
    if in.kind == KIND_SEGMENT {
        return line_color(in);
    }
    return point_color(in);
}

// ---------------------------------------------------------------------------------------
// Triangles: world positions through the matrix; the rasterizer clips them against the near
// plane itself (z >= 0 in clip space). Vertices 3-5 of the instance collapse onto one point
// (a triangle of no area, which draws nothing).

fn triangle_vertex(vertex: u32, p0: vec4<f32>, p1: vec4<f32>, info: vec4<u32>) -> PrimOut {
    var out = empty_out(KIND_TRIANGLE);
    var corners = array<vec3<f32>, 3>(p0.xyz, p1.xyz, vec3<f32>(p0.w, p1.w, bitcast<f32>(info.w)));
    if vertex >= 3u {
        return out;
    }
    out.position = frame.clip_from_world * vec4<f32>(corners[vertex], 1.0);
    out.color = premultiply(unpack_color(info.x));
    return out;
}

// The background: the view's whole viewport at the far plane (depth 1, which the cleared
// depth passes with LessEqual), its colour as a triangle's (so `fs_prim` treats it as one).
fn background_vertex(vertex: u32, info: vec4<u32>) -> PrimOut {
    var out = empty_out(KIND_TRIANGLE);
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    out.position = vec4<f32>(corners[vertex % 6u], 1.0, 1.0);
    out.color = premultiply(unpack_color(info.x));
    return out;
}

// ---------------------------------------------------------------------------------------
// Thick lines. Each instance is one segment a-b; six vertices (two triangles) make its quad.
//
// 1. Near clipping, in clip space, BEFORE the perspective divide (a point behind the eye has
//    w < 0 and would flip to the other side of the screen). The visible side of the near
//    plane is z >= 0; z is linear along the clip-space segment, so the cut point is exact:
//    P = inside + (outside - inside) * t with t = z_in / (z_in - z_out), and P.z = 0 there.
//    Both behind: nothing. (For a perspective projection z >= 0 implies w >= near > 0, so the
//    divide is safe; w is still checked against W_EPSILON for odd matrices.)
// 2. Both endpoints to target pixels: pa, pb. t = (pb - pa) / |pb - pa| along the line (any
//    direction for a zero-length segment, which becomes a round dot), n = (-t.y, t.x) across.
// 3. The quad reaches e = w/2 + AA_MARGIN (w = width * scale) beyond each end along t and to
//    each side along n: corner = end ± e t ± e n. Its local coordinates (u along from pa, v
//    across) are interpolated; the fragment shader takes the distance to the segment,
//    d = |(max(-u, u - L, 0), v)|, so the caps are half discs, and covers
//    clamp(w/2 + 1/2 - d, 0, 1): a 1 px smooth edge. MSAA takes care of the triangles.
//    Where the segment continues a polyline (same colour and width, its end is the next
//    one's start) there is no cap and no extension at that end: overlapping round caps of a
//    translucent polyline would be blended twice and show as beads at every joint. The
//    bend between two pieces of a drawn curve is a few degrees, so butt joints leave no
//    visible crack.
// 4. Depth is the line's own NDC z (biased towards the viewer at both ends), extrapolated
//    linearly to the cap corners (z_a + (z_b - z_a) * u / L) so that every pixel on the line
//    gets exactly the segment's depth.

fn line_vertex(vertex: u32, p0: vec4<f32>, p1: vec4<f32>, info: vec4<u32>) -> PrimOut {
    var out = empty_out(KIND_SEGMENT);
    let a = p0.xyz;
    let b = p1.xyz;
    let width = p0.w;
    let color = unpack_color(info.x);

    var ca = frame.clip_from_world * vec4<f32>(a, 1.0);
    var cb = frame.clip_from_world * vec4<f32>(b, 1.0);
    if ca.z < 0.0 && cb.z < 0.0 {
        return out;
    }
    if ca.z < 0.0 {
        ca = cb + (ca - cb) * (cb.z / (cb.z - ca.z));
        ca.z = 0.0;
    } else if cb.z < 0.0 {
        cb = ca + (cb - ca) * (ca.z / (ca.z - cb.z));
        cb.z = 0.0;
    }
    if ca.w <= W_EPSILON || cb.w <= W_EPSILON {
        return out;
    }

    let pa = clip_to_px(ca);
    let pb = clip_to_px(cb);
    let za = biased_depth(ca, LINE_BIAS);
    let zb = biased_depth(cb, LINE_BIAS);
    let d = pb - pa;
    let len = length(d);
    var t = vec2<f32>(1.0, 0.0);
    if len > 1e-4 {
        t = d / len;
    }
    let n = vec2<f32>(-t.y, t.x);

    // A line thinner than 1 px is drawn 1 px wide and proportionally fainter.
    let w = width * frame.scale;
    let half_w = 0.5 * max(w, 1.0);
    let e = half_w + AA_MARGIN;

    // Corners: (0,-1) (1,-1) (1,1) and (0,-1) (1,1) (0,1) in (end, side).
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(0.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    let corner = corners[vertex % 6u];
    let along = corner.x * 2.0 - 1.0; // -1 at a, +1 at b
    let end = mix(pa, pb, corner.x);
    // No cap where the segment continues a polyline (see mesh.rs): the quad stops at the end.
    let cap = select(info.z & CAP_A, info.z & CAP_B, corner.x > 0.5);
    let reach = along * e * select(0.0, 1.0, cap != 0u);
    let px = end + t * reach + n * (corner.y * e);
    let u = corner.x * len + reach;

    var z = mix(za, zb, corner.x);
    if len > 1e-4 {
        z = za + (zb - za) * clamp(u / len, -1.0, 2.0);
    }

    out.position = px_to_clip(px, max(z, 0.0));
    out.local = vec2<f32>(u, corner.y * e);
    out.shape = vec2<f32>(len, half_w);
    out.color = vec4<f32>(color.rgb, color.a * min(w, 1.0));
    return out;
}

fn line_color(in: PrimOut) -> vec4<f32> {
    let du = max(max(-in.local.x, in.local.x - in.shape.x), 0.0);
    let d = length(vec2<f32>(du, in.local.y));
    let coverage = clamp(in.shape.y + 0.5 - d, 0.0, 1.0);
    let a = in.color.a * coverage;
    // Nothing, and no depth written, outside the line and its fringe.
    if a < 1.0 / 512.0 {
        discard;
    }
    return vec4<f32>(in.color.rgb * a, a);
}

// ---------------------------------------------------------------------------------------
// Point markers: a square of half side r + AA_MARGIN px around the projected centre, at the
// centre's depth (biased), skipped when the centre is behind the near plane. The fragment
// shader draws a disc of radius r (1 px smooth edge) whose outer band of width
// min(edge_width * scale, r) has the edge colour: a disc with a dark outline, or a ring.

fn point_vertex(vertex: u32, p0: vec4<f32>, p1: vec4<f32>, info: vec4<u32>) -> PrimOut {
    var out = empty_out(KIND_POINT);
    let p = p0.xyz;
    let radius = p0.w;
    let edge_width = p1.w;

    let c = frame.clip_from_world * vec4<f32>(p, 1.0);
    if c.z < 0.0 || c.w <= W_EPSILON {
        return out;
    }
    let r = radius * frame.scale;
    let e = r + AA_MARGIN;
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let corner = corners[vertex % 6u];
    let local = corner * e;
    out.position = px_to_clip(clip_to_px(c) + local, biased_depth(c, POINT_BIAS));
    out.local = local;
    out.shape = vec2<f32>(r, min(edge_width * frame.scale, r));
    out.color = premultiply(unpack_color(info.x));
    out.edge = premultiply(unpack_color(info.y));
    return out;
}

fn point_color(in: PrimOut) -> vec4<f32> {
    let d = length(in.local);
    let r = in.shape.x;
    let coverage = clamp(r + 0.5 - d, 0.0, 1.0);
    let in_edge = clamp(d - (r - in.shape.y) + 0.5, 0.0, 1.0);
    let c = mix(in.color, in.edge, in_edge) * coverage;
    if c.a < 1.0 / 512.0 {
        discard;
    }
    return c;
}
