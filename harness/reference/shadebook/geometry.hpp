// shadebook/geometry.hpp: mirror of glsl/shadebook/geometry.glsl, every reference of shadebook/geometry/.
#pragma once

#include "shadebook/geometry/finite_difference.hpp"
#include "shadebook/geometry/frenet.hpp"
#include "shadebook/geometry/heightfield.hpp"
#include "shadebook/geometry/rotation_minimizing.hpp"
#include "shadebook/geometry/triangle_normal.hpp"
#include "shadebook/geometry/vertex_normal.hpp"
