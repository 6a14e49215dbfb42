// shadebook/ref.hpp: every CPU reference of glsl/shadebook/ (namespace shadebook::ref), header-only over GLM.
#pragma once

#include "shadebook.hpp"
