// The same law through underact's C++ libraries (underact::model): the numeric reference model
// of the spec against the generated kernels, called from C and through an ArmModel over the
// arm's kernel table (make_generated_model: what Plant, PlantBatch and the controllers take).
// Exits 0 when all three agree to 1e-10.
#include <cmath>
#include <cstdio>

#include "description/robot_description.h"
#include "myarm.h"
#include "runtime/model/arm_model.h"
#include "runtime/model/generated_model.h"

// kernel_table_myarm(): the table underact_add_robot compiles into the library myarm.
UNDERACT_DECLARE_KERNEL_TABLE(myarm)

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: compare SPEC\n");
    return 2;
  }
  const underact::description::RobotSpec spec =
      underact::description::load_robot_description(argv[1]);
  auto model = underact::model::make_model(spec, underact::model::Params::from_spec(spec),
                                           underact::model::Backend::numeric);
  Eigen::VectorXd q(3), qd(3), qc_dd(2), tau(2);
  q << 0.3, -0.6, 0.2;
  qd << 0.1, 0.0, -0.2;
  qc_dd << 1.0, -0.5;
  model->joint_torque(q, qd, qc_dd, tau);

  myarm_params p;
  myarm_default_params(&p);
  double gen[myarm_ACTUATED];
  myarm_joint_torque(&p, q.data(), qd.data(), qc_dd.data(), gen);
  auto generated = underact::model::make_generated_model(
      underact::model::kernel_table_myarm(), spec, underact::model::Params::from_spec(spec));
  Eigen::VectorXd tau_table(2);
  generated->joint_torque(q, qd, qc_dd, tau_table);
  double worst = 0.0;
  for (int k = 0; k < myarm_ACTUATED; ++k)
    worst =
        std::fmax(worst, std::fmax(std::fabs(gen[k] - tau[k]), std::fabs(tau_table[k] - tau[k])));
  std::printf("numeric, generated (C) and %s ArmModel eq. (20) differ by %.3g N m\n",
              generated->backend(), worst);
  return worst < 1e-10 ? 0 : 1;
}
