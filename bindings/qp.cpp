// qp/: the QP problem, settings and back-ends; the cascade's per-level results.
#include "common.hpp"

namespace legato::py {

void bind_qp(nb::module_& m) {
  m.attr("NO_BOUND") = kNoBound;
  nb::enum_<QpStatus>(m, "QpStatus")
      .value("SOLVED", QpStatus::Solved)
      .value("MAX_ITERATIONS", QpStatus::MaxIterations)
      .value("PRIMAL_INFEASIBLE", QpStatus::PrimalInfeasible)
      .value("DUAL_INFEASIBLE", QpStatus::DualInfeasible)
      .value("NON_FINITE", QpStatus::NonFinite)
      .value("FAILED", QpStatus::Failed)
      .value("NOT_RUN", QpStatus::NotRun);
  nb::class_<QpSettings>(m, "QpSettings")
      .def(nb::init<>())
      .def_rw("eps_abs", &QpSettings::eps_abs)
      .def_rw("max_iter", &QpSettings::max_iter)
      .def_rw("warm_start", &QpSettings::warm_start)
      .def_rw("active_set_hints", &QpSettings::active_set_hints)
      .def_rw("active_set_warm_start", &QpSettings::active_set_warm_start)
      .def("__repr__", [](const QpSettings& s) {
             return "QpSettings(eps_abs=" + std::to_string(s.eps_abs) + ", max_iter=" +
                    std::to_string(s.max_iter) + ", warm_start=" + (s.warm_start ? "True" : "False") + ")";
           });
  nb::class_<HqpSettings>(m, "HqpSettings")
      .def(nb::init<>())
      .def_rw("regularization", &HqpSettings::regularization)
      .def_rw("force_regularization", &HqpSettings::force_regularization)
      .def_rw("backend", &HqpSettings::backend)
      .def_rw("incremental_elimination", &HqpSettings::incremental_elimination)
      .def_rw("qp", &HqpSettings::qp)
      .def("__repr__", [](const HqpSettings& s) {
             return "HqpSettings(backend='" + s.backend + "', regularization=" + std::to_string(s.regularization) +
                    ", force_regularization=" + std::to_string(s.force_regularization) + ")";
           });
  nb::class_<QpProblem>(m, "QpProblem")
      .def_ro("H", &QpProblem::H).def_ro("g", &QpProblem::g)
      .def_ro("A", &QpProblem::A).def_ro("b", &QpProblem::b)
      .def_ro("C", &QpProblem::C).def_ro("l", &QpProblem::l).def_ro("u", &QpProblem::u)
      .def_ro("lb", &QpProblem::lb).def_ro("ub", &QpProblem::ub)
      .def("__repr__", [](const QpProblem& p) {
             return "QpProblem(n=" + std::to_string(p.n()) + ", n_eq=" + std::to_string(p.n_eq()) +
                    ", n_in=" + std::to_string(p.n_in()) + ")";
           });
  nb::class_<LevelResult>(m, "LevelResult")
      .def_ro("status", &LevelResult::status)
      .def_ro("iterations", &LevelResult::iterations)
      .def_ro("cost", &LevelResult::cost)
      .def("__repr__", [](const LevelResult& r) {
             return std::string("LevelResult(status=") + to_string(r.status) + ", iterations=" +
                    std::to_string(r.iterations) + ", cost=" + std::to_string(r.cost) + ")";
           });
  // A back-end kept between solves (as in the cascade), for benchmarks that time it on
  // recorded problems: the solve is timed in C++, without the Python call.
  struct QpSolver {
    std::unique_ptr<QpBackend> backend;
    int n, n_eq, n_in;
    double solve_us = 0.0;
  };
  nb::class_<QpSolver>(m, "QpSolver")
      .def("__init__",
           [](QpSolver* self, const std::string& backend, int n, int n_eq, int n_in, const QpSettings& settings) {
             if (n <= 0 || n_eq < 0 || n_in < 0) {
               throw DimensionError("QpSolver: n must be > 0 and n_eq, n_in >= 0, got n=" + std::to_string(n) +
                                    ", n_eq=" + std::to_string(n_eq) + ", n_in=" + std::to_string(n_in));
             }
             new (self) QpSolver{make_qp_backend(backend, n, n_eq, n_in, settings), n, n_eq, n_in};
           },
           "backend"_a, "n"_a, "n_eq"_a, "n_in"_a, "settings"_a = QpSettings())
      .def("solve",
           [](QpSolver& s, const QpProblem& p) {
             if (p.n() != s.n || p.n_eq() != s.n_eq || p.n_in() != s.n_in) {
               throw DimensionError("QpSolver.solve: the solver is for n=" + std::to_string(s.n) + ", n_eq=" +
                                    std::to_string(s.n_eq) + ", n_in=" + std::to_string(s.n_in) + ", got " +
                                    "n=" + std::to_string(p.n()) + ", n_eq=" + std::to_string(p.n_eq()) +
                                    ", n_in=" + std::to_string(p.n_in()));
             }
             Vector x = Vector::Zero(s.n);
             const auto t0 = Clock::now();
             const QpStatus status = s.backend->solve(p, x);
             s.solve_us = us_since(t0);
             return std::make_pair(status, x);
           },
           "problem"_a, "Solves a problem of this solver's size; returns (status, x).")
      .def_prop_ro("solve_us", [](const QpSolver& s) { return s.solve_us; }, "the last solve's time [us], in C++")
      .def_prop_ro("iterations", [](const QpSolver& s) { return s.backend->iterations(); })
      .def_prop_ro("backend", [](const QpSolver& s) { return std::string(s.backend->name()); });
  m.def("available_qp_backends", &available_qp_backends);
  m.def(
      "solve_qp",
      [](const RowMatrix& H, const Vector& g, const RowMatrix& A, const Vector& b, const RowMatrix& C,
         const Vector& l, const Vector& u, const Vector& lb, const Vector& ub,
         const std::string& backend, const QpSettings& settings) {
        const int n = static_cast<int>(g.size());
        if (H.rows() != n || H.cols() != n || A.cols() != n || C.cols() != n || b.size() != A.rows() ||
            l.size() != C.rows() || u.size() != C.rows() || lb.size() != n || ub.size() != n) {
          throw DimensionError("solve_qp: H must be n x n, A m_eq x n, C m_in x n, with matching "
                               "b, l, u and bounds of size n = " + std::to_string(n));
        }
        QpProblem p(n, static_cast<int>(A.rows()), static_cast<int>(C.rows()));
        p.H = H; p.g = g; p.A = A; p.b = b; p.C = C; p.l = l; p.u = u; p.lb = lb; p.ub = ub;
        auto solver = make_qp_backend(backend, p.n(), p.n_eq(), p.n_in(), settings);
        Vector x = Vector::Zero(n);
        const QpStatus status = solver->solve(p, x);
        return std::make_pair(status, x);
      },
      "H"_a, "g"_a, "A"_a, "b"_a, "C"_a, "l"_a, "u"_a, "lb"_a, "ub"_a, "backend"_a = "activeset",
      "settings"_a = QpSettings(),
      "Solves one QP with a back-end: min 1/2 x'Hx + g'x s.t. Ax = b, l <= Cx <= u, lb <= x <= ub. "
      "A bound of magnitude NO_BOUND or more (or infinite) is no bound.");
}

}  // namespace legato::py
