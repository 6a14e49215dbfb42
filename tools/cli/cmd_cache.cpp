// shadebook cache stats|clear|verify: the results cache that check and validate keep
// (tools/cache, docs/cache.md).
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "shadebook/cache/cache.hpp"

namespace shadebook::cli {
namespace {

struct Where {
  std::string dir;  // --cache DIR
  std::string folder() const { return dir.empty() ? cache::default_dir() : dir; }
};

void define_where(Definition& d, Where& w) {
  d.text("--cache", w.dir, "DIR", "the results cache (default $XDG_CACHE_HOME/shadebook, else ~/.cache/shadebook)",
         Complete::dir);
}

std::string bytes_text(std::uint64_t b) {
  char buf[64];
  if (b >= (std::uint64_t{1} << 20)) std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(b) / (1 << 20));
  else std::snprintf(buf, sizeof buf, "%.1f KiB", static_cast<double>(b) / 1024);
  return buf;
}

Runner define_stats(Definition& d) {
  auto w = std::make_shared<Where>();
  d.usage("shadebook cache stats [--cache DIR]");
  d.description("What the results cache holds and how often it was used: its entries and size, and the hits,\n"
                "misses and stores of every check and validate run that used it.");
  define_where(d, *w);
  d.footer("exit status: 0, 1 when the folder cannot be used");
  return [w] {
    cache::Store store(cache::Options{w->folder()});
    if (!store.on()) {
      std::fprintf(stderr, "shadebook cache stats: error: %s\n", store.problem().c_str());
      return 1;
    }
    const cache::Stats s = store.stats();
    const std::uint64_t asked = s.total.hits + s.total.misses;
    std::printf("results cache %s\n", store.dir().c_str());
    std::printf("  entries  %llu (%s)\n", static_cast<unsigned long long>(s.entries), bytes_text(s.bytes).c_str());
    std::printf("  hits     %llu", static_cast<unsigned long long>(s.total.hits));
    if (asked > 0) std::printf(" (%.1f%%)", 100.0 * static_cast<double>(s.total.hits) / static_cast<double>(asked));
    std::printf("\n  misses   %llu\n  stored   %llu\n  damaged  %llu (found and removed)\n",
                static_cast<unsigned long long>(s.total.misses), static_cast<unsigned long long>(s.total.stored),
                static_cast<unsigned long long>(s.total.damaged));
    return 0;
  };
}

Runner define_clear(Definition& d) {
  auto w = std::make_shared<Where>();
  d.usage("shadebook cache clear [--cache DIR]");
  d.description("Removes every entry of the results cache and its totals.");
  define_where(d, *w);
  d.footer("exit status: 0, 1 when the folder cannot be used or an entry cannot be removed");
  return [w] {
    cache::Store store(cache::Options{w->folder()});
    std::string why = store.on() ? store.clear() : store.problem();
    if (!why.empty()) {
      std::fprintf(stderr, "shadebook cache clear: error: %s\n", why.c_str());
      return 1;
    }
    std::printf("cleared the results cache %s\n", store.dir().c_str());
    return 0;
  };
}

struct Verify {
  Where where;
  std::size_t sample = 50;
  std::vector<std::string> check_args;
};

Runner define_verify(Definition& d) {
  auto v = std::make_shared<Verify>();
  d.usage("shadebook cache verify [--cache DIR] [-n N] [-- CHECK-OPTIONS...]");
  d.description(
      "Runs shadebook check with the results cache, and runs N of the functions x configurations it finds\n"
      "stored again (a choice made from the check's --seed), comparing their cells with the stored ones.\n"
      "It never differs: a difference means the cache's key misses an input of the result, a bug to\n"
      "report, and the command fails naming the function and configuration. Options after -- are the\n"
      "check's (--backend, --glsl, --filter, ...).");
  define_where(d, v->where);
  d.number("-n,--sample", v->sample, 1, 1000000, "N", "how many stored functions x configurations to run again (default 50)");
  d.positionals("CHECK-OPTIONS", v->check_args, Complete::none);
  d.footer("exit status: 0 every one agrees (and the check passes), 1 a difference or a failing check, 2 usage errors");
  return [v] {
    // The check itself, in this process's place: one code path for the run and its comparison.
    std::vector<std::string> args{"shadebook", "check", "--cache-verify", std::to_string(v->sample)};
    if (!v->where.dir.empty()) args.insert(args.end(), {"--cache", v->where.dir});
    args.insert(args.end(), v->check_args.begin(), v->check_args.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    ::execv("/proc/self/exe", argv.data());
    std::perror("shadebook cache verify: error: cannot run shadebook check");
    return 1;
  };
}

Runner define(Definition& d) {
  d.usage("shadebook cache <action>");
  d.subcommand_noun("action");
  d.subcommand("stats", "what the results cache holds, its hits and misses", define_stats);
  d.subcommand("clear", "remove every entry of the results cache", define_clear);
  d.subcommand("verify", "run stored check results again and fail if any differs", define_verify);
  return nullptr;
}

Registration reg{"cache", "the results cache of check and validate: stats, clear, verify", define};

}  // namespace
}  // namespace shadebook::cli
