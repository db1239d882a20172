// The back-end registry.
#include "legato/qp/backend.hpp"

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

std::unique_ptr<QpBackend> make_active_set_backend(int n, int n_eq, int n_in, const QpSettings& s);
std::unique_ptr<QpBackend> make_proxqp_backend(int n, int n_eq, int n_in, const QpSettings& s);
#ifdef LEGATO_WITH_QPOASES
std::unique_ptr<QpBackend> make_qpoases_backend(int n, int n_eq, int n_in, const QpSettings& s);
#endif

std::vector<std::string> available_qp_backends() {
#ifdef LEGATO_WITH_QPOASES
  return {"activeset", "proxqp", "qpoases"};
#else
  return {"activeset", "proxqp"};
#endif
}

std::unique_ptr<QpBackend> make_qp_backend(const std::string& name, int n, int n_eq, int n_in,
                                           const QpSettings& settings) {
  if (name == "activeset") return make_active_set_backend(n, n_eq, n_in, settings);
  if (name == "proxqp") return make_proxqp_backend(n, n_eq, n_in, settings);
#ifdef LEGATO_WITH_QPOASES
  if (name == "qpoases") return make_qpoases_backend(n, n_eq, n_in, settings);
#endif
  throw InvalidParameterError("unknown QP back-end '" + name + "'; this build has: " +
                              detail::join_names(available_qp_backends()));
}

}  // namespace legato
