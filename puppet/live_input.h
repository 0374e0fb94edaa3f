// The device the Glove tab listens to (one at a time): the virtual glove
// (the tab's sliders, no backend), a replay file, a hidapi glove or a libusb
// tracker (puppet/device.h). poll() applies what arrived to the input state
// through the same decoders as a replay and tells when the connection
// changed (unplugged / reconnected), so the tab can say so while a take in
// progress keeps its frames. No GUI here.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "puppet/calibration_store.h"
#include "puppet/device.h"

namespace ms::puppet {

struct DeviceChoice {
  enum class Kind { virtualGlove, replay, hidGlove, usbTracker };
  Kind kind = Kind::virtualGlove;
  std::string label = "Virtual glove";  // what the picker shows
  std::string path;                     // hid device path, or the replay file
  int vendorId = 0, productId = 0;
  std::string serial;
  // The calibration key: "virtual", "replay:" + path, else deviceKey(vendor, product, serial).
  std::string key() const;
};

// The virtual glove, then the 5DT gloves hidapi finds and the Polhemus-class trackers libusb finds.
std::vector<DeviceChoice> listDevices();

// Ten glove angles through a calibration of the angles themselves (the virtual glove's "sensors"):
// (v - flat) / (fist - flat) * maxBendDeg, clamped to [0, maxBendDeg]; angles without a usable range pass.
GloveAngles calibratedAngles(const SensorCalibration& c, const GloveAngles& raw, double maxBendDeg = 90);

class LiveInput {
 public:
  LiveInput();
  ~LiveInput();
  LiveInput(LiveInput&&) noexcept;
  LiveInput& operator=(LiveInput&&) noexcept;
  // Opens a choice (the virtual glove closes any device). A replay is read whole first: a bad file
  // is an Error naming file and line, and the old device stays.
  std::optional<Error> open(const DeviceChoice& c, double now);
  // A backend made by the caller (tests: a ThreadedDevice over a fake transport).
  void open(std::unique_ptr<DeviceBackend> backend, DeviceChoice c);
  void close();  // back to the virtual glove

  // Applies the events that arrived up to `now` to `in` (decoded as a replay would be); true when
  // the connection changed since the last poll (message() says how).
  bool poll(double now, PuppetInput& in);
  bool isVirtual() const { return !backend_; }
  const DeviceChoice& current() const { return choice_; }
  DeviceStatus status() const;
  const std::string& message() const { return message_; }
  long long events() const { return events_; }
  // Sensor values (scaled) of the last glove report, for flat / fist calibration; empty before one.
  const std::vector<double>& lastSensors() const { return decoder_->lastSensors(); }
  // Applies a saved or new calibration to the glove profile (sizes must match the sensors).
  bool setGloveCalibration(const SensorCalibration& c);
  const InputDecoder& decoder() const { return *decoder_; }

 private:
  DeviceChoice choice_;
  std::unique_ptr<DeviceBackend> backend_;
  std::unique_ptr<InputDecoder> decoder_;
  std::vector<ReplayEvent> buf_;
  bool connected_ = true;
  std::string message_;
  long long events_ = 0;
};

}  // namespace ms::puppet
