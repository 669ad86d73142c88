// The generated kernels against the numeric reference model and MuJoCo, at random states and
// parameter sets, for the robots of robots/ and the test robots of tests/specs/ (n = 2..8, with
// varied passive sets, q_c and x_a); the torque laws by their defining properties; and no heap
// call in any kernel.
#include "runtime/model/generated_model.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <filesystem>

#include "bench/peers/mujoco_chain.h"
#include "description/rigid_body.h"
#include "description/robot_description.h"
#include "runtime/model/kernel_cache.h"
#include "runtime/model/torque_laws.h"
#include "tests/support/heap_counter.h"
#include "tests/support/random_spatial_arm.h"
#include "tests/support/random_spec.h"
#include "tests/support/run_command.h"
#include "tests/support/run_time_kernels.h"
#include "tests/support/test_robots.h"

using namespace underact;
using underact::testing::RandomArm;

namespace {

using Robot = underact::testing::TestRobot;
using underact::testing::generated_at_run_time;

// Random arms with the general geometry (random axis signs and kinds of offset).
const std::vector<Robot>& random_general_robots() {
  static const std::vector<Robot> robots = [] {
    RandomArm rnd(48);
    return generated_at_run_time(
        "rgeom", {2, 3, 5}, [&](int n) { return underact::testing::random_spec(rnd, n, 1, true); },
        [&](const description::RobotSpec& s) {
          return underact::testing::spec_yaml(underact::testing::with_values(s, rnd.params(s)));
        },
        [](const description::RobotSpec& s) { return s.has_general_geometry(); });
  }();
  return robots;
}

// Random spatial arms (some joints prismatic): the kernel cache takes spatial arms.
const std::vector<Robot>& random_spatial_robots() {
  static const std::vector<Robot> robots = [] {
    RandomArm rnd(49);
    return generated_at_run_time(
        "rspatial", {2, 3, 5},
        [&](int n) { return underact::testing::random_spatial_arm(rnd, n, {.prismatic = 0.3}); },
        underact::testing::spatial_spec_yaml,
        [](const description::RobotSpec& s) { return s.spatial; });
  }();
  return robots;
}

// A robot of robots/ by name: its YAML spec or its URDF.
std::string robot_file(const std::string& name) {
  const std::string yaml = fmt::format("{}/robots/{}.yaml", UNDERACT_SOURCE_DIR, name);
  return std::filesystem::exists(yaml)
             ? yaml
             : fmt::format("{}/robots/{}.urdf", UNDERACT_SOURCE_DIR, name);
}

// The compiled-in robots of robots/ (the paper's planar arms, the spatial iiwa7 and spatial4),
// the non-baked test robots and the random general and spatial ones.
std::vector<Robot> robots_under_test() {
  std::vector<Robot> out;
  for (const char* name : {"uarm2", "arm3", "iiwa7", "spatial4"})
    out.push_back(
        {model::find_compiled_robot(name), description::load_robot_description(robot_file(name))});
#define UNDERACT_ADD(NAME)                 \
  if (!model::kernel_table_##NAME().baked) \
    out.push_back(                         \
        {&model::kernel_table_##NAME(),    \
         description::load_robot_spec(UNDERACT_SOURCE_DIR "/tests/specs/" #NAME ".yaml")});
  UNDERACT_TEST_ROBOTS(UNDERACT_ADD)
#undef UNDERACT_ADD
  for (const Robot& r : random_general_robots()) out.push_back(r);
  for (const Robot& r : random_spatial_robots()) out.push_back(r);
  return out;
}

// The spec a compiled-in table was generated from (robots/ or tests/specs/).
description::RobotSpec spec_of(const model::KernelTable& t) {
  const std::string robot = robot_file(t.name);
  return description::load_robot_description(
      std::filesystem::exists(robot)
          ? robot
          : fmt::format("{}/tests/specs/{}.yaml", UNDERACT_SOURCE_DIR, t.name));
}

double max_abs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

// |a - b| <= tol * (1 + max|b|): relative where b is large, absolute near zero.
bool close(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol) {
  return max_abs(a - b) <= tol * (1.0 + max_abs(b));
}

Eigen::VectorXd embed(const model::Partition& part, const Eigen::VectorXd& tau_a) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(part.n);
  for (int i = 0; i < part.r(); ++i) tau[part.actuated[i]] = tau_a[i];
  return tau;
}

}  // namespace

TEST_CASE("every robot of robots/ is compiled in, matches its spec and is the default backend",
          "[generated]") {
  for (const auto& r : robots_under_test()) {
    REQUIRE(r.table != nullptr);
    CHECK(model::kernel_mismatch(*r.table, r.spec).empty());
  }
  CHECK(model::compiled_robots().size() == 4);
  for (const model::KernelTable* t : model::compiled_robots()) {
    const auto s = description::load_robot_description(robot_file(t->name));
    CHECK(model::make_model(s, model::Params::from_spec(s))->backend() == std::string("generated"));
    CHECK(model::make_model(s, model::Params::from_spec(s), model::Backend::numeric)->backend() ==
          std::string("numeric"));
  }
  // A spec whose structure differs from the compiled robot of its name falls back (best) or
  // is refused (generated).
  auto s = description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  std::swap(s.joints[0].actuated, s.joints[1].actuated);
  s.controlled = {0};
  CHECK(model::make_model(s, model::Params::from_spec(s))->backend() == std::string("numeric"));
  CHECK_THROWS_WITH(
      model::make_model(s, model::Params::from_spec(s), model::Backend::generated),
      Catch::Contains("do not fit the spec") && Catch::Contains("actuated joints differ"));
  // Likewise a uarm2 with a zero offset or a clockwise joint: the geometry is structure.
  for (int variant = 0; variant < 2; ++variant) {
    auto g = description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
    if (variant == 0) g.joints[1].zero_offset = 0.1;
    if (variant == 1) g.joints[1].axis = -1;
    CHECK(model::make_model(g, model::Params::from_spec(g))->backend() == std::string("numeric"));
    CHECK_THROWS_WITH(model::make_model(g, model::Params::from_spec(g), model::Backend::generated),
                      Catch::Contains("the geometry differs"));
  }
}

TEST_CASE("the general geometry's parameters: offsets where the spec has them, axes fixed",
          "[generated]") {
  const auto spec = description::load_robot_spec(UNDERACT_SOURCE_DIR "/tests/specs/tgeom3.yaml");
  auto m = model::make_generated_model(model::kernel_table_tgeom3(), spec,
                                       model::Params::from_spec(spec));
  auto num = model::make_numeric_model(spec, model::Params::from_spec(spec));
  // tgeom3 has across offsets of the COMs: a new value is honoured ...
  model::Params p = model::Params::from_spec(spec);
  p.com_across[0] = 0.07;
  m->set_params(p);
  num->set_params(p);
  const Eigen::Vector3d q(0.3, -0.8, 1.9), qd(0.5, 1.0, -2.0);
  Eigen::MatrixXd Mg(3, 3), Mn(3, 3);
  m->mass_matrix(q, Mg);
  num->mass_matrix(q, Mn);
  CHECK(close(Mg, Mn, 1e-12));
  // ... but it has no zero offsets and no across offsets of the next joints: its kernels take
  // them as zero, and refuse parameters that are not.
  model::Params q_off = p;
  q_off.zero_offset[1] = 0.2;
  CHECK_THROWS_WITH(m->set_params(q_off), Catch::Contains("no zero offsets"));
  model::Params l_off = p;
  l_off.length_across[2] = 0.01;
  CHECK_THROWS_WITH(m->set_params(l_off), Catch::Contains("no across offsets of the next joint"));
  // The axis signs are the arm's structure, in either backend.
  model::Params flipped = p;
  flipped.axis[0] = -1;
  CHECK_THROWS_WITH(m->set_params(flipped), Catch::Contains("axis signs are structural"));
  CHECK_THROWS_WITH(num->set_params(flipped), Catch::Contains("axis signs are structural"));
  CHECK_THROWS_WITH(model::make_numeric_model(spec, flipped),
                    Catch::Contains("joint 'q1' has axis 1"));
}

TEST_CASE("generated kernels equal the numeric model at 1000 states and parameter sets each",
          "[generated]") {
  RandomArm rnd(41);
  for (const auto& r : robots_under_test()) {
    const int n = r.spec.dof(), nr = r.spec.actuated_count();
    auto gen = model::make_generated_model(*r.table, r.spec, model::Params::from_spec(r.spec));
    auto num = model::make_numeric_model(r.spec, model::Params::from_spec(r.spec));
    const int m = gen->task_rows();  // 3 planar, 6 spatial
    Eigen::MatrixXd Mg(n, n), Mn(n, n), Jg(m, n), Jn(m, n), Rg(3, 3), Rn(3, 3);
    Eigen::VectorXd bg(n), bn(n), xg(3), xn(3), ag(m), an(m), tg(nr), tn(nr);
    int mismatches = 0, singular = 0;
    for (int k = 0; k < 1000; ++k) {
      bool ok = true;
      const model::Params p = rnd.params(r.spec);
      gen->set_params(p);
      num->set_params(p);
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), acc = rnd.vector(nr, 5);
      gen->mass_matrix(q, Mg), num->mass_matrix(q, Mn);
      gen->bias(q, qd, bg), num->bias(q, qd, bn);
      Eigen::MatrixXd Md(n, n);
      Eigen::VectorXd bd(n);
      gen->dynamics(q, qd, Md, bd);  // the combined kernel equals the two apart
      ok = ok && close(Md, Mn, 1e-10) && close(bd, bn, 1e-10);
      // Forward dynamics (LDL^T or articulated bodies in the kernel) against a Cholesky solve of
      // the numeric M, b.
      const Eigen::VectorXd tau = rnd.vector(n, 5);
      Eigen::VectorXd qdd(n);
      gen->forward_dynamics(q, qd, tau, qdd);
      ok = ok && close(qdd, Mn.llt().solve(tau - bn), 1e-9);
      // Braked forward dynamics against the numeric backend's ...
      const model::Partition& part = gen->partition();
      Eigen::VectorXd qa_g(nr), qa_n(nr), hold_g(part.p()), hold_n(part.p()), tau_a(nr);
      gen->braked_forward_dynamics(q, qd, tau, qa_g, hold_g);
      num->braked_forward_dynamics(q, qd, tau, qa_n, hold_n);
      ok = ok && close(qa_g, qa_n, 1e-9) && close(hold_g, hold_n, 1e-9);
      // ... which inverts eq. (21): the braked torque law gives back tau_a; and the holding
      // torques balance the passive rows of eq. (2) with the passive joints at rest.
      for (int i = 0; i < nr; ++i) tau_a[i] = tau[part.actuated[i]];
      num->braked_torque(q, qd, qa_n, tn);
      ok = ok && close(tn, tau_a, 1e-9);
      Eigen::VectorXd qd_locked = qd, qdd_full = Eigen::VectorXd::Zero(n), b_locked(n);
      for (int j : part.passive) qd_locked[j] = 0.0;
      for (int i = 0; i < nr; ++i) qdd_full[part.actuated[i]] = qa_n[i];
      num->bias(q, qd_locked, b_locked);
      const Eigen::VectorXd residual = Mn * qdd_full + b_locked - tau;
      for (int k = 0; k < part.p(); ++k)
        ok = ok &&
             std::abs(residual[part.passive[k]] - hold_g[k]) <= 1e-9 * (1 + std::abs(hold_g[k]));
      gen->tip(q, xg), num->tip(q, xn);
      gen->jacobian(q, Jg), num->jacobian(q, Jn);
      gen->jacobian_dot_qd(q, qd, ag), num->jacobian_dot_qd(q, qd, an);
      ok = ok && close(Mg, Mn, 1e-10) && close(bg, bn, 1e-10) && close(xg, xn, 1e-10) &&
           close(Jg, Jn, 1e-10) && close(ag, an, 1e-10);
      if (r.spec.spatial) {
        gen->tip_rotation(q, Rg), num->tip_rotation(q, Rn);
        ok = ok && close(Rg, Rn, 1e-10);
      }
      const int sj = gen->joint_torque(q, qd, acc, tg);
      ok = ok && sj == num->joint_torque(q, qd, acc, tn) && close(tg, tn, 1e-10);
      ok = ok && gen->braked_torque(q, qd, acc, tg) == 0 &&
           num->braked_torque(q, qd, acc, tn) == 0 && close(tg, tn, 1e-10);
      if (r.spec.has_cartesian()) {
        const int sc = gen->cartesian_torque(q, qd, acc, tg);
        singular += sc;
        // Near a singular M_p K_p the law divides by a small determinant: compare relative to
        // the torque's own size, and let the tolerance grow with the condition number, which
        // |tau_a| / (|M| |xa_dd| + |b|) bounds from below (two solvers' rounding differs by
        // about that factor times a double's epsilon; seen: 3.5e-9 at |tau_a| = 8e6 N m).
        const int sn = num->cartesian_torque(q, qd, acc, tn);
        const double typical = max_abs(Mn) * max_abs(acc) + max_abs(bn);
        const double tol = std::max(1e-9, 1e-12 * max_abs(tn) / std::max(typical, 1e-300));
        ok = ok && sc == sn && close(tg, tn, tol);
      }
      if (!ok) {
        ++mismatches;
        UNSCOPED_INFO(r.spec.name << " sample " << k);
      }
    }
    INFO(r.spec.name);
    CHECK(mismatches == 0);
    CHECK(singular < 20);
  }
}

TEST_CASE("generated M, b and forward dynamics equal MuJoCo's at random states",
          "[generated][mujoco]") {
  RandomArm rnd(42);
  for (const auto& r : robots_under_test()) {
    const int n = r.spec.dof();
    for (int set = 0; set < 5; ++set) {
      const model::Params p = rnd.params(r.spec);
      auto gen = model::make_generated_model(*r.table, r.spec, p);
      peers::MujocoChain mj(p);
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd b(n), qdd(n);
      for (int k = 0; k < 40; ++k) {
        const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), tau = rnd.vector(n, 5);
        Eigen::VectorXd qdd_mj(n);
        mj.forward_dynamics(q, qd, tau, qdd_mj);  // also evaluates M and b at (q, qd)
        gen->mass_matrix(q, M);
        gen->bias(q, qd, b);
        gen->forward_dynamics(q, qd, tau, qdd);
        INFO(r.spec.name << " set " << set << " state " << k);
        CHECK(close(M, mj.mass_matrix(), 1e-10));
        CHECK(close(b, mj.bias(), 1e-10));
        CHECK(close(qdd, qdd_mj, 1e-9));
      }
    }
  }
}

TEST_CASE("a spatial arm's kernel parameters are the linear form of the spec's, set once",
          "[generated][spatial]") {
  // NAME_default_params writes each link's (m, m c, I_o) of the spec, and the table's
  // set_params puts the runtime's conversion of the same values in the same places, bit for
  // bit; an inertia about the COM in the first-moment slots would be another struct.
  for (const model::KernelTable* t :
       {&model::kernel_table_tspatial3(), model::find_compiled_robot("iiwa7")}) {
    REQUIRE(t);
    const description::RobotSpec spec = spec_of(*t);
    REQUIRE(spec.spatial);
    const int n = spec.dof();
    const std::size_t size = t->params_size / sizeof(double);
    REQUIRE(size == static_cast<std::size_t>(10 * n + 3));
    std::vector<double> defaults(size, -1.0), set(size, -2.0);
    t->default_params(defaults.data());
    std::vector<double> mass(n), h(3 * n), Io(6 * n);
    for (int i = 0; i < n; ++i) {
      const auto& j = spec.joints[i];
      const description::LinearInertia l =
          description::linear_inertia(j.link.mass, j.spatial.com, j.spatial.inertia);
      mass[i] = l.mass;
      std::copy(l.first_moment.begin(), l.first_moment.end(), h.begin() + 3 * i);
      std::copy(l.origin_inertia.begin(), l.origin_inertia.end(), Io.begin() + 6 * i);
      // The struct's order: mass (n), first moments (3n), origin inertias (6n), gravity (3).
      CHECK(defaults[i] == l.mass);
      for (int k = 0; k < 3; ++k) CHECK(defaults[n + 3 * i + k] == l.first_moment[k]);
      for (int k = 0; k < 6; ++k) CHECK(defaults[4 * n + 6 * i + k] == l.origin_inertia[k]);
    }
    t->set_params(set.data(), mass.data(), Io.data(), nullptr, h.data(), spec.gravity3.data());
    INFO(t->name);
    CHECK(set == defaults);
  }
}

TEST_CASE("generated torque laws by their defining properties", "[generated][laws]") {
  RandomArm rnd(43);
  for (const auto& r : robots_under_test()) {
    const int n = r.spec.dof(), nr = r.spec.actuated_count();
    auto m = model::make_generated_model(*r.table, r.spec, model::Params::from_spec(r.spec));
    const model::Partition& part = m->partition();
    Eigen::MatrixXd M(n, n), J(m->task_rows(), n);
    Eigen::VectorXd b(n), tau_a(nr), a(m->task_rows());
    for (int k = 0; k < 100; ++k) {
      m->set_params(rnd.params(r.spec));
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), acc = rnd.vector(nr, 5);
      m->mass_matrix(q, M);
      INFO(r.spec.name << " sample " << k);
      // eq. (20): the forward dynamics under tau give the asked qc_dd.
      REQUIRE(m->joint_torque(q, qd, acc, tau_a) == 0);
      m->bias(q, qd, b);
      Eigen::VectorXd qdd = M.llt().solve(embed(part, tau_a) - b);
      for (int i = 0; i < nr; ++i)
        CHECK(qdd[part.controlled[i]] == Approx(acc[i]).margin(1e-7 * (1 + max_abs(tau_a))));
      // eq. (21): passive joints locked, the reduced dynamics give the asked qa_dd.
      REQUIRE(m->braked_torque(q, qd, acc, tau_a) == 0);
      Eigen::VectorXd qd_locked = qd;
      for (int j : part.passive) qd_locked[j] = 0;
      m->bias(q, qd_locked, b);
      Eigen::MatrixXd Maa(nr, nr);
      Eigen::VectorXd ba(nr);
      for (int i = 0; i < nr; ++i) {
        ba[i] = b[part.actuated[i]];
        for (int j = 0; j < nr; ++j) Maa(i, j) = M(part.actuated[i], part.actuated[j]);
      }
      CHECK(close(Maa.llt().solve(tau_a - ba), acc, 1e-8));
      // eq. (12): the asked xa_dd.
      if (part.has_cartesian() && m->cartesian_torque(q, qd, acc, tau_a) == 0) {
        m->bias(q, qd, b);
        qdd = M.llt().solve(embed(part, tau_a) - b);
        m->jacobian(q, J);
        m->jacobian_dot_qd(q, qd, a);
        const Eigen::VectorXd xdd = J * qdd + a;
        for (int i = 0; i < nr; ++i)
          CHECK(xdd[part.cartesian[i]] == Approx(acc[i]).margin(1e-6 * (1 + max_abs(tau_a))));
      }
    }
  }
}

