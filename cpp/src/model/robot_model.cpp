// Pinocchio is included only here, so the rest of the core compiles fast and its headers stay
// free of Pinocchio's.
#include "legato/model/robot_model.hpp"

#include <cmath>
#include <fstream>
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <sstream>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

struct RobotModel::Impl {
  pinocchio::Model model;
  std::unique_ptr<pinocchio::Data> data;
  std::unique_ptr<pinocchio::Data> ref_data;  // for reference_kinematics
  Vector ref_q;
  std::vector<std::vector<int>> leg_joints;
  std::vector<Eigen::Vector3d> hips;
  std::vector<pinocchio::FrameIndex> foot_frame_ids;
  std::vector<std::vector<int>> foot_columns;  // per foot: the velocity indices its chain moves (base included)
  std::vector<std::string> joint_names;
  std::vector<std::string> foot_names;
  Vector lower, upper, effort, velocity;
  Vector a_zero;
  double mass = 0.0;
};


RobotModel::RobotModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) { allocate(); }
RobotModel::~RobotModel() = default;

// Column c of Pinocchio's data.J is the spatial motion, in W at W's origin, of a unit velocity c;
// at the point p that is the linear velocity v_O + w x p (a LOCAL_WORLD_ALIGNED Jacobian's column).
static Eigen::Vector3d linear_column_at(const pinocchio::Data& data, int c, const Eigen::Vector3d& p) {
  const auto Jc = data.J.col(c);
  return Jc.head<3>() + Jc.tail<3>().cross(p);
}

static void build_checks(const pinocchio::Model& model, const std::vector<std::string>& feet,
                         RobotModel::Impl& impl) {
  if (model.njoints < 2 || model.joints[1].shortname() != "JointModelFreeFlyer") {
    throw ModelError("the model must have a free-flyer root joint");
  }
  if (model.nq != model.nv + 1) {
    throw ModelError("every actuated joint must have one degree of freedom (revolute or "
                     "prismatic); this URDF has nq = " + std::to_string(model.nq) +
                     " and nv = " + std::to_string(model.nv) +
                     " (continuous or multi-DoF joints are not supported)");
  }
  if (feet.empty()) throw ModelError("at least one foot frame is needed, got none");
  for (const auto& name : feet) {
    if (!model.existFrame(name)) {
      std::vector<std::string> frames;
      for (const auto& f : model.frames) {
        if (f.type == pinocchio::BODY || f.type == pinocchio::FIXED_JOINT) frames.push_back(f.name);
      }
      throw UnknownNameError("foot frame '" + name + "' is not in the model; frames are: " +
                             detail::join_names(frames));
    }
    const auto fid = model.getFrameId(name);
    for (const auto other : impl.foot_frame_ids) {
      if (other == fid) throw ModelError("foot frame '" + name + "' is given twice; each foot needs its own frame");
    }
    // A foot is the end of its chain: a frame that another frame hangs from (a link such as a
    // calf, with the foot beyond it) is not one.
    for (pinocchio::FrameIndex k = 0; k < model.frames.size(); ++k) {
      if (k != fid && model.frames[k].parentFrame == fid) {
        throw ModelError("frame '" + name + "' is not a foot: frame '" + model.frames[k].name +
                         "' hangs from it (a foot is the last frame of its leg)");
      }
    }
    impl.foot_frame_ids.push_back(fid);
    std::vector<int> leg, columns;
    for (const auto j : model.supports[model.frames[fid].parentJoint]) {
      if (j >= 2) leg.push_back(model.joints[j].idx_v() - 6);
      if (j >= 1) {
        for (int k = 0; k < model.joints[j].nv(); ++k) columns.push_back(model.joints[j].idx_v() + k);
      }
    }
    impl.leg_joints.push_back(leg);
    impl.foot_columns.push_back(columns);
  }
  for (pinocchio::JointIndex j = 2; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j) {
    impl.joint_names.push_back(model.names[j]);
  }
  impl.foot_names = feet;
  const int n = model.nv - 6;
  impl.lower = model.lowerPositionLimit.tail(n);
  impl.upper = model.upperPositionLimit.tail(n);
  impl.effort = model.effortLimit.tail(n);
  impl.velocity = model.velocityLimit.tail(n);
  impl.a_zero = Vector::Zero(model.nv);
  double mass = 0.0;
  for (const auto& inertia : model.inertias) mass += inertia.mass();
  impl.mass = mass;
}

