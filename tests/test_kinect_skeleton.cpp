// Tests of include/gaitkin/kinect/skeleton.hpp: the thesis's chapter-2 Kinect model on
// synthetic skeletons built from known pelvis, hip, knee and ankle angles (both walking
// directions, both sides), the camera-to-gait permutation derived from the thesis's Eq. 2.4,
// the SDK conversion, the SACR estimate and missing or degenerate joints.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "gaitkin/kinect/skeleton.hpp"

using gaitkin::KinectJoint;
using gaitkin::KinectSkeletonFrame;
using gaitkin::TrackingState;
using gaitkin::WalkingDirection;

namespace {

double rad(double deg) { return deg * M_PI / 180.0; }

// Known angles of one synthetic frame (degrees, Plug-in-Gait signs, index 0 left, 1 right).
struct Pose {
  double tilt = 0, obliquity_right = 0, rotation_right = 0;  // pelvis as the right side sees it
  double hip[2][3] = {{0, 0, 0}, {0, 0, 0}};                 // flexion, adduction, rotation
  double knee[2] = {10, 10};                                 // flexion (> 0: the femur plane)
  double dorsi[2] = {0, 0};                                  // ankle dorsiflexion
};

// Builds the 25-joint skeleton of a pose: pelvis in the gait frame, femurs from the hip
// angles, shank in the femur's x-z plane at the knee angle, foot in the same plane at the
// ankle angle. Joints the model does not use are placed but irrelevant.
KinectSkeletonFrame make_skeleton(const Pose& p, const Eigen::Matrix3d& R_cam_gait,
                                  const Eigen::Vector3d& mid) {
  using gaitkin::Sequence;
  const Eigen::Vector3d pa(rad(p.tilt), rad(-p.obliquity_right), rad(p.rotation_right));
  const Eigen::Matrix3d R_cam_pelvis = R_cam_gait * gaitkin::rotation_from_euler<Sequence::YXZ>(pa);
  KinectSkeletonFrame f;
  f.state.fill(TrackingState::Tracked);
  const Eigen::Vector3d y = R_cam_pelvis.col(1), z = R_cam_pelvis.col(2);
  f.position(KinectJoint::HipLeft) = mid + 80.0 * y;
  f.position(KinectJoint::HipRight) = mid - 80.0 * y;
  // SpineBase above the hip midpoint, a little to one side (still in the pelvic plane).
  f.position(KinectJoint::SpineBase) = mid + 60.0 * z + 3.0 * y;
  f.position(KinectJoint::SpineMid) = mid + 300.0 * z;
  const KinectJoint hips[2] = {KinectJoint::HipLeft, KinectJoint::HipRight};
  const KinectJoint knees[2] = {KinectJoint::KneeLeft, KinectJoint::KneeRight};
  const KinectJoint ankles[2] = {KinectJoint::AnkleLeft, KinectJoint::AnkleRight};
  const KinectJoint feet[2] = {KinectJoint::FootLeft, KinectJoint::FootRight};
  for (int i = 0; i < 2; ++i) {
    const double s = i == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d h(-rad(p.hip[i][0]), -s * rad(p.hip[i][1]), -s * rad(p.hip[i][2]));
    const Eigen::Matrix3d R_cam_femur =
        R_cam_pelvis * gaitkin::rotation_from_euler<Sequence::YXZ>(h);
    const Eigen::Vector3d hip = f.position(hips[i]);
    const Eigen::Vector3d knee = hip - 420.0 * R_cam_femur.col(2);
    const double k = rad(p.knee[i]);
    const Eigen::Vector3d down = R_cam_femur * Eigen::Vector3d(-std::sin(k), 0, -std::cos(k));
    const Eigen::Vector3d ankle = knee + 400.0 * down;
    const Eigen::Vector3d up = -down;
    const Eigen::Vector3d fwd = R_cam_femur * Eigen::Vector3d(std::cos(k), 0, -std::sin(k));
    const double d = rad(p.dorsi[i]);
    const Eigen::Vector3d foot = ankle + 120.0 * (std::sin(d) * up + std::cos(d) * fwd);
    f.position(knees[i]) = knee;
    f.position(ankles[i]) = ankle;
    f.position(feet[i]) = foot;
  }
  return f;
}

}  // namespace

