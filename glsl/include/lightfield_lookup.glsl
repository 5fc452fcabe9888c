// The light-field lookup of a ray, shared by the display mode's fragment shader and the probe
// compute shader that tests it. It mirrors bake/lightfield/quadrilinear.hpp
// (lookup_ray) step by step: pick the slab by the direction's largest component (the lower axis
// on a tie), cross its camera and image planes, and blend four bilinear taps on the layers of the
// four camera samples around (s, t). The bilinear taps use the sampler's linear filtering at
// ((x * (n - 1) + 0.5) / n): between texel centres only, so taps never read a neighbouring tile.
//
// The slab table (a small RGBA32F texture read with texelFetch, written by
// render/lightfield_mode.cpp):
//   texel 0: (Ns, Nt, Nu, Nv)
//   texel 1: (tiles along x, tiles along y, camera layers per array layer, 0)
//   per slab k in the order +x, -x, +y, -y, +z, -z, at 2 + 7 k:
//     +0: (present (0 or 1), index of its first camera layer, 0, 0)
//     +1: camera origin, +2: edge_s (w: 1 / |edge_s|^2), +3: edge_t (w: 1 / |edge_t|^2)
//     +4: image origin,  +5: edge_u (w: 1 / |edge_u|^2), +6: edge_v (w: 1 / |edge_v|^2)
// Camera layer L = first + t_j * Ns + s_i lives in array layer L / T, tile L % T, the tile at
// column (tile % tiles_x), row (tile / tiles_x), each tile Nu x Nv texels.

// One axis of the lookup: the node below x (clamped to [0, 1]) and the weight of the one above.
void lf_axis_tap(float x, int n, out int i0, out float w) {
  const float c = x >= 0.0 ? min(x, 1.0) : 0.0;  // NaN maps to 0, as on the CPU
  const float f = c * float(n - 1);
  i0 = min(int(floor(f)), n - 2);
  w = f - float(i0);
}

vec4 lf_bilinear(sampler2DArray values, ivec4 tiling, ivec4 grid, int layer, vec2 uv) {
  const int array_layer = layer / tiling.z;
  const int tile = layer - array_layer * tiling.z;
  const vec2 origin = vec2(float(tile % tiling.x), float(tile / tiling.x)) * vec2(grid.zw);
  const vec2 texel = origin + clamp(uv, 0.0, 1.0) * vec2(grid.zw - 1) + 0.5;
  return texture(values, vec3(texel / (vec2(grid.zw) * vec2(tiling.xy)), float(array_layer)));
}

// Premultiplied RGBA along the ray origin + t * direction; transparent when the ray's slab is
// missing or the ray passes outside its image window.
vec4 lf_lookup(sampler2DArray values, sampler2D table, vec3 origin, vec3 direction) {
  const ivec4 grid = ivec4(texelFetch(table, ivec2(0, 0), 0));
  const ivec4 tiling = ivec4(texelFetch(table, ivec2(1, 0), 0));
  const vec3 ad = abs(direction);
  int axis = 0;
  if (ad.y > ad[axis]) axis = 1;
  if (ad.z > ad[axis]) axis = 2;
  const int slab = 2 * axis + (direction[axis] < 0.0 ? 0 : 1);
  const int base = 2 + 7 * slab;
  const vec4 head = texelFetch(table, ivec2(base, 0), 0);
  if (head.x == 0.0) return vec4(0.0);
  const vec4 cam_o = texelFetch(table, ivec2(base + 1, 0), 0);
  const vec4 edge_s = texelFetch(table, ivec2(base + 2, 0), 0);
  const vec4 edge_t = texelFetch(table, ivec2(base + 3, 0), 0);
  const vec4 img_o = texelFetch(table, ivec2(base + 4, 0), 0);
  const vec4 edge_u = texelFetch(table, ivec2(base + 5, 0), 0);
  const vec4 edge_v = texelFetch(table, ivec2(base + 6, 0), 0);
  // Both planes are perpendicular to the slab's axis.
  const vec3 pc = origin + ((cam_o[axis] - origin[axis]) / direction[axis]) * direction;
  const vec3 pi = origin + ((img_o[axis] - origin[axis]) / direction[axis]) * direction;
  const float s = dot(pc - cam_o.xyz, edge_s.xyz) * edge_s.w;
  const float t = dot(pc - cam_o.xyz, edge_t.xyz) * edge_t.w;
  const vec2 uv = vec2(dot(pi - img_o.xyz, edge_u.xyz) * edge_u.w, dot(pi - img_o.xyz, edge_v.xyz) * edge_v.w);
  if (!(uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0)) return vec4(0.0);
  int s0, t0;
  float ws, wt;
  lf_axis_tap(s, grid.x, s0, ws);
  lf_axis_tap(t, grid.y, t0, wt);
  const int l00 = int(head.y) + t0 * grid.x + s0;
  const int l01 = l00 + grid.x;
  return mix(mix(lf_bilinear(values, tiling, grid, l00, uv), lf_bilinear(values, tiling, grid, l00 + 1, uv), ws),
             mix(lf_bilinear(values, tiling, grid, l01, uv), lf_bilinear(values, tiling, grid, l01 + 1, uv), ws), wt);
}
