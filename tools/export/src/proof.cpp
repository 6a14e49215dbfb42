// The proof record: what `shadebook check --export` measured for exactly which text, and the
// banner's proof lines read from it. A function's proof holds only where the record's hash of its
// export (alone, before renaming, per target) is the hash of its export now.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "internal.hpp"
#include "shadebook/io/atomic_file.hpp"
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

namespace {

// One cell, "CONFIG TARGET STAGE STATUS RATIO", with its context's GL version from the record's
// header (`versions`: "CONFIG TARGET" -> version); false when it is not one.
bool parse_cell(std::string_view c, const std::map<std::string, std::string>& versions, ProofCell& pc) {
  std::string* fields[] = {&pc.config, &pc.target, &pc.stage, &pc.status};
  std::size_t i = 0;
  for (std::string* f : fields) {
    const std::size_t sp = c.find(' ', i);
    if (sp == std::string_view::npos || sp == i) return false;
    f->assign(c.substr(i, sp - i));
    i = sp + 1;
  }
  const std::string ratio(c.substr(i));
  char* end = nullptr;
  pc.budget_ratio = std::strtod(ratio.c_str(), &end);
  if (ratio.empty() || end == nullptr || *end != '\0') return false;
  if (auto v = versions.find(pc.config + " " + pc.target); v != versions.end()) pc.gl_version = v->second;
  return true;
}

// The record's fields but its functions.
void read_header(const json& j, ProofRecord& r, std::map<std::string, std::string>& versions) {
  r.shadebook = j.value("shadebook", "");
  r.command = j.value("command", "");
  r.seed = j.value("seed", std::uint64_t{0});
  r.samples = j.value("samples", std::size_t{0});
  r.prefix = j.value("prefix", "");
  if (j.contains("gl_versions") && j["gl_versions"].is_object())
    for (auto it = j["gl_versions"].begin(); it != j["gl_versions"].end(); ++it)
      if (it.value().is_string()) versions[it.key()] = it.value().get<std::string>();
}

bool read_function(const json& f, const std::map<std::string, std::string>& versions, ProofFunction& pf) {
  if (!f.is_object()) return false;
  pf.key = f.value("key", "");
  if (f.contains("hashes") && f["hashes"].is_object())
    for (auto it = f["hashes"].begin(); it != f["hashes"].end(); ++it)
      if (it.value().is_string()) pf.hashes[it.key()] = it.value().get<std::string>();
  if (f.contains("cells") && f["cells"].is_array())
    for (const auto& c : f["cells"]) {
      ProofCell pc;
      if (c.is_string() && parse_cell(c.get_ref<const std::string&>(), versions, pc)) pf.cells.push_back(std::move(pc));
    }
  return true;
}

// A cursor over JSON as proof_to_json writes it, for the banner's reading of a record without a
// JSON parser (nlohmann's DOM takes a sixth of a millisecond a function's line here, where one
// function's export costs a few): strings without an escape, a control character or a byte outside
// ASCII, and unsigned integers. Anything else is false, and the caller reads the text as JSON.
struct Plain {
  std::string_view l;
  bool take(std::string_view lit) {
    if (l.substr(0, lit.size()) != lit) return false;
    l.remove_prefix(lit.size());
    return true;
  }
  bool str(std::string_view& out) {
    if (l.empty() || l[0] != '"') return false;
    std::size_t e = 1;
    for (; e < l.size() && l[e] != '"'; ++e) {
      const auto c = static_cast<unsigned char>(l[e]);
      if (c == '\\' || c < 0x20 || c >= 0x80) return false;
    }
    if (e == l.size()) return false;
    out = l.substr(1, e - 1);
    l.remove_prefix(e + 1);
    return true;
  }
  bool number(std::uint64_t& out) {
    std::size_t e = 0;
    out = 0;
    for (; e < l.size() && l[e] >= '0' && l[e] <= '9' && e < 19; ++e) out = out * 10 + static_cast<std::uint64_t>(l[e] - '0');
    if (e == 0 || (e < l.size() && l[e] >= '0' && l[e] <= '9')) return false;
    l.remove_prefix(e);
    return true;
  }
};

// The record's header lines as proof_to_json writes them, one field a line:
//   {
//    "shadebook": "...", "command": "...", "seed": N, "samples": N, "prefix": "...",
//    "gl_versions": {"CONFIG TARGET":"VERSION",...},
bool read_header_lines(std::string_view head, ProofRecord& r, std::map<std::string, std::string>& versions) {
  ProofRecord got;
  std::map<std::string, std::string> vs;
  bool first = true;
  for (std::size_t b = 0; b < head.size();) {
    std::size_t e = std::min(head.find('\n', b), head.size());
    std::string_view line = head.substr(b, e - b);
    b = e + 1;
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.remove_suffix(1);
    if (first) {
      if (line != "{") return false;
      first = false;
      continue;
    }
    while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
    if (line.empty()) continue;
    if (line.back() != ',') return false;
    line.remove_suffix(1);
    Plain p{line};
    std::string_view key, text;
    std::uint64_t n = 0;
    if (!p.str(key) || !p.take(": ")) return false;
    if (key == "shadebook" || key == "command" || key == "prefix") {
      if (!p.str(text)) return false;
      (key == "shadebook" ? got.shadebook : key == "command" ? got.command : got.prefix) = std::string(text);
    } else if (key == "seed" || key == "samples") {
      if (!p.number(n)) return false;
      if (key == "seed") got.seed = n;
      else got.samples = static_cast<std::size_t>(n);
    } else if (key == "gl_versions") {
      if (!p.take("{")) return false;
      if (!p.take("}")) {
        do {
          std::string_view k, v;
          if (!p.str(k) || !p.take(":") || !p.str(v)) return false;
          vs[std::string(k)] = std::string(v);
        } while (p.take(","));
        if (!p.take("}")) return false;
      }
    } else {
      return false;
    }
    if (!p.l.empty()) return false;
  }
  if (first) return false;
  r.shadebook = std::move(got.shadebook);
  r.command = std::move(got.command);
  r.seed = got.seed;
  r.samples = got.samples;
  r.prefix = std::move(got.prefix);
  versions = std::move(vs);
  return true;
}

// A function's line as proof_to_json writes it:
//   {"cells":["CELL",...],"hashes":{"TARGET":"HASH",...},"key":"KEY"}
bool read_function_line(std::string_view l, const std::map<std::string, std::string>& versions, ProofFunction& pf) {
  Plain p{l};
  ProofFunction f;
  if (!p.take("{\"cells\":[")) return false;
  // As many cells as there are strings before "hashes" (growing the vector would copy them all).
  std::size_t quotes = 0;
  for (std::size_t k = 0, end = std::min(p.l.find("],\"hashes\""), p.l.size()); k < end; ++k) quotes += p.l[k] == '"';
  f.cells.reserve(quotes / 2);
  if (!p.take("]")) {
    do {
      std::string_view c;
      ProofCell pc;
      if (!p.str(c)) return false;
      if (parse_cell(c, versions, pc)) f.cells.push_back(std::move(pc));
    } while (p.take(","));
    if (!p.take("]")) return false;
  }
  if (!p.take(",\"hashes\":{")) return false;
  if (!p.take("}")) {
    do {
      std::string_view k, v;
      if (!p.str(k) || !p.take(":") || !p.str(v)) return false;
      f.hashes[std::string(k)] = std::string(v);
    } while (p.take(","));
    if (!p.take("}")) return false;
  }
  std::string_view key;
  if (!p.take(",\"key\":") || !p.str(key) || !p.take("}") || !p.l.empty()) return false;
  f.key = std::string(key);
  pf = std::move(f);
  return true;
}

}  // namespace

