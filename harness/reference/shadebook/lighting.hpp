// shadebook/lighting.hpp: mirror of glsl/shadebook/lighting.glsl, every reference of shadebook/lighting/.
#pragma once

#include "shadebook/lighting/attenuation.hpp"
#include "shadebook/lighting/blinn_phong.hpp"
#include "shadebook/lighting/fixed_function.hpp"
#include "shadebook/lighting/lambert.hpp"
#include "shadebook/lighting/light_vector.hpp"
#include "shadebook/lighting/phong.hpp"
#include "shadebook/lighting/phong_model.hpp"
