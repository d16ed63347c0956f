// A fixture for the ctest layering_rejects_render_includes: the renderer must never see the simulator or Bullet.
#include <btBulletDynamicsCommon.h>

#include "sim/world.hpp"
