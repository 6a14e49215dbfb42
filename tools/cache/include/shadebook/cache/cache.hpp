// shadebook/cache/cache.hpp: the results cache. A result that is a deterministic function of its
// inputs (a check cell, a validate unit) is stored under a digest of those inputs and reused, as
// ccache stores an object file under a digest of the compiler, its options and the preprocessed
// source. docs/cache.md says what each key covers.
//
// The cache is a folder of entries, one file each, that several jobs on one machine may read and
// write at once: an entry is written beside its place and renamed into it (a reader sees the old
// entry or the new one, never a part), and it carries its own length and digest, so that a
// truncated or damaged entry is a miss (and is removed), never a result. Size is bounded: the
// entries used least recently go first (an entry's modification time is its last use).
//
// The cache is never in the way: a folder that cannot be made, read or written, or a disk that
// fills, turns the cache off for the rest of the run (problem() says why, once), and the run goes
// on without it.
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadebook::cache {

// A key: named parts, in order. Each part is digested as it is added (a key stays small however
// large its parts: a kernel's text, a reference's expected values), and the key's digest is that of
// the list of names and part digests. The name says what a part is, for `describe`.
class Key {
 public:
  explicit Key(std::string_view kind);  // "check", "validate": a folder of its own in the cache
  Key& add(std::string_view name, std::string_view value);
  Key& add(std::string_view name, std::uint64_t value);
  // A part given as its digest already (what digest() returns), for a part shared by many keys
  // (the program, an engine) that is digested once.
  Key& add_digest(std::string_view name, std::string digest);
  const std::string& kind() const { return kind_; }
  // 32 hex digits: XXH3's 128-bit digest of the parts.
  std::string digest() const;
  // The parts' names and the digest of each ("kernel 0123..."), one per line: what a key was made
  // of, for a test or a person asking why an entry missed.
  std::string describe() const;

 private:
  std::string kind_;
  std::vector<std::pair<std::string, std::string>> parts_;  // name, digest of its value
};

// XXH3-128 of `data`, as 32 hex digits.
std::string digest(std::string_view data);

// The digest of the running program's own bytes (/proc/self/exe), made once per process: what a
// key says of the code that made a result (its compiled-in references, glslang, the budget model).
const std::string& program_identity();
// What identifies a file without reading it, as ccache identifies a compiler: "PATH -> REALPATH
// SIZE MTIME INODE" ("PATH missing" when it is not there).
std::string file_identity(const std::string& path);

// The default cache folder: $XDG_CACHE_HOME/shadebook, else $HOME/.cache/shadebook; "" when
// neither is set (the cache is then off unless a folder is given).
std::string default_dir();

struct Options {
  std::string dir;                              // the folder (made where missing)
  std::uint64_t max_bytes = std::uint64_t{1} << 30;  // trim() keeps the entries under this
};

// What a run did with the cache.
struct Counts {
  std::uint64_t hits = 0, misses = 0, stored = 0, damaged = 0;
};

// What the folder holds (`shadebook cache stats`).
struct Stats {
  std::uint64_t entries = 0, bytes = 0;
  Counts total;  // over every run that finished since the folder was made or cleared
};

class Store {
 public:
  // A store that is off (no folder): every get misses, put does nothing.
  Store() = default;
  // Opens `o.dir`, making it where missing; when it cannot be used, the store is off and
  // problem() says why ("cannot use the results cache '/x': it is a file, not a folder").
  explicit Store(Options o);
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  bool on() const;
  // Whether the folder could be used when the store was made (on() may have gone false since).
  bool opened() const { return opened_; }
  const std::string& dir() const { return options_.dir; }
  // Why the store is off, or went off during the run ("" while it works).
  std::string problem() const;

  // The payload stored under `key`, verified; a damaged entry is removed and counted, and misses.
  std::optional<std::string> get(const Key& key);
  // Stores `payload` under `key` (replacing what was there). A failure turns the store off.
  void put(const Key& key, std::string_view payload);

  Counts counts() const;
  // The end of a run: its counts added to the folder's totals, and the least recently used entries
  // removed until the folder holds at most max_bytes (to 90% of it, so that the next runs do not
  // trim again at once). Returns "" or why it could not.
  std::string finish();

  // The folder's contents and totals.
  Stats stats() const;
  // Removes every entry and the totals; "" or why not.
  std::string clear();
  // Every entry of `kind`, verified, with its payload (for `cache verify`); damaged ones are skipped.
  struct Entry {
    std::string digest, payload;
  };
  std::vector<Entry> entries(std::string_view kind) const;

 private:
  std::string entry_path(const Key& key) const;
  void turn_off(std::string why);

  Options options_;
  bool on_ = false, opened_ = false;
  mutable std::mutex mutex_;
  std::string problem_;
  Counts counts_;
};

// The text of an entry holding `payload` under `digest` of `kind` (what put writes), and the
// payload back from such a text: nullopt when the text is not a whole, undamaged entry for it.
std::string entry_text(std::string_view kind, std::string_view digest, std::string_view payload);
std::optional<std::string> entry_payload(std::string_view text, std::string_view kind, std::string_view digest);

}  // namespace shadebook::cache
