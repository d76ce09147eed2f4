// JsonVector: a 3-vector ([x, y, z], each a finite number in [lo, hi]) read strictly from a JSON
// document; errors name the file and the JSON Pointer of the offending element (JsonSchema.h).
#pragma once

#include "io/json/JsonSchema.h"

#include <Eigen/Core>

namespace hairdig {

Eigen::Vector3f readVector3f(const JsonCursor& c, double lo, double hi);

}  // namespace hairdig
