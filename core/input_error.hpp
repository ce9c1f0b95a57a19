// The one exception type for bad user input: it names the field, the value and the allowed
// range, so every front end can print one clear line and exit with code 2.
#pragma once
#include <stdexcept>
#include <string>

namespace vibcon {

class InputError : public std::runtime_error {
 public:
  // Control characters in the message (a key holding "\u0000" in a file) are written as
  // \uXXXX: the message is printed as one C string on one line, and a NUL would cut it short.
  explicit InputError(const std::string& message);
};

// Builds "<field> = <value>: <requirement>" and throws it.
[[noreturn]] void throw_bad_field(const std::string& field, double value,
                                  const std::string& requirement);
[[noreturn]] void throw_bad_field(const std::string& field, const std::string& value,
                                  const std::string& requirement);

// Checks used by every validator. Each rejects NaN and infinities with the same message style.
void require_finite(const std::string& field, double value);
void require_positive(const std::string& field, double value);
void require_non_negative(const std::string& field, double value);
void require_in_closed(const std::string& field, double value, double lo, double hi);
void require_in_open(const std::string& field, double value, double lo, double hi);

// The whole of `text` as a finite number; InputError "<field> = <text>: must be a finite
// number" otherwise (trailing characters, NaN and infinities included).
// A value as a message shows it: shortest form, this many significant digits at most.
std::string format_number(double value, int significant_digits = 10);

double parse_finite_number(const std::string& field, const std::string& text);

}  // namespace vibcon