TEST_CASE("the 25 joints are in the SDK's JointType order", "[kinect]") {
  CHECK(gaitkin::kKinectJointCount == 25);
  CHECK(std::string(gaitkin::to_string(KinectJoint::SpineBase)) == "SpineBase");
  CHECK(static_cast<int>(KinectJoint::HipLeft) == 12);
  CHECK(static_cast<int>(KinectJoint::HipRight) == 16);
  CHECK(static_cast<int>(KinectJoint::FootRight) == 19);
  CHECK(static_cast<int>(KinectJoint::SpineShoulder) == 20);
  CHECK(static_cast<int>(KinectJoint::ThumbRight) == 24);
  for (int i = 0; i < gaitkin::kKinectJointCount; ++i)
    CHECK(static_cast<int>(gaitkin::kinect_joint_from_string(gaitkin::kKinectJointNames[i])) == i);
  CHECK_THROWS_AS(gaitkin::kinect_joint_from_string("Pelvis"), gaitkin::InvalidArgument);
}

TEST_CASE("the gait frame in camera axes is Eq. 2.4 carried over from the SDK's axes", "[kinect]") {
  const Eigen::Matrix3d R = gaitkin::gait_frame_in_camera(WalkingDirection::TowardCamera);
  // A rotation.
  CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() == 0.0);
  CHECK(R.determinant() == 1.0);
  // The SDK's axes are diag(-1, -1, 1) of gaitkin's: R_cam_gait = S * R_sdk_gait.
  const Eigen::Matrix3d S = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  CHECK((S * gaitkin::thesis_eq24_permutation() - R).norm() == 0.0);
  CHECK(gaitkin::thesis_eq24_permutation().determinant() == 1.0);
  // Walking toward the camera: forward = -Z, left = +X (the subject's left is on the image's
  // right when it faces the camera), up = -Y (Y is down).
  CHECK(R.col(0) == Eigen::Vector3d(0, 0, -1));
  CHECK(R.col(1) == Eigen::Vector3d(1, 0, 0));
  CHECK(R.col(2) == Eigen::Vector3d(0, -1, 0));
  // Derived, not assumed: a subject at 2.6 m facing the sensor, walking to 1.7 m; its left hip
  // at the image's right; its head above its hips.
  const Eigen::Vector3d start(0, 0, 2600), end(0, 0, 1700);
  const Eigen::Vector3d walk = R.transpose() * (end - start);
  CHECK(walk.x() == Approx(900.0));
  CHECK(walk.y() == 0.0);
  const Eigen::Vector3d hip_left_minus_right(160, 0, 0), head_minus_hip(0, -700, 0);
  CHECK((R.transpose() * hip_left_minus_right).y() > 0.0);
  CHECK((R.transpose() * head_minus_hip).z() > 0.0);
  // Walking away: forward = +Z, left = -X.
  const Eigen::Matrix3d A = gaitkin::gait_frame_in_camera(WalkingDirection::AwayFromCamera);
  CHECK(A.determinant() == 1.0);
  CHECK(A.col(0) == Eigen::Vector3d(0, 0, 1));
  CHECK(A.col(1) == Eigen::Vector3d(-1, 0, 0));
  CHECK(A.col(2) == Eigen::Vector3d(0, -1, 0));
}

TEST_CASE("SDK points and pixels convert to gaitkin's camera frame", "[kinect]") {
  const Eigen::Vector3d p = gaitkin::camera_point_from_sdk(Eigen::Vector3d(0.1, 0.2, 2.0));
  CHECK(p.x() == Approx(-100.0));
  CHECK(p.y() == Approx(-200.0));
  CHECK(p.z() == Approx(2000.0));
  const Eigen::Vector2d uv = gaitkin::pixel_from_sdk(Eigen::Vector2d(10, 20), 512);
  CHECK(uv.x() == 501.0);
  CHECK(uv.y() == 20.0);
  // The thesis's permutation applied in SDK axes and gaitkin's applied to converted points
  // give the same gait coordinates.
  const Eigen::Vector3d q_sdk(0.3, -0.4, 2.2);
  const Eigen::Vector3d g_sdk = 1000.0 * gaitkin::thesis_eq24_permutation().transpose() * q_sdk;
  const Eigen::Vector3d g_cam =
      gaitkin::gait_frame_in_camera().transpose() * gaitkin::camera_point_from_sdk(q_sdk);
  CHECK((g_sdk - g_cam).norm() < 1e-12);
}

