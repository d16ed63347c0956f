// A fixture for the ctest layering_rejects_render_includes: the simulator does not draw.
#include "sim/render/renderer.hpp"
