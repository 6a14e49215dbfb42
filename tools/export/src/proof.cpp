// The proof record: what `shadebook check --export` measured for exactly which text, and the
// banner's proof lines read from it. A function's proof holds only where the record's hash of its
// export (alone, before renaming, per target) is the hash of its export now.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "internal.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/json_input.hpp"
#include "shadebook/io/known_deviations.hpp"

namespace shadebook::exporter {

using nlohmann::json;

std::string text_hash(std::string_view text) { return "fnv1a64:" + fnv1a64(text); }

Export export_function(const Library& lib, const LibraryFunction& fn, pp::Target target,
                       const std::optional<std::string>& prefix, bool version_line, bool banner) {
  Options o;
  o.roots = {fn.signature};
  o.target = target;
  o.version_line = version_line;
  o.prefix = prefix;
  o.banner = banner;
  o.proof = banner ? "" : "-";
  if (!banner) {
    Oracle oracle(lib);
    Export e = select_only(lib, o, oracle);
    if (e.ok) {
      e.text = backend(o.language)->render(e.selection, o, e.diagnostics);
      e.ok = e.diagnostics.empty();
    }
    return e;
  }
  return run(lib, o);
}

std::string closure_hash(const Library& lib, const LibraryFunction& fn, pp::Target target, Oracle& oracle) {
  if (auto recorded = oracle.recorded_closure(fn, target)) return *recorded;
  Options o;
  o.roots = {fn.signature};
  o.target = target;
  o.proof = "-";
  Export e = select_only(lib, o, oracle);
  if (!e.ok) return "";
  return text_hash(e.selection.closure_text());
}

std::string closure_hash(const Library& lib, const LibraryFunction& fn, pp::Target target) {
  Oracle oracle(lib);
  return closure_hash(lib, fn, target, oracle);
}

// The record is JSON, one function a line (it is kept in git: a regenerated record diffs by
// function): each cell "CONFIG TARGET STAGE STATUS RATIO", the contexts' GL versions apart.
std::string proof_to_json(const ProofRecord& r) {
  std::map<std::string, std::string> versions;  // "CONFIG TARGET" -> GL version
  std::string fns;
  for (const auto& f : r.functions) {
    json cells = json::array();
    for (const auto& c : f.cells) {
      if (c.status == "unsupported") continue;
      char ratio[32];
      std::snprintf(ratio, sizeof ratio, "%.4g", c.budget_ratio);
      cells.push_back(c.config + " " + c.target + " " + c.stage + " " + c.status + " " + ratio);
      if (!c.gl_version.empty()) versions[c.config + " " + c.target] = c.gl_version;
    }
    json one{{"key", f.key}, {"hashes", f.hashes}, {"cells", cells}};
    fns += (fns.empty() ? "\n  " : ",\n  ") + one.dump();
  }
  std::string out = "{\n";
  out += " \"shadebook\": " + json(r.shadebook).dump() + ",\n";
  out += " \"command\": " + json(r.command).dump() + ",\n";
  out += " \"seed\": " + std::to_string(r.seed) + ",\n";
  out += " \"samples\": " + std::to_string(r.samples) + ",\n";
  out += " \"prefix\": " + json(r.prefix).dump() + ",\n";
  out += " \"gl_versions\": " + json(versions).dump() + ",\n";
  out += " \"functions\": [" + fns + "\n ]\n}\n";
  return out;
}

std::string shipped_proof(const std::string& glsl_root) {
  for (const char* rel : {"/../harness/export_proof.json", "/../export_proof.json"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(glsl_root + rel, ec))
      return std::filesystem::weakly_canonical(glsl_root + rel, ec).string();
  }
  return "";
}

std::vector<std::string> stale_proofs(const Library& lib, const ProofRecord& r) {
  Oracle oracle(lib);
  std::map<std::string, const ProofFunction*> by_key;
  for (const auto& f : r.functions) by_key[f.key] = &f;
  std::vector<std::string> out;
  for (const auto& fn : lib.functions()) {
    if (!fn.is_public) continue;
    const std::string key = fn.file->name + "|" + fn.signature;
    auto it = by_key.find(key);
    for (pp::Target t : fn.targets.empty() ? std::vector<pp::Target>(std::begin(pp::all_targets), std::end(pp::all_targets)) : fn.targets) {
      const std::string now = closure_hash(lib, fn, t, oracle);
      const std::string tn(pp::target_name(t));
      if (it == by_key.end()) {
        out.push_back(key + " " + tn + ": not in the record (its export is " + now + ")");
        continue;
      }
      auto h = it->second->hashes.find(tn);
      if (h == it->second->hashes.end()) out.push_back(key + " " + tn + ": the record has no text for this target");
      else if (h->second != now) out.push_back(key + " " + tn + ": the record proves " + h->second + ", the export is now " + now);
    }
  }
  return out;
}

namespace {

// The sets below hold views of the cells' own strings: a banner summarises a few hundred cells.
// "Mesa 22.3.6" of every cell's version string ("Vulkan 1.3.230 (llvmpipe, Mesa 22.3.6 (LLVM
// 15.0.6))" too: the version word alone, not what follows it).
std::string mesa_of(const std::vector<const ProofCell*>& cells) {
  std::set<std::string_view> versions;
  for (const auto* c : cells) {
    std::size_t m = c->gl_version.find("Mesa ");
    if (m == std::string::npos) continue;
    std::size_t e = c->gl_version.find_first_of(" ,;()", m + 5);
    versions.insert(std::string_view(c->gl_version).substr(m, e == std::string::npos ? std::string::npos : e - m));
  }
  std::string s;
  for (const auto& v : versions) s.append(s.empty() ? "" : ", ").append(v);
  return s;
}

std::string ratio(double r) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", r);
  return b;
}

// How many times its budget a cell's error is, for a known deviation ("27170 times its budget").
std::string times(double r) {
  char b[32];
  std::snprintf(b, sizeof b, r >= 100 ? "%.0f" : "%.1f", r);
  return b;
}

// "passed in 54 of 54 cells (gl110 ... x frag vert comp on egl/llvmpipe ...), worst 0.42 of its
// error budget (egl/softpipe es100 frag)"; a known driver deviation says so, with its reason from
// the known deviations list; the brief form for the short banner, and a line per cell.
void summarise(const std::vector<const ProofCell*>& cells, const ProofRecord& r, const std::string& key,
               const std::vector<io::KnownDeviation>& known, Proof& p) {
  std::size_t pass = 0, measured = 0, deviations = 0, problems = 0;
  const ProofCell* worst = nullptr;
  std::set<std::string_view> configs, stages, targets;
  std::vector<std::string> other;
  for (const auto* c : cells) {
    const std::string cell = c->config + " " + c->target + " " + c->stage;
    if (c->status == "unsupported") {
      p.cells.push_back(cell + ": unsupported there");
      continue;
    }
    ++measured;
    configs.insert(c->config);
    stages.insert(c->stage);
    targets.insert(c->target);
    if (c->status == "pass") {
      ++pass;
      if (!worst || c->budget_ratio > worst->budget_ratio) worst = c;
      p.cells.push_back(cell + ": passed, " + ratio(c->budget_ratio) + " of its error budget");
    } else if (c->status == "known") {
      ++deviations;
      std::string why = io::known_reason(known, c->config, c->target, c->stage, key);
      std::string v = "a known driver deviation on " + cell + " (" + times(c->budget_ratio) + " times its budget: " +
                      (why.empty() ? "listed in shadebook's known_deviations.txt" : why) + "), not a fault of this code";
      other.push_back(v);
      p.cells.push_back(cell + ": " + v);
    } else {
      ++problems;
      std::string v = c->status + " on " + cell + (c->status == "error" ? "" : " (" + ratio(c->budget_ratio) + " of the budget)");
      other.push_back(v);
      p.cells.push_back(cell + ": " + c->status + (c->status == "error" ? "" : ", " + ratio(c->budget_ratio) + " of its error budget"));
    }
  }
  auto join = [](const std::set<std::string_view>& s) {
    std::string o;
    for (const auto& x : s) o.append(o.empty() ? "" : " ").append(x);
    return o;
  };
  auto in_order = [](const std::set<std::string_view>& s, std::initializer_list<std::string_view> order) {
    std::string o;
    for (auto x : order)
      if (s.count(x)) o.append(o.empty() ? "" : " ").append(x);
    return o;
  };
  std::string s = "passed in " + std::to_string(pass) + " of " + std::to_string(measured) + " cells (" +
                  in_order(targets, {"gl110", "gl120", "gl330", "gl450", "es100", "es300", "vk450"}) + " x " +
                  in_order(stages, {"frag", "vert", "comp"}) + " on " + join(configs) + ")";
  if (worst) s += ", worst " + ratio(worst->budget_ratio) + " of its error budget (" + worst->config + " " + worst->target + " " + worst->stage + ")";
  for (const auto& o : other) s += "; " + o;
  s += "; seed " + std::to_string(r.seed) + ", " + std::to_string(r.samples) + " random samples";
  if (std::string m = mesa_of(cells); !m.empty()) s += ", " + m;
  p.summary = s;
  std::string b = worst ? "worst " + ratio(worst->budget_ratio) + " of its error budget, " : std::string();
  b += "passed in " + std::to_string(pass) + " of " + std::to_string(measured) + " cells";
  if (deviations) b += "; " + std::to_string(deviations) + " known driver deviation" + (deviations == 1 ? "" : "s") + " (not this code's)";
  if (problems) b += "; " + std::to_string(problems) + " failed or in error";
  p.brief = b;
}

}  // namespace

