// A sweep's points and predictions as CSV with the provenance in '#' lines: what `vibcon sweep`
// writes and what the sweep plots (cli/sweep_plot.hpp) read, so `vibcon report` writes the same.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/calibrated_range.hpp"
#include "models/model.hpp"
#include "models/sweep.hpp"

namespace vibcon::cli {

struct SweepCsvLabels {
  std::string model, preset, calibration;  // preset may be empty
};

// Written atomically; one column per axis, then Gamma, v_c and the rest, and the range flag
// when there is a range.
void write_sweep_csv(const std::string& path, const std::vector<SweepAxis>& axes,
                     const std::vector<SweepPoint>& points, const std::vector<Prediction>& preds,
                     const Scenario& base, const SweepCsvLabels& labels,
                     const std::optional<CalibratedRange>& range);

}  // namespace vibcon::cli
