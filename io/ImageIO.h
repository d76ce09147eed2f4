// Photos through OpenCV imgcodecs: readPhoto decodes png/jpg/bmp/tiff (anything imdecode reads)
// to 8-bit RGB; writePhoto encodes grey, RGB or RGBA as PNG and writes it atomically.
#pragma once

#include "model/Photo.h"

#include <string>

namespace hairdig {

// Throws InputError "path: cannot open file" / "path: not a decodable image".
Photo readPhoto(const std::string& path);
// Like readPhoto but keeps grey / RGBA channels (1, 3 or 4 channels, 8-bit).
Photo readImageAnyChannels(const std::string& path);
// PNG regardless of the extension; photo.channels must be 1, 3 or 4.
void writePhoto(const std::string& path, const Photo& photo);

}  // namespace hairdig
