# coupling: the dimensionless coupling index of a partition from a mass matrix, its torque
# authority against gravity from M, the gravity torques and the limits, the seeded
# sampling of joint configurations, and the statistics and ranking of `underact check`. A bottom
# layer (Eigen only): the runtime's model layer and the generator (underact-gen's weak-coupling
# warning) share it, each with its own mass matrix (docs/coupling.md). Also the base parameters
# of a regressor (base_parameters.h), which the model layer's identification and underact-gen's
# --stats share likewise (docs/identification.md).
underact_layer(coupling SOURCES coupling_index.cc configuration_sampler.cc coupling_stats.cc
  torque_authority.cc base_parameters.cc
  LIBS Eigen3::Eigen)
