#pragma once
// Physics parameters of a world, recorded in every result so a trial can be reproduced.
#include <string>

namespace graspsim {

struct PhysicsSettings {
  // Fixed step and solver iterations. 2 ms with 20 iterations holds the paper and regression grasps as 1 ms with
  // 10 does (the same trials held, penetration 0.1-0.3 mm instead of 0.1-0.2) at ~60% of the cost per simulated
  // second; 2 ms with 10-15 iterations lets cylinders slip out (README, "Physics settings").
  double time_step_s = 0.002;
  int solver_iterations = 20;
  double gravity_mps2 = 9.81;
  bool friction_anchors = true; // CF_HAS_FRICTION_ANCHOR on fingers and object: stops creeping slip
  bool self_collision = false;  // robot links colliding with each other (adjacent links never do)
  double deep_penetration_m = 0.005;  // a contact deeper than this is counted as physics trouble
  double link_damping = 0.0;    // btMultiBody linear and angular damping (Bullet's default 0.04 is not physical)
};

}  // namespace graspsim
