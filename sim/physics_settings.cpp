#include "sim/physics_settings.hpp"
