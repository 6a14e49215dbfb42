// harness/src/kernel.cpp: reading signatures, structs and contracts out of a library file.
#include "shadebook/harness/kernel.hpp"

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

// Comments and preprocessor lines blanked (newlines kept, so offsets keep their line numbers).
std::string code_only(std::string_view text) {
  std::string s(text);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      std::size_t e = s.find("*/", i + 2);
      e = e == std::string::npos ? s.size() : e + 2;
      for (std::size_t j = i; j < e; ++j)
        if (s[j] != '\n') s[j] = ' ';
      i = e - 1;
    } else if (s[i] == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') s[i++] = ' ';
    }
  }
  std::size_t line_start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == '\n') {
      std::size_t j = line_start;
      while (j < i && (s[j] == ' ' || s[j] == '\t')) ++j;
      if (j < i && s[j] == '#') {  // a directive, with its continuation lines
        std::size_t k = line_start;
        for (; k < s.size(); ++k) {
          if (s[k] == '\n' && (k == 0 || s[k - 1] != '\\')) break;
          if (s[k] != '\n') s[k] = ' ';
        }
        i = k;
      }
      line_start = i + 1;
    }
  return s;
}

int line_of(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

bool is_public_name(const std::string& n) {
  static const std::regex re("sb_[a-z][A-Za-z0-9]*");
  return std::regex_match(n, re);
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

  // Structs and functions from the code.
  const std::string code = code_only(text);
  static const std::regex struct_re(R"(\bstruct\s+(\w+)\s*\{([^}]*)\}\s*;)");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), struct_re); it != std::sregex_iterator(); ++it) {
    StructDef sd;
    sd.name = (*it)[1];
    for (const auto& decl : split((*it)[2].str(), ';')) {
      std::vector<std::string> words;
      std::istringstream ws(decl);
      for (std::string w; ws >> w;) words.push_back(w);
      std::size_t i = 0;
      while (i < words.size() && (words[i] == "highp" || words[i] == "mediump" || words[i] == "lowp")) ++i;
      if (i + 1 >= words.size()) continue;
      Type t = type_or_struct(words[i]);
      std::string rest;
      for (std::size_t j = i + 1; j < words.size(); ++j) rest += words[j];
      for (const auto& n : split(rest, ',')) sd.fields.push_back({t, n});
    }
    lf.structs.push_back(std::move(sd));
  }

  static const std::regex fn_re(R"(\b(\w+)\s+(sb_\w+)\s*\(([^()]*)\)\s*\{)");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), fn_re); it != std::sregex_iterator(); ++it) {
    auto pos = static_cast<std::size_t>(it->position(0));
    int depth = 0;
    for (std::size_t i = 0; i < pos; ++i) depth += code[i] == '{' ? 1 : code[i] == '}' ? -1 : 0;
    if (depth != 0) continue;
    Function f;
    f.file = file;
    f.sig.name = (*it)[2];
    if (!is_public_name(f.sig.name)) continue;
    f.sig.ret = type_or_struct((*it)[1]);
    f.sig.line = line_of(code, pos);
    std::string params = trim((*it)[3].str());
    if (params != "void") {
      for (const auto& p : split(params, ',')) {
        std::vector<std::string> words;
        std::istringstream ws(p);
        for (std::string w; ws >> w;) words.push_back(w);
        Param prm;
        std::vector<std::string> rest;
        for (const auto& w : words) {
          if (w == "in" || w == "const" || w == "highp" || w == "mediump" || w == "lowp") continue;
          if (w == "out") { prm.dir = Dir::out; continue; }
          if (w == "inout") { prm.dir = Dir::inout; continue; }
          rest.push_back(w);
        }
        if (rest.size() != 2) {
          error(f.sig.line, "cannot read parameter '" + p + "' of " + f.sig.name);
          continue;
        }
        prm.type = type_or_struct(rest[0]);
        prm.name = rest[1];
        f.sig.params.push_back(prm);
      }
    }
    lf.functions.push_back(std::move(f));
  }

  // The contract, from the header lines.
  static const std::regex key_re(R"(^\s*(?:/\*+|\*|//)?\s*(targets|summary|domain|edges|ops|offdomain)\s*:\s*(.*?)\s*(?:\*/)?\s*$)");
  static const std::regex fn_prefix(R"(^(sb_\w+)\s*:\s*(.*)$)");
  std::map<std::string, std::vector<pp::Target>> fn_targets;
  std::map<std::string, Contract> contracts;
  std::istringstream lines{std::string(text)};
  int lineno = 0;
  for (std::string line; std::getline(lines, line);) {
    ++lineno;
    std::smatch m;
    if (!std::regex_match(line, m, key_re)) continue;
    const std::string key = m[1], value = m[2];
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