TEST_CASE("synthetic skeletons: every angle comes back to 1e-9 deg", "[kinect]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  int n = 0;
  for (const WalkingDirection dir :
       {WalkingDirection::TowardCamera, WalkingDirection::AwayFromCamera}) {
    const Eigen::Matrix3d G = gaitkin::gait_frame_in_camera(dir);
    for (int trial = 0; trial < 2000; ++trial) {
      Pose p;
      p.tilt = in(-20, 30);
      p.obliquity_right = in(-20, 20);
      p.rotation_right = in(-30, 30);
      for (int i = 0; i < 2; ++i) {
        p.hip[i][0] = in(-30, 90);
        p.hip[i][1] = in(-40, 40);
        p.hip[i][2] = in(-40, 40);
        p.knee[i] = in(2, 120);
        p.dorsi[i] = in(-40, 40);
      }
      const Eigen::Vector3d mid(in(-400, 400), in(-200, 300), in(1500, 3500));
      const KinectSkeletonFrame f = make_skeleton(p, G, mid);
      const gaitkin::KinectAngles a = gaitkin::kinect_angles(f, G);
      // Right pelvis as built; left with obliquity and rotation negated (Plug-in-Gait).
      CHECK(a.pelvis_deg[1][0] == Approx(p.tilt).margin(1e-9));
      CHECK(a.pelvis_deg[1][1] == Approx(p.obliquity_right).margin(1e-9));
      CHECK(a.pelvis_deg[1][2] == Approx(p.rotation_right).margin(1e-9));
      CHECK(a.pelvis_deg[0][0] == Approx(p.tilt).margin(1e-9));
      CHECK(a.pelvis_deg[0][1] == Approx(-p.obliquity_right).margin(1e-9));
      CHECK(a.pelvis_deg[0][2] == Approx(-p.rotation_right).margin(1e-9));
      for (int i = 0; i < 2; ++i) {
        for (int k = 0; k < 3; ++k) CHECK(a.hip_deg[i][k] == Approx(p.hip[i][k]).margin(1e-9));
        CHECK(a.knee_flexion_deg[i] == Approx(p.knee[i]).margin(1e-9));
        CHECK(a.ankle_dorsiflexion_deg[i] == Approx(p.dorsi[i]).margin(1e-9));
        CHECK(a.ankle_spatial_deg[i] == Approx(90.0 - p.dorsi[i]).margin(1e-9));
      }
      ++n;
    }
  }
  CHECK(n == 4000);
}

