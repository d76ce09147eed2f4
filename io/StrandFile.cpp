#include "io/StrandFile.h"

#include <cctype>

namespace hairdig {

double millimetresPer(LengthUnit u) {
  switch (u) {
    case LengthUnit::Millimetre: return 1.0;
    case LengthUnit::Centimetre: return 10.0;
    case LengthUnit::Metre: return 1000.0;
  }
  return 1.0;
}

bool parseLengthUnit(const std::string& s, LengthUnit& out) {
  if (s == "mm") out = LengthUnit::Millimetre;
  else if (s == "cm") out = LengthUnit::Centimetre;
  else if (s == "m") out = LengthUnit::Metre;
  else return false;
  return true;
}

const char* lengthUnitName(LengthUnit u) {
  switch (u) {
    case LengthUnit::Millimetre: return "mm";
    case LengthUnit::Centimetre: return "cm";
    case LengthUnit::Metre: return "m";
  }
  return "mm";
}

bool parseUpAxis(const std::string& s, UpAxis& out) {
  if (s == "y" || s == "Y") out = UpAxis::Y;
  else if (s == "z" || s == "Z") out = UpAxis::Z;
  else return false;
  return true;
}

const char* upAxisName(UpAxis a) { return a == UpAxis::Z ? "z" : "y"; }

std::string unitsMarker(LengthUnit u) { return std::string("hairdig units=") + lengthUnitName(u); }

bool findUnitsMarker(std::string_view text, LengthUnit& out) {
  const std::string_view key = "hairdig units=";
  const auto at = text.find(key);
  if (at == std::string_view::npos) return false;
  std::size_t b = at + key.size(), e = b;
  while (e < text.size() && std::isalpha(static_cast<unsigned char>(text[e]))) ++e;
  return parseLengthUnit(std::string(text.substr(b, e - b)), out);
}

}  // namespace hairdig
