#include "puppet/live_input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ms::puppet {

std::string DeviceChoice::key() const {
  switch (kind) {
    case Kind::virtualGlove:
      return "virtual";
    case Kind::replay:
      return "replay:" + path;
    default:
      return deviceKey(vendorId, productId, serial);
  }
}

GloveAngles calibratedAngles(const SensorCalibration& c, const GloveAngles& raw, double maxBend) {
  GloveAngles out = raw;
  for (size_t k = 0; k < out.size() && k < c.flat.size() && k < c.fist.size(); ++k) {
    double range = c.fist[k] - c.flat[k];
    if (std::abs(range) < 1e-9) continue;
    out[k] = std::clamp((raw[k] - c.flat[k]) / range * maxBend, 0.0, maxBend);
  }
  return out;
}

LiveInput::LiveInput() : decoder_(std::make_unique<InputDecoder>(fiveDtUltra14Profile(), TrackerProfile{})) {}
LiveInput::~LiveInput() = default;
LiveInput::LiveInput(LiveInput&&) noexcept = default;
LiveInput& LiveInput::operator=(LiveInput&&) noexcept = default;

void LiveInput::open(std::unique_ptr<DeviceBackend> backend, DeviceChoice c) {
  backend_ = std::move(backend);
  choice_ = std::move(c);
  GloveProfile gp = choice_.kind == DeviceChoice::Kind::hidGlove ? fiveDtProfileForProduct(choice_.productId)
                                                                 : fiveDtUltra14Profile();
  decoder_ = std::make_unique<InputDecoder>(gp, TrackerProfile{});
  connected_ = true;
  events_ = 0;
  message_ = "Listening to " + choice_.label;
}

std::optional<Error> LiveInput::open(const DeviceChoice& c, double now) {
  switch (c.kind) {
    case DeviceChoice::Kind::virtualGlove:
      close();
      return std::nullopt;
    case DeviceChoice::Kind::replay: {
      auto ev = readReplayFile(c.path);
      if (!ev) return ev.error();
      if (ev->empty()) return Error{c.path, 0, "", "the replay has no events"};
      open(std::make_unique<ReplayBackend>(std::move(*ev), now), c);
      return std::nullopt;
    }
    case DeviceChoice::Kind::hidGlove:
      open(std::make_unique<ThreadedDevice>(c.label, ThreadedDevice::Kind::hid,
                                            makeHidTransport(c.path, c.vendorId, c.productId), 64),
           c);
      return std::nullopt;
    case DeviceChoice::Kind::usbTracker: {
      UsbTrackerConfig cfg;
      cfg.vendorId = c.vendorId, cfg.productId = c.productId;
      open(std::make_unique<ThreadedDevice>(c.label, ThreadedDevice::Kind::usb, makeUsbTransport(cfg), 64 * 16), c);
      return std::nullopt;
    }
  }
  return std::nullopt;
}

void LiveInput::close() {
  backend_.reset();
  choice_ = DeviceChoice{};
  decoder_ = std::make_unique<InputDecoder>(fiveDtUltra14Profile(), TrackerProfile{});
  connected_ = true;
  message_ = "Virtual glove: the sliders drive the figure";
}

bool LiveInput::poll(double now, PuppetInput& in) {
  if (!backend_) return false;
  buf_.clear();
  backend_->poll(now, buf_);
  for (const ReplayEvent& e : buf_) {
    decoder_->apply(e, in);
    ++events_;
  }
  DeviceStatus st = backend_->status();
  if (st.connected == connected_) return false;
  connected_ = st.connected;
  if (st.message == "unplugged")
    message_ = choice_.label + " unplugged: the take keeps its frames; plug it back in to go on";
  else
    message_ = choice_.label + ": " + (st.message.empty() ? (st.connected ? "connected" : "disconnected") : st.message);
  return true;
}

DeviceStatus LiveInput::status() const {
  if (!backend_) return {true, "virtual glove", 0, 0};
  return backend_->status();
}

bool LiveInput::setGloveCalibration(const SensorCalibration& c) {
  const size_t n = decoder_->glove().sensors.size();
  if (c.flat.size() != n || c.fist.size() != n) return false;
  calibrateGlove(decoder_->glove(), c.flat, c.fist);
  return true;
}

std::vector<DeviceChoice> listDevices() {
  std::vector<DeviceChoice> out(1);  // the virtual glove
  for (const HidDeviceInfo& d : enumerateHid(0x5d70, 0)) {
    DeviceChoice c;
    c.kind = DeviceChoice::Kind::hidGlove;
    c.label = (d.product.empty() ? "5DT glove" : d.product) + " (" + d.path + ")";
    c.path = d.path, c.vendorId = d.vendorId, c.productId = d.productId, c.serial = d.serial;
    out.push_back(std::move(c));
  }
  for (const UsbDeviceInfo& d : enumerateUsbTrackers(0x0f44)) {
    DeviceChoice c;
    c.kind = DeviceChoice::Kind::usbTracker;
    char buf[96];
    std::snprintf(buf, sizeof buf, "Tracker %04x:%04x (bus %d, address %d)", d.vendorId, d.productId, d.bus, d.address);
    c.label = buf, c.vendorId = d.vendorId, c.productId = d.productId, c.serial = d.serial;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ms::puppet
