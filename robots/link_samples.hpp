#pragma once
// Points on the surfaces of a robot's collision shapes, for penetration checks: how deep links sink into an object
// or below a plane, and how deep one hand link sinks into another.
//
// Frames: W world, L a link's frame; X_WL are link poses indexed like RobotModel::links. Units: m.
// Samples: boxes get a grid on each face, spheres a Fibonacci lattice, cylinders rings on the side and on the
// caps, all spaced about `spacing`; meshes their vertices (at most about 2000, evenly strided).
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "objects/object_model.hpp"
#include "objects/signed_distance.hpp"
#include "robots/hand_description.hpp"

namespace graspsim {

struct LinkSample {
  int link = -1;                                  // index into RobotModel::links
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  // on the surface of one of its collision shapes
};

// Samples of the collision shapes of `links`, link by link in the order given.
std::vector<LinkSample> sample_links(const RobotModel& model, const std::vector<int>& links, double spacing);

// A run of consecutive samples of one link with their bounding sphere (link frame), to skip whole links far from
// what they are checked against.
struct SampleGroup {
  int link = -1;
  std::size_t begin = 0, end = 0;  // samples[begin, end)
  Eigen::Vector3d center_L = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

std::vector<SampleGroup> group_samples(const std::vector<LinkSample>& samples);

// Depth of the deepest sample inside the object (0 when none is inside); link_out (optional) gets its link's name,
// or "" when none is inside.
double deepest_sample(const std::vector<LinkSample>& samples, const std::vector<Eigen::Isometry3d>& X_WL,
                      const PosedObjectDistance& object, const RobotModel& model, std::string* link_out);

// Lowest z in W over the samples (+inf for none); link_out gets the link of that sample.
double lowest_sample_z(const std::vector<LinkSample>& samples, const std::vector<Eigen::Isometry3d>& X_WL,
                       int* link_out);

// Deepest sample of one of hand_links inside the box, sphere or cylinder colliders of another (meshes are skipped),
// over all pairs that are not parent and child (those touch by design), both directions of every pair. groups are
// group_samples(samples). pair_out (optional) gets "A inside B" for the deepest one; 0 when the hand is clear.
double self_collision_depth(const RobotModel& model, const std::vector<int>& hand_links,
                            const std::vector<LinkSample>& samples, const std::vector<SampleGroup>& groups,
                            const std::vector<Eigen::Isometry3d>& X_WL, std::string* pair_out);

// Deepest surface sample of the hand's links (the palm and every link below it, hand joints from q, the palm at
// X_WP) inside the object [m]; 0 when nothing penetrates. link_out gets the link's name. Samples are spaced about
// sample_spacing_m on each collision shape. Meshes use ray casting (the first hit's facing tells inside).
double robot_penetration(const RobotDescription& desc, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WP,
                         const ObjectModel& object, const Eigen::Isometry3d& X_WO, double sample_spacing_m,
                         std::string* link_out = nullptr);

// Deepest surface sample of one hand link inside another hand link's box/sphere/cylinder colliders (pairs other
// than parent and child), at hand joints q [m]; 0 when the hand is clear of itself. links_out: "A inside B".
double hand_self_collision(const RobotDescription& desc, const Eigen::VectorXd& q, double sample_spacing_m = 0.002,
                           std::string* links_out = nullptr);

}  // namespace graspsim
