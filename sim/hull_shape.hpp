#pragma once
// Private to sim/ (includes Bullet): a convex hull collision shape whose support function looks at a few
// candidate points instead of all of them.
//
// Why: GJK asks a shape for its support point (the point farthest along a direction) several times per pair
// test, and btConvexHullShape scans every point for it. With this shape an arm trial on the YCB soup can (8 hulls
// of 12-43 points) runs 5.5% fewer instructions, a hand-only trial (the pad caps, 31 points) 2.5% (callgrind).
//
// Contract: the support point is exactly btConvexHullShape's, bit for bit: the point of largest dot product with
// the direction, the lowest index among ties, dot products computed as Bullet computes them. The unit sphere of
// directions is cut into bins (a cube map); each bin keeps, in index order, every point that can be farthest for
// some direction in it (a conservative test with a margin far above rounding), and a query scans that list
// with Bullet's own btVector3::maxDot. A zero or non-finite direction scans every point. Margin, bounding box and
// collision dispatch are those of a polyhedral shape with no precomputed features, as btConvexHullShape.
#include <BulletCollision/CollisionShapes/btPolyhedralConvexShape.h>
#include <LinearMath/btAlignedObjectArray.h>

#include <Eigen/Core>
#include <vector>

namespace graspsim::world_detail {

class HullShape : public btPolyhedralConvexAabbCachingShape {
 public:
  explicit HullShape(const std::vector<Eigen::Vector3d>& points, int bins_per_face_side = 16);

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& direction) const override;
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* directions, btVector3* out,
                                                         int count) const override;
  void setLocalScaling(const btVector3& scaling) override;  // only (1, 1, 1): the bins assume unscaled points
  const char* getName() const override { return "graspsim::HullShape"; }

  int getNumVertices() const override { return static_cast<int>(points_.size()); }
  void getVertex(int i, btVector3& v) const override { v = points_[i]; }
  // No edges or planes: nothing in a grasp world asks for them (debug drawing and SAT clipping would).
  int getNumEdges() const override { return 0; }
  void getEdge(int, btVector3&, btVector3&) const override {}
  int getNumPlanes() const override { return 0; }
  void getPlane(btVector3&, btVector3&, int) const override {}
  bool isInside(const btVector3&, btScalar) const override { return false; }

  // Candidates kept per bin, on average (a measure of how much a query saves over a full scan).
  double mean_candidates() const;

 private:
  int bin_of(const btVector3& direction) const;  // -1: zero or not finite
  long farthest(const btVector3& direction) const;

  int n_;                                  // bins per side of a cube face
  btAlignedObjectArray<btVector3> points_;  // as given, the scan order of btConvexHullShape
  std::vector<int> first_;                 // per bin, its candidates' start in candidates_ (one past the end last)
  btAlignedObjectArray<btVector3> candidates_;
  std::vector<int> index_;                 // the candidates' indices in points_
};

}  // namespace graspsim::world_detail
