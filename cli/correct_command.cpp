// `vibcon correct`: trains a model's DEM correction (a Gaussian process from the design
// quantities and the model's v_c to the DEM's v_c) on DEM datasets, reports how well each
// dataset is predicted when it is left out of the training, and writes the correction JSON.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "calibrate/dem_correction.hpp"
#include "calibrate/fit.hpp"
#include "calibrate/verify.hpp"
#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/input_error.hpp"
#include "core/provenance.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"

namespace vibcon::cli {

namespace {

struct CorrectOptionsCli {
  ModelOptions model;
  std::vector<std::string> data;
  std::string output;
  calibrate::GpFitSettings fit;
  bool cross_validation = true;
  int threads = 1;
  bool quiet = false;
};

struct FoldSummary {
  std::string dataset;
  calibrate::VerifySummary plain, corrected;
};

std::vector<FoldSummary> fold_summaries(const std::vector<calibrate::CrossValidationRow>& rows,
                                        const std::vector<calibrate::CorrectionPoint>& training) {
  std::vector<std::string> order;
  for (const auto& p : training)
    if (std::find(order.begin(), order.end(), p.dataset) == order.end()) order.push_back(p.dataset);
  order.push_back("");  // all folds together
  std::vector<FoldSummary> out;
  for (const auto& name : order) {
    std::vector<calibrate::VerifyRow> plain, corrected;
    for (const auto& r : rows) {
      if (!name.empty() && r.dataset != name) continue;
      const FlowState dem_state = classify_flow(r.dem_m_s);
      plain.push_back(calibrate::judge_point(r.id, r.gamma, r.dem_m_s, 0.0, r.dem_standard_error_m_s, r.model_m_s, dem_state));
      corrected.push_back(calibrate::judge_point(r.id, r.gamma, r.dem_m_s, 0.0, r.dem_standard_error_m_s, r.corrected_m_s, dem_state));
    }
    if (plain.empty()) continue;
    out.push_back({name.empty() ? "all" : name, calibrate::summarize_rows("model", "", std::move(plain)),
                   calibrate::summarize_rows("corrected", "", std::move(corrected))});
  }
  return out;
}

nlohmann::json summary_json(const calibrate::VerifySummary& s) {
  return {{"points", s.rows.size()},
          {"median_abs_error_mm_s", units::m_to_mm(s.median_abs_error_m_s)},
          {"worst_abs_error_mm_s", units::m_to_mm(s.worst_abs_error_m_s)},
          {"within_goal", static_cast<int>(std::lround(s.within_goal_rate * static_cast<double>(s.rows.size())))},
          {"states_agreeing", static_cast<int>(std::lround(s.state_agreement_rate * static_cast<double>(s.rows.size())))}};
}

void print_fold(const FoldSummary& f) {
  auto line = [](const calibrate::VerifySummary& s) {
    const double n = static_cast<double>(s.rows.size());
    char text[128];
    std::snprintf(text, sizeof text, "%5.2f / %5.2f %3.0f %3.0f", units::m_to_mm(s.median_abs_error_m_s),
                  units::m_to_mm(s.worst_abs_error_m_s), s.within_goal_rate * n, s.state_agreement_rate * n);
    return std::string(text);
  };
  std::printf("  %-26s %4zu   %s   %s\n", f.dataset.c_str(), f.plain.rows.size(), line(f.plain).c_str(),
              line(f.corrected).c_str());
}

void run(const CorrectOptionsCli& o) {
  if (o.data.empty()) throw InputError("--data: give at least one dataset");
  if (o.threads < 1 || o.threads > 256) throw_bad_field("--threads", o.threads, "must be in [1, 256]");
  const Model& model = chosen_model(o.model);
  const ModelChoice choice = chosen_parameters(o.model, model);
  std::vector<calibrate::DataPoint> points;
  std::vector<std::string> fold_of;
  nlohmann::json datasets = nlohmann::json::array();
  Scenario base;
  for (const auto& path : o.data) {
    const calibrate::Dataset d = calibrate::read_dataset(path);
    if (datasets.empty()) base = d.base;
    datasets.push_back({{"path", path}, {"name", d.name}, {"hash", d.hash}, {"dem_engine", calibrate::dataset_dem_engine(d)}});
    for (auto& p : calibrate::held_out_points(d, true)) {
      points.push_back(std::move(p));
      fold_of.push_back(d.name);
    }
  }
  const std::string output = o.output.empty() ? calibrate::shipped_dem_correction_path(model.name()) : o.output;
  require_writable_output("--output", output);
  if (!o.quiet)
    std::printf("vibcon correct: %s model (%s), %zu DEM points from %zu datasets\n", model.name().c_str(),
                choice.calibration.c_str(), points.size(), o.data.size());
  std::vector<double> model_m_s;
  for (const Prediction& p : calibrate::predict_points(model, choice.parameters, points, PredictOptions{}, o.threads))
    model_m_s.push_back(p.conveying_velocity_m_s);
  const calibrate::DemCorrection c = calibrate::train_dem_correction(model.name(), choice.calibration, choice.parameters,
                                                                     points, fold_of, model_m_s, o.fit);
  nlohmann::json j = calibrate::dem_correction_to_json(c);
  std::vector<FoldSummary> folds;
  if (o.cross_validation) {
    const auto rows = calibrate::cross_validate(c, o.fit);
    folds = fold_summaries(rows, c.training);
    nlohmann::json jr = nlohmann::json::array(), js = nlohmann::json::array();
    for (const auto& r : rows)
      jr.push_back({{"id", r.id}, {"dataset", r.dataset}, {"gamma", r.gamma}, {"dem_v_c_mm_s", units::m_to_mm(r.dem_m_s)},
                    {"dem_standard_error_mm_s", units::m_to_mm(r.dem_standard_error_m_s)},
                    {"model_v_c_mm_s", units::m_to_mm(r.model_m_s)}, {"corrected_v_c_mm_s", units::m_to_mm(r.corrected_m_s)},
                    {"corrected_sd_mm_s", units::m_to_mm(r.corrected_sd_m_s)}});
    for (const auto& f : folds) js.push_back({{"dataset", f.dataset}, {"model", summary_json(f.plain)}, {"corrected", summary_json(f.corrected)}});
    j["cross_validation"] = {{"kind", "leave one dataset out"}, {"rows", jr}, {"summaries", js}};
  }
  nlohmann::json prov = provenance(base, o.fit.seed);
  prov["datasets"] = datasets;
  prov["fit"] = {{"starts", o.fit.starts}, {"evaluations_per_start", o.fit.evaluations_per_start}, {"algorithm", "NLopt LD_LBFGS on the log marginal likelihood"}};
  j["provenance"] = prov;
  write_file_atomically(output, j.dump(2) + "\n");
  if (o.quiet) return;
  const auto& h = c.gp.hyperparameters();
  const auto& names = calibrate::correction_quantities();
  std::printf("  length scales (scaled inputs):");
  for (size_t k = 0; k < names.size(); ++k) std::printf(" %s %.3g,", names[k].c_str(), h.length_scales[k]);
  std::printf(" model v_c %.3g\n", h.length_scales.back());
  std::printf("  signal sd %.3g mm/s, nugget %.3g mm/s (velocity scale %.3g mm/s)\n",
              h.signal_sd * units::m_to_mm(c.velocity_scale_m_s), h.nugget_sd * units::m_to_mm(c.velocity_scale_m_s),
              units::m_to_mm(c.velocity_scale_m_s));
  if (!folds.empty()) {
    std::printf("\n  leave one dataset out: median / worst |error| mm/s, within goal, states right\n");
    std::printf("  %-26s %4s   %-24s   %-24s\n", "dataset left out", "n", "model alone", "model + DEM correction");
    for (const auto& f : folds) print_fold(f);
  }
  std::printf("  written    %s\n", output.c_str());
}

}  // namespace

void register_correct_command(CLI::App& app) {
  auto o = std::make_shared<CorrectOptionsCli>();
  CLI::App* cmd = app.add_subcommand("correct", "Train a model's DEM correction (a Gaussian process over the model and the design) on DEM datasets");
  add_model_options(*cmd, o->model);
  cmd->add_option("-d,--data", o->data, "Dataset JSON with DEM points (repeatable; every point with a v_c trains it)")->required();
  cmd->add_option("-o,--output", o->output, "Correction JSON (default data/calibrations/<model>-dem-correction.json)");
  cmd->add_option("--starts", o->fit.starts, "Seeded starts of the hyperparameter search, in [1, 100]")->capture_default_str();
  cmd->add_option("--seed", o->fit.seed, "Seed of the starts")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Threads over the model runs, in [1, 256]")->capture_default_str();
  cmd->add_flag("!--no-cross-validation", o->cross_validation, "Skip the leave-one-dataset-out report");
  cmd->add_flag("-q,--quiet", o->quiet, "Write the correction, print nothing");
  cmd->callback([o] { run(*o); });
}

}  // namespace vibcon::cli
