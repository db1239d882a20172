// The floating-base model of a quadruped, evaluated from what a real robot measures.
//
// Conventions (Sec. 2.1 and 2.4.1 of Raiola et al. 2020):
// - The world frame W has its origin at the base and its axes aligned with gravity and the IMU's
//   yaw; the base position and linear velocity are taken as zero. Only the IMU orientation
//   quaternion and gyro, the joint positions and the joint velocities enter.
// - Generalized velocity v = [v_base_local (3), omega_base_local (3), dq_joints (n)], as
//   Pinocchio's free flyer: the gyro gives omega_base_local directly.
// - Foot quantities are LOCAL_WORLD_ALIGNED (origin at the foot, axes of W), position part only.
//
// The model is fixed after construction; update() writes into buffers sized then and allocates
// nothing (crocoddyl's model/data split, with the data kept inside).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "legato/core/types.hpp"

namespace legato {

class RobotModel {
 public:
  static constexpr double kMaxJointSpeed = 1000.0;   ///< [rad/s], beyond any encoder's reading
  static constexpr double kMaxAngularSpeed = 100.0;  ///< [rad/s], beyond any IMU's range
  /// Builds the model from a URDF file with a free-flyer root joint.
  /// @param foot_frames names of the foot frames (point contacts), in the order Legato uses.
  static std::shared_ptr<RobotModel> from_urdf_file(const std::string& urdf_path,
                                                    const std::vector<std::string>& foot_frames);
  /// Same, from the URDF's XML text.
  static std::shared_ptr<RobotModel> from_urdf_string(const std::string& urdf_xml,
                                                      const std::vector<std::string>& foot_frames);

  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  // ---- sizes and names (fixed) ----
  int nq() const;      ///< 7 + n
  int nv() const;      ///< 6 + n
  int n_joints() const;  ///< n, actuated joints
  int n_feet() const;
  const std::vector<std::string>& joint_names() const;  ///< actuated joints, model order
  const std::vector<std::string>& foot_names() const;
  int joint_index(const std::string& name) const;  ///< index in [0, n); throws UnknownNameError
  int foot_index(const std::string& name) const;   ///< index in [0, n_feet); throws UnknownNameError
  double total_mass() const;  ///< [kg]
  double gravity() const;     ///< magnitude of gravity [m/s^2]
  const Vector& joint_position_lower() const;  ///< [rad] from the URDF
  const Vector& joint_position_upper() const;  ///< [rad]
  const Vector& joint_torque_limit() const;    ///< [N m], the URDF's effort limits
  const Vector& joint_velocity_limit() const;  ///< [rad/s], the URDF's velocity limits

  // ---- configuration (before a controller is built on the model; not per tick) ----
  /// Rotor inertia reflected at each joint [kg m^2] (n values, >= 0), added to M's diagonal
  /// (Pinocchio's armature): URDFs do not carry it, a profile's [simulation] armature does.
  void set_armature(const Eigen::Ref<const Vector>& armature);
  Vector armature() const;  ///< [kg m^2], n (a copy: configuration, not per tick)
  /// Replaces the URDF's effort limits [N m] (n values, > 0): some URDFs carry placeholders.
  void set_joint_torque_limit(const Eigen::Ref<const Vector>& limit);

  // ---- per tick ----
  /// Evaluates every quantity below at the measured state. Checks sizes, finiteness and
  /// plausibility: a joint more than a turn beyond its URDF limits, a joint velocity above
  /// kMaxJointSpeed or an angular velocity above kMaxAngularSpeed raises InvalidParameterError
  /// (no sensor reads those; the locomotion controller screens such readings instead).
  /// @param quat_base_to_world IMU orientation quaternion (x, y, z, w), normalized here
  /// @param omega_base_local gyro, base angular velocity in the base frame [rad/s]
  /// @param q_joints joint positions [rad]; @param v_joints joint velocities [rad/s]
  void update(const Eigen::Ref<const Eigen::Vector4d>& quat_base_to_world,
              const Eigen::Ref<const Eigen::Vector3d>& omega_base_local,
              const Eigen::Ref<const Vector>& q_joints, const Eigen::Ref<const Vector>& v_joints);
  /// Same, trusting its inputs (the caller checked them).
  void update_unchecked(const Eigen::Ref<const Eigen::Vector4d>& quat_base_to_world,
                        const Eigen::Ref<const Eigen::Vector3d>& omega_base_local,
                        const Eigen::Ref<const Vector>& q_joints,
                        const Eigen::Ref<const Vector>& v_joints);
  bool updated() const { return updated_; }

