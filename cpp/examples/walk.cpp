// The locomotion controller from C++, as a robot's 1 kHz loop would call it: HyQ stands up,
// trots at 0.3 m/s, turns, stops and stands down. The "robot" here is a stand-in that follows
// the joint references with noise and reports the last torques as measured (replace
// read_sensors / write_torques with your hardware interface); the point is the API and the
// tick's timing, not the physics (see `legato run` for the simulated robot).
//   legato_walk path/to/hyq_no_sensors.urdf
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "hyq.hpp"

int main(int argc, char** argv) {
  using namespace legato;
  return examples::run_main(argc, argv, "legato_walk HYQ_URDF", [](int, char** args) {
    auto model = examples::load_hyq(args[1]);
    LocomotionParameters p;  // Table 2 and Sec. 5 defaults; a profile would set these
    p.nominal_posture = examples::hyq_nominal_posture(*model);
    p.stance_kd = 40.0;
    // The stand-in robot below does not move under the torques, so a leg may stay at its
    // torque limit; on a real robot, keep the default (0.5 s) and let the supervisor damp.
    p.safety_saturation_time = 1e9;
    LocomotionController loco(model, p, {Gait::trot(0.8, 0.65), Gait::crawl(1.6, 0.8)}, "S1");

    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 1.0);
    Eigen::Vector4d quat(0, 0, 0, 1);
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
    Vector q = p.nominal_posture, dq = Vector::Zero(12), tau = Vector::Zero(12);
    auto read_sensors = [&]() {
      for (int j = 0; j < 12; ++j) {
        q[j] = loco.joint_reference()[j] + 0.002 * noise(rng);
        dq[j] = loco.joint_velocity_reference()[j] + 0.02 * noise(rng);
        tau[j] = loco.torques()[j];
      }
    };
    LocomotionCommand cmd;
    std::vector<double> walking_us;
    LocomotionMode last = LocomotionMode::Idle;
    loco.stand_up();
    const int ticks = 12000;  // 12 s at 1 kHz
    for (int i = 0; i < ticks; ++i) {
      if (i == 3000) {
        cmd.twist << 0.3, 0.0, 0.0;
        loco.set_command(cmd);
        loco.start_walking();
      }
      if (i == 7000) {
        cmd.twist << 0.1, 0.0, 0.3;
        loco.set_command(cmd);
      }
      if (i == 9000) loco.stand_down();
      read_sensors();
      const auto t0 = Clock::now();
      const Vector& out = loco.update(quat, gyro, q, dq, tau);  // write_torques(out)
      const double us = us_since(t0);
      (void)out;
      if (loco.mode() == LocomotionMode::Walking) walking_us.push_back(us);
      if (loco.mode() != last) {
        std::printf("t = %5.2f s: %s%s%s\n", i * p.dt, to_string(loco.mode()), loco.in_safe_mode() ? ", " : "",
                    loco.in_safe_mode() ? to_string(loco.safety_reason()) : "");
        last = loco.mode();
      }
    }
    std::sort(walking_us.begin(), walking_us.end());
    const auto pct = [&](double f) { return walking_us[static_cast<size_t>(f * (walking_us.size() - 1))]; };
    std::printf("walking ticks: %zu, touch-downs %d (%d by timeout), tick median %.1f us, p99 %.1f us, max %.1f us\n",
                walking_us.size(), loco.touchdowns(), loco.late_touchdowns(), pct(0.5), pct(0.99), walking_us.back());
    const bool ok = last == LocomotionMode::Down && loco.touchdowns() > 10 && walking_us.size() > 5000;
    std::printf(ok ? "walk: OK\n" : "walk: FAILED\n");
    return ok ? 0 : 1;
  });
}
