// tools/docs/src/tex.cpp: a small recursive-descent reader of the notes' TeX, writing MathML.
#include "shadebook/docs/tex.hpp"

#include <cctype>
#include <map>
#include <vector>

#include "shadebook/io/text.hpp"

namespace shadebook::docs {
namespace {

struct Symbol {
  const char* text;  // UTF-8
  const char* tag;   // "mi" or "mo"
};

const std::map<std::string, Symbol, std::less<>>& symbols() {
  static const std::map<std::string, Symbol, std::less<>> m{
      {"langle", {"\u27e8", "mo"}}, {"rangle", {"\u27e9", "mo"}},  {"cdot", {"\u22c5", "mo"}},
      {"times", {"\u00d7", "mo"}},  {"geq", {"\u2265", "mo"}},     {"ge", {"\u2265", "mo"}},
      {"leq", {"\u2264", "mo"}},    {"le", {"\u2264", "mo"}},      {"neq", {"\u2260", "mo"}},
      {"approx", {"\u2248", "mo"}}, {"rightarrow", {"\u2192", "mo"}}, {"to", {"\u2192", "mo"}},
      {"in", {"\u2208", "mo"}},     {"pm", {"\u00b1", "mo"}},      {"dots", {"\u2026", "mo"}},
      {"ldots", {"\u2026", "mo"}},  {"cdots", {"\u22ef", "mo"}},   {"sum", {"\u2211", "mo"}},
      {"partial", {"\u2202", "mi"}}, {"nabla", {"\u2207", "mi"}},  {"infty", {"\u221e", "mi"}},
      {"pi", {"\u03c0", "mi"}},     {"alpha", {"\u03b1", "mi"}},   {"beta", {"\u03b2", "mi"}},
      {"gamma", {"\u03b3", "mi"}},  {"delta", {"\u03b4", "mi"}},   {"theta", {"\u03b8", "mi"}},
      {"lambda", {"\u03bb", "mi"}}, {"mu", {"\u03bc", "mi"}},      {"sigma", {"\u03c3", "mi"}},
      {"phi", {"\u03c6", "mi"}},    {"omega", {"\u03c9", "mi"}},   {"Delta", {"\u0394", "mi"}},
      {"|", {"\u2016", "mo"}},      {"{", {"{", "mo"}},            {"}", {"}", "mo"}},
  };
  return m;
}

bool is_function_name(std::string_view n) {
  for (const char* f : {"cos", "sin", "tan", "max", "min", "exp", "log", "ln", "arccos", "arcsin", "arctan", "det"})
    if (n == f) return true;
  return false;
}

std::string space_width(std::string_view n) {
  if (n == "quad") return "1em";
  if (n == "qquad") return "2em";
  if (n == ",") return "0.1667em";
  if (n == ":" || n == ">") return "0.2222em";
  if (n == ";") return "0.2778em";
  if (n == " ") return "0.25em";
  return "";
}

std::string esc(std::string_view s) { return io::markup_escape(s); }

std::string row(const std::vector<std::string>& items) {
  if (items.size() == 1) return items[0];
  std::string r = "<mrow>";
  for (const auto& x : items) r += x;
  return r + "</mrow>";
}

class Reader {
 public:
  explicit Reader(std::string_view s) : s_(s) {}

