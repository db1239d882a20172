// Fuzzes the locomotion tick, both stacks: random and adversarial readings (NaN, infinities,
// huge and tiny values, a zero quaternion, frozen readings) and random API calls (commands,
// gaits, damp, passive, reset, stand-up, stand-down) at random ticks. Every tick must return
// finite torques within the URDF's effort limits, and never throw for a value.
//   test_fuzz_tick HYQ_URDF [ticks]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

#include "../examples/hyq.hpp"

namespace {

using namespace legato;

double adversarial(std::mt19937& rng, double normal) {
  static const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  1e300, -1e300, 1e12, -1e6, 4.9e-324, 0.0};
  std::uniform_int_distribution<int> pick(0, 8);
  return (rng() % 2) ? values[pick(rng)] : normal * 1e3;
}

int fuzz(const char* urdf, StackKind stack, int ticks) {
  auto model = examples::load_hyq(urdf);
  LocomotionParameters p;
  p.nominal_posture = examples::hyq_nominal_posture(*model);
  p.stand_up_time = 0.2;
  p.stand_down_time = 0.2;
  LocomotionController loco(model, p, {Gait::trot(0.8, 0.65), Gait::crawl(1.6, 0.8)}, to_string(stack));
  const Vector& limit = model->joint_torque_limit();
  std::mt19937 rng(stack == StackKind::S1 ? 5 : 6);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Eigen::Vector4d quat(0, 0, 0, 1);
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  Vector q = p.nominal_posture, dq = Vector::Zero(12), tau = Vector::Zero(12);
  int bad_ticks = 0, thrown = 0, safe_ticks = 0, state_errors = 0;
  for (int i = 0; i < ticks; ++i) {
    // Mostly plausible readings near the references, with bursts of bad ones.
    const bool burst = (i / 97) % 5 == 3;
    for (int j = 0; j < 12; ++j) {
      q[j] = loco.joint_reference()[j] + 0.05 * N(rng);
      dq[j] = 2.0 * N(rng);
      tau[j] = loco.torques()[j] + 5.0 * N(rng);
    }
    for (int k = 0; k < 3; ++k) gyro[k] = 0.5 * N(rng);
    quat << 0.1 * N(rng), 0.1 * N(rng), 0.1 * N(rng), 1.0;
    if (burst || U(rng) < 0.02) {
      const int channel = static_cast<int>(rng() % 5);
      const int j = static_cast<int>(rng() % 12);
      if (channel == 0) quat[j % 4] = adversarial(rng, N(rng));
      if (channel == 1) gyro[j % 3] = adversarial(rng, N(rng));
      if (channel == 2) q[j] = adversarial(rng, N(rng));
      if (channel == 3) dq[j] = adversarial(rng, N(rng));
      if (channel == 4) tau[j] = adversarial(rng, N(rng));
      if (U(rng) < 0.1) quat.setZero();
    }
    // Random API calls, as a user or a teleoperator may make them at any tick.
    try {
      const double r = U(rng);
      if (r < 0.002) loco.stand_up();
      else if (r < 0.004) loco.start_walking();
      else if (r < 0.005) loco.stop_walking();
      else if (r < 0.006) loco.stand_down();
      else if (r < 0.007) loco.set_gait(U(rng) < 0.5 ? "trot" : "crawl");
      else if (r < 0.0075) loco.damp();
      else if (r < 0.0080) loco.passive();
      else if (r < 0.0100) loco.reset();
      else if (r < 0.0200) {
        LocomotionCommand c;
        c.twist << 2.0 * N(rng), 2.0 * N(rng), 2.0 * N(rng);
        c.rpy << 0.2 * N(rng), 0.2 * N(rng), N(rng);
        c.height = 0.4 + 0.3 * U(rng);
        loco.set_command(c);
      }
    } catch (const StateError&) {
      ++state_errors;  // reset() or stand_up() refused: the robot is neither upright nor still
    } catch (const InvalidParameterError&) {
      // a command out of range: refused before the tick, as documented
    }
    try {
      const Vector& out = loco.update(quat, gyro, q, dq, tau);
      bool ok = out.allFinite();
      for (int j = 0; j < 12; ++j) ok = ok && std::abs(out[j]) <= limit[j] * (1.0 + 1e-12);
      if (!ok) {
        ++bad_ticks;
        if (bad_ticks < 5) std::printf("tick %d: torques not finite or beyond the limits\n", i);
      }
    } catch (const std::exception& e) {
      ++thrown;
      if (thrown < 5) std::printf("tick %d threw: %s\n", i, e.what());
    }
    safe_ticks += loco.in_safe_mode() ? 1 : 0;
  }
  std::printf("fuzz %s: %d ticks, %d with bad torques, %d threw, %d in a safe mode, %d refused "
              "reset/stand_up\n",
              to_string(stack), ticks, bad_ticks, thrown, safe_ticks, state_errors);
  return bad_ticks == 0 && thrown == 0 && safe_ticks > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return legato::examples::run_main(argc, argv, "test_fuzz_tick HYQ_URDF [ticks]", [](int n, char** args) {
    const int ticks = n > 2 ? std::atoi(args[2]) : 20000;
    int rc = fuzz(args[1], StackKind::S1, ticks);
    rc |= fuzz(args[1], StackKind::S3, ticks);
    std::printf(rc == 0 ? "fuzz: PASS\n" : "fuzz: FAIL\n");
    return rc;
  });
}
