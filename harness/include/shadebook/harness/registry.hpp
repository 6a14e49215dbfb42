// shadebook/harness/registry.hpp: binds each GLSL overload to its CPU reference in double.
//
// The references (harness/reference/shadebook/**.hpp) are templates over T with glm::vec<N, T>
// and glm::mat<N, N, T>, the same parameter order as the GLSL, names without `sb_`, and structs
// (shadebook::ref::Light<T>) that mirror the GLSL structs field for field. The adapter here
// flattens and unflattens those types to the harness's float layout generically, so binding a
// function is one line:
//   r.bind("sb_attenuation", &ref::attenuation<double>);
// an overloaded reference names its overload through a lambda:
//   r.bind("sb_lerp", +[](glm::dvec3 a, glm::dvec3 b, double t) { return ref::lerp(a, b, t); });
// and a struct once:
//   SHADEBOOK_GLSL_STRUCT(shadebook::ref::Light<double>, "sb_Light")
// The key of a binding is built from the C++ types ("sb_lerp(vec3,vec3,float)") and must equal
// the GLSL signature's Signature::key(): a reference with the wrong parameter types is not found,
// and `shadebook check` reports the overload as having no reference.
// Non-const lvalue-reference parameters are the GLSL function's out / inout parameters.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include <glm/glm.hpp>

#include "shadebook/harness/kernel.hpp"
#include "shadebook/harness/oracle.hpp"

