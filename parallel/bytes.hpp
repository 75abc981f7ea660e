#pragma once
/// A job's result as bytes (parallel/jobs.hpp, parallel/checkpoint.hpp): fixed-width little-endian
/// integers and doubles by their bits, so a result decodes to exactly what the job computed on
/// whichever rank ran it (byte-identical merged outputs, issue 13).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace asmplan::parallel {

class ByteWriter {
 public:
  void u64(std::uint64_t v) {
    for (int b = 0; b < 8; ++b) out_.push_back(static_cast<char>((v >> (8 * b)) & 0xFFU));
  }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void text(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  template <class Int>
  void ints(const std::vector<Int>& v) {
    u64(v.size());
    for (Int x : v) i64(static_cast<std::int64_t>(x));
  }
  void f64s(const std::vector<double>& v) {
    u64(v.size());
    for (double x : v) f64(x);
  }
  /// A fixed-size matrix of doubles (an Eigen vector, matrix, or a pose's matrix()), entry by entry.
  template <class Dense>
  void dense(const Dense& m) {
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(m.size()); ++k) f64(m.data()[k]);
  }
  [[nodiscard]] std::string bytes() && { return std::move(out_); }

 private:
  std::string out_;
};

/// Reads what ByteWriter wrote; a short or malformed buffer throws std::runtime_error (a checkpoint
/// record passed its checksum, so this is a bug or a different build, never user input).
class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= std::uint64_t{static_cast<unsigned char>(bytes_[at_ + static_cast<std::size_t>(b)])} << (8 * b);
    at_ += 8;
    return v;
  }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string text() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <class Int>
  std::vector<Int> ints() {
    const std::uint64_t n = u64();
    need(n * 8);
    std::vector<Int> v;
    v.reserve(n);
    for (std::uint64_t k = 0; k < n; ++k) v.push_back(static_cast<Int>(i64()));
    return v;
  }
  std::vector<double> f64s() {
    const std::uint64_t n = u64();
    need(n * 8);
    std::vector<double> v;
    v.reserve(n);
    for (std::uint64_t k = 0; k < n; ++k) v.push_back(f64());
    return v;
  }
  /// Fills a fixed-size matrix ByteWriter::dense wrote.
  template <class Dense>
  void dense(Dense& m) {
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(m.size()); ++k) m.data()[k] = f64();
  }
  [[nodiscard]] bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("parallel::ByteReader: record shorter than its contents");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace asmplan::parallel
