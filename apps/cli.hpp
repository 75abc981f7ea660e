#pragma once
/// What every asmplan command shares: the exit-code contract and atomic output files.
#include <filesystem>
#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace asmplan::cli {

/// Runs `body`; InputError -> "<tool>: error: <message>" on stderr, exit 2; any other exception ->
/// exit 1 (DESIGN: errors). CLI11 parse errors also exit 2.
int run(const std::string& tool, const std::function<int()>& body);

/// Parses the command line. Prints the help and returns false for --help; bad options throw
/// (CLI::ParseError, which `run` maps to exit 2).
bool parse(CLI::App& app, int argc, char** argv);

/// Throws InputError (prefixed by `option` when given) unless the folder `path` goes into exists:
/// checked before long work so that a typo costs nothing and nothing is half-written.
void require_output_directory(const std::filesystem::path& path, const std::string& option = "");

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// never sees a half-written file. Throws InputError naming the path when it cannot be written.
void write_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace asmplan::cli
