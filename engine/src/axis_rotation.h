// r * R(axis, angle), the step every chain walk takes per DOF.
//
// 69 of the body's 77 DOF axes are a principal axis of their joint's frame
// (flexion about x, twist about y, ...). About x, y or z the product only
// mixes two columns of r by the angle's sine and cosine: 12 multiplications
// instead of building a rotation matrix from the axis (Rodrigues) and a
// 27-multiplication product, in forward kinematics and every arm-IK step.

#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace prehend::detail {

/// r = r * R(axis, angle) for a unit axis.
inline void rotate_about(Eigen::Matrix3d& r, const Eigen::Vector3d& axis, double angle) {
  int k = -1;  // the principal axis, if it is one
  if (axis.y() == 0.0 && axis.z() == 0.0 && std::abs(axis.x()) == 1.0) k = 0;
  else if (axis.x() == 0.0 && axis.z() == 0.0 && std::abs(axis.y()) == 1.0) k = 1;
  else if (axis.x() == 0.0 && axis.y() == 0.0 && std::abs(axis.z()) == 1.0) k = 2;
  if (k < 0) {
    r = r * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    return;
  }
  const double s = axis[k] * std::sin(angle), c = std::cos(angle);
  // R about axis k turns the other two axes i -> j (cyclic order): column i
  // becomes c*i + s*j, column j becomes -s*i + c*j.
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const Eigen::Vector3d ci = r.col(i), cj = r.col(j);
  r.col(i) = c * ci + s * cj;
  r.col(j) = c * cj - s * ci;
}

}  // namespace prehend::detail
