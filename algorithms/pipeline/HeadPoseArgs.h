// --head-pose S,QW,QX,QY,QZ,TX,TY,TZ: where a command's head starts (world = S R local + T, R the
// quaternion QW QX QY QZ as given, not renormalised). The desktop application places the head
// layer by hand or by Fit head and records that placement with this option, so a saved pipeline
// replays with the very head it used; the values are printed to float precision (9 digits) and
// read back bit for bit.
#pragma once

#include "model/HeadModel.h"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace hairdig {

void addHeadPoseOption(CLI::App& sub, std::optional<SimilarityTransform>& pose);
// "S,QW,QX,QY,QZ,TX,TY,TZ" and back. parseHeadPose throws InputError for anything else.
std::string headPoseArgument(const SimilarityTransform& pose);
SimilarityTransform parseHeadPose(const std::string& text);

}  // namespace hairdig
