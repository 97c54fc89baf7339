gaitkin::SegmentFramed gaitkin_probe_segment_frame(const Eigen::Vector3d& o,
                                                   const Eigen::Vector3d& a) {
  const gaitkin::SegmentFramed f = gaitkin::make_segment_frame(
      o, a, gaitkin::Axis::X, Eigen::Vector3d(0, 0, 1), gaitkin::Axis::Z);
  return gaitkin::relative_frame(f, f);
}
