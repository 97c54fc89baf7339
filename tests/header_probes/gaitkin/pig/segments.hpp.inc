Eigen::Vector3d gaitkin_probe_pig_segments(const Eigen::Matrix3d& R) {
  return gaitkin::pig_helical_deg(R);
}
