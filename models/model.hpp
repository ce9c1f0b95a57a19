// The common interface of the reduced models: each takes a Scenario and values for its free
// parameters and returns a Prediction. Each declares its free parameters (name, unit, bounds,
// default) so that calibration and optimisation drive any model without knowing its insides.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/metrics.hpp"
#include "core/scenario.hpp"

namespace vibcon {

// How a parameter's values are read. Whole numbers and switches are held, never fitted, by a
// calibration; a switch is off (0) or on (1), and files write it as false / true.
enum class ParameterKind { Real, WholeNumber, Switch };

struct FreeParameter {
  std::string name;
  std::string unit;  // "1" for dimensionless
  std::string description;
  double lower;
  double upper;
  double default_value;
  ParameterKind kind = ParameterKind::Real;
  bool fitted() const { return kind == ParameterKind::Real; }
};

// Values by parameter name; names left out take their defaults.
using ParameterValues = std::map<std::string, double>;

struct PredictOptions {
  double relative_tolerance = 1e-8;
  double absolute_tolerance_scale = 1e-7;  // times the drive amplitude (positions), A omega (velocities)
  int max_periods = 400;                   // cap when no periodic steady state is reached
  int min_periods = 2;                     // warm-up before the steady-state test
  bool record_trajectory = false;
  int samples_per_period = 100;            // for the trajectory (the layered model: its own grid)
  int trajectory_periods = 3;              // last periods kept in the trajectory
};

// A table of named columns, for trajectories and layer series (written as CSV).
struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

struct Prediction {
  std::string model;
  double conveying_velocity_m_s = 0.0;  // v_c, eq. (12)
  double period_spread_m_s = 0.0;       // standard deviation of the per-period v_c
  double standard_error_m_s = 0.0;      // of v_c, from block means (0 for a periodic orbit)
  FlowState state = FlowState::Stationary;
  double conveying_rate_per_s = 0.0;    // R_c, eq. (2), through core's throughput relation
  double vibration_strength = 0.0;      // Gamma
  double tips_crossed_per_period = 0.0; // net fin tips passed per period (+x positive)
  double stick_fraction = 1.0;          // fraction of the time at rest relative to the trough
  int periods_simulated = 0;
  bool steady = false;                  // a periodic orbit, or a converged long-run mean
  int steady_period_multiple = 0;       // 1 periodic, 2 period-doubled, ...; 0 not periodic
  bool confined = false;                // never left its fin valley in the measured window
  std::map<std::string, double> extra;  // model-specific outputs (layer v_c, lags, ...)
  Series trajectory;                    // on request
};

// What a model answers beyond v_c, so that callers ask the model rather than test its name.
struct ModelCapabilities {
  // The trough's bending mode is the model's own (free parameters), so its normal motion is
  // that mode's response: a design needs no margin kept from the resonance, and a fixed normal
  // motion given with the drive is refused.
  bool own_trough_mode = false;
  // Prediction::extra holds "layers" and per layer k "layerk_vc_mm_s", "layerk_vp_mean_abs_mm_s",
  // "layerk_lag_deg" and "layerk_lag_ms"; a trajectory holds the layers' motion.
  bool reports_layers = false;
  // The model has a cohesion term (models/cohesion_load): it answers for cohesive grains, which
  // the others refuse.
  bool cohesion = false;
};

class Model {
 public:
  virtual ~Model() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual std::vector<FreeParameter> parameters() const = 0;
  virtual ModelCapabilities capabilities() const { return {}; }
  // Parameters are resolved with resolve_parameters() by the caller's values.
  virtual Prediction predict(const Scenario& s, const ParameterValues& values,
                             const PredictOptions& options) const = 0;
  // For a parameter name the model no longer has: what replaced it and how to convert an old
  // value (empty when the name was never the model's), so an old calibration file or --param
  // is refused with the way forward.
  virtual std::string retired_parameter(const std::string& /*name*/) const { return {}; }
};

// InputError naming the option for tolerances, period caps or trajectory sizes out of range
// (NaN included); every model checks its options with it before it starts.
void validate(const PredictOptions& o);

// Defaults filled in; InputError for an unknown name, a value outside the bounds, a fraction
// of a whole number, or a switch neither 0 nor 1.
ParameterValues resolve_parameters(const Model& m, const ParameterValues& given);

// The parameter of that name; InputError listing the model's parameters when it has none.
FreeParameter find_parameter(const Model& m, const std::string& name, const std::string& field);

// A value given as text (an option, --fix): a number, and for a switch also on / off / true /
// false; InputError naming `field` otherwise.
double parse_parameter_value(const FreeParameter& p, const std::string& text, const std::string& field);

}  // namespace vibcon
