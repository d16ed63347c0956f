#pragma once
// URDF loading through urdfdom into the plain RobotModel (robots/robot_model.hpp).
//
// Supported joints: revolute, continuous, prismatic, fixed. A floating or planar joint, a link with two parents,
// a joint cycle, two roots, a mimic joint naming an unknown or fixed joint, or a mimic cycle is bad input.
// Geometry: box, sphere, cylinder and mesh (with the URDF scale). Mesh URIs:
//   package://PKG/rel/path  searched in the package search path (see package_search_path): a root R either
//                           contains a folder R/PKG, or is the package itself when R's folder name is PKG;
//   file:///abs/path        an absolute path;
//   anything else           a path, relative to the URDF's folder unless absolute.
// Every bad input throws InputError(urdf file, what): the message names the element (link, joint) and the value.
#include <string>
#include <vector>

#include "robots/robot_model.hpp"

namespace graspsim {

struct UrdfLoadOptions {
  // Extra package:// roots, searched before the GRASPSIM_PACKAGE_PATH environment variable.
  std::vector<std::string> package_paths;
  // Load (and scale) the mesh files into Geometry::mesh. When false, mesh files are still resolved and must
  // exist (a missing mesh is an error either way), but Geometry::mesh stays null (fast, e.g. for IK only).
  bool load_collision_meshes = true;
  bool load_visual_meshes = true;
};

// The package:// search path: `extra` first, then the colon-separated GRASPSIM_PACKAGE_PATH entries (empty
// entries skipped), in order.
std::vector<std::string> package_search_path(const std::vector<std::string>& extra);

// Resolves a URDF mesh filename to an existing absolute file path. urdf_file names the URDF for messages and
// gives the folder relative paths start from. Throws InputError(urdf_file, ...) naming `context` (e.g.
// "link '/wam1' collision mesh") and the URI when the package is not found or the file does not exist.
std::string resolve_mesh_uri(const std::string& uri, const std::string& urdf_file,
                             const std::vector<std::string>& search_path, const std::string& context);

// Loads a URDF file. Throws InputError(path, ...) on any bad input (malformed XML/URDF, missing mesh, an
// unsupported joint type, a cycle, ...).
RobotModel load_urdf(const std::string& path, const UrdfLoadOptions& options = {});

// Same, from URDF text in memory; `file` names it in messages and gives the folder for relative mesh paths
// (tests write small URDFs inline).
RobotModel parse_urdf(const std::string& xml, const std::string& file, const UrdfLoadOptions& options = {});

}  // namespace graspsim
