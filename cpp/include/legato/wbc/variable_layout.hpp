// The decision vector of every whole-body QP: x = [qdd (nv), F (3 per foot)], of constant size
// for the whole run (Sec. 4.2: a swing foot keeps its force variables, bounded to zero).
#pragma once

#include "legato/model/robot_model.hpp"

namespace legato {

struct VariableLayout {
  int nv = 0;      ///< generalized accelerations, 6 + n
  int n_feet = 0;  ///< point contacts, 3 force components each
  int nx() const { return nv + 3 * n_feet; }
  int n_joints() const { return nv - 6; }
  int force_offset(int foot) const { return nv + 3 * foot; }
  static VariableLayout of(const RobotModel& model) { return {model.nv(), model.n_feet()}; }
};

}  // namespace legato
