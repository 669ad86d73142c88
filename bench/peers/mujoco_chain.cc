#include "bench/peers/mujoco_chain.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "description/mjcf.h"

namespace underact::peers {

std::string mjcf_chain(const model::Params& p) {
  // A spec of these values (every joint actuated, no limits or friction), through the MJCF
  // export: the same model `underact export` writes.
  description::RobotSpec s;
  s.file = "chain";
  s.name = "chain";
  if (p.spatial()) {  // the geometry, then the inertial parameters (docs/spatial.md)
    s.spatial = true;
    const model::SpatialGeometry& g = *p.geometry;
    auto transform = [](const Eigen::Isometry3d& t) {
      description::Transform x;
      for (int r = 0; r < 3; ++r) {
        x.xyz[r] = t.translation()[r];
        for (int c = 0; c < 3; ++c) x.rotation[3 * r + c] = t.linear()(r, c);
      }
      return x;
    };
    for (int i = 0; i < p.dof(); ++i) {
      description::JointSpec j;
      j.name = fmt::format("q{}", i + 1);
      j.link.mass = p.mass[i];
      j.spatial.type = g.type[i];
      j.spatial.origin = transform(g.origin[i]);
      for (int k = 0; k < 3; ++k) {
        j.spatial.axis[k] = g.axis(k, i);
        j.spatial.com[k] = p.com3(k, i);
      }
      for (int k = 0; k < 6; ++k) j.spatial.inertia[k] = p.inertia3(k, i);
      s.joints.push_back(j);
    }
    s.tip = transform(g.tip);
    for (int k = 0; k < 3; ++k) s.gravity3[k] = p.gravity3[k];
    return description::mjcf_model(s);
  }
  s.gravity = {p.gravity.x(), p.gravity.y()};
  for (int i = 0; i < p.dof(); ++i) {
    description::JointSpec j;
    j.name = fmt::format("q{}", i + 1);
    j.axis = static_cast<int>(p.axis[i]);
    j.zero_offset = p.zero_offset[i];
    j.link = {p.mass[i], p.inertia[i], p.length[i], p.com[i], p.length_across[i], p.com_across[i]};
    s.joints.push_back(j);
  }
  return description::mjcf_model(s);
}

mjModel* load_mjcf_file(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) throw std::runtime_error(fmt::format("MuJoCo: {}: {}", path, error));
  return m;
}

mjModel* load_mjcf(const std::string& xml) {
  char path[] = "/tmp/underact_mjcf_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  {
    std::ofstream out(path);
    out << xml;
  }
  try {
    mjModel* m = load_mjcf_file(path);
    std::remove(path);
    return m;
  } catch (...) {
    std::remove(path);
    throw;
  }
}

MujocoChain::MujocoChain(const model::Params& p) : MujocoChain(load_mjcf(mjcf_chain(p))) {}

MujocoChain::MujocoChain(mjModel* model) : m_(model), d_(mj_makeData(model)) {}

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