std::optional<ProofRecord> proof_from_json(const std::string& text, std::string* error) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("functions") || !j["functions"].is_array()) {
    if (error) *error = "not a proof record (shadebook check --export --proof-out writes one)";
    return std::nullopt;
  }
  ProofRecord r;
  std::map<std::string, std::string> versions;
  read_header(j, r, versions);
  for (const auto& f : j["functions"]) {
    ProofFunction pf;
    if (read_function(f, versions, pf)) r.functions.push_back(std::move(pf));
  }
  return r;
}

// The record proof_to_json writes has one function a line, each ending with its key, so the file
// is read in pieces, the header and the keys' lines kept and parsed (a few of a hundred lines, and
// no copy of the whole: the record is a quarter of a megabyte, and pages cost more than reading
// here); a record in any other layout, or one where a key is not found that way, is read and
// parsed whole.
std::optional<ProofRecord> proof_for(const std::string& path, const std::vector<std::string>& keys, std::string* error) {
  auto whole = [&]() -> std::optional<ProofRecord> {
    std::string text;
    if (std::string e = io::read_file(path, text); !e.empty()) {
      if (error) *error = e;
      return std::nullopt;
    }
    auto r = proof_from_json(text, error);
    if (r) {
      std::vector<ProofFunction> kept;
      for (const auto& k : keys)
        for (auto& f : r->functions)
          if (f.key == k) {
            kept.push_back(std::move(f));
            break;
          }
      r->functions = std::move(kept);
    }
    return r;
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return whole();
  // Each key's line is the one that ends `"key":"<key>"}` (then a comma, but for the last).
  std::vector<std::string> endings, lines(keys.size());
  for (const auto& key : keys) endings.push_back("\"key\":" + json(key).dump() + "}");
  std::string head, carry, buf(65536, '\0');
  bool in_functions = false;
  std::size_t found = 0;
  auto line = [&](std::string_view l) {
    if (!in_functions) {
      if (l == " \"functions\": [") in_functions = true;
      else head.append(l).append("\n");
      return;
    }
    while (!l.empty() && (l.back() == ',' || l.back() == ' ' || l.back() == '\r')) l.remove_suffix(1);
    while (!l.empty() && l.front() == ' ') l.remove_prefix(1);
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (lines[k].empty() && l.size() >= endings[k].size() &&
          l.compare(l.size() - endings[k].size(), endings[k].size(), endings[k]) == 0) {
        lines[k] = std::string(l);
        ++found;
      }
  };
  bool failed = false;
  while (!(in_functions && found == keys.size())) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed = n < 0;
      if (n == 0 && !carry.empty()) line(carry);
      break;
    }
    std::string_view chunk(buf.data(), static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = chunk.find('\n')) != std::string_view::npos; chunk.remove_prefix(nl + 1)) {
      if (carry.empty()) {
        line(chunk.substr(0, nl));
      } else {
        carry.append(chunk.substr(0, nl));
        line(carry);
        carry.clear();
      }
    }
    carry.append(chunk);
  }
  ::close(fd);
  if (failed || !in_functions || found < keys.size()) return whole();
  ProofRecord r;
  std::map<std::string, std::string> versions;
  if (!read_header_lines(head, r, versions)) {
    json h = json::parse(head + "\"functions\": []}", nullptr, false);
    if (h.is_discarded() || !h.is_object()) return whole();
    read_header(h, r, versions);
  }
  for (std::size_t k = 0; k < keys.size(); ++k) {
    ProofFunction pf;
    if (!read_function_line(lines[k], versions, pf)) {
      json f = json::parse(lines[k], nullptr, false);
      if (f.is_discarded() || !read_function(f, versions, pf)) return whole();
    }
    if (pf.key != keys[k]) return whole();
    r.functions.push_back(std::move(pf));
  }
  return r;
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
      if (io::read_file(kf, text).empty()) known = io::parse_known_deviations(text);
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
