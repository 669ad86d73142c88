// The generated test robots of tests/specs/ that the kernel tests (test_generated) link, and
// their kernel tables declared for C++: kernel_table_NAME() (runtime/model/kernel_table.h).
#pragma once

#include "runtime/model/kernel_table.h"

// tchain2..8 and 10 with NAME_forward_dynamics by the faster method (LDL^T up to n = 10),
// taba2, taba3, taba8 forced to articulated bodies; tgeom2, tgeom3, tgeom4 and tabag3 (ABA)
// with the general geometry (axis signs, zero offsets, across offsets; docs/spec.md "Frames"),
// tbakedg3 (tabag3 baked); tspatial3, a spatial arm with the Cartesian law, tbakeds3 (it
// baked) and tabas3 (it by articulated bodies).
// clang-format off
#define UNDERACT_TEST_ROBOTS(X)                                                           \
  X(tchain2) X(tchain3) X(tchain4) X(tchain5) X(tchain6) X(tchain7) X(tchain8) X(tchain10) \
  X(taba2) X(taba3) X(taba8) X(tbaked2) X(tgeom2) X(tgeom3) X(tgeom4) X(tabag3) X(tbakedg3) \
  X(tspatial3) X(tbakeds3) X(tabas3)
// clang-format on
UNDERACT_TEST_ROBOTS(UNDERACT_DECLARE_KERNEL_TABLE)
