// The structure hash: what the kernels depend on changes it, parameter values do not; an arm
// without the general geometry keeps the hash it had before the geometry keys existed.
#include "description/structure_hash.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>

using namespace underact::description;

TEST_CASE("the structure hash covers the axis signs and which kinds of offset an arm has",
          "[description][hash]") {
  const RobotSpec base = load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  // The hash of uarm2 is the one the checked-in generated/uarm2/uarm2_table.c carries.
  const std::string h = structure_hash(base);
  std::ifstream table(UNDERACT_SOURCE_DIR "/generated/uarm2/uarm2_table.c");
  const std::string text{std::istreambuf_iterator<char>(table), std::istreambuf_iterator<char>()};
  CHECK(text.find("\"" + h + "\"") != std::string::npos);
  RobotSpec s = base;
  s.joints[1].axis = -1;
  const std::string axis = structure_hash(s);
  CHECK(axis != h);
  RobotSpec o = base;
  o.joints[0].zero_offset = 0.1;
  const std::string offset = structure_hash(o);
  CHECK(offset != h);
  o.joints[0].zero_offset = -2.0;  // another value of a kind it has: the same kernels
  CHECK(structure_hash(o) == offset);
  RobotSpec l = base;
  l.joints[1].link.length_across = 0.01;
  RobotSpec c = base;
  c.joints[1].link.com_across = 0.01;
  const std::string across_l = structure_hash(l), across_c = structure_hash(c);
  for (const auto& other : {axis, offset, across_l}) CHECK(across_c != other);
  CHECK(across_l != axis);
  CHECK(across_l != offset);
  CHECK(across_l != h);
  // Masses and lengths are parameters.
  RobotSpec m = base;
  m.joints[0].link.mass = 7.0;
  m.joints[0].link.length = 0.9;
  CHECK(structure_hash(m) == h);
}
