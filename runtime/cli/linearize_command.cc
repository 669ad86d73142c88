#include "runtime/cli/linearize_command.h"

#include <fmt/format.h>

#include <stdexcept>

#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/io/json.h"
#include "runtime/model/coupling.h"
#include "runtime/model/linearization.h"

namespace underact::cli {

namespace {

/// JOINTS of --braked: names or 1-based numbers of passive joints.
std::vector<int> parse_braked(const description::RobotSpec& spec, const std::string& text) {
  std::vector<int> joints;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    int found = spec.find_joint(item);
    for (int i = 0; i < spec.dof() && found < 0; ++i)
      if (std::to_string(i + 1) == item) found = i;
    if (found < 0)
      throw UsageError(
          fmt::format("--braked: '{}' is no joint of robot '{}' (a name or a number "
                      "1..{})",
                      item, spec.name, spec.dof()));
    if (spec.joints[found].actuated)
      throw UsageError(
          fmt::format("--braked: joint '{}' is actuated; only a passive joint has a "
                      "brake",
                      spec.joints[found].name));
    joints.push_back(found);
    start = end + 1;
  }
  return joints;
}

io::Json system_json(const description::RobotSpec& spec, const model::LinearModel& m) {
  io::Json j;
  j["joints"] = model::choice_names(spec, m.joints);
  j["inputs"] = model::choice_names(spec, m.inputs);
  j["A"] = io::matrix(m.A);
  j["B"] = io::matrix(m.B);
  j["qdd"] = io::vector(m.qdd);
  const model::Controllability c = controllability(m);
  io::Json cj;
  cj["rank"] = c.rank;
  cj["size"] = c.size;
  cj["smallest_singular_value"] = io::number(c.smallest);
  cj["largest_singular_value"] = io::number(c.largest);
  cj["rank_threshold"] = io::number(c.threshold);
  j["controllability"] = cj;
  return j;
}

}  // namespace

void run_linearize(const LinearizeOptions& o, std::ostream& out) {
  const description::RobotSpec spec = description::load_robot_description(o.spec_path);
  const int n = spec.dof(), r = spec.actuated_count();
  auto vec = [](const char* flag, const std::string& text, int size) {
    if (text.empty()) return Eigen::VectorXd::Zero(size).eval();
    const std::vector<double> v = parse_number_list(flag, text, size);
    return Eigen::Map<const Eigen::VectorXd>(v.data(), size).eval();
  };
  const Eigen::VectorXd q = vec("--q", o.q, n), qd = vec("--qd", o.qd, n);
  const Eigen::VectorXd tau = vec("--tau", o.tau, r);
  const std::vector<int> braked = parse_braked(spec, o.braked);
  if (o.dt < 0) throw UsageError(fmt::format("--dt: expected a period > 0 s, got {}", o.dt));
  std::unique_ptr<model::ArmModel> model;
  try {
    model = model::make_model(spec, model::Params::from_spec(spec), parse_backend(o.backend));
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--backend: {}", e.what()));
  }
  auto system = [&](const std::vector<int>& locked) {
    const model::LinearModel c = linearize(*model, q, qd, tau, locked);
    return o.dt > 0 ? discretize(c, o.dt) : c;
  };
  const model::LinearModel free = system({});
  io::Json j;
  j["robot"] = spec.name;
  j["backend"] = model->backend();
  j["derivatives"] = free.derivatives;
  j["state"] = "x = (q, qd) of the joints listed; input tau_a of the inputs listed";
  j["time"] = o.dt > 0 ? "discrete (zero-order hold)" : "continuous";
  j["dt"] = o.dt > 0 ? io::number(o.dt) : io::Json(nullptr);
  j["free"] = system_json(spec, free);
  j["braked"] = braked.empty() ? io::Json(nullptr) : system_json(spec, system(braked));
  out << io::dump(j, 2) << '\n';
}

}  // namespace underact::cli
