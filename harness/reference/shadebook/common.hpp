// shadebook/common.hpp: mirror of glsl/shadebook/common.glsl, every reference of shadebook/common/.
#pragma once

#include "shadebook/common/constants.hpp"
#include "shadebook/common/safe.hpp"
