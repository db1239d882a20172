// Proves that a control tick allocates nothing on the heap once the controller is constructed:
// malloc, calloc, realloc and aligned allocations of the whole process (this program, Pinocchio,
// ProxQP, the C++ runtime) are counted while a flag is armed. The library is also built with
// EIGEN_RUNTIME_NO_MALLOC, so an Eigen allocation in our own code aborts with its location.
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <string>
#include <random>
#include <execinfo.h>
#include <unistd.h>

#include "../examples/hyq.hpp"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

static volatile bool g_armed = false;
static volatile bool g_in_solver = false;
static volatile long g_allocations = 0;         // outside the QP back-end: must stay 0
static volatile long g_solver_allocations = 0;  // inside ProxQP's solve: reported
static volatile long g_solver_ticks_allocating = 0;

extern "C" {
void* malloc(size_t n) {
  if (g_armed) {
    ++(g_in_solver ? g_solver_allocations : g_allocations);
    if (std::getenv("LEGATO_ALLOC_TRACE") && g_allocations + g_solver_allocations <= 3) {
      // Where the first allocations come from (debugging aid).
      g_armed = false;
      void* frames[32];
      const int k = backtrace(frames, 32);
      backtrace_symbols_fd(frames, k, STDERR_FILENO);
      write(STDERR_FILENO, "----\n", 5);
      g_armed = true;
    }
  }
  return __libc_malloc(n);
}
void* calloc(size_t a, size_t b) {
  if (g_armed) ++(g_in_solver ? g_solver_allocations : g_allocations);
  return __libc_calloc(a, b);
}
void* realloc(void* p, size_t n) {
  if (g_armed) ++(g_in_solver ? g_solver_allocations : g_allocations);
  return __libc_realloc(p, n);
}
void* memalign(size_t a, size_t n) {
  if (g_armed) ++(g_in_solver ? g_solver_allocations : g_allocations);
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, size_t a, size_t n) {
  if (g_armed) ++(g_in_solver ? g_solver_allocations : g_allocations);
  *p = __libc_memalign(a, n);
  return *p ? 0 : 12;
}
void* aligned_alloc(size_t a, size_t n) {
  if (g_armed) ++(g_in_solver ? g_solver_allocations : g_allocations);
  return __libc_memalign(a, n);
}
void free(void* p) { __libc_free(p); }
}

namespace {

/// Runs another back-end and books the allocations made inside it apart.
class CountingBackend final : public legato::QpBackend {
 public:
  explicit CountingBackend(std::unique_ptr<legato::QpBackend> inner) : inner_(std::move(inner)) {}
  const char* name() const override { return inner_->name(); }
  int iterations() const override { return inner_->iterations(); }
  void reset() override { inner_->reset(); }
  bool needs_hessian() const override { return inner_->needs_hessian(); }
  legato::QpStatus solve(const legato::QpProblem& qp, Eigen::Ref<legato::Vector> x) override {
    const long before = g_solver_allocations;
#ifdef EIGEN_RUNTIME_NO_MALLOC
    const bool allowed = Eigen::internal::is_malloc_allowed();
    Eigen::internal::set_is_malloc_allowed(true);
#endif
    g_in_solver = true;
    const auto status = inner_->solve(qp, x);
    g_in_solver = false;
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(allowed);
#endif
    if (g_armed && g_solver_allocations != before) ++g_solver_ticks_allocating;
    return status;
  }

