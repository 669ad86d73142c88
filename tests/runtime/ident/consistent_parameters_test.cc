// consistent_parameters.h: from base parameters (the plant's, 1.3 times the spec's masses and
// inertias, with friction), a full set that reproduces them within their deviations and whose
// every body is physically consistent (positive mass, positive definite inertia, the triangle
// inequality in space), also where the spec's masses would make one inconsistent.
#include "runtime/ident/consistent_parameters.h"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <string>

#include "description/robot_description.h"
#include "runtime/ident/identification.h"
#include "runtime/model/regressor.h"

using namespace underact;
using namespace underact::ident;

namespace {

// Every body physically consistent: m > 0 and I about the COM positive definite, in space with
// each principal moment below the sum of the other two.
void check_consistent(const model::Params& p) {
  for (int i = 0; i < p.dof(); ++i) {
    INFO("body " << i + 1);
    CHECK(p.mass[i] > 0);
    if (!p.spatial()) {
      CHECK(p.inertia[i] > 0);
      continue;
    }
    const auto& I = p.inertia3.col(i);
    Eigen::Matrix3d Ic;
    Ic << I[0], I[1], I[2], I[1], I[3], I[4], I[2], I[4], I[5];
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ic).eigenvalues();
    CHECK(e[0] > 0);
    CHECK(e[2] < e[0] + e[1]);
  }
}

struct Case {
  description::RobotSpec spec;
  model::Params prior, truth;
  Eigen::VectorXd viscous, coulomb;
};

Case make_case(const std::string& file) {
  Case c{description::load_robot_description(file), {}, {}, {}, {}};
  c.prior = model::Params::from_spec(c.spec);
  c.truth = c.prior.scaled(1.3);
  const int n = c.spec.dof();
  c.viscous = Eigen::VectorXd::LinSpaced(n, 0.01, 0.05);
  c.coulomb = Eigen::VectorXd::LinSpaced(n, 0.02, 0.1);
  return c;
}

}  // namespace

TEST_CASE("the consistent full set reproduces the base parameters, planar and spatial",
          "[identify][consistent]") {
  for (const std::string file :
       {UNDERACT_SOURCE_DIR "/robots/uarm2.yaml", UNDERACT_SOURCE_DIR "/robots/arm3.yaml",
        UNDERACT_SOURCE_DIR "/tests/specs/tspatial3.yaml"}) {
    const Case c = make_case(file);
    const int n = c.spec.dof();
    auto model = model::make_numeric_model(c.spec, c.prior);
    const coupling::BaseParameters base = model_base_parameters(*model);
    const Eigen::VectorXd estimate =
        base.of(model::parameter_vector(c.truth, c.viscous, c.coulomb));
    const Eigen::VectorXd deviation = 1e-4 * estimate.cwiseAbs();
    const ConsistentParameters full = consistent_parameters(
        base, estimate, deviation, c.prior, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    INFO(c.spec.name);
    // The planar arms' linear solutions are consistent; tspatial3's is not (a body of it is
    // not physically consistent): Levenberg-Marquardt's.
    CHECK((full.iterations == 0) == !c.prior.spatial());
    INFO(c.spec.name << ": " << full.iterations << " iterations, base residual "
                     << full.base_residual << " deviations");
    CHECK(full.base_residual < 0.01);
    // Levenberg-Marquardt's cap: converged says whether it stopped before it (tspatial3's
    // reaches it, its base parameters reproduced all the same; the identification warns).
    CHECK(full.converged == (full.iterations < underact::ident::kMaxConsistentIterations));
    CHECK(full.iterations <= underact::ident::kMaxConsistentIterations);
    CHECK((base.of(full.pi) - estimate).cwiseAbs().maxCoeff() <=
          1e-5 * estimate.cwiseAbs().maxCoeff());
    check_consistent(full.params);
    CHECK((full.viscous - c.viscous).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((full.coulomb - c.coulomb).cwiseAbs().maxCoeff() < 1e-6);
    // parameters_of inverts parameter_vector.
    CHECK((model::parameter_vector(full.params, full.viscous, full.coulomb) - full.pi)
              .cwiseAbs()
              .maxCoeff() <= 1e-12 * full.pi.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("the consistent full set moves a mass where the spec's would make a body inconsistent",
          "[identify][consistent]") {
  // uarm2's base zz2 (link 2's inertia about joint 2) set to a fifth of mx2^2 / m2 at the spec's
  // m2: with a mass below 5 m2 link 2's inertia about its COM would be negative, so m2 must grow
  // (link 1's mx1 + 0.26 m2 and zz1 + 0.0676 m2 absorb it).
  const Case c = make_case(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  auto model = model::make_numeric_model(c.spec, c.prior);
  const coupling::BaseParameters base = model_base_parameters(*model);
  Eigen::VectorXd estimate = base.of(model::parameter_vector(c.truth, c.viscous, c.coulomb));
  const auto names = model::regressor_parameter_names(2, false);
  Eigen::Index zz2 = -1, mx2 = -1;
  for (std::size_t j = 0; j < base.base.size(); ++j) {
    if (names[static_cast<std::size_t>(base.base[j])] == "zz2") zz2 = static_cast<Eigen::Index>(j);
    if (names[static_cast<std::size_t>(base.base[j])] == "mx2") mx2 = static_cast<Eigen::Index>(j);
  }
  REQUIRE(zz2 >= 0);
  REQUIRE(mx2 >= 0);
  estimate[zz2] = 0.5 * estimate[mx2] * estimate[mx2] / c.prior.mass[1];
  const ConsistentParameters full =
      consistent_parameters(base, estimate, 1e-4 * estimate.cwiseAbs(), c.prior,
                            Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
  INFO(full.iterations << " iterations, m2 " << full.params.mass[1]);
  CHECK(full.base_residual < 0.01);
  check_consistent(full.params);
  CHECK(full.iterations > 0);  // the linear solution is inconsistent: Levenberg-Marquardt
  CHECK(full.converged == (full.iterations < underact::ident::kMaxConsistentIterations));
  CHECK(full.params.mass[1] > 2 * c.prior.mass[1]);
}
