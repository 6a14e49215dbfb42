// shadebook/transform.hpp: mirror of glsl/shadebook/transform.glsl, every reference of shadebook/transform/.
#pragma once

#include "shadebook/transform/euler.hpp"
#include "shadebook/transform/handedness.hpp"
#include "shadebook/transform/homogeneous.hpp"
#include "shadebook/transform/quaternion.hpp"
#include "shadebook/transform/rotation.hpp"
