#pragma once
// Physics parameters of a world, recorded in every result so a trial can be reproduced.
#include <string>

namespace graspsim {

struct PhysicsSettings {
  double time_step_s = 0.001;   // fixed step; 1 kHz keeps finger penetration ~0.15 mm (see NOTES)
  int solver_iterations = 10;   // with friction anchors 10 hold as well as 50 (NOTES); cost is linear in them
  double gravity_mps2 = 9.81;
  bool friction_anchors = true; // CF_HAS_FRICTION_ANCHOR on fingers and object: stops creeping slip
  bool self_collision = false;  // robot links colliding with each other (adjacent links never do)
  double deep_penetration_m = 0.005;  // a contact deeper than this is counted as physics trouble
  double link_damping = 0.0;    // btMultiBody linear and angular damping (Bullet's default 0.04 is not physical)
};

}  // namespace graspsim
