// harness/src/engines.hpp: the engines open_engine dispatches to (not installed).
#pragma once

#include <memory>

#include "shadebook/harness/engine.hpp"

namespace shadebook::harness {

std::unique_ptr<Engine> open_gl_engine(const Config& c, const EngineOptions& o);      // gl_engine.cpp: egl, osmesa
std::unique_ptr<Engine> open_vulkan_engine(const Config& c, const EngineOptions& o);  // vulkan_engine.cpp
std::unique_ptr<Engine> open_webgl_engine(const Config& c, const EngineOptions& o);   // webgl_engine.cpp
std::unique_ptr<Engine> open_webgpu_engine(const Config& c, const EngineOptions& o);  // webgpu_engine.cpp

}  // namespace shadebook::harness
