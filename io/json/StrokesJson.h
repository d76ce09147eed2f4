// StrokesJson: the user's 2-D strokes (chapter 5 guide strokes, chapter 3.6 sketched examples,
// cut outlines) as a versioned JSON document, image pixels (x right, y down):
//   {"format": "hairdig-strokes", "version": 1,
//    "image_width": 1024, "image_height": 1024,            (optional, both or neither)
//    "strokes": [{"kind": "guide" | "example" | "cut", "photo": 0, "points": [[x, y], ...]}]}
// "photo" is optional (default 0). Unknown keys, wrong types, non-finite numbers and empty
// strokes are rejected with the file and the JSON path (InputError). Writes are atomic.
#pragma once

#include "model/Stroke2D.h"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hairdig {

class JsonCursor;

struct StrokesDocument {
  std::vector<Stroke2D> strokes;
  std::optional<int> imageWidth, imageHeight;   // pixels, the image the strokes were drawn on
};

StrokesDocument readStrokesDocument(const std::string& path);
// Parses a strokes document held in memory; nameForErrors prefixes every InputError.
StrokesDocument parseStrokesDocument(const std::string& text, const std::string& nameForErrors);
std::vector<Stroke2D> readStrokesJson(const std::string& path);
// Throws std::invalid_argument for strokes that could not be read back (empty, non-finite).
void writeStrokesJson(const std::string& path, const std::vector<Stroke2D>& strokes,
                      std::optional<int> imageWidth = {}, std::optional<int> imageHeight = {});

// The "strokes" array alone, for documents that embed strokes (projects).
nlohmann::ordered_json strokesToJson(const std::vector<Stroke2D>& strokes);
std::vector<Stroke2D> strokesFromJson(const JsonCursor& array);

}  // namespace hairdig
