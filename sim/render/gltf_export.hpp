#pragma once
// A RenderScene as a glTF 2.0 binary file (.glb, through tinygltf), for any glTF viewer (three.js, Blender,
// online viewers).
//
// Layout: one root node "graspsim" turning graspsim's z-up world into glTF's y-up (a -90 degree rotation about x),
// with one child node per RenderItem, named as the item ("robot/<link>", "object", "cone/planned/0", ...) and
// placed by its X_WM (translation and rotation). Items sharing a mesh and a colour share one glTF mesh. A mesh
// is float positions, float normals (sim/render/shading_mesh.hpp) and 32-bit indices; its material is the item's colour
// (metallic 0, roughness 0.6, double-sided; alpha < 1 blends). Units: metres, as glTF's.
#include <string>

#include "sim/render/render_scene.hpp"

namespace graspsim {

struct GltfCounts {
  int nodes = 0;   // the root and one per item drawn (items without triangles are left out)
  int meshes = 0;  // distinct (mesh, colour) pairs
};

// Writes the scene atomically (temporary file renamed into place). Throws InputError(path, ...) when it cannot be
// written. Returns what it wrote.
GltfCounts write_glb(const std::string& path, const RenderScene& scene);

}  // namespace graspsim
