// Consumer check: 30 deg of pure flexion about Y must decompose to (30, 0, 0) in YXZ.
#ifdef GAITKIN_CONSUMER_UMBRELLA
#include <gaitkin/gaitkin.hpp>
#else
#include <gaitkin/rotation.hpp>
#include <gaitkin/version.hpp>
#endif

#include <cmath>
#include <cstdio>

int main() {
  const Eigen::Matrix3d R = gaitkin::axis_rotation(gaitkin::Axis::Y, gaitkin::deg_to_rad(30.0));
  const Eigen::Vector3d a = gaitkin::rad_to_deg(gaitkin::euler_angles(R, gaitkin::Sequence::YXZ));
  std::printf("gaitkin %s: YXZ angles %.6f %.6f %.6f\n", gaitkin::version_string(), a[0], a[1],
              a[2]);
  const bool ok = std::abs(a[0] - 30.0) < 1e-9 && std::abs(a[1]) < 1e-9 && std::abs(a[2]) < 1e-9;
  return ok ? 0 : 1;
}
