// The runtime's uniform view of one robot's generated kernels (the C ABI of design §4): the
// tables, and each kernel behind a function pointer taking the NAME_params struct as void*.
// cmake/kernel_table.cc.in fills one per robot given to underact_add_robot().
#pragma once

#include <cstddef>

namespace underact {

struct KernelTable {
  const char* name;
  int dof;
  int actuated;
  bool baked;          ///< parameters folded in: the kernels ignore the params they are given
  bool has_cartesian;  ///< n <= 3
  const int* controlled;       ///< r joint indices of q_c
  const int* actuated_joints;  ///< r joint indices of q_a
  const int* cartesian;        ///< r indices into (x, y, phi) of x_a; null without Cartesian law
  std::size_t params_size;     ///< sizeof(NAME_params): 4n + 2 doubles
  void (*default_params)(void* p);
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
  void (*jacobian)(const void* p, const double* q, double* J);
  void (*jacobian_dot_qd)(const void* p, const double* q, const double* qd, double* a);
  int (*joint_torque)(const void* p, const double* q, const double* qd, const double* qc_dd,
                      double* tau_a);
  int (*braked_torque)(const void* p, const double* q, const double* qd, const double* qa_dd,
                       double* tau_a);
  int (*cartesian_torque)(const void* p, const double* q, const double* qd,
                          const double* xa_dd, double* tau_a);  ///< null without Cartesian law
  // The batched forms over `count` states, structure of arrays (element i of state k at
  // [i * count + k]); the laws set status[k] and return how many states have status 1.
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
                                int* status);  ///< null without Cartesian law
};

}  // namespace underact
