// The sRGB transfer function (IEC 61966-2-1), for 8-bit outputs written as UNORM.
vec3 srgb_encode(vec3 l) {
  l = clamp(l, 0.0, 1.0);
  return mix(12.92 * l, 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), l));
}
vec3 srgb_decode(vec3 e) {
  return mix(e / 12.92, pow((e + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), e));
}
// The error heat map of the bake's error.png (bake/io/colour.hpp): a logarithmic scale from
// 2^low_log2 (darkest) to 2^high_log2 and above or NaN (brightest), through five sRGB stops
// (black, purple, red, orange, pale yellow). Returns linear colour.
vec3 heat(float width, float low_log2, float high_log2) {
  float t = 0.0;
  if (isnan(width) || width >= exp2(high_log2))
    t = 1.0;
  else if (width > 0.0)
    t = clamp((log2(width) - low_log2) / (high_log2 - low_log2), 0.0, 1.0);
  const float f = t * 4.0;
  vec3 c;
  if (f < 1.0)
    c = mix(vec3(0, 0, 4), vec3(87, 16, 110), f);
  else if (f < 2.0)
    c = mix(vec3(87, 16, 110), vec3(188, 55, 84), f - 1.0);
  else if (f < 3.0)
    c = mix(vec3(188, 55, 84), vec3(249, 142, 9), f - 2.0);
  else
    c = mix(vec3(249, 142, 9), vec3(252, 255, 164), f - 3.0);
  return srgb_decode(c / 255.0);
}
