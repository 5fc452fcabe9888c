// Push constants shared by every mesh pipeline: the fields of mesh_push_fields.inc, which the
// C++ (render/mesh_push.hpp) is made from too.
#define MESH_PUSH_FIELD(type, name) type name;
layout(push_constant) uniform MeshPush {
#include "mesh_push_fields.inc"
} pc;
#undef MESH_PUSH_FIELD
