#include "bench/peers/mujoco_chain.h"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace underact::peers {

std::string mjcf_chain(const Params& p) {
  std::string bodies, close;
  for (int i = 0; i < p.dof(); ++i) {
    const double I = p.inertia[i];
    bodies += fmt::format(
        R"(<body name="link{}" pos="{:.17g} 0 0"><joint name="q{}" type="hinge" axis="0 0 1"/>)"
        R"(<inertial pos="{:.17g} 0 0" mass="{:.17g}" diaginertia="{:.17g} {:.17g} {:.17g}"/>)",
        i + 1, i == 0 ? 0.0 : p.length[i - 1], i + 1, p.com[i], p.mass[i], I, I, I);
    close += "</body>";
  }
  return fmt::format(
      R"(<mujoco model="chain"><compiler angle="radian" inertiafromgeom="false"/>)"
      R"(<option gravity="{:.17g} {:.17g} 0" integrator="RK4" timestep="0.001">)"
      R"(<flag contact="disable"/></option>)"
      R"(<worldbody>{}{}</worldbody></mujoco>)",
      p.gravity.x(), p.gravity.y(), bodies, close);
}

MujocoChain::MujocoChain(const Params& p) {
  char path[] = "/tmp/underact_mjcf_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  {
    std::ofstream out(path);
    out << mjcf_chain(p);
  }
  char error[1000] = "";
  m_ = mj_loadXML(path, nullptr, error, sizeof error);
  std::remove(path);
  if (!m_) throw std::runtime_error(std::string("MuJoCo: ") + error);
  d_ = mj_makeData(m_);
}

MujocoChain::~MujocoChain() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoChain::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = q[i];
  for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = qd[i];
  mj_forward(m_, d_);
}

void MujocoChain::forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& tau, Eigen::Ref<Eigen::VectorXd> qdd) {
  for (int i = 0; i < m_->nv; ++i) d_->qfrc_applied[i] = tau[i];
  evaluate(q, qd);
  qdd = Eigen::Map<const Eigen::VectorXd>(d_->qacc, m_->nv);
}

Eigen::MatrixXd MujocoChain::mass_matrix() const {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m_->nv, m_->nv);
  mj_fullM(m_, M.data(), d_->qM);
  return M;
}

Eigen::VectorXd MujocoChain::bias() const {
  return Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, m_->nv);
}

}  // namespace underact::peers
