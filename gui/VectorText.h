// "x, y, z" of a 3-D vector with a fixed number of decimals, as the panels and the status show it.
#pragma once

#include <Eigen/Core>
#include <QString>

namespace hairdig {

inline QString vecText(const Eigen::Vector3f& v, int decimals = 2) {
  return QString("%1, %2, %3").arg(v.x(), 0, 'f', decimals).arg(v.y(), 0, 'f', decimals).arg(v.z(), 0, 'f', decimals);
}

}  // namespace hairdig