  const Vector& q() const { return q_; }  ///< [0,0,0, quat xyzw, q_joints]
  const Vector& v() const { return v_; }  ///< [0,0,0, omega_local, v_joints]
  const Matrix& mass_matrix() const { return M_; }         ///< M (nv x nv), symmetric
  const Vector& nonlinear_effects() const { return h_; }   ///< h = C v + g (nv)
  const Eigen::Matrix3d& rotation_base_to_world() const { return R_wb_; }
  const Eigen::Matrix3d& rotation_horizontal_to_world() const { return R_wh_; }  ///< yaw only
  double base_yaw() const { return yaw_; }  ///< [rad]
  Eigen::Vector3d base_angular_velocity_world() const { return R_wb_ * omega_local_; }
  /// Foot position in W (origin at the base) [m].
  Eigen::Ref<const Eigen::Vector3d> foot_position_world(int foot) const {
    return foot_pos_world_.col(foot);
  }
  Eigen::Vector3d foot_position_base(int foot) const {
    return R_wb_.transpose() * foot_pos_world_.col(foot);
  }
  Eigen::Vector3d foot_position_horizontal(int foot) const {
    return R_wh_.transpose() * foot_pos_world_.col(foot);
  }
  /// Foot linear Jacobian, LOCAL_WORLD_ALIGNED (3 x nv).
  Eigen::Ref<const Matrix> foot_jacobian(int foot) const {
    return foot_jac_.middleRows(3 * foot, 3);
  }
  const Matrix& feet_jacobian() const { return foot_jac_; }  ///< stacked, 3 n_feet x nv
  /// J̇ v of the foot: its linear (classical) acceleration in W when the accelerations are zero.
  Eigen::Ref<const Eigen::Vector3d> foot_drift(int foot) const { return foot_drift_.col(foot); }
  /// Jacobian of the base angular velocity in W (3 x nv): omega_world = J v.
  const Matrix& base_orientation_jacobian() const { return base_rot_jac_; }
  /// J̇ v of the base orientation task (zero for a free flyer, kept for generality).
  const Eigen::Vector3d& base_orientation_drift() const { return base_rot_drift_; }
  /// Foot velocities in W [m/s] (from the joint velocities and the gyro; base linear velocity 0).
  Eigen::Vector3d foot_velocity_world(int foot) const {
    return foot_jac_.middleRows(3 * foot, 3) * v_;
  }

  /// The actuated joints that move foot `foot` (indices in [0, n), root to tip).
  const std::vector<int>& leg_joints(int foot) const;
  /// The foot's Jacobian restricted to its own leg's joints, at the measured state (3 x 3, W):
  /// the columns 6 + leg_joints(foot) of foot_jacobian(foot). For three-joint legs.
  Eigen::Matrix3d leg_jacobian(int foot) const;
  /// The leg's own block of the mass matrix (its joints' rows and columns of M), 3 x 3.
  Eigen::Matrix3d leg_mass_matrix(int foot) const;
  /// A joint vector (n, the model's joint order) from one (hip, thigh, knee) triple per foot, in
  /// the feet's order: the one place a per-leg table meets the URDF's joint order (which differs
  /// from the feet's, e.g. Pinocchio orders HyQ's legs LF, LH, RF, RH). Throws DimensionError
  /// unless there is one triple per foot and every leg has three joints.
  Vector legs_to_joints(const std::vector<Eigen::Vector3d>& per_leg) const;
  /// Position of the leg's first joint (the hip) in the base frame [m], at any posture.
  Eigen::Vector3d hip_position_base(int foot) const;
  /// Kinematics at a joint configuration other than the measured one (the walking pattern
  /// generator's integrated references, Sec. 3.4): every foot's position in the base frame and
  /// its Jacobian with respect to its own leg's joints (3 x leg size, stacked per foot as a
  /// 3 n_feet x max leg size matrix). Uses a second Pinocchio data; allocation-free.
  void reference_kinematics(const Eigen::Ref<const Vector>& q_joints, Eigen::Ref<Matrix3X> feet_base,
                            Eigen::Ref<Matrix> leg_jacobians) const;

  /// Centre of mass in the base frame [m] at joint positions q_joints (uses the second data).
  Eigen::Vector3d com_base(const Eigen::Ref<const Vector>& q_joints) const;

  /// Inverse dynamics with contact forces: tau = M a + h - Jc^T F, all nv rows.
  void inverse_dynamics(const Eigen::Ref<const Vector>& a, const Eigen::Ref<const Vector>& forces,
                        Eigen::Ref<Vector> tau) const;

 public:
  struct Impl;  ///< Pinocchio's model and data, opaque here

 private:
  explicit RobotModel(std::unique_ptr<Impl> impl);
  void allocate();

  std::unique_ptr<Impl> impl_;
  bool updated_ = false;
  Vector q_, v_, h_;
  Matrix M_, foot_jac_, base_rot_jac_;
  Matrix3X foot_pos_world_, foot_drift_;
  Eigen::Vector3d omega_local_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_rot_drift_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_wb_ = Eigen::Matrix3d::Identity(), R_wh_ = Eigen::Matrix3d::Identity();
  double yaw_ = 0.0;
};

}  // namespace legato