TEST_CASE("hand-worked pose: a neutral subject facing the camera", "[kinect]") {
  const Eigen::Matrix3d G = gaitkin::gait_frame_in_camera();
  KinectSkeletonFrame f;
  f.state.fill(TrackingState::Tracked);
  // Camera frame, mm: the subject's left hip on the image's right (+X), up is -Y.
  f.position(KinectJoint::HipLeft) = Eigen::Vector3d(80, 0, 2000);
  f.position(KinectJoint::HipRight) = Eigen::Vector3d(-80, 0, 2000);
  f.position(KinectJoint::SpineBase) = Eigen::Vector3d(0, -50, 2000);
  // Right hip flexed 90 deg: the knee straight in front of the hip (toward the camera, -Z);
  // knee flexed 90 deg: the ankle straight below the knee; the foot pointing forward (-Z).
  f.position(KinectJoint::KneeRight) = Eigen::Vector3d(-80, 0, 1600);
  f.position(KinectJoint::AnkleRight) = Eigen::Vector3d(-80, 400, 1600);
  f.position(KinectJoint::FootRight) = Eigen::Vector3d(-80, 400, 1480);
  // Left leg: 20 deg hip abduction (knee toward +X, the subject's left), knee flexed 30 deg
  // backward (+Z), foot at 30 deg plantarflexion from perpendicular... kept simple: flexion.
  const double a = rad(20.0);
  const Eigen::Vector3d hipL(80, 0, 2000);
  const Eigen::Vector3d kneeL = hipL + 420.0 * Eigen::Vector3d(std::sin(a), std::cos(a), 0);
  f.position(KinectJoint::KneeLeft) = kneeL;
  f.position(KinectJoint::AnkleLeft) =
      kneeL + 400.0 * Eigen::Vector3d(std::sin(a) * std::cos(rad(30)),
                                      std::cos(a) * std::cos(rad(30)), std::sin(rad(30)));
  f.position(KinectJoint::FootLeft) =
      f.position(KinectJoint::AnkleLeft) + Eigen::Vector3d(0, 0, -100);
  const gaitkin::KinectAngles r = gaitkin::kinect_angles(f, G);
  CHECK(r.pelvis_deg[1].norm() < 1e-12);
  CHECK(r.hip_deg[1][0] == Approx(90.0).margin(1e-9));
  CHECK(r.hip_deg[1][1] == Approx(0.0).margin(1e-9));
  CHECK(r.hip_deg[1][2] == Approx(0.0).margin(1e-9));
  CHECK(r.knee_flexion_deg[1] == Approx(90.0).margin(1e-9));
  CHECK(r.ankle_dorsiflexion_deg[1] == Approx(0.0).margin(1e-9));
  // Left: abduction is negative adduction.
  CHECK(r.hip_deg[0][1] == Approx(-20.0).margin(1e-9));
  CHECK(r.hip_deg[0][0] == Approx(0.0).margin(1e-9));
  CHECK(r.knee_flexion_deg[0] == Approx(30.0).margin(1e-9));
}

TEST_CASE("SACR from SpineBase: behind and above, and the thesis's literal form", "[kinect]") {
  const Eigen::Matrix3d G = gaitkin::gait_frame_in_camera();
  const Eigen::Vector3d sb(30, 100, 2000);
  const Eigen::Vector3d s = gaitkin::sacrum_from_spine_base(sb, G);
  // Facing the camera: behind = farther from it (+Z), above = -Y.
  CHECK(s.x() == Approx(30.0));
  CHECK(s.y() == Approx(100.0 - 90.0));
  CHECK(s.z() == Approx(2000.0 + 90.0));
  const Eigen::Vector3d t = gaitkin::sacrum_from_spine_base(sb, G, gaitkin::kThesisSacrumOffsetMm,
                                                            gaitkin::SacrumEstimate::ThesisLiteral);
  CHECK(t == Eigen::Vector3d(30, 190, 1910));
  // Literal: in front of SpineBase (nearer the camera) and below it, 2 sqrt(2) D from ours.
  CHECK(t.z() < sb.z());
  CHECK(t.y() > sb.y());
  CHECK((t - s).norm() == Approx(2.0 * std::sqrt(2.0) * 90.0));
  // Walking away, behind is nearer the camera.
  const Eigen::Vector3d w = gaitkin::sacrum_from_spine_base(
      sb, gaitkin::gait_frame_in_camera(WalkingDirection::AwayFromCamera));
  CHECK(w.z() == Approx(1910.0));
  CHECK(w.y() == Approx(10.0));
  // In a pelvis frame tilted 10 deg anteriorly, the offset turns with it.
  const Eigen::Matrix3d P = G * gaitkin::axis_rotation(gaitkin::Axis::Y, rad(10.0));
  const Eigen::Vector3d q = gaitkin::sacrum_from_spine_base(sb, P, 50.0);
  CHECK((q - sb).norm() == Approx(50.0 * std::sqrt(2.0)));
  CHECK(((P.transpose() * (q - sb)) - Eigen::Vector3d(-50, 0, 50)).norm() < 1e-12);
  CHECK_FALSE(gaitkin::sacrum_from_spine_base(Eigen::Vector3d::Constant(NAN), G).allFinite());
}

