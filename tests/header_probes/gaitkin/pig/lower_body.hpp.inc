void gaitkin_probe_pig_lower_body(const gaitkin::PigModel& model, gaitkin::PigData& data,
                                  const gaitkin::PigMarkers& mk) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  gaitkin::pig_compute_frame(model, data, mk, I);
}
