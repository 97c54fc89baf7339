// A trial moved into another lab by a rotation: its markers (not its model outputs, whose
// angles are no vectors) and its force plates' corners. The rotations the tests use are
// signed axis permutations, exact in floating point, so a model that does not depend on the
// lab's axes gives the same angles to rounding.
#pragma once

#include <Eigen/Core>

#include "gaitkin/trial.hpp"

namespace gaitkin::test {

/// Rows: the new lab's axes in the old lab's. kToYUp: (x, y, z) -> (x, z, -y), the issue's
/// Z-up to Y-up (OpenSim) rotation; kToMinusYUp: (x, y, z) -> (x, -z, y); kToXUp:
/// (x, y, z) -> (z, x, y).
inline Eigen::Matrix3d lab_rotation(int which) {
  Eigen::Matrix3d M;
  if (which == 0)
    M << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  else if (which == 1)
    M << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  else
    M << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return M;
}

/// `t` with every marker position p replaced by M p and, when `plates` is true, the
/// FORCE_PLATFORM:CORNERS too. Trial::up is left as it was (the caller decides what the
/// rotated file states).
inline Trial rotated_trial(const Trial& t, const Eigen::Matrix3d& M, bool plates = true) {
  Trial r = t;
  for (std::size_t f = 0; f < r.frame_count(); ++f)
    for (std::size_t p = 0; p < r.point_count(); ++p)
      if (r.kinds[p] == PointKind::Marker) r.point(f, p) = M * t.point(f, p);
  if (plates)
    if (ParameterGroup* g = r.parameters.group("FORCE_PLATFORM"))
      if (Parameter* c = g->find("CORNERS"))
        for (std::size_t k = 0; k + 2 < c->numbers.size(); k += 3) {
          const Eigen::Vector3d v =
              M * Eigen::Vector3d(c->numbers[k], c->numbers[k + 1], c->numbers[k + 2]);
          for (int i = 0; i < 3; ++i) c->numbers[k + i] = v[i];
        }
  return r;
}

}  // namespace gaitkin::test
