/** @file
 * The uniform view of one robot's generated kernels (the C ABI of docs/abi.md): its tables, and
 * each kernel behind a function pointer taking the NAME_params struct as void*. underact-gen
 * emits one, NAME_table.c, beside NAME.c: compiled into the runtime for the robots of robots/,
 * or into a shared object that the runtime loads (runtime/model/kernel_cache.h), which then
 * checks abi_version, table_size and structure_hash before it calls anything.
 *
 * Plain C, so that the generated code compiles with a C compiler; underact-gen copies this file
 * into every NAME_table.c (one definition for both sides). */
#ifndef UNDERACT_KERNEL_TABLE_H
#define UNDERACT_KERNEL_TABLE_H

#include <stddef.h>

/** Raised whenever the layout of underact_kernel_table or of the parameters it takes changes
 * (5: a spatial arm's parameters in the linear form). */
#define UNDERACT_KERNEL_ABI 5

/** One robot's kernels and tables: NAME_kernel_table, defined in NAME_table.c. Each kernel
 * takes the NAME_params struct as `const void*` (`void*` for the two that fill it in) and is
 * otherwise NAME.h's function of the same name. */
typedef struct underact_kernel_table {
  int abi_version;               /**< UNDERACT_KERNEL_ABI of the generator */
  int table_size;                /**< sizeof(underact_kernel_table) of the generator */
  const char* generator_version; /**< underact-gen's version */
  const char* structure_hash; /**< description/structure_hash.h of the spec it was generated from */
  const char* name;
  int dof;
  int actuated;
  int baked;                  /**< parameters folded in: the kernels ignore the params they get */
  int has_cartesian;          /**< n <= 3 */
  int spatial;                /**< a spatial arm: J and Jdot_qd have 6 rows, tip_rotation is set */
  const int* controlled;      /**< r joint indices of q_c */
  const int* actuated_joints; /**< r joint indices of q_a */
  const int* cartesian;       /**< r indices into the task coordinates of x_a; null without it */
  size_t params_size; /**< sizeof(NAME_params): planar 4n + 2 doubles, n more per offset kind;
                         spatial 10n + 3 */
  void (*default_params)(void* p);
  /* Planar: n masses, inertias, lengths and coms, 2 gravity; spatial, the linear form: n
   * masses, in `inertia` 6n inertias about the link frames' origins (xx, xy, xz, yy, yz, zz per
   * link), length unused (NULL), in `com` 3n first moments m c, 3 gravity. */
  void (*set_params)(void* p, const double* mass, const double* inertia, const double* length,
                     const double* com, const double* gravity);
  void (*mass_matrix)(const void* p, const double* q, double* M);
  void (*bias)(const void* p, const double* q, const double* qd, double* b);
  void (*dynamics)(const void* p, const double* q, const double* qd, double* M, double* b);
  void (*forward_dynamics)(const void* p, const double* q, const double* qd, const double* tau,
                           double* qdd);
  void (*braked_forward_dynamics)(const void* p, const double* q, const double* qd,
                                  const double* tau, double* qa_dd, double* hold);
  void (*tip)(const void* p, const double* q, double* x);
  void (*tip_rotation)(const void* p, const double* q, double* R); /**< null on a planar arm */
  void (*jacobian)(const void* p, const double* q, double* J);
  void (*jacobian_dot_qd)(const void* p, const double* q, const double* qd, double* a);
  int (*joint_torque)(const void* p, const double* q, const double* qd, const double* qc_dd,
                      double* tau_a);
  int (*braked_torque)(const void* p, const double* q, const double* qd, const double* qa_dd,
                       double* tau_a);
  int (*cartesian_torque)(const void* p, const double* q, const double* qd, const double* xa_dd,
                          double* tau_a); /**< null without Cartesian law */
  /* The derivatives of eq. (1) (docs/abi.md, "Derivative kernels"), n x n row-major each; null
   * (and their batched forms) in kernels generated without underact-gen --derivatives. */
  void (*inverse_dynamics_derivatives)(const void* p, const double* q, const double* qd,
                                       const double* qdd, double* dtau_dq, double* dtau_dqd);
  void (*forward_dynamics_derivatives)(const void* p, const double* q, const double* qd,
                                       const double* tau, double* dqdd_dq, double* dqdd_dqd,
                                       double* Minv);
  /* The regressor of eq. (1) with friction (docs/abi.md, "Regressor kernel"), n x P row-major;
   * null in kernels generated without underact-gen --regressor. */
  void (*regressor)(const void* p, const double* q, const double* qd, const double* qdd, double* Y);
  /* The batched forms over `count` states, structure of arrays (element i of state k at */
  /* [i * count + k]); the laws set status[k] and return how many states have status 1. */
  void (*dynamics_batch)(const void* p, int count, const double* q, const double* qd, double* M,
                         double* b);
  void (*forward_dynamics_batch)(const void* p, int count, const double* q, const double* qd,
                                 const double* tau, double* qdd);
  int (*joint_torque_batch)(const void* p, int count, const double* q, const double* qd,
                            const double* qc_dd, double* tau_a, int* status);
  int (*braked_torque_batch)(const void* p, int count, const double* q, const double* qd,
                             const double* qa_dd, double* tau_a, int* status);
  int (*cartesian_torque_batch)(const void* p, int count, const double* q, const double* qd,
                                const double* xa_dd, double* tau_a,
                                int* status); /**< null without Cartesian law */
  void (*inverse_dynamics_derivatives_batch)(const void* p, int count, const double* q,
                                             const double* qd, const double* qdd, double* dtau_dq,
                                             double* dtau_dqd);
  void (*forward_dynamics_derivatives_batch)(const void* p, int count, const double* q,
                                             const double* qd, const double* tau, double* dqdd_dq,
                                             double* dqdd_dqd, double* Minv);
} underact_kernel_table;

#ifdef __cplusplus
namespace underact::model {
using KernelTable = ::underact_kernel_table;
}  // namespace underact::model
/** Declares robot NAME's table (NAME_table.c) and underact::model::kernel_table_NAME() for C++. */
#define UNDERACT_DECLARE_KERNEL_TABLE(NAME)                                         \
  extern "C" const underact_kernel_table NAME##_kernel_table;                       \
  namespace underact::model {                                                       \
  inline const KernelTable& kernel_table_##NAME() { return ::NAME##_kernel_table; } \
  }
#endif

#endif /* UNDERACT_KERNEL_TABLE_H */
