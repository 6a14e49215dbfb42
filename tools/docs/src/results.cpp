// docs --results: a check's JSON report read back, an untrusted file (io::json_input). A file of its
// own, needing only the report types and io, so that its libFuzzer target builds without the rest.
#include <cerrno>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "shadebook/docs/sources.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/json_input.hpp"

namespace shadebook::docs {

bool parse_report(std::string_view text, const std::string& path, Report& out, std::string& error) {
  nlohmann::json j;
  if (error = io::json_input::parse(text, path, j); !error.empty()) return false;
  const std::string expected = " (expected the JSON of 'shadebook check --format json')";
  if (!j.is_object() || !j.contains("results") || !j["results"].is_array()) {
    error = path + ": error: not a check report: no \"results\" array" + expected;
    return false;
  }
  if (!j.contains("tool") || !j["tool"].is_string() || j["tool"] != "shadebook check") {
    error = path + ": error: not a check report: \"tool\" is not \"shadebook check\"" + expected;
    return false;
  }
  out.path = path;
  out.tool = j["tool"];
  error = io::json_input::checked(path, [&] {
    using io::json_input::Field;
    const Field top(j, "");
    out.seed = top.whole("seed", 0, 0, std::numeric_limits<std::uint64_t>::max());
    out.samples = top.whole("samples", 0, 0, std::numeric_limits<std::uint64_t>::max());
    std::size_t k = 0;
    top.at("results").each(std::numeric_limits<std::size_t>::max(), [&](const Field& rec) {
      if (!rec.raw().is_object() || !rec.raw().contains("key") || !rec.raw()["key"].is_string() || !rec.raw().contains("target") ||
          !rec.raw().contains("backend") || !rec.raw().contains("status"))
        throw io::json_input::Invalid("result " + std::to_string(k) + " has no \"key\", \"backend\", \"target\" or \"status\"");
      out.results.push_back(harness::result_from_json(rec.raw(), rec.path()));
      ++k;
    });
  });
  return error.empty();
}

bool read_report(const std::string& path, Report& out, std::string& error) {
  std::string text;
  if (std::string why = io::read_file(path, text, io::limits::report); !why.empty()) {
    error = path + ": error: cannot read it: " + (why == std::strerror(EISDIR) ? std::string("it is a folder") : why);
    return false;
  }
  return parse_report(text, path, out, error);
}

}  // namespace shadebook::docs
