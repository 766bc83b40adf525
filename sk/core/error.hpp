// Errors of stationkeep: every exception derives from sk::Error. An input error names the file,
// the line and the key (DESIGN.md §5), so that a user can find and fix the offending entry.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sk {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input: a file, a string or a parameter that cannot be accepted.
class InputError : public Error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : Error(format(file, line, key, message)),
        file_(std::move(file)), line_(line), key_(std::move(key)) {}
  explicit InputError(const std::string& message) : Error(message), line_(0) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based, 0 when unknown
  const std::string& key() const { return key_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    // Built with append() only: GCC 12 reports a spurious -Wrestrict for operator+ chains here.
    std::string s;
    s.append(file.empty() ? std::string_view("<input>") : std::string_view(file));
    if (line > 0) s.append(":").append(std::to_string(line));
    if (!key.empty()) s.append(": key '").append(key).append("'");
    s.append(": ").append(message);
    return s;
  }
  std::string file_;
  int line_;
  std::string key_;
};

// A computation produced a non-finite number or left its domain of validity.
class NumericalError : public Error {
 public:
  using Error::Error;
};

// Throws NumericalError when x is NaN or infinite; `what` names the quantity.
inline double check_finite(double x, std::string_view what) {
  if (!std::isfinite(x)) throw NumericalError("non-finite value in " + std::string(what));
  return x;
}

template <class Matrix>
const Matrix& check_finite_all(const Matrix& m, std::string_view what) {
  if (!m.allFinite()) throw NumericalError("non-finite value in " + std::string(what));
  return m;
}

}  // namespace sk
