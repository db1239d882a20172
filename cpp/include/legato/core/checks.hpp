// Input checks shared by the core's public methods. They allocate only when they throw.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "legato/core/errors.hpp"

namespace legato::detail {

/// "a, b, c": the names an error message lists as the known ones. `name_of(item)` gives each
/// item's name (the identity for a list of strings).
template <typename Range, typename NameOf>
std::string join_names(const Range& items, NameOf name_of) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += ", ";
    out += name_of(item);
  }
  return out;
}
template <typename Range>
std::string join_names(const Range& names) {
  return join_names(names, [](const std::string& s) -> const std::string& { return s; });
}

template <typename Derived>
void check_size(const Eigen::DenseBase<Derived>& v, Eigen::Index expected, const char* what) {
  if (v.size() != expected) {
    throw DimensionError(std::string(what) + " must have " + std::to_string(expected) +
                         " entries, got " + std::to_string(v.size()));
  }
}

template <typename Derived>
void check_shape(const Eigen::DenseBase<Derived>& m, Eigen::Index rows, Eigen::Index cols,
                 const char* what) {
  if (m.rows() != rows || m.cols() != cols) {
    throw DimensionError(std::string(what) + " must be " + std::to_string(rows) + "x" +
                         std::to_string(cols) + ", got " + std::to_string(m.rows()) + "x" +
                         std::to_string(m.cols()));
  }
}

template <typename Derived>
void check_finite(const Eigen::DenseBase<Derived>& v, const char* what) {
  if (!v.derived().allFinite()) {
    Eigen::Index i = 0;
    for (; i < v.size(); ++i) {
      if (!std::isfinite(v.derived().data()[i])) break;
    }
    throw NonFiniteError(std::string(what) + " must be finite, got a NaN or infinite value at index " +
                         std::to_string(i));
  }
}

template <typename Derived>
void check_vector(const Eigen::DenseBase<Derived>& v, Eigen::Index expected, const char* what) {
  check_size(v, expected, what);
  check_finite(v, what);
}

/// Gains: finite and >= 0 (strictly > 0 when `strict`).
template <typename Derived>
void check_gain(const Eigen::DenseBase<Derived>& v, Eigen::Index expected, const char* what,
                bool strict) {
  check_vector(v, expected, what);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double g = v.derived()(i);
    if (strict ? !(g > 0.0) : !(g >= 0.0)) {
      throw InvalidParameterError(std::string(what) + " must be " +
                                  (strict ? "positive" : "non-negative") +
                                  " (a positive definite diagonal gain), got " + std::to_string(g) +
                                  " at index " + std::to_string(i));
    }
  }
}

inline void check_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InvalidParameterError(std::string(what) + " must be a finite value > 0, got " +
                                std::to_string(value));
  }
}

/// A finite value >= 0.
inline void check_non_negative(double value, const char* what, const char* unit = "") {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw InvalidParameterError(std::string(what) + " must be a finite value >= 0" +
                                (*unit ? std::string(" ") + unit : std::string()) + ", got " +
                                std::to_string(value));
  }
}

/// A value in [lo, hi].
inline void check_range(double value, double lo, double hi, const char* what) {
  if (!(value >= lo && value <= hi)) {
    throw InvalidParameterError(std::string(what) + " must be in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(value));
  }
}

/// A value in (0, 1].
inline void check_fraction(double value, const char* what) {
  if (!(value > 0.0 && value <= 1.0)) {
    throw InvalidParameterError(std::string(what) + " must be in (0, 1], got " + std::to_string(value));
  }
}

}  // namespace legato::detail
