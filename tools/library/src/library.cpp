// tools/library/src/library.cpp: reading signatures, structs and contracts out of a library file
// (the declarations and the header as shadebook::syntax reads them).
#include "shadebook/library/library.hpp"

#include "shadebook/io/text.hpp"
#include "shadebook/syntax/syntax.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace shadebook::library {
namespace {

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      std::string t = trim(s.substr(start, i - start));
      if (!t.empty()) out.push_back(t);
      start = i + 1;
    }
  return out;
}

std::optional<double> parse_number(std::string_view s) {
  std::string t = trim(s);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str()) return std::nullopt;
  while (*end == 'f' || *end == 'F') ++end;
  if (*end != '\0') return std::nullopt;
  return v;
}

std::string joined(const std::vector<std::string_view>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i ? (i + 1 == words.size() ? " or " : ", ") : "") + std::string(words[i]);
  return s;
}

// The known key within two edits of `key` ("domian" -> "domain"), or "".
std::string_view nearest_key(std::string_view key) {
  std::string_view best;
  std::size_t best_d = 3;
  for (std::string_view k : header_keys())
    if (std::size_t d = io::edit_distance(key, k); d < best_d) best_d = d, best = k;
  return best;
}

// An error of `lf` at `line`: its diagnostic, and the same formatted ("file:line: error: ...").
void add_error(LibraryFile& lf, int line, std::string message) {
  lf.diagnostics.push_back({pp::Severity::error, lf.file, line, 0, std::move(message), {}, {}});
  std::string shown = pp::format(lf.diagnostics.back());
  if (!shown.empty() && shown.back() == '\n') shown.pop_back();
  lf.errors.push_back(std::move(shown));
}

Type type_or_struct(const std::string& name) {
  if (auto t = parse_type(name)) return *t;
  Type t;
  t.kind = Type::Kind::structure;
  t.name = name;
  return t;
}

}  // namespace

bool public_name(std::string_view n, std::string_view prefix) {
  const std::size_t k = prefix.size();
  if (n.size() < k + 1 || n.substr(0, k) != prefix || !(n[k] >= 'a' && n[k] <= 'z')) return false;
  return std::all_of(n.begin() + static_cast<std::ptrdiff_t>(k) + 1, n.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

const std::vector<std::string_view>& header_keys() {
  static const std::vector<std::string_view> keys = {"use",   "requires", "ref",     "mirror", "targets",
                                                     "domain", "edges",   "offdomain", "ops",  "summary",
                                                     "options", "macros",  "corrects"};
  return keys;
}

std::vector<pp::Target> parse_targets(std::string_view value, std::vector<std::string>* unknown) {
  std::vector<pp::Target> out;
  std::size_t p = 0;
  while (p < value.size()) {
    while (p < value.size() && !std::isalnum(static_cast<unsigned char>(value[p]))) ++p;
    std::size_t q = p;
    while (q < value.size() && std::isalnum(static_cast<unsigned char>(value[q]))) ++q;
    if (q > p) {
      if (auto t = pp::parse_target(value.substr(p, q - p))) out.push_back(*t);
      else if (unknown) unknown->emplace_back(value.substr(p, q - p));
    }
    p = q;
  }
  return out;
}

std::optional<Type> parse_type(std::string_view name) {
  Type t;
  t.name = std::string(name);
  if (name == "float") return t;
  if (name == "int") { t.scalar = Scalar::int_; return t; }
  if (name == "bool") { t.scalar = Scalar::bool_; return t; }
  if (name == "void") return t;
  if (name.size() == 4 && name.substr(0, 3) == "vec" && name[3] >= '2' && name[3] <= '4') {
    t.kind = Type::Kind::vec;
    t.n = name[3] - '0';
    return t;
  }
  if (name.size() == 5 && (name[0] == 'i' || name[0] == 'b') && name.substr(1, 3) == "vec" && name[4] >= '2' &&
      name[4] <= '4') {
    t.kind = Type::Kind::vec;
    t.scalar = name[0] == 'i' ? Scalar::int_ : Scalar::bool_;
    t.n = name[4] - '0';
    return t;
  }
  if (name.size() == 4 && name.substr(0, 3) == "mat" && name[3] >= '2' && name[3] <= '4') {
    t.kind = Type::Kind::mat;
    t.n = name[3] - '0';
    return t;
  }
  return std::nullopt;
}

int flat_size(const Type& t, const StructTable& structs) {
  switch (t.kind) {
    case Type::Kind::scalar: return t.name == "void" ? 0 : 1;
    case Type::Kind::vec: return t.n;
    case Type::Kind::mat: return t.n * t.n;
    case Type::Kind::structure: {
      auto it = structs.find(t.name);
      if (it == structs.end()) return -1;
      int n = 0;
      for (const auto& f : it->second.fields) {
        int k = flat_size(f.type, structs);
        if (k < 0) return -1;
        n += k;
      }
      return n;
    }
  }
  return -1;
}

void leaves(const Type& t, const std::string& path, int offset, const StructTable& structs, std::vector<Leaf>& out) {
  if (t.kind != Type::Kind::structure) {
    if (t.name != "void") out.push_back({path, t, offset, flat_size(t, structs)});
    return;
  }
  auto it = structs.find(t.name);
  if (it == structs.end()) return;
  for (const auto& f : it->second.fields) {
    leaves(f.type, path + "." + f.name, offset, structs, out);
    offset += flat_size(f.type, structs);
  }
}

std::string Signature::key() const {
  // Types only: GLSL overloads cannot differ by qualifiers alone.
  std::string k = name + "(";
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i) k += ",";
    k += params[i].type.name;
  }
  return k + ")";
}

