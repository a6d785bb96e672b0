#include "prehend/engine/recording.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <algorithm>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include "prehend/engine/kinematics.h"

namespace prehend {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

void append(std::string& out, const char* format, double v) {
  char buf[48];
  // -0.000000 and 0.000000 print the same, so identical runs diff clean.
  if (std::abs(v) < 5e-7) v = 0.0;
  std::snprintf(buf, sizeof buf, format, v);
  out += buf;
}

}  // namespace

double Recording::max_penetration() const {
  double m = 0.0;
  for (const RecordedFrame& f : frames) m = std::max(m, f.max_depth);
  return m;
}

int Recording::limit_violations(const Body& body, double tolerance) const {
  int n = 0;
  for (const RecordedFrame& f : frames) n += body.count_limit_violations(f.q, tolerance);
  return n;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

void write_tracks_csv(const std::string& path, const Body& body, const Recording& recording) {
  std::string out = "time,root_x,root_y,root_z,root_qw,root_qx,root_qy,root_qz";
  for (DofId d = 0; d < body.dof_count(); ++d) out += "," + body.dof_name(d);
  out += "\n";
  for (const RecordedFrame& f : recording.frames) {
    append(out, "%.6f", f.time);
    const Eigen::Vector3d p = f.world_from_body.translation();
    Eigen::Quaterniond r(f.world_from_body.linear());
    if (r.w() < 0) r.coeffs() = -r.coeffs();
    for (double v : {p.x(), p.y(), p.z(), r.w(), r.x(), r.y(), r.z()}) append(out, ",%.6f", v);
    for (DofId d = 0; d < body.dof_count(); ++d) append(out, ",%.6f", f.q[d] * kRadToDeg);
    out += "\n";
  }
  write_file_atomically(path, out);
}

Eigen::Vector3d zxy_angles(const Eigen::Matrix3d& r) {
  const double x = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
  const double z = std::atan2(-r(0, 1), r(1, 1));
  const double y = std::atan2(-r(2, 0), r(2, 2));
  return {z, x, y};
}

Eigen::Vector3d zxy_angles_near(const Eigen::Matrix3d& r, const Eigen::Vector3d& previous) {
  constexpr double kPi = 3.14159265358979323846;
  const Eigen::Vector3d a = zxy_angles(r);
  const Eigen::Vector3d b(a[0] + kPi, kPi - a[1], a[2] + kPi);
  auto near = [&](Eigen::Vector3d v) {
    for (int k = 0; k < 3; ++k) v[k] -= 2.0 * kPi * std::round((v[k] - previous[k]) / (2.0 * kPi));
    return v;
  };
  const Eigen::Vector3d na = near(a), nb = near(b);
  return (nb - previous).squaredNorm() < (na - previous).squaredNorm() ? nb : na;
}

void write_bvh(const std::string& path, const Body& body, const Recording& recording, JointNaming naming) {
  std::string out = "HIERARCHY\n";
  // Children of each joint, in depth-first order.
  std::vector<std::vector<JointId>> children(body.joint_count());
  for (JointId j = 1; j < body.joint_count(); ++j) children[body.parent(j)].push_back(j);
  auto vec = [&](const Eigen::Vector3d& v) {
    std::string s;
    append(s, "%.6f", v.x());
    append(s, " %.6f", v.y());
    append(s, " %.6f", v.z());
    return s;
  };
  std::function<void(JointId, int)> joint = [&](JointId j, int depth) {
    const std::string indent(2 * depth, ' ');
    auto line = [&](std::initializer_list<std::string_view> parts) {
      out += indent;
      for (std::string_view p : parts) out += p;
      out += '\n';
    };
    line({j == 0 ? "ROOT " : "JOINT ", export_joint_name(body.joint_name(j), naming)});
    line({"{"});
    line({"  OFFSET ", vec(j == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(body.offset(j)))});
    line({j == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
                 : "  CHANNELS 3 Zrotation Xrotation Yrotation"});
    for (JointId c : children[j]) joint(c, depth + 1);
    if (children[j].empty()) {
      line({"  End Site"});
      line({"  {"});
      line({"    OFFSET ", vec(body.segment_end(j))});
      line({"  }"});
    }
    line({"}"});
  };
  joint(0, 0);
  out += "MOTION\nFrames: " + std::to_string(recording.frames.size()) + "\n";
  append(out, "Frame Time: %.9f\n", recording.frame_time);  // 9 digits: 120 Hz stays 120.000000 Hz
  // Each joint's angles (rad), kept near its last frame's.
  std::vector<Eigen::Vector3d> angles(body.joint_count());
  bool first = true;
  for (const RecordedFrame& f : recording.frames) {
    // The root carries where the body stands and its own rotation (the hip
    // hinge); every other joint its own rotation.
    const Eigen::Isometry3d root = f.world_from_body * parent_from_joint(body, 0, f.q.data() + body.first_dof(0));
    std::string line = vec(root.translation());
    for (JointId j = 0; j < body.joint_count(); ++j) {
      const Eigen::Matrix3d r = j == 0 ? Eigen::Matrix3d(root.linear())
                                       : parent_from_joint(body, j, f.q.data() + body.first_dof(j)).linear();
      angles[j] = first ? zxy_angles(r) : zxy_angles_near(r, angles[j]);
      line += ' ';
      line += vec(angles[j] * kRadToDeg);
    }
    first = false;
    out += line;
    out += '\n';
  }
  write_file_atomically(path, out);
}

}  // namespace prehend
