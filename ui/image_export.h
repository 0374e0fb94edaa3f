// Image files: PNG (8-bit RGBA, row 0 at the top) and the 3D view as
// OpenEXR with float channels R, G, B, A, Z (camera distance, file units)
// and jointId (-1 = none). EXR colour is linear light (the display's sRGB
// colours through the sRGB transfer function's inverse); alpha is kept.
// Both are written atomically (motion/file_io.h rules for the path).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "ui/scene_raster.h"

namespace ms::ui {

std::optional<Error> writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);
// sRGB-encoded value (0..1) to linear light.
float srgbToLinear(float c);
std::optional<Error> writeExr(const std::string& path, const RasterImage& image);

}  // namespace ms::ui
