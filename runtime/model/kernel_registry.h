/* The kernel registry: every kernel of the C ABI (docs/abi.md) once, in the order of the
 * function pointers of underact_kernel_table (kernel_table.h). What underact-gen derives and
 * emits (generator/kernels.cc, generator/emitter.cc, NAME_table.c), the checks of the table's
 * layout (runtime/model/generated_model.cc), both ArmModel backends' evaluate and
 * evaluate_batch (runtime/model/arm_model.h) and the methods of underact.Robot
 * (python/robot.cc) iterate it; docs/generator.md, "Adding a kernel", says what an entry needs.
 *
 * UNDERACT_KERNELS(X) calls X(NAME, INPUTS, OUTPUTS, STATUS, BATCH, AVAILABLE, EQUATION, DOC)
 * once per kernel:
 *   NAME       the kernel: NAME_NAME in NAME.c, the table's pointer, ArmModel's method;
 *   INPUTS     its input arrays after p, space-separated, in argument order (shapes below);
 *   OUTPUTS    its output arrays, likewise;
 *   STATUS     1: returns a status (0, or 1 where the matrix it inverts is singular);
 *   BATCH      1: has the batched form NAME_NAME_batch over count states (and the pointer);
 *   AVAILABLE  always, cartesian (only with the Cartesian law, n <= 3: else null), spatial
 *              (only on spatial arms: null on planar ones), derivatives (on every arm, in
 *              kernels generated with underact-gen --derivatives: else null; the numeric
 *              backend always has them), or regressor (likewise, with underact-gen
 *              --regressor);
 *   EQUATION   the paper's equation it implements, "" for none;
 *   DOC        the Python method's docstring.
 *
 * Array shapes per state (docs/notation.md): q, qd, tau, qdd, b: n; M: n x n; x: 3; R: 3 x 3;
 * J: m x n and a: m, with m = 3 task rows on a planar arm (x, y, phi) and 6 on a spatial one
 * (linear, angular); qc_dd, qa_dd, xa_dd, tau_a: r; hold: p; the derivatives dtau_dq, dtau_dqd,
 * dqdd_dq, dqdd_dqd and Minv: n x n, entry (i, j) the derivative of output i in input j; the
 * regressor Y: n x P, P = n * regressor_columns_per_joint (below), entry (i, k) = d tau_i / d pi_k
 * (docs/identification.md, "The parameter vector"). Matrices are row-major.
 *
 * Plain C (macros only) outside the C++ part at the end. */
#ifndef UNDERACT_KERNEL_REGISTRY_H
#define UNDERACT_KERNEL_REGISTRY_H

