#include "runtime/sim/run_summary.h"

namespace underact::sim {

io::Json to_json(const RunSummary& s) {
  const bool cart = s.final_task_error_m.size() > 0;
  io::Json brakes = io::Json::array();
  for (double b : s.brake_times_s) brakes.push_back(io::number(b));
  io::Json j;
  j["scenario"] = s.scenario;
  j["controller"] = s.controller;
  j["backend"] = s.backend;
  j["delta"] = io::number(s.delta);
  j["converged"] = s.converged;
  j["brake_times_s"] = brakes;
  j["settle_time_s"] = io::number(s.settle_time_s);
  j["final_error_deg"] = cart ? io::Json(nullptr) : io::vector(s.final_error_deg);
  j["final_task_error_m"] = cart ? io::vector(s.final_task_error_m) : io::Json(nullptr);
  j["max_abs_torque"] = io::vector(s.max_abs_torque);
  j["max_task_error_m"] = io::number(s.max_task_error_m);
  j["max_abs_holding_torque"] = io::vector(s.max_abs_holding_torque);
  j["gain_scale"] = io::number(s.gain_scale);
  j["matched_peak_torque"] = io::number(s.matched_peak_torque);
  j["singular_steps"] = s.singular_steps;
  j["duration_s"] = io::number(s.duration_s);
  j["saturated_time_s"] = io::vector(s.saturated_time_s);
  j["driving_joint_turns"] = io::vector(s.driving_joint_turns);
  if (s.brake_window_reached.empty() && !s.brake_window_closest.size()) {
    j["brake_window_reached"] = nullptr;
    j["brake_window_closest"] = nullptr;
  } else {
    io::Json w = io::Json::array();
    for (char b : s.brake_window_reached) w.push_back(b != 0);
    j["brake_window_reached"] = w;
    j["brake_window_closest"] = io::vector(s.brake_window_closest);
  }
  if (s.joint_limit.reached()) {
    const JointLimitHit& h = s.joint_limit;
    j["joint_limit"] = {{"joint", h.joint},
                        {"time_s", io::number(h.time_s)},
                        {"position", io::number(h.position)},
                        {"limit", io::number(h.limit)},
                        {"unit", h.prismatic ? "m" : "deg"}};
  } else {
    j["joint_limit"] = nullptr;
  }
  j["diagnosis"] = s.diagnosis.empty() ? io::Json(nullptr) : io::Json(s.diagnosis);
  return j;
}

}  // namespace underact::sim
