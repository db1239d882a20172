// Shared by every binding translation unit: the array casters first (arrays.hpp), then
// nanobind's STL casters and the core. One bind_* function per room of the core.
#pragma once

#include "arrays.hpp"  // must come before any other use of Eigen types in nanobind

#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <sstream>
#include <string>

#include "legato/legato.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace legato::py {

using RefV = Eigen::Ref<const Vector>;
using RefM = Eigen::Ref<const Matrix>;

void bind_model(nb::module_& m);
void bind_qp(nb::module_& m);
void bind_wbc(nb::module_& m);
void bind_gait(nb::module_& m);
void bind_controller(nb::module_& m);
void bind_sim_loop(nb::module_& m);

/// "[0.1, -0.2, 0.3]" for a __repr__.
template <typename Derived>
std::string format_vector(const Eigen::DenseBase<Derived>& v) {
  std::ostringstream os;
  os << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v.derived()(i);
  os << "]";
  return os.str();
}

}  // namespace legato::py