/* clang-format off */
#define UNDERACT_KERNELS(X)                                                                        \
  X(mass_matrix, "q", "M", 0, 0, always, "(1)",                                                    \
    "M(q), eq. (1): (n, n), or (N, n, n) for q of shape (N, n).")                                  \
  X(bias, "q qd", "b", 0, 0, always, "(1)",                                                        \
    "b(q, qd) of eq. (1) (Coriolis, centrifugal, gravity): (n,) or (N, n).")                       \
  X(dynamics, "q qd", "M b", 0, 1, always, "(1)", "(M, b) of eq. (1) in one evaluation.")          \
  X(forward_dynamics, "q qd tau", "qdd", 0, 1, always, "(1)",                                      \
    "qdd = M^-1 (tau - b), eq. (1) solved with every joint free; tau: all n joints.")              \
  X(braked_forward_dynamics, "q qd tau", "qa_dd hold", 0, 0, always, "(21)",                       \
    "Every passive joint braked: (qa_dd, hold), eq. (21) solved and the brakes' holding "          \
    "torques (eq. (2)).")                                                                          \
  X(tip, "q", "x", 0, 0, always, "",                                                               \
    "The tip: planar (x, y, phi), spatial its position (x, y, z): (3,) or (N, 3).")                \
  X(tip_rotation, "q", "R", 0, 0, spatial, "",                                                     \
    "The tip frame's rotation in the base frame: (3, 3) or (N, 3, 3). Spatial arms only.")         \
  X(jacobian, "q", "J", 0, 0, always, "(7)",                                                       \
    "J(q) of eq. (7): planar (3, n), rows (x, y, phi); spatial (6, n), the tip's linear then "     \
    "angular velocity in the base frame; (N, m, n) for N states.")                                 \
  X(jacobian_dot_qd, "q qd", "a", 0, 0, always, "(8)",                                             \
    "dJ/dt qd, rows as J's: (m,) or (N, m).")                                                      \
  X(joint_torque, "q qd qc_dd", "tau_a", 1, 1, always, "(20)",                                     \
    "eq. (20): tau_a for the accelerations qc_dd of q_c (order of `controlled`). Returns "         \
    "(tau_a, status): tau_a (r,) in the order of `actuated`, status 0, or 1 where M_pd is "        \
    "singular (tau_a zero there); for N states (N, r) and an (N,) int32 array.")                   \
  X(braked_torque, "q qd qa_dd", "tau_a", 1, 1, always, "(21)",                                    \
    "eq. (21), every passive joint braked: tau_a for the accelerations qa_dd of the actuated "     \
    "joints (order of `actuated`). Returns (tau_a, status).")                                      \
  X(cartesian_torque, "q qd xa_dd", "tau_a", 1, 1, cartesian, "(12)",                              \
    "eq. (12): tau_a for the accelerations xa_dd of the task coordinates x_a (order of "           \
    "`cartesian`). Returns (tau_a, status): status 1 where J or M_p K_p is singular. n <= 3 "      \
    "only.")                                                                                       \
  X(inverse_dynamics_derivatives, "q qd qdd", "dtau_dq dtau_dqd", 0, 1, derivatives, "(1)",        \
    "(dtau_dq, dtau_dqd): the derivatives of tau = M(q) qdd + b(q, qd), eq. (1), in q and qd at "  \
    "fixed qdd, entry (i, j) = d tau_i / d x_j: (n, n) each, or (N, n, n). dtau/dqdd is M.")       \
  X(forward_dynamics_derivatives, "q qd tau", "dqdd_dq dqdd_dqd Minv", 0, 1, derivatives, "(1)",   \
    "(dqdd_dq, dqdd_dqd, Minv): the derivatives of qdd = M^-1 (tau - b), eq. (1) solved, in q "    \
    "and qd at fixed tau, entry (i, j) = d qdd_i / d x_j, and M^-1 = d qdd / d tau: (n, n) "       \
    "each, or (N, n, n).")                                                                         \
  X(regressor, "q qd qdd", "Y", 0, 0, regressor, "(1)",                                            \
    "Y(q, qd, qdd) with tau = Y pi: eq. (1), M qdd + b, plus the joints' viscous and Coulomb "     \
    "friction, linear in the parameter vector pi (per joint: its body's mass, first moments and "  \
    "inertia about the link frame's origin, then viscous, Coulomb): (n, P) or (N, n, P).")
/* clang-format on */

#ifdef __cplusplus
#include <cstddef>
#include <string_view>