TEST_CASE("missing joints make NaN only the angles that need them", "[kinect]") {
  const Eigen::Matrix3d G = gaitkin::gait_frame_in_camera();
  Pose p;
  p.hip[0][0] = 20;
  p.hip[1][0] = -10;
  KinectSkeletonFrame f = make_skeleton(p, G, Eigen::Vector3d(0, 0, 2000));
  SECTION("a NaN left knee") {
    f.position(KinectJoint::KneeLeft).setConstant(NAN);
    const gaitkin::KinectAngles a = gaitkin::kinect_angles(f, G);
    CHECK(a.pelvis_deg[0].allFinite());
    CHECK_FALSE(a.hip_deg[0].allFinite());
    CHECK(std::isnan(a.knee_flexion_deg[0]));
    CHECK(std::isnan(a.ankle_spatial_deg[0]));
    CHECK(a.hip_deg[1].allFinite());
    CHECK(a.knee_flexion_deg[1] == Approx(10.0));
  }
  SECTION("an inferred SpineBase when only tracked joints count") {
    f.state[static_cast<int>(KinectJoint::SpineBase)] = TrackingState::Inferred;
    const gaitkin::KinectAngles a = gaitkin::kinect_angles(f, G, gaitkin::MinimumState::Tracked);
    CHECK_FALSE(a.pelvis_deg[0].allFinite());
    CHECK_FALSE(a.hip_deg[1].allFinite());  // hip angles need the pelvis
    CHECK(a.knee_flexion_deg[1] == Approx(10.0));
    const gaitkin::KinectAngles b = gaitkin::kinect_angles(f, G);  // inferred allowed
    CHECK(b.hip_deg[1][0] == Approx(-10.0).margin(1e-9));
  }
  SECTION("a straight knee has no femur plane: hip angles NaN, knee 0") {
    const Eigen::Vector3d hip = f.position(KinectJoint::HipRight);
    const Eigen::Vector3d knee = f.position(KinectJoint::KneeRight);
    f.position(KinectJoint::AnkleRight) = knee + (knee - hip);
    const gaitkin::KinectAngles a = gaitkin::kinect_angles(f, G);
    CHECK_FALSE(a.hip_deg[1].allFinite());
    CHECK(a.knee_flexion_deg[1] == Approx(0.0).margin(1e-6));
    CHECK(a.hip_deg[0].allFinite());
  }
  SECTION("coincident hips: no pelvis") {
    f.position(KinectJoint::HipLeft) = f.position(KinectJoint::HipRight);
    const gaitkin::KinectAngles a = gaitkin::kinect_angles(f, G);
    CHECK_FALSE(a.pelvis_deg[1].allFinite());
    CHECK_FALSE(a.hip_deg[0].allFinite());
  }
}

TEST_CASE("the angle table has gaitkin's layout", "[kinect]") {
  const Eigen::Matrix3d G = gaitkin::gait_frame_in_camera();
  std::vector<KinectSkeletonFrame> frames;
  for (int i = 0; i < 3; ++i) {
    Pose p;
    p.knee[1] = 10.0 + 10.0 * i;
    frames.push_back(make_skeleton(p, G, Eigen::Vector3d(0, 0, 2600 - 30.0 * i)));
    frames.back().timestamp_s = i / 30.0;
  }
  const gaitkin::Table t = gaitkin::kinect_angle_table(frames, G);
  CHECK(t.column_count() == 2 + 8 * 3);
  CHECK(t.names[0] == "frame");
  CHECK(t.names[1] == "time");
  CHECK(t.names[2] == "LPelvisAngles_X");
  CHECK(t.names[25] == "RAnkleAngles_Z");
  CHECK(t.column("time")[2] == Approx(2.0 / 30.0));
  CHECK(t.column("RKneeAngles_X")[2] == Approx(30.0).margin(1e-9));
  CHECK(std::isnan(t.column("RKneeAngles_Y")[0]));
  CHECK(t.column("LHipAngles_X")[1] == Approx(0.0).margin(1e-9));
}

