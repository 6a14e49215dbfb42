// shadebook.hpp: mirror of glsl/shadebook.glsl, every CPU reference of shadebook in shadebook::ref.
#pragma once

#include "shadebook/common.hpp"
#include "shadebook/transform.hpp"
#include "shadebook/geometry.hpp"
#include "shadebook/interpolation.hpp"
#include "shadebook/lighting.hpp"
