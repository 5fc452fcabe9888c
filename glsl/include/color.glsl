// The sRGB transfer function (IEC 61966-2-1), for 8-bit outputs written as UNORM.
vec3 srgb_encode(vec3 l) {
  l = clamp(l, 0.0, 1.0);
  return mix(12.92 * l, 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), l));
}
vec3 srgb_decode(vec3 e) {
  return mix(e / 12.92, pow((e + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), e));
}
// Heat map for error overlays: black, red, yellow, white as t goes 0 -> 1 (linear output).
vec3 heat(float t) {
  t = clamp(t, 0.0, 1.0);
  return srgb_decode(clamp(vec3(3.0 * t, 3.0 * t - 1.0, 3.0 * t - 2.0), 0.0, 1.0));
}
