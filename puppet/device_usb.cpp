// libusb transport for Polhemus-class trackers: bulk OUT for commands, bulk
// IN for records (DEVICES.md). Records are parsed by TrackerStreamParser.
#include <libusb-1.0/libusb.h>

#include "puppet/device.h"

namespace ms::puppet {

namespace {
class UsbTransport : public Transport {
 public:
  explicit UsbTransport(UsbTrackerConfig c) : c_(std::move(c)) {}
  ~UsbTransport() override {
    close();
    if (ctx_) libusb_exit(ctx_);
  }
  bool open(std::string* error) override {
    if (!ctx_ && libusb_init(&ctx_) != 0) {
      ctx_ = nullptr;
      if (error) *error = "libusb could not start";
      return false;
    }
    h_ = libusb_open_device_with_vid_pid(ctx_, std::uint16_t(c_.vendorId), std::uint16_t(c_.productId));
    if (!h_) {
      if (error) *error = "no tracker found";
      return false;
    }
    libusb_set_auto_detach_kernel_driver(h_, 1);
    libusb_set_configuration(h_, c_.configuration);
    if (libusb_claim_interface(h_, c_.interfaceNumber) != 0) {
      if (error) *error = "cannot claim the tracker's interface";
      close();
      return false;
    }
    for (const auto& cmd : c_.setupCommands) {
      int done = 0;
      std::vector<unsigned char> b(cmd.begin(), cmd.end());
      libusb_bulk_transfer(h_, std::uint8_t(c_.outEndpoint), b.data(), int(b.size()), &done, 50);
      // A write that fills whole packets is ended by a zero-length packet (DEVICES.md).
      if (!b.empty() && b.size() % 64 == 0)
        libusb_bulk_transfer(h_, std::uint8_t(c_.outEndpoint), nullptr, 0, &done, 50);
    }
    return true;
  }
  void close() override {
    if (h_) {
      libusb_release_interface(h_, c_.interfaceNumber);
      libusb_close(h_);
      h_ = nullptr;
    }
  }
  int read(std::uint8_t* buf, int size, int timeoutMs) override {
    if (!h_) return -1;
    int got = 0;
    int r = libusb_bulk_transfer(h_, std::uint8_t(c_.inEndpoint), buf, size, &got, unsigned(timeoutMs));
    if (r == LIBUSB_ERROR_TIMEOUT) return got;
    if (r == LIBUSB_ERROR_NO_DEVICE || r == LIBUSB_ERROR_IO || r == LIBUSB_ERROR_PIPE) return -1;
    return r == 0 ? got : 0;
  }

 private:
  UsbTrackerConfig c_;
  libusb_context* ctx_ = nullptr;
  libusb_device_handle* h_ = nullptr;
};
}  // namespace

std::vector<UsbDeviceInfo> enumerateUsbTrackers(int vendorId) {
  std::vector<UsbDeviceInfo> out;
  libusb_context* ctx = nullptr;
  if (libusb_init(&ctx) != 0) return out;
  libusb_device** list = nullptr;
  ssize_t n = libusb_get_device_list(ctx, &list);
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
    if (vendorId && d.idVendor != vendorId) continue;
    out.push_back({d.idVendor, d.idProduct, libusb_get_bus_number(list[i]), libusb_get_device_address(list[i]), ""});
  }
  if (list) libusb_free_device_list(list, 1);
  libusb_exit(ctx);
  return out;
}

std::unique_ptr<Transport> makeUsbTransport(const UsbTrackerConfig& config) {
  return std::make_unique<UsbTransport>(config);
}

}  // namespace ms::puppet