TEST_CASE("singular matrices: status 1 and zero torques from the generated laws", "[generated]") {
  const description::RobotSpec s =
      description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  auto m = model::make_model(s, model::Params::from_spec(s), model::Backend::generated);
  Eigen::VectorXd tau_a = Eigen::VectorXd::Constant(1, 42.0);
  // A stretched arm (q2 = 0): J is singular.
  CHECK(m->cartesian_torque(Eigen::Vector2d(0.4, 0.0), Eigen::Vector2d(0.1, 0.2),
                            Eigen::VectorXd::Constant(1, 1.0), tau_a) == 1);
  CHECK(tau_a[0] == 0.0);
}

TEST_CASE("baked kernels equal the parametric ones at the spec's values", "[generated][bake]") {
  // tbaked2 is uarm2 baked; tbakedg3 is tabag3 (the general geometry) baked; tbakeds3 is the
  // spatial tspatial3 baked.
  for (const auto& [baked, plain] :
       {std::pair{&model::kernel_table_tbaked2(), model::find_compiled_robot("uarm2")},
        std::pair{&model::kernel_table_tbakedg3(), &model::kernel_table_tabag3()},
        std::pair{&model::kernel_table_tbakeds3(), &model::kernel_table_tspatial3()}}) {
    REQUIRE(baked->baked);
    REQUIRE(plain);
    REQUIRE(!plain->baked);
    const int n = plain->dof;
    std::vector<double> pb(baked->params_size / sizeof(double)),
        pp(plain->params_size / sizeof(double));
    baked->default_params(pb.data());
    plain->default_params(pp.data());
    CHECK(pb == pp);
    std::vector<double> zero(pb.size(), 0.0);  // the baked kernels must not read p
    RandomArm rnd(44);
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n),
                            acc = rnd.vector(plain->actuated, 5);
      Eigen::VectorXd Mb(n * n), Mp(n * n), bb(n), bp(n), tb(plain->actuated), tp(plain->actuated);
      baked->mass_matrix(zero.data(), q.data(), Mb.data());
      plain->mass_matrix(pp.data(), q.data(), Mp.data());
      baked->bias(zero.data(), q.data(), qd.data(), bb.data());
      plain->bias(pp.data(), q.data(), qd.data(), bp.data());
      baked->joint_torque(zero.data(), q.data(), qd.data(), acc.data(), tb.data());
      plain->joint_torque(pp.data(), q.data(), qd.data(), acc.data(), tp.data());
      INFO(baked->name << " state " << k);
      CHECK(close(Mb, Mp, 1e-12));
      CHECK(close(bb, bp, 1e-12));
      CHECK(close(tb, tp, 1e-12));
    }
  }
}

