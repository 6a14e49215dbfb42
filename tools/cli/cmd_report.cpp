// shadebook report merge: the JSON reports of a run's shards (check --shard K/N, validate --shard
// K/N), one per CI job, joined into the report one unsharded run gives, in any of its formats.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "reports.hpp"
#include "shard.hpp"

namespace shadebook::cli {
namespace {

struct Merge {
  std::vector<std::string> files;
  std::string format = "text", output;
  bool verbose = false;
};

int merge(const Merge& m) {
  if (m.files.empty()) return usage_error("report merge", "no shard reports to merge (the JSON reports of check or validate --shard K/N)");
  std::vector<shard::Input> inputs(m.files.size());
  for (std::size_t i = 0; i < m.files.size(); ++i)
    if (std::string err = shard::read(m.files[i], inputs[i]); !err.empty()) {
      std::fprintf(stderr, "shadebook report merge: %s\n", err.c_str());
      return 2;
    }
  if (std::string err = shard::check_set(inputs); !err.empty()) {
    std::fprintf(stderr, "shadebook report merge: %s\n", err.c_str());
    return 2;
  }
  const std::string tool = inputs.front().report["tool"];
  auto refuse = [&](const char* formats) {
    return usage_error("report merge", "--format " + m.format + ": the shards are " + tool + "'s, whose reports are " + formats);
  };
  if (tool == "shadebook check") {
    if (m.format == "junit" || m.format == "sarif") return refuse("text, json, md or html");
    return check_shard::merge(inputs, m.format, m.output, m.verbose);
  }
  if (tool == "shadebook validate") {
    if (m.format == "html") return refuse("text, json, junit, sarif or md (the portability matrix)");
    return validate_shard::merge(inputs, m.format, m.output);
  }
  std::fprintf(stderr, "shadebook report merge: %s: error: a report of %s, which has no shards (check and validate do)\n",
               m.files.front().c_str(), tool.c_str());
  return 2;
}

Runner define_merge(Definition& d) {
  auto m = std::make_shared<Merge>();
  d.usage("shadebook report merge [--format F] [-o FILE] SHARD.json...");
  d.description(
      "Joins the JSON reports of every shard of one run (shadebook check --shard K/N, shadebook validate\n"
      "--shard K/N, one per CI job) into the report one unsharded run gives, in any format of that\n"
      "command: the same cells or files, results and order (the seconds are the slowest shard's).\n"
      "The shards must all be there, once each, of one run: the same settings, library or inputs.");
  d.choice("--format", m->format, {"text", "json", "md", "html", "junit", "sarif"},
           "text (default), json; check: md, html; validate: junit, sarif, md (the\n"
           "portability matrix)",
           "format", "F");
  d.output(m->output, "write the report to FILE, atomically (default: standard output)");
  d.flag("-v,--verbose", m->verbose, "check's text report with the whole matrix, as check --verbose writes it");
  d.positionals("SHARD.json", m->files);
  d.footer("exit status: 0 the merged run passes, 1 it does not, 2 usage errors or shard reports that do not fit together");
  return [m] { return merge(*m); };
}

Runner define(Definition& d) {
  d.usage("shadebook report <action>");
  d.subcommand_noun("action");
  d.subcommand("merge", "join the JSON reports of a run's shards (check or validate --shard K/N) into one report", define_merge);
  return nullptr;
}

Registration reg{"report", "work with reports: merge the shards of a check or validate run", define};

}  // namespace
}  // namespace shadebook::cli
