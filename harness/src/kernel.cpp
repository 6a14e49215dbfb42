// harness/src/kernel.cpp: reading signatures, structs and contracts out of a library file (the
// declarations and the header as shadebook::syntax reads them).
#include "shadebook/harness/kernel.hpp"

#include "shadebook/syntax/syntax.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace shadebook::harness {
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

// sb_lowerCamel: a public function ("sb_<family>_<helper>" is a private helper).
bool is_public_name(const std::string& n) {
  if (n.size() < 4 || n.compare(0, 3, "sb_") != 0 || !(n[3] >= 'a' && n[3] <= 'z')) return false;
  return std::all_of(n.begin() + 4, n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

Type type_or_struct(const std::string& name) {
  if (auto t = parse_type(name)) return *t;
  Type t;
  t.kind = Type::Kind::structure;
  t.name = name;
  return t;
}

}  // namespace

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

LibraryFile parse_library_file(std::string_view text, const std::string& file) {
  LibraryFile lf;
  lf.file = file;
  auto error = [&](int line, const std::string& msg) {
    lf.errors.push_back(file + ":" + std::to_string(line) + ": error: " + msg);
  };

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
    if (d.kind != syntax::DeclKind::function || !is_public_name(d.name)) continue;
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
  static const std::regex fn_prefix(R"(^(sb_\w+)\s*:\s*(.*)$)");
  std::map<std::string, std::vector<pp::Target>> fn_targets;
  std::map<std::string, Contract> contracts;
  const syntax::Header header = syntax::header(text, unit.tokens);
  for (const auto& line : header.entries) {
    const std::string& key = line.key;
    if (key != "targets" && key != "summary" && key != "domain" && key != "edges" && key != "ops" && key != "offdomain")
      continue;
    const int lineno = line.line;
    const std::string& value = line.value;
    std::smatch fm;
    bool per_fn = std::regex_match(value, fm, fn_prefix);
    auto parse_targets = [&](const std::string& v) {
      std::vector<pp::Target> ts;
      std::istringstream ws(v);
      for (std::string w; ws >> w;) {
        if (auto t = pp::parse_target(w)) ts.push_back(*t);
        else error(lineno, "unknown target '" + w + "'");
      }
      return ts;
    };
    if (key == "targets") {
      if (per_fn) fn_targets[fm[1]] = parse_targets(fm[2]);
      else lf.targets = parse_targets(value);
      continue;
    }
    if (!per_fn) {
      // "ops:" without a function name is the STYLE header's prose use ("use:"-like lines); only
      // the per-function form is part of the grammar.
      if (key != "offdomain") error(lineno, key + ": expected 'sb_name: ...'");
      continue;
    }
    Contract& c = contracts[fm[1]];
    const std::string body = fm[2];
    if (key == "domain") {
      for (const auto& entry : split(body, ';')) {
        std::size_t sp = entry.find_first_of(" \t");
        if (sp == std::string::npos) { error(lineno, "domain entry '" + entry + "' has no spec"); continue; }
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
      static const std::regex op_re(R"(^(\w+)\s*(?:\(\s*([^)]*?)\s*\))?\s*(\d+)?$)");
      for (const auto& entry : split(body, ',')) {
        std::smatch om;
        if (!std::regex_match(entry, om, op_re)) { error(lineno, "op '" + entry + "': expected NAME COUNT"); continue; }
        Op op;
        op.name = om[1];
        op.arg = om[2];
        op.count = om[3].matched ? std::stoi(om[3]) : 1;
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
  for (const auto& entry : contracts) {  // not a structured binding: clang 15 cannot capture one
    const std::string& name = entry.first;
    bool found = std::any_of(lf.functions.begin(), lf.functions.end(),
                             [&](const Function& f) { return f.sig.name == name; });
    if (!found) error(0, "contract for '" + name + "', which the file does not define");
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

Library scan_library(const std::string& root) {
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
    lib.files.push_back(parse_library_file(ss.str(), fs::relative(p, root).generic_string()));
  }
  for (const auto& f : lib.files)
    for (const auto& s : f.structs) lib.structs[s.name] = s;
  return lib;
}

}  // namespace shadebook::harness
