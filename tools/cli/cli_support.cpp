// tools/cli/cli_support.cpp: the shared command-line layer (see cli_support.hpp): the CLI11 App
// tree of every command, its help layout, its usage errors and the bash completion script.
#include "cli_support.hpp"

#include "shadebook/io/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <utility>

namespace shadebook::cli {

namespace {

std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}

// A value the layer rejects while parsing: a usage error with exactly this text.
struct BadValue : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::vector<std::string> split(const std::string& s, const std::string& seps) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i <= s.size()) {
    std::size_t j = s.find_first_of(seps, i);
    if (j == std::string::npos) j = s.size();
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

std::string command_name(const std::string& path) { return path.empty() ? "shadebook" : "shadebook " + path; }

// Optimal string alignment distance (Levenshtein with adjacent transpositions).
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The candidate nearest to `word` when it is near enough to be a slip ("--taregts" -> "--targets",
// "--target" -> "--targets", "chek" -> "check"), or a unique longer name it starts ("--str").
std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  std::string core = word.substr(std::min(word.find_first_not_of('-'), word.size()));
  const std::size_t allowed = std::clamp<std::size_t>(core.size() / 3, 1, 3);
  if (best_d <= allowed) return best;
  if (core.size() >= 3) {
    std::vector<std::string> starts;
    for (const auto& c : candidates)
      if (c.size() > word.size() && c.compare(0, word.size(), word) == 0) starts.push_back(c);
    if (starts.size() == 1) return starts[0];
  }
  return "";
}

void configure(CLI::App& app) {
  app.allow_extras();
  app.set_help_flag("-h,--help", "this text");
  // A name given as a positional is an operand, never a sibling command ("shadebook validate render").
  app.require_subcommand(0, 1);
}

bool parse_u64(const std::string& s, std::uint64_t& out) {
  if (s.empty() || s[0] == '-' || s[0] == '+' || s[0] == ' ') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 0);
  if (errno != 0 || end == s.c_str() || *end != '\0') return false;
  out = v;
  return true;
}

}  // namespace

Registration::Registration(std::string_view name, std::string_view summary, DefineFn define) {
  registry().push_back({name, summary, define});
  std::sort(registry().begin(), registry().end(), [](const Command& a, const Command& b) { return a.name < b.name; });
}

const std::vector<Command>& commands() { return registry(); }

int usage_error(std::string_view command, std::string_view message) {
  std::fprintf(stderr, "shadebook %.*s: error: %.*s\n", static_cast<int>(command.size()), command.data(),
               static_cast<int>(message.size()), message.data());
  std::fprintf(stderr, "run 'shadebook %.*s --help' for its options\n", static_cast<int>(command.size()),
               command.data());
  return 2;
}

// --- Definition --------------------------------------------------------------------------------

Definition::Definition(Program& program, CLI::App& app, std::string path)
    : program_(program), app_(app), path_(std::move(path)) {}

Definition& Definition::usage(std::string text) {
  program_.node(path_).usage = std::move(text);
  return *this;
}
Definition& Definition::description(std::string text) {
  program_.node(path_).description = std::move(text);
  return *this;
}
Definition& Definition::footer(std::string text) {
  program_.node(path_).footer = std::move(text);
  return *this;
}
Definition& Definition::subcommand_noun(std::string noun) {
  program_.node(path_).noun = std::move(noun);
  return *this;
}

CLI::Option* Definition::add(const std::string& names, const std::string& metavar, const std::string& help,
                             bool takes_value, const std::function<void(const std::string&)>& set, Complete complete,
                             std::vector<std::string> values, bool repeat) {
  Program::Node& n = program_.node(path_);
  OptionInfo info;
  std::vector<std::string> cli_names;
  for (const std::string& name : split(names, ",")) {
    info.names.push_back(name);
    if (name.size() > 2 && name[0] == '-' && name[1] != '-') {
      // "-MD": CLI11 short names are one letter; the layer rewrites the word before parsing.
      n.aliases[name] = "-" + name;
      cli_names.push_back("-" + name);
    } else {
      cli_names.push_back(name);
    }
  }
  info.shown = join(info.names, ", ") + (takes_value ? " " + metavar : "");
  info.complete = complete;
  info.values = std::move(values);
  info.takes_value = takes_value;
  CLI::Option* opt = nullptr;
  if (takes_value) {
    opt = app_.add_option(join(cli_names, ","), help);
    opt->allow_extra_args(false);  // one value per occurrence: "-I a file.frag" leaves file.frag alone
    opt->multi_option_policy(repeat ? CLI::MultiOptionPolicy::TakeAll : CLI::MultiOptionPolicy::TakeLast);
    opt->each(set);
  } else {
    opt = app_.add_flag_function(
        join(cli_names, ","), [set](std::int64_t count) { set(count > 0 ? "1" : ""); }, help);
    opt->disable_flag_override();  // "--strict=banana" is a usage error, not a value to convert
  }
  n.options.emplace_back(opt, std::move(info));
  return opt;
}

