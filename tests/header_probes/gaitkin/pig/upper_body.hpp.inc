void gaitkin_probe_pig_upper_body(const gaitkin::PigModel& model, gaitkin::PigUpperData& data,
                                  const gaitkin::PigUpperMarkers& mk) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  gaitkin::pig_compute_upper_frame(model, data, mk, I, I);
}
