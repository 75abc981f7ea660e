#include "parallel/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/errors.hpp"

namespace asmplan::parallel {

namespace {

constexpr int kVersion = 2;

std::string hex64(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

std::string to_hex(const std::string& bytes) {
  static const char* const digits = "0123456789abcdef";
  std::string out;
  out.reserve(2 * bytes.size());
  for (const char c : bytes) {
    const auto b = static_cast<unsigned char>(c);
    out.push_back(digits[b >> 4]);
    out.push_back(digits[b & 0xFU]);
  }
  return out;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::optional<std::string> from_hex(const std::string& text) {
  if (text.size() % 2 != 0) return std::nullopt;
  std::string out(text.size() / 2, '\0');
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int hi = hex_digit(text[2 * i]), lo = hex_digit(text[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out[i] = static_cast<char>(hi * 16 + lo);
  }
  return out;
}

std::string header_line(const std::string& tool, std::uint64_t key, std::size_t jobs) {
  const nlohmann::json header = {{"format", "asmplan.checkpoint"}, {"version", kVersion}, {"asmplan", ASMPLAN_VERSION},
                                 {"tool", tool}, {"key", hex64(key)}, {"jobs", jobs}};
  return header.dump() + "\n";
}

/// `<job> <hex> <checksum>`: the record of a line, none when torn or corrupt.
std::optional<std::pair<std::size_t, std::string>> parse_record(const std::string& line, std::size_t jobs) {
  const std::size_t first = line.find(' '), last = line.rfind(' ');
  if (first == std::string::npos || first == last || first == 0) return std::nullopt;
  const std::string body = line.substr(0, last);
  if (line.substr(last + 1) != hex64(fnv1a(body))) return std::nullopt;
  std::size_t job = 0;
  for (std::size_t i = 0; i < first; ++i) {
    if (line[i] < '0' || line[i] > '9') return std::nullopt;
    job = job * 10 + static_cast<std::size_t>(line[i] - '0');
    if (job >= jobs) return std::nullopt;
  }
  std::optional<std::string> bytes = from_hex(line.substr(first + 1, last - first - 1));
  if (!bytes) return std::nullopt;
  return std::make_pair(job, std::move(*bytes));
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--checkpoint: cannot read " + path.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// What the header of an existing checkpoint says, for the refusal message.
std::string describe(const nlohmann::json& header) {
  return "tool " + header.value("tool", std::string("?")) + ", key " + header.value("key", std::string("?")) + ", " +
         std::to_string(header.value("jobs", std::size_t{0})) + " jobs";
}

}  // namespace

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001B3ULL;
  }
  return hash;
}

RunKey& RunKey::file(const std::filesystem::path& path, const std::string& option) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(option + ": cannot read " + path.string());
  std::stringstream s;
  s << in.rdbuf();
  hash_ = fnv1a(option + "=" + path.filename().string() + "\n", hash_);
  hash_ = fnv1a(s.str(), hash_);
  return *this;
}

RunKey& RunKey::option(const std::string& name, const std::string& value) {
  hash_ = fnv1a(name + "=" + value + "\n", hash_);
  return *this;
}

Checkpoint::Checkpoint(std::filesystem::path path, const std::string& tool, std::uint64_t key, std::size_t jobs)
    : path_(std::move(path)), known_(jobs) {
  const std::string header = header_line(tool, key, jobs);
  std::size_t valid = 0;  // bytes of the file to keep: the header and the complete, intact records
  const bool exists = std::filesystem::exists(path_);
  if (exists && std::filesystem::is_directory(path_)) throw InputError("--checkpoint: " + path_.string() + " is a directory");
  const std::string text = exists ? read_all(path_) : std::string();
  const std::size_t header_end = text.find('\n');
  if (header_end != std::string::npos) {
    const nlohmann::json found = nlohmann::json::parse(text.substr(0, header_end), nullptr, false);
    if (found.is_discarded() || !found.is_object() || found.value("format", std::string()) != "asmplan.checkpoint")
      throw InputError("--checkpoint: " + path_.string() + " is not an asmplan.checkpoint file");
    if (text.compare(0, header_end + 1, header) != 0)
      throw InputError("--checkpoint: " + path_.string() + " was written by another run (" + describe(found) +
                       "; this run: tool " + tool + ", key " + hex64(key) + ", " + std::to_string(jobs) +
                       " jobs): remove it or use the same inputs and options");
    valid = header_end + 1;
    for (std::size_t end; (end = text.find('\n', valid)) != std::string::npos; valid = end + 1) {
      auto record = parse_record(text.substr(valid, end - valid), jobs);
      if (!record) break;  // a corrupt line: it and what follows are dropped
      if (!known_[record->first]) known_[record->first] = std::move(record->second);
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError("--checkpoint: cannot write " + path_.string() + ": " + std::strerror(errno));
  if (::ftruncate(fd_, static_cast<off_t>(valid)) != 0)
    throw InputError("--checkpoint: cannot write " + path_.string() + ": " + std::strerror(errno));
  if (valid == 0 && ::write(fd_, header.data(), header.size()) != static_cast<ssize_t>(header.size()))
    throw InputError("--checkpoint: cannot write " + path_.string() + ": " + std::strerror(errno));
}

Checkpoint::~Checkpoint() {
  if (fd_ >= 0) ::close(fd_);
}

Records Checkpoint::records() {
  return {known_, [this](std::size_t job, const std::string& result) { append(job, result); }};
}

std::size_t Checkpoint::recorded() const {
  std::size_t n = 0;
  for (const auto& k : known_) n += k ? 1 : 0;
  return n;
}

void Checkpoint::append(std::size_t job, const std::string& result) {
  const std::string body = std::to_string(job) + " " + to_hex(result);
  const std::string line = body + " " + hex64(fnv1a(body)) + "\n";
  // One write of the whole line (O_APPEND): a kill leaves it whole or torn, never interleaved.
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw std::runtime_error("--checkpoint: cannot append to " + path_.string() + ": " + std::strerror(errno));
}

}  // namespace asmplan::parallel
