// Strands as Wavefront OBJ polylines, for DCC tools without USD: `v x y z` vertices and one
// `l i j k ...` element per strand (root first). Reading accepts 1-based and negative (relative)
// indices, `v/vt` index pairs, and joins consecutive `l` elements that continue each other (the
// last index of one is the first of the next, as exporters that write one `l` per segment do).
// Units: a "# hairdig units=mm|cm|m" comment records them; without it they are unknown (preset mm).
// Thickness and colour are not stored. Strands without points are not written.
#pragma once

#include "io/StrandFile.h"

#include <string>
#include <string_view>

namespace hairdig {

StrandFile parseObjPolylines(std::string_view text, const std::string& nameForErrors);
StrandFile readObjPolylines(const std::string& path);

std::string serializeObjPolylines(const Hairstyle& hs, LengthUnit units);
// Writes atomically (temporary file + rename).
void writeObjPolylines(const std::string& path, const Hairstyle& hs, LengthUnit units);

}  // namespace hairdig