TEST_CASE("batched kernels equal the scalar ones state by state", "[generated][batch]") {
  RandomArm rnd(47);
  std::vector<const model::KernelTable*> tables = model::compiled_robots();
#define UNDERACT_TABLE(NAME) tables.push_back(&model::kernel_table_##NAME());
  UNDERACT_TEST_ROBOTS(UNDERACT_TABLE)
#undef UNDERACT_TABLE
  using Soa = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (const model::KernelTable* t : tables) {
    const int n = t->dof, r = t->actuated, count = 37;  // not a multiple of any vector width
    std::vector<double> p(t->params_size / sizeof(double));
    t->default_params(p.data());
    // Structure of arrays: row i holds element i of every state (element i of state k at
    // [i * count + k]).
    Soa q(n, count), qd(n, count), tau(n, count), acc(r, count);
    for (int k = 0; k < count; ++k) {
      q.col(k) = rnd.angles(n), qd.col(k) = rnd.velocities(n), tau.col(k) = rnd.vector(n, 5);
      acc.col(k) = rnd.vector(r, 5);
    }
    if (t->cartesian_torque) q.col(3).setZero();  // stretched: J singular, status 1
    Soa M(n * n, count), b(n, count), qdd(n, count), tau_a(r, count);
    std::vector<int> status(count, -1);
    t->dynamics_batch(p.data(), count, q.data(), qd.data(), M.data(), b.data());
    t->forward_dynamics_batch(p.data(), count, q.data(), qd.data(), tau.data(), qdd.data());
    using Law = int (*)(const void*, const double*, const double*, const double*, double*);
    using BatchLaw =
        int (*)(const void*, int, const double*, const double*, const double*, double*, int*);
    std::vector<std::pair<Law, BatchLaw>> laws{{t->joint_torque, t->joint_torque_batch},
                                               {t->braked_torque, t->braked_torque_batch}};
    if (t->cartesian_torque) laws.push_back({t->cartesian_torque, t->cartesian_torque_batch});
    int mismatches = 0;
    for (int k = 0; k < count; ++k) {
      const Eigen::VectorXd qk = q.col(k), qdk = qd.col(k), tauk = tau.col(k);
      Eigen::VectorXd Mk(n * n), bk(n), qddk(n);
      t->dynamics(p.data(), qk.data(), qdk.data(), Mk.data(), bk.data());
      t->forward_dynamics(p.data(), qk.data(), qdk.data(), tauk.data(), qddk.data());
      // Within rounding: the batched forms may contract a * b + c into one FMA.
      mismatches += !close(M.col(k), Mk, 1e-12) + !close(b.col(k), bk, 1e-12) +
                    !close(qdd.col(k), qddk, 1e-10);
    }
    for (const auto& [law, batch] : laws) {
      const int failed =
          batch(p.data(), count, q.data(), qd.data(), acc.data(), tau_a.data(), status.data());
      int singular = 0;
      for (int k = 0; k < count; ++k) {
        const Eigen::VectorXd qk = q.col(k), qdk = qd.col(k), acck = acc.col(k);
        Eigen::VectorXd tk(r);
        const int sk = law(p.data(), qk.data(), qdk.data(), acck.data(), tk.data());
        singular += sk;
        mismatches += status[k] != sk || !close(tau_a.col(k), tk, 1e-10);
        if (sk) mismatches += tau_a.col(k).cwiseAbs().maxCoeff() != 0.0;  // zeroed
      }
      mismatches += failed != singular;
      // q = 0 stretches an arm of the paper's geometry (offsets bend the general ones there).
      // (A spatial arm's x, y, z need not be singular there.)
      const auto spec = spec_of(*t);
      if (law == t->cartesian_torque && !spec.spatial && !spec.has_general_geometry())
        CHECK(singular >= 1);
    }
    INFO(t->name);
    CHECK(mismatches == 0);
  }
}

