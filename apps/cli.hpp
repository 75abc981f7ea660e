#pragma once
/// What every asmplan command shares: the exit-code contract, checked whole-number options and the
/// all-or-nothing output set.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}

namespace asmplan::cli {

/// Runs `body`; InputError -> "<tool>: error: <message>" on stderr, exit 2; any other exception ->
/// exit 1 (DESIGN: errors). CLI11 parse errors also exit 2.
int run(const std::string& tool, const std::function<int()>& body);

/// Parses the command line. Prints the help and returns false for --help; bad options throw
/// (CLI::ParseError, which `run` maps to exit 2).
bool parse(CLI::App& app, int argc, char** argv);

/// `text` as a whole number in [low, high] (decimal digits only: "-1" and "1e20" are refused,
/// not wrapped or rounded); throws InputError "<option> must be a whole number in low..high, not 'text'".
std::uint64_t whole_number(const std::string& option, const std::string& text, std::uint64_t low, std::uint64_t high);

/// An unsigned option (counts, seeds, threads) read by whole_number into `target`, whose value is the
/// default shown: CLI11's own conversion would wrap "-1" into 2^64 - 1 and start an endless run.
CLI::Option* add_whole_number(CLI::App& app, const std::string& name, std::uint64_t& target, std::uint64_t low,
                              std::uint64_t high, const std::string& description);
/// --threads, 1..4096 (more is a typo, not a machine: oneTBB would try to start them); `target` keeps 0 (oneTBB's default: all cores) when not given.
CLI::Option* add_threads(CLI::App& app, std::uint64_t& target);
/// --seed: any 64-bit value.
CLI::Option* add_seed(CLI::App& app, std::uint64_t& target, const std::string& description);

/// Progress of a run of motion plans for Algorithm2Options::progress: one stderr line per 5 % of
/// the plans and the last, `<prefix>40/104 plans, 12.3 s, about 19 s left`.
std::function<void(std::size_t done, std::size_t total, double seconds)> plan_progress_printer(const std::string& prefix);

/**
 * The files one run writes (issue 12), all or nothing:
 *  - claim() checks each path before the work starts: not a directory, its folder exists and is
 *    writable (or is a claimed output folder), not an input of the run, not another output;
 *  - add_inputs() adds inputs found later (the meshes a manifest names) and re-checks the claims;
 *  - commit() creates the claimed folders, writes every file to a temporary beside it, and renames
 *    the temporaries over the targets only when all of them are written; on a failure before the
 *    renames it removes the temporaries (and the folders it created), so nothing changed.
 * Messages name the option: "--dot: cannot write out/parts.dot: it is also -o".
 */
class OutputSet {
 public:
  explicit OutputSet(const std::vector<std::filesystem::path>& inputs = {});
  void add_inputs(const std::vector<std::filesystem::path>& inputs, const std::string& what);
  /// A folder the run creates when missing and fills (--csv DIR); its parent must exist.
  void claim_directory(const std::filesystem::path& dir, const std::string& option);
  void claim(const std::filesystem::path& path, const std::string& option);
  /// The content of a claimed file; only files given content are written.
  void set(const std::filesystem::path& path, std::string content);
  void commit();

 private:
  struct Claim {
    std::filesystem::path path, key;  ///< as given; canonical (for comparisons)
    std::string option;
    std::string content;
    bool has_content = false;
  };
  struct Input {
    std::filesystem::path key;
    std::string what;
  };
  void check_not_input(const Claim& claim) const;
  std::vector<Input> inputs_;
  std::vector<Claim> files_, directories_;
};

/// Writes one file atomically: an OutputSet of one (datasets, tests).
void write_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace asmplan::cli
