// The proof record read back (export's banner, --proof, --verify-proof): an untrusted file, read
// under its limit and through checked fields (io::json_input), and the banner's fast reading of
// the record as proof_to_json lays it out. A file of its own, with no more than the record's types
// and io, so that its libFuzzer target (tests/tools/export/fuzz) builds without glslang.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "shadebook/export/export.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/json_input.hpp"

namespace shadebook::exporter {

using nlohmann::json;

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

// The record's fields but its functions, each checked (a record is untrusted: --proof); a field
// of the wrong type throws io::json_input::Invalid naming it.
void read_header(const json& raw, ProofRecord& r, std::map<std::string, std::string>& versions) {
  const io::json_input::Field j(raw, "");
  r.shadebook = j.string("shadebook", "");
  r.command = j.string("command", "");
  r.seed = j.whole("seed", 0, 0, std::numeric_limits<std::uint64_t>::max());
  r.samples = j.whole("samples", 0, 0, std::numeric_limits<std::uint64_t>::max());
  r.prefix = j.string("prefix", "");
  if (auto g = j.find("gl_versions"); g && g->raw().is_object())
    g->items(std::numeric_limits<std::size_t>::max(), [&](const std::string& k, const io::json_input::Field& v) {
      if (v.raw().is_string()) versions[k] = v.string();
    });
}

bool read_function(const json& raw, const std::map<std::string, std::string>& versions, ProofFunction& pf,
                   const std::string& path = "function") {
  if (!raw.is_object()) return false;
  const io::json_input::Field f(raw, path);
  pf.key = f.string("key", "");
  if (auto h = f.find("hashes"); h && h->raw().is_object())
    h->items(std::numeric_limits<std::size_t>::max(), [&](const std::string& k, const io::json_input::Field& v) {
      if (v.raw().is_string()) pf.hashes[k] = v.string();
    });
  if (auto cs = f.find("cells"); cs && cs->raw().is_array())
    for (const auto& c : cs->raw()) {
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
  json j;
  if (std::string e = io::json_input::parse(text, "", j, "not a proof record"); !e.empty()) {
    // "LINE:COL: error: ...": the caller names the file.
    if (error) *error = e.substr(e.find(": error: ") + 9) + " (at " + e.substr(1, e.find(": error: ") - 1) + ")";
    return std::nullopt;
  }
  if (!j.is_object() || !j.contains("functions") || !j["functions"].is_array()) {
    if (error) *error = "not a proof record (shadebook check --export --proof-out writes one)";
    return std::nullopt;
  }
  ProofRecord r;
  std::string why = io::json_input::checked("", [&] {
    std::map<std::string, std::string> versions;
    read_header(j, r, versions);
    std::size_t i = 0;
    for (const auto& f : j["functions"]) {
      ProofFunction pf;
      if (read_function(f, versions, pf, "functions[" + std::to_string(i++) + "]")) r.functions.push_back(std::move(pf));
    }
  });
  if (!why.empty()) {
    if (error) *error = "not a proof record: " + why.substr(why.find(": error: ") + 9);
    return std::nullopt;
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
    if (std::string e = io::read_file(path, text, io::limits::proof); !e.empty()) {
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
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return whole();
  // Only a regular file under the limit is read in pieces; anything else gets read_file's answer.
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || static_cast<std::size_t>(st.st_size) > io::limits::proof.bytes) {
    ::close(fd);
    return whole();
  }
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
  try {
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
  } catch (const std::exception&) {  // a field of the wrong type: the whole record's reading names it
    return whole();
  }
  return r;
}

}  // namespace shadebook::exporter