namespace shadebook::harness {

// --- flattening C++ values ------------------------------------------------------------------

template <class T>
struct glsl_struct_name;  // specialise with SHADEBOOK_GLSL_STRUCT

#define SHADEBOOK_GLSL_STRUCT(TYPE, NAME)                       \
  template <>                                                   \
  struct shadebook::harness::glsl_struct_name<TYPE> {           \
    static constexpr const char* value = NAME;                  \
  };

namespace detail {

struct AnyField {
  template <class T>
  operator T() const;  // never defined: only used to count an aggregate's fields
};

template <class T, class... A>
constexpr std::size_t field_count() {
  if constexpr (requires { T{A{}..., AnyField{}}; }) return field_count<T, A..., AnyField>();
  else return sizeof...(A);
}

#define SB_FIELDS_CASE(N, ...)                      \
  if constexpr (field_count<T>() == N) {            \
    auto& [__VA_ARGS__] = t;                        \
    fn(__VA_ARGS__);                                \
  } else
// Calls fn(field0, field1, ...) with every field of the aggregate t.
template <class T, class F>
void with_fields(T& t, F&& fn) {
  SB_FIELDS_CASE(1, a) SB_FIELDS_CASE(2, a, b) SB_FIELDS_CASE(3, a, b, c) SB_FIELDS_CASE(4, a, b, c, d)
  SB_FIELDS_CASE(5, a, b, c, d, e) SB_FIELDS_CASE(6, a, b, c, d, e, f) SB_FIELDS_CASE(7, a, b, c, d, e, f, g)
  SB_FIELDS_CASE(8, a, b, c, d, e, f, g, h) SB_FIELDS_CASE(9, a, b, c, d, e, f, g, h, i)
  SB_FIELDS_CASE(10, a, b, c, d, e, f, g, h, i, j) SB_FIELDS_CASE(11, a, b, c, d, e, f, g, h, i, j, k)
  SB_FIELDS_CASE(12, a, b, c, d, e, f, g, h, i, j, k, l) SB_FIELDS_CASE(13, a, b, c, d, e, f, g, h, i, j, k, l, m)
  SB_FIELDS_CASE(14, a, b, c, d, e, f, g, h, i, j, k, l, m, n)
  SB_FIELDS_CASE(15, a, b, c, d, e, f, g, h, i, j, k, l, m, n, o)
  SB_FIELDS_CASE(16, a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p) {
    static_assert(field_count<T>() <= 16, "a reference struct with more than 16 fields");
  }
}
#undef SB_FIELDS_CASE

template <class T>
struct Flat {
  // structs: field by field
  static std::string name() { return glsl_struct_name<T>::value; }
  static void read(const double*& in, T& v) {
    with_fields(v, [&](auto&... f) { (Flat<std::remove_cvref_t<decltype(f)>>::read(in, f), ...); });
  }
  static void write(double*& out, const T& v) {
    T copy = v;
    with_fields(copy, [&](auto&... f) { (Flat<std::remove_cvref_t<decltype(f)>>::write(out, f), ...); });
  }
};
template <>
struct Flat<double> {
  static std::string name() { return "float"; }
  static void read(const double*& in, double& v) { v = *in++; }
  static void write(double*& out, double v) { *out++ = v; }
};
template <>
struct Flat<float> {
  static std::string name() { return "float"; }
  static void read(const double*& in, float& v) { v = static_cast<float>(*in++); }
  static void write(double*& out, float v) { *out++ = v; }
};
template <>
struct Flat<int> {
  static std::string name() { return "int"; }
  static void read(const double*& in, int& v) { v = static_cast<int>(*in++); }
  static void write(double*& out, int v) { *out++ = v; }
};
template <>
struct Flat<bool> {
  static std::string name() { return "bool"; }
  static void read(const double*& in, bool& v) { v = *in++ != 0.0; }
  static void write(double*& out, bool v) { *out++ = v ? 1.0 : 0.0; }
};
template <int N, class S, glm::qualifier Q>
struct Flat<glm::vec<N, S, Q>> {
  static std::string name() {
    return std::string(std::is_same_v<S, int> ? "ivec" : std::is_same_v<S, bool> ? "bvec" : "vec") + std::to_string(N);
  }
  static void read(const double*& in, glm::vec<N, S, Q>& v) {
    for (int i = 0; i < N; ++i) Flat<S>::read(in, v[i]);
  }
  static void write(double*& out, const glm::vec<N, S, Q>& v) {
    for (int i = 0; i < N; ++i) Flat<S>::write(out, v[i]);
  }
};
template <int N, class S, glm::qualifier Q>
struct Flat<glm::mat<N, N, S, Q>> {  // column-major, as GLSL
  static std::string name() { return "mat" + std::to_string(N); }
  static void read(const double*& in, glm::mat<N, N, S, Q>& m) {
    for (int c = 0; c < N; ++c)
      for (int r = 0; r < N; ++r) m[c][r] = static_cast<S>(*in++);
  }
  static void write(double*& out, const glm::mat<N, N, S, Q>& m) {
    for (int c = 0; c < N; ++c)
      for (int r = 0; r < N; ++r) *out++ = m[c][r];
  }
};

// The same type in single precision: what the GPU computes, for the rounding-noise estimate.
template <class T>
struct to_float { using type = T; };
template <>
struct to_float<double> { using type = float; };
template <int N, glm::qualifier Q>
struct to_float<glm::vec<N, double, Q>> { using type = glm::vec<N, float, Q>; };
template <int N, glm::qualifier Q>
struct to_float<glm::mat<N, N, double, Q>> { using type = glm::mat<N, N, float, Q>; };
template <template <class> class S>
struct to_float<S<double>> { using type = S<float>; };
template <class T>
struct to_float<T&> { using type = typename to_float<T>::type&; };
template <class T>
struct to_float<const T&> { using type = const typename to_float<T>::type&; };

template <class A>
constexpr bool is_out_param = std::is_lvalue_reference_v<A> && !std::is_const_v<std::remove_reference_t<A>>;

}  // namespace detail

// One line per GLSL overload: SHADEBOOK_BIND(reg, lerp, v3, v3, f1) binds sb_lerp(vec3, vec3,
// float) to shadebook::ref::lerp at (glm::dvec3, glm::dvec3, double). Parameter types are spelt
// with the aliases in shadebook::harness::ref_types (f1 v2 v3 v4 m3 m4, int, bool; `T&` for out).
#define SHADEBOOK_BIND(REG, NAME, ...) \
  (REG).bind_as<__VA_ARGS__>("sb_" #NAME, [](auto&&... a) { return ::shadebook::ref::NAME(a...); })

namespace ref_types {
using f1 = double;
using v2 = glm::dvec2;
using v3 = glm::dvec3;
using v4 = glm::dvec4;
using m2 = glm::dmat2;
using m3 = glm::dmat3;
using m4 = glm::dmat4;
}  // namespace ref_types

// --- the registry ---------------------------------------------------------------------------

class Registry {
 public:
  struct Entry {
    std::string key;
    // Builds the Reference for the GLSL signature (which says which parameters are inout).
    std::function<Reference(const Signature&)> make;
    // The same reference evaluated in float (empty when bound from a plain function pointer).
    std::function<Reference(const Signature&)> make_float;
  };

  template <class R, class... A>
  static std::function<Reference(const Signature&)> adapter(R (*fn)(A...)) {
    return [fn](const Signature& sig) -> Reference {
      std::vector<Dir> dirs;
      for (const auto& p : sig.params) dirs.push_back(p.dir);
      return [fn, dirs](const double* in, double* out) {
        std::tuple<std::remove_cvref_t<A>...> args{};
        std::apply(
            [&](auto&... a) {
              std::size_t i = 0;
              ((dirs[i++] != Dir::out ? detail::Flat<std::remove_cvref_t<decltype(a)>>::read(in, a) : void()), ...);
            },
            args);
        if constexpr (std::is_void_v<R>) {
          std::apply(fn, args);
        } else {
          R r = std::apply(fn, args);
          detail::Flat<std::remove_cvref_t<R>>::write(out, r);
        }
        std::apply(
            [&](auto&... a) {
              std::size_t i = 0;
              ((dirs[i++] != Dir::in ? detail::Flat<std::remove_cvref_t<decltype(a)>>::write(out, a) : void()), ...);
            },
            args);
      };
    };
  }

  // Binds a reference in double; `in_float`, when given, is the same reference in float (its
  // rounding noise widens the budget where the formula cancels; see oracle.hpp).
  template <class R, class... A>
  void bind(const std::string& glsl_name, R (*fn)(A...)) {
    std::string key = glsl_name + "(";
    bool first = true;
    ((key += (first ? "" : ","), key += detail::Flat<std::remove_cvref_t<A>>::name(), first = false), ...);
    key += ")";
    Entry e;
    e.key = key;
    e.make = adapter(fn);
    entries_[key] = std::move(e);
    last_key_ = key;
  }

  // Binds a generic callable (a captureless lambda calling the overloaded reference) at the
  // parameter types A...: what SHADEBOOK_BIND expands to.
  template <class... A, class F>
  void bind_as(const std::string& glsl_name, F) {
    static_assert(std::is_empty_v<F>, "bind_as takes a captureless lambda");
    bind(glsl_name, +[](A... a) { return F{}(a...); });
    entries_[last_key_].make_float = adapter(+[](typename detail::to_float<A>::type... a) { return F{}(a...); });
  }

  const Entry* find(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : &it->second;
  }
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& [key, e] : entries_) k.push_back(key);
    return k;
  }

  // The library's references (harness/src/registry.cpp).
  static const Registry& library();

 private:
  std::map<std::string, Entry> entries_;
  std::string last_key_;
};

}  // namespace shadebook::harness
