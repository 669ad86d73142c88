// When a torque law's matrix counts as singular, for the generated kernels (generator/) and the
// runtime's numeric laws (runtime/model/small_solve.h) alike, so that both backends return the
// same status: a k x k matrix A is singular when |det A| <= kSingularTolerance * s^k, s the
// largest entry of the matrix A came from (M for M_pd, J_n for J, max|M| max|K_p| for M_p K_p).
#pragma once

namespace underact {

inline constexpr double kSingularTolerance = 1e-12;

}  // namespace underact
