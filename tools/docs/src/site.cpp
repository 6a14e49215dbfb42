// tools/docs/src/site.cpp: the pages of the reference site.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "code.hpp"
#include "shadebook/docs/docs.hpp"
#include "shadebook/docs/highlight.hpp"
#include "shadebook/docs/tex.hpp"
#include "shadebook/harness/report.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/file_set.hpp"
#include "shadebook/io/text.hpp"
#include "site_assets.hpp"

namespace shadebook::docs {
namespace {

namespace fs = std::filesystem;
using harness::Function;
using harness::LibraryFile;

std::string esc(std::string_view s) { return io::markup_escape(s); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

// "sb_lerp(vec3,vec3,float)" -> "sb_lerp-vec3-vec3-float": an id without punctuation.
std::string overload_id(const std::string& key) {
  std::string id;
  for (char c : key) {
    if (c == '(' || c == ',') id += '-';
    else if (c != ')') id += c;
  }
  if (!id.empty() && id.back() == '-') id.pop_back();
  return id;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// ---- a family file's header ---------------------------------------------------------------------

struct Header {
  std::string description;                              // after "shadebook/x/y.glsl: "
  std::vector<std::pair<std::string, std::string>> keys;  // in order, continuation lines joined
  std::string prose;                                    // the paragraphs after the keys
  std::vector<std::string> values(const std::string& key) const {
    std::vector<std::string> v;
    for (const auto& [k, val] : keys)
      if (k == key) v.push_back(val);
    return v;
  }
  std::string value(const std::string& key) const {
    auto v = values(key);
    return v.empty() ? std::string() : v.front();
  }
};

Header parse_header(std::string_view text) {
  Header h;
  const std::size_t end = text.find("*/");
  if (text.substr(0, 2) != "/*" || end == std::string_view::npos) return h;
  std::istringstream lines{std::string(text.substr(2, end - 2))};
  static const std::regex key_re(R"(^\s*\*?\s*([a-z]+):\s+(.*)$)");
  bool first = true, in_prose = false;
  for (std::string l; std::getline(lines, l);) {
    if (first) {
      first = false;
      const std::size_t colon = l.find(": ");
      h.description = trim(colon == std::string::npos ? l : l.substr(colon + 2));
      continue;
    }
    std::string body = l;
    const std::size_t star = body.find('*');
    if (star != std::string::npos && trim(body.substr(0, star)).empty()) body = body.substr(star + 1);
    std::smatch m;
    if (!in_prose && std::regex_match(l, m, key_re)) {
      h.keys.emplace_back(m[1], trim(m[2].str()));
      continue;
    }
    if (trim(body).empty()) {
      if (!h.keys.empty()) in_prose = true;
      if (!h.prose.empty()) h.prose += "\n";
      continue;
    }
    if (!in_prose && !h.keys.empty() && body.size() > 1 && body[0] == ' ' && body[1] == ' ') {
      h.keys.back().second += " " + trim(body);  // a continuation line
      continue;
    }
    in_prose = true;
    h.prose += (body.size() && body[0] == ' ' ? body.substr(1) : body) + "\n";
  }
  h.prose = trim(h.prose);
  return h;
}

// ---- the site's model ---------------------------------------------------------------------------

struct Entry {  // one public name on a family page: its overloads, or a use: line the harness does not run
  std::string name;
  std::vector<const Function*> overloads;
  std::string summary;
  std::string use_text;  // an entry point only the header's use: lines declare
};

struct Family {
  const LibraryFile* file = nullptr;
  std::string area, stem, page;  // "interpolation", "smoothstep", "interpolation/smoothstep.html"
  std::string text, mirror_path, mirror_text;
  Header header;
  std::vector<Entry> entries;
  std::vector<std::string> structs;
  std::vector<Chunk> chunks, mirror_chunks;
};

struct Area {
  std::string name;
  std::string description;  // the bundle file's header
  std::string bundle;       // "shadebook/interpolation.glsl"
  std::vector<Family*> families;
};

class Builder {
 public:
  explicit Builder(const SiteInputs& in) : in_(in) {}
  Site build();

 private:
  const SiteInputs& in_;
  Site site_;
  std::vector<Family> families_;
  std::vector<Area> areas_;
  std::map<std::string, std::string> anchor_;  // public name or struct -> "area/family.html#name"
  std::map<std::string, std::string> family_page_;  // "shadebook/common/safe.glsl" -> "common/safe.html"

  void warn(const std::string& w) { site_.warnings.push_back(w); }
  void model();
  std::string page(const std::string& title, const std::string& prefix, const std::string& crumbs, const std::string& body,
                   bool index = false) const;
  std::string link_from(const std::string& from_page, const std::string& target) const;
  std::string code(std::string_view text, Language lang, const std::string& from_page) const;
  std::string index_page();
  std::string corrections_page();
  std::string notes_page();
  std::string family_page(const Family& f);
  std::string entry_section(const Family& f, const Entry& e);
  std::string precision(const Function& fn, const std::string& from_page);
  std::string formula(const Entry& e);
  // One of the notes' equations, typeset (its TeX where it cannot be: a warning says so).
  std::string equation(const std::string& number, const std::string& tex, bool warn_errors_only_once);
  std::set<std::string> equation_warned_;
  std::string contract(const Entry& e);
  std::string copy_ready(const Family& f, const Entry& e);
  std::string reports_section() const;
};

std::string Builder::link_from(const std::string& from_page, const std::string& target) const {
  // Both are paths inside the site ("interpolation/lerp.html", "common/safe.html#sb_safePow").
  const std::size_t hash = target.find('#');
  const std::string path = target.substr(0, hash), frag = hash == std::string::npos ? "" : target.substr(hash);
  if (path == from_page) return frag.empty() ? "#" : frag;
  const std::size_t depth = static_cast<std::size_t>(std::count(from_page.begin(), from_page.end(), '/'));
  std::string up;
  for (std::size_t i = 0; i < depth; ++i) up += "../";
  return up + target;
}

std::string Builder::code(std::string_view text, Language lang, const std::string& from_page) const {
  return highlight(text, lang, [&](std::string_view token) -> std::string {
    if (lang != Language::glsl) return {};
    auto a = anchor_.find(std::string(token));
    if (a != anchor_.end()) return link_from(from_page, a->second);
    auto p = family_page_.find(std::string(token));
    if (p != family_page_.end()) return link_from(from_page, p->second);
    return {};
  });
}

void Builder::model() {
  const harness::Library& lib = *in_.library;
  static const std::regex use_name(R"(\b(sb_[a-z][A-Za-z0-9_]*)\s*\()");
  for (const LibraryFile& lf : lib.files) {
    const std::vector<std::string> parts = [&] {
      std::vector<std::string> v;
      std::stringstream ss(lf.file);
      for (std::string p; std::getline(ss, p, '/');) v.push_back(p);
      return v;
    }();
    if (parts.size() == 2) {  // an area's bundle, "shadebook/interpolation.glsl"
      Area a;
      a.name = parts[1].substr(0, parts[1].rfind('.'));
      a.bundle = lf.file;
      a.description = parse_header(slurp(in_.glsl_root + "/" + lf.file)).description;
      areas_.push_back(a);
      continue;
    }
    if (parts.size() != 3) continue;  // shadebook.glsl
    Family f;
    f.file = &lf;
    f.area = parts[1];
    f.stem = parts[2].substr(0, parts[2].rfind('.'));
    f.page = f.area + "/" + f.stem + ".html";
    f.text = slurp(in_.glsl_root + "/" + lf.file);
    f.header = parse_header(f.text);
    f.chunks = top_level(f.text, 0);
    f.mirror_path = f.header.value("mirror");
    if (!f.mirror_path.empty()) {
      f.mirror_text = slurp(in_.project_root + "/" + f.mirror_path);
      if (f.mirror_text.empty()) warn(lf.file + ": warning: its mirror " + f.mirror_path + " was not found under " + in_.project_root);
      f.mirror_chunks = top_level(f.mirror_text, 1);
    }
    for (const Function& fn : lf.functions) {
      auto it = std::find_if(f.entries.begin(), f.entries.end(), [&](const Entry& e) { return e.name == fn.sig.name; });
      if (it == f.entries.end()) {
        f.entries.push_back({fn.sig.name, {}, fn.contract.summary, {}});
        it = std::prev(f.entries.end());
        if (fn.contract.summary.empty()) warn(lf.file + ":" + std::to_string(fn.sig.line) + ": warning: " + fn.sig.name + " has no summary: line");
      }
      it->overloads.push_back(&fn);
    }
    // Entry points only the use: lines declare (the fixed-function equation takes arrays).
    for (const std::string& use : f.header.values("use")) {
      std::smatch m;
      if (!std::regex_search(use, m, use_name)) continue;
      const std::string name = m[1];
      if (std::any_of(f.entries.begin(), f.entries.end(), [&](const Entry& e) { return e.name == name; })) continue;
      // "prose: TYPE sb_name(...)": the summary is the prose, the signature TYPE and what follows.
      const std::string pre = trim(use.substr(0, static_cast<std::size_t>(m.position(0))));
      const std::size_t sp = pre.find_last_of(' ');
      const std::string type = sp == std::string::npos ? pre : pre.substr(sp + 1);
      std::string prose = sp == std::string::npos ? std::string() : trim(pre.substr(0, sp));
      while (!prose.empty() && (prose.back() == ':' || prose.back() == ',')) prose.pop_back();
      f.entries.push_back({name, {}, prose, type + " " + use.substr(static_cast<std::size_t>(m.position(0)))});
    }
    for (const auto& s : lf.structs) f.structs.push_back(s.name);
    families_.push_back(std::move(f));
  }
  for (Family& f : families_) {
    family_page_[f.file->file] = f.page;
    for (const Entry& e : f.entries) anchor_[e.name] = f.page + "#" + e.name;
    for (const std::string& s : f.structs) anchor_[s] = f.page + "#" + s;
    auto a = std::find_if(areas_.begin(), areas_.end(), [&](const Area& x) { return x.name == f.area; });
    if (a == areas_.end()) {
      areas_.push_back({f.area, "", "", {}});
      a = std::prev(areas_.end());
    }
    a->families.push_back(&f);
  }
  std::sort(areas_.begin(), areas_.end(), [](const Area& a, const Area& b) {
    // The notes' order: common first, then transform, geometry, interpolation, lighting.
    static const std::vector<std::string> order{"common", "transform", "geometry", "interpolation", "lighting"};
    auto rank = [&](const std::string& n) { return std::find(order.begin(), order.end(), n) - order.begin(); };
    return rank(a.name) != rank(b.name) ? rank(a.name) < rank(b.name) : a.name < b.name;
  });
}

std::string Builder::page(const std::string& title, const std::string& prefix, const std::string& crumbs, const std::string& body,
                          bool index) const {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>" << esc(title) << "</title>\n"
    << "<link rel=\"stylesheet\" href=\"" << prefix << "site.css\">\n"
    << "<script src=\"" << prefix << "site.js\" defer></script>\n</head>\n<body>\n"
    << "<a class=\"skip\" href=\"#main\">Skip to the content</a>\n"
    << "<header class=\"top\">\n<a class=\"home\" href=\"" << prefix << "index.html\">shadebook reference</a>\n"
    << "<form class=\"search\" role=\"search\" action=\"" << prefix << "index.html\" method=\"get\">\n"
    << "<label for=\"q\">Search functions</label>\n"
    << "<input type=\"search\" id=\"q\" name=\"q\" autocomplete=\"off\" spellcheck=\"false\" placeholder=\"name or words, / to focus\">\n"
    << (index ? "" : "<button type=\"submit\">Search</button>\n") << "</form>\n</header>\n";
  if (!crumbs.empty()) o << "<nav class=\"crumbs\" aria-label=\"Breadcrumb\">" << crumbs << "</nav>\n";
  o << "<main id=\"main\">\n" << body << "</main>\n"
    << "<footer><p>Generated by <code>shadebook docs</code> from the library's GLSL, its headers, "
       "<code>glsl/README.md</code>, the CPU mirrors"
    << (in_.notes ? ", the notes" : "") << (in_.reports.empty() ? "" : " and the check reports given")
    << ".</p></footer>\n</body>\n</html>\n";
  return o.str();
}

// ---- precision --------------------------------------------------------------------------------

int target_rank(const std::string& t) {
  static const std::vector<std::string> order{"gl110", "gl120", "gl330", "gl450", "es100", "es300", "vk450"};
  auto it = std::find(order.begin(), order.end(), t);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}
int stage_rank(const std::string& s) { return s == "frag" ? 0 : s == "vert" ? 1 : s == "comp" ? 2 : 3; }

std::string ulp_text(double u) {
  if (!std::isfinite(u)) return "&infin; ULP";
  if (u == 0) return "exact";
  return esc(fmt(u < 10 ? "%.2g" : "%.3g", u)) + " ULP";
}
std::string ratio_text(double r) { return std::isfinite(r) ? fmt("%.2f", r) : "&infin;"; }

std::string Builder::precision(const Function& fn, const std::string& from_page) {
  (void)from_page;
  struct Hit {
    const harness::Result* r;
    std::size_t report;
  };
  const std::string key = fn.sig.key();
  std::vector<Hit> hits;
  for (std::size_t k = 0; k < in_.reports.size(); ++k)
    for (const auto& r : in_.reports[k].results)
      if (r.key == key && (r.file.empty() || r.file == fn.file)) hits.push_back({&r, k});
  std::ostringstream o;
  const std::string id = overload_id(key);
  o << "<h4 id=\"precision-" << id << "\"><code>" << esc(fn.sig.display()) << "</code></h4>\n";
  std::set<std::string> measured_targets;
  for (const Hit& h : hits) measured_targets.insert(h.r->target);
  std::vector<std::string> unmeasured;
  for (pp::Target t : fn.contract.targets)
    if (!measured_targets.count(std::string(pp::target_name(t)))) unmeasured.push_back(std::string(pp::target_name(t)));
  if (hits.empty()) {
    o << "<p class=\"unmeasured\">Not measured: "
      << (in_.reports.empty() ? "no check report was given (<code>shadebook docs --results check.json</code>)."
                              : "no report given covers it.")
      << "</p>\n";
    return o.str();
  }
  // Rows: target and stage; columns: backend/driver, as the reports have them.
  std::vector<std::string> configs;
  std::map<std::string, std::string> renderer;
  std::vector<std::pair<std::string, std::string>> rows;
  std::map<std::pair<std::pair<std::string, std::string>, std::string>, std::vector<Hit>> cell;
  std::set<std::pair<std::uint64_t, std::size_t>> seeds;
  for (const Hit& h : hits) {
    const std::string cfg = h.r->backend + "/" + h.r->driver;
    if (std::find(configs.begin(), configs.end(), cfg) == configs.end()) configs.push_back(cfg);
    if (!h.r->renderer.empty() && !renderer.count(cfg)) renderer[cfg] = h.r->renderer;
    const std::pair<std::string, std::string> row{h.r->target, h.r->stage};
    if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
    cell[{row, cfg}].push_back(h);
    if (h.r->status == harness::Status::pass || h.r->status == harness::Status::fail) seeds.insert({h.r->seed, h.r->samples});
  }
  std::sort(configs.begin(), configs.end());
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    if (target_rank(a.first) != target_rank(b.first)) return target_rank(a.first) < target_rank(b.first);
    if (a.first != b.first) return a.first < b.first;
    if (stage_rank(a.second) != stage_rank(b.second)) return stage_rank(a.second) < stage_rank(b.second);
    return a.second < b.second;
  });
  const bool one_seed = seeds.size() <= 1;
  std::vector<std::string> notes;  // footnotes: n/a reasons, errors, known deviations
  auto note = [&](const std::string& text) {
    auto it = std::find(notes.begin(), notes.end(), text);
    if (it == notes.end()) {
      notes.push_back(text);
      return notes.size();
    }
    return static_cast<std::size_t>(it - notes.begin()) + 1;
  };
  o << "<div class=\"scroll\"><table class=\"precision\">\n<caption>";
  if (one_seed && !seeds.empty())
    o << "Seed " << seeds.begin()->first << ", " << seeds.begin()->second << " samples per cell. ";
  o << "Each cell: the worst error-to-budget ratio (1.00 is the edge of what the GLSL spec allows) and the largest error "
       "in ULP.</caption>\n<thead><tr><th scope=\"col\">target</th><th scope=\"col\">stage</th>";
  for (const auto& c : configs) o << "<th scope=\"col\">" << esc(c) << "</th>";
  o << "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    o << "<tr><th scope=\"row\">" << esc(row.first);
    if (const std::string why = harness::unverified_reason(row.first); !why.empty())
      o << " (unverified)<sup>" << note(why) << "</sup>";  // the footnote says why
    o << "</th><td>" << esc(row.second) << "</td>";
    for (const auto& c : configs) {
      auto it = cell.find({row, c});
      if (it == cell.end()) {
        o << "<td class=\"none\">not measured</td>";
        continue;
      }
      std::string cls, text;
      for (std::size_t k = 0; k < it->second.size(); ++k) {
        const harness::Result& r = *it->second[k].r;
        std::string t;
        const std::string reps = in_.reports.size() > 1 ? " <span class=\"rep\">report " + std::to_string(it->second[k].report + 1) + "</span>" : "";
        const std::string sd = one_seed ? "" : " <span class=\"rep\">seed " + std::to_string(r.seed) + ", " + std::to_string(r.samples) + " samples</span>";
        switch (r.status) {
          case harness::Status::pass:
            cls = cls.empty() ? "pass" : cls;
            t = ratio_text(r.budget_ratio) + " <span class=\"u\">" + ulp_text(r.max_ulp) + "</span>";
            break;
          case harness::Status::fail:
            if (!r.known.empty()) {
              cls = "known";
              t = "known " + ratio_text(r.budget_ratio) + " <span class=\"u\">" + ulp_text(r.max_ulp) + "</span><sup>" +
                  std::to_string(note("known deviation: " + r.known)) + "</sup>";
            } else {
              cls = "fail";
              t = "FAIL " + ratio_text(r.budget_ratio) + " <span class=\"u\">" + ulp_text(r.max_ulp) + "</span><sup>" +
                  std::to_string(note(r.message)) + "</sup>";
            }
            break;
          case harness::Status::error:
            cls = "error";
            t = "error<sup>" + std::to_string(note(r.message)) + "</sup>";
            break;
          case harness::Status::unsupported:
            cls = cls.empty() ? "na" : cls;
            t = "n/a<sup>" + std::to_string(note(r.message)) + "</sup>";
            break;
        }
        text += (k ? "<br>" : "") + t + reps + sd;
      }
      o << "<td class=\"" << cls << "\">" << text << "</td>";
    }
    o << "</tr>\n";
  }
  for (const auto& t : unmeasured)
    o << "<tr><th scope=\"row\">" << esc(t) << "</th><td>all</td><td class=\"none\" colspan=\"" << configs.size()
      << "\">not measured: no report covers this target</td></tr>\n";
  o << "</tbody>\n</table></div>\n";
  if (!notes.empty()) {
    o << "<ol class=\"notes\">";
    for (const auto& n : notes) o << "<li>" << esc(n) << "</li>";
    o << "</ol>\n";
  }
  if (!renderer.empty()) {
    o << "<p class=\"small\">";
    bool first = true;
    for (const auto& c : configs)
      if (renderer.count(c)) o << (first ? "" : "; ") << esc(c) << ": " << esc(renderer[c]), first = false;
    o << ".</p>\n";
  }
  return o.str();
}

// ---- one function -----------------------------------------------------------------------------

std::string spec_text(const harness::Spec& s) {
  switch (s.kind) {
    case harness::Spec::Kind::range: {
      char b[96];
      std::snprintf(b, sizeof b, "[%g, %g]", s.lo, s.hi);
      return b;
    }
    case harness::Spec::Kind::unit: return "unit vector";
    case harness::Spec::Kind::unitquat: return "unit quaternion";
    case harness::Spec::Kind::rotation: return "rotation matrix";
    case harness::Spec::Kind::rigid: return "rigid transform";
    case harness::Spec::Kind::any: return "any value";
  }
  return "";
}

std::string Builder::contract(const Entry& e) {
  std::ostringstream o;
  const Function& fn = *e.overloads.front();
  const harness::Contract& c = fn.contract;
  o << "<h3>Contract</h3>\n<dl class=\"contract\">\n<dt>Targets</dt><dd>";
  for (std::size_t i = 0; i < c.targets.size(); ++i) o << (i ? " " : "") << "<code>" << pp::target_name(c.targets[i]) << "</code>";
  o << "</dd>\n<dt>Domain</dt><dd>";
  if (c.domain.empty()) {
    o << "not stated: every finite input";
  } else {
    o << "<ul class=\"domain\">";
    for (const auto& [leaf, spec] : c.domain) o << "<li><code>" << esc(leaf) << "</code>: " << esc(spec_text(spec)) << "</li>";
    o << "</ul>";
  }
  o << "</dd>\n<dt>Edges tested</dt><dd>";
  if (c.edges.empty()) o << "none beyond the special values every function gets";
  for (std::size_t i = 0; i < c.edges.size(); ++i) o << (i ? ", " : "") << "<code>" << esc(c.edges[i].text) << "</code>";
  o << "</dd>\n<dt>Off its domain</dt><dd>"
    << (c.offdomain.empty() ? "nothing stated beyond the library's rule: a finite result for every finite input" : esc(c.offdomain))
    << "</dd>\n<dt>Operations (the error budget's basis)</dt><dd>";
  if (c.ops.empty()) o << "none: the function is exact";
  for (std::size_t i = 0; i < c.ops.size(); ++i)
    o << (i ? ", " : "") << esc(c.ops[i].name) << (c.ops[i].arg.empty() ? "" : "(" + esc(c.ops[i].arg) + ")") << " " << c.ops[i].count;
  o << "</dd>\n</dl>\n";
  return o.str();
}

std::string Builder::formula(const Entry& e) {
  std::ostringstream o;
  o << "<h3>Formula</h3>\n";
  const NotesColumn* col = nullptr;
  for (const Function* fn : e.overloads) {
    auto it = in_.readme.notes.find(fn->sig.key());
    if (it != in_.readme.notes.end()) {
      col = &it->second;
      break;
    }
  }
  if (col == nullptr) {
    o << "<p>The notes' section: not listed in <code>glsl/README.md</code>'s table of functions.</p>\n";
  } else if (col->sections.empty() && col->equations.empty() && (col->text == "\u2014" || col->text == "-")) {
    o << "<p>Not in the notes: a helper shadebook adds (its GLSL below says what it computes).</p>\n";
  } else {
    o << "<p>The notes' section: <span class=\"notes-ref\">" << markdown_inline(col->text) << "</span>";
    std::vector<std::string> titles;
    if (in_.notes)
      for (const auto& s : col->sections) {
        auto t = in_.notes->sections.find(s);
        if (t != in_.notes->sections.end()) titles.push_back("&sect;" + esc(s) + " " + esc(t->second));
      }
    if (!titles.empty()) {
      o << " (";
      for (std::size_t i = 0; i < titles.size(); ++i) o << (i ? ", " : "") << titles[i];
      o << ")";
    }
    o << ".</p>\n";
    if (!col->equations.empty()) {
      if (!in_.notes) {
        o << "<p class=\"small\">The notes' text was not given to <code>shadebook docs</code> (<code>--notes FILE</code>), so "
             "their equations are cited by number only.</p>\n";
      } else {
        for (const auto& eq : col->equations) {
          auto t = in_.notes->equations.find(eq);
          if (t == in_.notes->equations.end()) {
            warn(in_.readme.path + ":" + std::to_string(col->line) + ": warning: (" + eq + "), cited for " + e.name +
                 ", is not an equation of the notes");
            continue;
          }
          o << equation(eq, t->second, false);
        }
      }
    }
  }
  return o.str();
}

std::string Builder::equation(const std::string& number, const std::string& tex, bool) {
  const MathResult m = tex_to_mathml(tex);
  std::ostringstream o;
  o << "<div class=\"equation\"><span class=\"eqno\">(" << esc(number) << ")</span>";
  if (m.error.empty()) {
    o << m.mathml;
  } else {
    if (equation_warned_.insert(number).second)
      warn(in_.notes->path + ": warning: equation (" + number + "): " + m.error + "; shown as TeX");
    o << "<code>" << esc(tex) << "</code>";
  }
  o << "</div>\n";
  return o.str();
}

std::string Builder::notes_page() {
  std::ostringstream b;
  b << "<h1>The notes' equations</h1>\n<p class=\"lead\">Every numbered equation of the notes (<code>" << esc(in_.notes->path)
    << "</code>), typeset, with the library functions that cite it and the corrections that concern it.</p>\n";
  auto parts = [](const std::string& s) {
    std::vector<int> v;
    std::stringstream ss(s);
    for (std::string p; std::getline(ss, p, '.');) v.push_back(std::stoi(p));
    return v;
  };
  std::vector<std::string> numbers;
  for (const auto& [n, tex] : in_.notes->equations) numbers.push_back(n);
  std::sort(numbers.begin(), numbers.end(), [&](const std::string& a, const std::string& c) { return parts(a) < parts(c); });
  std::string section;
  for (const std::string& n : numbers) {
    const std::string sec = n.substr(0, n.rfind('.'));
    if (sec != section) {
      section = sec;
      auto t = in_.notes->sections.find(sec);
      b << "<h2 id=\"section-" << esc(sec) << "\">&sect;" << esc(sec) << (t == in_.notes->sections.end() ? "" : " " + esc(t->second)) << "</h2>\n";
    }
    b << "<div class=\"noted\" id=\"equation-" << esc(n) << "\">\n" << equation(n, in_.notes->equations.at(n), false);
    std::vector<std::string> users;
    for (const Family& f : families_)
      for (const Entry& e : f.entries)
        for (const Function* fn : e.overloads) {
          auto it = in_.readme.notes.find(fn->sig.key());
          if (it == in_.readme.notes.end()) continue;
          if (std::find(it->second.equations.begin(), it->second.equations.end(), n) == it->second.equations.end()) continue;
          const std::string l = "<a href=\"" + f.page + "#" + e.name + "\"><code>" + e.name + "</code></a>";
          if (std::find(users.begin(), users.end(), l) == users.end()) users.push_back(l);
        }
    std::vector<std::string> fixes;
    for (const Correction& c : in_.readme.corrections)
      if (std::find(c.equations.begin(), c.equations.end(), n) != c.equations.end())
        fixes.push_back("<a href=\"corrections.html#correction-" + std::to_string(c.number) + "\">correction " + std::to_string(c.number) + "</a>");
    b << "<p class=\"small\">";
    if (users.empty()) b << "No library function cites it.";
    else {
      b << "Cited by ";
      for (std::size_t i = 0; i < users.size(); ++i) b << (i ? ", " : "") << users[i];
      b << ".";
    }
    if (!fixes.empty()) {
      b << " Corrected: ";
      for (std::size_t i = 0; i < fixes.size(); ++i) b << (i ? ", " : "") << fixes[i];
      b << ".";
    }
    b << "</p>\n</div>\n";
  }
  return page("The notes' equations \u2014 shadebook reference", "",
              "<a href=\"index.html\">Index</a> &rsaquo; <span class=\"here\">The notes' equations</span>", b.str());
}

std::string Builder::copy_ready(const Family& f, const Entry& e) {
  if (!in_.exporter || e.overloads.empty()) return "";
  std::ostringstream o;
  o << "<h3>Copy-ready</h3>\n<p>What <code>shadebook export --target T " << esc(e.name)
    << "</code> writes: only what it uses, with the banner saying what was proven.</p>\n";
  for (pp::Target t : e.overloads.front()->contract.targets) {
    std::string text, error;
    const std::string tn(pp::target_name(t));
    if (!in_.exporter(e.name, t, text, error)) {
      warn(f.file->file + ": warning: shadebook export " + e.name + " --target " + tn + ": " + error);
      o << "<p class=\"unmeasured\">" << esc(tn) << ": the export failed: " << esc(error) << "</p>\n";
      continue;
    }
    const std::string id = "export-" + e.name + "-" + tn;
    o << "<details class=\"export\"><summary>" << esc(tn) << "</summary>\n<div class=\"copy\"><button type=\"button\" class=\"copy\" "
      << "data-copy=\"" << id << "\">Copy " << esc(tn) << "</button></div>\n"
      << "<pre id=\"" << id << "\"><code>" << code(text, Language::glsl, f.page) << "</code></pre></details>\n";
  }
  return o.str();
}

std::string Builder::entry_section(const Family& f, const Entry& e) {
  std::ostringstream o;
  o << "<section class=\"fn\" id=\"" << esc(e.name) << "\" aria-labelledby=\"h-" << esc(e.name) << "\">\n<h2 id=\"h-" << esc(e.name)
    << "\"><code>" << esc(e.name) << "</code></h2>\n";
  o << "<p class=\"summary\">" << (e.summary.empty() ? "(no summary)" : esc(e.summary)) << "</p>\n";
  o << "<h3>Signatures</h3>\n";
  if (e.overloads.empty()) {
    o << "<pre class=\"sig\"><code>" << code(e.use_text, Language::glsl, f.page) << "</code></pre>\n"
      << "<p>Declared by the header's <code>use:</code> lines only: <code>shadebook check</code> does not run it (its summary says "
         "why), so it has no contract or measurements of its own.</p>\n";
  } else {
    for (const Function* fn : e.overloads)
      o << "<pre class=\"sig\" id=\"" << overload_id(fn->sig.key()) << "\"><code>" << code(fn->sig.display() + ";", Language::glsl, f.page)
        << "</code></pre>\n";
    o << contract(e) << formula(e);
  }
  // The corrections to the notes that concern it.
  std::vector<const Correction*> cs;
  for (const Correction& c : in_.readme.corrections) {
    const NotesColumn* col = nullptr;
    for (const Function* fn : e.overloads)
      if (auto it = in_.readme.notes.find(fn->sig.key()); it != in_.readme.notes.end()) col = &it->second;
    if (concerns(c, e.name, col)) cs.push_back(&c);
  }
  if (!cs.empty()) {
    o << "<h3>Corrections to the notes</h3>\n";
    for (const Correction* c : cs)
      o << "<div class=\"correction\"><p><a href=\"" << link_from(f.page, "corrections.html#correction-" + std::to_string(c->number))
        << "\">Correction " << c->number << "</a>: <strong>" << markdown_inline(c->heading) << "</strong> " << markdown_inline(c->text)
        << "</p></div>\n";
  }
  // Plots and pictures.
  for (const SampledPlot& sp : in_.samples.plots) {
    const FunctionPlot& p = *sp.plot;
    if (std::find(p.shown_for.begin(), p.shown_for.end(), e.name) == p.shown_for.end()) continue;
    o << "<h3>Plot</h3>\n<figure class=\"plot\" id=\"plot-" << esc(p.id) << "\"><img src=\"" << link_from(f.page, "plots/" + p.id + ".svg")
      << "\" width=\"760\" height=\"320\" alt=\"" << esc(p.alt) << "\">\n<figcaption>" << esc(p.title) << ". Lines: the CPU reference "
      << "(<code>harness/reference</code>) in double; rings: " << in_.samples.gpu_points << " GPU results per curve, the function run "
      << "through shadebook's harness (the kernel <code>shadebook check</code> runs: " << esc(in_.samples.target) << ", "
      << esc(in_.samples.stage) << " stage) on " << esc(in_.samples.renderer) << " when these pages were made. Largest |GPU &minus; CPU| "
      << "at those samples: ";
    for (std::size_t i = 0; i < sp.curves.size(); ++i)
      o << (i ? "; " : "") << esc(p.curves[i].label) << " " << esc(fmt("%.3g", sp.curves[i].max_diff));
    o << ".</figcaption></figure>\n";
  }
  std::vector<const harness::render::Image*> pics;
  for (const auto& im : in_.images)
    if (std::find(im.shows.begin(), im.shows.end(), e.name) != im.shows.end()) pics.push_back(&im);
  if (!pics.empty()) {
    o << "<p>Pictured in: ";
    for (std::size_t i = 0; i < pics.size(); ++i)
      o << (i ? ", " : "") << "<a href=\"#picture-" << esc(pics[i]->file.substr(0, pics[i]->file.rfind('.'))) << "\">" << esc(pics[i]->title) << "</a>";
    o << ".</p>\n";
  }
  if (!e.overloads.empty()) {
    o << "<h3>Measured precision</h3>\n";
    for (const Function* fn : e.overloads) o << precision(*fn, f.page);
  }
  o << copy_ready(f, e);
  // Its source and its mirror.
  std::vector<const Chunk*> glsl = declaring(f.chunks, e.name);
  o << "<h3>GLSL source</h3>\n";
  if (glsl.empty()) {
    warn(f.file->file + ": warning: no definition of " + e.name + " found for its page");
    o << "<p>Not found in the file.</p>\n";
  } else {
    std::string text;
    for (const Chunk* c : glsl) text += (text.empty() ? "" : "\n\n") + c->text;
    o << "<p class=\"small\"><code>" << esc(f.file->file) << "</code>, line " << glsl.front()->first_line << ".</p>\n<pre><code>"
      << code(text, Language::glsl, f.page) << "</code></pre>\n";
  }
  o << "<h3>CPU mirror</h3>\n";
  const std::string ref_name = e.name.substr(3);
  std::vector<const Chunk*> cpp = declaring(f.mirror_chunks, ref_name);
  if (cpp.empty()) {
    warn(f.file->file + ": warning: no " + ref_name + " found in its mirror " + f.mirror_path);
    o << "<p>Not found in <code>" << esc(f.mirror_path) << "</code>.</p>\n";
  } else {
    std::string text;
    for (const Chunk* c : cpp) text += (text.empty() ? "" : "\n\n") + c->text;
    o << "<p class=\"small\"><code>shadebook::ref::" << esc(ref_name) << "</code> in <code>" << esc(f.mirror_path) << "</code>, line "
      << cpp.front()->first_line << ": a template over <code>T</code>, evaluated in <code>double</code> as the oracle.</p>\n<pre><code>"
      << code(text, Language::cpp, f.page) << "</code></pre>\n";
  }
  o << "</section>\n";
  return o.str();
}

std::string Builder::family_page(const Family& f) {
  std::ostringstream b;
  const Header& h = f.header;
  b << "<h1><code>" << esc(f.file->file) << "</code></h1>\n<p class=\"lead\">" << esc(h.description) << "</p>\n";
  b << "<dl class=\"facts\">\n<dt>Include</dt><dd><code>#include \"" << esc(f.file->file) << "\"</code></dd>\n";
  for (const char* k : {"requires", "targets", "ref", "options", "macros"})
    if (std::string v = h.value(k); !v.empty()) b << "<dt>" << k << "</dt><dd>" << esc(v) << "</dd>\n";
  if (!f.mirror_path.empty()) b << "<dt>CPU mirror</dt><dd><code>" << esc(f.mirror_path) << "</code></dd>\n";
  b << "</dl>\n";
  if (!f.entries.empty()) {
    b << "<nav class=\"toc\" aria-label=\"Functions in this file\"><h2>Functions</h2><ul>\n";
    for (const Entry& e : f.entries)
      b << "<li><a href=\"#" << esc(e.name) << "\"><code>" << esc(e.name) << "</code></a> <span class=\"small\">" << esc(e.summary)
        << "</span></li>\n";
    b << "</ul></nav>\n";
  }
  if (!h.prose.empty()) b << "<h2>From the header</h2>\n<pre class=\"prose\">" << esc(h.prose) << "</pre>\n";
  if (!f.structs.empty()) {
    b << "<h2>Structs</h2>\n";
    for (const std::string& s : f.structs) {
      b << "<section class=\"struct\" id=\"" << esc(s) << "\" aria-label=\"struct " << esc(s) << "\">\n<h3><code>struct " << esc(s)
        << "</code></h3>\n";
      if (const Chunk* c = struct_chunk(f.chunks, s)) b << "<pre><code>" << code(c->text, Language::glsl, f.page) << "</code></pre>\n";
      if (const Chunk* c = struct_chunk(f.mirror_chunks, s.substr(3)))
        b << "<p class=\"small\">Its mirror, <code>shadebook::ref::" << esc(s.substr(3)) << "&lt;T&gt;</code>:</p>\n<pre><code>"
          << code(c->text, Language::cpp, f.page) << "</code></pre>\n";
      b << "</section>\n";
    }
  }
  // The gallery's pictures of this file's functions.
  std::vector<const harness::render::Image*> pics;
  for (const auto& im : in_.images)
    for (const Entry& e : f.entries)
      if (std::find(im.shows.begin(), im.shows.end(), e.name) != im.shows.end()) {
        if (std::find(pics.begin(), pics.end(), &im) == pics.end()) pics.push_back(&im);
        break;
      }
  if (!pics.empty()) {
    b << "<h2>Pictures</h2>\n";
    for (const auto* im : pics)
      b << "<figure class=\"picture\" id=\"picture-" << esc(im->file.substr(0, im->file.rfind('.'))) << "\"><img src=\""
        << link_from(f.page, "images/" + im->file) << "\" width=\"" << im->width << "\" height=\"" << im->height << "\" alt=\""
        << esc(im->alt) << "\">\n<figcaption><strong>" << esc(im->title) << "</strong>. " << im->functions << ". <span class=\"f\">"
        << im->formula << "</span>" << (im->note.empty() ? "" : ". " + im->note)
        << ". Rendered by <code>shadebook render</code>'s table of pictures through GL on " << esc(in_.samples.renderer)
        << ".</figcaption></figure>\n";
  }
  for (const Entry& e : f.entries) b << entry_section(f, e);
  b << "<h2 id=\"source\">The whole file</h2>\n<details><summary><code>" << esc(f.file->file) << "</code></summary>\n<pre><code>"
    << code(f.text, Language::glsl, f.page) << "</code></pre></details>\n";
  if (!f.mirror_text.empty())
    b << "<details><summary><code>" << esc(f.mirror_path) << "</code></summary>\n<pre><code>" << code(f.mirror_text, Language::cpp, f.page)
      << "</code></pre></details>\n";
  const std::string crumbs = "<a href=\"../index.html\">Index</a> &rsaquo; <a href=\"../index.html#area-" + esc(f.area) + "\">" + esc(f.area) +
                             "</a> &rsaquo; <span class=\"here\">" + esc(f.stem) + ".glsl</span>";
  return page(f.file->file + " \u2014 shadebook reference", "../", crumbs, b.str());
}

std::string Builder::reports_section() const {
  std::ostringstream o;
  o << "<h2 id=\"measurements\">Measurements</h2>\n";
  if (in_.reports.empty()) {
    o << "<p>No check report was given, so every precision table says <em>not measured</em>. Run <code>shadebook check --format "
         "json -o check.json</code> and then <code>shadebook docs -o DIR --results check.json</code>.</p>\n";
    return o.str();
  }
  o << "<div class=\"scroll\"><table>\n<caption>The <code>shadebook check</code> reports these pages show.</caption>\n<thead><tr>"
       "<th scope=\"col\">report</th><th scope=\"col\">seed</th><th scope=\"col\">random samples per function</th><th scope=\"col\">results</th>"
       "<th scope=\"col\">configurations</th></tr></thead>\n<tbody>\n";
  for (std::size_t k = 0; k < in_.reports.size(); ++k) {
    const Report& r = in_.reports[k];
    std::map<std::string, std::string> cfg;
    std::size_t pass = 0, fail = 0, na = 0;
    for (const auto& x : r.results) {
      if (!cfg.count(x.backend + "/" + x.driver) || cfg[x.backend + "/" + x.driver].empty()) cfg[x.backend + "/" + x.driver] = x.renderer;
      pass += x.status == harness::Status::pass;
      fail += x.status == harness::Status::fail || x.status == harness::Status::error;
      na += x.status == harness::Status::unsupported;
    }
    o << "<tr><th scope=\"row\">" << (in_.reports.size() > 1 ? "report " + std::to_string(k + 1) + ": " : "") << "<code>" << esc(r.path)
      << "</code></th><td>" << r.seed << "</td><td>" << r.samples << "</td><td>" << r.results.size() << " (" << pass << " pass, " << fail
      << " fail or error, " << na << " n/a)</td><td>";
    bool first = true;
    for (const auto& [c, rend] : cfg) o << (first ? "" : "; ") << esc(c) << (rend.empty() ? "" : " (" + esc(rend) + ")"), first = false;
    o << "</td></tr>\n";
  }
  o << "</tbody>\n</table></div>\n";
  return o.str();
}

std::string Builder::index_page() {
  std::ostringstream b;
  std::size_t count = 0, signatures = 0;
  for (const Family& f : families_)
    for (const Entry& e : f.entries) ++count, signatures += std::max<std::size_t>(1, e.overloads.size());
  b << "<h1>shadebook reference</h1>\n<p class=\"lead\">Every public function of the GLSL library: its signatures, contract, the "
       "notes' formula and what the notes got wrong, its GLSL source beside its CPU mirror, a plot where it has one variable, "
       "and how precise it measured on each driver.</p>\n"
    << "<p>" << count << " public functions (" << signatures << " signatures, overloads counted) in " << families_.size()
    << " files. Type in the search box to find one by name or by the words of its summary.</p>\n"
    << "<p id=\"search-status\" role=\"status\" aria-live=\"polite\"></p>\n"
    << "<p>Also: <a href=\"corrections.html\">the corrections to the notes</a>, "
    << (in_.notes ? "<a href=\"notes.html\">the notes' equations</a>, " : "")
    << "<a href=\"#pictures\">the pictures</a>, <a href=\"#measurements\">the measurements</a>.</p>\n";
  b << "<div id=\"functions\">\n";
  for (const Area& a : areas_) {
    b << "<section class=\"area\" id=\"area-" << esc(a.name) << "\" aria-labelledby=\"h-area-" << esc(a.name) << "\">\n<h2 id=\"h-area-"
      << esc(a.name) << "\">" << esc(a.name) << "</h2>\n";
    if (!a.bundle.empty())
    {
      std::string d = a.description;
      while (!d.empty() && d.back() == '.') d.pop_back();
      b << "<p class=\"small\">" << esc(d) << ": <code>#include \"" << esc(a.bundle) << "\"</code></p>\n";
    }
    for (const Family* f : a.families) {
      b << "<div class=\"family\">\n<h3><a href=\"" << esc(f->page) << "\"><code>" << esc(f->stem) << ".glsl</code></a> <span class=\"small\">"
        << esc(f->header.description) << "</span></h3>\n";
      if (!f->entries.empty()) {
        b << "<ul class=\"fns\">\n";
        for (const Entry& e : f->entries) {
          std::string words = e.name + " " + e.name.substr(3) + " " + e.summary + " " + f->stem + " " + f->area;
          for (const Function* fn : e.overloads) words += " " + fn->sig.display();
          std::transform(words.begin(), words.end(), words.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
          b << "<li data-search=\"" << esc(words) << "\"><a href=\"" << esc(f->page) << "#" << esc(e.name) << "\"><code>" << esc(e.name)
            << "</code></a> " << (e.overloads.size() > 1 ? "<span class=\"small\">(" + std::to_string(e.overloads.size()) + " overloads)</span> " : "")
            << "&mdash; " << esc(e.summary) << "</li>\n";
        }
        b << "</ul>\n";
      }
      b << "</div>\n";
    }
    b << "</section>\n";
  }
  b << "</div>\n<p id=\"no-match\" hidden>No function matches.</p>\n";
  b << "<h2 id=\"pictures\">Pictures</h2>\n<p>The gallery of <code>shadebook render</code>, rendered through GL on "
    << esc(in_.samples.renderer) << " from the library's own GLSL.</p>\n<ul class=\"pictures\">\n";
  for (const auto& im : in_.images) {
    std::string where;
    for (const std::string& n : im.shows)
      if (auto a = anchor_.find(n); a != anchor_.end()) {
        where = a->second.substr(0, a->second.find('#')) + "#picture-" + im.file.substr(0, im.file.rfind('.'));
        break;
      }
    b << "<li><a href=\"" << esc(where.empty() ? "images/" + im.file : where) << "\">" << esc(im.title) << "</a></li>\n";
  }
  b << "</ul>\n" << reports_section();
  return page("shadebook reference", "", "", b.str(), true);
}

std::string Builder::corrections_page() {
  std::ostringstream b;
  b << "<h1>Corrections to the notes</h1>\n<p class=\"lead\">Where the notes (Strathmann, <cite>Notes on Computer Graphics and "
       "OpenGL</cite>) are wrong, what shadebook does instead, and the test that shows both. From <code>glsl/README.md</code>, their "
       "one source.</p>\n";
  for (const Correction& c : in_.readme.corrections) {
    b << "<section class=\"correction\" id=\"correction-" << c.number << "\" aria-labelledby=\"h-correction-" << c.number << "\">\n<h2 id=\"h-correction-"
      << c.number << "\">" << c.number << ". " << markdown_inline(c.heading) << "</h2>\n<p>" << markdown_inline(c.text) << "</p>\n";
    std::vector<std::string> links;
    for (const Family& f : families_)
      for (const Entry& e : f.entries) {
        const NotesColumn* col = nullptr;
        for (const Function* fn : e.overloads)
          if (auto it = in_.readme.notes.find(fn->sig.key()); it != in_.readme.notes.end()) col = &it->second;
        if (concerns(c, e.name, col)) links.push_back("<a href=\"" + f.page + "#" + e.name + "\"><code>" + e.name + "</code></a>");
      }
    if (links.empty()) {
      warn(in_.readme.path + ":" + std::to_string(c.line) + ": warning: correction " + std::to_string(c.number) +
           " names no library function and cites no equation a function cites");
    } else {
      b << "<p>Concerns: ";
      for (std::size_t i = 0; i < links.size(); ++i) b << (i ? ", " : "") << links[i];
      b << ".</p>\n";
    }
    b << "</section>\n";
  }
  if (!in_.readme.checked.empty()) b << "<h2>Checked and right</h2>\n<p>" << markdown_inline(in_.readme.checked) << "</p>\n";
  return page("Corrections to the notes \u2014 shadebook reference", "",
              "<a href=\"index.html\">Index</a> &rsaquo; <span class=\"here\">Corrections to the notes</span>", b.str());
}

Site Builder::build() {
  model();
  for (const Family& f : families_) site_.files[f.page] = family_page(f);
  site_.files["index.html"] = index_page();
  site_.files["corrections.html"] = corrections_page();
  if (in_.notes) site_.files["notes.html"] = notes_page();
  site_.files["site.css"] = kSiteCss;
  site_.files["site.js"] = kSiteJs;
  for (const auto& im : in_.images) site_.files["images/" + im.file] = harness::render::encode_png(im);
  for (const SampledPlot& sp : in_.samples.plots) site_.files["plots/" + sp.plot->id + ".svg"] = plot_svg(sp, in_.samples);
  // Results for functions this library does not have are reported, not dropped silently.
  std::set<std::string> keys;
  for (const Function* fn : in_.library->functions()) keys.insert(fn->sig.key());
  for (const Report& r : in_.reports) {
    std::set<std::string> unknown;
    for (const auto& x : r.results)
      if (!keys.count(x.key)) unknown.insert(x.key);
    if (!unknown.empty())
      warn(r.path + ": warning: " + std::to_string(unknown.size()) + " function(s) the library does not have, not shown (" +
           *unknown.begin() + (unknown.size() > 1 ? ", ..." : "") + ")");
  }
  return std::move(site_);
}

}  // namespace

Site build_site(const SiteInputs& in) { return Builder(in).build(); }

std::string write_site(const std::string& dir, const Site& site) {
  return io::write_file_set(dir, site.files, "shadebook docs");  // all or nothing
}

}  // namespace shadebook::docs
