// Array arguments of the Python API: NumPy arrays pass as nanobind passes them (float64 and
// contiguous: no copy), and anything else that numpy.asarray turns into float64 numbers (lists,
// tuples, nested lists, other dtypes) is converted on nanobind's second, converting pass. A
// shape that does not fit raises legato.DimensionError ("expected an array of 3 numbers, got
// shape (2,)") instead of nanobind's "incompatible function arguments" listing.
//
// These are full specializations of nanobind's type_caster for the Eigen types Legato's API
// takes; every binding translation unit includes this header first (bindings/common.hpp), so
// that all of them see the same casters.
#pragma once

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>

#include <string>

#include "legato/core/errors.hpp"
#include "legato/core/types.hpp"

NAMESPACE_BEGIN(NB_NAMESPACE)
NAMESPACE_BEGIN(detail)

/// numpy.asarray(src, dtype=float64), or an invalid object with `error` set.
inline object legato_as_float_array(handle src, std::string& error) noexcept {
  try {
    object np = module_::import_("numpy");
    return np.attr("asarray")(src, arg("dtype") = np.attr("float64"));
  } catch (python_error& e) {
    e.restore();
    PyErr_Clear();
  } catch (...) {
  }
  error = std::string("expected an array of numbers, got ") + Py_TYPE(src.ptr())->tp_name;
  return object();
}

inline std::string legato_shape_of(handle array) {
  PyErr_Clear();
  std::string out = "?";
  PyObject* shape = PyObject_GetAttrString(array.ptr(), "shape");
  PyObject* text = shape ? PyObject_Str(shape) : nullptr;
  if (text) {
    if (const char* c = PyUnicode_AsUTF8(text)) out = c;
  }
  Py_XDECREF(text);
  Py_XDECREF(shape);
  PyErr_Clear();
  return out;
}

/// The expected shape in words: "3 numbers", "any number of numbers", "a 2-D array".
template <typename T>
std::string legato_expected() {
  if constexpr (T::IsVectorAtCompileTime) {
    if constexpr (T::SizeAtCompileTime != Eigen::Dynamic) {
      return "an array of " + std::to_string(T::SizeAtCompileTime) + " numbers";
    } else {
      return "a 1-D array of numbers";
    }
  } else {
    return "a 2-D array of numbers";
  }
}

/// The lenient caster of T (a plain Eigen type, or a const Eigen::Ref to one, Plain). A float64
/// array of the right layout maps without a copy (the stock caster of Eigen::Map<const Plain>);
/// other dtypes and strides go through the stock caster of a dynamic-stride Ref; anything else
/// through numpy.asarray first.
template <typename T, typename Plain>
struct legato_array_caster {
  using Map = Eigen::Map<const Plain>;
  using DRef = Eigen::Ref<const Plain, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;
  using MapCaster = make_caster<Map>;
  using DRefCaster = make_caster<DRef>;
  // Stubs: any array-like in, NumPy arrays out.
  static constexpr auto Name = const_name('@') + const_name("numpy.typing.ArrayLike") + const_name('@') +
                               MapCaster::Name + const_name('@');
  template <typename T_> using Cast = T;
  template <typename T_> static constexpr bool can_cast() { return true; }

  MapCaster direct;
  DRefCaster converting;
  bool is_direct = false;
  object converted;   // keeps the numpy.asarray result alive for the call
  std::string error;  // set in the converting pass: raised when the argument is used

  bool from_python(handle src, uint32_t flags, cleanup_list* cleanup) noexcept {
    if (direct.from_python(src, flags, cleanup)) {
      is_direct = true;
      return true;
    }
    if (!(flags & (uint8_t) cast_flags::convert)) return false;
    if (converting.from_python(src, flags, cleanup)) return true;
    PyErr_Clear();  // a failed import may leave an error set, which the next call would raise
    converted = legato_as_float_array(src, error);
    if (!converted.is_valid()) return true;
    if (converting.from_python(converted, flags, cleanup)) return true;
    PyErr_Clear();
    error = "expected " + legato_expected<Plain>() + ", got shape " + legato_shape_of(converted);
    return true;
  }

  operator T() {
    if (!error.empty()) throw legato::DimensionError(error);
    if (is_direct) return T(direct.operator Map());
    return T(converting.operator DRef());
  }

  template <typename M>
  static M make_map(double* data, const Plain& v) {
    if constexpr (Plain::IsVectorAtCompileTime) {
      return M(data, v.size());
    } else {
      return M(data, v.rows(), v.cols());
    }
  }

  template <typename T2>
  static handle from_cpp(T2&& v, rv_policy policy, cleanup_list* cleanup) noexcept {
    policy = infer_policy<T2>(policy);  // a temporary is never a view
    using V = std::remove_cv_t<std::remove_reference_t<T2>>;
    if constexpr (std::is_pointer_v<V>) {
      if (!v) return none().release();
      return from_cpp(*v, policy, cleanup);
    } else if constexpr (!std::is_same_v<V, Plain>) {
      const Plain copy(v);  // a Ref or an expression: sent as a copy
      return from_cpp(copy, rv_policy::copy, cleanup);
    } else {
      // A view (reference policies) is read-only; anything else is a writable copy, as
      // nanobind's own caster sends it.
      const bool view = policy == rv_policy::reference || policy == rv_policy::reference_internal;
      double* data = const_cast<double*>(v.data());  // only read: a copy, or a read-only view
      if (view) return MapCaster::from_cpp(make_map<Map>(data, v), policy, cleanup);
      using MutableMap = Eigen::Map<Plain>;
      return make_caster<MutableMap>::from_cpp(make_map<MutableMap>(data, v), rv_policy::copy, cleanup);
    }
  }
};

#define LEGATO_LENIENT_PLAIN(T) \
  template <>                   \
  struct type_caster<T> : legato_array_caster<T, T> {};
#define LEGATO_LENIENT_REF(T)                   \
  template <>                                   \
  struct type_caster<Eigen::Ref<const T>> : legato_array_caster<Eigen::Ref<const T>, T> {};

LEGATO_LENIENT_PLAIN(Eigen::Vector2d)
LEGATO_LENIENT_PLAIN(Eigen::Vector3d)
LEGATO_LENIENT_PLAIN(Eigen::Vector4d)
LEGATO_LENIENT_PLAIN(Eigen::VectorXd)
LEGATO_LENIENT_PLAIN(legato::RowMatrix)
LEGATO_LENIENT_REF(Eigen::VectorXd)
LEGATO_LENIENT_REF(Eigen::MatrixXd)
LEGATO_LENIENT_REF(Eigen::Vector3d)
LEGATO_LENIENT_REF(Eigen::Vector4d)

#undef LEGATO_LENIENT_PLAIN
#undef LEGATO_LENIENT_REF

NAMESPACE_END(detail)
NAMESPACE_END(NB_NAMESPACE)
