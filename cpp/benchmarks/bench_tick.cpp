// C++ benchmark of one whole-body controller tick (no Python): HyQ, random stance states with
// 2, 3 or 4 feet, S1 and S3. Prints median, p99 and max per tick and the split.
//   legato_bench_tick HYQ_URDF [n_states] [S1|S3|both] [backend]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "../examples/hyq.hpp"

namespace {

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

void run(const char* urdf, int n, bool s3, const char* backend) {
  using namespace legato;
  HqpSettings settings;
  settings.backend = backend;
  examples::HyqWbc hyq(urdf, s3 ? StackKind::S3 : StackKind::S1, settings);
  auto& wbc = hyq.wbc;
  auto& contacts = hyq.contacts;
  const Vector& q0 = hyq.q0;
  std::mt19937 rng(0);
  std::normal_distribution<double> N(0.0, 1.0);
  std::vector<double> total, mod, build, solve;
  Eigen::Vector4d quat;
  Eigen::Vector3d omega;
  Vector q(12), v(12);
  int ok = 0;
  for (int i = 0; i < n; ++i) {
    int order[4] = {0, 1, 2, 3};
    std::shuffle(order, order + 4, rng);
    const int k = 2 + static_cast<int>(rng() % 3);
    for (int f = 0; f < 4; ++f) contacts->set_stance(f, false);
    for (int f = 0; f < k; ++f) contacts->set_stance(order[f], true);
    quat << 0.05 * N(rng), 0.05 * N(rng), 0.05 * N(rng), 1.0;
    for (int j = 0; j < 3; ++j) omega[j] = 0.2 * N(rng);
    for (int j = 0; j < 12; ++j) {
      q[j] = q0[j] + 0.05 * N(rng);
      v[j] = 0.3 * N(rng);
    }
    wbc.hqp().reset_warm_start();  // cold: the previous (unrelated) state's active set is no hint
    const auto t0 = Clock::now();
    const TickStatus status = wbc.update(quat, omega, q, v);
    ok += status == TickStatus::Ok || status == TickStatus::Clipped;  // solved (Clipped: at the limits)
    const auto t1 = Clock::now();
    if (i < 50) continue;  // warm-up
    const auto& t = wbc.timings();
    total.push_back(us_between(t0, t1));
    mod.push_back(t.model_update_us);
    build.push_back(t.tasks_us + t.qp_build_us);
    solve.push_back(t.qp_solve_us);
  }
  std::printf("%s [%s] C++ tick median %.1f us, p99 %.1f us, max %.1f us | model %.1f | build %.1f | "
              "solve %.1f (p99 %.1f) | %d/%d solved\n",
              s3 ? "S3" : "S1", backend, percentile(total, 0.5), percentile(total, 0.99),
              percentile(total, 1.0), percentile(mod, 0.5), percentile(build, 0.5),
              percentile(solve, 0.5), percentile(solve, 0.99), ok, n);
}

}  // namespace

int main(int argc, char** argv) {
  return legato::examples::run_main(argc, argv, "legato_bench_tick HYQ_URDF [n_states] [S1|S3|both] [backend]",
                                    [](int n_args, char** args) {
    const int n = n_args > 2 ? std::atoi(args[2]) : 3000;
    const char* which = n_args > 3 ? args[3] : "both";
    const char* backend = n_args > 4 ? args[4] : "activeset";
    if (std::strcmp(which, "S3") != 0) run(args[1], n, false, backend);
    if (std::strcmp(which, "S1") != 0) run(args[1], n, true, backend);
    return 0;
  });
}
