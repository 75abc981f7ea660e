#pragma once
/// What every asmplan command shares: the exit-code contract and atomic output files.
#include <filesystem>
#include <functional>
#include <string>

namespace asmplan::cli {

/// Runs `body`; InputError -> "<tool>: error: <message>" on stderr, exit 2; any other exception ->
/// exit 1 (DESIGN: errors). CLI11 parse errors also exit 2.
int run(const std::string& tool, const std::function<int()>& body);

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// never sees a half-written file. Throws InputError naming the path when it cannot be written.
void write_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace asmplan::cli
