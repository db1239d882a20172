// Legato's typed errors. Every error the core raises derives from legato::Error; the Python
// bindings map each class to an exception of the same name under legato.LegatoError.
#pragma once

#include <stdexcept>
#include <string>

namespace legato {

/// Root of every error Legato raises.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An array has the wrong size ("q_joints must have 12 entries, got 11").
class DimensionError : public Error {
 public:
  using Error::Error;
};

/// An input holds NaN or an infinite value.
class NonFiniteError : public Error {
 public:
  using Error::Error;
};

/// A parameter is out of its domain: gains not positive definite, friction <= 0, bounds crossed.
class InvalidParameterError : public Error {
 public:
  using Error::Error;
};

/// A frame, joint, foot or task name that the model or the stack does not know.
class UnknownNameError : public Error {
 public:
  using Error::Error;
};

/// The URDF cannot be read or does not describe a robot Legato can control.
class ModelError : public Error {
 public:
  using Error::Error;
};

/// A stack that cannot be built (no level, a task of another robot, an empty level).
class StackError : public Error {
 public:
  using Error::Error;
};

/// A request that the controller's state does not allow (leaving a safe mode while the robot is
/// neither upright nor lying still).
class StateError : public Error {
 public:
  using Error::Error;
};

}  // namespace legato
