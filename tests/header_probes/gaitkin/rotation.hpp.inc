Eigen::Vector3d gaitkin_probe_rotation(const Eigen::Matrix3d& R) {
  const Eigen::Matrix3d M = gaitkin::rotation_from_euler<gaitkin::Sequence::YXZ>(
      gaitkin::deg_to_rad(Eigen::Vector3d(10.0, 20.0, 30.0)));
  const double e = gaitkin::orthonormality_error(M) + gaitkin::determinant3(R);
  return gaitkin::euler_angles_checked(gaitkin::relative_rotation(M, R), gaitkin::Sequence::ZXZ) +
         gaitkin::euler_angles<gaitkin::Sequence::XYZ>(R) * e;
}
