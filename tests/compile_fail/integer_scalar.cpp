// Compiled by tests/compile_fail/run.cmake once per case: every GAITKIN_CASE but "control" must
// fail to compile with gaitkin's message about integer scalars; "control" must compile (so a
// failure is the integer's doing, not a broken include path).
#include "gaitkin/rotation.hpp"

#define GAITKIN_STR2(x) #x
#define GAITKIN_STR(x) GAITKIN_STR2(x)

double gaitkin_compile_fail_case() {
#if GAITKIN_CASE == 0  // control: the same calls on doubles
  const Eigen::Matrix3d R = gaitkin::axis_rotation(gaitkin::Axis::X, 1.0);
  return gaitkin::deg_to_rad(90.0) + gaitkin::rad_to_deg(1.0) + R(0, 0) +
         gaitkin::euler_angles(R, gaitkin::Sequence::YXZ)[0];
#elif GAITKIN_CASE == 1
  return gaitkin::deg_to_rad(90);  // int: would return 0
#elif GAITKIN_CASE == 2
  return gaitkin::rad_to_deg(1);
#elif GAITKIN_CASE == 3
  return gaitkin::axis_rotation(gaitkin::Axis::X, 1)(1, 1);  // an integer matrix
#elif GAITKIN_CASE == 4
  return gaitkin::euler_angles(Eigen::Matrix3i::Identity().eval(), gaitkin::Sequence::YXZ)[0];
#elif GAITKIN_CASE == 5
  return gaitkin::deg_to_rad(Eigen::Vector3i(90, 0, 0))[0];
#elif GAITKIN_CASE == 6
  return gaitkin::rotation_from_euler(Eigen::Vector3i(1, 0, 0), gaitkin::Sequence::YXZ)(0, 0);
#else
#error unknown GAITKIN_CASE
#endif
}