std::shared_ptr<RobotModel> RobotModel::from_urdf_string(const std::string& urdf_xml,
                                                         const std::vector<std::string>& feet) {
  auto impl = std::make_unique<Impl>();
  try {
    pinocchio::urdf::buildModelFromXML(urdf_xml, pinocchio::JointModelFreeFlyer(), impl->model);
  } catch (const std::exception& e) {
    throw ModelError(std::string("cannot build a model from the URDF: ") + e.what());
  }
  build_checks(impl->model, feet, *impl);
  impl->data = std::make_unique<pinocchio::Data>(impl->model);
  impl->ref_data = std::make_unique<pinocchio::Data>(impl->model);
  impl->ref_q = pinocchio::neutral(impl->model);
  pinocchio::forwardKinematics(impl->model, *impl->ref_data, impl->ref_q);
  for (size_t i = 0; i < impl->leg_joints.size(); ++i) {
    const auto& leg = impl->leg_joints[i];
    Eigen::Vector3d hip = Eigen::Vector3d::Zero();
    if (!leg.empty()) {
      // The joint whose velocity index is 6 + leg[0].
      for (pinocchio::JointIndex j = 2; j < static_cast<pinocchio::JointIndex>(impl->model.njoints); ++j) {
        if (impl->model.joints[j].idx_v() - 6 == leg[0]) hip = impl->ref_data->oMi[j].translation();
      }
    }
    impl->hips.push_back(hip);
  }
  return std::shared_ptr<RobotModel>(new RobotModel(std::move(impl)));
}

std::shared_ptr<RobotModel> RobotModel::from_urdf_file(const std::string& urdf_path,
                                                       const std::vector<std::string>& feet) {
  std::ifstream file(urdf_path);
  if (!file) throw ModelError("cannot read the URDF file '" + urdf_path + "'");
  std::stringstream text;
  text << file.rdbuf();
  return from_urdf_string(text.str(), feet);
}

void RobotModel::allocate() {
  const int nv = impl_->model.nv;
  const int nf = n_feet();
  q_ = pinocchio::neutral(impl_->model);
  v_ = Vector::Zero(nv);
  h_ = Vector::Zero(nv);
  M_ = Matrix::Zero(nv, nv);
  foot_jac_ = Matrix::Zero(3 * nf, nv);
  base_rot_jac_ = Matrix::Zero(3, nv);
  foot_pos_world_ = Matrix3X::Zero(3, nf);
  foot_drift_ = Matrix3X::Zero(3, nf);
}

int RobotModel::nq() const { return impl_->model.nq; }
int RobotModel::nv() const { return impl_->model.nv; }
int RobotModel::n_joints() const { return impl_->model.nv - 6; }
int RobotModel::n_feet() const { return static_cast<int>(impl_->foot_frame_ids.size()); }
const std::vector<std::string>& RobotModel::joint_names() const { return impl_->joint_names; }
const std::vector<std::string>& RobotModel::foot_names() const { return impl_->foot_names; }
double RobotModel::total_mass() const { return impl_->mass; }
double RobotModel::gravity() const { return impl_->model.gravity.linear().norm(); }
const Vector& RobotModel::joint_position_lower() const { return impl_->lower; }
const Vector& RobotModel::joint_position_upper() const { return impl_->upper; }
const Vector& RobotModel::joint_torque_limit() const { return impl_->effort; }

void RobotModel::set_armature(const Eigen::Ref<const Vector>& armature) {
  detail::check_vector(armature, n_joints(), "RobotModel.armature");
  if ((armature.array() < 0.0).any()) {
    throw InvalidParameterError("RobotModel.armature must be >= 0 [kg m^2], got a negative entry");
  }
  impl_->model.armature.tail(n_joints()) = armature;
  updated_ = false;  // M changes: the next update() recomputes it
}

Vector RobotModel::armature() const { return impl_->model.armature.tail(n_joints()); }

void RobotModel::set_joint_torque_limit(const Eigen::Ref<const Vector>& limit) {
  detail::check_vector(limit, n_joints(), "RobotModel.joint_torque_limit");
  if (!(limit.array() > 0.0).all()) {
    throw InvalidParameterError("RobotModel.joint_torque_limit must be > 0 [N m] for every joint");
  }
  impl_->effort = limit;
}
const Vector& RobotModel::joint_velocity_limit() const { return impl_->velocity; }

int RobotModel::joint_index(const std::string& name) const {
  const auto& names = impl_->joint_names;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  throw UnknownNameError("unknown joint '" + name + "'; joints are: " + detail::join_names(names));
}

int RobotModel::foot_index(const std::string& name) const {
  const auto& names = impl_->foot_names;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  throw UnknownNameError("unknown foot '" + name + "'; feet are: " + detail::join_names(names));
}

