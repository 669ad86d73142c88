#include "runtime/cli/identify_command.h"

#include <fmt/format.h>

#include <cmath>

#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/model/identification.h"

namespace underact::cli {

void run_identify(const IdentifyOptions& options, std::ostream& out) {
  if (options.logs.empty()) throw UsageError("identify: give at least one --log");
  if (!(options.cutoff_hz >= 0) || !std::isfinite(options.cutoff_hz))
    throw UsageError(fmt::format("--cutoff: {} is not a frequency >= 0 (Hz)", options.cutoff_hz));
  if (!(options.min_speed >= 0) || !std::isfinite(options.min_speed))
    throw UsageError(fmt::format("--min-speed: {} is not a speed >= 0", options.min_speed));
  const description::RobotSpec spec = description::load_robot_description(options.robot);
  const Backend backend = parse_backend(options.backend);
  std::unique_ptr<ArmModel> model = make_model(spec, Params::from_spec(spec), backend);
  if (!model->has_regressor()) {
    if (backend == Backend::generated)
      throw UsageError(fmt::format(
          "--backend generated: the kernels of robot '{}' have no regressor (underact-gen "
          "--regressor)",
          spec.name));
    model = make_numeric_model(spec, Params::from_spec(spec));
  }
  IdentificationOptions o;
  o.cutoff_hz = options.cutoff_hz;
  o.min_speed = options.min_speed;
  try {
    std::vector<LogSamples> logs;
    for (const std::string& f : options.logs) logs.push_back(log_samples(io::read_csv(f), spec));
    std::optional<LogSamples> validation;
    if (!options.validate.empty()) validation = log_samples(io::read_csv(options.validate), spec);
    const int n = spec.dof();
    const Identification id = identify(*model, logs, validation ? &*validation : nullptr, o,
                                       Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    out << fmt::format(
        "robot {} (n = {}, {} backend): {} log{}, {} samples, {} rows ({} of braked passive "
        "joints and {} slower than {} dropped)\n",
        spec.name, n, model->backend(), logs.size(), logs.size() == 1 ? "" : "s", id.samples,
        id.rows, id.braked_rows, id.slow_rows, options.min_speed);
    out << (options.cutoff_hz > 0
                ? fmt::format("filter: zero-phase (second-order Butterworth forward and "
                              "backward), cutoff {} Hz, sampling {:.6g} Hz\n",
                              options.cutoff_hz, 1.0 / logs.front().dt)
                : std::string("filter: none\n"));
    out << fmt::format("condition number of the weighted base regressor: {:.6g}\n", id.condition);
    std::size_t width = 14;
    for (const std::string& s : id.names) width = std::max(width, s.size());
    out << fmt::format("{} base parameters of {} (SI units):\n", id.names.size(), id.base.columns);
    out << fmt::format("  {:<{}}  {:>13}  {:>11}  {:>13}\n", "parameter", width, "estimate",
                       "std dev", "spec");
    for (std::size_t j = 0; j < id.names.size(); ++j) {
      const auto k = static_cast<Eigen::Index>(j);
      out << fmt::format("  {:<{}}  {:>13.6g}  {:>11.3g}  {:>13.6g}\n", id.names[j], width,
                         id.estimate[k], id.deviation[k], id.prior[k]);
    }
    if (validation)
      out << fmt::format("validation ({}): relative torque error {:.4g} ({:.3g} %)\n",
                         options.validate, id.validation_error, 100.0 * id.validation_error);
  } catch (const io::CsvError& e) {
    throw UsageError(e.what());
  } catch (const IdentificationError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace underact::cli
