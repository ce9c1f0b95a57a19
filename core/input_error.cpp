// Uniform messages for rejected input values.
#include "core/input_error.hpp"

#include <cmath>
#include <sstream>

namespace vibcon {

namespace {
std::string printable(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const unsigned char c : message) {
    if (c >= 0x20 && c != 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}
}  // namespace

InputError::InputError(const std::string& message) : std::runtime_error(printable(message)) {}

std::string format_number(double value, int significant_digits) {
  std::ostringstream out;
  out.precision(significant_digits);
  out << value;
  return out.str();
}

void throw_bad_field(const std::string& field, double value, const std::string& requirement) {
  throw_bad_field(field, format_number(value), requirement);
}

void throw_bad_field(const std::string& field, const std::string& value,
                     const std::string& requirement) {
  throw InputError(field + " = " + value + ": " + requirement);
}

double parse_finite_number(const std::string& field, const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  while (used < text.size() && text[used] == ' ') ++used;
  if (text.empty() || used != text.size() || !std::isfinite(v))
    throw InputError(field + " = " + text + ": must be a finite number");
  return v;
}

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) throw_bad_field(field, value, "must be a finite number");
}

void require_positive(const std::string& field, double value) {
  require_finite(field, value);
  if (!(value > 0.0)) throw_bad_field(field, value, "must be > 0");
}

void require_non_negative(const std::string& field, double value) {
  require_finite(field, value);
  if (!(value >= 0.0)) throw_bad_field(field, value, "must be >= 0");
}

void require_in_closed(const std::string& field, double value, double lo, double hi) {
  require_finite(field, value);
  if (!(value >= lo && value <= hi))
    throw_bad_field(field, value,
                    "must be in [" + format_number(lo) + ", " + format_number(hi) + "]");
}

void require_in_open(const std::string& field, double value, double lo, double hi) {
  require_finite(field, value);
  if (!(value > lo && value < hi))
    throw_bad_field(field, value,
                    "must be in (" + format_number(lo) + ", " + format_number(hi) + ")");
}

}  // namespace vibcon