std::string Signature::display() const {
  std::string k = ret.name + " " + name + "(";
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i) k += ", ";
    if (params[i].dir == Dir::out) k += "out ";
    if (params[i].dir == Dir::inout) k += "inout ";
    k += params[i].type.name + " " + params[i].name;
  }
  return k + ")";
}

std::optional<Spec> parse_spec(std::string_view text) {
  std::string s = trim(text);
  Spec sp;
  if (s == "unit") { sp.kind = Spec::Kind::unit; return sp; }
  if (s == "unitquat") { sp.kind = Spec::Kind::unitquat; return sp; }
  if (s == "rotation") { sp.kind = Spec::Kind::rotation; return sp; }
  if (s == "rigid") { sp.kind = Spec::Kind::rigid; return sp; }
  if (s == "any") { sp.kind = Spec::Kind::any; return sp; }
  if (s.size() >= 2 && s.front() == '[' && s.back() == ']') {
    auto parts = split(std::string_view(s).substr(1, s.size() - 2), ',');
    if (parts.size() != 2) return std::nullopt;
    auto lo = parse_number(parts[0]), hi = parse_number(parts[1]);
    if (!lo || !hi || *lo > *hi) return std::nullopt;
    sp.kind = Spec::Kind::range;
    sp.lo = *lo;
    sp.hi = *hi;
    return sp;
  }
  return std::nullopt;
}

