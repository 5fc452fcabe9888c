// The depth-corrected light-field lookup of a surface point seen from an eye, shared by the display
// mode's fragment shader and the probe compute shader that tests it. It mirrors
// bake/lightfield/quadrilinear.hpp (lookup_surface_point) step by step: the eye ray picks the slab
// (the direction's largest component, the lower axis on a tie) and the four camera samples around
// (s, t); each camera sample looks along its own ray towards the point, and of the four image
// samples around that ray only those whose depth lies within the tolerance of the closest sample's
// count, their weights renormalised over all sixteen. A layer whose four samples all count uses the
// sampler's bilinear filter at ((x * (n - 1) + 0.5) / n), between texel centres only, so taps never
// read a neighbouring tile; otherwise its four texels are fetched and weighted here.
//
// The slab table (a uniform block of vec4s, LF_TABLE_BINDING of the includer's set LF_SET, written by
// render/lightfield_mode.cpp):
//   texel 0: (Ns, Nt, Nu, Nv)
//   texel 1: (tiles along x, tiles along y, camera layers per array layer, 1 if the depths are
//            BC4 codes, else 0)
//   per slab k in the order +x, -x, +y, -y, +z, -z, at 2 + 7 k:
//     +0: (present (0 or 1), index of its first camera layer, depth tolerance, 0)
//     +1: camera origin (w: the box's minimum along the slab's axis, where depth 0 lies)
//     +2: edge_s (w: 1 / |edge_s|^2), +3: edge_t (w: 1 / |edge_t|^2)
//     +4: image origin (w: 1 / the box's extent along the slab's axis)
//     +5: edge_u (w: 1 / |edge_u|^2), +6: edge_v (w: 1 / |edge_v|^2)
// Camera layer L = first + t_j * Ns + s_i lives in array layer L / T, tile L % T, the tile at
// column (tile % tiles_x), row (tile / tiles_x), each tile Nu x Nv texels; the depths (R16F, or BC4
// beside block-compressed values) are laid out the same way in their own array texture.

layout(std140, set = LF_SET, binding = LF_TABLE_BINDING) uniform LightFieldTable { vec4 lf_table[2 + 7 * 6]; };

// Depths as stored to depths (bake/lightfield/block_compression.cpp, depth_from_unorm): a code
// below half a step is a miss (-1), else 1 + 254 d.
vec4 lf_decode_depth(vec4 stored, float coded) {
  if (coded == 0.0) return stored;
  const vec4 d = clamp((255.0 * stored - 1.0) / 254.0, 0.0, 1.0);
  return mix(vec4(-1.0), d, greaterThanEqual(stored, vec4(0.5 / 255.0)));
}

// One axis of the lookup: the node below x (clamped to [0, 1]) and the weight of the one above.
void lf_axis_tap(float x, int n, out int i0, out float w) {
  const float c = x >= 0.0 ? min(x, 1.0) : 0.0;  // NaN maps to 0, as on the CPU
  const float f = c * float(n - 1);
  i0 = min(int(floor(f)), n - 2);
  w = f - float(i0);
}