void RobotModel::update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                        const Eigen::Ref<const Eigen::Vector3d>& omega,
                        const Eigen::Ref<const Vector>& q_joints,
                        const Eigen::Ref<const Vector>& v_joints) {
  detail::check_finite(quat, "quat_base_to_world");
  const double norm = quat.norm();
  if (!(norm > 1e-6)) {
    throw InvalidParameterError("quat_base_to_world must be a non-zero quaternion (x, y, z, w), got norm " +
                                std::to_string(norm));
  }
  detail::check_finite(omega, "omega_base_local");
  detail::check_vector(q_joints, n_joints(), "q_joints");
  detail::check_vector(v_joints, n_joints(), "v_joints");
  if (omega.norm() > kMaxAngularSpeed) {
    throw InvalidParameterError("omega_base_local must be below " + std::to_string(kMaxAngularSpeed) +
                                " rad/s (no IMU reads more), got " + std::to_string(omega.norm()));
  }
  for (int j = 0; j < n_joints(); ++j) {
    constexpr double turn = 2.0 * 3.14159265358979323846;
    if (q_joints(j) < impl_->lower(j) - turn || q_joints(j) > impl_->upper(j) + turn) {
      throw InvalidParameterError("q_joints[" + std::to_string(j) + "] (" + impl_->joint_names[j] + ") = " +
                                  std::to_string(q_joints(j)) + " rad is more than a turn beyond the URDF's limits [" +
                                  std::to_string(impl_->lower(j)) + ", " + std::to_string(impl_->upper(j)) + "]");
    }
    if (std::abs(v_joints(j)) > kMaxJointSpeed) {
      throw InvalidParameterError("v_joints[" + std::to_string(j) + "] (" + impl_->joint_names[j] + ") = " +
                                  std::to_string(v_joints(j)) + " rad/s is beyond any encoder's reading (" +
                                  std::to_string(kMaxJointSpeed) + " rad/s)");
    }
  }
  update_unchecked(quat, omega, q_joints, v_joints);
}

void RobotModel::update_unchecked(const Eigen::Ref<const Eigen::Vector4d>& quat,
                                  const Eigen::Ref<const Eigen::Vector3d>& omega,
                                  const Eigen::Ref<const Vector>& q_joints,
                                  const Eigen::Ref<const Vector>& v_joints) {
  const auto& model = impl_->model;
  auto& data = *impl_->data;
  const int n = n_joints();
  // Sec. 2.4.1: the base position and linear velocity are zero; only the IMU enters.
  q_.head<3>().setZero();
  q_.segment<4>(3) = quat / quat.norm();
  q_.tail(n) = q_joints;
  v_.head<3>().setZero();
  v_.segment<3>(3) = omega;
  v_.tail(n) = v_joints;
  omega_local_ = omega;

  // Two passes of Pinocchio, no more: the CRBA (world convention) leaves the joint placements
  // data.oMi and the joint Jacobians data.J, and the RNEA of the nonlinear effects leaves the
  // joints' velocities data.v and their accelerations with gravity, data.a_gf (local frames,
  // qdd = 0). The drift terms J̇ v need data.a without gravity: a_i = a_gf,i + iXo g, and g (a
  // pure linear acceleration in W) seen from joint i is (R_i^T g, 0). A separate forward
  // kinematics and computeJointJacobians would repeat both forward passes (2 us of a 5 us update).
  pinocchio::crba(model, data, q_, pinocchio::Convention::WORLD);
  h_ = pinocchio::nonLinearEffects(model, data, q_, v_);
  const Eigen::Vector3d g = model.gravity.linear();
  for (pinocchio::JointIndex j = 1; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j) {
    data.a[j] = data.a_gf[j];
    data.a[j].linear() += data.oMi[j].rotation().transpose() * g;
  }
  R_wb_ = data.oMi[1].rotation();
  yaw_ = std::atan2(R_wb_(1, 0), R_wb_(0, 0));
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  R_wh_ << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;

  // Foot Jacobians (LOCAL_WORLD_ALIGNED, linear part) from the CRBA's data.J. Only the columns of the foot's own chain are written: the others were zeroed at allocation
  // and stay zero (Pinocchio's getFrameJacobian would zero and translate a 6 x nv block per foot).
  for (int i = 0; i < n_feet(); ++i) {
    const auto fid = impl_->foot_frame_ids[i];
    const Eigen::Vector3d p = pinocchio::updateFramePlacement(model, data, fid).translation();
    foot_pos_world_.col(i) = p;
    for (const int c : impl_->foot_columns[i]) foot_jac_.block<3, 1>(3 * i, c) = linear_column_at(data, c, p);
    foot_drift_.col(i) =
        pinocchio::getFrameClassicalAcceleration(model, data, fid, pinocchio::LOCAL_WORLD_ALIGNED)
            .linear();
  }
  // The base's angular velocity in W moves with the free flyer's columns only.
  base_rot_jac_.leftCols<6>() = data.J.block<3, 6>(3, 0);
  base_rot_drift_ = pinocchio::getAcceleration(model, data, 1, pinocchio::LOCAL_WORLD_ALIGNED).angular();

  M_.triangularView<Eigen::Upper>() = data.M.triangularView<Eigen::Upper>();
  M_.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
  updated_ = true;
}

