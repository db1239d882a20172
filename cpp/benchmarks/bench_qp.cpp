// C++ benchmark of QP back-ends on recorded whole-body QPs (`legato bench wbc --dump FILE`):
// Legato's active-set back-end and, when the build found it, eiquadprog (Goldfarb-Idnani, the
// solver of TSID and of many WBCs). Both get the problem in Hessian form (H, g); each solver
// object is built once per problem size and reused, as in a controller.
//   legato_bench_qp FILE [repeats]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "legato/legato.hpp"
#ifdef LEGATO_HAVE_EIQUADPROG
#include <eiquadprog/eiquadprog-fast.hpp>
#endif

namespace {

using legato::Matrix;
using legato::Vector;

struct Recorded {
  bool warm;
  int stack, level;
  legato::QpProblem p;
};

bool read_block(std::ifstream& in, double* dst, size_t count) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(dst), static_cast<std::streamsize>(count * sizeof(double))));
}

std::vector<Recorded> read_qps(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw legato::InvalidParameterError(std::string("cannot open ") + path);
  std::vector<Recorded> out;
  double hdr[6];
  while (read_block(in, hdr, 6)) {
    const int n = static_cast<int>(hdr[3]), ne = static_cast<int>(hdr[4]), ni = static_cast<int>(hdr[5]);
    Recorded r{hdr[0] != 0.0, static_cast<int>(hdr[1]), static_cast<int>(hdr[2]), legato::QpProblem(n, ne, ni)};
    auto& p = r.p;
    bool ok = read_block(in, p.H.data(), n * n) && read_block(in, p.g.data(), n) &&
              read_block(in, p.A.data(), ne * n) && read_block(in, p.b.data(), ne) &&
              read_block(in, p.C.data(), ni * n) && read_block(in, p.l.data(), ni) &&
              read_block(in, p.u.data(), ni) && read_block(in, p.lb.data(), n) && read_block(in, p.ub.data(), n);
    if (!ok) throw legato::InvalidParameterError(std::string(path) + ": truncated QP record");
    p.has_least_squares = false;
    out.push_back(std::move(r));
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

#ifdef LEGATO_HAVE_EIQUADPROG
// min 1/2 x'Hx + g'x, CE x + ce0 = 0, CI x + ci0 >= 0: the equalities, the fixed variables as
// equalities, the finite sides of C and of the bounds as one-sided rows.
struct EiqForm {
  Eigen::MatrixXd H, CE, CI;
  Eigen::VectorXd g, ce0, ci0, x;
  explicit EiqForm(const legato::QpProblem& p) : H(p.H), g(p.g) {
    const int n = p.n();
    std::vector<std::pair<Eigen::VectorXd, double>> eq, in;
    for (int i = 0; i < p.n_eq(); ++i) eq.emplace_back(p.A.row(i).transpose(), -p.b[i]);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
      if (p.lb[i] == p.ub[i]) {
        eq.emplace_back(e, -p.lb[i]);
        continue;
      }
      if (p.lb[i] > -legato::kNoBound) in.emplace_back(e, -p.lb[i]);
      if (p.ub[i] < legato::kNoBound) in.emplace_back(-e, p.ub[i]);
    }
    for (int i = 0; i < p.n_in(); ++i) {
      if (p.l[i] > -legato::kNoBound) in.emplace_back(p.C.row(i).transpose(), -p.l[i]);
      if (p.u[i] < legato::kNoBound) in.emplace_back(-p.C.row(i).transpose(), p.u[i]);
    }
    CE.resize(eq.size(), n);
    ce0.resize(eq.size());
    for (size_t i = 0; i < eq.size(); ++i) CE.row(i) = eq[i].first.transpose(), ce0[i] = eq[i].second;
    CI.resize(in.size(), n);
    ci0.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) CI.row(i) = in[i].first.transpose(), ci0[i] = in[i].second;
    x = Eigen::VectorXd::Zero(n);
  }
};
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: legato_bench_qp FILE [repeats]   (FILE from `legato bench wbc --dump FILE`)\n");
    return 2;
  }
  try {
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    const auto qps = read_qps(argv[1]);
    struct Row {
      std::vector<double> legato, eiq;
      int n = 0, legato_fail = 0, eiq_fail = 0;
      double max_diff = 0.0;
    };
    std::map<std::string, Row> rows;
    std::map<std::tuple<int, int, int>, std::unique_ptr<legato::QpBackend>> solvers;
#ifdef LEGATO_HAVE_EIQUADPROG
    eiquadprog::solvers::EiquadprogFast eiq;
#endif
    for (const auto& r : qps) {
      const auto& p = r.p;
      Row& row = rows[std::string(r.warm ? "warm" : "cold") + " S" + std::to_string(r.stack)];
      ++row.n;
      auto& s = solvers[{p.n(), p.n_eq(), p.n_in()}];
      if (!s) {
        legato::QpSettings cold;
        cold.active_set_warm_start = false;  // repeated solves of one QP: no hints from the last
        s = legato::make_qp_backend("activeset", p.n(), p.n_eq(), p.n_in(), cold);
      }
      Vector x = Vector::Zero(p.n());
      double best = 1e300;
      legato::QpStatus st = legato::QpStatus::Failed;
      for (int k = 0; k < repeats; ++k) {
        const auto t0 = legato::Clock::now();
        st = s->solve(p, x);
        best = std::min(best, legato::us_since(t0));
      }
      if (st != legato::QpStatus::Solved) {
        ++row.legato_fail;
        continue;
      }
      row.legato.push_back(best);
#ifdef LEGATO_HAVE_EIQUADPROG
      EiqForm f(p);
      best = 1e300;
      eiquadprog::solvers::EiquadprogFast_status es = eiquadprog::solvers::EIQUADPROG_FAST_OPTIMAL;
      eiq.reset(p.n(), f.CE.rows(), f.CI.rows());  // sizes its buffers (a controller does it once)
      for (int k = 0; k < repeats; ++k) {
        const auto t0 = legato::Clock::now();
        es = eiq.solve_quadprog(f.H, f.g, f.CE, f.ce0, f.CI, f.ci0, f.x);
        best = std::min(best, legato::us_since(t0));
      }
      if (es == eiquadprog::solvers::EIQUADPROG_FAST_OPTIMAL) {
        row.eiq.push_back(best);
        row.max_diff = std::max(row.max_diff, (f.x - x).cwiseAbs().maxCoeff() / (1.0 + x.cwiseAbs().maxCoeff()));
      } else {
        ++row.eiq_fail;
      }
#endif
    }
    std::printf("QP solve per level, median [us], best of %d solves each, Hessian form, C++ timers\n", repeats);
    for (const auto& [name, row] : rows) {
      const double l = median(row.legato);
      std::printf("%s, %d QPs: Legato %.1f (failed %d)", name.c_str(), row.n, l, row.legato_fail);
#ifdef LEGATO_HAVE_EIQUADPROG
      const double e = median(row.eiq);
      std::printf(" | eiquadprog %.1f (x%.2f), failed %d, max |x - x_legato| / (1 + |x_legato|) %.1e", e, e / l,
                  row.eiq_fail, row.max_diff);
#else
      std::printf(" | eiquadprog: not found at configure time");
#endif
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "legato_bench_qp: %s\n", e.what());
    return 1;
  }
  return 0;
}
