// USC-HairSalon .data strands (Hu et al., "Single-view hair modeling using a hairstyle database",
// 2015): little-endian int32 strand count, then per strand int32 n followed by n float3 points,
// in metres, y up. Strands of a single point mean "no hair grows here" and are kept.
#pragma once

#include "io/StrandFile.h"

#include <string>
#include <string_view>

namespace hairdig {

// Parses a whole .data file held in memory (units: metres, not recorded by the file).
StrandFile parseDataFile(std::string_view bytes, const std::string& nameForErrors);
StrandFile readDataFile(const std::string& path);

// The bytes of a .data file for hs; coordinates are written as given (the caller supplies metres).
std::string serializeDataFile(const Hairstyle& hs);
// Writes atomically (temporary file + rename).
void writeDataFile(const std::string& path, const Hairstyle& hs);

}  // namespace hairdig
