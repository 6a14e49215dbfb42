#include "shadebook/io/json_input.hpp"

#include <cmath>
#include <cstdio>
#include <new>

#include "shadebook/io/atomic_file.hpp"

namespace shadebook::io::json_input {

using nlohmann::json;

namespace {

std::string shown_number(double v) {
  char b[32];
  if (v > -1e6 && v < 1e6 && v == std::floor(v)) return std::to_string(static_cast<long long>(v));  // in range first: UB else
  std::snprintf(b, sizeof b, "%.17g", v);
  std::string s = b;
  // The shortest form that reads back the same (1e+09, not 1000000000.0000000).
  for (int p = 1; p < 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, v);
    if (std::strtod(b, nullptr) == v) return b;
  }
  return s;
}

std::string clip(std::string s) {
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// What a file could honestly hold: the default check's report has about 250 thousand values,
// nested 5 deep. Counted by a SAX pass before the document is built, so that a file of millions
// of tiny values ("[{},{},...]") is refused before it costs gigabytes: nlohmann's DOM cannot be
// unwound cleanly when memory runs out (its destructor allocates), so it must not get there.
constexpr std::size_t kMaxValues = 4000000, kMaxDepth = 128;

struct Counter : nlohmann::json_sax<json> {
  std::size_t values = 0, depth = 0;
  bool over_values = false, over_depth = false;
  bool add() { return !(over_values = ++values > kMaxValues); }
  bool open() { return !(over_depth = ++depth > kMaxDepth) && add(); }
  bool null() override { return add(); }
  bool boolean(bool) override { return add(); }
  bool number_integer(number_integer_t) override { return add(); }
  bool number_unsigned(number_unsigned_t) override { return add(); }
  bool number_float(number_float_t, const string_t&) override { return add(); }
  bool string(string_t&) override { return add(); }
  bool binary(binary_t&) override { return add(); }
  bool start_object(std::size_t) override { return open(); }
  bool key(string_t&) override { return true; }
  bool end_object() override { return --depth, true; }
  bool start_array(std::size_t) override { return open(); }
  bool end_array() override { return --depth, true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};

}  // namespace

std::string describe(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case json::value_t::string: return "the string " + clip(j.dump());
    case json::value_t::number_unsigned:
    case json::value_t::number_integer:
    case json::value_t::number_float: return "the number " + shown_number(j.get<double>());
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array of " + std::to_string(j.size());
    default: return "a value JSON does not have";
  }
}

void Field::fail(const std::string& expected) const {
  throw Invalid((path_.empty() ? std::string("the file") : path_) + ": expected " + expected + ", got " + describe(*j_));
}

void Field::expect_object() const {
  if (!j_->is_object()) fail("an object");
}

void Field::expect_array() const {
  if (!j_->is_array()) fail("an array");
}

std::optional<Field> Field::find(std::string_view key) const {
  expect_object();
  auto it = j_->find(key);
  if (it == j_->end()) return std::nullopt;
  return Field(*it, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

Field Field::at(std::string_view key) const {
  if (auto f = find(key)) return *f;
  throw Invalid((path_.empty() ? std::string("the file") : path_) + ": the field \"" + std::string(key) + "\" is missing");
}

std::string Field::string(std::size_t max_size) const {
  if (!j_->is_string()) fail("a string");
  const auto& s = j_->get_ref<const std::string&>();
  if (s.size() > max_size) fail("a string of at most " + std::to_string(max_size) + " bytes");
  return s;
}

std::uint64_t Field::whole(std::uint64_t lo, std::uint64_t hi) const {
  const std::string range = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  std::uint64_t v = 0;
  if (j_->is_number_unsigned()) v = j_->get<std::uint64_t>();
  else if (j_->is_number_integer() && j_->get<std::int64_t>() >= 0) v = static_cast<std::uint64_t>(j_->get<std::int64_t>());
  else fail(range);
  if (v < lo || v > hi) fail(range);
  return v;
}

double Field::number(double lo, double hi) const {
  const std::string range = "a number from " + shown_number(lo) + " to " + shown_number(hi);
  if (!j_->is_number()) fail(range);
  const double v = j_->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) fail(range);
  return v;
}

bool Field::boolean() const {
  if (!j_->is_boolean()) fail("true or false");
  return j_->get<bool>();
}

std::string Field::string(std::string_view key, std::string fallback) const {
  auto f = find(key);
  return f ? f->string() : fallback;
}

std::uint64_t Field::whole(std::string_view key, std::uint64_t fallback, std::uint64_t lo, std::uint64_t hi) const {
  auto f = find(key);
  return f ? f->whole(lo, hi) : fallback;
}

double Field::number(std::string_view key, double fallback, double lo, double hi) const {
  auto f = find(key);
  return f ? f->number(lo, hi) : fallback;
}

bool Field::boolean(std::string_view key, bool fallback) const {
  auto f = find(key);
  return f ? f->boolean() : fallback;
}

std::size_t Field::each(std::size_t max, const std::function<void(const Field&)>& f) const {
  if (!j_->is_array()) fail("an array");
  if (j_->size() > max) fail("an array of at most " + std::to_string(max));
  std::size_t i = 0;
  for (const auto& e : *j_) f(Field(e, path_ + "[" + std::to_string(i++) + "]"));
  return i;
}

std::size_t Field::items(std::size_t max, const std::function<void(const std::string&, const Field&)>& f) const {
  if (!j_->is_object()) fail("an object");
  if (j_->size() > max) fail("an object of at most " + std::to_string(max) + " fields");
  for (auto it = j_->begin(); it != j_->end(); ++it)
    f(it.key(), Field(it.value(), path_.empty() ? it.key() : path_ + "." + it.key()));
  return j_->size();
}

std::string parse(std::string_view text, const std::string& file, json& out, std::string_view what) {
  try {
    Counter count;
    json::sax_parse(text, &count);  // false on a syntax error too: the parse below words that
    if (count.over_values)
      return file + ": error: " + std::string(what) + ": more than " + std::to_string(kMaxValues) +
             " values, more than any file of this kind holds";
    if (count.over_depth)
      return file + ": error: " + std::string(what) + ": nested more than " + std::to_string(kMaxDepth) + " deep";
    out = json::parse(text);
    return "";
  } catch (const json::exception& e) {
    // A parse error's byte: 1-based offset of the byte that did not parse; a number out of range
    // (out_of_range.406, 1e999) has none, and is named by the library's message.
    std::size_t at = 0;
    if (const auto* pe = dynamic_cast<const json::parse_error*>(&e)) at = pe->byte > 0 ? pe->byte - 1 : 0;
    at = std::min(at, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') ++line, column = 1;
      else ++column;
    }
    std::string why = e.what();
    if (auto p = why.find("] "); p != std::string::npos) why = why.substr(p + 2);
    if (auto p = why.find("syntax error"); p != std::string::npos) why = why.substr(p);
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + std::string(what) + ": " + why;
  } catch (const std::bad_alloc&) {
    return file + ": error: not read: out of memory parsing its " + std::to_string(text.size()) + " bytes";
  }
}

std::string read(const std::string& file, const Limit& limit, json& out, std::string_view what) {
  std::string text;
  try {
    if (std::string e = read_file(file, text, limit); !e.empty()) return file + ": error: cannot read: " + e;
  } catch (const std::bad_alloc&) {
    return file + ": error: cannot read: out of memory";
  }
  return parse(text, file, out, what);
}

std::string checked(const std::string& file, const std::function<void()>& read) {
  try {
    read();
    return "";
  } catch (const Invalid& e) {
    return file + ": error: " + e.what();
  } catch (const json::exception& e) {
    std::string why = e.what();
    if (auto p = why.find("] "); p != std::string::npos) why = why.substr(p + 2);
    return file + ": error: not as shadebook writes it: " + why;
  } catch (const std::bad_alloc&) {
    return file + ": error: out of memory reading it";
  } catch (const std::length_error&) {
    return file + ": error: out of memory reading it";
  }
}

}  // namespace shadebook::io::json_input