CLI::Option* Definition::flag(const std::string& names, bool& into, const std::string& help) {
  return add(names, "", help, false, [&into](const std::string& v) { into = !v.empty(); }, Complete::none);
}

CLI::Option* Definition::text(const std::string& names, std::string& into, const std::string& metavar,
                              const std::string& help, Complete complete) {
  if (complete == Complete::file) program_.node(path_).input_texts.push_back(&into);
  return add(names, metavar, help, true, [&into](const std::string& v) { into = v; }, complete);
}

CLI::Option* Definition::texts(const std::string& names, std::vector<std::string>& into, const std::string& metavar,
                               const std::string& help, Complete complete) {
  if (complete == Complete::file) program_.node(path_).input_lists.push_back(&into);
  return add(names, metavar, help, true, [&into](const std::string& v) { into.push_back(v); }, complete, {}, true);
}

CLI::Option* Definition::output(std::string& into, const std::string& help, const std::string& names,
                                const std::string& metavar) {
  program_.node(path_).outputs.push_back({&into, split(names, ",").back(), metavar == "DIR"});
  return add(names, metavar, help, true, [&into](const std::string& v) { into = v; }, Complete::file);
}

CLI::Option* Definition::choice_impl(const std::string& names, const std::vector<std::string>& values,
                                     const std::string& help, const std::string& noun, const std::string& metavar,
                                     std::function<void(const std::string&)> set) {
  const std::string what = !noun.empty() ? noun : split(names, ",").front().substr(split(names, ",").front().find_first_not_of('-'));
  auto check = [values, what, set](const std::string& v) {
    if (std::find(values.begin(), values.end(), v) == values.end())
      throw BadValue("unknown " + what + " '" + v + "' (" + join(values, ", ") + ")");
    set(v);
  };
  return add(names, metavar.empty() ? join(values, "|") : metavar, help, true, check, Complete::words, values);
}

CLI::Option* Definition::choice(const std::string& names, std::string& into, std::vector<std::string> values,
                                const std::string& help, const std::string& noun, const std::string& metavar) {
  return choice_impl(names, values, help, noun, metavar, [&into](const std::string& v) { into = v; });
}

CLI::Option* Definition::list(const std::string& names, std::vector<std::string>& into, std::vector<std::string> values,
                              const std::string& metavar, const std::string& help, const std::string& noun) {
  const std::string shown = split(names, ",").front();
  const std::string what = !noun.empty() ? noun : shown.substr(shown.find_first_not_of('-'));
  auto set = [&into, values, what, shown](const std::string& v) {
    const std::vector<std::string> words = split(v, ", ");
    if (words.empty()) throw BadValue(shown + " needs at least one " + what);
    for (const auto& w : words) {
      if (std::find(values.begin(), values.end(), w) == values.end())
        throw BadValue("unknown " + what + " '" + w + "' (" + join(values, " ") + ")");
      if (std::find(into.begin(), into.end(), w) == into.end()) into.push_back(w);
    }
  };
  return add(names, metavar, help, true, set, Complete::list, values, true);
}

CLI::Option* Definition::targets(const std::string& names, std::vector<pp::Target>& into, const std::string& metavar,
                                 const std::string& help) {
  std::vector<std::string> values;
  for (pp::Target t : pp::all_targets) values.emplace_back(pp::target_name(t));
  const std::string shown = split(names, ",").front();
  auto set = [&into, values, shown](const std::string& v) {
    const std::vector<std::string> words = split(v, ", ");
    if (words.empty()) throw BadValue(shown + " needs at least one target");
    for (const auto& w : words) {
      auto t = pp::parse_target(w);
      if (!t) throw BadValue("unknown target '" + w + "' (" + join(values, " ") + ")");
      if (std::find(into.begin(), into.end(), *t) == into.end()) into.push_back(*t);
    }
  };
  return add(names, metavar, help, true, set, Complete::list, values, true);
}

