// The same law through underact's C++ libraries (underact::model): the numeric reference model
// of the spec against the generated kernels. Exits 0 when they agree to 1e-10.
#include <cmath>
#include <cstdio>

#include "description/robot_description.h"
#include "myarm.h"
#include "runtime/model/arm_model.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: compare SPEC\n");
    return 2;
  }
  const underact::description::RobotSpec spec =
      underact::description::load_robot_description(argv[1]);
  auto model = underact::make_model(spec, underact::Params::from_spec(spec),
                                    underact::Backend::numeric);
  Eigen::VectorXd q(3), qd(3), qc_dd(2), tau(2);
  q << 0.3, -0.6, 0.2;
  qd << 0.1, 0.0, -0.2;
  qc_dd << 1.0, -0.5;
  model->joint_torque(q, qd, qc_dd, tau);

  myarm_params p;
  myarm_default_params(&p);
  double gen[myarm_ACTUATED];
  myarm_joint_torque(&p, q.data(), qd.data(), qc_dd.data(), gen);
  double worst = 0.0;
  for (int k = 0; k < myarm_ACTUATED; ++k) worst = std::fmax(worst, std::fabs(gen[k] - tau[k]));
  std::printf("numeric and generated eq. (20) differ by %.3g N m\n", worst);
  return worst < 1e-10 ? 0 : 1;
}
