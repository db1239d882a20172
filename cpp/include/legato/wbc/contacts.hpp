// Which feet are in stance and the parameters of each contact: friction, terrain normal and
// force bounds (Eq. 10, 11, Table 2; Sec. 4.2). Shared by the contact tasks and the constraints.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace legato {

struct ContactParameters {
  static constexpr double kDefaultFriction = 0.8;
  double friction = kDefaultFriction;  ///< friction coefficient mu [-], > 0
  /// [rad] the cone's half-angle atan(mu) is narrowed by this, for a normal known less well
  /// (the controller's friction margin, LocomotionParameters.friction_margin_gain); in [0, atan(mu)).
  double friction_margin = 0.0;
  /// Derived, kept by ContactSet's setters (computed once per change, not per use):
  double cone_half_angle = std::atan(kDefaultFriction);  ///< atan(friction) [rad]
  double effective_friction = kDefaultFriction;  ///< what the cone (Eq. 10) uses: tan(atan(mu) - friction_margin)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< terrain normal in W, unit
  Eigen::Vector3d force_min = Eigen::Vector3d(-1000.0, -1000.0, 20.0);  ///< stance bounds [N], W
  Eigen::Vector3d force_max = Eigen::Vector3d(1000.0, 1000.0, 1000.0);   ///< stance bounds [N], W
};

class ContactSet {
 public:
  explicit ContactSet(int n_feet);

  int size() const { return static_cast<int>(params_.size()); }

  /// A swing foot keeps its rows in the QP with force bounds of zero (Sec. 4.2).
  void set_stance(int foot, bool in_stance);
  bool in_stance(int foot) const { return stance_[foot]; }
  int n_stance() const;

  void set_friction(int foot, double mu);          ///< throws InvalidParameterError if mu <= 0
  /// The cone narrowed by `angle` [rad] (ContactParameters::friction_margin); throws
  /// InvalidParameterError unless 0 <= angle < atan(mu).
  void set_friction_margin(int foot, double angle);
  void set_normal(int foot, const Eigen::Vector3d& normal_world);  ///< normalized; non-zero
  void set_force_bounds(int foot, const Eigen::Vector3d& force_min, const Eigen::Vector3d& force_max);
  /// Time-varying upper bound on the normal force for smooth loading and unloading [N]
  /// (Focchi et al. 2017): the stance bounds are scaled so that fz <= value; the lower normal
  /// bound drops to min(force_min.z, value). Infinity restores the stance bounds.
  void set_normal_force_limit(int foot, double value);
  double normal_force_limit(int foot) const { return limit_[foot]; }

  const ContactParameters& parameters(int foot) const { return params_[foot]; }

  /// Effective box bounds for this tick: stance bounds (with the normal force limit) or zero.
  void effective_bounds(int foot, Eigen::Vector3d& lower, Eigen::Vector3d& upper) const;

 private:
  void check_foot(int foot) const;
  std::vector<ContactParameters> params_;
  std::vector<bool> stance_;
  std::vector<double> limit_;
};

}  // namespace legato
