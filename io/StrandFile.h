// StrandFile: a hairstyle as stored in a strand file (raw coordinates in the file's own units),
// plus the length units and up axes the importers understand. Kept separate from StrandIO so the
// binary readers (and the fuzz harnesses) need nothing beyond model/.
#pragma once

#include "model/Hairstyle.h"

#include <string>

namespace hairdig {

enum class LengthUnit { Millimetre, Centimetre, Metre };
// 1 for mm, 10 for cm, 1000 for m.
double millimetresPer(LengthUnit u);
// Accepts "mm", "cm", "m"; returns false (out untouched) otherwise.
bool parseLengthUnit(const std::string& s, LengthUnit& out);
// "mm", "cm", "m".
const char* lengthUnitName(LengthUnit u);

enum class UpAxis { Y, Z };
// Accepts "y", "z" (either case); returns false otherwise.
bool parseUpAxis(const std::string& s, UpAxis& out);
// "y", "z".
const char* upAxisName(UpAxis a);

struct StrandFile {
  Hairstyle hairstyle;                          // raw coordinates as stored
  LengthUnit units = LengthUnit::Millimetre;    // recorded units, else the format's preset
  bool unitsKnown = false;                      // true when the file itself records its units
  UpAxis up = UpAxis::Y;                        // recorded up axis (.abc hairdig_up), else y
  bool upKnown = false;                         // true when the file itself records its up axis
};

// The marker hairdig writes into text fields / comments to record units: "hairdig units=m".
std::string unitsMarker(LengthUnit u);
// Finds "hairdig units=XX" in text; returns false when absent or unknown.
bool findUnitsMarker(std::string_view text, LengthUnit& out);

}  // namespace hairdig
