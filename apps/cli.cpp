#include "apps/cli.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <system_error>
#include <type_traits>

#include "geometry/errors.hpp"
#include "parallel/jobs.hpp"

namespace asmplan::cli {

namespace fs = std::filesystem;

int run(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const CLI::ParseError& e) {
    // Under mpirun every rank meets the same bad input: one line from rank 0, exit 2 on all.
    if (parallel::is_root()) std::cerr << tool << ": error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    if (parallel::is_root()) std::cerr << tool << ": error: " << e.what() << "\n";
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
    if (parallel::is_root()) std::cout << app.help();
    return false;
  }
}

std::uint64_t whole_number(const std::string& option, const std::string& text, std::uint64_t low, std::uint64_t high) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const auto parsed = std::from_chars(text.data(), end, value);
  if (!digits || parsed.ec != std::errc() || parsed.ptr != end || value < low || value > high)
    throw InputError(option + " must be a whole number in " + std::to_string(low) + ".." + std::to_string(high) + ", not '" +
                     text + "'");
  return value;
}

static_assert(std::is_same_v<std::size_t, std::uint64_t>, "add_whole_number serves size_t and uint64_t options alike");

CLI::Option* add_whole_number(CLI::App& app, const std::string& name, std::uint64_t& target, std::uint64_t low,
                              std::uint64_t high, const std::string& description) {
  const std::string option = name.substr(name.rfind(',') + 1);  // the long name, as the messages call it
  return app
      .add_option_function<std::string>(
          name, [&target, option, low, high](const std::string& text) { target = whole_number(option, text, low, high); },
          description)
      ->default_str(std::to_string(target));
}

CLI::Option* add_threads(CLI::App& app, std::uint64_t& target) {
  constexpr std::uint64_t kMaxThreads = 4096;
  return add_whole_number(app, "--threads", target, 1, kMaxThreads,
                          "worker threads (default: all cores); results do not depend on it")
      ->default_str("");
}

CLI::Option* add_seed(CLI::App& app, std::uint64_t& target, const std::string& description) {
  return add_whole_number(app, "--seed", target, 0, std::numeric_limits<std::uint64_t>::max(), description);
}

namespace {

/// The path as compared: absolute, symlinks of its existing prefix resolved, "." and ".." gone.
fs::path key_of(const fs::path& path) {
  std::error_code ec;
  fs::path key = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal() : key;
}

fs::path folder_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

bool same_file(const fs::path& a_key, const fs::path& b_key) {
  if (a_key == b_key) return true;
  std::error_code ec;
  return fs::equivalent(a_key, b_key, ec);  // hard links; false when either is missing
}

std::string errno_text(int error) { return std::strerror(error); }

/// Writes `content` to `temp`; false (errno kept) on failure.
bool write_file(const fs::path& temp, const std::string& content) {
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out << content;
  out.close();
  return static_cast<bool>(out);
}

}  // namespace

OutputSet::OutputSet(const std::vector<fs::path>& inputs) { add_inputs(inputs, "an input"); }

void OutputSet::add_inputs(const std::vector<fs::path>& inputs, const std::string& what) {
  for (const fs::path& input : inputs) inputs_.push_back({key_of(input), what});
  for (const Claim& claim : files_) check_not_input(claim);
}

void OutputSet::check_not_input(const Claim& claim) const {
  for (const Input& input : inputs_)
    if (same_file(claim.key, input.key))
      throw InputError(claim.option + ": refusing to write " + claim.path.string() + ": it is " + input.what + " of this run");
}

void OutputSet::claim_directory(const fs::path& dir, const std::string& option) {
  Claim claim{dir, key_of(dir), option, "", false};
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    throw InputError(option + ": cannot write into " + dir.string() + ": it exists and is not a directory");
  if (!fs::exists(status)) {
    const fs::path parent = folder_of(dir);
    if (!fs::is_directory(parent, ec))
      throw InputError(option + ": cannot create " + dir.string() + ": directory " + parent.string() + " does not exist");
    if (::access(parent.c_str(), W_OK) != 0)
      throw InputError(option + ": cannot create " + dir.string() + ": " + parent.string() + ": " + errno_text(errno));
  } else if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(option + ": cannot write into " + dir.string() + ": " + errno_text(errno));
  }
  for (const Input& input : inputs_)
    if (same_file(claim.key, input.key))
      throw InputError(option + ": refusing to write into " + dir.string() + ": it is " + input.what + " of this run");
  directories_.push_back(std::move(claim));
}

