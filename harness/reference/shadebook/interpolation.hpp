// shadebook/interpolation.hpp: mirror of glsl/shadebook/interpolation.glsl, every reference of shadebook/interpolation/.
#pragma once

#include "shadebook/interpolation/bilinear.hpp"
#include "shadebook/interpolation/catmull_rom.hpp"
#include "shadebook/interpolation/cosine.hpp"
#include "shadebook/interpolation/lerp.hpp"
#include "shadebook/interpolation/smoothstep.hpp"