 private:
  std::unique_ptr<legato::QpBackend> inner_;
};

void arm(bool on) {
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(!on);
#endif
  g_armed = on;
}

int run(const char* urdf, bool use_s3) {
  using namespace legato;
  HqpSettings settings;
  if (std::getenv("LEGATO_BACKEND")) settings.backend = std::getenv("LEGATO_BACKEND");
  examples::HyqWbc hyq(urdf, use_s3 ? StackKind::S3 : StackKind::S1, settings);
  auto& wbc = hyq.wbc;
  auto& contacts = hyq.contacts;
  auto& tasks = hyq.tasks;
  const Vector& q0 = hyq.q0;
  for (int k = 0; k < wbc.hqp().n_levels(); ++k) {
    const auto& p = wbc.hqp().problem(k);
    wbc.hqp().set_backend(k, std::make_unique<CountingBackend>(
                                 make_qp_backend(settings.backend, p.n(), p.n_eq(), p.n_in(), settings.qp)));
  }

  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::Vector4d quat(0, 0, 0, 1);
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Vector q(12), v(12);
  auto tick = [&](int i) {
    // Random stance sets (2, 3 and 4 feet), states and references, all without allocating.
    for (int f = 0; f < 4; ++f) contacts->set_stance(f, ((i >> f) & 1) == 0 || (i % 3 == 0));
    if (i % 7 == 0) contacts->set_normal_force_limit(0, 100.0 + (i % 5) * 50.0);
    for (int j = 0; j < 12; ++j) {
      q[j] = q0[j] + 0.1 * noise(rng);
      v[j] = 0.5 * noise(rng);
    }
    for (int k = 0; k < 3; ++k) omega[k] = 0.2 * noise(rng);
    quat << 0.05 * noise(rng), 0.05 * noise(rng), 0.05 * noise(rng), 1.0;
    tasks.orientation->set_reference_rpy(0.05, -0.05, 0.0, OrientationFrame::Horizontal);
    tasks.posture->set_joint_gains(i % 12, 300.0, 8.0);
    return wbc.update(quat, omega, q, v);
  };
  for (int i = 0; i < 20; ++i) tick(i);  // construction-time work of the back-ends
  int ok = 0;
  arm(true);
  int printed = 0;
  for (int i = 20; i < 2020; ++i) {
    const TickStatus s = tick(i);
    const bool solved = s == TickStatus::Ok || s == TickStatus::Clipped;  // Clipped: at the torque limits
    ok += solved ? 1 : 0;
    if (!solved && printed < 5) {
      arm(false);
      ++printed;
      std::printf("tick %d: %s, levels:", i, to_string(s));
      for (int k = 0; k < wbc.hqp().n_levels(); ++k) {
        std::printf(" %s (%d it)", to_string(wbc.hqp().level_result(k).status),
                    wbc.hqp().level_result(k).iterations);
      }
      std::printf("\n");
      arm(true);
    }
  }
  arm(false);
  std::printf(
      "%s: %d of 2000 ticks solved; heap allocations outside the QP back-end: %ld; inside %s's "
      "solve: %ld, in %ld of %d QP solves\n",
      use_s3 ? "S3" : "S1", ok, static_cast<long>(g_allocations), settings.backend.c_str(),
      static_cast<long>(g_solver_allocations), static_cast<long>(g_solver_ticks_allocating),
      2000 * wbc.hqp().n_levels());
  if (g_allocations != 0) return 1;
  // Legato's own back-end (the default) allocates nothing either; ProxQP's are only reported.
  if (settings.backend == "activeset" && g_solver_allocations != 0) return 1;
  if (ok < 1900) {
    std::printf("too many ticks not ok\n");
    return 1;
  }
  return 0;
}

/// The whole locomotion tick (screen, estimators, scheduler, planner, trajectories, CLIK, WBC,
/// supervisor) through stand-up, walking (trot, then a switch to crawl), command changes and
/// stand-down, then bad readings (NaN, absurd) that the screen replaces and that finally trip the
/// supervisor, Damping, Passive, reset and a second stand-up. The plant is synthetic: the
/// measured state follows the references with noise, the measured torques are the last output,
/// so swings end by the touch-down timeout as well as by contact (and a leg may stay at its
/// torque limit, which the saturation check would trip on: it is off here).
/// With `release` 1: the torque limits in the QPs, released after a large velocity error (the
/// synthetic plant's odometry errs often, so the limits toggle on many ticks). With 2: the limits
/// engaged by saturation (from the stand-up, held 50 ms) and released after pushes. With 0: the
/// swing legs' joint margin (swing_joint_margin) on.
int run_locomotion(const char* urdf, const char* stack, int release = 0) {
  using namespace legato;
  auto model = examples::load_hyq(urdf);
  LocomotionParameters p;
  p.nominal_posture = examples::hyq_nominal_posture(*model);
  if (release) {
    p.torque_limits = release == 1;
    p.torque_limits_release_error = 0.1;
    p.torque_limits_release_time = 0.05;
  }
  if (release == 2) {
    p.torque_limits_saturation = 0.3;
    p.torque_limits_saturation_hold = 0.05;
  }
  if (!release) p.swing_joint_margin = 0.2;  // the swing legs' range-aware CLIK, on many swing ticks
  p.stand_up_time = 0.3;
  p.stand_down_time = 0.3;
  p.safety_saturation_time = 1e9;
  p.velocity_accelerometer = true;  // the fused velocity estimate (and, on some ticks, without a reading)
  std::vector<Gait> gaits = {Gait::trot(0.8, 0.65), Gait::crawl(1.6, 0.8)};
  LocomotionController loco(model, p, gaits, stack);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::Vector4d quat(0, 0, 0, 1);
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero(), accel(0.0, 0.0, 9.81);
  Vector q = p.nominal_posture, dq = Vector::Zero(12), tau = Vector::Zero(12);
  LocomotionCommand cmd;
  auto tick = [&](int i) {
    for (int j = 0; j < 12; ++j) {
      q[j] = loco.joint_reference()[j] + 0.01 * noise(rng);
      dq[j] = loco.joint_velocity_reference()[j] + 0.05 * noise(rng);
      tau[j] = loco.torques()[j] + 0.5 * noise(rng);
    }
    for (int k = 0; k < 3; ++k) gyro[k] = 0.02 * noise(rng);
    quat << 0.01 * noise(rng), 0.01 * noise(rng), 0.01 * noise(rng), 1.0;
    cmd.twist << 0.3 * std::sin(i * 1e-3), 0.1, 0.2 * std::cos(i * 1e-3);
    cmd.rpy << 0.05, -0.05, 0.0;
    cmd.height = 0.55 + 0.02 * std::sin(i * 2e-3);
    loco.set_command(cmd);
    if (i == 400) loco.start_walking();
    if (i == 2500) loco.set_gait("crawl");
    if (i == 5000) loco.stand_down();
    if (i >= 6000 && i < 6005) q[3] = std::nan("");  // replaced: goes on
    if (i >= 6100 && i < 6200) dq[5] = 1e9;          // absurd for 100 ms: trips
    if (i == 6700) loco.reset();                     // lying still in Damping
    if (i == 6750) loco.stand_up();
    if (i == 7100) loco.passive();
    for (int k = 0; k < 3; ++k) accel[k] = (k == 2 ? 9.81 : 0.0) + 0.5 * noise(rng);
    if (i % 500 == 7) accel[1] = std::nan("");  // not used this tick
    if (i % 7 == 3) {
      loco.update(quat, gyro, q, dq, tau);  // no accelerometer reading: the odometry alone
    } else {
      loco.update(quat, gyro, accel, q, dq, tau);
    }
  };
  loco.update(quat, gyro, q, dq, tau);  // Idle
  loco.stand_up();
  for (int i = 0; i < 20; ++i) tick(i);
  arm(true);
  int walking = 0, swings = 0, engaged = 0, active = 0;
  int replaced = 0;
  SafetyReason tripped = SafetyReason::None;
  LocomotionMode at_5999 = LocomotionMode::Idle;
  for (int i = 20; i < 7200; ++i) {
    tick(i);
    walking += loco.mode() == LocomotionMode::Walking ? 1 : 0;
    const bool up = loco.mode() == LocomotionMode::Walking || loco.mode() == LocomotionMode::Standing;
    engaged += up && loco.torque_limits_engaged() ? 1 : 0;
    active += up ? 1 : 0;
    for (int f = 0; f < 4; ++f) swings += loco.leg_phase(f) == LegPhase::Swing ? 1 : 0;
    replaced += loco.sensors_replaced();
    if (tripped == SafetyReason::None) tripped = loco.safety_reason();
    if (i == 5999) at_5999 = loco.mode();
  }
  arm(false);
  const bool toggled = !release || (loco.released_ticks() > 0 && loco.released_ticks() < walking &&
                                    engaged > 0 && engaged < active);
  const bool ok = toggled && g_allocations == 0 && g_solver_allocations == 0 && walking > 3000 && swings > 1000 &&
                  at_5999 == LocomotionMode::Down && loco.gait().name == "crawl" && replaced >= 100 &&
                  tripped == SafetyReason::SensorFault && loco.mode() == LocomotionMode::Passive &&
                  loco.torques().allFinite();
  std::printf("locomotion %s%s: %d walking ticks (%d with the torque limits released, %d engaged), %d leg-swing ticks, "
              "%d touch-downs (%d by timeout), mode before the faults %s, %d readings replaced, trip %s, final "
              "mode %s, gait %s; heap allocations: %ld\n",
              stack, release == 1 ? " (torque limits, released after pushes)" : release == 2 ? " (torque limits by saturation, released after pushes)" : "",
              walking, loco.released_ticks(), engaged, swings, loco.touchdowns(), loco.late_touchdowns(), to_string(at_5999), replaced,
              to_string(tripped), to_string(loco.mode()), loco.gait().name.c_str(),
              static_cast<long>(g_allocations + g_solver_allocations));
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: test_no_alloc HYQ_URDF\n");
    return 2;
  }
  int rc = run(argv[1], false);
  g_allocations = 0;
  g_solver_allocations = 0;
  g_solver_ticks_allocating = 0;
  rc |= run(argv[1], true);
  for (const char* stack : {"S1", "S3"}) {
    g_allocations = 0;
    g_solver_allocations = 0;
    if (!std::getenv("LEGATO_BACKEND") || std::string(std::getenv("LEGATO_BACKEND")) == "activeset") {
      rc |= run_locomotion(argv[1], stack);
      g_allocations = 0;
      g_solver_allocations = 0;
      rc |= run_locomotion(argv[1], stack, 1);
      g_allocations = 0;
      g_solver_allocations = 0;
      rc |= run_locomotion(argv[1], stack, 2);
    }
  }
  std::printf(rc == 0 ? "no_alloc: PASS\n" : "no_alloc: FAIL\n");
  return rc;
}