CLI::Option* Definition::number_impl(const std::string& names, std::uint64_t lo, std::uint64_t hi,
                                     const std::string& metavar, const std::string& help, const std::string& what,
                                     std::function<void(std::uint64_t)> set) {
  const std::string shown = split(names, ",").front();
  auto check = [lo, hi, what, shown, set](const std::string& v) {
    std::uint64_t n = 0;
    if (!parse_u64(v, n) || n < lo || n > hi) {
      const std::string range = hi == UINT64_MAX ? "at least " + std::to_string(lo)
                                                 : std::to_string(lo) + " to " + std::to_string(hi);
      if (!what.empty()) throw BadValue(shown + " " + v + ": " + what + " must be " + range);
      throw BadValue(shown + " takes a number (" + range + "), not '" + v + "'");
    }
    set(n);
  };
  return add(names, metavar, help, true, check, Complete::none);
}

CLI::Option* Definition::number(const std::string& names, std::uint64_t& into, std::uint64_t lo, std::uint64_t hi,
                                const std::string& metavar, const std::string& help, const std::string& what) {
  return number_impl(names, lo, hi, metavar, help, what, [&into](std::uint64_t v) { into = v; });
}

CLI::Option* Definition::positionals(const std::string& name, std::vector<std::string>& into, Complete complete) {
  Program::Node& n = program_.node(path_);
  n.operands = name;
  n.operand_complete = complete;
  if (complete == Complete::file) n.input_lists.push_back(&into);
  return app_.add_option("operands", into, name);
}

void Definition::arguments(std::vector<std::string>& into) { program_.node(path_).arguments = &into; }

void Definition::subcommand(const std::string& name, const std::string& summary, Define define) {
  Program::Node& n = program_.declare(app_, path_, name, summary);
  Definition d(program_, *n.app, n.path);
  Runner runner = define(d);
  program_.node(d.path_).runner = std::move(runner);
}

// --- Program -----------------------------------------------------------------------------------

Program::Program() : root_(std::make_unique<CLI::App>("", "shadebook")) {
  configure(*root_);
  Node& root = node("");
  root.app = root_.get();
  root.usage = "shadebook <command> [options]";
  root.footer = "'shadebook <command> --help' describes each one.";
  // Every command is declared (its name, its summary, its CLI11 App) but its options are defined
  // when it is first needed: a run of one command (a build system's `include` once per file)
  // builds its own definitions, not those of every command (define).
  for (const Command& c : commands()) declare(*root_, "", std::string(c.name), std::string(c.summary)).pending = c.define;
}

Program::Node& Program::declare(CLI::App& parent, const std::string& parent_path, const std::string& name,
                                const std::string& summary) {
  CLI::App* sub = parent.add_subcommand(name, summary);
  configure(*sub);
  Node& n = node(parent_path.empty() ? name : parent_path + " " + name);
  n.app = sub;
  n.summary = summary;
  node(parent_path).subcommands.push_back(name);
  return n;
}

void Program::define(const std::string& name) {
  auto it = nodes_.find(name);
  if (it == nodes_.end() || !it->second.pending) return;
  const Definition::Define make = std::exchange(it->second.pending, nullptr);
  Definition d(*this, *it->second.app, name);
  Runner runner = make(d);
  node(name).runner = std::move(runner);
}

void Program::define_all() {
  for (const std::string& name : std::vector<std::string>(node("").subcommands)) define(name);
}

Program::Node& Program::node(const std::string& path) {
  Node& n = nodes_[path];
  n.path = path;
  return n;
}

const Program::Node* Program::find(const std::string& path) const {
  auto it = nodes_.find(path);
  return it == nodes_.end() ? nullptr : &it->second;
}

std::string Program::help(const std::string& path) {
  define(path.substr(0, path.find(' ')));
  const Node* n = find(path);
  return n ? help(*n) : "";
}