const std::vector<int>& RobotModel::leg_joints(int foot) const {
  if (foot < 0 || foot >= n_feet()) {
    throw UnknownNameError("foot index must be in [0, " + std::to_string(n_feet()) + "), got " +
                           std::to_string(foot));
  }
  return impl_->leg_joints[foot];
}

Eigen::Matrix3d RobotModel::leg_jacobian(int foot) const {
  const auto& leg = impl_->leg_joints[foot];
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k) J.col(k) = foot_jac_.block<3, 1>(3 * foot, 6 + leg[k]);
  return J;
}

Eigen::Matrix3d RobotModel::leg_mass_matrix(int foot) const {
  const auto& leg = impl_->leg_joints[foot];
  Eigen::Matrix3d M;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) M(a, b) = M_(6 + leg[a], 6 + leg[b]);
  }
  return M;
}

Vector RobotModel::legs_to_joints(const std::vector<Eigen::Vector3d>& per_leg) const {
  if (static_cast<int>(per_leg.size()) != n_feet()) {
    throw DimensionError("legs_to_joints needs one (hip, thigh, knee) triple per foot (" +
                         std::to_string(n_feet()) + "), got " + std::to_string(per_leg.size()));
  }
  Vector q = Vector::Zero(n_joints());
  for (int i = 0; i < n_feet(); ++i) {
    const auto& leg = impl_->leg_joints[i];
    if (leg.size() != 3) {
      throw DimensionError("legs_to_joints: foot '" + impl_->foot_names[i] + "' is moved by " +
                           std::to_string(leg.size()) + " joints, not 3");
    }
    for (int k = 0; k < 3; ++k) q(leg[k]) = per_leg[i](k);
  }
  return q;
}

Eigen::Vector3d RobotModel::hip_position_base(int foot) const {
  leg_joints(foot);  // checks the index
  return impl_->hips[foot];
}

void RobotModel::reference_kinematics(const Eigen::Ref<const Vector>& q_joints,
                                      Eigen::Ref<Matrix3X> feet_base,
                                      Eigen::Ref<Matrix> leg_jacobians) const {
  const auto& model = impl_->model;
  auto& data = *impl_->ref_data;
  // Base at the origin with identity orientation: LOCAL_WORLD_ALIGNED is the base frame.
  impl_->ref_q.tail(n_joints()) = q_joints;
  pinocchio::computeJointJacobians(model, data, impl_->ref_q);
  leg_jacobians.setZero();
  for (int i = 0; i < n_feet(); ++i) {
    const auto fid = impl_->foot_frame_ids[i];
    const Eigen::Vector3d p = pinocchio::updateFramePlacement(model, data, fid).translation();
    feet_base.col(i) = p;
    const auto& leg = impl_->leg_joints[i];
    for (size_t k = 0; k < leg.size() && static_cast<Eigen::Index>(k) < leg_jacobians.cols(); ++k) {
      leg_jacobians.block<3, 1>(3 * i, k) = linear_column_at(data, 6 + leg[k], p);
    }
  }
}

Eigen::Vector3d RobotModel::com_base(const Eigen::Ref<const Vector>& q_joints) const {
  detail::check_vector(q_joints, n_joints(), "q_joints");
  impl_->ref_q.tail(n_joints()) = q_joints;
  return pinocchio::centerOfMass(impl_->model, *impl_->ref_data, impl_->ref_q);
}

void RobotModel::inverse_dynamics(const Eigen::Ref<const Vector>& a,
                                  const Eigen::Ref<const Vector>& forces,
                                  Eigen::Ref<Vector> tau) const {
  tau.noalias() = M_ * a;
  tau += h_;
  tau.noalias() -= foot_jac_.transpose() * forces;
}

}  // namespace legato
