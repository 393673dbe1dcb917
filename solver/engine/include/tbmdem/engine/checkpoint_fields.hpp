#pragma once
// How a checkpoint's fields are written and read: one field list per state (the
// engine's in simulation_checkpoint.cpp, a scene's own beside it) runs with a
// CheckpointWriter to save and a CheckpointReader to restore, so the two can never
// disagree on the order. Every read is bounds-checked; a count read from the file is
// refused before anything is allocated when the bytes left cannot hold it. The bytes
// are checksummed by the checkpoint that carries them (checkpoint.hpp), before any
// reader runs.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

/// A number or an enumeration: stored as its bytes in memory (little-endian).
template <class T>
concept CheckpointScalar = std::is_arithmetic_v<T> || std::is_enum_v<T>;

/// A struct of plain numbers without flags (ForceSample, PassResult): stored as its bytes.
template <class T>
concept CheckpointRecord = std::is_trivially_copyable_v<T> && std::is_class_v<T> && std::is_standard_layout_v<T>;

template <class T>
concept CheckpointStored = CheckpointScalar<T> || CheckpointRecord<T>;

/// Refuses a checkpoint whose checked bytes hold something the writer cannot have written.
[[noreturn]] inline void refuse_malformed(const std::string& what) {
  throw InputError("the checkpoint " + what + ": it was not written by tbmdem's checkpoint writer.");
}

/// Appends fields to a string (save_state).
class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::string& out) : out_(out) {}
  template <CheckpointScalar T>
  void operator()(const T& v) {
    append(&v, sizeof v);
  }
  void operator()(const Eigen::Vector3d& v) { append(v.data(), 3 * sizeof(double)); }
  /// A record of plain numbers (a struct of doubles and counts), byte for byte.
  template <CheckpointRecord T>
  void operator()(const T& v) {
    append(&v, sizeof v);
  }
  /// The first n elements of v.
  template <CheckpointStored T>
  void array(const std::vector<T>& v, std::size_t n) {
    if (v.size() < n) throw std::logic_error("checkpoint writer: an array is shorter than its count");
    append(v.data(), n * sizeof(T));
  }
  /// The length of a variable-length list (min_bytes: what one element takes at least).
  void count(const std::size_t& n, std::size_t /*min_bytes*/) { (*this)(std::uint64_t(n)); }
  template <class V>
  void resize(const V&, std::size_t) {}
  /// A variable-length array: its length, then its elements.
  template <CheckpointStored T>
  void list(const std::vector<T>& v) {
    count(v.size(), sizeof(T));
    array(v, v.size());
  }
  /// Only restoring runs `apply` (to put back state that lives behind setters).
  template <class F>
  void restored(F&&) {}

 private:
  void append(const void* data, std::size_t bytes) { out_.append(static_cast<const char*>(data), bytes); }
  std::string& out_;
};

/// Reads fields from a payload in memory (restore_state); every read is bounds-checked.
class CheckpointReader {
 public:
  CheckpointReader(const char* data, std::size_t bytes) : data_(data), size_(bytes) {}
  template <CheckpointScalar T>
  void operator()(T& v) {
    take(&v, sizeof v);
  }
  void operator()(bool& v) {
    std::uint8_t b = 0;
    take(&b, 1);
    if (b > 1) refuse_malformed("holds a flag of value " + std::to_string(b) + " (not 0 or 1)");
    v = b != 0;
  }
  void operator()(Eigen::Vector3d& v) { take(v.data(), 3 * sizeof(double)); }
  template <CheckpointRecord T>
  void operator()(T& v) {
    take(&v, sizeof v);
  }
  template <CheckpointStored T>
  void array(std::vector<T>& v, std::size_t n) {
    if (v.size() < n) throw std::logic_error("checkpoint reader: an array is shorter than its count");
    take(v.data(), n * sizeof(T));
  }
  void count(std::size_t& n, std::size_t min_bytes) {
    std::uint64_t c = 0;
    take(&c, sizeof c);
    if (c > (size_ - at_) / min_bytes)
      refuse_malformed("announces a list of " + std::to_string(c) + " entries that its remaining " +
                       std::to_string(size_ - at_) + " bytes cannot hold");
    n = std::size_t(c);
  }
  template <class V>
  void resize(V& v, std::size_t n) {
    v.resize(n);
  }
  template <CheckpointStored T>
  void list(std::vector<T>& v) {
    std::size_t n = 0;
    count(n, sizeof(T));
    v.resize(n);
    array(v, n);
  }
  template <class F>
  void restored(F&& apply) {
    apply();
  }
  void finish() const {
    if (at_ != size_) refuse_malformed("payload has " + std::to_string(size_ - at_) + " bytes beyond its last field");
  }

 private:
  void take(void* out, std::size_t bytes) {
    if (bytes > size_ - at_) refuse_malformed("payload ends inside a field");
    if (bytes > 0) std::memcpy(out, data_ + at_, bytes);
    at_ += bytes;
  }
  const char* data_;
  std::size_t size_, at_ = 0;
};

}  // namespace tbmdem::dem
