#pragma once
// Preformed grasps (paper section 3.2): contact patterns laid on the virtual primitive, each with named
// parameters and sampling ranges. A pattern gives finger-prints (points on the virtual primitive's surface); the
// planner shoots rays from them to the real surface to find the contacts.
//
// Frames: every pattern is laid out in the virtual primitive's local frame P (z = its axis, the "top" is the +z
// end: the box's +z face, the cylinder's top cap, the cone's apex) and returned in the object frame O.
// "depth" is the distance from the top down along -z to the finger-prints (paper step 2), "angle" the direction
// u = (cos angle, sin angle, 0) about the axis; t = z x u is the lateral direction. A "side print" in direction u
// at depth d with lateral offset o is where the ray from the axis point (0, 0, top - d) + o t along u leaves the
// primitive (a box face, the cylinder's or cone's side, the sphere).
//
// The patterns, for a hand with F1 and F2 side by side opposing the thumb (BarrettHand-like):
// - pinch {angle, depth, spacing}: thumb = side print in u; F1, F2 = side prints in -u with lateral offsets
//   +spacing/2 and -spacing/2; all at one depth. Box: thumb on one face, F1 and F2 side by side on the face
//   opposite (the two faces the direction u crosses); cylinder, cone, sphere: on opposite sides of the side
//   surface. The hand comes from the top, so depth <= finger length.
// - spherical {angle, depth}: thumb, F1, F2 = side prints in the directions angle, angle + 120 deg,
//   angle + 240 deg, at one depth. Box: the three side faces those directions cross; cylinder and cone: the side;
//   sphere: a circle of latitude. Hand from the top.
// - thumb_supported_pinch {angle, depth}: F1 = side print in u, F2 = side print in -u (they oppose each other
//   across the axis), thumb = side print in t (a third side, perpendicular to the F1-F2 pinch axis), all at one
//   depth: the thumb's friction blocks rotation about the pinch axis. Box: two opposite faces and one between
//   them; cylinder (lying on a desk, seen from above): two opposite generators and the one between. Hand from
//   the top.
// - palm_supported_pinch: the palm's contacts (part "palm") are where a flat palm pressed against the side in u
//   at the depth touches it: on a box's face the 4 corners of a rectangle (axial +-a, lateral +-b), on a
//   cylinder's or a cone's side 2 points of the line along it (axial +-a), on a sphere 1 point, on its equator.
//   Box, sphere, cylinder {angle, depth, spacing, wrap}: the palm against the side in u at the depth; the thumb =
//   side print in angle + 180 deg - wrap at the depth; F1, F2 = side prints in angle + 180 deg + wrap at depths
//   depth - spacing/2 and depth + spacing/2 (side by side along the axis, the palm's width direction): a power
//   grasp of a bar or a ball, the fingers wrapping behind the object. The hand comes from the side, so depth
//   may span the whole height.
//   Cone {angle, depth, spacing, thumb_offset} (paper section 3.1 and Fig. 4(d)): the palm against the slanted
//   side in u; F1, F2 = side prints in -u at the depth, side by side (lateral +-spacing/2); the thumb on the
//   base disc at thumb_offset from the axis towards F1 and F2, pushing up into the base.
// Past the top edge (hands from the top): a finger reaching a face beyond the straight fingers passes over the
// object's top, and its fingertip reaches only so far below it (HandGeometry::edge_reach; each sample's real
// contacts are checked in planner/edge_reach.hpp). max_depth, measured there on the real object, ends the depth
// range of the patterns from the top.
#include <Eigen/Core>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "objects/primitive.hpp"
#include "planner/taxonomy.hpp"

