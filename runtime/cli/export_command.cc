#include "runtime/cli/export_command.h"

#include <fmt/format.h>

#include <filesystem>

#include "description/mjcf.h"
#include "description/rigid_body.h"
#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/cli/out_dir.h"
#include "runtime/io/write_file.h"

namespace underact::cli {

namespace fs = std::filesystem;

namespace {

// MuJoCo refuses a moving body whose mass or inertia is below its mjMINVAL (1e-15).
constexpr double kMujocoMinimum = 1e-15;

}  // namespace

void run_export(const ExportOptions& o, std::ostream& out) {
  const description::RobotSpec spec = description::load_robot_description(o.spec_path);
  for (const auto& j : spec.joints) {
    // A spatial link's smallest principal moment (MJCF's diaginertia), a planar one's moment.
    const double inertia = spec.spatial
                               ? description::principal_moments(j.spatial.inertia).minCoeff()
                               : j.link.inertia;
    if (j.link.mass < kMujocoMinimum || inertia < kMujocoMinimum)
      throw UsageError(
          fmt::format("{}: joint '{}': MuJoCo needs a link mass and {} of at least {:g}, got "
                      "{:g} and {:g}",
                      spec.file, j.name, spec.spatial ? "principal moments" : "inertia",
                      kMujocoMinimum, j.link.mass, inertia));
  }
  check_out_file(o.mjcf_path, "--mjcf");
  const std::string xml = description::mjcf_model(spec);
  io::write_atomically(o.mjcf_path, [&](std::ostream& f) { f << xml; });
  out << fmt::format("underact export: {} ({} joints, {} actuated) -> {} (MJCF)\n", spec.name,
                     spec.dof(), spec.actuated_count(), o.mjcf_path);
}

}  // namespace underact::cli
