#pragma once
// Fitting a virtual primitive that encloses a mesh (paper step 1 and its "future work").
#include <vector>

#include "objects/mesh.hpp"
#include "objects/primitive.hpp"

namespace graspsim {

struct PrimitiveFit {
  Primitive primitive;       // encloses every mesh vertex; pose in the mesh frame
  // Convex-hull volume / primitive volume, in [0, 1]: 1 is a perfect fit. The hull, not the mesh, because the
  // fingers meet the object's envelope and because it stays meaningful for open or hollow meshes (scans, a cup
  // modelled as a shell), whose own enclosed volume is not.
  double score = 0.0;
  double volume_ratio = 0.0; // mesh volume / primitive volume, in [0, 1] (meaningful for closed meshes only)
};

// Tightest enclosing primitive of one kind (principal axes plus a minimum-volume search over orientations).
PrimitiveFit fit_primitive(const TriangleMesh& mesh, PrimitiveKind kind);

struct BestFit {
  PrimitiveFit best;                 // highest score (the first kind in kAllPrimitiveKinds order on a tie)
  std::vector<PrimitiveFit> all;     // one per kind, in kAllPrimitiveKinds order
};
BestFit fit_best_primitive(const TriangleMesh& mesh);

// Enclosed volume of a closed mesh (divergence theorem) [m^3]; absolute value.
double mesh_volume(const TriangleMesh& mesh);

}  // namespace graspsim
