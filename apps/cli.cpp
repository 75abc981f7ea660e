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

bool parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return true;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  }
}

void require_output_directory(const std::filesystem::path& path, const std::string& option) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError((option.empty() ? "" : option + ": ") + "cannot write " + path.string() + ": directory " +
                     dir.string() + " does not exist");
}

void write_atomically(const std::filesystem::path& path, const std::string& content) {
  require_output_directory(path);
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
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
