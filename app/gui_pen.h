// Tablet pen pressure and tilt on X11 through XInput2 on a second X
// connection (GLFW 3.3 has no pen API; docs/DEVICES.md). Positions still come
// from GLFW's cursor callback; this supplies the latest pressure, tilt and
// whether the eraser end is in use.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace ms::app {

// One valuator of a pen device: its number and range.
struct PenValuator {
  int number = -1;
  double min = 0, max = 1;
};

struct PenDevice {
  int id = 0;
  std::string name;
  bool eraser = false;  // name ends in "eraser"
  PenValuator pressure, tiltX, tiltY;
};

struct PenReading {
  double pressure = 1;          // 0..1
  double tiltX = 0, tiltY = 0;  // degrees (valuator range mapped to -64..64 when the range is not in degrees)
  bool eraser = false;
};

// Decodes one raw event's valuators: `mask` has one bit per valuator
// number (bytes, least significant bit first), `values` one entry per set
// bit in increasing valuator order. Valuators the event lacks keep their
// previous reading. Pure, for tests.
PenReading decodePenValuators(const PenDevice& device, const unsigned char* mask, int maskBytes, const double* values,
                              int valueCount, PenReading previous);

class PenInput {
 public:
  // Opens the second X connection; returns null (mouse only) without
  // XInput 2.1 or without an X display.
  static std::unique_ptr<PenInput> open();
  ~PenInput();
  // Reads every pending raw event; call from the cursor callback and each frame.
  void poll();
  const PenReading& reading() const { return reading_; }
  const std::vector<PenDevice>& devices() const { return devices_; }

 private:
  PenInput() = default;
  void findDevices();
  void* display_ = nullptr;
  int opcode_ = 0;
  std::vector<PenDevice> devices_;
  PenReading reading_;
};

}  // namespace ms::app