namespace underact::model {

/// A kernel of the registry, by its place in UNDERACT_KERNELS.
enum class KernelId : int {
#define UNDERACT_KERNEL_ID(NAME, ...) NAME,
  UNDERACT_KERNELS(UNDERACT_KERNEL_ID)
#undef UNDERACT_KERNEL_ID
};

/// Where a kernel exists: on every arm, only with the Cartesian law (n <= 3), only on spatial
/// arms, on every arm whose kernels were generated with their derivatives, or with their
/// regressor.
enum class Availability { always, cartesian, spatial, derivatives, regressor };

/// One entry of UNDERACT_KERNELS (the fields as described there).
struct KernelInfo {
  KernelId id;
  const char* name;
  const char* inputs;
  const char* outputs;
  bool status;
  bool batch;
  Availability available;
  const char* equation;
  const char* doc;
};

inline constexpr KernelInfo kKernels[] = {
#define UNDERACT_KERNEL_INFO(NAME, IN, OUT, STATUS, BATCH, AVAILABLE, EQ, DOC) \
  {KernelId::NAME, #NAME, IN, OUT, STATUS != 0, BATCH != 0, Availability::AVAILABLE, EQ, DOC},
    UNDERACT_KERNELS(UNDERACT_KERNEL_INFO)
#undef UNDERACT_KERNEL_INFO
};
inline constexpr int kKernelCount = static_cast<int>(sizeof(kKernels) / sizeof(kKernels[0]));
/// The most inputs, and outputs, of any kernel.
inline constexpr int kMaxKernelInputs = 3, kMaxKernelOutputs = 3;

constexpr const KernelInfo& kernel_info(KernelId k) { return kKernels[static_cast<int>(k)]; }

/// Whether an arm has kernel `e`: a spatial arm or a planar one, with the Cartesian law or not,
/// with the derivative kernels or not (underact-gen --derivatives; the numeric backend: always),
/// with the regressor or not (underact-gen --regressor; the numeric backend: always).
constexpr bool kernel_available(const KernelInfo& e, bool spatial, bool cartesian, bool derivatives,
                                bool regressor) {
  switch (e.available) {
    case Availability::always:
      return true;
    case Availability::cartesian:
      return cartesian;
    case Availability::spatial:
      return spatial;
    case Availability::derivatives:
      return derivatives;
    case Availability::regressor:
      return regressor;
  }
  return false;
}

/// The regressor's columns per joint i (docs/identification.md, "The parameter vector"): body
/// i's inertial parameters, planar m, m c_x, m c_y, I_zz (4), spatial m, m c_x, m c_y, m c_z,
/// I_xx, I_xy, I_xz, I_yy, I_yz, I_zz (10), c the COM in link i's frame and the inertia about
/// that frame's origin, then joint i's viscous and Coulomb friction coefficients (2).
constexpr int regressor_columns_per_joint(bool spatial) { return spatial ? 12 : 6; }
/// The inertial parameters per body: 4 planar, 10 spatial.
constexpr int inertial_parameters_per_body(bool spatial) { return spatial ? 10 : 4; }

/// The rows of J and of Jdot qd (a): 3 on a planar arm (x, y, phi), 6 on a spatial one.
constexpr int task_rows(bool spatial) { return spatial ? 6 : 3; }

/// The number of space-separated names in an INPUTS or OUTPUTS list.
constexpr int array_count(std::string_view list) {
  int count = 0;
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i] != ' ' && (i == 0 || list[i - 1] == ' ')) ++count;
  return count;
}
/// Name i of an INPUTS or OUTPUTS list ("" past its end).
constexpr std::string_view array_name(std::string_view list, int i) {
  std::size_t start = 0;
  for (int k = 0; start < list.size(); ++k) {
    std::size_t end = list.find(' ', start);
    if (end == std::string_view::npos) end = list.size();
    if (k == i) return list.substr(start, end - start);
    start = end + 1;
  }
  return {};
}

/// An array's shape per state: rows, and cols (0 for a vector); rows -1 for an unknown name.
struct ArrayShape {
  int rows = -1, cols = 0;
  constexpr int size() const { return cols > 0 ? rows * cols : rows; }
};
/// The shape of the array `name` (the list in the comment above) for n joints, r actuated and
/// p passive, on a planar or a spatial arm.
constexpr ArrayShape array_shape(std::string_view name, int n, int r, int p, bool spatial) {
  const int m = task_rows(spatial);
  if (name == "q" || name == "qd" || name == "tau" || name == "qdd" || name == "b") return {n, 0};
  if (name == "M" || name == "dtau_dq" || name == "dtau_dqd" || name == "dqdd_dq" ||
      name == "dqdd_dqd" || name == "Minv")
    return {n, n};
  if (name == "x") return {3, 0};
  if (name == "R") return {3, 3};
  if (name == "a") return {m, 0};
  if (name == "J") return {m, n};
  if (name == "qc_dd" || name == "qa_dd" || name == "xa_dd" || name == "tau_a") return {r, 0};
  if (name == "hold") return {p, 0};
  if (name == "Y") return {n, n * regressor_columns_per_joint(spatial)};
  return {};
}

}  // namespace underact::model
#endif

#endif /* UNDERACT_KERNEL_REGISTRY_H */
