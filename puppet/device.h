// Device backends behind one interface: a backend delivers timestamped
// events (decoded values, or raw report bytes for InputDecoder to parse with
// the same code as a replay). Implementations: replay file, virtual glove
// (sliders), HID glove (hidapi, device_hid.cpp), USB tracker (libusb,
// device_usb.cpp); the last two read on their own thread through a
// Transport, which tests replace with a fake. Unplugging stops the reports
// and marks the backend disconnected (a take in progress keeps what it has);
// the reader reopens the device when it comes back.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "puppet/replay.h"

namespace ms::puppet {

struct DeviceStatus {
  bool connected = false;
  std::string message;    // what happened last, for the user ("unplugged", "reconnected", ...)
  long long reports = 0;  // reports / transfers delivered
  long long disconnects = 0;
};

class DeviceBackend {
 public:
  virtual ~DeviceBackend() = default;
  virtual std::string name() const = 0;
  // Appends the events that arrived up to `now` (seconds, the caller's clock).
  virtual void poll(double now, std::vector<ReplayEvent>& out) = 0;
  virtual DeviceStatus status() const = 0;
};

// Replays recorded events against the caller's clock, from `startAt`.
class ReplayBackend : public DeviceBackend {
 public:
  ReplayBackend(std::vector<ReplayEvent> events, double startAt);
  std::string name() const override { return "replay"; }
  void poll(double now, std::vector<ReplayEvent>& out) override;
  DeviceStatus status() const override;
  bool finished() const { return next_ >= events_.size(); }

 private:
  std::vector<ReplayEvent> events_;
  double offset_;
  size_t next_ = 0;
};

// Ten finger sliders and a tracker the user moves; one event per poll.
class VirtualGlove : public DeviceBackend {
 public:
  std::string name() const override { return "virtual glove"; }
  void poll(double now, std::vector<ReplayEvent>& out) override;
  DeviceStatus status() const override;
  PuppetInput state;

 private:
  long long polls_ = 0;
};

// A byte source read on the backend's thread: a HID device or a USB bulk endpoint.
class Transport {
 public:
  virtual ~Transport() = default;
  // Opens (or reopens) the device; false while it is absent.
  virtual bool open(std::string* error) = 0;
  virtual void close() = 0;
  // Reads one report / transfer into buf: bytes read, 0 on timeout, < 0 when the device is gone.
  virtual int read(std::uint8_t* buf, int size, int timeoutMs) = 0;
};

// Reads a Transport on a thread into a queue of raw events ("hid" or "usb").
class ThreadedDevice : public DeviceBackend {
 public:
  enum class Kind { hid, usb };
  ThreadedDevice(std::string name, Kind kind, std::unique_ptr<Transport> transport, int reportSize = 64);
  ~ThreadedDevice() override;
  std::string name() const override { return name_; }
  void poll(double now, std::vector<ReplayEvent>& out) override;
  DeviceStatus status() const override;
  void stop();

 private:
  void run();
  std::string name_;
  Kind kind_;
  std::unique_ptr<Transport> transport_;
  int reportSize_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mu_;
  std::vector<ReplayEvent> queue_;
  DeviceStatus status_;
  std::thread thread_;
};

// hidapi (device_hid.cpp).
struct HidDeviceInfo {
  std::string path;
  int vendorId = 0, productId = 0;
  std::string product, manufacturer, serial;
};
std::vector<HidDeviceInfo> enumerateHid(int vendorId = 0, int productId = 0);
// By path when given, else the first device with vendorId/productId (productId 0 = any).
std::unique_ptr<Transport> makeHidTransport(const std::string& path, int vendorId, int productId);

// libusb bulk transfers (device_usb.cpp): Polhemus defaults (DEVICES.md): OUT 0x04, IN 0x88,
// configuration 1, interface 0; on open sends the setup commands (binary, centimetres, continuous).
struct UsbTrackerConfig {
  int vendorId = 0x0f44, productId = 0xff12;
  int outEndpoint = 0x04, inEndpoint = 0x88, interfaceNumber = 0, configuration = 1;
  std::vector<std::string> setupCommands = {"F1\r", "U1\r", "C\r"};
};
std::unique_ptr<Transport> makeUsbTransport(const UsbTrackerConfig& config);
struct UsbDeviceInfo {
  int vendorId = 0, productId = 0, bus = 0, address = 0;
  std::string serial;  // empty when it cannot be read without opening the device
};
// The USB devices of a vendor (0 = any) libusb sees; empty when libusb cannot start.
std::vector<UsbDeviceInfo> enumerateUsbTrackers(int vendorId);

}  // namespace ms::puppet
