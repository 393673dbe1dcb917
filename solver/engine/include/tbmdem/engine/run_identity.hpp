#pragma once
// The identity of a run: every input that changes its result, as ordered rows of
// "key = value" (the key names its unit, the value is exact: %.17g for a number). One
// identity stands behind a checkpoint (it must match to resume), a cached evaluation
// (its key is the identity's hash) and a study's runs, so none of them can hold a
// result made from other inputs. Two identities are compared row by row, and a refusal
// names the first row that differs.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tbmdem::dem {

class RunIdentity {
 public:
  using Row = std::pair<std::string, std::string>;

  /// Appends a row; throws std::logic_error for a key already present or one holding
  /// '=' or a line break (a row must read back as it was written).
  void add(std::string key, double value);
  void add(std::string key, bool value);
  void add(std::string key, int value) { add(std::move(key), static_cast<long long>(value)); }
  void add(std::string key, long long value);
  void add(std::string key, std::uint64_t value);
  void add(std::string key, std::string_view value);
  void add(std::string key, const char* value) { add(std::move(key), std::string_view(value)); }
  /// Appends every row of `other`, its keys prefixed ("material." + key).
  void add(const std::string& prefix, const RunIdentity& other);

  const std::vector<Row>& rows() const { return rows_; }
  /// The value of `key`, or nullptr.
  const std::string* find(std::string_view key) const;

  /// "key = value\n" per row: what a checkpoint stores and a hash is taken of.
  std::string text() const;
  /// The rows of text() (throws std::invalid_argument for a line that is not "key = value").
  static RunIdentity parse(std::string_view text);
  /// FNV-1a of text(), as 16 hex digits.
  std::string hash() const;

  /// The first difference from `other`, for a refusal: "friction 0.5 here, 0.4 there",
  /// "bond.moment_factor only here", ...; empty when both hold the same rows.
  std::string first_difference(const RunIdentity& other, std::string_view here = "here",
                               std::string_view there = "there") const;

  bool operator==(const RunIdentity&) const = default;

 private:
  void append(std::string key, std::string value);
  std::vector<Row> rows_;
};

}  // namespace tbmdem::dem
