// Reads the "key: values" line formats that SBPL writes (.mprim, nav3d .cfg, robarm .cfg) one
// non-blank line at a time, and turns anything unexpected into a one-line input_error that
// names the file and line. A line's key is what stands before its first ':'.
#pragma once

#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "mhs/common/input_error.hpp"

namespace mhs {

class line_reader {
public:
  line_reader(std::string_view text, std::string name) : name_(std::move(name)), lines_(split_lines(text)) {}

  /// The values after "key:" on the next line; n >= 0 demands that many.
  std::vector<std::string_view> values(std::string_view key, int n = -1) {
    const std::string_view line = next(std::string(key));
    const auto colon = line.find(':');
    const auto k = split_fields(line.substr(0, colon));
    if (colon == std::string_view::npos || k.size() != 1 || k[0] != key)
      fail("expected '" + std::string(key) + ":'");
    auto v = split_fields(line.substr(colon + 1));
    if (n >= 0 && static_cast<int>(v.size()) != n)
      fail("'" + std::string(key) + ":' needs " + std::to_string(n) + " value(s)");
    return v;
  }
  std::string_view value(std::string_view key) { return values(key, 1)[0]; }

  /// The fields of the next non-blank line (`what` names it in the error at the end of the file).
  std::vector<std::string_view> fields(const std::string& what) { return split_fields(next(what)); }

  /// The key of the next non-blank line, without reading it ("" at the end).
  std::string_view peek_key() const {
    const std::size_t i = skip_blank(at_);
    if (i >= lines_.size()) return {};
    const auto f = split_fields(lines_[i].substr(0, lines_[i].find(':')));
    return f.empty() ? std::string_view{} : f[0];
  }
  bool at_end() const { return skip_blank(at_) >= lines_.size(); }
  std::size_t line() const { return at_; } ///< 1-based line of the last line read

  [[noreturn]] void fail(const std::string& msg) const { throw make_input_error(name_, at_, msg); }

  double number(std::string_view t) const {
    const auto v = parse_double(t);
    if (!v) fail("'" + std::string(t) + "' is not a finite number");
    return *v;
  }
  long long whole(std::string_view t, long long lo, long long hi) const {
    const auto v = parse_count(t);
    if (!v || *v < lo || *v > hi) {
      std::ostringstream m; // not operator+ on literals: g++ 12 warns falsely (-Wrestrict)
      m << '\'' << t << "' must be a whole number in [" << lo << ", " << hi << ']';
      fail(m.str());
    }
    return *v;
  }
  /// A signed whole number within +-limit.
  long long integer(std::string_view t, long long limit) const {
    const bool negative = !t.empty() && t[0] == '-';
    return negative ? -whole(t.substr(1), 0, limit) : whole(t, 0, limit);
  }

private:
  std::size_t skip_blank(std::size_t i) const {
    while (i < lines_.size() && split_fields(lines_[i]).empty())
      ++i;
    return i;
  }
  std::string_view next(const std::string& what) {
    const std::size_t i = skip_blank(at_);
    if (i >= lines_.size()) {
      at_ = lines_.size();
      fail("truncated file: expected " + what);
    }
    at_ = i + 1;
    return lines_[i];
  }

  std::string name_;
  std::vector<std::string_view> lines_;
  std::size_t at_ = 0; ///< lines read so far (the next line's index)
};

} // namespace mhs
