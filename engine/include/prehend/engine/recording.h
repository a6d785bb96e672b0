#pragma once
// What a run leaves behind: per recorded frame the DOF values, where the body
// stands, the objects' poses and the deepest sensor penetration. Exporters,
// the renderer and the report read a Recording with the Body and Scene it
// came from; they never drive the simulation.

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "prehend/engine/body.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/joint_naming.h"

namespace prehend {

struct RecordedFrame {
  double time = 0.0;                                 ///< s
  Eigen::VectorXd q;                                 ///< rad, Body DOF order
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> objects;            ///< world pose of each scene object
  double max_depth = 0.0;                            ///< deepest sensor penetration this frame (m)
  int deepest_sensor = -1;                           ///< who, when max_depth > 0
  int deepest_object = -1;
  /// The sensors touching something this frame (sensor ids: the right
  /// hand's 21 in hand_sensors.h order, then the left hand's).
  std::vector<SensorContact> contacts;
};

struct Recording {
  double frame_time = 1.0 / 120.0;  ///< s between frames
  std::vector<RecordedFrame> frames;

  double max_penetration() const;
  /// DOF values outside their (coupling-narrowed) limits over all frames.
  int limit_violations(const Body& body, double tolerance = 1e-9) const;
};

/// tracks.csv: time, the body's root position and orientation (quaternion),
/// then every DOF in degrees, one row per frame. Written to a temporary file
/// and renamed. Throws std::runtime_error on I/O failure.
void write_tracks_csv(const std::string& path, const Body& body, const Recording& recording);

/// animation.bvh: the whole skeleton (offsets in metres), every joint with
/// three rotation channels in Z-X-Y order (Zrotation Xrotation Yrotation,
/// degrees), the root also with its position. Leaf joints end in an End Site
/// at their segment's end. Joints are named by `naming`. Each joint's angles
/// are the ones nearest its last frame's (zxy_angles_near), the first
/// frame's with x within ±90°.
void write_bvh(const std::string& path, const Body& body, const Recording& recording,
               JointNaming naming = JointNaming::HAnim);

/// Z-X-Y Euler angles (rad) with r = Rz(z) Rx(x) Ry(y), as BVH's channel order.
Eigen::Vector3d zxy_angles(const Eigen::Matrix3d& r);
/// The Z-X-Y angles of r nearest `previous` (rad): of the two triples that
/// give r, (z, x, y) and (z + pi, pi - x, y + pi), each angle shifted by whole
/// turns towards `previous`, the one that moves least. A joint turning
/// smoothly gets channels that change smoothly, also where x passes ±90°
/// (an elbow flexing past a right angle), as animation packages need to
/// interpolate and filter them.
Eigen::Vector3d zxy_angles_near(const Eigen::Matrix3d& r, const Eigen::Vector3d& previous);

/// Writes `text` to path + ".tmp" and renames it, so a file is complete or absent.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace prehend