  std::string read_all() {
    std::string out = seq();
    if (error_.empty() && i_ < s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return out;
  }
  const std::string& error() const { return error_; }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
  std::string error_;

  void fail(const std::string& what) {
    if (error_.empty()) error_ = what + " at offset " + std::to_string(i_);
  }
  bool ok() const { return error_.empty(); }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool at(std::string_view t) const { return s_.substr(i_, t.size()) == t; }
  // The command name after a backslash at i_ (letters, or one other character); i_ moves past it.
  std::string command() {
    ++i_;  // the backslash
    if (i_ >= s_.size()) {
      fail("a lone backslash");
      return {};
    }
    std::size_t b = i_;
    if (std::isalpha(static_cast<unsigned char>(s_[i_]))) {
      while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    } else {
      ++i_;
    }
    return std::string(s_.substr(b, i_ - b));
  }
  // Whether the input at i_ ends the current sequence: '}', '&', '\\', \end, \right.
  bool at_stop() const {
    if (i_ >= s_.size()) return true;
    const char c = s_[i_];
    if (c == '}' || c == '&') return true;
    return at("\\\\") || at("\\end") || at("\\right");
  }

  std::string seq() {
    std::vector<std::string> items;
    for (;;) {
      skip_space();
      if (!ok() || at_stop()) break;
      const std::size_t before = i_;
      std::string a = scripted();
      if (!ok()) break;
      if (!a.empty()) items.push_back(a);
      if (i_ == before) {
        fail("no progress");
        break;
      }
    }
    if (items.empty()) return "<mrow></mrow>";
    return row(items);
  }

  // A braced group, or a single atom: the argument of \frac, ^, _ ...
  std::string arg() {
    skip_space();
    if (i_ < s_.size() && s_[i_] == '{') {
      ++i_;
      std::string g = seq();
      if (i_ >= s_.size() || s_[i_] != '}') {
        fail("a '{' without its '}'");
        return {};
      }
      ++i_;
      return g;
    }
    if (at_stop()) {
      fail("a missing argument");
      return {};
    }
    return atom();
  }

  // An atom and its sub- and superscripts.
  std::string scripted() {
    std::string base;
    bool large = false;
    if (s_[i_] == '^' || s_[i_] == '_') {
      base = "<mrow></mrow>";  // {}^A: a prescript on nothing
    } else {
      large = at("\\sum");
      base = atom();
      if (!ok()) return {};
      if (base.empty()) return {};
    }
    std::string sub, sup;
    for (;;) {
      skip_space();
      if (i_ >= s_.size()) break;
      if (s_[i_] == '^' && sup.empty()) {
        ++i_;
        sup = arg();
      } else if (s_[i_] == '_' && sub.empty()) {
        ++i_;
        sub = arg();
      } else if (s_[i_] == '\'') {  // primes
        std::string primes;
        while (i_ < s_.size() && s_[i_] == '\'') primes += "\u2032", ++i_;
        sup += "<mo>" + primes + "</mo>";
      } else {
        break;
      }
      if (!ok()) return {};
    }
    if (sub.empty() && sup.empty()) return base;
    const char* under = large ? "munderover" : "msubsup";
    if (sub.empty()) return std::string(large ? "<mover>" : "<msup>") + base + sup + (large ? "</mover>" : "</msup>");
    if (sup.empty()) return std::string(large ? "<munder>" : "<msub>") + base + sub + (large ? "</munder>" : "</msub>");
    return std::string("<") + under + ">" + base + sub + sup + "</" + under + ">";
  }

  std::string fence(const std::string& d) {
    if (d == ".") return "";
    std::string t = d;
    if (d == "\\|" || d == "\\Vert") t = "\u2016";
    else if (d == "\\langle") t = "\u27e8";
    else if (d == "\\rangle") t = "\u27e9";
    else if (d == "\\{") t = "{";
    else if (d == "\\}") t = "}";
    else if (d.size() != 1 || std::string("()[]|").find(d) == std::string::npos) {
      fail("an unknown delimiter '" + d + "'");
      return {};
    }
    return "<mo fence=\"true\" stretchy=\"true\">" + esc(t) + "</mo>";
  }
  std::string delimiter() {
    skip_space();
    if (i_ >= s_.size()) {
      fail("a missing delimiter");
      return {};
    }
    if (s_[i_] == '\\') {
      std::size_t b = i_;
      command();
      return std::string(s_.substr(b, i_ - b));
    }
    return std::string(1, s_[i_++]);
  }

  std::string environment(const std::string& name) {
    std::string open, close, align;
    if (name == "pmatrix") open = "(", close = ")";
    else if (name == "cases") open = "{", align = " columnalign=\"left left\"";
    else if (name == "aligned") align = " columnalign=\"right left\" displaystyle=\"true\"";
    else {
      fail("an unknown environment '" + name + "'");
      return {};
    }
    std::string rows;
    for (;;) {
      std::string cells;
      for (;;) {
        std::string cell = seq();
        if (!ok()) return {};
        cells += "<mtd>" + cell + "</mtd>";
        if (i_ < s_.size() && s_[i_] == '&') {
          ++i_;
          continue;
        }
        break;
      }
      rows += "<mtr>" + cells + "</mtr>";
      if (at("\\\\")) {
        i_ += 2;
        continue;
      }
      break;
    }
    if (!at("\\end")) {
      fail("\\begin{" + name + "} without its \\end");
      return {};
    }
    command();
    skip_space();
    if (arg_name() != name) {
      fail("\\begin{" + name + "} closed by another \\end");
      return {};
    }
    std::string t = "<mtable" + align + ">" + rows + "</mtable>";
    if (open.empty()) return t;
    return "<mrow><mo fence=\"true\" stretchy=\"true\">" + esc(open) + "</mo>" + t +
           (close.empty() ? "" : "<mo fence=\"true\" stretchy=\"true\">" + esc(close) + "</mo>") + "</mrow>";
  }
  // {name} of \begin / \end / \text: the raw characters.
  std::string arg_name() {
    skip_space();
    if (i_ >= s_.size() || s_[i_] != '{') {
      fail("expected '{'");
      return {};
    }
    std::size_t e = s_.find('}', i_);
    if (e == std::string_view::npos) {
      fail("a '{' without its '}'");
      return {};
    }
    std::string n(s_.substr(i_ + 1, e - i_ - 1));
    i_ = e + 1;
    return n;
  }

  std::string atom() {
    const char c = s_[i_];
    if (c == '{') return arg();
    if (c == '\\') return command_atom();
    if (std::isalpha(static_cast<unsigned char>(c))) {
      std::size_t b = i_;
      while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
      // one identifier per letter in a product (k_l d), a name in a subscript (v_{tangent})
      std::string_view w = s_.substr(b, i_ - b);
      if (w.size() > 1 && !is_function_name(w)) {
        bool in_group = b > 0 && s_[b - 1] == '{' && i_ < s_.size() && s_[i_] == '}';
        if (!in_group) {
          i_ = b + 1;
          return "<mi>" + esc(w.substr(0, 1)) + "</mi>";
        }
      }
      return "<mi>" + esc(w) + "</mi>";
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t b = i_;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) ||
                                (s_[i_] == '.' && i_ + 1 < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_ + 1])))))
        ++i_;
      return "<mn>" + std::string(s_.substr(b, i_ - b)) + "</mn>";
    }
    if (std::string("+-=<>()[],.|/:;!*").find(c) != std::string::npos) {
      ++i_;
      if (c == '-') return "<mo>\u2212</mo>";
      if (c == '(' || c == ')' || c == '[' || c == ']' || c == '|') return "<mo stretchy=\"false\">" + esc(std::string(1, c)) + "</mo>";
      return "<mo>" + esc(std::string(1, c)) + "</mo>";
    }
    fail("an unexpected character '" + std::string(1, c) + "'");
    return {};
  }

  std::string command_atom() {
    const std::string n = command();
    if (!ok()) return {};
    if (n == "frac") {
      std::string a = arg(), b = arg();
      return "<mfrac>" + a + b + "</mfrac>";
    }
    if (n == "sqrt") return "<msqrt>" + arg() + "</msqrt>";
    if (n == "vec") return "<mover accent=\"true\">" + arg() + "<mo>\u2192</mo></mover>";
    if (n == "text" || n == "mathrm" || n == "textrm") {
      std::string t = arg_name();
      std::string out;
      for (char ch : t) out += ch == ' ' ? "\u00a0" : std::string(1, ch);  // keep the spaces around words
      return "<mtext>" + esc(out) + "</mtext>";
    }
    if (n == "mathbb") {
      std::string t = arg_name();
      static const std::map<std::string, std::string> bb{{"R", "\u211d"}, {"N", "\u2115"}, {"Z", "\u2124"}, {"C", "\u2102"}, {"Q", "\u211a"}};
      auto it = bb.find(t);
      if (it == bb.end()) {
        fail("\\mathbb{" + t + "} is not supported");
        return {};
      }
      return "<mi>" + it->second + "</mi>";
    }
    if (n == "left") {
      std::string open = fence(delimiter());
      std::string body = seq();
      if (!at("\\right")) {
        fail("\\left without \\right");
        return {};
      }
      command();
      std::string close = fence(delimiter());
      return "<mrow>" + open + body + close + "</mrow>";
    }
    if (n == "begin") return environment(arg_name());
    if (std::string w = space_width(n); !w.empty()) return "<mspace width=\"" + w + "\"></mspace>";
    if (n == "!") return "<mrow></mrow>";
    if (is_function_name(n)) return "<mi>" + n + "</mi>";
    auto it = symbols().find(n);
    if (it != symbols().end())
      return std::string("<") + it->second.tag + ">" + it->second.text + "</" + it->second.tag + ">";
    fail("an unknown command \\" + n);
    return {};
  }
};

}  // namespace

MathResult tex_to_mathml(std::string_view tex, bool display) {
  Reader r(tex);
  std::string body = r.read_all();
  MathResult m;
  if (!r.error().empty()) {
    m.error = r.error();
    return m;
  }
  m.mathml = std::string("<math") + (display ? " display=\"block\"" : "") + ">" + body + "</math>";
  return m;
}

}  // namespace shadebook::docs
