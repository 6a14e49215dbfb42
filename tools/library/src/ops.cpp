// tools/library/src/ops.cpp: the operations an `ops` line may name, and what each costs in the
// budget model (the ULP counts follow ORACLE.md's table of what the GLSL and Vulkan specs allow).
#include <algorithm>

#include "shadebook/library/library.hpp"

namespace shadebook::library {
namespace {

struct Named {
  std::string_view name;
  OpCost cost;
};

using K = OpCost::Kind;

const std::vector<Named>& table() {
  static const std::vector<Named> t = {
      {"add", {K::rounded, 1}},   {"sub", {K::rounded, 1}},          {"mul", {K::rounded, 1}},
      {"div", {K::rounded, 5}},
      {"inversesqrt", {K::rounded, 4}},
      {"sqrt", {K::rounded, 9}},  // inherits 1/inversesqrt
      {"dot", {K::rounded, 5}},   {"cross", {K::rounded, 3}},        {"length", {K::rounded, 14}},
      {"normalize", {K::rounded, 10}}, {"reflect", {K::rounded, 8}}, {"mix", {K::rounded, 3}},
      {"smoothstep", {K::rounded, 11}},
      {"clamp", {K::exact, 0}},   {"max", {K::exact, 0}},            {"min", {K::exact, 0}},
      {"abs", {K::exact, 0}},     {"sign", {K::exact, 0}},           {"floor", {K::exact, 0}},
      {"fract", {K::exact, 0}},   {"step", {K::exact, 0}},
      {"sin", {K::trig, 0}},      {"cos", {K::trig, 0}},             {"tan", {K::trig, 5}},
      {"asin", {K::fixed, 8192}}, {"acos", {K::fixed, 8192}},        {"atan", {K::fixed, 8192}},
      {"log", {K::log, 6}},       {"log2", {K::log, 6}},
      {"exp", {K::exponent, 0}},  {"exp2", {K::exponent, 0}},        {"pow", {K::exponent, 0}},
  };
  return t;
}

}  // namespace

std::optional<OpCost> op_cost(std::string_view name) {
  for (const auto& n : table())
    if (n.name == name) return n.cost;
  return std::nullopt;
}

const std::vector<std::string_view>& op_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> v;
    for (const auto& n : table()) v.push_back(n.name);
    return v;
  }();
  return names;
}

}  // namespace shadebook::library
