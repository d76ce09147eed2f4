#include "io/json/JsonVector.h"

namespace hairdig {

Eigen::Vector3f readVector3f(const JsonCursor& c, double lo, double hi) {
  c.requireSize(3);
  Eigen::Vector3f v;
  for (std::size_t k = 0; k < 3; ++k) v[int(k)] = float(c[k].number(lo, hi));
  return v;
}

}  // namespace hairdig
