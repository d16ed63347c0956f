#pragma once
// The scene a grasp is executed in: a table in front of the robot and the object resting on it.
//
// Frames: W the world (= the robot's root link frame), O the object frame. Units: m.
#include <Eigen/Geometry>

#include "objects/object_model.hpp"

namespace graspsim {

// Where the object stands: on a table in front of the robot. Our arm's shoulder is 1.00 m above the floor; a table
// top at 0.70 m with the object 0.50 m ahead of the base lets the arm reach it from above and from its own side
// with the elbow comfortably bent (as a person standing at a table).
struct TablePlacement {
  Eigen::Vector2d object_xy_W = Eigen::Vector2d(0.50, 0.0);  // object origin, horizontal position [m]
  double table_top_z = 0.70;                                 // height of the table's top face [m]
  Eigen::Vector3d table_half_extents = Eigen::Vector3d(0.30, 0.40, 0.35);  // table as a box under the top [m]
  Eigen::Vector2d table_center_xy_W = Eigen::Vector2d(0.50, 0.0);
};

// The object's pose X_WO with orientation R_WO and its lowest point resting on the table top. The lowest point
// of a primitive other than a sphere is taken over its 64-segment tessellation (primitive_mesh), a sphere's is
// exact; a mesh's over its vertices.
Eigen::Isometry3d place_object_on_table(const ObjectModel& object, const TablePlacement& placement = {},
                                        const Eigen::Matrix3d& R_WO = Eigen::Matrix3d::Identity());

}  // namespace graspsim