std::string Program::help(const Node& n) const {
  std::string o;
  const std::vector<std::string> usage = split(n.usage.empty() ? command_name(n.path) + " [options]" : n.usage, "\n");
  for (std::size_t i = 0; i < usage.size(); ++i) o += (i == 0 ? "usage: " : "       ") + usage[i] + "\n";
  if (!n.description.empty()) o += "\n" + n.description + (n.description.back() == '\n' ? "" : "\n");
  if (!n.subcommands.empty()) {
    o += "\n" + n.noun + "s:\n";
    for (const auto& s : n.subcommands) {
      const Node* c = find(n.path.empty() ? s : n.path + " " + s);
      std::string row = "  " + s;
      row.resize(std::max<std::size_t>(row.size() + 1, 13), ' ');
      o += row + (c ? c->summary : "") + "\n";
    }
  }
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& [opt, info] : n.options) rows.emplace_back(info.shown, opt->get_description());
  if (!n.options.empty() || n.subcommands.empty()) rows.emplace_back("-h, --help", "this text");
  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  width = std::min<std::size_t>(width, 24) + 2;
  if (!n.options.empty() || n.subcommands.empty()) {
    o += "\noptions:\n";
    for (const auto& [shown, text] : rows) {
      std::string line = "  " + shown;
      const std::vector<std::string> lines = split(text, "\n");
      if (line.size() > width) {  // a long name: its text starts on the next line
        o += line + "\n";
        line.clear();
      }
      for (std::size_t i = 0; i < std::max<std::size_t>(lines.size(), 1); ++i) {
        line.resize(width + 2, ' ');
        o += line + (i < lines.size() ? lines[i] : "") + "\n";
        line.clear();
      }
    }
  }
  if (!n.footer.empty()) o += "\n" + n.footer + (n.footer.back() == '\n' ? "" : "\n");
  return o;
}

int Program::usage_failure(const Node& n, const std::string& message) const {
  const std::string name = command_name(n.path);
  std::fprintf(stderr, "%s: error: %s\n", name.c_str(), message.c_str());
  if (n.path.empty()) std::fputs(help(n).c_str(), stderr);
  else std::fprintf(stderr, "run '%s --help' for its options\n", name.c_str());
  return 2;
}

