#pragma once
// out/<scene>/manifest.json: what the viewer loads (bake/io/README.md).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/json_io.hpp"
#include "io/scene.hpp"

namespace io {

struct ManifestTexture {
  std::string value;  // paths relative to the manifest
  std::string error;
  std::string stats;
};

// `bake lightfield`'s outputs (empty container: the object has no light field).
struct ManifestLightField {
  std::string container;      // the slabs (bake/lightfield/container.hpp)
  std::string stats;          // statistics JSON
  std::string contact_sheet;  // PNG of one slab's layers, for people
};

// The SVBRDF maps of an object (bake svbrdf; bake/svbrdf/maps.hpp), paths relative to the manifest.
struct ManifestSvbrdf {
  std::string diffuse, specular, lobe, normal, ambient, error, stats;
};

struct ManifestObject {
  std::string name;
  std::string material;
  std::string shader;
  std::string gltf;
  std::string display = "texture";
  ManifestTexture texture;        // empty value: no "texture" entry (an object baked only as an SVBRDF has none)
  ManifestLightField lightfield;  // empty container: no light field
  std::optional<ManifestSvbrdf> svbrdf;
};

struct Manifest {
  std::string scene;
  Camera camera;
  bool has_camera = true;  // false: the file gave none (the viewer then frames the scene itself)
  std::vector<Light> lights;
  std::vector<ManifestObject> objects;
};

// The manifest's entry of the named object, appended (with only its name set) if there is none:
// how each product's command inserts or updates its object.
ManifestObject& object_entry(Manifest& manifest, const std::string& name);

OrderedJson manifest_json(const Manifest& manifest);
void write_manifest(const std::filesystem::path& path, const Manifest& manifest);
// Reads and validates: the one reader of the format, for the bake (extending a manifest) and the
// viewer. Required: format "shadebake-bake", version 1, objects (each with name and gltf; a
// display mode other than "gltf" needs its product's entry). Optional, with the defaults of the
// structs above: scene (the folder's name), camera and its up and fov_y_deg, lights and their
// color and intensity, an object's material, shader and display ("texture"). Wrong types, unknown
// light types or display modes and an out-of-range fov are InputErrors naming the file and key;
// unknown keys are ignored.
Manifest read_manifest(const std::filesystem::path& path);

OrderedJson light_json(const Light& light);
OrderedJson camera_json(const Camera& camera);

}  // namespace io