void read_proofs(const Library& lib, const Options& o, Selection& s, Oracle& oracle) {
  std::optional<ProofRecord> record;
  std::string path = o.proof.empty() ? shipped_proof(lib.root()) : o.proof == "-" ? "" : o.proof;
  if (!path.empty()) {
    std::string err;
    std::vector<std::string> keys;
    for (const LibraryFunction* fn : s.functions)
      if (fn->is_public) keys.push_back(fn->file->name + "|" + fn->signature);
    record = proof_for(path, keys, &err);
    if (record) {
      s.proof_record_file = path;
      // The shipped record by its place beside the library; one the user gave as given.
      const std::string parent = std::filesystem::path(lib.root()).parent_path().string() + "/";
      s.proof_record = o.proof.empty() && path.compare(0, parent.size(), parent) == 0
                           ? "shadebook's " + path.substr(parent.size())
                           : path;
    }
  }
  // The known driver deviations shipped beside the library: why a known cell is known.
  std::vector<io::KnownDeviation> known;
  if (record)
    if (const std::string kf = io::shipped_known_deviations(lib.root()); !kf.empty()) {
      std::string text;
      if (io::read_file(kf, text, io::limits::text).empty()) known = io::parse_known_deviations(text);
    }
  for (const LibraryFunction* fn : s.functions) {
    if (!fn->is_public) continue;
    Proof p;
    p.function = fn->signature;
    const std::string key = fn->file->name + "|" + fn->signature;
    const ProofFunction* pf = nullptr;
    if (record)
      for (const auto& f : record->functions)
        if (f.key == key) pf = &f;
    if (!record) {
      p.why_not = path.empty() ? "no proof record" : "the proof record '" + path + "' cannot be read";
    } else if (!pf) {
      p.why_not = "not in the proof record";
    } else {
      std::vector<const ProofCell*> cells;
      std::vector<std::string> stale;
      for (pp::Target t : s.targets) {
        const std::string tn(pp::target_name(t));
        auto h = pf->hashes.find(tn);
        if (h == pf->hashes.end() || h->second != closure_hash(lib, *fn, t, oracle)) {
          stale.push_back(tn);
          continue;
        }
        for (const auto& c : pf->cells)
          if (c.target == tn) cells.push_back(&c);
      }
      if (!cells.empty()) {
        p.measured = true;
        summarise(cells, *record, fn->signature, known, p);
        if (!stale.empty()) {
          std::string st;
          for (const auto& x : stale) st += (st.empty() ? "" : " ") + x;
          p.summary += "; not measured for " + st + " (the record proves another text)";
          p.brief += "; not measured for " + st;
        }
      } else {
        p.why_not = "the record proves another text (regenerate it: shadebook check --export --proof-out)";
      }
    }
    s.proofs.push_back(std::move(p));
  }
}

}  // namespace shadebook::exporter
