// The text templates of templates/, embedded at build time (cmake/embed_text.cmake).
#pragma once

namespace underact::gen {
extern const char* const kRobotHeaderTemplate;  // templates/robot.h.mustache
extern const char* const kRobotSourceTemplate;  // templates/robot.c.mustache
extern const char* const kRobotTableTemplate;   // templates/robot_table.c.mustache
extern const char* const kKernelTableHeader;    // runtime/model/kernel_table.h
}  // namespace underact::gen
