#pragma once
// Physics parameters of a world, recorded in every result so a trial can be reproduced.
#include <string>

namespace graspsim {

struct PhysicsSettings {
  double time_step_s = 0.001;   // fixed step; 1 kHz keeps finger penetration ~0.15 mm (see NOTES)
  int solver_iterations = 20;
  double gravity_mps2 = 9.81;
  bool friction_anchors = true; // CF_HAS_FRICTION_ANCHOR on fingers and object: stops creeping slip
};

}  // namespace graspsim
