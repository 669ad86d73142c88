// The text templates of templates/, embedded at build time (cmake/embed_text.cmake).
#pragma once

namespace underact::gen {
extern const char* const kRobotHeaderTemplate;  // templates/robot.h.mustache
extern const char* const kRobotSourceTemplate;  // templates/robot.c.mustache
}  // namespace underact::gen