#ifdef GAITKIN_CLI_PATH
#include <sys/wait.h>

#include <cstdlib>

#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/kinect_recording.hpp"

TEST_CASE("gaitkin angles --kinect-skeleton writes the built angles", "[kinect][cli]") {
  // A skeleton.csv of known poses, written in the recording format (metres), through the CLI.
  const Eigen::Matrix3d G = gaitkin::gait_frame_in_camera(WalkingDirection::TowardCamera);
  std::vector<KinectSkeletonFrame> frames;
  std::vector<Pose> poses;
  for (int i = 0; i < 12; ++i) {
    Pose p;
    p.tilt = 5 + i;
    p.obliquity_right = -3 + 0.5 * i;
    p.rotation_right = 4 - i;
    p.hip[0][0] = 10 + 5 * i;
    p.hip[1][0] = 40 - 3 * i;
    p.hip[0][1] = 2;
    p.hip[1][2] = -7;
    p.knee[0] = 5 + 6 * i;
    p.knee[1] = 60 - 4 * i;
    p.dorsi[0] = -10 + 2 * i;
    p.dorsi[1] = 15 - i;
    KinectSkeletonFrame f = make_skeleton(p, G, Eigen::Vector3d(20, 100, 2600 - 50.0 * i));
    f.timestamp_s = i / 30.0;
    frames.push_back(f);
    poses.push_back(p);
  }
  const std::string dir = std::string(GAITKIN_BINARY_DIR) + "/kinect_skeleton_cli";
  REQUIRE(std::system(("mkdir -p '" + dir + "'").c_str()) == 0);
  gaitkin::io::write_kinect_skeleton_csv(dir + "/skeleton.csv", frames);
  const std::string cmd = std::string("'") + GAITKIN_CLI_PATH + "' angles --kinect-skeleton '" +
                          dir + "/skeleton.csv' --out '" + dir + "/angles.csv'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const gaitkin::Table t = gaitkin::io::read_csv_table(dir + "/angles.csv");
  REQUIRE(t.row_count() == 12);
  for (std::size_t i = 0; i < 12; ++i) {
    const Pose& p = poses[i];
    CHECK(t.column("time")[i] == Approx(i / 30.0).margin(1e-15));
    CHECK(t.column("RPelvisAngles_X")[i] == Approx(p.tilt).margin(1e-9));
    CHECK(t.column("RPelvisAngles_Y")[i] == Approx(p.obliquity_right).margin(1e-9));
    CHECK(t.column("LPelvisAngles_Z")[i] == Approx(-p.rotation_right).margin(1e-9));
    CHECK(t.column("LHipAngles_X")[i] == Approx(p.hip[0][0]).margin(1e-9));
    CHECK(t.column("RHipAngles_X")[i] == Approx(p.hip[1][0]).margin(1e-9));
    CHECK(t.column("LHipAngles_Y")[i] == Approx(p.hip[0][1]).margin(1e-9));
    CHECK(t.column("RHipAngles_Z")[i] == Approx(p.hip[1][2]).margin(1e-9));
    CHECK(t.column("LKneeAngles_X")[i] == Approx(p.knee[0]).margin(1e-9));
    CHECK(t.column("RKneeAngles_X")[i] == Approx(p.knee[1]).margin(1e-9));
    CHECK(t.column("LAnkleAngles_X")[i] == Approx(p.dorsi[0]).margin(1e-9));
    CHECK(t.column("RAnkleAngles_X")[i] == Approx(p.dorsi[1]).margin(1e-9));
    CHECK(std::isnan(t.column("LKneeAngles_Y")[i]));
  }
  // A TRIAL beside --kinect-skeleton is a usage error (exit status 2).
  const std::string bad = std::string("'") + GAITKIN_CLI_PATH +
                          "' angles x.c3d --kinect-skeleton '" + dir + "/skeleton.csv' 2>/dev/null";
  const int rc = std::system(bad.c_str());
  CHECK(WEXITSTATUS(rc) == 2);
}
#endif
