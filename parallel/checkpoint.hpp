#pragma once
/// `--checkpoint FILE` (issue 13): the finished jobs of one run (asm-sequence trials, asm-motion
/// plans), appended as they finish, so a run killed at any moment and started again with the same
/// inputs and options skips what is done and writes the same output. Format: docs/formats.md
/// (asmplan.checkpoint): a JSON header line naming the tool, a hash of the inputs and options and
/// the job count, then one line per finished job, `<job> <result as hex> <FNV-1a of both>`.
///
/// Crash safety: each record is one write(2) of a whole line to a file opened O_APPEND, so a
/// killed process leaves at most one torn last line; opening drops a torn or corrupt tail (a
/// line without its newline or with a wrong checksum) before appending. Records reach the kernel
/// at once (they survive the process being killed); they are not fsync'ed, so a machine crash
/// can lose the last records, which the resumed run recomputes.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "parallel/jobs.hpp"

namespace asmplan::parallel {

/// FNV-1a 64 over `bytes`, continuing from `hash` (the key of inputs and options, the checksums).
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash = 0xCBF29CE484222325ULL);

/// The key of a run: the inputs' bytes and the options that change results, in a fixed order.
class RunKey {
 public:
  /// Adds a file's bytes (its name too, so swapping two inputs changes the key); throws InputError
  /// "<option>: cannot read FILE" when unreadable.
  RunKey& file(const std::filesystem::path& path, const std::string& option);
  /// Adds `name=value`.
  RunKey& option(const std::string& name, const std::string& value);
  [[nodiscard]] std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = fnv1a("asmplan.checkpoint");
};

class Checkpoint {
 public:
  /**
   * Opens or creates `path` for `jobs` jobs of `tool` under `key`. A new (or empty) file gets the
   * header; an existing one must carry the same tool, key and job count, else InputError
   * "--checkpoint: FILE was written by another run (...): remove it or use the same inputs and options".
   * Call on the root only (parallel::on_root).
   */
  Checkpoint(std::filesystem::path path, const std::string& tool, std::uint64_t key, std::size_t jobs);
  ~Checkpoint();
  Checkpoint(const Checkpoint&) = delete;
  Checkpoint& operator=(const Checkpoint&) = delete;

  /// The results recorded so far (per job), and a hook appending each new one: for distribute().
  [[nodiscard]] Records records();
  [[nodiscard]] std::size_t recorded() const;

 private:
  void append(std::size_t job, const std::string& result);
  std::filesystem::path path_;
  std::vector<std::optional<std::string>> known_;
  int fd_ = -1;
};

}  // namespace asmplan::parallel