TEST_CASE("no generated kernel calls the heap", "[generated][alloc]") {
  RandomArm rnd(45);
  std::vector<const model::KernelTable*> tables = model::compiled_robots();
#define UNDERACT_TABLE(NAME) tables.push_back(&model::kernel_table_##NAME());
  UNDERACT_TEST_ROBOTS(UNDERACT_TABLE)
#undef UNDERACT_TABLE
  for (const model::KernelTable* t : tables) {
    const int n = t->dof;
    // out: room for M, a spatial arm's 6 x n J and its 3 x 3 tip rotation.
    std::vector<double> p(t->params_size / sizeof(double)), out(n * n + 6 * n + 9), b(n), tau(n);
    t->default_params(p.data());
    const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n),
                          acc = rnd.vector(t->actuated, 5);
    underact::testing::HeapCounter heap;
    t->mass_matrix(p.data(), q.data(), out.data());
    t->bias(p.data(), q.data(), qd.data(), out.data());
    t->dynamics(p.data(), q.data(), qd.data(), out.data(), b.data());
    t->forward_dynamics(p.data(), q.data(), qd.data(), b.data(), tau.data());
    t->braked_forward_dynamics(p.data(), q.data(), qd.data(), b.data(), tau.data(), out.data());
    t->tip(p.data(), q.data(), out.data());
    if (t->tip_rotation) t->tip_rotation(p.data(), q.data(), out.data());
    t->jacobian(p.data(), q.data(), out.data());
    t->jacobian_dot_qd(p.data(), q.data(), qd.data(), out.data());
    t->joint_torque(p.data(), q.data(), qd.data(), acc.data(), tau.data());
    t->braked_torque(p.data(), q.data(), qd.data(), acc.data(), tau.data());
    if (t->cartesian_torque)
      t->cartesian_torque(p.data(), q.data(), qd.data(), acc.data(), tau.data());
    // The batched forms, over one state (their loops are the same for any count).
    t->dynamics_batch(p.data(), 1, q.data(), qd.data(), out.data(), b.data());
    t->forward_dynamics_batch(p.data(), 1, q.data(), qd.data(), b.data(), tau.data());
    int status = 0;
    t->joint_torque_batch(p.data(), 1, q.data(), qd.data(), acc.data(), tau.data(), &status);
    t->braked_torque_batch(p.data(), 1, q.data(), qd.data(), acc.data(), tau.data(), &status);
    if (t->cartesian_torque_batch)
      t->cartesian_torque_batch(p.data(), 1, q.data(), qd.data(), acc.data(), tau.data(), &status);
    const std::size_t calls = heap.calls();
    INFO(t->name);
    CHECK(calls == 0);
  }
}
