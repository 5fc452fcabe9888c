// Order-independent transparency storage: a fixed number of fragment slots per pixel (a
// k-buffer). The translucent pass appends (depth, premultiplied RGBA as half floats); the
// composite pass sorts each pixel's fragments by depth and blends them front to back, which is
// exact whenever a pixel has at most `layers` translucent fragments (overflow is counted).
layout(std430, set = 0, binding = 0) buffer OitCounts { uint oit_counts[]; };
layout(std430, set = 0, binding = 1) buffer OitFragments { uint oit_fragments[]; };
layout(std430, set = 0, binding = 2) buffer OitOverflow { uint oit_overflow; };
// The opaque pass's depth (resolved to one sample): translucent fragments behind it are hidden.
layout(set = 0, binding = 3) uniform sampler2D opaque_depth;

const uint kOitWordsPerFragment = 3u;