int Program::run(std::vector<std::string> args) {
  const Node& root = *find("");
  if (args.empty()) {
    std::fputs(help(root).c_str(), stderr);
    return 2;
  }
  if (args[0] == "help") {  // "shadebook help [COMMAND...]"
    if (args.size() > 1) define(args[1]);
    std::string path;
    for (std::size_t i = 1; i < args.size(); ++i) path += (path.empty() ? "" : " ") + args[i];
    const Node* n = find(path);
    if (!n) return usage_failure(root, "no command '" + path + "'");
    std::fputs(help(*n).c_str(), stdout);
    return 0;
  }
  define(args[0]);
  // The command the words name, and its compiler-style names ("-MD") as CLI11 knows them.
  std::string path;
  std::size_t first = 0;
  for (; first < args.size(); ++first) {
    const Node* n = find(path);
    if (!n || std::find(n->subcommands.begin(), n->subcommands.end(), args[first]) == n->subcommands.end()) break;
    path += (path.empty() ? "" : " ") + args[first];
  }
  const Node& target = *find(path);
  if (target.arguments) target.arguments->assign(args.begin() + static_cast<std::ptrdiff_t>(first), args.end());
  std::string words;  // the command's words as given, for run_guarded's message
  for (std::size_t i = first; i < args.size(); ++i) words += (words.empty() ? "" : " ") + args[i];
  // "-o=F": CLI11 (as getopt) would take "=F" as the value, and "-j=2" is refused as not a number;
  // both are the same mistake, said once.
  for (std::size_t i = first; i < args.size() && args[i] != "--"; ++i)
    if (args[i].size() > 2 && args[i][0] == '-' && args[i][1] != '-' && args[i][2] == '=')
      return usage_failure(target, "'" + args[i] + "': a one-letter option takes its value as " + args[i].substr(0, 2) +
                                       args[i].substr(3) + " or " + args[i].substr(0, 2) + " " + args[i].substr(3) +
                                       ", not with '='");
  for (std::size_t i = first; i < args.size() && args[i] != "--"; ++i) {
    for (const auto& [alias, name] : target.aliases) {
      if (args[i] == alias) args[i] = name;
      else if (args[i].compare(0, alias.size() + 1, alias + "=") == 0) args[i] = name + args[i].substr(alias.size());
    }
    // "--prefix=": the empty value (CLI11 would take the next word for it).
    if (args[i].size() > 3 && args[i].compare(0, 2, "--") == 0 && args[i].back() == '=') {
      const std::string name = args[i].substr(0, args[i].size() - 1);
      bool takes_value = false;
      for (const auto& [opt, info] : target.options)
        if (info.takes_value && opt->check_name(name)) takes_value = true;
      if (takes_value) {
        args[i] = name;
        args.insert(args.begin() + static_cast<std::ptrdiff_t>(i) + 1, "");
        ++i;
      }
    }
  }
  auto shown_name = [&](const Node& n, std::string name) {
    for (const auto& [alias, cli] : n.aliases)
      if (cli == name) return alias;
    return name;
  };
  auto deepest = [&]() -> const Node& {
    const CLI::App* app = root_.get();
    std::string p;
    while (!app->get_subcommands().empty()) {
      app = app->get_subcommands().front();
      p += (p.empty() ? "" : " ") + app->get_name();
    }
    return *find(p);
  };

  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    root_->parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::fputs(help(deepest()).c_str(), stdout);
    return 0;
  } catch (const BadValue& e) {
    return usage_failure(deepest(), e.what());
  } catch (const CLI::ParseError& e) {
    const Node& n = deepest();
    std::string m = e.what();
    // "--format: 1 required TEXT missing": the option came last, without its value.
    const std::size_t colon = m.find(": ");
    if (colon != std::string::npos && m.size() > 8 && m.compare(m.size() - 8, 8, " missing") == 0 &&
        m.find(" required ") != std::string::npos)
      m = shown_name(n, m.substr(0, colon)) + " needs a value";
    // "strict was given a disallowed flag override": a flag given a value.
    const std::string override_text = " was given a disallowed flag override";
    if (const std::size_t at = m.find(override_text); at != std::string::npos) {
      std::string flag = m.substr(0, at);
      if (flag.rfind("-", 0) != 0) flag = (flag.size() == 1 ? "-" : "--") + flag;
      m = shown_name(n, flag) + " takes no value";
    }
    return usage_failure(n, m);
  } catch (const std::exception& e) {  // what CLI11 lets through (a conversion it could not make)
    return usage_failure(deepest(), e.what());
  }

  // Words no option took: the first one is the error, with the nearest name when it looks mistyped.
  std::string p;
  for (const CLI::App* app = root_.get();;) {
    const Node& n = *find(p);
    for (const std::string& w : app->remaining()) {
      if (w == "--") continue;
      if (w.size() > 1 && w[0] == '-') {
        std::vector<std::string> names{"--help", "-h"};
        for (const auto& o : n.options) names.insert(names.end(), o.second.names.begin(), o.second.names.end());
        const std::string typed = w.substr(0, w.find('='));
        const std::string near = nearest(shown_name(n, typed), names);
        return usage_failure(n, "unknown option '" + shown_name(n, typed) + "'" +
                                    (near.empty() ? "" : "; did you mean '" + near + "'?"));
      }
      if (!n.subcommands.empty()) {
        const std::string near = nearest(w, n.subcommands);
        return usage_failure(n, "unknown " + n.noun + " '" + w + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
      }
      return usage_failure(n, "unexpected argument '" + w + "'");
    }
    if (app->get_subcommands().empty()) break;
    app = app->get_subcommands().front();
    p += (p.empty() ? "" : " ") + app->get_name();
  }
  const Node& n = deepest();
  if (!n.runner) {  // a command made of subcommands, given none
    std::fputs(help(n).c_str(), stderr);
    return 2;
  }
  // Every output, before any work: one that cannot be written, or that is one of the inputs, is
  // refused with nothing written (a run that fails later leaves no part of its outputs either).
  std::vector<std::string> inputs;
  for (const std::string* t : n.input_texts)
    if (!t->empty()) inputs.push_back(*t);
  for (const auto* l : n.input_lists) inputs.insert(inputs.end(), l->begin(), l->end());
  // An output that cannot be written exits 1, as a failed write always did; one that would
  // replace an input, or is given twice, is a usage error (2).
  for (std::size_t i = 0; i < n.outputs.size(); ++i) {
    const std::string& out = *n.outputs[i].value;
    if (out.empty()) continue;
    if (std::string why = io::check_output(out, {}, n.outputs[i].folder); !why.empty()) {
      std::fprintf(stderr, "shadebook %s: error: %s\n", n.path.c_str(), why.c_str());
      return 1;
    }
    std::string why = io::check_output(out, inputs, n.outputs[i].folder);
    for (std::size_t k = 0; k < i && why.empty(); ++k)
      if (*n.outputs[k].value == out && out != "-" && io::not_regular(out).empty())
        why = "cannot write '" + out + "': it is given to both " + n.outputs[k].name + " and " + n.outputs[i].name;
    if (!why.empty()) {
      std::fprintf(stderr, "shadebook %s: error: %s\n", n.path.c_str(), why.c_str());
      return 2;
    }
  }
  return run_guarded(n, words);
}

