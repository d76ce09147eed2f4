// Cem Yuksel's .hair format (http://www.cemyuksel.com/research/hairmodels/): a 128-byte header
// ("HAIR", uint32 strands, uint32 points, uint32 flags, uint32 default segments, float default
// thickness, float default transparency, float[3] default colour, char[88] info) followed by the
// arrays segments (uint16 per strand), points (float3), thickness (float), transparency (float),
// colours (float3), each present only if its flag bit (1, 2, 4, 8, 16) is set. All little-endian.
// segments = points - 1, so a strand has at most 65536 points; without the segments array every
// strand has default-segments + 1 points. hairdig records the length units as "hairdig units=mm"
// (or cm, m) in the info field and honours that marker when reading; without it the units are
// unknown (preset mm). Per-point thickness and colour map to Hairstyle's optional attributes;
// transparency is validated and dropped.
#pragma once

#include "io/StrandFile.h"

#include <string>
#include <string_view>

namespace hairdig {

// Parses a whole .hair file held in memory; nameForErrors prefixes every InputError.
StrandFile parseHairFile(std::string_view bytes, const std::string& nameForErrors);
StrandFile readHairFile(const std::string& path);

// The bytes of a .hair file for hs (raw coordinates, recorded as units). Throws InputError
// (prefixed by nameForErrors) for strands with 0 or more than 65536 points.
std::string serializeHairFile(const Hairstyle& hs, LengthUnit units, const std::string& nameForErrors);
// Writes atomically (temporary file + rename).
void writeHairFile(const std::string& path, const Hairstyle& hs, LengthUnit units);

}  // namespace hairdig