namespace graspsim {

// The hand the patterns are made for. Defaults: a BarrettHand-like hand.
struct HandGeometry {
  double finger_length = 0.13;    // palm to fingertip [m]; a hand from the top reaches down this far
  double palm_width = 0.09;       // across the palm [m]
  double finger_spacing = 0.05;   // between F1 and F2 side by side [m]: the widest pinch spacing
  double fingertip_width = 0.02;  // [m]: the closest two fingertip contacts can be
  double max_aperture = 0.20;     // widest distance between opposing contacts [m]
  // Past a top edge: a finger whose side print lies on a face farther than straight_half_width from the palm's
  // axis passes over the top edge on its way down, and its fingertip then reaches only so far below that edge
  // before a link nearer the palm (a knuckle, the proximal phalanx) rests on it: at least edge_reach[i] on faces up
  // to edge_reach_overhang[i] beyond straight_half_width (overhangs increasing, reaches not increasing) [m].
  // Empty, or straight_half_width infinite: no limit (edge_reach_at).
  double straight_half_width = std::numeric_limits<double>::infinity();
  std::vector<double> edge_reach_overhang, edge_reach;
  // Grasp types this hand cannot form at all (its joint ranges cannot set the fingers in the pattern), each with
  // why: such patterns are unfit on every primitive. Empty for the default hand; measured on a robot by the
  // caller that knows it.
  std::vector<std::pair<GraspType, std::string>> cannot_make;
};

// One named parameter of a pattern and its sampling range.
struct ParameterRange {
  std::string name;       // "angle", "depth", "spacing", "wrap", "thumb_offset"
  double min = 0.0;       // sampled uniformly in [min, max] (periodic: [min, max) and wraps)
  double max = 0.0;
  double step = 0.0;      // standard deviation of one perturbation (paper step 5)
  bool periodic = false;  // an angle about the axis
};

// A finger-print on the virtual primitive (paper step 2).
struct FingerPrint {
  HandPart part = HandPart::none;                        // thumb, F1, F2 or palm
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       // on the virtual primitive's surface, object frame [m]
  Eigen::Vector3d axis_direction = Eigen::Vector3d::Zero();  // unit, object frame: towards the axis point at the
                                                         // same depth (side prints), along the axis (cap prints)
};

struct PreformedGrasp {
  GraspType type = GraspType::pinch;
  Primitive primitive;                    // the virtual primitive it is laid on
  HandGeometry hand;
  double max_depth = std::numeric_limits<double>::infinity();  // deepest print from the top [m] (edge_reach.hpp)
  std::vector<ParameterRange> parameters;  // in the order of a parameter vector
  std::string unfit_reason;                // non-empty: the pattern does not fit this primitive, and why

  bool fits() const { return unfit_reason.empty(); }
};

// Lays a pattern on a virtual primitive: its parameters and ranges, or why it does not fit.
PreformedGrasp make_preformed_grasp(GraspType type, const Primitive& virtual_primitive, const HandGeometry& hand = {},
                                    double max_depth = std::numeric_limits<double>::infinity());

// The same hand with no limit below an edge.
HandGeometry without_edge_reach(HandGeometry hand);

// The primitive's top (the +z end of its frame P) above its origin [m]: half its height, a sphere's radius.
double top_height(const Primitive& primitive);

// How deep below an edge the fingertips reach on a face `overhang` beyond straight_half_width [m]: the reach
// tabulated at the first overhang at least that far (+infinity without a table or for overhang <= 0; 0 past its
// end: no finger pose puts a pad that far out).
double edge_reach_at(const HandGeometry& hand, double overhang);

// A parameter vector drawn uniformly from the ranges (paper step 2).
std::vector<double> sample_parameters(const PreformedGrasp& grasp, std::mt19937_64& rng);
// A small random step from previous (paper step 5): Gaussian with each range's step, reflected into the range;
// periodic parameters wrap.
std::vector<double> perturb_parameters(const PreformedGrasp& grasp, std::span<const double> previous,
                                       std::mt19937_64& rng);

struct FingerPrints {
  std::vector<FingerPrint> prints;  // thumb, F1, F2, then palm points
  std::string invalid_reason;       // non-empty: this sample cannot be laid out (a print off the object, ...)
  bool valid() const { return invalid_reason.empty(); }
};
// The finger-prints of a parameter vector (paper step 2).
FingerPrints lay_finger_prints(const PreformedGrasp& grasp, std::span<const double> parameters);

// Uniform in [0, 1) and standard normal from a 64-bit generator, identical on every platform.
double uniform01(std::mt19937_64& rng);
double standard_normal(std::mt19937_64& rng);

}  // namespace graspsim
