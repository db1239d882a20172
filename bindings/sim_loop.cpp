// The closed loop in C++: MuJoCo (its C API, from the `mujoco` wheel) and a LocomotionController
// stepped together tick after tick, with the sensors, their noise, the actuation delay and the
// run log's rows written into preallocated arrays, as legato.sim.runner's Python loop does (the
// reference: the same seed gives the same log, bit for bit, which the tests check).
//
// Built when CMake finds MuJoCo's headers (the wheel's include/); no link to libmujoco: its
// functions are looked up at run time in the library the `mujoco` module has loaded, whose
// version must equal the headers'. Events (stand-up, commands, pushes) stay in Python, between
// the segments of ticks this loop runs.
#include "common.hpp"

#ifdef LEGATO_WITH_MUJOCO_LOOP
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#endif

namespace legato::py {

#ifdef LEGATO_WITH_MUJOCO_LOOP
namespace {

using Array2 = nb::ndarray<double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
using Array1 = nb::ndarray<double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using IArray = nb::ndarray<const int64_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

std::vector<int> to_ints(const IArray& a) {
  std::vector<int> v(a.shape(0));
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<int>(a(i));
  return v;
}

class SimLoop {
 public:
  SimLoop(uintptr_t model, uintptr_t data, const std::string& libmujoco, LocomotionController& ctrl,
          nb::dict layout)
      : m_(reinterpret_cast<const mjModel*>(model)), d_(reinterpret_cast<mjData*>(data)), ctrl_(ctrl) {
    void* lib = dlopen(libmujoco.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (lib == nullptr) lib = dlopen(libmujoco.c_str(), RTLD_NOW);
    if (lib == nullptr) throw InvalidParameterError("cannot open MuJoCo's library " + libmujoco);
    step_ = reinterpret_cast<void (*)(const mjModel*, mjData*)>(dlsym(lib, "mj_step"));
    auto version = reinterpret_cast<int (*)()>(dlsym(lib, "mj_version"));
    if (step_ == nullptr || version == nullptr) throw InvalidParameterError(libmujoco + " has no mj_step");
    if (version() != mjVERSION_HEADER) {
      throw InvalidParameterError("MuJoCo " + std::to_string(version()) + " is loaded, Legato was built with " +
                                  std::to_string(mjVERSION_HEADER) + "'s headers");
    }
    auto ints = [&](const char* k) { return to_ints(nb::cast<IArray>(layout[k])); };
    quat_ = ints("quat"), gyro_ = ints("gyro"), q_ = ints("q"), dq_ = ints("dq"), tau_ = ints("tau");
    accel_ = ints("accel");
    contact_adr_ = ints("contact_adr"), qpos_order_ = ints("qpos_order"), qvel_order_ = ints("qvel_order");
    foot_sites_ = ints("foot_sites"), non_foot_ = ints("non_foot_geoms"), root_ = ints("root_geoms");
    foot_zone_ = nb::cast<double>(layout["foot_zone"]);
    n_ = static_cast<int>(q_.size());
    if (n_ != ctrl_.model().n_joints()) throw DimensionError("SimLoop: the layout's joints differ from the controller's");
    if (m_->nu != n_) throw DimensionError("SimLoop: the model has " + std::to_string(m_->nu) + " actuators");
    quat_in_.setZero();
    gyro_in_.setZero();
    accel_in_.setZero();
    qv_.setZero(n_);
    dqv_.setZero(n_);
    tauv_.setZero(n_);
  }

  // Ticks [k0, k1): read the sensors, add the noise (pre-drawn standard normals, one row per
  // tick, in Sensors.read's order; the accelerometer's, bias included, in accel_noise, one row
  // per tick or none), run the controller, apply its torques through the delay ring, log, step.
  // Returns the tick after the last run (k1, or the tick MuJoCo reset the state + 1).
  std::pair<int, int> run(int k0, int k1, nb::dict logs, Array2 noise, Array1 noise_std, Array1 gyro_bias,
                          Array2 accel_noise, Array2 ring, int ring_index, bool log) {
    const double dt = m_->opt.timestep;
    double* c_log = nullptr;
    double *in_log = nullptr, *qpos_log = nullptr, *qvel_log = nullptr, *feet_log = nullptr, *grf_log = nullptr;
    size_t c_cols = 0, in_cols = 0;
    if (log) {
      auto c = nb::cast<Array2>(logs["controller"]);
      c_log = c.data(), c_cols = c.shape(1);
      auto in = nb::cast<Array2>(logs["inputs"]);
      in_log = in.data(), in_cols = in.shape(1);
      qpos_log = nb::cast<Array2>(logs["qpos"]).data();
      qvel_log = nb::cast<Array2>(logs["qvel"]).data();
      feet_log = nb::cast<Array2>(logs["feet"]).data();
      grf_log = nb::cast<Array2>(logs["contact_forces"]).data();
    }
    double* times = nb::cast<Array1>(logs["ctrl_times"]).data();
    double* contacts = nb::cast<Array2>(logs["contacts"]).data();
    const int total_col = nb::cast<int>(logs["total_col"]);
    const double s_or = noise_std(0), s_gy = noise_std(1), s_q = noise_std(2), s_dq = noise_std(3), s_tau = noise_std(4);
    const bool noisy = noise.shape(0) > 0;
    const int nf = static_cast<int>(foot_sites_.size());
    const int delay_len = static_cast<int>(ring.shape(0));
    int k = k0;
    for (; k < k1; ++k) {
      // ---- sensors (Sensors.read)
      const double* sd = d_->sensordata;
      for (int i = 0; i < 4; ++i) quat_in_[i] = sd[quat_[i]];
      for (int i = 0; i < 3; ++i) gyro_in_[i] = sd[gyro_[i]];
      for (int i = 0; i < 3; ++i) accel_in_[i] = sd[accel_[i]];
      if (accel_noise.shape(0) > 0) {
        const double* a = accel_noise.data() + static_cast<size_t>(k) * 3;
        for (int i = 0; i < 3; ++i) accel_in_[i] += a[i];
      }
      for (int i = 0; i < n_; ++i) qv_[i] = sd[q_[i]], dqv_[i] = sd[dq_[i]], tauv_[i] = sd[tau_[i]];
      if (noisy) {
        const double* z = noise.shape(1) > 0 ? noise.data() + static_cast<size_t>(k) * noise.shape(1) : nullptr;
        int c = 0;
        if (s_or > 0) {
          double dq[4] = {0.5 * (s_or * z[0]), 0.5 * (s_or * z[1]), 0.5 * (s_or * z[2]), 1.0};
          c = 3;
          const double nrm = std::sqrt(dq[0] * dq[0] + dq[1] * dq[1] + dq[2] * dq[2] + dq[3] * dq[3]);
          for (double& v : dq) v /= nrm;
          const double ax = quat_in_[0], ay = quat_in_[1], az = quat_in_[2], aw = quat_in_[3];
          const double bx = dq[0], by = dq[1], bz = dq[2], bw = dq[3];
          quat_in_[0] = aw * bx + ax * bw + ay * bz - az * by;
          quat_in_[1] = aw * by - ax * bz + ay * bw + az * bx;
          quat_in_[2] = aw * bz + ax * by - ay * bx + az * bw;
          quat_in_[3] = aw * bw - ax * bx - ay * by - az * bz;
        }
        for (int i = 0; i < 3; ++i) gyro_in_[i] += gyro_bias(i) + (s_gy > 0 ? s_gy * z[c + i] : 0.0);
        if (s_gy > 0) c += 3;
        if (s_q > 0) {
          for (int i = 0; i < n_; ++i) qv_[i] += s_q * z[c + i];
          c += n_;
        }
        if (s_dq > 0) {
          for (int i = 0; i < n_; ++i) dqv_[i] += s_dq * z[c + i];
          c += n_;
        }
        if (s_tau > 0) {
          for (int i = 0; i < n_; ++i) tauv_[i] += s_tau * z[c + i];
        }
      }
      // ---- controller and actuators (Plant.apply_torques)
      const Vector& tau = ctrl_.update(quat_in_, gyro_in_, accel_in_, qv_, dqv_, tauv_);
      if (delay_len == 1) {
        for (int i = 0; i < n_; ++i) d_->ctrl[i] = tau[i];
      } else {
        for (int i = 0; i < n_; ++i) ring(static_cast<size_t>(ring_index), static_cast<size_t>(i)) = tau[i];
        ring_index = (ring_index + 1) % delay_len;
        for (int i = 0; i < n_; ++i) d_->ctrl[i] = ring(static_cast<size_t>(ring_index), static_cast<size_t>(i));
      }
      // ---- the log (RunRecorder's rows, Plant.record_state)
      if (log) {
        double* row = c_log + static_cast<size_t>(k) * c_cols;
        ctrl_.write_log(Eigen::Map<Vector>(row, static_cast<Eigen::Index>(c_cols)));
        double* in = in_log + static_cast<size_t>(k) * in_cols;
        int j = 0;
        for (int i = 0; i < 4; ++i) in[j++] = quat_in_[i];
        for (int i = 0; i < 3; ++i) in[j++] = gyro_in_[i];
        for (int i = 0; i < n_; ++i) in[j++] = qv_[i];
        for (int i = 0; i < n_; ++i) in[j++] = dqv_[i];
        for (int i = 0; i < n_; ++i) in[j++] = tauv_[i];
        for (int i = 0; i < 3; ++i) in[j++] = accel_in_[i];
        const size_t nq = qpos_order_.size(), nv = qvel_order_.size();
        for (size_t i = 0; i < nq; ++i) qpos_log[k * nq + i] = d_->qpos[qpos_order_[i]];
        for (size_t i = 0; i < nv; ++i) qvel_log[k * nv + i] = d_->qvel[qvel_order_[i]];
        for (int f = 0; f < nf; ++f) {
          for (int a = 0; a < 3; ++a) {
            feet_log[(k * nf + f) * 3 + a] = d_->site_xpos[3 * foot_sites_[f] + a];
            grf_log[(k * nf + f) * 3 + a] = -sd[contact_adr_[3 * f + a]];
          }
        }
        times[k] = row[total_col];
      } else {
        times[k] = ctrl_.timings().total_us;
      }
      if (k % 10 == 0 && d_->ncon) {
        contacts[2 * k] = non_foot_contacts();
        contacts[2 * k + 1] = trunk_contacts();
      }
      step_(m_, d_);
      if (d_->time < (k + 0.5) * dt) {  // MuJoCo reset the state: the run cannot go on
        ++k;
        break;
      }
    }
    return {k, ring_index};
  }

 private:
  static bool in(const std::vector<int>& set, int g) { return std::find(set.begin(), set.end(), g) != set.end(); }

  int trunk_contacts() const {
    int count = 0;
    for (int c = 0; c < d_->ncon; ++c) {
      const auto& con = d_->contact[c];
      count += (in(root_, con.geom[0]) || in(root_, con.geom[1])) ? 1 : 0;
    }
    return count;
  }

  // Plant.non_foot_contacts: contacts of a non-foot geom farther than foot_zone from every foot.
  int non_foot_contacts() const {
    int count = 0;
    const int nf = static_cast<int>(foot_sites_.size());
    for (int c = 0; c < d_->ncon; ++c) {
      const auto& con = d_->contact[c];
      if (!(in(non_foot_, con.geom[0]) || in(non_foot_, con.geom[1]))) continue;
      double best = INFINITY;
      for (int f = 0; f < nf; ++f) {
        const double* p = d_->site_xpos + 3 * foot_sites_[f];
        const double dx = con.pos[0] - p[0], dy = con.pos[1] - p[1], dz = con.pos[2] - p[2];
        best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
      count += best > foot_zone_ ? 1 : 0;
    }
    return count;
  }

  const mjModel* m_;
  mjData* d_;
  LocomotionController& ctrl_;
  void (*step_)(const mjModel*, mjData*) = nullptr;
  std::vector<int> quat_, gyro_, accel_, q_, dq_, tau_, contact_adr_, qpos_order_, qvel_order_, foot_sites_, non_foot_, root_;
  double foot_zone_ = 0.0;
  int n_ = 0;
  Eigen::Vector4d quat_in_;
  Eigen::Vector3d gyro_in_, accel_in_;
  Vector qv_, dqv_, tauv_;
};

}  // namespace
#endif

void bind_sim_loop(nb::module_& m) {
#ifdef LEGATO_WITH_MUJOCO_LOOP
  m.attr("_MUJOCO_LOOP_VERSION") = mjVERSION_HEADER;
  nb::class_<SimLoop>(m, "_SimLoop")
      .def(nb::init<uintptr_t, uintptr_t, const std::string&, LocomotionController&, nb::dict>(),
           "model"_a, "data"_a, "libmujoco"_a, "controller"_a, "layout"_a, nb::keep_alive<1, 5>())
      .def("run", &SimLoop::run, "k0"_a, "k1"_a, "logs"_a, "noise"_a, "noise_std"_a, "gyro_bias"_a, "accel_noise"_a, "ring"_a,
           "ring_index"_a, "log"_a,
           "Runs ticks [k0, k1); returns (the tick after the last, earlier if MuJoCo reset the state, "
           "the delay ring's index).");
#else
  m.attr("_MUJOCO_LOOP_VERSION") = 0;
#endif
}

}  // namespace legato::py