// The command itself, with the last word on what it did not catch: running out of memory (an
// input too large for this machine) or any other exception is an error naming the command and its
// operands, exit 2, never an abort.
int Program::run_guarded(const Node& n, const std::string& words) const {
  auto given = [&] {
    return words.empty() ? std::string() : " (given: " + (words.size() > 200 ? words.substr(0, 197) + "..." : words) + ")";
  };
  try {
    return n.runner();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "shadebook %s: error: out of memory%s; nothing written\n", n.path.c_str(), given().c_str());
  } catch (const std::length_error&) {
    std::fprintf(stderr, "shadebook %s: error: out of memory%s; nothing written\n", n.path.c_str(), given().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadebook %s: error: %s%s\n", n.path.c_str(), e.what(), given().c_str());
  }
  return 2;
}

Program& program() {
  static Program p;
  return p;
}

// --- bash completion ---------------------------------------------------------------------------

namespace {

std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

}  // namespace

std::string Program::bash_completion() {
  define_all();
  std::string words, values, operands;
  for (const auto& [path, n] : nodes_) {
    std::vector<std::string> w = n.subcommands;
    for (const auto& o : n.options) w.insert(w.end(), o.second.names.begin(), o.second.names.end());
    w.insert(w.end(), {"-h", "--help"});
    words += "    " + quote(path) + ") echo " + quote(join(w, " ")) + " ;;\n";
    for (const auto& [opt, info] : n.options) {
      if (!info.takes_value) continue;
      std::string kind;
      switch (info.complete) {
        case Complete::none: kind = "none"; break;
        case Complete::file: kind = "file"; break;
        case Complete::dir: kind = "dir"; break;
        case Complete::words: kind = "words " + join(info.values, " "); break;
        case Complete::list: kind = "list " + join(info.values, " "); break;
      }
      for (const auto& name : info.names) values += "    " + quote(path + " " + name) + ") echo " + quote(kind) + " ;;\n";
    }
    if (!n.operands.empty())
      operands += "    " + quote(path) + ") echo " + (n.operand_complete == Complete::dir ? "dir" : "file") + " ;;\n";
  }
  return R"SH(# bash completion for shadebook: every command, option and enumerated value.
# Generated by 'shadebook completion bash' from the program's own option definitions
# (tools/cli/cli_support.hpp); do not edit. Installed as share/bash-completion/completions/shadebook;
# to try it from a build: source <(build/tools/cli/shadebook completion bash)

# The subcommands and options of a command path ('' for the program, 'bench check').
_shadebook_words() {
  case $1 in
)SH" + words + R"SH(  esac
}

# What an option's value is: none (it takes a free value), file, dir, 'words V...', 'list V...'
# (comma-separated); empty when the option takes no value.
_shadebook_value() {
  case "$1 $2" in
)SH" + values + R"SH(  esac
}

# What the operands of a command path are: file, dir, or empty (none).
_shadebook_operands() {
  case $1 in
)SH" + operands + R"SH(  esac
}

# _shadebook_offer KIND PREFIX CURRENT: fill COMPREPLY for a value of KIND.
_shadebook_offer() {
  local kind=$1 prefix=$2 cur=$3 head=
  case $kind in
    file) COMPREPLY=($(compgen -f -P "$prefix" -- "$cur")) ;;
    dir) COMPREPLY=($(compgen -d -P "$prefix" -- "$cur")) ;;
    words\ *) COMPREPLY=($(compgen -W "${kind#words }" -P "$prefix" -- "$cur")) ;;
    list\ *)
      # complete the last element of "a,b,c"
      if [[ $cur == *,* ]]; then head=${cur%,*},; cur=${cur##*,}; fi
      COMPREPLY=($(compgen -W "${kind#list }" -P "$prefix$head" -- "$cur")) ;;
    *) COMPREPLY=() ;;
  esac
}

