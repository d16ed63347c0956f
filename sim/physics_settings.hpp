#pragma once
// Physics parameters of a world, recorded in every result so a trial can be reproduced.
#include <string>

namespace graspsim {

// How an object's mesh becomes its collider (sim/collider.hpp).
struct ColliderSettings {
  // Vertices of one convex piece: a scanned mesh's hull has thousands (the YCB apple's 4,380), and Bullet's convex
  // collision cost grows with them; 64 keep a 7 cm object within about 2 mm.
  int max_hull_vertices = 64;
  // Pieces of a decomposition (beyond it, the pair whose joint hull adds least volume is merged): an arm trial on
  // the YCB soup can ran at 0.43 of the primitive can's real-time factor with 15 pieces, 0.65 with 8, 0.67 with 4.
  int max_hulls = 8;
  // A concave mesh is decimated to this many triangles before it is decomposed: HACD's cost grows faster than
  // the triangle count (16,384 triangles: 35-127 s; 400: a quarter of a second).
  int decomposition_triangles = 400;
  double concavity = 100.0;  // largest concavity a piece may keep, in HACD's units (the mesh scaled to 1000)
};

struct PhysicsSettings {
  // Fixed step and solver iterations. 2 ms with 20 iterations holds the paper and regression grasps as 1 ms with
  // 10 does (the same trials held, penetration 0.1-0.6 mm instead of 0.1-0.2) at ~60% of the cost per simulated
  // second; 2 ms with 10-15 iterations lets cylinders slip out (README, "Physics settings").
  double time_step_s = 0.002;
  int solver_iterations = 20;
  double gravity_mps2 = 9.81;
  bool friction_anchors = true; // CF_HAS_FRICTION_ANCHOR on fingers and object: stops creeping slip
  bool self_collision = false;  // robot links colliding with each other (adjacent links never do)
  double deep_penetration_m = 0.005;  // a contact deeper than this is counted as physics trouble
  double link_damping = 0.0;    // btMultiBody linear and angular damping (Bullet's default 0.04 is not physical)
  // Floating base (hand-only mode): before every step its velocity is set to remove this fraction of the error
  // to its target pose within the step, a stiff servo without constraint rows (a 6-row fixed constraint cost a
  // quarter of a contact-free step). 0.5: half the error per step, a lag of v dt / 0.5 (0.6 mm at 0.15 m/s).
  double base_tracking_gain = 0.5;
  // Spread joints (closing sign 0) are welded at their grasp values for a trial, as a BarrettHand's spread does
  // not back-drive: two links and two motors fewer (8% of a step). Their loads stay far below their effort.
  bool lock_spread_joints = true;
  // Convex pairs Bullet answers by GJK, unless both are polytopes, start from the simplex of the pair's last
  // answer (sim/warm_gjk.hpp) instead of Bullet's fixed axis: a pair at rest costs one support query, and the
  // contacts are closer to exact than Bullet's (false: Bullet's own, bit for bit).
  bool warm_started_gjk = true;
  // A box face lying flat on a cylinder's or cone's side or end gets the corners of its contact patch besides
  // GJK's one point (sim/flat_patch.hpp): a palm along a can touches it along a line, a can stands on its rim.
  bool flat_contact_patches = true;
  ColliderSettings collider;  // the object's collider
};

}  // namespace graspsim
