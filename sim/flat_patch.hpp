#pragma once
// Private to sim/ (includes Bullet): the contact patch of a box face lying flat on a round shape's straight or
// flat feature (a cylinder's side or end, a cone's side), which GJK reports as a single point.
//
// Why: GJK returns one closest-point pair per step, and Bullet's manifold gathers more only as the pair rocks. A
// palm resting along a cylinder touches it along a line; Bullet kept one point, at an end of the patch, 20-25 mm
// beyond the planned palm contacts, so the palm's support acted off its line and the object turned under it.
//
// Method: the face of the box turned most toward the other shape, and the other shape's support points in the
// contact direction tilted by +-kFeatureTilt_rad about the face's two axes (a cylinder's side yields the ends of
// its generator line, its end face four rim points). The points within flat_tolerance_m of the nearest one (and
// within max_distance_m of the face's plane) span the feature; its convex hull, clipped to the face rectangle,
// gives the patch's corners. A feature that is a single point (a sphere, a tilted cylinder) gives no patch: the
// pair keeps its single GJK point.
//
// Frames: W world. n_W is the unit contact normal pointing from the round shape toward the box (Bullet's normal
// on B when the round shape is B). Pure function of shapes and poses; deterministic.
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

#include <vector>

namespace graspsim::world_detail {

// Small enough that a cylinder's side support moves round its circumference by under radius x 1e-3.
constexpr double kFeatureTilt_rad = 1e-3;

struct PatchPoint {
  btVector3 on_round_W;   // the corner on the round shape's feature
  double distance_m = 0;  // its signed distance to the box face's plane (negative: inside the box)
};

// Corners of the patch (at most 8, in order round the hull); empty when the feature is a single point or the box
// face does not face the round shape.
std::vector<PatchPoint> flat_patch(const btBoxShape& box, const btTransform& X_W_box, const btConvexShape& round,
                                   const btTransform& X_W_round, const btVector3& n_W, double flat_tolerance_m,
                                   double max_distance_m);

// Shapes whose support features include straight lines or flat faces that GJK answers by one point.
bool has_flat_features(const btConvexShape& shape);

}  // namespace graspsim::world_detail
