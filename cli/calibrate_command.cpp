// `vibcon calibrate`: fits a model's free parameters to one or more datasets (DEM campaigns,
// the paper's facts), prints the fitted values with their uncertainty, the correlations, the
// residual table, R^2 and the leave-one-out error, and writes the calibration JSON.
#include <cmath>
#include <cstdio>
#include <memory>

#include "calibrate/calibration_file.hpp"
#include "core/text_hash.hpp"
#include "cli/commands.hpp"
#include "cli/option_names.hpp"
#include "core/input_error.hpp"
#include "core/progress.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"
#include "models/registry.hpp"

namespace vibcon::cli {

namespace {

struct CalibrateOptionsCli {
  std::string model;
  std::vector<std::string> data;
  std::vector<std::string> free, bounds, fix;
  std::string fix_from;
  std::string output;
  calibrate::ObjectiveSettings objective;
  double velocity_floor_mm_s = 0.1;
  calibrate::FitSettings fit;
  int max_periods = 400;
  bool quiet = false;
};

std::string states_text(const std::vector<FlowState>& s) {
  std::string t;
  for (FlowState st : s) t += (t.empty() ? "" : "/") + std::to_string(state_number(st));
  return t;
}

// Every dataset's fit points in one list; failed runs and held-out points are reported.
calibrate::Dataset merge(const std::vector<std::string>& paths, std::vector<std::string>& left_out, int& held_out) {
  calibrate::Dataset all;
  std::string hashes;
  nlohmann::json engines = nlohmann::json::array();
  for (const auto& path : paths) {
    calibrate::Dataset d = calibrate::read_dataset(path);
    if (all.points.empty() && all.name.empty()) all.base = d.base;
    all.name += (all.name.empty() ? "" : "+") + d.name;
    all.path += (all.path.empty() ? "" : ",") + path;
    hashes += d.hash;
    for (auto& p : d.points) {
      if (p.role == calibrate::Role::Verify) {
        ++held_out;
        continue;
      }
      for (const auto& q : all.points)
        if (q.id == p.id) p.id = d.name + "/" + p.id;
      all.points.push_back(std::move(p));
    }
    for (const auto& f : d.failed) left_out.push_back(d.name + "/" + f.id + ": DEM run failed: " + f.message);
    const std::string engine = calibrate::dataset_dem_engine(d);
    if (!engine.empty()) engines.push_back(engine);
  }
  all.provenance = {{"dem_engines", engines}};  // read by the calibration file's provenance
  all.hash = paths.size() == 1 ? hashes : text_hash_hex(hashes);
  return all;
}

void print_report(const calibrate::FitProblem& p, const calibrate::FitResult& r, const calibrate::FitReport& rep,
                  const calibrate::Dataset& d, int held_out, const std::vector<std::string>& left_out) {
  std::string engines;
  for (const auto& e : d.provenance["dem_engines"]) engines += (engines.empty() ? ", DEM engine " : " + ") + e.get<std::string>();
  std::printf("vibcon calibrate: %s model, data %s (%zu points, %d held out for verify%s)\n", p.model->name().c_str(),
              d.name.c_str(), p.points.size(), held_out, engines.c_str());
  std::printf("  fit        %d starts, %d evaluations (%d failed model runs), best start %d, cost %.4g, %.1f s\n",
              static_cast<int>(r.starts.size()), r.evaluations, r.failed_evaluations, r.best_start, r.cost, r.wall_time_s);
  std::printf("\n  %-22s %12s %12s  %s\n", "parameter", "value", "std. error", "bounds");
  for (const auto& e : rep.estimates)
    std::printf("  %-22s %12.5g %12s  [%g, %g] %s%s\n", (e.name + " [" + e.unit + "]").c_str(), e.value,
                std::isfinite(e.standard_error) ? std::to_string(e.standard_error).c_str() : "n/a", e.lower, e.upper,
                e.at_bound ? "AT BOUND" : "", "");
  for (const auto& [name, value] : p.space.fixed)
    if (!r.values.count(name) || std::none_of(p.space.free.begin(), p.space.free.end(), [&](const auto& f) { return f.name == name; }))
      std::printf("  %-22s %12.5g %12s  fixed\n", name.c_str(), value, "");
  if (!rep.unidentifiable.empty()) {
    std::printf("  not determined by these data:");
    for (const auto& n : rep.unidentifiable) std::printf(" %s", n.c_str());
    std::printf("\n");
  }
  if (rep.estimates.size() > 1 && std::isfinite(rep.correlation(0, 0))) {
    std::printf("\n  correlation\n");
    for (size_t a = 0; a < rep.estimates.size(); ++a) {
      std::printf("  %-22s", rep.estimates[a].name.c_str());
      for (size_t b = 0; b < rep.estimates.size(); ++b) std::printf(" %+6.2f", rep.correlation(a, b));
      std::printf("\n");
    }
  }
  std::printf("\n  %-28s %-10s %9s %8s %9s %9s %9s %6s %6s\n", "point", "source", "obs mm/s", "sigma", "model",
              "error", "LOO err", "state", "ok");
  for (const auto& row : rep.rows) {
    auto mm = [](double v) { return units::m_to_mm(v); };
    if (row.has_velocity)
      std::printf("  %-28s %-10s %+9.3f %8.3f %+9.3f %+9.3f %9s", row.id.c_str(), calibrate::source_name(row.source),
                  mm(row.observed_m_s), mm(row.sigma_m_s), mm(row.model_m_s), mm(row.model_m_s - row.observed_m_s),
                  std::isfinite(row.loo_error_m_s) ? std::to_string(mm(row.loo_error_m_s)).substr(0, 7).c_str() : "-");
    else
      std::printf("  %-28s %-10s %9s %8s %+9.3f %9s %9s", row.id.c_str(), calibrate::source_name(row.source), "-", "-",
                  mm(row.model_m_s), "-", "-");
    if (row.has_state)
      std::printf(" %6s %6s\n", (states_text(row.allowed) + ">" + std::to_string(state_number(row.model_state))).c_str(),
                  row.state_ok ? "yes" : "NO");
    else
      std::printf(" %6s %6s\n", "-", "-");
  }
  std::printf("\n  R^2 %.4f, rms error %.3f mm/s, leave-one-out rms %.3f mm/s, states right %d of %d, s^2 %.3g\n",
              rep.r_squared, units::m_to_mm(rep.rms_error_m_s), units::m_to_mm(rep.loo_rms_error_m_s),
              rep.states_agreeing, rep.state_residuals, rep.residual_variance);
  for (const auto& l : left_out) std::printf("  left out   %s\n", l.c_str());
}

void run(CalibrateOptionsCli& o) {
  const Model& model = find_model(o.model);
  if (o.data.empty()) throw InputError("--data: give at least one dataset");
  calibrate::FitProblem p;
  p.model = &model;
  if (!o.fix_from.empty()) {
    calibrate::Calibration held;
    try {
      held = calibrate::read_calibration(o.fix_from, model);
    } catch (const InputError& e) {
      throw InputError(std::string("--fix-from: ") + e.what());
    }
    o.fix = calibrate::fixes_from(held.parameters, o.free, o.fix);
  }
  p.space = calibrate::make_parameter_space(model, o.free, o.bounds, o.fix);
  p.objective = o.objective;
  p.objective.velocity_floor_m_s = units::mm_to_m(o.velocity_floor_mm_s);
  naming_options({{"velocity_floor_mm_s", "--velocity-floor-mm-s"}, {"state_penalty", "--state-penalty"},
                  {"dem_weight", "--dem-weight"}, {"experiment_weight", "--experiment-weight"},
                  {"starts", "--starts"}, {"global_evaluations", "--global-evaluations"},
                  {"local_evaluations", "--local-evaluations"}, {"global_algorithm", "--global"},
                  {"local_algorithm", "--local"}, {"relative_x_tolerance", "--xtol"}, {"threads", "--threads"}},
                 [&] {
                   calibrate::validate(p.objective);
                   calibrate::validate(o.fit);
                 });
  if (o.max_periods < 4 || o.max_periods > 100000) throw_bad_field("--max-periods", o.max_periods, "must be in [4, 100000]");
  p.predict.max_periods = o.max_periods;
  std::vector<std::string> left_out;
  int held_out = 0;
  const calibrate::Dataset d = merge(o.data, left_out, held_out);
  for (const auto& pt : d.points)
    if (calibrate::point_weight(pt, p.objective) > 0.0) p.points.push_back(pt);
  if (p.points.empty()) throw InputError("--data: no point to fit (all held out, failed or of zero weight)");
  const std::string output = o.output.empty() ? calibrate::shipped_calibration_path(model.name()) : o.output;
  require_writable_output("--output", output);

  Progress progress(o.fit.starts * (1.0 + o.fit.global_evaluations + o.fit.local_evaluations), "evaluations", o.quiet);
  o.fit.on_evaluation = [&](int done, int, double best) {
    char detail[64];
    std::snprintf(detail, sizeof detail, "best cost %.4g", best);
    progress.update(done, detail);
  };
  const calibrate::FitResult r = calibrate::fit(p, o.fit);
  progress.finish();
  const calibrate::FitReport rep = calibrate::analyse_fit(p, r, o.fit);
  const calibrate::CalibrationContext ctx{&d, left_out, o.fit};
  write_file_atomically(output, calibrate::calibration_to_json(p, r, rep, ctx).dump(2) + "\n");
  if (!o.quiet) print_report(p, r, rep, d, held_out, left_out);
  if (!o.quiet) std::printf("  written    %s\n", output.c_str());
}

}  // namespace

void register_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptionsCli>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Fit a reduced model's free parameters to DEM and/or experimental datasets");
  cmd->add_option("-m,--model", o->model, "Reduced model to calibrate")->required();
  cmd->add_option("-d,--data", o->data, "Dataset JSON (repeatable: DEM campaigns, data/datasets/paper-facts.json)")->required();
  cmd->add_option("--free", o->free, "Parameters to fit (comma list; default every one that is not a whole number)")->delimiter(',');
  cmd->add_option("--bounds", o->bounds, "Narrower range NAME=LOWER:UPPER for a free parameter (repeatable)");
  cmd->add_option("--fix", o->fix, "Hold NAME=VALUE fixed (repeatable)");
  cmd->add_option("--fix-from", o->fix_from,
                  "Hold every parameter not in --free at this calibration's value (a fit in stages; --fix wins)");
  cmd->add_option("-o,--output", o->output, "Calibration JSON (default data/calibrations/<model>.json)");
  auto* g = "Objective";
  cmd->add_option("--dem-weight", o->objective.dem_weight, "Weight of DEM points, >= 0")->capture_default_str()->group(g);
  cmd->add_option("--experiment-weight", o->objective.experiment_weight, "Weight of experimental points, >= 0")->capture_default_str()->group(g);
  cmd->add_option("--state-penalty", o->objective.state_penalty, "Squared residual of a wrong flow state at the state boundary, >= 0")->capture_default_str()->group(g);
  cmd->add_option("--velocity-floor-mm-s", o->velocity_floor_mm_s, "Added in quadrature to every v_c sigma [mm/s], > 0")->capture_default_str()->group(g);
  auto* s = "Search";
  cmd->add_option("--starts", o->fit.starts, "Seeded starts (the first from the model's defaults)")->capture_default_str()->group(s);
  cmd->add_option("--global-evaluations", o->fit.global_evaluations, "Global search evaluations per start")->capture_default_str()->group(s);
  cmd->add_option("--local-evaluations", o->fit.local_evaluations, "Local polish evaluations per start")->capture_default_str()->group(s);
  cmd->add_option("--global", o->fit.global_algorithm, "crs2, direct or isres")->capture_default_str()->group(s);
  cmd->add_option("--local", o->fit.local_algorithm, "bobyqa or sbplx")->capture_default_str()->group(s);
  cmd->add_option("--seed", o->fit.seed, "Seed of the starts and of NLopt")->capture_default_str()->group(s);
  cmd->add_option("--threads", o->fit.threads, "Threads over the points of one evaluation")->capture_default_str()->group(s);
  cmd->add_option("--max-periods", o->max_periods, "Model periods cap per prediction")->capture_default_str()->group(s);
  cmd->add_flag("-q,--quiet", o->quiet, "Write the calibration, print nothing");
  cmd->callback([o] { run(*o); });
}

}  // namespace vibcon::cli