// Premultiplied RGBA at `point` (on the surface the slabs were cast against) seen from `eye`;
// transparent when the ray's slab is missing or the ray passes outside its image window.
vec4 lf_lookup_point(sampler2DArray values, sampler2DArray depths, vec3 eye, vec3 point) {
  const ivec4 grid = ivec4(lf_table[0]);
  const ivec4 tiling = ivec4(lf_table[1]);
  const vec3 direction = point - eye;
  const vec3 ad = abs(direction);
  int axis = 0;
  if (ad.y > ad[axis]) axis = 1;
  if (ad.z > ad[axis]) axis = 2;
  const int slab = 2 * axis + (direction[axis] < 0.0 ? 0 : 1);
  const int base = 2 + 7 * slab;
  const vec4 head = lf_table[base];
  if (head.x == 0.0) return vec4(0.0);
  const vec4 cam_o = lf_table[base + 1];
  const vec4 edge_s = lf_table[base + 2];
  const vec4 edge_t = lf_table[base + 3];
  const vec4 img_o = lf_table[base + 4];
  const vec4 edge_u = lf_table[base + 5];
  const vec4 edge_v = lf_table[base + 6];
  // Both planes are perpendicular to the slab's axis.
  const vec3 pc = eye + ((cam_o[axis] - eye[axis]) / direction[axis]) * direction;
  const vec3 pi = eye + ((img_o[axis] - eye[axis]) / direction[axis]) * direction;
  const float s = dot(pc - cam_o.xyz, edge_s.xyz) * edge_s.w;
  const float t = dot(pc - cam_o.xyz, edge_t.xyz) * edge_t.w;
  const vec2 uv = vec2(dot(pi - img_o.xyz, edge_u.xyz) * edge_u.w, dot(pi - img_o.xyz, edge_v.xyz) * edge_v.w);
  if (!(uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0)) return vec4(0.0);
  const float point_depth = (point[axis] - cam_o.w) * img_o.w;
  int s0, t0;
  float ws, wt;
  lf_axis_tap(s, grid.x, s0, ws);
  lf_axis_tap(t, grid.y, t0, wt);
  const vec2 size = vec2(grid.zw * tiling.xy);

  // Pass 1: each camera sample's ray towards the point, where it crosses the image plane, the four
  // depths around that (gathered at the corner the four texels share, in the order (k0, l0 + 1),
  // (k0 + 1, l0 + 1), (k0 + 1, l0), (k0, l0)) and their weights; and, of the samples with a weight,
  // the one whose depth comes closest to the point's.
  ivec3 corner[4];  // (k0, l0) in the array texture, and its array layer
  vec2 filtered[4];  // where the sampler's bilinear filter reads the same four texels
  vec4 depth[4], weight[4];
  float closest = 1e30;
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      const int i = 2 * dj + di;
      const int layer = int(head.y) + (t0 + dj) * grid.x + s0 + di;
      const int array_layer = layer / tiling.z;
      const int tile = layer - array_layer * tiling.z;
      const ivec2 origin = ivec2(tile % tiling.x, tile / tiling.x) * grid.zw;
      const vec3 c = cam_o.xyz + (float(s0 + di) / float(grid.x - 1)) * edge_s.xyz +
                     (float(t0 + dj) / float(grid.y - 1)) * edge_t.xyz;
      const vec3 q = c + ((img_o[axis] - c[axis]) / (point[axis] - c[axis])) * (point - c);
      const vec2 q_uv = vec2(dot(q - img_o.xyz, edge_u.xyz) * edge_u.w, dot(q - img_o.xyz, edge_v.xyz) * edge_v.w);
      int k0, l0;
      float wu, wv;
      lf_axis_tap(q_uv.x, grid.z, k0, wu);
      lf_axis_tap(q_uv.y, grid.w, l0, wv);
      corner[i] = ivec3(origin + ivec2(k0, l0), array_layer);
      filtered[i] = vec2(origin) + clamp(q_uv, 0.0, 1.0) * vec2(grid.zw - 1) + 0.5;
      depth[i] = lf_decode_depth(textureGather(depths, vec3((vec2(corner[i].xy) + 1.0) / size, float(array_layer))),
                                 lf_table[1].w);
      const float w_st = (di == 1 ? ws : 1.0 - ws) * (dj == 1 ? wt : 1.0 - wt);
      weight[i] = w_st * vec4((1.0 - wu) * wv, wu * wv, wu * (1.0 - wv), (1.0 - wu) * (1.0 - wv));
      const vec4 off = mix(vec4(1e30), abs(depth[i] - point_depth), greaterThan(weight[i], vec4(0.0)));
      closest = min(closest, min(min(off.x, off.y), min(off.z, off.w)));
    }

  // Pass 2: the samples within the tolerance of the closest one count. A layer whose four all count
  // is one filtered read; otherwise its texels are fetched and weighted here.
  const float limit = closest + head.z;
  vec4 seen = vec4(0.0);
  float seen_weight = 0.0;
  for (int i = 0; i < 4; ++i) {
    const bvec4 sees = lessThanEqual(abs(depth[i] - point_depth), vec4(limit));
    if (all(sees)) {
      const float w = weight[i].x + weight[i].y + weight[i].z + weight[i].w;
      seen += w * texture(values, vec3(filtered[i] / size, float(corner[i].z)));
      seen_weight += w;
    } else {
      const vec4 counted = weight[i] * vec4(sees);
      seen += counted.x * texelFetch(values, corner[i] + ivec3(0, 1, 0), 0) +
              counted.y * texelFetch(values, corner[i] + ivec3(1, 1, 0), 0) +
              counted.z * texelFetch(values, corner[i] + ivec3(1, 0, 0), 0) + counted.w * texelFetch(values, corner[i], 0);
      seen_weight += counted.x + counted.y + counted.z + counted.w;
    }
  }
  return seen_weight > 0.0 ? seen / seen_weight : vec4(0.0);
}
