// A check result read back from a JSON report (report merge, docs --results, the workers' pipe):
// every field through a checked io::json_input::Field. A file of its own, needing only the Result
// type and io, so that the readers' libFuzzer targets build it without the engines.
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>

#include "shadebook/harness/runner.hpp"
#include "shadebook/io/json_input.hpp"

namespace shadebook::harness {

using nlohmann::json;

Result result_from_json(const json& raw, const std::string& path) {
  // Every field read through a checked Field: a report is untrusted (report merge, docs
  // --results), and a field of the wrong type or out of range is an error naming it.
  using io::json_input::Field;
  const Field j(raw, path);
  j.expect_object();
  constexpr std::uint64_t most = std::numeric_limits<std::uint64_t>::max();
  Result r;
  r.function = j.string("function", "");
  r.name = j.string("name", "");
  r.key = j.string("key", "");
  r.file = j.string("file", "");
  r.backend = j.string("backend", "");
  r.driver = j.string("driver", "");
  r.platform = j.string("platform", "");
  r.renderer = j.string("renderer", "");
  r.gl_version = j.string("gl_version", "");
  r.target = j.string("target", "");
  r.stage = j.string("stage", "");
  r.lang = j.string("lang", "glsl");
  r.seed = j.whole("seed", 0, 0, most);
  std::string st = j.string("status", "error");
  r.status = st == "pass" ? Status::pass : st == "fail" ? Status::fail : st == "unsupported" ? Status::unsupported : Status::error;
  r.message = j.string("message", "");
  if (auto k = j.find("known"); k && !k->is_null()) r.known = k->string();
  r.samples = j.whole("samples", 0, 0, most);
  r.in_domain = j.whole("in_domain", 0, 0, most);
  r.off_domain = j.whole("off_domain", 0, 0, most);
  r.off_domain_nonfinite = j.whole("off_domain_nonfinite", 0, 0, most);
  r.failures = j.whole("failures", 0, 0, most);
  // JSON has no Inf: a non-finite error is written as null and read back as +Inf (CBOR, the
  // results cache's form, keeps +Inf as it is).
  auto num = [](const Field& x, const char* k) {
    auto f = x.find(k);
    if (!f) return 0.0;
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (f->is_null() || (f->raw().is_number_float() && f->raw().get<double>() == inf)) return inf;
    return f->number(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  };
  r.max_ulp = num(j, "max_ulp");
  r.max_abs = num(j, "max_abs");
  r.budget_ratio = num(j, "budget_ratio");
  auto worst = [&](const char* k, Worst& w) {
    auto x = j.find(k);
    if (!x || x->is_null()) return;
    x->expect_object();
    w.set = true;
    w.value = num(*x, "value");
    w.sample = x->whole("sample", 0, 0, most);
    w.output = x->string("output", "");
    w.gpu = static_cast<float>(std::strtod(x->string("gpu", "0").c_str(), nullptr));
    w.ref = std::strtod(x->string("reference", "0").c_str(), nullptr);
    w.budget = std::strtod(x->string("budget", "0").c_str(), nullptr);
    w.input = x->string("input", "");
  };
  worst("worst", r.worst_ratio);
  worst("worst_ulp", r.worst_ulp);
  worst("worst_abs", r.worst_abs);
  worst("first_nonfinite", r.first_nonfinite);
  return r;
}

}  // namespace shadebook::harness