LibraryFile parse_library_file(std::string_view text, const std::string& file, const Options& options) {
  LibraryFile lf;
  lf.file = file;
  auto error = [&](int line, const std::string& msg) { add_error(lf, line, msg); };

  // Structs and functions from the code, as shadebook::syntax reads its top-level declarations.
  const syntax::Unit unit = syntax::parse(text);
  for (const auto& d : unit.decls) {
    // "struct NAME { fields };" (no declarators after it)
    if (d.kind != syntax::DeclKind::structure || d.name.empty() || d.names.size() != 1) continue;
    StructDef sd;
    sd.name = d.name;
    for (const auto& f : d.fields)
      if (!f.type.empty() && !f.name.empty()) sd.fields.push_back({type_or_struct(f.type), f.name + f.array});
    lf.structs.push_back(std::move(sd));
  }

  for (const auto& d : unit.decls) {
    if (d.kind != syntax::DeclKind::function || !public_name(d.name, options.prefix)) continue;
    Function f;
    f.file = file;
    f.sig.name = d.name;
    f.sig.ret = type_or_struct(d.return_type);
    f.sig.line = d.line;
    for (const auto& p : d.params) {
      Param prm;
      std::string written;  // the parameter as written, for the error
      bool readable = !p.type.empty() && !p.name.empty();
      for (const auto& q : p.qualifiers) {
        written += q + " ";
        if (q == "out") prm.dir = Dir::out;
        else if (q == "inout") prm.dir = Dir::inout;
        else if (q != "in" && q != "const" && q != "highp" && q != "mediump" && q != "lowp") readable = false;
      }
      written += p.type + (p.name.empty() ? "" : " " + p.name) + p.array;
      if (!readable) {
        error(f.sig.line, "cannot read parameter '" + written + "' of " + f.sig.name);
        continue;
      }
      prm.type = type_or_struct(p.type);
      prm.name = p.name + p.array;
      f.sig.params.push_back(prm);
    }
    lf.functions.push_back(std::move(f));
  }

  // The contract, from the header's lines (shadebook::syntax reads the header).
  std::map<std::string, std::vector<pp::Target>> fn_targets;
  std::map<std::string, Contract> contracts;
  std::map<std::string, int> contract_line;  // each name's first contract line
  std::map<std::string, bool> has_ops;
  const syntax::Header header = syntax::header(text, unit.tokens);
  const std::string& prefix = options.prefix;
  for (const auto& line : header.entries) {
    const std::string& key = line.key;
    const int lineno = line.line;
    if (std::find(header_keys().begin(), header_keys().end(), key) == header_keys().end()) {
      std::string msg = "unknown header key '" + key + "'";
      if (auto near = nearest_key(key); !near.empty()) msg += "; did you mean '" + std::string(near) + "'? The";
      else msg += "; the";
      msg += " keys are " + joined(header_keys()) + " (docs/contract.md)";
      error(lineno, msg);
      continue;
    }
    if (key != "targets" && key != "summary" && key != "domain" && key != "edges" && key != "ops" && key != "offdomain")
      continue;
    const std::string& value = line.value;
    // "NAME: body" when NAME is a function of this library (the prefix).
    std::string fn_name, fn_body;
    bool per_fn = false;
    {
      std::size_t e = 0;
      while (e < value.size() && syntax::ident_char(value[e])) ++e;
      std::size_t c = e;
      while (c < value.size() && (value[c] == ' ' || value[c] == '\t')) ++c;
      if (e > prefix.size() && value.compare(0, prefix.size(), prefix) == 0 && c < value.size() && value[c] == ':') {
        per_fn = true;
        fn_name = value.substr(0, e);
        fn_body = trim(std::string_view(value).substr(c + 1));
      }
    }
    auto targets_of = [&](std::string_view v) {
      std::vector<std::string> unknown;
      std::vector<pp::Target> ts = parse_targets(v, &unknown);
      for (const auto& w : unknown)
        error(lineno, "unknown target '" + w + "'; the targets are gl110 gl120 gl330 gl450 es100 es300 vk450");
      return ts;
    };
    if (key == "targets") {
      if (per_fn) fn_targets[fn_name] = targets_of(fn_body);
      else lf.targets = targets_of(value);
      continue;
    }
    if (!per_fn) {
      // "offdomain:" without a function name is prose about the whole file; every other contract
      // key names its function.
      if (key != "offdomain") error(lineno, key + ": expected '" + prefix + "name: ...'");
      continue;
    }
    contract_line.emplace(fn_name, lineno);
    Contract& c = contracts[fn_name];
    const std::string& body = fn_body;
    if (key == "domain") {
      for (const auto& entry : split(body, ';')) {
        std::size_t sp = entry.find_first_of(" \t");
        if (sp == std::string::npos) {
          error(lineno, "domain entry '" + entry + "' has no spec; write 'PARAM [lo, hi]' (or unit, unitquat, rotation, rigid, any)");
          continue;
        }
        auto spec = parse_spec(entry.substr(sp + 1));
        if (!spec) { error(lineno, "domain entry '" + entry + "': expected [lo, hi], unit, unitquat, rotation, rigid or any"); continue; }
        c.domain[entry.substr(0, sp)] = *spec;
      }
    } else if (key == "edges") {
      for (const auto& entry : split(body, ';')) {
        auto eq = entry.find('=');
        if (eq == std::string::npos) { error(lineno, "edge '" + entry + "': expected PARAM = EXPR"); continue; }
        Edge e;
        e.text = entry;
        e.param = trim(std::string_view(entry).substr(0, eq));
        std::string rhs = trim(std::string_view(entry).substr(eq + 1));
        if (auto v = parse_number(rhs)) {
          e.kind = Edge::Kind::constant;
          e.value = *v;
        } else if (!rhs.empty() && rhs[0] == '-') {
          e.kind = Edge::Kind::negated;
          e.other = trim(std::string_view(rhs).substr(1));
        } else {
          e.kind = Edge::Kind::param;
          e.other = rhs;
        }
        c.edges.push_back(e);
      }
    } else if (key == "ops") {
      has_ops[fn_name] = true;
      static const std::regex op_re(R"(^(\w+)\s*(?:\(\s*([^)]*?)\s*\))?\s*(\d+)?$)");
      for (const auto& entry : split(body, ',')) {
        std::smatch om;
        if (!std::regex_match(entry, om, op_re)) { error(lineno, "op '" + entry + "': expected NAME COUNT"); continue; }
        Op op;
        op.name = om[1];
        op.arg = om[2];
        op.count = om[3].matched ? std::stoi(om[3]) : 1;
        if (!op_cost(op.name)) {
          error(lineno, "op '" + op.name + "' is not in the budget model; write one of " + joined(op_names()) +
                            " (docs/contract.md)");
          continue;
        }
        c.ops.push_back(op);
      }
    } else if (key == "offdomain") {
      c.offdomain = body;
    } else if (key == "summary") {
      c.summary = body;
    }
  }

  for (auto& f : lf.functions) {
    auto it = contracts.find(f.sig.name);
    if (it != contracts.end()) f.contract = it->second;
    auto ft = fn_targets.find(f.sig.name);
    f.contract.targets = ft != fn_targets.end() ? ft->second : lf.targets;
  }
  std::vector<std::string> told;  // each name once, at its first overload
  for (const auto& f : lf.functions) {
    if (has_ops.count(f.sig.name) || std::find(told.begin(), told.end(), f.sig.name) != told.end()) continue;
    told.push_back(f.sig.name);
    error(f.sig.line, f.sig.name + " has no ops line; write ' * ops: " + f.sig.name +
                          ": NAME COUNT, ...' with the operations its result is rounded by, e.g. 'mul 2, add 1'"
                          " (docs/contract.md)");
  }
  for (const auto& entry : contracts) {  // not a structured binding: clang 15 cannot capture one
    const std::string& name = entry.first;
    bool found = std::any_of(lf.functions.begin(), lf.functions.end(),
                             [&](const Function& f) { return f.sig.name == name; });
    if (!found) error(contract_line[name], "contract for '" + name + "', which the file does not define");
  }
  return lf;
}

