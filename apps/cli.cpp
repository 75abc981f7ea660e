#include "apps/cli.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <system_error>
#include <unistd.h>

#include "geometry/errors.hpp"

namespace asmplan::cli {

int run(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return 0;  // --help
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << tool << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

void write_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("cannot write " + path.string() + ": directory " + dir.string() + " does not exist");
  const std::filesystem::path temp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary);
    out << content;
    out.close();
    if (!out) {
      std::filesystem::remove(temp, ec);
      throw InputError("cannot write " + path.string());
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw InputError("cannot write " + path.string() + ": " + ec.message());
  }
}

}  // namespace asmplan::cli