void OutputSet::claim(const fs::path& path, const std::string& option) {
  Claim claim{path, key_of(path), option, "", false};
  const std::string prefix = option.empty() ? "" : option + ": ";
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(prefix + "cannot write " + path.string() + ": it is a directory");
  const fs::path folder = folder_of(path);
  const fs::path folder_key = key_of(folder);
  const bool in_claimed_folder =
      std::any_of(directories_.begin(), directories_.end(), [&](const Claim& d) { return d.key == folder_key; });
  if (!in_claimed_folder) {
    if (!fs::is_directory(folder, ec))
      throw InputError(prefix + "cannot write " + path.string() + ": directory " + folder.string() + " does not exist");
    if (::access(folder.c_str(), W_OK) != 0)
      throw InputError(prefix + "cannot write " + path.string() + ": " + folder.string() + ": " + errno_text(errno));
  }
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw InputError(prefix + "cannot write " + path.string() + ": " + errno_text(errno));
  for (const Claim& other : files_)
    if (same_file(claim.key, other.key))
      throw InputError(prefix + "cannot write " + path.string() + ": it is also " + other.option + "'s output");
  check_not_input(claim);
  files_.push_back(std::move(claim));
}

void OutputSet::set(const fs::path& path, std::string content) {
  const fs::path key = key_of(path);
  for (Claim& claim : files_)
    if (claim.key == key) {
      claim.content = std::move(content);
      claim.has_content = true;
      return;
    }
  throw std::logic_error("OutputSet: " + path.string() + " was not claimed");
}

void OutputSet::commit() {
  std::vector<fs::path> created, temps;
  const auto undo = [&] {
    std::error_code ec;
    for (const fs::path& temp : temps) fs::remove(temp, ec);
    for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);
  };
  for (const Claim& dir : directories_) {
    std::error_code ec;
    if (fs::is_directory(dir.path, ec)) continue;
    if (!fs::create_directory(dir.path, ec)) {
      undo();
      throw InputError(dir.option + ": cannot create " + dir.path.string() + ": " + ec.message());
    }
    created.push_back(dir.path);
  }
  std::vector<const Claim*> written;
  for (const Claim& file : files_) {
    if (!file.has_content) continue;
    const fs::path temp = folder_of(file.path) / ("." + file.path.filename().string() + ".tmp" + std::to_string(::getpid()));
    std::error_code ec;
    if (fs::exists(temp, ec)) {  // not ours to remove (a stale temporary of this pid, or in the way)
      undo();
      throw InputError((file.option.empty() ? "" : file.option + ": ") + "cannot write " + file.path.string() + ": " +
                       temp.string() + " is in the way");
    }
    temps.push_back(temp);
    errno = 0;
    if (!write_file(temp, file.content)) {
      const int error = errno;
      undo();
      throw InputError((file.option.empty() ? "" : file.option + ": ") + "cannot write " + file.path.string() +
                       (error != 0 ? ": " + errno_text(error) : ""));
    }
    written.push_back(&file);
  }
  // Every temporary is complete: only now do the targets change (rename is atomic per file).
  for (std::size_t i = 0; i < written.size(); ++i) {
    std::error_code ec;
    fs::rename(temps[i], written[i]->path, ec);
    if (ec) {
      const std::string reason = ec.message();
      for (std::size_t j = i; j < temps.size(); ++j) fs::remove(temps[j], ec);
      throw InputError("cannot write " + written[i]->path.string() + ": " + reason);
    }
  }
}

void write_atomically(const fs::path& path, const std::string& content) {
  OutputSet set;
  set.claim(path, "");
  set.set(path, content);
  set.commit();
}

std::function<void(std::size_t, std::size_t, double)> plan_progress_printer(const std::string& prefix) {
  auto last = std::make_shared<std::size_t>(0);
  return [last, prefix](std::size_t done, std::size_t total, double seconds) {
    const std::size_t step = 20 * done / total;
    if (step == *last && done != total) return;
    *last = step;
    const double left = seconds / static_cast<double>(done) * static_cast<double>(total - done);
    std::fprintf(stderr, "%s%zu/%zu plans, %.1f s, about %.0f s left\n", prefix.c_str(), done, total, seconds, left);
  };
}

}  // namespace asmplan::cli