_shadebook() {
  local cur=${COMP_WORDS[COMP_CWORD]} path= i=1 w subs
  # The command path: the leading words that name commands.
  while (( i < COMP_CWORD )); do
    w=${COMP_WORDS[i]}
    subs=" $(_shadebook_words "$path") "
    [[ $w != -* && $subs == *" $w "* ]] || break
    path=${path:+$path }$w
    (( i++ ))
  done
  local prev= before=
  (( COMP_CWORD >= 1 )) && prev=${COMP_WORDS[COMP_CWORD-1]}
  (( COMP_CWORD >= 2 )) && before=${COMP_WORDS[COMP_CWORD-2]}
  # "--opt=VALUE": bash splits it at '=' (COMP_WORDBREAKS) into --opt, =, VALUE ...
  if [[ $cur == = && $prev == -* ]]; then
    _shadebook_offer "$(_shadebook_value "$path" "$prev")" "" ""
    return 0
  fi
  if [[ $prev == = && $before == -* ]]; then
    _shadebook_offer "$(_shadebook_value "$path" "$before")" "" "$cur"
    return 0
  fi
  # ... unless '=' was taken out of COMP_WORDBREAKS.
  if [[ $cur == -*=* ]]; then
    _shadebook_offer "$(_shadebook_value "$path" "${cur%%=*}")" "${cur%%=*}=" "${cur#*=}"
    return 0
  fi
  # "--opt VALUE"
  if [[ $prev == -* ]]; then
    local kind
    kind=$(_shadebook_value "$path" "$prev")
    if [[ -n $kind ]]; then
      _shadebook_offer "$kind" "" "$cur"
      return 0
    fi
  fi
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(_shadebook_words "$path")" -- "$cur"))
    COMPREPLY=($(for w in "${COMPREPLY[@]}"; do [[ $w == -* ]] && echo "$w"; done))
    return 0
  fi
  local words
  words=$(_shadebook_words "$path")
  local commands=
  for w in $words; do [[ $w != -* ]] && commands+=" $w"; done
  if [[ -n $commands ]]; then
    COMPREPLY=($(compgen -W "$commands" -- "$cur"))
    return 0
  fi
  _shadebook_offer "$(_shadebook_operands "$path")" "" "$cur"
  return 0
}
complete -o filenames -F _shadebook shadebook
)SH";
}

void CacheChoice::define(Definition& d) {
  d.text("--cache", dir, "DIR",
         "the results cache: what was made from the same inputs before is read from DIR\n"
         "instead of made again (default $XDG_CACHE_HOME/shadebook, else\n"
         "~/.cache/shadebook; docs/cache.md)",
         Complete::dir);
  d.flag("--no-cache", off, "neither read nor write the results cache");
}

std::unique_ptr<cache::Store> CacheChoice::open(std::string_view command, std::string& usage) const {
  if (off && !dir.empty()) {
    usage = "--cache and --no-cache together: give one";
    return nullptr;
  }
  // SHADEBOOK_NO_CACHE=1 (as CCACHE_DISABLE): no cache unless --cache names one.
  const char* env_off = std::getenv("SHADEBOOK_NO_CACHE");
  if (off || (dir.empty() && env_off && *env_off && std::string_view(env_off) != "0")) return nullptr;
  auto store = std::make_unique<cache::Store>(cache::Options{dir.empty() ? cache::default_dir() : dir});
  if (!store->on())
    std::fprintf(stderr, "shadebook %.*s: warning: %s; it runs without the cache\n", static_cast<int>(command.size()),
                 command.data(), store->problem().c_str());
  return store;
}

void finish_cache(cache::Store* store, std::string_view command) {
  if (!store) return;
  // A folder that could not be used at all was said when the store was made.
  std::string why = store->finish();
  if (!why.empty() && store->opened())
    std::fprintf(stderr, "shadebook %.*s: warning: %s\n", static_cast<int>(command.size()), command.data(), why.c_str());
}

}  // namespace shadebook::cli
