// Which of a model's parameters a calibration moves, within which bounds, and the unit-cube
// coordinates the search works in: linear, or logarithmic for a positive range over two or
// more decades (a shear modulus from 1e3 to 1e8 Pa), so every direction has a similar scale.
#pragma once
#include <string>
#include <vector>

#include "models/model.hpp"

namespace vibcon::calibrate {

struct FreeSpec {
  std::string name;
  std::string unit;
  double lower, upper;  // within the model's declared bounds
  double start;         // the model's default (inside the bounds)
  bool logarithmic;
};

struct ParameterSpace {
  std::vector<FreeSpec> free;
  ParameterValues fixed;  // every other parameter, at its default or a given value

  ParameterValues values(const std::vector<double>& u) const;  // free from u, plus fixed
  double to_value(size_t k, double u) const;
  double to_unit(size_t k, double value) const;
  // d value / d u at u.
  double value_per_unit(size_t k, double u) const;
};

// free_names empty: every parameter that is not a whole number. bounds: "name=lo:hi" narrows a
// free parameter's range. fixed: "name=value" for parameters held fixed. InputError for an
// unknown name, a model with no free parameter left, bounds outside the model's or excluding
// the default.
ParameterSpace make_parameter_space(const Model& model, const std::vector<std::string>& free_names,
                                    const std::vector<std::string>& bounds,
                                    const std::vector<std::string>& fixed);

// "name=value" holds for every parameter of `held` (a calibration's values) that is neither in
// free_names nor already held in `fixed`, with the values written exactly: a fit in stages
// keeps an earlier stage's parameters where they were, and an explicit --fix still wins.
std::vector<std::string> fixes_from(const ParameterValues& held, const std::vector<std::string>& free_names,
                                    const std::vector<std::string>& fixed);

}  // namespace vibcon::calibrate
