#include "runtime/cli/excite_command.h"

#include <fmt/format.h>

#include "description/robot_description.h"
#include "description/units.h"
#include "runtime/cli/cli_error.h"
#include "runtime/ident/excite_request.h"
#include "runtime/io/write_file.h"

namespace underact::cli {

namespace {

// A joint coordinate as the summary prints it: degrees, or metres for a prismatic joint.
bool prismatic_joint(const description::RobotSpec& spec, int i) {
  return spec.spatial && spec.joints[i].spatial.type == description::JointType::prismatic;
}

}  // namespace

void run_excite(const ExciteOptions& options, std::ostream& out) {
  if (options.out.empty()) throw UsageError("excite: give --out FILE (the scenario to write)");
  const description::RobotSpec spec = description::load_robot_description(options.robot);
  ident::ExciteResult res;
  try {
    res = ident::excite(spec, options.request, ident::OptionStyle::flag, options.out);
  } catch (const ident::ExciteRequestError& e) {
    throw UsageError(e.what());
  }
  try {
    io::write_atomically(options.out, [&](std::ostream& f) { f << res.scenario; });
  } catch (const std::runtime_error& err) {
    throw UsageError(fmt::format("--out: {}", err.what()));
  }
  const ident::Excitation& e = res.excitation;
  out << fmt::format(
      "robot {} ({} model backend): {} harmonics at {} Hz per actuated joint over {} s\n"
      "condition number of the base regressor: {:.6g} ({} simulated runs, {:.2f} s)\n",
      spec.name, res.backend, options.request.harmonics, options.request.base_hz,
      options.request.duration, e.condition, e.evaluations, res.seconds);
  for (int i = 0; i < spec.dof(); ++i) {
    const bool pr = prismatic_joint(spec, i);
    const double unit = pr ? 1.0 : kDegPerRad;
    out << fmt::format("  {:<10} range [{:.4g}, {:.4g}] {}, peak speed {:.4g} {}/s{}\n",
                       spec.joints[i].name, unit * e.min_q[i], unit * e.max_q[i], pr ? "m" : "deg",
                       unit * e.peak_speed[i], pr ? "m" : "deg",
                       spec.joints[i].actuated ? "" : " (passive, free)");
  }
  const std::vector<int> act = spec.actuated_joints();
  for (int k = 0; k < static_cast<int>(act.size()); ++k)
    out << fmt::format("  {:<10} peak torque {:.4g} of {:.4g}\n", spec.joints[act[k]].name,
                       e.peak_torque[k], res.options.torque[k]);
  out << fmt::format("wrote {}\n", options.out);
}

}  // namespace underact::cli
