// shadebook/io/json_input.hpp: the one reader of every JSON file shadebook is given (shard reports
// for report merge, --costs, --proof, --results). Each file is untrusted: it is read under its
// kind's size limit (limits.hpp), parsed, and every field is read through a Field, which checks its
// type, range and size and throws Invalid naming the field and what was expected
// ("results[3].seconds: expected a number from 0 to 1e+09, got the string \"x\""). checked() turns
// that, and anything else the JSON library throws, into "FILE: error: ...": never an abort.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "shadebook/io/limits.hpp"

namespace shadebook::io::json_input {

// A field that is not what the reader expects; what(): "FIELD: expected ..., got ...".
struct Invalid : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A JSON value at a path ("shard.run.units[3]") whose reads are checked.
class Field {
 public:
  Field(const nlohmann::json& j, std::string path) : j_(&j), path_(std::move(path)) {}
  const std::string& path() const { return path_; }
  const nlohmann::json& raw() const { return *j_; }
  bool is_null() const { return j_->is_null(); }

  // An object's member: required (Invalid when missing or this is not an object), or optional.
  Field at(std::string_view key) const;
  std::optional<Field> find(std::string_view key) const;
  bool has(std::string_view key) const { return find(key).has_value(); }

  std::string string(std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;
  // A whole number (no fraction, no exponent form of one) from lo to hi.
  std::uint64_t whole(std::uint64_t lo, std::uint64_t hi) const;
  // A finite number from lo to hi.
  double number(double lo, double hi) const;
  bool boolean() const;

  // The same with a fallback for a member that is missing (a member that is there is checked).
  std::string string(std::string_view key, std::string fallback) const;
  std::uint64_t whole(std::string_view key, std::uint64_t fallback, std::uint64_t lo, std::uint64_t hi) const;
  double number(std::string_view key, double fallback, double lo, double hi) const;
  bool boolean(std::string_view key, bool fallback) const;

  // An array of at most `max` elements, each given to `f` as a Field "path[i]"; Invalid when
  // this is not an array or has more.
  std::size_t each(std::size_t max, const std::function<void(const Field&)>& f) const;
  // An object's members, each given to `f` with its key as a Field "path.key".
  std::size_t items(std::size_t max, const std::function<void(const std::string&, const Field&)>& f) const;
  void expect_object() const;
  void expect_array() const;

  // Throws Invalid: "PATH: expected WHAT, got <what this is>".
  [[noreturn]] void fail(const std::string& expected) const;

 private:
  const nlohmann::json* j_;
  std::string path_;
};

// "the string \"x\"", "the number 3", "an object", ...: what a value is, for messages.
std::string describe(const nlohmann::json& j);

// Parses `text` (the contents of `file`) into `out`; "" or "FILE:LINE:COL: error: not JSON: ..."
// (a number out of range, 1e999, included).
// `what` is the error's words ("not a JSON report").
std::string parse(std::string_view text, const std::string& file, nlohmann::json& out, std::string_view what = "not JSON");

// Reads `file` under its kind's limit (read_file) and parses it; "" or "FILE: error: cannot
// read: ..." or parse's error.
std::string read(const std::string& file, const Limit& limit, nlohmann::json& out, std::string_view what = "not JSON");

// Runs `read` (which reads the parsed file through Fields) and returns "" or "FILE: error: " with
// the field and what was expected: Invalid, the JSON library's own exceptions and running out of
// memory all become a message, never an exception.
std::string checked(const std::string& file, const std::function<void()>& read);

}  // namespace shadebook::io::json_input