std::vector<const Function*> Library::functions() const {
  std::vector<const Function*> out;
  for (const auto& f : files)
    for (const auto& fn : f.functions) out.push_back(&fn);
  return out;
}

std::vector<std::string> Library::errors() const {
  std::vector<std::string> out;
  for (const auto& f : files) out.insert(out.end(), f.errors.begin(), f.errors.end());
  return out;
}

Library scan_library(const std::string& root, const Options& options) {
  namespace fs = std::filesystem;
  Library lib;
  lib.root = root;
  std::vector<fs::path> paths;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == ".glsl") paths.push_back(it->path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    lib.files.push_back(parse_library_file(ss.str(), fs::relative(p, root).generic_string(), options));
  }
  for (const auto& f : lib.files)
    for (const auto& s : f.structs) lib.structs[s.name] = s;
  // An overload lives in one file: a second definition would make every caller that includes both
  // fail to compile, and leave the check unsure which one it ran.
  std::map<std::string, std::pair<const LibraryFile*, int>> first;
  for (auto& f : lib.files)
    for (const auto& fn : f.functions) {
      auto [it, fresh] = first.emplace(fn.sig.key(), std::make_pair(&f, fn.sig.line));
      if (fresh || it->second.first == &f) continue;
      const std::string where = it->second.first->file + ":" + std::to_string(it->second.second);
      add_error(f, fn.sig.line,
                fn.sig.key() + " is defined in " + where + " too; keep one definition (rename this overload, or "
                                                           "#include \"" + it->second.first->file + "\" instead)");
    }
  return lib;
}

}  // namespace shadebook::library
