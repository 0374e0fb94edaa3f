#include "ui/image_export.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <cmath>
#include <exception>

#include "motion/file_io.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace ms::ui {

float srgbToLinear(float c) {
  // IEC 61966-2-1: the sRGB transfer function's inverse.
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

std::optional<Error> writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != size_t(width) * height * 4)
    return Error{path, 0, "", "PNG export: image size does not match its pixels"};
  return writeFileAtomicWith(path, [&](const std::string& tmp) -> std::optional<Error> {
    if (!stbi_write_png(tmp.c_str(), width, height, 4, rgba.data(), width * 4))
      return Error{path, 0, "", "could not write the PNG file"};
    return std::nullopt;
  });
}

std::optional<Error> writeExr(const std::string& path, const RasterImage& img) {
  if (img.width <= 0 || img.height <= 0) return Error{path, 0, "", "EXR export: empty image"};
  // EXR holds scene-linear light: the display (sRGB) colours are linearised; alpha stays.
  std::vector<float> linear(img.rgba.size());
  for (size_t i = 0; i < img.rgba.size(); ++i) linear[i] = (i % 4 == 3) ? img.rgba[i] : srgbToLinear(img.rgba[i]);
  return writeFileAtomicWith(path, [&](const std::string& tmp) -> std::optional<Error> {
    try {
      Imf::Header header(img.width, img.height);
      for (const char* c : {"R", "G", "B", "A", "Z", "jointId"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
      Imf::OutputFile file(tmp.c_str(), header);
      Imf::FrameBuffer fb;
      size_t px = sizeof(float) * 4, row = px * img.width;
      const char* base = reinterpret_cast<const char*>(linear.data());
      const char* names[4] = {"R", "G", "B", "A"};
      for (int k = 0; k < 4; ++k)
        fb.insert(names[k], Imf::Slice(Imf::FLOAT, const_cast<char*>(base + k * sizeof(float)), px, row));
      fb.insert("Z", Imf::Slice(Imf::FLOAT, (char*)img.depth.data(), sizeof(float), sizeof(float) * img.width));
      fb.insert("jointId", Imf::Slice(Imf::FLOAT, (char*)img.jointId.data(), sizeof(float), sizeof(float) * img.width));
      file.setFrameBuffer(fb);
      file.writePixels(img.height);
    } catch (const std::exception& e) {
      return Error{path, 0, "", std::string("could not write the EXR file: ") + e.what()};
    }
    return std::nullopt;
  });
}

}  // namespace ms::ui
