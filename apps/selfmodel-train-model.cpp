// selfmodel-train-model: fits a self-model (ensemble MLP) on a random-motion dataset, writes the
// model file and its hold-out quality metrics (MODEL.metrics.json), and prints a short table;
// with --measure, measures a saved model again instead.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "app_common.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/update_threads.hpp"
#include "selfmodel/experiment/train_model.hpp"

namespace {

std::string fmtnum(double x) {
  if (!std::isfinite(x)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

void print_table(std::ostream& out, const std::string& title, const selfmodel::ModelMetrics& m) {
  out << title << " (" << m.episodes << " episodes, " << m.transitions << " transitions)\n";
  out << "  predictor    one-step";
  for (int h : m.horizons) out << "   H=" << h;
  out << "\n";
  auto row = [&](const char* name, const selfmodel::PredictorErrors& e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "  %-11s %9s", name, fmtnum(e.one_step_mse).c_str());
    out << buf;
    for (std::size_t i = 0; i < e.open_loop_mse.size(); ++i) {
      std::snprintf(buf, sizeof buf, " %*s", static_cast<int>(std::to_string(m.horizons[i]).size()) + 4,
                    fmtnum(e.open_loop_mse[i]).c_str());
      out << buf;
    }
    out << "\n";
  };
  row("model", m.model);
  row("linear", m.linear);
  row("no_change", m.no_change);
  if (m.model_clipped) row("model_clip", *m.model_clipped);
  if (m.linear_clipped) row("linear_clip", *m.linear_clipped);
  if (m.model_random_member) row("member", *m.model_random_member);
  if (m.model_random_member_clipped) row("member_clip", *m.model_random_member_clipped);
  out << "  (one-step: MSE in units of Var(s'-s); H: MSE of the state after H open-loop steps in "
         "units of Var(s)";
  if (m.model_clipped) out << "; _clip: every predicted state clipped to the training range, as the imagined env does";
  if (m.model_random_member) out << "; member: one member drawn per step, as the imagined env's member_mode: random";
  out << ")\n";
  const selfmodel::UncertaintyMetrics& u = m.uncertainty;
  out << "  uncertainty (one step, normalised s'-s): coverage 1 sigma " << fmtnum(u.coverage_1sigma)
      << ", 2 sigma " << fmtnum(u.coverage_2sigma) << " (calibrated: 0.683, 0.954)";
  if (u.probabilistic)
    out << "; NLL moment-matched " << fmtnum(u.nll_moment_matched) << ", mixture "
        << fmtnum(u.nll_mixture);
  out << "\n  disagreement vs one-step error: Spearman " << fmtnum(u.disagreement_error_spearman)
      << ", ROC AUC " << fmtnum(u.disagreement_error_auc) << " (error above its median)\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-train-model",
               "Fits a self-model (an ensemble of MLPs predicting s' - s from (s, a)) on a "
               "random-motion dataset and measures it on hold-out episodes.",
               app::kConfigFile | app::kSet | app::kSeed | app::kVerbosity);
  std::string data_path, out, eval_path, measure_path;
  bool force = false, print_config = false;
  int fit_threads = 1;
  auto* data_opt =
      app.cli().add_option("--data", data_path, "dataset file from selfmodel-collect");
  auto* out_opt =
      app.cli().add_option("--out", out, "model file to write (metrics go to OUT.metrics.json)");
  app.cli().add_flag("--print-config", print_config,
                     "print the resolved configuration (documented YAML) and exit");
  app.cli().add_option("--eval-data", eval_path,
                       "optional second dataset (same robot) to evaluate on as well");
  app.cli().add_flag("--force", force, "overwrite an existing model file");
  app.cli()
      .add_option("--measure", measure_path,
                  "measure this saved model instead of fitting one: the fit's own hold-out split of --data is "
                  "rebuilt and the metrics (this run's metrics.* settings) go to --out (a JSON file)")
      ->check(CLI::ExistingFile);
  app.cli().add_option("--fit-threads", fit_threads,
                       "threads of the fit: up to one per ensemble member (the same model bytes for "
                       "any value)");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    set_fit_threads_flag(fit_threads, "--fit-threads");
    const Config config = a.load_config();
    TrainModelConfig cfg;
    load_options(config, "", cfg);
    cfg.model.validate();
    if (print_config) {
      std::cout << to_yaml(cfg);
      return 0;
    }
    if (data_opt->count() == 0 || out_opt->count() == 0)
      throw ConfigError("expected --data FILE and --out MODEL (see --help)");
    if (!measure_path.empty()) {
      // The model's own fit settings rebuild its split: settings of a new fit do not apply.
      for (const std::string& kv : a.flags().sets)
        if (kv.rfind("metrics.", 0) != 0)
          throw ConfigError("--measure: expected only metrics.* settings, found --set " + kv +
                            " (the model's recorded fit settings are used)");
      if (a.flags().has_seed || !a.flags().config_file.empty())
        throw ConfigError("--measure: --seed and --config do not apply (the model's recorded fit seed is used)");
      MeasureModelFiles files;
      files.model = measure_path;
      files.data = data_path;
      files.eval_data = eval_path;
      files.out = {out, force, a.command_line()};
      const MeasureModelResult res = measure_model_file(cfg.metrics, files);
      std::cout << "measured " << measure_path << ", wrote " << out << "\n";
      print_table(std::cout, "hold-out", res.holdout);
      if (res.eval) print_table(std::cout, "eval-data", *res.eval);
      return 0;
    }
    TrainModelFiles files;
    files.data = data_path;
    files.eval_data = eval_path;
    files.out = {out, force, a.command_line()};
    const TrainModelResult res = train_model_file(cfg, files, a.progress());
    const FitSummary& summary = res.fit;

    std::cout << "wrote " << out << " (K = " << res.ensemble_size << ", " << res.spec << ", fit "
              << fmtnum(summary.seconds) << " s wall, " << fmtnum(summary.cpu_seconds) << " s CPU, epochs";
    for (int e : summary.epochs) std::cout << " " << e;
    std::cout << ") and " << files.metrics().string() << "\n";
    print_table(std::cout, "hold-out", res.holdout);
    if (res.eval) print_table(std::cout, "eval-data", *res.eval);
    return 0;
  });
}
